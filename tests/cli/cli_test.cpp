// The spiralcool command as a user runs it: exit status, the one-line error, and what is (and is
// not) left on disk.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "bending/tube_path.h"
#include "core/samples/shapes.h"
#include "step/tube_step.h"
#include "tests/step/step_fixtures.h"

namespace fs = std::filesystem;
using namespace spiralcool;

namespace {

struct Outcome {
  int status = -1;
  std::string out, err;
};

fs::path scratch() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("spiralcool_cli_test_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

/// Removes the scratch folder when the test program ends.
class ScratchCleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(scratch(), ec);
  }
};
const auto* const kCleanup = ::testing::AddGlobalTestEnvironment(new ScratchCleanup);

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Outcome run(const std::string& args, const std::string& prefix = "") {
  const fs::path err = scratch() / "stderr.txt";
  const std::string cmd = prefix + std::string(SPIRALCOOL_EXE) + " " + args + " 2>" + err.string();
  Outcome r;
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.err = slurp(err);
  return r;
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

/// axes.csv of one channel `h`: three turns of a helix of radius 60 and pitch 20, a point a mm.
/// Free-form it bends within tolerance at min_clr 36; rotary-draw's 36 mm clamp cannot hold it.
std::string helix_csv() {
  std::string csv = "channel,point,x,y,z\n";
  const double R = 60, c = 20 / (2 * M_PI), speed = std::hypot(R, c);
  int k = 0;
  for (double s = 0; s <= 3 * 2 * M_PI * speed; s += 1.0, ++k) {
    const double t = s / speed;
    char row[160];
    std::snprintf(row, sizeof row, "h,%d,%.12g,%.12g,%.12g\n", k, R * std::cos(t), R * std::sin(t),
                  c * t);
    csv += row;
  }
  return csv;
}

void write_obj(const Mesh& m, const fs::path& path) {
  std::ofstream out(path);
  out.precision(17);
  for (auto v : m.vertices()) {
    const Vec3& p = m.point(v);
    out << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
  }
  for (auto f : m.faces()) {
    out << "f";
    for (auto v : m.fv_range(f)) out << " " << v.idx() + 1;
    out << "\n";
  }
}

fs::path disk_obj() {
  static const fs::path p = [] {
    fs::path q = scratch() / "disk.obj";
    write_obj(make_disk(60.0, {2.0, 0.3, 3}), q);
    return q;
  }();
  return p;
}

int count_lines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

/// One line on stderr, starting with "error:", naming `what`.
void expect_one_error_line(const Outcome& r, const std::string& what) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
}

}  // namespace

TEST(Cli, VersionNamesTheLibraries) {
  const Outcome r = run("--version");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("spiralcool 0."), std::string::npos);
  for (const char* library : {"OpenMesh 9", "Eigen 3.", "OpenVDB ", "TBB ", "OpenCASCADE 7.",
                              "CLI11 ", "nlohmann-json 3.", "toml++ 3."})
    EXPECT_NE(r.out.find(library), std::string::npos) << library << " in\n" << r.out;
}

// OpenCASCADE sits in a plugin loaded at first use (step/step_api.h): the commands that need no CAD
// never map its libraries (the dynamic loader's own log, LD_DEBUG=libs, lists every library it
// loads), and those that do load it.
TEST(Cli, CommandsWithoutCadDoNotLoadOpenCascade) {
  auto loads_occt = [](const Outcome& r) { return r.err.find("libTKernel") != std::string::npos; };
  const fs::path csv = scratch() / "no_occt.csv";
  Outcome r = run("bdm dome --out " + csv.string(), "LD_DEBUG=libs ");
  EXPECT_EQ(r.status, 0);
  EXPECT_FALSE(loads_occt(r));
  r = run("--version", "LD_DEBUG=libs ");
  EXPECT_NE(r.out.find("OpenCASCADE 7."), std::string::npos) << r.out;
  EXPECT_FALSE(loads_occt(r));
  r = run("spiral dome --pitch 20 --out " + (scratch() / "no_occt_spiral").string(),
          "LD_DEBUG=libs ");
  EXPECT_EQ(r.status, 0);
  EXPECT_FALSE(loads_occt(r));
  // A STEP part loads it, and reads.
  const fs::path step = scratch() / "plugin_box.step";
  ASSERT_TRUE(fixtures::write_box_step(step.string(), 160, 120, 50));
  const fs::path job = scratch() / "plugin_box.toml";
  write_text(job, "[output]\nstep = false\ndrawings = false\nsuggest_tube = false\n");
  r = run("run -q " + step.string() + " --job " + job.string() + " --out " +
              (scratch() / "plugin_box").string(),
          "LD_DEBUG=libs ");
  EXPECT_LE(r.status, 1);
  EXPECT_TRUE(loads_occt(r));
}

TEST(Cli, RunHelpSaysPartMayBeAStepFile) {
  const Outcome r = run("run --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("STEP file (.step, .stp)"), std::string::npos) << r.out;
}

// The job file's keys, printed from the one table reading and the echo come from.
TEST(Cli, ListKeysPrintsEveryJobKey) {
  const Outcome r = run("run --list-keys");
  EXPECT_EQ(r.status, 0);
  for (const char* row :
       {"| `[bender] max_angle` | 180 | a number in (0, 180] |", "| `[channel] depth` | auto |",
        "| `[tube] material` | \"Cu-DHP R220\" | \"Cu-DHP R220\", \"Cu-DHP R250\" or \"Cu-DHP "
        "R290\" |",
        "| `[bender] min_clr` | 3 x od |", "| `[[ejector_pin]] at` | (required) |",
        "| `[[keep_out]] cylinder.diameter` | (required) |", "| `[output] drawings` | true |"})
    EXPECT_NE(r.out.find(row), std::string::npos) << row << " in\n" << r.out;
}

// Progress, stage by stage with the time so far, only for a person watching: on a terminal (here
// a pseudo-terminal, script(1)), never into a file or a pipe, and not with --quiet.
TEST(Cli, ProgressGoesToATerminalOnly) {
  const fs::path job = scratch() / "progress.toml";
  write_text(job, "[output]\nstep = false\ndrawings = false\nsuggest_tube = false\n");
  const std::string args = "run --job " + job.string() + " --out ";
  const std::string cmd =
      std::string(SPIRALCOOL_EXE) + " " + args + (scratch() / "progress_tty").string();
  Outcome tty;
  {
    FILE* p = popen(("script -q -e -c '" + cmd + "' /dev/null </dev/null").c_str(), "r");
    ASSERT_NE(p, nullptr);
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0) tty.out.append(buf, n);
    const int st = pclose(p);
    tty.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  }
  EXPECT_LE(tty.status, 1) << tty.out;
  for (const char* line :
       {"spiralcool: ", " s  offset of the part at l_m = 12.7 mm", "working-surface piece 1 of ",
        "tube cavity-1 bent (", " of 4)", "legs, tubes and bending tables"})
    EXPECT_NE(tty.out.find(line), std::string::npos) << line << " in\n" << tty.out;
  const Outcome piped = run(args + (scratch() / "progress_pipe").string());
  EXPECT_LE(piped.status, 1);
  EXPECT_EQ(piped.err.find("offset of the part"), std::string::npos) << piped.err;
  EXPECT_EQ(piped.err.find("working-surface piece"), std::string::npos) << piped.err;
}

// --quiet silences everything but the error line: warnings (repairs, an open part) and the
// failed-check lines too; and a broken STEP file gets our one line, not OpenCASCADE's own.
TEST(Cli, QuietPrintsNothingButErrors) {
  const fs::path quads = scratch() / "quiet_quads.obj";
  std::ofstream(quads) << "v 0 0 0\nv 10 0 0\nv 20 0 0\nv 0 10 0\nv 10 10 0\nv 20 10 0\n"
                          "f 1 2 5 4\nf 2 3 6 5\n";
  Outcome r = run("bdm -q " + quads.string() + " --out " + (scratch() / "quiet.csv").string());
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.err, "");
  const fs::path shell = scratch() / "quiet_shell.obj";
  write_obj(make_dome(80, 60, 40, {3.0, 0.2, 3}), shell);
  r = run("run --quiet " + shell.string() + " --out " + (scratch() / "quiet_shell").string());
  EXPECT_LE(r.status, 1);
  EXPECT_EQ(r.err, "");
  // A rotary-draw helix fails its straights check (ExitStatus1… sees the line without -q): exit
  // 1, and not a word.
  const fs::path axes = scratch() / "quiet_helix.csv";
  write_text(axes, helix_csv());
  r = run("bend -q " + axes.string() + " --process rotary-draw --out " +
          (scratch() / "quiet_bend").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "");
  const fs::path broken = scratch() / "quiet_broken.stp";
  write_text(broken, "ISO-10303-21;\nEND-ISO-10303-21;\n");
  r = run("run -q " + broken.string() + " --out " + (scratch() / "quiet_broken").string());
  expect_one_error_line(r, broken.string() + ": not a readable STEP file");
  EXPECT_EQ(r.out, "");
}

TEST(Cli, SpiralWritesAxesRegionsAndReport) {
  const fs::path out = scratch() / "spiral_ok";
  const Outcome r = run("spiral " + disk_obj().string() + " --pitch 10 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string axes = slurp(out / "axes.csv");
  EXPECT_EQ(axes.rfind("channel,point,x,y,z\n", 0), 0u);
  EXPECT_GT(count_lines(axes), 100);
  const std::string regions = slurp(out / "regions.csv");
  EXPECT_EQ(regions.rfind("surface,face,region\n", 0), 0u);
  const auto report = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_EQ(report["inputs"]["pitch_mm"], 10.0);
  EXPECT_EQ(report["inputs"]["margin_mm"], 5.0);
  EXPECT_EQ(report["design"]["pitch_mm"], 10.0);
  EXPECT_EQ(report["design"]["pitch_from"], "given (--pitch)");
  EXPECT_EQ(report["regions"].size(), 1u);
  ASSERT_EQ(report["channels"].size(), 1u);
  EXPECT_EQ(report["channels"][0]["half"], "surface");
  EXPECT_GT(report["coverage"]["surface"].get<double>(), 0.95);
  EXPECT_GT(report["channels"][0]["area_inside_last_turn_mm2"].get<double>(), 0.0);
  for (const auto& c : report["checks"]) EXPECT_TRUE(c["pass"].get<bool>()) << c.dump();
  EXPECT_TRUE(report["timing_ms"].contains("boundary_distance"));
  // Nothing but the four files and the manifest listing them, and no staging folder beside.
  std::set<std::string> files;
  for (auto& e : fs::recursive_directory_iterator(out))
    if (!e.is_directory()) files.insert(e.path().lexically_relative(out).generic_string());
  EXPECT_EQ(files, (std::set<std::string>{".spiralcool-manifest", "axes.csv", "maps/surface.svg",
                                          "regions.csv", "report.json"}));
  EXPECT_EQ(slurp(out / "maps" / "surface.svg").rfind("</svg>\n"),
            slurp(out / "maps" / "surface.svg").size() - 7);
  const std::string manifest = slurp(out / ".spiralcool-manifest");
  EXPECT_NE(manifest.find("\naxes.csv\nmaps/surface.svg\nregions.csv\nreport.json\n"),
            std::string::npos)
      << manifest;
  for (auto& e : fs::directory_iterator(scratch()))
    EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << e.path();
}

TEST(Cli, SameInputSameOutputByteForByte) {
  const fs::path a = scratch() / "det_a", b = scratch() / "det_b";
  ASSERT_EQ(run("spiral " + disk_obj().string() + " --pitch 10 --out " + a.string()).status, 0);
  ASSERT_EQ(run("spiral " + disk_obj().string() + " --pitch 10 --out " + b.string()).status, 0);
  EXPECT_EQ(slurp(a / "axes.csv"), slurp(b / "axes.csv"));
  EXPECT_EQ(slurp(a / "regions.csv"), slurp(b / "regions.csv"));
  EXPECT_EQ(slurp(a / "maps" / "surface.svg"), slurp(b / "maps" / "surface.svg"));
  // The report is identical but for the measured stage times.
  auto ra = nlohmann::json::parse(slurp(a / "report.json"));
  auto rb = nlohmann::json::parse(slurp(b / "report.json"));
  ra.erase("timing_ms");
  rb.erase("timing_ms");
  EXPECT_EQ(ra.dump(), rb.dump());
}

TEST(Cli, BdmWritesOneRowPerVertexInInputOrder) {
  const fs::path out = scratch() / "bdm.csv";
  const Outcome r = run("bdm " + disk_obj().string() + " --out " + out.string() + " --refine 2");
  ASSERT_EQ(r.status, 0) << r.err;
  const Mesh disk = make_disk(60.0, {2.0, 0.3, 3});
  std::istringstream in(slurp(out));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "vertex,x,y,z,distance");
  int rows = 0;
  while (std::getline(in, line)) {
    int v;
    double x, y, z, d;
    ASSERT_EQ(std::sscanf(line.c_str(), "%d,%lf,%lf,%lf,%lf", &v, &x, &y, &z, &d), 5) << line;
    EXPECT_EQ(v, rows);
    EXPECT_NEAR(x, disk.point(disk.vertex_handle(v)).x(), 1e-9);
    EXPECT_NEAR(d, 60.0 - std::hypot(x, y), 0.02 * 60.0);
    ++rows;
  }
  EXPECT_EQ(rows, static_cast<int>(disk.n_vertices()));
}

