#include "step/tube_step.h"

#include "bending/tube_design.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace spiralcool;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// A fresh directory under the test's temporary folder.
std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("spiralcool_tube_step_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

StepFiles files_in(const std::filesystem::path& dir) {
  return {dir / "tubes.step", dir / "bores.step", dir / "axes.step", dir / "axes.igs"};
}

std::string bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Three 90° bends in three planes, CLR 30, straights of 40–70 mm between them.
TubePath three_bends() {
  TubePath p;
  p.points = {{0, 0, 0}, {100, 0, 0}, {100, 100, 0}, {100, 100, 80}, {200, 100, 80}};
  p.clr = {0, 30, 30, 30, 0};
  return p;
}

/// Two 90° bends at CLR 30 whose tangent points meet: no straight between them.
TubePath back_to_back() {
  TubePath p;
  p.points = {{0, 0, 0}, {50, 0, 0}, {50, 60, 0}, {120, 60, 0}};
  p.clr = {0, 30, 30, 0};
  return p;
}

StepTube tube(const std::string& name, const TubePath& path) {
  StepTube t;
  t.name = name;
  t.path = path;
  t.od_mm = 12;
  t.wall_mm = 1;
  for (const Vec3& q : path.points) t.axis.push_back(q + Vec3(0, 0, 1));
  return t;
}

const StepShapeRead* named(const std::vector<StepShapeRead>& shapes, const std::string& name) {
  for (const StepShapeRead& s : shapes)
    if (s.name == name) return &s;
  return nullptr;
}

}  // namespace

TEST(TubeStep, TheCentreLineIsTheLraTablesCutLength) {
  // Σ l + Σ CLR·a, from the contract's formulas, against the pieces swept.
  for (const TubePath& p : {three_bends(), back_to_back()})
    EXPECT_NEAR(exact_centre_line_length(p), lra_from_path(p).cut_length_mm, 1e-9);
  EXPECT_NEAR(exact_centre_line_length(three_bends()),
              (100 + 100 + 80 + 100) - 3 * 2 * 30 + 3 * 30 * kPi / 2, 1e-9);
}

TEST(TubeStep, EachChannelIsOneValidNamedSolidOfTheExactVolume) {
  const auto dir = fresh_dir("solids");
  const std::vector<StepTube> tubes = {tube("cavity-1", three_bends()),
                                       tube("core-1", back_to_back())};
  const StepExportResult r = write_step_files(tubes, files_in(dir));
  EXPECT_TRUE(r.warnings.empty());
  const double ro = 6, ri = 5;
  for (const char* file : {"tubes.step", "bores.step"}) {
    const std::vector<StepShapeRead> read = read_step_shapes(dir / file);
    ASSERT_EQ(read.size(), 2u) << file;
    for (const StepTube& t : tubes) {
      const StepShapeRead* s = named(read, t.name);
      ASSERT_NE(s, nullptr) << file << " " << t.name;
      EXPECT_EQ(s->solids, 1) << file << " " << t.name;
      EXPECT_TRUE(s->valid) << file << " " << t.name;
      // π(r_o² − r_i²) L for the tube, π r_o² L for the bore, L from the LRA table.
      const double L = lra_from_path(t.path).cut_length_mm;
      const double exact =
          std::string(file) == "tubes.step" ? kPi * (ro * ro - ri * ri) * L : kPi * ro * ro * L;
      EXPECT_NEAR(s->volume_mm3, exact, 0.005 * exact) << file << " " << t.name;
    }
  }
  // The Boolean argument check (self-intersection) finds nothing wrong with either tube.
  EXPECT_TRUE(boolean_check_step(dir / "tubes.step").empty());
  EXPECT_TRUE(boolean_check_step(dir / "bores.step").empty());
}

TEST(TubeStep, AxesAndCentreLinesAreNamedCurvesInStepAndOneWireEachInIges) {
  const auto dir = fresh_dir("axes");
  const std::vector<StepTube> tubes = {tube("cavity-1", three_bends())};
  write_step_files(tubes, files_in(dir));
  const double L = lra_from_path(three_bends()).cut_length_mm;
  double polyline = 0;
  for (size_t i = 1; i < tubes[0].axis.size(); ++i)
    polyline += (tubes[0].axis[i] - tubes[0].axis[i - 1]).norm();
  for (const char* file : {"axes.step", "axes.igs"}) {
    const std::vector<StepShapeRead> read = read_step_shapes(dir / file);
    const StepShapeRead* centre = named(read, "cavity-1 centre line");
    const StepShapeRead* axis = named(read, "cavity-1 axis");
    ASSERT_NE(centre, nullptr) << file;
    ASSERT_NE(axis, nullptr) << file;
    EXPECT_EQ(centre->solids, 0);
    EXPECT_NEAR(centre->length_mm, L, 1e-6 * L) << file;
    EXPECT_NEAR(axis->length_mm, polyline, 1e-6 * polyline) << file;
    // Straights and arcs reconnect into one wire: three arcs, four straights.
    EXPECT_EQ(centre->wires, 1) << file;
    EXPECT_EQ(centre->edges, 7) << file;
  }
}