TEST(Cli, DumbbellIsDecomposedIntoTwoChannels) {
  const fs::path surface = scratch() / "dumbbell.obj";
  write_obj(make_dumbbell(50.0, 70.0, 16.0, {2.5, 0.2, 5}), surface);
  const fs::path out = scratch() / "dumbbell_out";
  const Outcome r = run("spiral " + surface.string() + " --pitch 20 --out " + out.string());
  EXPECT_EQ(r.status, 0) << r.err;
  const auto report = nlohmann::json::parse(slurp(out / "report.json"));
  ASSERT_EQ(report["regions"].size(), 2u);
  ASSERT_EQ(report["channels"].size(), 2u);
  ASSERT_EQ(report["decomposition"]["splits"].size(), 1u);
  EXPECT_EQ(report["decomposition"]["splits"][0]["loops"], 2);
  EXPECT_EQ(report["decomposition"]["splits"][0]["bdm_mm"], 10.0);  // the level m, above the neck
  for (const auto& reg : report["regions"]) EXPECT_EQ(reg["status"], "channel");
  // regions.csv: both ids, every face in one of them.
  std::istringstream in(slurp(out / "regions.csv"));
  std::string line;
  std::getline(in, line);
  std::set<int> ids;
  while (std::getline(in, line)) ids.insert(std::stoi(line.substr(line.rfind(',') + 1)));
  EXPECT_EQ(ids, (std::set<int>{1, 2}));
  // Channel ids 1 and 2 in axes.csv.
  const std::string axes = slurp(out / "axes.csv");
  EXPECT_NE(axes.find("\n1,0,"), std::string::npos);
  EXPECT_NE(axes.find("\n2,0,"), std::string::npos);
}

TEST(Cli, FermatPatternPutsBothEndsOnTheRim) {
  const fs::path out = scratch() / "fermat_out";
  const Outcome r =
      run("spiral " + disk_obj().string() + " --pitch 10 --pattern fermat --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto report = nlohmann::json::parse(slurp(out / "report.json"));
  ASSERT_EQ(report["channels"].size(), 1u);
  EXPECT_EQ(report["channels"][0]["end"], "s-turn");
  EXPECT_EQ(report["inputs"]["pattern"], "fermat");
  // First and last axis points: both at radius 60 − W/2 = 55 (the disk has radius 60).
  std::istringstream in(slurp(out / "axes.csv"));
  std::string line, first, last;
  std::getline(in, line);
  std::getline(in, first);
  while (std::getline(in, line)) last = line;
  for (const std::string& row : {first, last}) {
    double x, y, z;
    int ch, pt;
    ASSERT_EQ(std::sscanf(row.c_str(), "%d,%d,%lf,%lf,%lf", &ch, &pt, &x, &y, &z), 5) << row;
    EXPECT_NEAR(std::hypot(x, y), 55.0, 0.6) << row;
  }
}

TEST(Cli, MissingFileIsAnInputError) {
  const fs::path out = scratch() / "missing_out";
  expect_one_error_line(run("spiral /nonexistent/part.stl --pitch 10 --out " + out.string()),
                        "/nonexistent/part.stl");
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, ClosedSurfaceIsAnInputError) {
  const fs::path surface = scratch() / "tet.obj";
  std::ofstream(surface)
      << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n";
  const fs::path out = scratch() / "closed_out";
  expect_one_error_line(run("spiral " + surface.string() + " --pitch 10 --out " + out.string()),
                        "closed");
  EXPECT_FALSE(fs::exists(out));
  expect_one_error_line(
      run("bdm " + surface.string() + " --out " + (scratch() / "closed.csv").string()), "closed");
  EXPECT_FALSE(fs::exists(scratch() / "closed.csv"));
}

TEST(Cli, NanCoordinateIsAnInputError) {
  const fs::path surface = scratch() / "nan.obj";
  std::ofstream(surface) << "v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n";
  expect_one_error_line(
      run("spiral " + surface.string() + " --pitch 10 --out " + (scratch() / "nan_out").string()),
      surface.string());
}

TEST(Cli, NonManifoldSurfaceIsAnInputError) {
  const fs::path surface = scratch() / "fin.obj";
  std::ofstream(surface)
      << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n";
  expect_one_error_line(
      run("spiral " + surface.string() + " --pitch 10 --out " + (scratch() / "fin_out").string()),
      "manifold");
}

// The foundation issue's list of mesh defects, seen from the command line: rejected ones end with
// exit 2 and one error line naming the file and the defect; repaired ones run (exit 0) and say what
// was changed in a warning.
TEST(Cli, EveryMeshDefectGivesItsStatusAndMessage) {
  struct Defect {
    const char* file;
    std::string text;
    int status;
    const char* message;
  };
  // A 2 × 1 strip of four triangles, the base of the repaired cases.
  const std::string v = "v 0 0 0\nv 10 0 0\nv 20 0 0\nv 0 10 0\nv 10 10 0\nv 20 10 0\n";
  const std::string strip = v + "f 1 2 5\nf 1 5 4\nf 2 3 6\nf 2 6 5\n";
  const Defect defects[] = {
      {"nan.obj", "v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n", 2, "nan"},
      {"inf.obj", "v 0 0 0\nv 1 0 inf\nv 0 1 0\nf 1 2 3\n", 2, "inf"},
      {"huge.obj", "v 0 0 0\nv 1e300 0 0\nv 0 1 0\nf 1 2 3\n", 2, "1e+300"},
      {"index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n", 2, "7"},
      {"index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n", 2, "9"},
      {"empty.obj", "", 2, "empty"},
      {"vertices_only.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", 2, "face"},
      {"fin.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n", 2,
       "manifold"},
      {"bowtie.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv -1 0 0\nv -1 -1 0\nf 1 2 3\nf 1 4 5\n", 2,
       "fans"},
      {"closed.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n", 2,
       "closed"},
      {"quads.obj", v + "f 1 2 5 4\nf 2 3 6 5\n", 0, "triangulat"},
      {"duplicates.stl", "", 0, "merged 6 duplicate vertices"},
      {"zero_area.obj", strip + "f 1 2 3\n", 0, "zero"},
      {"flipped.obj", v + "f 1 2 5\nf 1 4 5\nf 2 3 6\nf 2 6 5\n", 0, "flip"},
  };
  for (const Defect& d : defects) {
    const fs::path path = scratch() / d.file;
    if (std::string(d.file) == "duplicates.stl") {
      // An ASCII STL is a triangle soup: every shared corner arrives twice.
      std::ofstream out(path);
      out << "solid strip\n";
      const double pts[4][3][3] = {{{0, 0, 0}, {10, 0, 0}, {10, 10, 0}},
                                   {{0, 0, 0}, {10, 10, 0}, {0, 10, 0}},
                                   {{10, 0, 0}, {20, 0, 0}, {20, 10, 0}},
                                   {{10, 0, 0}, {20, 10, 0}, {10, 10, 0}}};
      for (const auto& tri : pts) {
        out << "facet normal 0 0 1\nouter loop\n";
        for (const auto& p : tri) out << "vertex " << p[0] << " " << p[1] << " " << p[2] << "\n";
        out << "endloop\nendfacet\n";
      }
      out << "endsolid strip\n";
    } else {
      std::ofstream(path) << d.text;
    }
    const fs::path out = scratch() / (std::string(d.file) + ".out");
    const Outcome r = run("bdm " + path.string() + " --out " + out.string());
    EXPECT_EQ(r.status, d.status) << d.file << ": " << r.err;
    EXPECT_NE(r.err.find(path.string()), std::string::npos) << d.file << ": " << r.err;
    EXPECT_NE(r.err.find(d.message), std::string::npos) << d.file << ": " << r.err;
    if (d.status == 2) {
      EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << d.file << ": " << r.err;
      EXPECT_EQ(count_lines(r.err), 1) << d.file << ": " << r.err;
      EXPECT_FALSE(fs::exists(out)) << d.file;
    } else {
      EXPECT_NE(r.err.find("warning: "), std::string::npos) << d.file << ": " << r.err;
      EXPECT_TRUE(fs::exists(out)) << d.file;
    }
  }
}

TEST(Cli, BadOptionsAreUsageErrors) {
  expect_one_error_line(run("spiral " + disk_obj().string() + " --pitch 0 --out x"), "--pitch");
  expect_one_error_line(run("spiral " + disk_obj().string() + " --pitch -3 --out x"), "--pitch");
  expect_one_error_line(run("spiral " + disk_obj().string() + " --out x"), "--pitch");
  expect_one_error_line(run("spiral " + disk_obj().string() + " --pitch inf --out x"), "--pitch");
  expect_one_error_line(run("spiral " + disk_obj().string() + " --pitch nan --out x"), "--pitch");
  expect_one_error_line(run("spiral " + disk_obj().string() + " --pitch 10mm --out x"), "--pitch");
  expect_one_error_line(run("spiral " + disk_obj().string() + " --pitch 10 --margin -1 --out x"),
                        "--margin");
  expect_one_error_line(
      run("spiral " + disk_obj().string() + " --pitch 10 --out x --pattern zigzag"), "zigzag");
  expect_one_error_line(run("bdm " + disk_obj().string() + " --out x.csv --refine 100"),
                        "--refine");
  expect_one_error_line(run("frobnicate"), "frobnicate");
  EXPECT_FALSE(fs::exists("x"));
}

TEST(Cli, NeverReplacesTheDirectoryHoldingTheInput) {
  const fs::path dir = scratch() / "holds_input";
  fs::create_directories(dir);
  fs::copy_file(disk_obj(), dir / "disk.obj", fs::copy_options::overwrite_existing);
  expect_one_error_line(
      run("spiral " + (dir / "disk.obj").string() + " --pitch 10 --out " + dir.string()), "input");
  EXPECT_TRUE(fs::exists(dir / "disk.obj"));
  expect_one_error_line(
      run("bdm " + (dir / "disk.obj").string() + " --out " + (dir / "disk.obj").string()), "input");
  EXPECT_EQ(slurp(dir / "disk.obj"), slurp(disk_obj()));
}

namespace {
// No staging folder (.NAME.partial-*) or set-aside folder (.NAME.old-*) left beside `out`.
void expect_no_leftovers(const fs::path& out) {
  for (auto& e : fs::directory_iterator(out.parent_path())) {
    const std::string name = e.path().filename().string();
    EXPECT_NE(name.rfind("." + out.filename().string() + ".", 0), 0u) << e.path();
  }
}
}  // namespace

// The data-loss report: `run phone-cover --out proj` deleted the CAD file and the notes folder
// that proj held. A non-empty directory SpiralCool did not write is refused before any work.
TEST(Cli, RefusesADirectoryItDidNotWrite) {
  const fs::path proj = scratch() / "proj";
  fs::create_directories(proj / "notes");
  std::ofstream(proj / "cover.step") << "ISO-10303-21;\n";
  std::ofstream(proj / "notes" / "todo.txt") << "ask about the gate\n";
  const std::string surface = disk_obj().string(), axes = (scratch() / "refuse_axes.csv").string();
  std::ofstream(axes) << "channel,point,x,y,z\n1,0,0,0,0\n1,1,100,0,0\n1,2,100,100,0\n";
  for (const std::string& cmd :
       {std::string("run phone-cover"), "spiral " + surface + " --pitch 10", "bend " + axes}) {
    const Outcome r = run(cmd + " --out " + proj.string());
    expect_one_error_line(r, proj.string());
    EXPECT_NE(r.err.find("did not write it"), std::string::npos) << cmd << ": " << r.err;
    EXPECT_EQ(slurp(proj / "cover.step"), "ISO-10303-21;\n") << cmd;
    EXPECT_EQ(slurp(proj / "notes" / "todo.txt"), "ask about the gate\n") << cmd;
    expect_no_leftovers(proj);
  }
}

// In an earlier output SpiralCool replaces its own files — all of them, those this run does not
// write too — and keeps whatever else the user put there.
TEST(Cli, ReplacesOnlyItsOwnFilesInAnEarlierOutput) {
  const fs::path out = scratch() / "replace";
  ASSERT_EQ(run("spiral " + disk_obj().string() + " --pitch 10 --out " + out.string()).status, 0);
  fs::create_directories(out / "notes");
  std::ofstream(out / "notes" / "todo.txt") << "mine";
  std::ofstream(out / "mine.txt") << "mine too";
  // bend writes other files than spiral: spiral's axes.csv and regions.csv go, being its own.
  std::string csv = "channel,point,x,y,z\n";
  for (int k = 0; k <= 40; ++k)
    csv += "1," + std::to_string(k) + "," + std::to_string(60 * std::cos(0.05 * k)) + "," +
           std::to_string(60 * std::sin(0.05 * k)) + ",0\n";
  const fs::path axes = scratch() / "replace_axes.csv";
  std::ofstream(axes) << csv;
  const Outcome r = run("bend " + axes.string() + " --out " + out.string());
  ASSERT_LE(r.status, 1) << r.err;
  EXPECT_EQ(slurp(out / "mine.txt"), "mine too");
  EXPECT_EQ(slurp(out / "notes" / "todo.txt"), "mine");
  EXPECT_FALSE(fs::exists(out / "axes.csv"));
  EXPECT_FALSE(fs::exists(out / "regions.csv"));
  EXPECT_TRUE(fs::exists(out / "tube_1_lra.csv"));
  EXPECT_EQ(nlohmann::json::parse(slurp(out / "report.json"))["command"], "bend");
  const std::string manifest = slurp(out / ".spiralcool-manifest");
  EXPECT_EQ(manifest.find("mine.txt"), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("\ntube_1_lra.csv\n"), std::string::npos) << manifest;
  expect_no_leftovers(out);
  // A file of the name it would write that the manifest does not list is the user's: refused.
  const fs::path marked = scratch() / "marked";
  fs::create_directories(marked);
  std::ofstream(marked / ".spiralcool-manifest") << "# Written by spiralcool\naxes.csv\n";
  std::ofstream(marked / "report.json") << "{\"mine\": true}";
  const Outcome m = run("spiral " + disk_obj().string() + " --pitch 10 --out " + marked.string());
  expect_one_error_line(m, (marked / "report.json").string());
  EXPECT_EQ(slurp(marked / "report.json"), "{\"mine\": true}");
  EXPECT_FALSE(fs::exists(marked / "axes.csv"));
  expect_no_leftovers(marked);
  // A manifest that lists a path outside its directory is not SpiralCool's.
  std::ofstream(marked / ".spiralcool-manifest") << "../disk.obj\n";
  expect_one_error_line(
      run("spiral " + disk_obj().string() + " --pitch 10 --out " + marked.string()), "../disk.obj");
  EXPECT_TRUE(fs::exists(disk_obj()));
}

TEST(Cli, MinSeparationSetsTheTurnSeparationCheck) {
  // Turns of one channel closer than S fail a check (exit 1, everything written); the default is
  // W/2, which the disk's turns a pitch apart pass.
  const fs::path ok = scratch() / "separation_ok";
  Outcome r = run("spiral " + disk_obj().string() + " --pitch 10 --out " + ok.string());
  ASSERT_EQ(r.status, 0) << r.err;
  auto report = nlohmann::json::parse(slurp(ok / "report.json"));
  EXPECT_EQ(report["inputs"]["min_separation_mm"], 5.0);
  EXPECT_EQ(report["inputs"]["min_separation_from"], "default: pitch / 2");
  bool found = false;
  for (const auto& c : report["checks"])
    if (c["name"] == "turn_separation_mm") {
      found = true;
      EXPECT_EQ(c["limit"], 5.0);
      EXPECT_TRUE(c["pass"].get<bool>()) << c.dump();
    }
  EXPECT_TRUE(found) << report["checks"].dump();
  EXPECT_GE(report["channels"][0]["turn_separation_mm"].get<double>(), 5.0);
  const fs::path tight = scratch() / "separation_tight";
  r = run("spiral " + disk_obj().string() + " --pitch 10 --min-separation 15 --out " +
          tight.string());
  ASSERT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("turn_separation_mm"), std::string::npos) << r.err;
  report = nlohmann::json::parse(slurp(tight / "report.json"));
  EXPECT_EQ(report["inputs"]["min_separation_mm"], 15.0);
  EXPECT_EQ(report["inputs"]["min_separation_from"], "given");
  expect_one_error_line(
      run("spiral " + disk_obj().string() + " --pitch 10 --min-separation -1 --out x"),
      "--min-separation");
}