TEST(TubeStep, RerunsWriteTheSameBytes) {
  const auto a = fresh_dir("bytes_a"), b = fresh_dir("bytes_b");
  const std::vector<StepTube> tubes = {tube("cavity-1", three_bends())};
  write_step_files(tubes, files_in(a));
  write_step_files(tubes, files_in(b));
  for (const char* file : {"tubes.step", "bores.step", "axes.step", "axes.igs"}) {
    const std::string x = bytes(a / file);
    EXPECT_GT(x.size(), 1000u) << file;
    EXPECT_EQ(x, bytes(b / file)) << file;
    // Neither a date nor the folder written to.
    EXPECT_EQ(x.find(a.string()), std::string::npos) << file;
  }
}

TEST(TubeStep, ATubeThatCannotBeSweptIsLeftOutWithAWarningAndTheOthersAreWritten) {
  // A bend of CLR 5 inside a tube of outer radius 6 folds the sweep onto itself.
  TubePath tight = three_bends();
  tight.clr[2] = 5;
  const auto dir = fresh_dir("tight");
  const StepExportResult r =
      write_step_files({tube("cavity-1", tight), tube("core-1", three_bends())}, files_in(dir));
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("cavity-1"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("bend 2"), std::string::npos) << r.warnings[0];
  EXPECT_FALSE(r.tubes[0].written);
  EXPECT_TRUE(r.tubes[1].written);
  const std::vector<StepShapeRead> read = read_step_shapes(dir / "tubes.step");
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[0].name, "core-1");
  EXPECT_TRUE(read[0].valid);
  // Its axis is still among the curves.
  EXPECT_NE(named(read_step_shapes(dir / "axes.step"), "cavity-1 axis"), nullptr);
}

TEST(TubeStep, NamesWithOddCharactersComeBackAsWritten) {
  const auto dir = fresh_dir("names");
  const std::string odd = "Kühler 'A'/2";
  write_step_files({tube(odd, three_bends())}, files_in(dir));
  const std::vector<StepShapeRead> read = read_step_shapes(dir / "tubes.step");
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[0].name, odd);
}

TEST(TubeStep, NoShapeAtAllWritesNoFileThatWouldLookLikeAResult) {
  const auto dir = fresh_dir("empty");
  const StepExportResult r = write_step_files({}, files_in(dir));
  EXPECT_FALSE(r.tubes_written);
  EXPECT_FALSE(r.axes_written);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(TubeStep, AFittedHelixsBackToBackArcsSweepIntoASoundSolid) {
  // Three turns of a helix (radius 60, pitch 20) fitted at CLR ≥ 36: 55 bends, many of them back
  // to back in planes turned a degree apart. The sweep leaves a pcurve off its edge there, which
  // the export re-fits; the solid must then be valid, of the exact volume, and pass the Boolean
  // self-intersection check.
  std::vector<Vec3> helix;
  const double R = 60, c = 20 / (2 * kPi), speed = std::hypot(R, c);
  for (double s = 0; s <= 3 * 2 * kPi * speed; s += 1.0)
    helix.emplace_back(R * std::cos(s / speed), R * std::sin(s / speed), c * s / speed);
  TubeOptions o;
  o.od_mm = 12;
  const TubeDesign d = design_tube(helix, o);
  const auto dir = fresh_dir("helix");
  const StepExportResult r = write_step_files({tube("h", d.fit.path)}, files_in(dir));
  ASSERT_TRUE(r.warnings.empty()) << r.warnings[0];
  const std::vector<StepShapeRead> read = read_step_shapes(dir / "tubes.step");
  ASSERT_EQ(read.size(), 1u);
  EXPECT_TRUE(read[0].valid);
  const double exact = kPi * (36 - 25) * d.fit.lra.cut_length_mm;
  EXPECT_NEAR(read[0].volume_mm3, exact, 0.005 * exact);
  EXPECT_TRUE(boolean_check_step(dir / "tubes.step").empty());
}