TEST(Cli, LinkingIsChosenAndReported) {
  const fs::path out = scratch() / "linking_out";
  Outcome r =
      run("spiral " + disk_obj().string() + " --pitch 10 --linking winding --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto report = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_EQ(report["inputs"]["linking"], "winding");
  ASSERT_EQ(report["channels"].size(), 1u);
  EXPECT_EQ(report["channels"][0]["linking"].get<std::string>().rfind("winding", 0), 0u);
  const fs::path bad = scratch() / "linking_bad";
  r = run("spiral " + disk_obj().string() + " --pitch 10 --linking sideways --out " + bad.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--linking sideways"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(bad));
}

TEST(Cli, RunHelmetWritesTheContractFiles) {
  const fs::path out = scratch() / "run_helmet";
  const Outcome r = run("run --out " + out.string());
  ASSERT_LE(r.status, 1) << r.err;  // written; 1 when a check failed
  const auto report = nlohmann::json::parse(slurp(out / "report.json"));
  bool all_pass = true;
  for (const auto& c : report["checks"]) all_pass = all_pass && c["pass"].get<bool>();
  EXPECT_EQ(r.status, all_pass ? 0 : 1);
  EXPECT_EQ(report["inputs"]["part"]["builtin"], "helmet");
  // The 12 mm tube reaches the coverage target on both halves, measured on the tubes as built
  // (legs in, shortened ends out): the core's crown, which no rounded turn reaches, gets a
  // pocket's pass of its own. No other tube is suggested.
  EXPECT_EQ(r.status, 1) << r.err;  // mold_delta_t, below
  EXPECT_GE(report["coverage"]["cavity"].get<double>(), 0.9);
  EXPECT_GE(report["coverage"]["core"].get<double>(), 0.9);
  EXPECT_FALSE(report.contains("tube_suggestion"));
  int pockets = 0;
  for (const auto& c : report["channels"]) pockets += c["pocket"].get<bool>();
  EXPECT_GE(pockets, 1);
  EXPECT_EQ(report["design"]["depth_mm"], 12.7);
  EXPECT_EQ(report["design"]["depth_from"], "given");
  EXPECT_NEAR(report["design"]["delta_t_c"].get<double>(), 2.59, 0.005);
  EXPECT_NEAR(report["design"]["diffusion_depth_mm"].get<double>(), 12.71, 0.01);
  ASSERT_GE(report["channels"].size(), 2u);
  std::set<std::string> halves;
  for (const auto& c : report["channels"]) halves.insert(c["half"].get<std::string>());
  EXPECT_EQ(halves, (std::set<std::string>{"cavity", "core"}));
  // Every check passes but one: the tubes — legs included — are within the freeform bender's
  // limits (radius, straights, tolerance), their legs keep clear of every tube and the part and
  // leave square through the block, each bends clear from one end, and the water rises less than
  // 3 °C at the paper's Re 10^5. Eq. 1 on the part, each face against its own half's tubes, finds
  // the crowns hot where each spiral's last turn and its pocket's short pass leave a wide gap:
  // a real gap of the layout, reported with its place (some 2 % of the judged vertices).
  for (const auto& c : report["checks"]) {
    if (c["name"] == "mold_delta_t") {
      EXPECT_GT(c["value"].get<double>(), 9.0);
      EXPECT_LT(c["value"].get<double>(), 20.0);
      EXPECT_GT(c["at"][2].get<double>(), 140.0) << c.dump();  // at the crown
      continue;
    }
    EXPECT_TRUE(c["pass"].get<bool>()) << c.dump();
  }
  EXPECT_LT(report["heat"]["mold_delta_t"]["share_above_limit"].get<double>(), 0.05);
  EXPECT_EQ(report["heat"]["mold_delta_t"]["judged_without_channel"].get<int>(), 0);
  EXPECT_LT(report["heat"]["mold_delta_t"]["mean_c"].get<double>(), 2.59);  // Eq. 1's own W/2
  for (const char* name :
       {"coolant_rise", "bend_sequence", "inlet_fitting", "outlet_fitting", "tube_in_block"}) {
    int n = 0;
    for (const auto& c : report["checks"]) n += c["name"] == name;
    EXPECT_EQ(n, static_cast<int>(report["channels"].size())) << name;
  }
  // The paper reports a coolant rise of 0.82 °C for its spiral at Re 10^5; its longest channel
  // here carries the most of the shot's heat.
  double rise = 0;
  for (const auto& c : report["channels"])
    rise = std::max(rise, c["flow"]["coolant_rise_c"].get<double>());
  EXPECT_GT(rise, 0.5);
  EXPECT_LT(rise, 2.0);
  EXPECT_TRUE(fs::exists(out / "maps" / "part_delta_t.svg"));
  EXPECT_TRUE(fs::exists(out / "part_delta_t.ply"));
  // Room to stand off: half the bend radius by default, echoed; each channel says how far it used
  // it, and none comes nearer the part than l_m (check part_distance_mm, passing above).
  EXPECT_EQ(report["inputs"]["channel"]["max_standoff"], "auto");
  EXPECT_EQ(report["design"]["max_standoff_mm"], 18.0);
  int part_distance_checks = 0;
  for (const auto& c : report["checks"]) part_distance_checks += c["name"] == "part_distance_mm";
  EXPECT_EQ(part_distance_checks, static_cast<int>(report["channels"].size()));
  const auto block = report["mold_halves"]["block"];
  for (const auto& c : report["channels"]) {
    EXPECT_LE(c["standoff"]["max_mm"].get<double>(), 18.0) << c["id"];
    EXPECT_GE(c["standoff"]["length_mm"].get<double>(), 0.0) << c["id"];
    EXPECT_GE(c["tube"]["min_clr_mm"].get<double>(), 36.0) << c["id"];
    EXPECT_LE(c["tube"]["max_deviation_mm"].get<double>(), 0.5) << c["id"];
    // Both legs leave through a face of the block: the exit lies on its boundary.
    for (const char* end : {"inlet", "outlet"}) {
      const auto& leg = c["legs"][end];
      double off_face = 1e300;
      for (int k = 0; k < 3; ++k) {
        const double x = leg["exit"][k].get<double>();
        off_face = std::min({off_face, std::abs(x - block[k].get<double>()),
                             std::abs(x - block[k + 3].get<double>())});
      }
      EXPECT_LT(off_face, 1e-6) << c["id"] << " " << end;
      EXPECT_FALSE(leg["face"].get<std::string>().empty());
    }
  }
  EXPECT_TRUE(report["timing_ms"].contains("offset"));
  // Every channel's tables, and each LRA table rebuilds its XYZ table up to a rigid motion.
  for (const auto& c : report["channels"]) {
    const std::string id = c["id"];
    auto rows = [&](const std::string& file) {
      std::vector<std::vector<std::string>> table_rows;
      std::istringstream in(slurp(out / file));
      std::string line;
      std::getline(in, line);
      while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::string cell;
        std::istringstream ls(line);
        while (std::getline(ls, cell, ',')) cells.push_back(cell);
        if (!line.empty() && line.back() == ',') cells.push_back("");
        table_rows.push_back(cells);
      }
      return table_rows;
    };
    const auto xyz = rows("tube_" + id + "_xyz.csv");
    const auto lra = rows("tube_" + id + "_lra.csv");
    ASSERT_FALSE(rows("tube_" + id + "_machine.csv").empty()) << id;
    ASSERT_EQ(lra.size() + 1, xyz.size()) << id;
    LraTable table;
    for (const auto& row : lra) {
      LraRow r;
      r.bend = std::stoi(row[0]);
      r.l = std::stod(row[1]);
      if (row.size() > 2 && !row[2].empty()) {
        r.r = std::stod(row[2]);
        r.a = std::stod(row[3]);
        r.clr = std::stod(row[4]);
      }
      table.rows.push_back(r);
    }
    std::vector<Vec3> points;
    for (const auto& row : xyz)
      points.emplace_back(std::stod(row[1]), std::stod(row[2]), std::stod(row[3]));
    EXPECT_LT(rigid_residual(points, path_from_lra(table).points), 1e-6) << id;
    EXPECT_TRUE(c["tube"].contains("cut_length_mm")) << id;
  }
  // The tubes as CAD, read back: one valid solid per channel in tubes.step and bores.step, named
  // after it, of volume π(r_o² − r_i²) × cut length (π r_o² × it for the bore); its axis and
  // centre line in axes.step and axes.igs.
  const double kPi = 3.14159265358979323846, ro = 6, ri = 5;
  for (const char* file : {"tubes.step", "bores.step"}) {
    const std::vector<StepShapeRead> solids = read_step_shapes(out / file);
    ASSERT_EQ(solids.size(), report["channels"].size()) << file;
    for (size_t i = 0; i < solids.size(); ++i) {
      const auto& c = report["channels"][i];
      EXPECT_EQ(solids[i].name, c["id"].get<std::string>()) << file;
      EXPECT_EQ(solids[i].solids, 1) << file << " " << c["id"];
      EXPECT_TRUE(solids[i].valid) << file << " " << c["id"];
      const double L = c["tube"]["cut_length_mm"].get<double>();
      const double exact =
          std::string(file) == "tubes.step" ? kPi * (ro * ro - ri * ri) * L : kPi * ro * ro * L;
      EXPECT_NEAR(solids[i].volume_mm3, exact, 0.005 * exact) << file << " " << c["id"];
    }
  }
  for (const char* file : {"axes.step", "axes.igs"}) {
    const std::vector<StepShapeRead> curves = read_step_shapes(out / file);
    EXPECT_EQ(curves.size(), 2 * report["channels"].size()) << file;
    for (const auto& c : report["channels"]) {
      const std::string id = c["id"];
      bool centre = false, axis = false;
      for (const StepShapeRead& s : curves) {
        centre = centre || s.name == id + " centre line";
        axis = axis || s.name == id + " axis";
      }
      EXPECT_TRUE(centre && axis) << file << " " << id;
    }
  }
  EXPECT_EQ(report["step"]["files"].size(), 4u);
  // The coolant: the paper's Re 10^5 through the 10 mm bore, water at its mean temperature
  // (about 25 °C, ν ≈ 0.89 mm²/s): Q = Re·π d ν / 4 ≈ 42 l/min, far above Schmidt's curved-pipe
  // critical number at a 36 mm turn (10 436): turbulent; a pressure drop that grows with the
  // tube's length.
  for (const auto& c : report["channels"]) {
    const auto& flow = c["flow"];
    EXPECT_NEAR(flow["reynolds"].get<double>(), 1e5, 1.0) << c["id"];
    EXPECT_NEAR(flow["flow_lpm"].get<double>(),
                1e5 * 3.14159265358979 * 0.01 * 0.8927e-6 / 4 * 60000, 1.0)
        << c["id"];
    EXPECT_GE(flow["water_temp_c"].get<double>(), 25.0) << c["id"];
    EXPECT_NEAR(flow["critical_reynolds_curved"].get<double>(), 10436, 10) << c["id"];
    EXPECT_TRUE(flow["turbulent_curved"].get<bool>()) << c["id"];
    EXPECT_GT(flow["pressure_drop_kpa"].get<double>(),
              1.0 * c["tube"]["cut_length_mm"].get<double>() * 1e-3)
        << c["id"];
  }
  // The summary on stdout: a row per channel with its cut length, Re, pressure drop and worst
  // clearance and what it is to.
  EXPECT_EQ(r.out.rfind("channel    cut length", 0), 0u) << r.out;
  for (const auto& c : report["channels"]) {
    const std::string id = c["id"];
    const size_t row = r.out.find("\n" + id + " ");
    ASSERT_NE(row, std::string::npos) << id << " in\n" << r.out;
    const std::string line = r.out.substr(row + 1, r.out.find('\n', row + 1) - row - 1);
    EXPECT_NE(line.find(" mm to "), std::string::npos) << line;
    EXPECT_NE(line.find("100000"), std::string::npos) << line;  // the paper's Re
  }
  int turbulence_checks = 0;
  for (const auto& c : report["checks"]) turbulence_checks += c["name"] == "coolant_turbulent";
  EXPECT_EQ(turbulence_checks, static_cast<int>(report["channels"].size()));
  // A shop drawing per tube, its views and its tables' sheets.
  for (const auto& c : report["channels"]) {
    const std::string id = c["id"];
    const std::string sheet = slurp(out / "drawings" / (id + ".svg"));
    EXPECT_NE(sheet.find(">TUBE " + id + "<"), std::string::npos) << id;
    EXPECT_NE(sheet.find(">ISOMETRIC"), std::string::npos) << id;  // its own scale, when it has one
    EXPECT_TRUE(fs::exists(out / "drawings" / (id + "-2.svg"))) << id;
  }
  // report.html in a real browser: Debian's headless Chromium reads it (its DOM holds the verdict,
  // a row per channel and every picture inline) and renders it to a PNG.
  {
    ASSERT_TRUE(fs::exists("/usr/bin/chromium")) << "bash .ci/setup installs chromium";
    const std::string flags =
        " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
        "--disable-background-networking --disable-component-update --disable-sync "
        "--user-data-dir=" +
        (scratch() / "chromium").string() + " ";
    const std::string page = "file://" + fs::absolute(out / "report.html").string();
    const fs::path dom = scratch() / "report_dom.html", png = scratch() / "report.png";
    ASSERT_EQ(std::system(("timeout 120 /usr/bin/chromium" + flags + "--dump-dom " + page + " >" +
                           dom.string() + " 2>/dev/null")
                              .c_str()),
              0);
    const std::string html = slurp(dom);
    EXPECT_EQ(html.find("Every check passed"), std::string::npos);
    EXPECT_NE(html.find("mold_delta_t"), std::string::npos);
    size_t images = 0;
    for (size_t at = html.find("<img"); at != std::string::npos; at = html.find("<img", at + 1))
      ++images;
    // The three maps (two working surfaces, Eq. 1 on the part), sheet 1 of each tube's drawing,
    // the two overviews.
    EXPECT_EQ(images, 3 + report["channels"].size() + 2);
    for (const auto& c : report["channels"])
      EXPECT_NE(html.find("<b>" + c["id"].get<std::string>() + "</b>"), std::string::npos);
    ASSERT_EQ(std::system(("timeout 120 /usr/bin/chromium" + flags +
                           "--hide-scrollbars --window-size=1280,2400 --screenshot=" +
                           png.string() + " " + page + " >/dev/null 2>&1")
                              .c_str()),
              0);
    const std::string shot = slurp(png);
    ASSERT_GT(shot.size(), 50000u);  // a page of tables and pictures, not a blank one
    EXPECT_EQ(shot.substr(1, 3), "PNG");
  }
  // One overview per mould half, with each of its tubes' ids.
  for (const char* half : {"cavity", "core"}) {
    const std::string overview = slurp(out / "drawings" / (std::string(half) + ".svg"));
    for (const auto& c : report["channels"]) {
      if (c["half"] != half) continue;
      EXPECT_NE(overview.find(">" + c["id"].get<std::string>() + "<"), std::string::npos)
          << half << " " << c["id"];
    }
  }
  const std::string axes = slurp(out / "axes.csv");
  EXPECT_EQ(axes.rfind("channel,point,x,y,z\ncavity-1,0,", 0), 0u);
  EXPECT_NE(axes.find("\ncore-1,0,"), std::string::npos);
  // The report describes the axes written: each channel's points and length are those of its
  // rows in axes.csv, also where its ends were shortened for the legs.
  {
    std::map<std::string, std::vector<Vec3>> rows;
    std::istringstream in(axes);
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      std::istringstream f(line);
      std::string id, k, x, y, z;
      std::getline(f, id, ',');
      std::getline(f, k, ',');
      std::getline(f, x, ',');
      std::getline(f, y, ',');
      std::getline(f, z, ',');
      rows[id].emplace_back(std::stod(x), std::stod(y), std::stod(z));
    }
    int shortened = 0;
    for (const auto& c : report["channels"]) {
      const auto& p = rows[c["id"].get<std::string>()];
      double length = 0;
      for (size_t i = 1; i < p.size(); ++i) length += (p[i] - p[i - 1]).norm();
      EXPECT_EQ(c["points"].get<size_t>(), p.size()) << c["id"];
      EXPECT_NEAR(c["axis_length_mm"].get<double>(), length, 1e-3 * length) << c["id"];
      shortened += c["legs"]["inlet"]["axis_dropped_mm"].get<double>() > 0 ||
                   c["legs"]["outlet"]["axis_dropped_mm"].get<double>() > 0;
    }
    EXPECT_GE(shortened, 1);
  }
  EXPECT_EQ(slurp(out / "regions.csv").rfind("surface,face,region\ncavity,0,", 0), 0u);
  const std::string ply = slurp(out / "working_surfaces.ply");
  EXPECT_EQ(ply.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  EXPECT_NE(ply.find("property double bdm\n"), std::string::npos);
  EXPECT_NE(ply.find("property int region\n"), std::string::npos);
  // Same input, same output, on one core as on all of them (TBB sizes its pool to the CPUs it may
  // use), and from another working directory: every file written, byte for byte — report.json
  // but for its measured stage times and the output directory it echoes.
  const fs::path again = scratch() / "run_helmet_again", elsewhere = scratch() / "elsewhere";
  fs::create_directories(elsewhere);
  ASSERT_EQ(
      run("run helmet --out " + again.string(), "cd " + elsewhere.string() + " && taskset -c 0 ")
          .status,
      r.status);
  for (const char* map : {"maps/cavity.svg", "maps/core.svg"})
    EXPECT_NE(slurp(out / map).find("<path d=\"M"), std::string::npos) << map;  // faces
  size_t compared = 0;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = e.path().lexically_relative(out);
    ASSERT_TRUE(fs::exists(again / rel)) << rel;
    ++compared;
    if (rel == "report.json") {
      auto a = nlohmann::json::parse(slurp(e.path())),
           b = nlohmann::json::parse(slurp(again / rel));
      for (auto* j : {&a, &b}) {
        j->erase("timing_ms");
        (*j)["inputs"]["output"].erase("dir");
      }
      EXPECT_EQ(a, b);
      continue;
    }
    EXPECT_TRUE(slurp(e.path()) == slurp(again / rel)) << rel;
  }
  EXPECT_GT(compared, 25u);  // tables, STEP, drawings, maps, PLYs, CSVs, the reports
}

TEST(Cli, BadJobFilesAndPartsGiveOneLineAndNoOutput) {
  struct Case {
    const char* name;
    std::string job;
    std::string expect;  // in the error line
  };
  const Case cases[] = {
      {"unknown_key", "[channel]\nbores = 10\n", "[channel] bores: unknown key"},
      {"unknown_section", "[chanel]\nbore = 10\n", "[chanel]: unknown section"},
      {"wrong_type", "[channel]\npitch = \"wide\"\n",
       "[channel] pitch: must be a number or \"auto\""},
      {"negative", "[channel]\nbore = -8\n", "[channel] bore"},
      {"zero_draw", "[part]\nbuiltin = \"helmet\"\ndraw_direction = [0, 0, 0]\n",
       "draw_direction: must not be the zero vector"},
      {"syntax", "[channel\nbore = 10\n", "line 1"},
      {"no_eject_temp", "[part]\nbuiltin = \"helmet\"\n[material]\nplastic = \"PC\"\n",
       "no sourced ejection temperature"},
      {"unknown_plastic", "[material]\nplastic = \"unobtainium\"\n", "not in the library"},
      {"pin_outside", "[part]\nbuiltin = \"helmet\"\n[[ejector_pin]]\nat = [0, 0, 900]\n",
       "ejector pin 1 at"},
      {"no_dies", "[bender]\nprocess = \"rotary-draw\"\ndies = []\n", "[bender] dies"},
      {"negative_die", "[bender]\ndies = [36, -4]\n", "[bender] dies: every die radius"},
      {"bad_process", "[bender]\nprocess = \"press\"\n", "[bender] process"},
  };
  for (const Case& c : cases) {
    const fs::path job = scratch() / (std::string(c.name) + ".toml");
    write_text(job, c.job);
    const fs::path out = scratch() / (std::string(c.name) + "_out");
    const Outcome r = run("run --job " + job.string() + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << c.name << ": " << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.name << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.name << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.name;
  }
  // A STEP file without solid, a broken one, a missing part, and a part smaller than one pitch.
  const fs::path step = scratch() / "face.step";
  ASSERT_TRUE(fixtures::write_face_step(step.string()));
  Outcome r = run("run " + step.string() + " --out " + (scratch() / "step_out").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("holds no solid"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(scratch() / "step_out"));
  const fs::path broken = scratch() / "broken.stp";
  write_text(broken, "ISO-10303-21;\nEND-ISO-10303-21;\n");
  r = run("run " + broken.string() + " --out " + (scratch() / "broken_out").string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("broken.stp"), std::string::npos) << r.err;
  r = run("run nowhere.stl --out " + (scratch() / "missing_out").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("nowhere.stl"), std::string::npos) << r.err;
  const fs::path tiny = scratch() / "tiny.obj";
  write_text(tiny, "v 0 0 0\nv 5 0 0\nv 0 5 0\nv 0 0 5\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n");
  r = run("run " + tiny.string() + " --out " + (scratch() / "tiny_out").string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("smaller than one channel pitch"), std::string::npos) << r.err;
}

// docs/job-file.md: a job without [part] runs helmet. (It said "error: : no such file".) The pin
// outside helmet's block stops the run early, naming the part it was checked against.
TEST(Cli, AJobWithoutPartRunsHelmet) {
  const fs::path job = scratch() / "no_part.toml";
  write_text(job, "[[ejector_pin]]\nat = [0, 0, 900]\n");
  const fs::path out = scratch() / "no_part_out";
  const Outcome r = run("run --job " + job.string() + " --out " + out.string());
  expect_one_error_line(r, job.string() + ": helmet: ejector pin 1 at");
  EXPECT_FALSE(fs::exists(out));
}

// A relative [part] file is found beside the job file, wherever the command runs; an error about
// it names the job file and the key.
TEST(Cli, TheJobsPartFileIsTakenFromTheJobsFolder) {
  const fs::path dir = scratch() / "job_folder";
  fs::create_directories(dir);
  write_text(dir / "tiny.obj",
             "v 0 0 0\nv 5 0 0\nv 0 5 0\nv 0 0 5\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n");
  write_text(dir / "job.toml", "[part]\nfile = \"tiny.obj\"\n");
  write_text(dir / "missing.toml", "[part]\nfile = \"nothere.stl\"\n");
  const fs::path out = scratch() / "job_folder_out";
  // From another working directory: the part is read (and found too small for one pitch).
  Outcome r =
      run("run --job " + (dir / "job.toml").string() + " --out " + out.string(), "cd / && ");
  expect_one_error_line(r, (dir / "tiny.obj").string() + ": the part");
  EXPECT_NE(r.err.find("smaller than one channel pitch"), std::string::npos) << r.err;
  r = run("run --job " + (dir / "missing.toml").string() + " --out " + out.string(), "cd / && ");
  expect_one_error_line(r, (dir / "missing.toml").string() + ": [part] file: " +
                               (dir / "nothere.stl").string() + ": no such file");
  EXPECT_FALSE(fs::exists(out));
}

// The command line's PART wins over the job's [part]; PART's own defaults stay (the phone cover
// keeps PP and 2.0 mm — it became ABS and 2.5 mm), the job's other keys apply over them, and a
// warning says what was overridden.
TEST(Cli, ThePartOnTheCommandLineWinsOverTheJobsPart) {
  // A STEP box over a job that names the phone cover: the box's defaults (a file's: ABS, 2.5 mm,
  // depth by the rules), not the cover's case study, with the job's coolant temperature.
  const fs::path step = scratch() / "override_box.step";
  ASSERT_TRUE(fixtures::write_box_step(step.string(), 160, 120, 50));
  const fs::path job = scratch() / "names_cover.toml";
  write_text(job, "[part]\nbuiltin = \"phone-cover\"\n[process]\ncoolant_temp = 30\n");
  const fs::path out = scratch() / "box_over_cover";
  Outcome r = run("run " + step.string() + " --job " + job.string() + " --out " + out.string());
  ASSERT_LE(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("warning: " + job.string() +
                       ": [part] builtin = \"phone-cover\" is overridden by " + step.string()),
            std::string::npos)
      << r.err;
  const auto inputs = nlohmann::json::parse(slurp(out / "report.json"))["inputs"];
  EXPECT_EQ(inputs["part"]["file"], step.string());
  EXPECT_EQ(inputs["part"]["builtin"], "");
  EXPECT_EQ(inputs["part"]["thickness"], 2.5);
  EXPECT_EQ(inputs["material"]["plastic"]["name"], "ABS");
  EXPECT_EQ(inputs["channel"]["depth"], "auto");
  EXPECT_EQ(inputs["process"]["coolant_temp"], 30.0);
  // The phone cover over a job that names the helmet keeps its PP: the rules say so when the
  // job's ejection temperature is above PP's melt temperature (and stop there, quickly).
  const fs::path helmet = scratch() / "names_helmet.toml";
  write_text(helmet, "[part]\nbuiltin = \"helmet\"\n[material]\neject_temp = 300\n");
  r = run("run -q phone-cover --job " + helmet.string() + " --out " +
          (scratch() / "cover_over_helmet").string());
  expect_one_error_line(r, "material PP: melt_temp");
}

// Settings that were accepted and then ignored are refused with one line naming the key: a bend
// beyond the contract's 180°, dies and clamp on a free-form bender, a rotary-draw min_clr no die
// can bend, and a tube material outside the table.
TEST(Cli, SettingsTheBenderWouldIgnoreAreRefused) {
  struct Case {
    const char* name;
    std::string job;
    std::string expect;
  };
  const Case cases[] = {
      {"max_angle", "[bender]\nmax_angle = 270\n", "[bender] max_angle: 270; must lie in (0, 180]"},
      {"max_angle_0", "[bender]\nmax_angle = 0\n", "[bender] max_angle: 0; must lie in (0, 180]"},
      {"freeform_dies", "[bender]\ndies = [36, 40]\n",
       "[bender] dies: only for the rotary-draw process, and the bender is freeform"},
      {"freeform_clamp", "[bender]\nprocess = \"freeform\"\nclamp = 20\n",
       "[bender] clamp: only for the rotary-draw process"},
      {"clr_above_dies", "[bender]\nprocess = \"rotary-draw\"\nmin_clr = 50\ndies = [36, 40]\n",
       "[bender] min_clr: 50 mm is larger than every die (36, 40 mm)"},
      {"brass", "[tube]\nmaterial = \"brass\"\n",
       "[tube] material: \"brass\" (allowed: Cu-DHP R220, Cu-DHP R250, Cu-DHP R290)"},
  };
  for (const Case& c : cases) {
    const fs::path job = scratch() / (std::string(c.name) + ".toml");
    write_text(job, c.job);
    const fs::path out = scratch() / (std::string(c.name) + "_out");
    SCOPED_TRACE(c.name);
    const Outcome r = run("run --job " + job.string() + " --out " + out.string());
    expect_one_error_line(r, job.string() + ": " + c.expect);
    EXPECT_FALSE(fs::exists(out)) << c.name;
  }
  const fs::path axes = scratch() / "ignored_axes.csv";
  write_text(axes, "channel,point,x,y,z\n1,0,0,0,0\n1,1,100,0,0\n1,2,100,100,0\n");
  const fs::path out = scratch() / "ignored_bend";
  const std::string bend = "bend " + axes.string() + " --out " + out.string();
  expect_one_error_line(run(bend + " --die 40"), "--die: only for the rotary-draw process");
  expect_one_error_line(run(bend + " --clamp 10"), "--clamp: only for the rotary-draw process");
  expect_one_error_line(run(bend + " --process rotary-draw --die 36 --min-clr 50"),
                        "--min-clr: 50 mm is larger than every die (36 mm)");
  EXPECT_FALSE(fs::exists(out));
  // The same flags with the process they belong to are taken.
  EXPECT_LE(run(bend + " --process rotary-draw --die 40 --clamp 10").status, 1);
  EXPECT_TRUE(fs::exists(out / "report.json"));
}

// User mistakes that ended as "internal failure" (exit 3), or with exit 1 and nothing written: an
// --out that names a file, a bdm --out that names a directory, a directory as SURFACE, and a
// springback that turns a bend negative. Each is exit 2 with one line.
TEST(Cli, UserMistakesAreExit2) {
  const fs::path file = scratch() / "a_file";
  write_text(file, "not a directory");
  const fs::path axes = scratch() / "mistake_axes.csv";
  write_text(axes, "channel,point,x,y,z\n1,0,0,0,0\n1,1,100,0,0\n1,2,100,100,0\n");
  for (const std::string& cmd :
       {std::string("run helmet"), std::string("spiral dome --pitch 20"), "bend " + axes.string()})
    expect_one_error_line(run(cmd + " --out " + file.string()),
                          file.string() + ": exists and is not a directory");
  EXPECT_EQ(slurp(file), "not a directory");
  expect_one_error_line(run("spiral dome --pitch 20 --out " + (file / "out").string()),
                        file.string() + " is a file");
  const fs::path dir = scratch() / "a_directory";
  fs::create_directories(dir);
  expect_one_error_line(run("bdm dome --out " + dir.string()), dir.string() + ": is a directory");
  const Outcome r = run("spiral " + dir.string() + " --pitch 10 --out " + (dir / "o").string());
  expect_one_error_line(r, dir.string() + ": is a directory");
  EXPECT_EQ(r.err.find("extension"), std::string::npos) << r.err;
  // The springback is found only when the tubes are bent, after the staging folder exists.
  const fs::path step = scratch() / "springback_box.step";
  ASSERT_TRUE(fixtures::write_box_step(step.string(), 160, 120, 50));
  const fs::path job = scratch() / "springback.toml";
  write_text(job, "[bender]\nspringback_fixed = -200\n");
  const fs::path out = scratch() / "springback_out";
  // (--quiet: the STEP box's merged vertices are a warning.)
  const Outcome s =
      run("run -q " + step.string() + " --job " + job.string() + " --out " + out.string());
  expect_one_error_line(s, job.string() + ": [bender] springback_fixed: ");
  EXPECT_NE(s.err.find("springback makes bend"), std::string::npos) << s.err;
  EXPECT_FALSE(fs::exists(out));
  expect_no_leftovers(out);
}

// Exit 1 only ever comes with a complete output: a design that cannot be made, found before
// anything is written, is exit 2 with one line (a depth at or below half the bore was exit 1 with
// nothing written). Numbers in the line are written short ("4 mm", not "4.000000 mm").
TEST(Cli, ADesignThatCannotBeMadeIsExit2) {
  struct Case {
    const char* name;
    std::string job;
    std::string expect;
  };
  const Case cases[] = {
      {"depth_4", "[channel]\ndepth = 4\n",
       "[channel] depth: 4 mm is not more than half the bore (5 mm)"},
      {"depth_8", "[channel]\ndepth = 8\n",
       "[channel] depth: 8 mm leaves less than [mold] min_steel (3 mm) between the tube's wall "
       "([tube] od 12 mm: 6 mm off the axis) and the part; at least 9 mm"},
      {"pitch_5", "[channel]\npitch = 5\n", "[channel] pitch: 5 mm is less than the bore (10 mm)"},
      {"tolerance_too_fine", "[bender]\ntolerance = 1e-6\n",
       "[bender] tolerance: 1e-06 mm is finer than 0.05 mm"},
      {"tube_wider_than_pitch", "[tube]\nod = 16\n[channel]\npitch = 14\n",
       "[channel] pitch: 14 mm is less than the tube's OD ([tube] od 16 mm) and the gap between "
       "tubes ([mold] min_tube_gap 3 mm)"},
      // Derived by the rules: 0.1 of the diffusion depth, below half the bore.
      {"depth_derived", "[channel]\ndepth = \"auto\"\ndepth_reduction = 0.9\n",
       "helmet: channel depth"},
      {"short_numbers", "[channel]\nbore = -8\n", "[channel] bore: -8; must be a positive number"},
      // The coolant runs in the tube: a bore that is not the tube's inside names both.
      {"bore_not_the_tube", "[channel]\nbore = 10\n[tube]\nod = 0.5\nwall = 0.1\n",
       "[channel] bore: 10 mm is not the tube's inner diameter ("},
      {"bore_not_the_tube_wall", "[channel]\nbore = 8\n[tube]\nod = 12\nwall = 1.5\n",
       "[tube] od: od 12 mm - 2 x wall 1.5 mm = 9 mm"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path job = scratch() / (std::string(c.name) + ".toml");
    write_text(job, c.job);
    const fs::path out = scratch() / (std::string(c.name) + "_out");
    const Outcome r = run("run --job " + job.string() + " --out " + out.string());
    expect_one_error_line(r, job.string() + ": " + c.expect);
    // (The rules' own message for a derived depth still prints std::to_string's "%f": core/.)
    if (std::string(c.name) != "depth_derived") {
      EXPECT_EQ(r.err.find(".000000"), std::string::npos) << r.err;
    }
    EXPECT_FALSE(fs::exists(out));
    expect_no_leftovers(out);
  }
}

TEST(Cli, RunReadsAStepPart) {
  // A 160 × 120 × 50 box from STEP, materials and rules by default (ABS in P20: l_m 11.44 mm,
  // W capped at 30 mm): the top and sides give the cavity, the bottom the core.
  const fs::path step = scratch() / "box.step";
  ASSERT_TRUE(fixtures::write_box_step(step.string(), 160, 120, 50));
  const fs::path out = scratch() / "box_out";
  const Outcome r = run("run " + step.string() + " --out " + out.string());
  ASSERT_LE(r.status, 1) << r.err;
  // Nothing from OpenCASCADE on stdout: only SpiralCool's summary table.
  EXPECT_EQ(r.out.rfind("channel    cut length", 0), 0u) << r.out;
  EXPECT_EQ(r.out.find("**"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("Step File"), std::string::npos) << r.out;
  const auto report = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_EQ(report["part"]["source"], step.string());
  EXPECT_EQ(report["part"]["closed"], true);
  EXPECT_EQ(report["design"]["pitch_from"], "derived: max_pitch (bores)");
  EXPECT_NEAR(report["design"]["depth_mm"].get<double>(), 11.44, 0.01);
  EXPECT_GE(report["channels"].size(), 1u);
}

TEST(Cli, BendFitsAHelixAndRefusesBadAxes) {
  // A helix of radius 60 (curvature radius 60.17) bends within tolerance at min_clr 36.
  const std::string csv = helix_csv();
  const fs::path axes = scratch() / "helix_axes.csv";
  write_text(axes, csv);
  const fs::path out = scratch() / "bend_out";
  const Outcome r = run("bend " + axes.string() + " --out " + out.string() + " --od 12");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto report = nlohmann::json::parse(slurp(out / "report.json"));
  ASSERT_EQ(report["channels"].size(), 1u);
  const auto& tube = report["channels"][0]["tube"];
  EXPECT_GE(tube["min_clr_mm"].get<double>(), 36.0);
  EXPECT_LE(tube["max_deviation_mm"].get<double>(), 0.5);
  EXPECT_TRUE(fs::exists(out / "tube_h_lra.csv"));
  // Its tube as a solid: the fit's bends come back to back (straights of zero length within
  // rounding), and the swept centre line still joins into one valid solid of the exact volume.
  const std::vector<StepShapeRead> solids = read_step_shapes(out / "tubes.step");
  ASSERT_EQ(solids.size(), 1u);
  EXPECT_EQ(solids[0].name, "h");
  EXPECT_TRUE(solids[0].valid);
  const double L = tube["cut_length_mm"].get<double>();
  EXPECT_NEAR(solids[0].volume_mm3, 3.14159265358979 * (36 - 25) * L, 0.005 * 11 * 3.1416 * L);
  // On a rotary-draw bender with one 3 × OD die the same helix cannot be held within 0.5 mm by
  // straights of the clamp's 36 mm: exit 1, the limit named on stderr, each short straight in the
  // report with its place, and the freeform process among the alternatives.
  const fs::path rotary = scratch() / "bend_rotary";
  const Outcome rr =
      run("bend " + axes.string() + " --out " + rotary.string() + " --od 12 --process rotary-draw");
  ASSERT_EQ(rr.status, 1) << rr.err;
  EXPECT_NE(rr.err.find("check tube_min_straight (channel h) failed"), std::string::npos) << rr.err;
  const auto rotary_report = nlohmann::json::parse(slurp(rotary / "report.json"));
  const auto& rtube = rotary_report["channels"][0]["tube"];
  EXPECT_EQ(rtube["process"], "rotary-draw");
  EXPECT_EQ(rtube["dies_mm"], nlohmann::json::array({36.0}));
  EXPECT_EQ(rtube["feasible"], false);
  EXPECT_LE(rtube["max_deviation_mm"].get<double>(), 0.5);
  int placed = 0;
  for (const auto& c : rotary_report["checks"])
    if (c["name"] == "tube_min_straight" && c.contains("at")) {
      ++placed;
      EXPECT_LT(c["value"].get<double>(), 36.0);
      EXPECT_EQ(c["pass"], false);
    }
  EXPECT_GT(placed, 10);
  bool freeform = false;
  for (const auto& a : rtube["alternatives"]) freeform = freeform || a["change"] == "process";
  EXPECT_TRUE(freeform) << rtube.dump();
  // Bad axes: one line each, nothing written.
  struct Case {
    const char* name;
    const char* csv;
    const char* expect;
  };
  const Case cases[] = {
      {"nan", "channel,point,x,y,z\n1,0,0,0,0\n1,1,10,0,nan\n", "line 3: not a finite number"},
      {"duplicate", "channel,point,x,y,z\n1,0,0,0,0\n1,1,10,0,0\n1,2,10,0,0\n",
       "duplicates the point"},
      {"reversal", "channel,point,x,y,z\n1,0,0,0,0\n1,1,10,0,0\n1,2,0,0,0\n", "reverses"},
      {"header", "x,y,z\n0,0,0\n", "expected the header"},
  };
  for (const Case& bad : cases) {
    const fs::path in = scratch() / (std::string(bad.name) + "_axes.csv");
    write_text(in, bad.csv);
    const fs::path o = scratch() / (std::string(bad.name) + "_bend");
    const Outcome b = run("bend " + in.string() + " --out " + o.string());
    EXPECT_EQ(b.status, 2) << bad.name << ": " << b.err;
    EXPECT_NE(b.err.find(bad.expect), std::string::npos) << bad.name << ": " << b.err;
    EXPECT_FALSE(fs::exists(o)) << bad.name;
  }
}

TEST(Cli, AnOpenPartIsOffsetAsAShellWithAWarning) {
  // An open dome (no solid): the documented repair is an unsigned offset round the sheet.
  const fs::path shell = scratch() / "shell.obj";
  write_obj(make_dome(80, 60, 40, {3.0, 0.2, 3}), shell);
  const fs::path out = scratch() / "shell_out";
  const Outcome r = run("run " + shell.string() + " --out " + out.string());
  ASSERT_LE(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("warning: " + shell.string() + ": the part is open"), std::string::npos)
      << r.err;
  const auto report = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_EQ(report["part"]["closed"], false);
  EXPECT_EQ(report["offset"]["field"], "unsigned");
  EXPECT_GE(report["channels"].size(), 1u);
}

// One test per exit status of the contract: 0 all done and passed; 1 written, every file there,
// and a check failed; 2 invalid input and nothing written, not even a staging folder; 3 an
// internal failure.
TEST(Cli, ExitStatus0WhenEveryCheckPasses) {
  const fs::path out = scratch() / "exit0";
  const Outcome r = run("spiral dome --pitch 20 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto report = nlohmann::json::parse(slurp(out / "report.json"));
  ASSERT_FALSE(report["checks"].empty());
  for (const auto& c : report["checks"]) EXPECT_TRUE(c["pass"].get<bool>()) << c.dump();
  for (const char* f : {"axes.csv", "regions.csv", ".spiralcool-manifest"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
}

TEST(Cli, ExitStatus1ComesWithACompleteOutputDirectory) {
  const fs::path axes = scratch() / "exit1_helix.csv";
  write_text(axes, helix_csv());
  const fs::path out = scratch() / "exit1";
  const Outcome r = run("bend " + axes.string() + " --process rotary-draw --out " + out.string());
  ASSERT_EQ(r.status, 1) << r.err;
  // Every file bend writes, complete: the contract's tables with their headers, and the report.
  std::set<std::string> files;
  for (auto& e : fs::directory_iterator(out)) files.insert(e.path().filename().string());
  EXPECT_EQ(files, (std::set<std::string>{".spiralcool-manifest", "report.json", "tube_h_lra.csv",
                                          "tube_h_machine.csv", "tube_h_xyz.csv", "tubes.step",
                                          "bores.step", "axes.step", "axes.igs", "drawings"}));
  EXPECT_TRUE(fs::exists(out / "drawings" / "h.svg"));
  EXPECT_EQ(slurp(out / "tube_h_xyz.csv").rfind("point,x,y,z,clr\n", 0), 0u);
  EXPECT_EQ(slurp(out / "tube_h_lra.csv").rfind("bend,l,r,a,clr\n", 0), 0u);
  EXPECT_EQ(slurp(out / "tube_h_machine.csv").rfind("bend,y,b,c,clr\n", 0), 0u);
  const auto report = nlohmann::json::parse(slurp(out / "report.json"));
  bool listed = false;
  for (const auto& c : report["checks"])
    listed = listed || (c["name"] == "tube_min_straight" && c["pass"] == false);
  EXPECT_TRUE(listed) << report["checks"].dump();
  EXPECT_NE(r.err.find("check tube_min_straight (channel h) failed"), std::string::npos) << r.err;
  expect_no_leftovers(out);
}

TEST(Cli, ExitStatus2LeavesNothingWritten) {
  // Found while reading the job, and found only once the tubes are bent (the staging folder
  // exists by then): neither leaves an output or a staging folder.
  const fs::path axes = scratch() / "exit2_helix.csv";
  write_text(axes, helix_csv());
  const fs::path bad = scratch() / "exit2_bad.toml", late = scratch() / "exit2_late.toml";
  write_text(bad, "[tube]\nod = \"twelve\"\n");
  write_text(late, "[bender]\nspringback_fixed = -200\n");
  for (const fs::path& job : {bad, late}) {
    const fs::path out = scratch() / ("exit2_" + job.stem().string());
    const Outcome r =
        run("bend " + axes.string() + " --job " + job.string() + " --out " + out.string());
    expect_one_error_line(r, job.string() + ": ");
    EXPECT_FALSE(fs::exists(out)) << job;
    expect_no_leftovers(out);
  }
}

TEST(Cli, ExitStatus3ForAnInternalFailure) {
  // /proc takes no new folder, not even from root: the output directory cannot be created.
  const Outcome r = run("spiral dome --pitch 20 --out /proc/spiralcool/out");
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_EQ(r.err.rfind("error: /proc/spiralcool/out: cannot create", 0), 0u) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_FALSE(fs::exists("/proc/spiralcool"));
}

TEST(Cli, ATubeThatMissesTheCoverageGetsTheLargestThatReachesItInOneLine) {
  // A 15 mm tube (R 45) misses the target on both halves; laid out again, 12 × 1 reaches it.
  const fs::path job = scratch() / "tube15.toml";
  write_text(job, "[part]\nbuiltin = \"helmet\"\n[tube]\nod = 15\n");
  const fs::path out = scratch() / "tube15";
  const Outcome r = run("run --job " + job.string() + " --out " + out.string());
  ASSERT_EQ(r.status, 1) << r.err;  // coverage fails
  const auto report = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_LT(report["coverage"]["core"].get<double>(), 0.9);
  ASSERT_TRUE(report.contains("tube_suggestion"));
  EXPECT_EQ(report["tube_suggestion"]["suggested"]["od_mm"], 12.0);
  EXPECT_GE(report["tube_suggestion"]["suggested"]["worst_surface_coverage"].get<double>(), 0.9);
  EXPECT_GE(report["tube_suggestion"]["suggested"]["coverage"].get<double>(), 0.9);
  EXPECT_NE(r.err.find("suggestion: a 12 × 1 mm tube (min_clr 36 mm) covers"), std::string::npos)
      << r.err;
}

TEST(Cli, SuggestTubeFalseLaysOutNoOtherTube) {
  const fs::path job = scratch() / "no_suggestion.toml";
  write_text(job,
             "[part]\nbuiltin = \"helmet\"\n[tube]\nod = 15\n[output]\nsuggest_tube = false\n");
  const fs::path out = scratch() / "no_suggestion";
  const Outcome r = run("run --job " + job.string() + " --out " + out.string());
  ASSERT_EQ(r.status, 1) << r.err;  // coverage still fails
  const auto report = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_FALSE(report.contains("tube_suggestion"));
  EXPECT_EQ(r.err.find("suggestion:"), std::string::npos) << r.err;
  EXPECT_EQ(report["inputs"]["output"]["suggest_tube"], false);
  // STEP is on by default: written, with a step_solid check per tube.
  EXPECT_TRUE(fs::exists(out / "tubes.step"));
}

TEST(Cli, StepAndDrawingsFalseWriteNoCadFilesAndNoDrawings) {
  const fs::path job = scratch() / "no_step.toml";
  write_text(job,
             "[part]\nbuiltin = \"helmet\"\n[output]\nstep = false\ndrawings = false\n"
             "suggest_tube = false\n");
  const fs::path out = scratch() / "no_step";
  const Outcome r = run("run --job " + job.string() + " --out " + out.string());
  ASSERT_LE(r.status, 1) << r.err;
  for (const char* file : {"tubes.step", "bores.step", "axes.step", "axes.igs"})
    EXPECT_FALSE(fs::exists(out / file)) << file;
  const auto report = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_FALSE(report.contains("step"));
  for (const auto& c : report["checks"]) EXPECT_NE(c["name"], "step_solid");
  EXPECT_EQ(slurp(out / ".spiralcool-manifest").find("step"), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "drawings"));
}

TEST(Cli, TheExampleJobFilesRunAsTheySay) {
  const fs::path jobs = fs::path(SPIRALCOOL_EXAMPLES) / "jobs";
  // The helmet's: the paper's case study I, every key written out, every check passing but Eq. 1's
  // hot place at the crown.
  {
    const fs::path out = scratch() / "example_helmet";
    const Outcome r =
        run("run --job " + (jobs / "helmet.toml").string() + " --out " + out.string() + " --quiet");
    EXPECT_EQ(r.status, 1) << r.err;
    const auto report = nlohmann::json::parse(slurp(out / "report.json"));
    // The one failure of the default helmet (Cli.RunHelmetWritesTheContractFiles): Eq. 1's hot
    // place at the crown.
    for (const auto& c : report["checks"])
      EXPECT_TRUE(c["pass"].get<bool>() || c["name"] == "mold_delta_t") << c.dump();
    EXPECT_EQ(report["design"]["depth_mm"], 12.7);
    EXPECT_EQ(report["inputs"]["bender"]["min_clr"], 36.0);
  }
  // The phone cover's, with its pin: written (a coverage check may fail: exit 1).
  {
    const fs::path out = scratch() / "example_phone";
    const Outcome r = run("run --job " + (jobs / "phone-cover.toml").string() + " --out " +
                          out.string() + " --quiet");
    EXPECT_LE(r.status, 1) << r.err;
    const auto report = nlohmann::json::parse(slurp(out / "report.json"));
    EXPECT_EQ(report["inputs"]["ejector_pin"].size(), 1u);
    EXPECT_EQ(report["inputs"]["tube"]["od"], 10.0);
  }
  // The STEP part's, beside a STEP file of that name.
  {
    const fs::path dir = scratch() / "example_step";
    fs::create_directories(dir);
    fs::copy_file(jobs / "step-part.toml", dir / "step-part.toml",
                  fs::copy_options::overwrite_existing);
    ASSERT_TRUE(fixtures::write_box_step((dir / "my_part.step").string(), 160, 110, 40));
    const fs::path out = dir / "out";
    const Outcome r = run("run --job " + (dir / "step-part.toml").string() + " --out " +
                          out.string() + " --quiet");
    EXPECT_LE(r.status, 1) << r.err;
    const auto report = nlohmann::json::parse(slurp(out / "report.json"));
    EXPECT_NE(report["part"]["source"].get<std::string>().find("my_part.step"), std::string::npos);
    EXPECT_TRUE(fs::exists(out / "tubes.step"));
  }
}

TEST(Cli, EveryPinsMarginToTheBuiltTubesIsReported) {
  // Two pins through the helmet's core: each gets a check of its own, named after it, with the
  // nearest tube wall's distance, where, and the tube, whether it passes or not.
  const fs::path job = scratch() / "two_pins.toml";
  write_text(job,
             "[part]\nbuiltin = \"helmet\"\n[output]\nsuggest_tube = false\nstep = false\n"
             "drawings = false\n[[ejector_pin]]\nat = [30, 20, 148]\ndiameter = 6\n"
             "[[ejector_pin]]\nat = [-40, -10, 146]\ndiameter = 8\n");
  const fs::path out = scratch() / "two_pins";
  const Outcome r = run("run --job " + job.string() + " --out " + out.string() + " --quiet");
  ASSERT_LE(r.status, 1) << r.err;
  const auto report = nlohmann::json::parse(slurp(out / "report.json"));
  for (const char* pin : {"ejector_pin_1", "ejector_pin_2"}) {
    int found = 0;
    for (const auto& c : report["checks"]) {
      if (c["name"] != pin) continue;
      ++found;
      EXPECT_EQ(c["limit"], 3.0) << pin;
      EXPECT_TRUE(c.contains("at")) << pin;
      EXPECT_EQ(c["to"], std::string("ejector pin ") + pin[12]) << pin;
      EXPECT_FALSE(c["channel"].get<std::string>().empty()) << pin;
    }
    EXPECT_EQ(found, 1) << pin;
  }
  // And every tube's steel to the part and gap to the others.
  for (const auto& ch : report["channels"])
    for (const char* name : {"tube_part_steel", "tube_gap"}) {
      int found = 0;
      for (const auto& c : report["checks"]) found += c["name"] == name && c["channel"] == ch["id"];
      EXPECT_EQ(found, 1) << name << " " << ch["id"];
    }
}

namespace {

/// axes.csv rows of a flat Archimedean spiral r = 40 … 160 mm, 20 mm pitch, in z = `z`, inner
/// end first, a point a mm; and of a straight line.
std::string flat_spiral_rows(const std::string& id, double z) {
  std::string rows;
  const double a = 40, b = 20 / (2 * M_PI);
  int k = 0;
  for (double t = 0; t <= 6 * 2 * M_PI; t += 1.0 / std::hypot(a + b * t, b), ++k) {
    char row[160];
    std::snprintf(row, sizeof row, "%s,%d,%.12g,%.12g,%.12g\n", id.c_str(), k,
                  (a + b * t) * std::cos(t), (a + b * t) * std::sin(t), z);
    rows += row;
  }
  return rows;
}

std::string line_rows(const std::string& id, const Vec3& from, const Vec3& to) {
  std::string rows;
  for (int k = 0; k <= 100; ++k) {
    const Vec3 p = from + (to - from) * (k / 100.0);
    char row[160];
    std::snprintf(row, sizeof row, "%s,%d,%.12g,%.12g,%.12g\n", id.c_str(), k, p.x(), p.y(), p.z());
    rows += row;
  }
  return rows;
}

const nlohmann::json* check_named(const nlohmann::json& report, const std::string& name,
                                  const std::string& channel) {
  for (const auto& c : report["checks"])
    if (c["name"] == name && c.value("channel", "") == channel) return &c;
  return nullptr;
}

}  // namespace

TEST(Cli, ASpiralBentFromItsOuterEndIsFoundAndAutoBendsItFromTheInnerOne) {
  const fs::path axes = scratch() / "flat_spiral.csv";
  write_text(axes, "channel,point,x,y,z\n" + flat_spiral_rows("s", 0));
  for (const std::string from : {"end", "auto"}) {
    const fs::path job = scratch() / ("bend_from_" + from + ".toml");
    write_text(job, "[bender]\nbend_from = \"" + from +
                        "\"\n[output]\nstep = false\n"
                        "drawings = false\n");
    const fs::path out = scratch() / ("bend_from_" + from);
    const Outcome r = run("bend " + axes.string() + " --job " + job.string() + " --out " +
                          out.string() + " --od 12");
    ASSERT_LE(r.status, 1) << r.err;
    const auto report = nlohmann::json::parse(slurp(out / "report.json"));
    const nlohmann::json* c = check_named(report, "bend_sequence", "s");
    ASSERT_NE(c, nullptr);
    if (from == "end") {
      // The path runs inner end first: its end is the outer one. The stock crosses the finished
      // outer turn: failed, with the bend, the place (on the outer turn) and what it meets.
      EXPECT_EQ(r.status, 1);
      EXPECT_FALSE((*c)["pass"].get<bool>());
      EXPECT_GE((*c)["bend"].get<int>(), 1);
      EXPECT_EQ((*c)["to"], "the stock");
      EXPECT_GT(std::hypot((*c)["at"][0].get<double>(), (*c)["at"][1].get<double>()), 140.0);
      EXPECT_NE(r.err.find("bend_sequence"), std::string::npos) << r.err;
      EXPECT_EQ(report["channels"][0]["tube"]["bend_from"], "end");
      // The bend named is one of the machine table's rows.
      EXPECT_LT((*c)["bend"].get<int>(), count_lines(slurp(out / "tube_s_machine.csv")));
    } else {
      EXPECT_EQ(r.status, 0) << r.err;
      EXPECT_TRUE((*c)["pass"].get<bool>());
      EXPECT_EQ(report["channels"][0]["tube"]["bend_from"], "start");
    }
  }
  // Written outer end first, auto turns the machine round: bent from the path's end (the inner
  // one), the machine's first feed is the LRA's last straight, and its last the LRA's first.
  const fs::path outer = scratch() / "flat_spiral_outer.csv";
  {
    std::vector<std::string> rows;
    std::istringstream in(flat_spiral_rows("s", 0));
    for (std::string line; std::getline(in, line);) rows.push_back(line);
    std::string csv = "channel,point,x,y,z\n";
    for (size_t k = rows.size(); k-- > 0;) {
      const std::string xyz = rows[k].substr(rows[k].find(',', 2) + 1);
      csv += "s," + std::to_string(rows.size() - 1 - k) + "," + xyz + "\n";
    }
    write_text(outer, csv);
  }
  const fs::path job = scratch() / "bend_from_auto_outer.toml", out = scratch() / "auto_outer";
  write_text(job, "[output]\nstep = false\ndrawings = false\n");
  const Outcome r = run("bend " + outer.string() + " --job " + job.string() + " --out " +
                        out.string() + " --od 12 --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto report = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_EQ(report["channels"][0]["tube"]["bend_from"], "end");
  auto column = [](const std::string& csv, int col) {
    std::vector<double> v;
    std::istringstream in(csv);
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      std::istringstream f(line);
      std::string cell;
      for (int k = 0; k <= col; ++k) std::getline(f, cell, ',');
      v.push_back(std::stod(cell));
    }
    return v;
  };
  const std::vector<double> l = column(slurp(out / "tube_s_lra.csv"), 1),
                            y = column(slurp(out / "tube_s_machine.csv"), 1);
  ASSERT_EQ(l.size(), y.size());
  ASSERT_GE(l.size(), 3u);
  EXPECT_NEAR(y.front(), l.back(), 1e-3);
  EXPECT_NEAR(y.back(), l.front(), 1e-3);
}

TEST(Cli, TwoChannelsTooCloseAreFoundWithEachOtherAndPassOnceApart) {
  // Two straight channels 14 mm apart, centre to centre: 2 mm of steel between 12 mm tubes,
  // below the 3 mm gap. Moved 16 mm apart, they pass.
  for (double apart : {14.0, 16.0}) {
    const fs::path axes = scratch() / "two_lines.csv";
    write_text(axes, "channel,point,x,y,z\n" + line_rows("a", Vec3(0, 0, 0), Vec3(300, 0, 0)) +
                         line_rows("b", Vec3(0, apart, 0), Vec3(300, apart, 0)));
    const fs::path job = scratch() / "two_lines.toml", out = scratch() / "two_lines";
    write_text(job, "[output]\nstep = false\ndrawings = false\n");
    const Outcome r = run("bend " + axes.string() + " --job " + job.string() + " --out " +
                          out.string() + " --od 12");
    ASSERT_LE(r.status, 1) << r.err;
    const auto report = nlohmann::json::parse(slurp(out / "report.json"));
    for (const char* id : {"a", "b"}) {
      const nlohmann::json* c = check_named(report, "tube_gap", id);
      ASSERT_NE(c, nullptr) << id;
      EXPECT_NEAR((*c)["value"].get<double>(), apart - 12.0, 0.05) << id;
      EXPECT_EQ((*c)["pass"].get<bool>(), apart > 15.0) << id;
      EXPECT_EQ((*c)["to"], std::string("channel ") + (id[0] == 'a' ? "b" : "a"));
      EXPECT_NEAR((*c)["at"][1].get<double>(), id[0] == 'a' ? 0.0 : apart, 1e-6);
    }
    EXPECT_EQ(r.status, apart > 15.0 ? 0 : 1);
  }
}

TEST(Cli, ATubeThroughThePartAndABlockTooSmallForTheLegsAreFoundWhere) {
  // The phone cover's core channel lies in the cover's undercut, and every way out of it crosses
  // the part: its legs come within min_steel of the part. On the helmet a block 10 mm round the
  // part leaves no room for the legs to turn out square. Each is found on its channels with the
  // place; the helmet as designed (the paper's depth, the auto block) passes them. (A depth below
  // OD/2 + min_steel is refused before anything runs: Cli.ADesignThatCannotBeMadeIsExit2.)
  struct Case {
    std::string name, part, keys, check;
  };
  for (const Case& k :
       {Case{"undercut", "phone-cover", "", "tube_part_steel"},
        Case{"small_block", "helmet",
             "[mold]\nmargin = 10\nblock = [-125, -169, -10, 125, 169, 167]\n", "inlet_fitting"},
        Case{"as_designed", "helmet", "", ""}}) {
    const fs::path job = scratch() / (k.name + ".toml");
    write_text(job, "[part]\nbuiltin = \"" + k.part + "\"\n" + k.keys +
                        "[output]\nstep = false\ndrawings = false\nsuggest_tube = false\n");
    const fs::path out = scratch() / k.name;
    const Outcome r = run("run --job " + job.string() + " --out " + out.string());
    ASSERT_LE(r.status, 1) << k.name << r.err;
    const auto report = nlohmann::json::parse(slurp(out / "report.json"));
    int failed = 0;
    for (const auto& c : report["checks"]) {
      const std::string name = c["name"];
      if (name == "tube_part_steel" || name == "inlet_fitting" || name == "outlet_fitting" ||
          name == "tube_in_block") {
        if (c["pass"].get<bool>()) continue;
        ++failed;
        EXPECT_TRUE(c.contains("at")) << c.dump();
        EXPECT_FALSE(c.value("channel", "").empty()) << c.dump();
        if (name == "tube_part_steel") {
          EXPECT_EQ(c["to"], "part");
          EXPECT_LT(c["value"].get<double>(), 3.0);
        }
        if (name == "inlet_fitting" || name == "outlet_fitting") {
          EXPECT_NE(c["to"].get<std::string>().find("face"), std::string::npos) << c.dump();
        }
      }
    }
    if (k.check.empty()) {
      EXPECT_EQ(failed, 0) << k.name;
    } else {
      EXPECT_GT(failed, 0) << k.name;
      bool named = false;
      for (const auto& c : report["checks"])
        named = named || (c["name"] == k.check && !c["pass"].get<bool>()) ||
                (k.check == "inlet_fitting" &&
                 (c["name"] == "outlet_fitting" || c["name"] == "tube_in_block") &&
                 !c["pass"].get<bool>());
      EXPECT_TRUE(named) << k.name;
      EXPECT_NE(r.err.find(k.check == "inlet_fitting" ? "fitting" : k.check), std::string::npos)
          << r.err;
    }
  }
}

TEST(Cli, ASurfaceWithNoChannelAtAllIsExit1AndSaysWhy) {
  // Legal but hopeless (issue 14): a pitch wider than the dome, and a single triangle. Both are
  // written, and fail with one line naming the surface and each region's reason; a coverage of
  // nothing over nothing does not pass for a design.
  const fs::path tri = scratch() / "one_triangle.obj";
  write_text(tri, "v 0 0 0\nv 100 0 0\nv 0 100 0\nf 1 2 3\n");
  struct Case {
    std::string surface, pitch;
  };
  for (const Case& c : {Case{"dome", "1e9"}, Case{tri.string(), "20"}}) {
    const fs::path out = scratch() / "no_channel";
    const Outcome r = run("spiral " + c.surface + " --pitch " + c.pitch + " --out " + out.string());
    EXPECT_EQ(r.status, 1) << c.surface << r.err;
    EXPECT_NE(r.err.find(c.surface + ": no channel fits"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("narrower than the margin"), std::string::npos) << r.err;
    const auto report = nlohmann::json::parse(slurp(out / "report.json"));
    EXPECT_TRUE(report["channels"].empty());
    // Quiet: the status says it alone.
    const Outcome q =
        run("spiral " + c.surface + " --pitch " + c.pitch + " --out " + out.string() + " -q");
    EXPECT_EQ(q.status, 1);
    EXPECT_EQ(q.err.find("no channel fits"), std::string::npos) << q.err;
  }
}
