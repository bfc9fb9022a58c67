#include "core/mesh/mesh_io.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "core/errors.h"

using namespace spiralcool;
namespace fs = std::filesystem;

namespace {

/// Writes `content` to a fresh file in the test temp dir and returns its path.
std::string write_file(const std::string& ext, const std::string& content) {
  static std::atomic<int> counter{0};
  const fs::path dir = fs::path(::testing::TempDir()) / "spiralcool_mesh_io";
  fs::create_directories(dir);
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path p =
      dir / (std::string(info ? info->name() : "t") + "_" + std::to_string(counter++) + "." + ext);
  std::ofstream out(p, std::ios::binary);
  out << content;
  return p.string();
}

/// Asserts that reading `path` throws InputError whose message contains `needle`.
void expect_input_error(const std::string& path, const std::string& needle,
                        const MeshReadOptions& options = {}) {
  try {
    read_mesh(path, options);
    ADD_FAILURE() << "no error for " << path;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
        << "message: " << e.what() << "\nexpected to contain: " << needle;
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "message not one line";
  }
}

// A small open mesh: a unit square split into 4 triangles around a centre vertex (z varies so the
// surface is not planar).
const std::vector<Vec3> kPts = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 0.25}};
const std::vector<std::array<int, 3>> kTris = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};

std::string obj_text() {
  std::string s = "# test\n";
  for (const auto& p : kPts)
    s += "v " + std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z()) +
         "\n";
  for (const auto& t : kTris)
    s += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " +
         std::to_string(t[2] + 1) + "\n";
  return s;
}

std::string off_text() {
  std::string s = "OFF\n5 4 0\n";
  for (const auto& p : kPts)
    s += std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z()) + "\n";
  for (const auto& t : kTris)
    s += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) +
         "\n";
  return s;
}

std::string stl_ascii_text(const std::string& eol = "\n") {
  std::string s = "solid test" + eol;
  for (const auto& t : kTris) {
    s += " facet normal 0 0 1" + eol + "  outer loop" + eol;
    for (int i : t)
      s += "   vertex " + std::to_string(kPts[i].x()) + " " + std::to_string(kPts[i].y()) + " " +
           std::to_string(kPts[i].z()) + eol;
    s += "  endloop" + eol + " endfacet" + eol;
  }
  return s + "endsolid test" + eol;
}

void put_u32(std::string& s, uint32_t v) {
  for (int k = 0; k < 4; ++k) s += static_cast<char>((v >> (8 * k)) & 0xff);
}
void put_f32(std::string& s, float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  put_u32(s, u);
}

std::string stl_binary(const std::string& header, uint32_t count,
                       const std::vector<std::array<Vec3, 3>>& facets) {
  std::string s = header;
  s.resize(80, ' ');
  put_u32(s, count);
  for (const auto& f : facets) {
    for (int k = 0; k < 3; ++k) put_f32(s, k == 2 ? 1.f : 0.f);
    for (const auto& p : f)
      for (int k = 0; k < 3; ++k) put_f32(s, static_cast<float>(p[k]));
    s += std::string(2, '\0');
  }
  return s;
}

std::vector<std::array<Vec3, 3>> square_facets() {
  std::vector<std::array<Vec3, 3>> f;
  for (const auto& t : kTris) f.push_back({kPts[t[0]], kPts[t[1]], kPts[t[2]]});
  return f;
}

std::string ply_header(const std::string& format, long long nv, long long nf,
                       const std::string& eol = "\n") {
  return "ply" + eol + "format " + format + " 1.0" + eol + "comment test" + eol +
         "element vertex " + std::to_string(nv) + eol + "property float x" + eol +
         "property float y" + eol + "property float z" + eol + "element face " +
         std::to_string(nf) + eol + "property list uchar int vertex_indices" + eol + "end_header" +
         eol;
}

std::string ply_ascii(const std::string& eol = "\n") {
  std::string s = ply_header("ascii", 5, 4, eol);
  for (const auto& p : kPts)
    s += std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z()) + eol;
  for (const auto& t : kTris)
    s +=
        "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + eol;
  return s;
}

std::string ply_binary(const std::string& eol = "\n") {
  std::string s = ply_header("binary_little_endian", 5, 4, eol);
  for (const auto& p : kPts)
    for (int k = 0; k < 3; ++k) put_f32(s, static_cast<float>(p[k]));
  for (const auto& t : kTris) {
    s += static_cast<char>(3);
    for (int i : t) put_u32(s, static_cast<uint32_t>(i));
  }
  return s;
}

/// The result is the test square: same vertex count, positions (in file order), 2-manifold.
/// STL has no vertex list: its vertices come in order of first appearance in the facets.
void expect_square(const MeshReadResult& r) {
  ASSERT_EQ(r.mesh.n_vertices(), kPts.size());
  EXPECT_EQ(r.mesh.n_faces(), kTris.size());
  const bool stl = r.format.rfind("stl", 0) == 0;
  const std::vector<int> order =
      stl ? std::vector<int>{0, 1, 4, 2, 3} : std::vector<int>{0, 1, 2, 3, 4};
  for (size_t i = 0; i < kPts.size(); ++i)
    EXPECT_LT(
        (r.mesh.point(r.mesh.vertex_handle(static_cast<unsigned>(i))) - kPts[order[i]]).norm(),
        1e-6)
        << "vertex " << i;
  EXPECT_EQ(boundary_loop_count(r.mesh), 1);
  for (auto v : r.mesh.vertices()) EXPECT_TRUE(r.mesh.is_manifold(v));
  EXPECT_EQ(r.repairs.flipped_faces, 0);
  EXPECT_EQ(r.repairs.dropped_degenerate_faces, 0);
}

}  // namespace

// ---- Round trips --------------------------------------------------------------------------------

TEST(MeshIo, ReadsObj) {
  auto r = read_mesh(write_file("obj", obj_text()));
  EXPECT_EQ(r.format, "obj");
  expect_square(r);
  EXPECT_TRUE(r.repairs.warnings.empty());
}

TEST(MeshIo, ReadsObjWithFullDoublePrecision) {
  auto r = read_mesh(write_file("obj", "v 0 0 0\nv 1000.000001 0 0\nv 0 1 0\nf 1 2 3\n"));
  EXPECT_DOUBLE_EQ(r.mesh.point(r.mesh.vertex_handle(1)).x(), 1000.000001);
}

TEST(MeshIo, ReadsAsciiStl) {
  auto r = read_mesh(write_file("stl", stl_ascii_text()));
  EXPECT_EQ(r.format, "stl-ascii");
  expect_square(r);
}

TEST(MeshIo, ReadsAsciiStlWithCrlf) {
  auto r = read_mesh(write_file("stl", stl_ascii_text("\r\n")));
  EXPECT_EQ(r.format, "stl-ascii");
  expect_square(r);
}

TEST(MeshIo, ReadsBinaryStl) {
  auto r = read_mesh(write_file("stl", stl_binary("binary", 4, square_facets())));
  EXPECT_EQ(r.format, "stl-binary");
  expect_square(r);
}

TEST(MeshIo, ReadsBinaryStlWhoseHeaderStartsWithSolid) {
  auto r = read_mesh(write_file("stl", stl_binary("solid exported by CAD", 4, square_facets())));
  EXPECT_EQ(r.format, "stl-binary");
  expect_square(r);
}

TEST(MeshIo, ReadsAsciiPly) {
  auto r = read_mesh(write_file("ply", ply_ascii()));
  EXPECT_EQ(r.format, "ply");
  expect_square(r);
}

TEST(MeshIo, ReadsBinaryLittleEndianPly) {
  auto r = read_mesh(write_file("ply", ply_binary()));
  expect_square(r);
}

TEST(MeshIo, ReadsPlyWithCrlfHeader) {
  expect_square(read_mesh(write_file("ply", ply_ascii("\r\n"))));
  expect_square(read_mesh(write_file("ply", ply_binary("\r\n"))));
}

TEST(MeshIo, ReadsOff) {
  auto r = read_mesh(write_file("off", off_text()));
  EXPECT_EQ(r.format, "off");
  expect_square(r);
}

TEST(MeshIo, ReadsOffWithCommentsAndCountsOnHeaderLine) {
  std::string s = off_text();
  s.replace(0, 10, "OFF 5 4 0 # counts here\n# a comment\n");
  expect_square(read_mesh(write_file("off", s)));
  std::string c = off_text();
  c.insert(4, "# comment after the keyword\n");
  expect_square(read_mesh(write_file("off", c)));
}

TEST(MeshIo, AcceptsUppercaseExtension) {
  expect_square(read_mesh(write_file("OBJ", obj_text())));
}

// ---- Coordinates --------------------------------------------------------------------------------

TEST(MeshIo, RejectsNanCoordinateObj) {
  expect_input_error(write_file("obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"),
                     "line 2: vertex 2 has a non-finite coordinate 'nan'");
}

TEST(MeshIo, RejectsNanCoordinateOff) {
  expect_input_error(write_file("off", "OFF\n3 1 0\n0 0 0\n1 NaN 0\n0 1 0\n3 0 1 2\n"),
                     "vertex 1 has a non-finite coordinate 'NaN'");
}

TEST(MeshIo, RejectsNanCoordinateAsciiStl) {
  std::string s = stl_ascii_text();
  s.replace(s.find("vertex 1.000000"), 15, "vertex nan");
  expect_input_error(write_file("stl", s), "non-finite coordinate 'nan'");
}

TEST(MeshIo, RejectsNanCoordinateAsciiPly) {
  std::string s = ply_ascii();
  s.replace(s.find("1.000000 0.000000 0.000000"), 8, "nan");
  expect_input_error(write_file("ply", s), "vertex 1 has a non-finite coordinate 'nan'");
}

TEST(MeshIo, RejectsNanCoordinateBinaryStl) {
  auto f = square_facets();
  f[1][2].y() = std::nan("");
  expect_input_error(write_file("stl", stl_binary("bin", 4, f)),
                     "facet 1 corner 2 has a non-finite coordinate nan");
}

TEST(MeshIo, RejectsNanCoordinateBinaryPly) {
  std::string s = ply_binary();
  const size_t body = s.find("end_header\n") + 11;
  float nan = std::nanf("");
  std::memcpy(&s[body + 12 * 3 + 4], &nan, 4);  // vertex 3, y
  expect_input_error(write_file("ply", s), "vertex 3 has a non-finite coordinate nan");
}

TEST(MeshIo, RejectsInfCoordinate) {
  expect_input_error(write_file("obj", "v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n"),
                     "vertex 3 has a non-finite coordinate 'inf'");
  expect_input_error(write_file("obj", "v 0 0 0\nv 1 0 0\nv 0 1e999 0\nf 1 2 3\n"),
                     "non-finite coordinate '1e999'");
}

TEST(MeshIo, RejectsAbsurdMagnitude) {
  expect_input_error(write_file("obj", "v 0 0 0\nv 1e300 0 0\nv 0 1 0\nf 1 2 3\n"),
                     "vertex 2 has coordinate 1e+300 (allowed: |x| <= 1e12)");
  expect_input_error(write_file("off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 -2e13 0\n3 0 1 2\n"),
                     "vertex 2 has coordinate -2e+13");
}

TEST(MeshIo, RejectsNonNumericCoordinate) {
  expect_input_error(write_file("obj", "v 0 0 0\nv 1 zero 0\nv 0 1 0\nf 1 2 3\n"),
                     "'zero', which is not a number");
}

TEST(MeshIo, RejectsNanInSoup) {
  try {
    mesh_from_soup({{0, 0, 0}, {1, 0, 0}, {0, std::nan(""), 0}}, {{0, 1, 2}}, "gen");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gen: vertex 2 has a non-finite"), std::string::npos)
        << e.what();
  }
}

// ---- Indices ------------------------------------------------------------------------------------

TEST(MeshIo, RejectsObjFaceIndexOutOfRange) {
  expect_input_error(
      write_file("obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 3 9\n"),
      "line 5: face 2 refers to vertex 9, but the file has 3 vertices (allowed 1..3)");
}

TEST(MeshIo, RejectsOffFaceIndexOutOfRange) {
  expect_input_error(write_file("off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"),
                     "line 6: face 0 refers to vertex 3, but there are 3 vertices (allowed 0..2)");
  expect_input_error(write_file("off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 -1\n"),
                     "refers to vertex -1");
}

TEST(MeshIo, RejectsSoupFaceIndexOutOfRange) {
  try {
    mesh_from_soup({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 5}}, "gen");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "gen: face 0 refers to vertex 5, but there are 3 vertices (allowed 0..2)");
  }
}

TEST(MeshIo, RejectsObjIndexZero) {
  expect_input_error(write_file("obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"),
                     "line 4: face 1 uses vertex index 0 (OBJ indices start at 1)");
}

TEST(MeshIo, ResolvesNegativeObjIndicesRelatively) {
  // Each face refers to the three vertices just before it.
  auto r = read_mesh(write_file("obj",
                                "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n"
                                "v 1 1 0\nf 2 -1 3\n"));
  ASSERT_EQ(r.mesh.n_faces(), 2u);
  ASSERT_EQ(r.mesh.n_vertices(), 4u);
  EXPECT_EQ(boundary_loop_count(r.mesh), 1);
  EXPECT_EQ(r.repairs.flipped_faces, 0);
  EXPECT_NEAR(surface_area(r.mesh), 1.0, 1e-12);
}

TEST(MeshIo, RejectsNegativeObjIndexBeforeStart) {
  expect_input_error(write_file("obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -4 -2 -1\n"),
                     "relative index -4, but only 3 vertices precede it");
}

TEST(MeshIo, RejectsFaceWithTwoVertices) {
  expect_input_error(write_file("obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2\n"),
                     "line 5: face 2 has 2 vertices (at least 3 needed)");
  expect_input_error(write_file("off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n"),
                     "corner count '2'");
}

// ---- File-level defects -------------------------------------------------------------------------

TEST(MeshIo, RejectsEmptyFile) {
  expect_input_error(write_file("obj", ""), "the file is empty (0 bytes)");
  expect_input_error(write_file("stl", ""), "the file is empty");
}

TEST(MeshIo, RejectsMeshWithVerticesOnly) {
  expect_input_error(write_file("obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"),
                     "the mesh has 3 vertices but no faces");
  expect_input_error(write_file("obj", "# nothing\n"), "the mesh has no vertices");
}

TEST(MeshIo, RejectsTruncatedBinaryStl) {
  std::string s = stl_binary("bin", 4, square_facets());
  s.resize(s.size() - 60);
  expect_input_error(write_file("stl", s), "header says 4 facets, file holds 2");
}

TEST(MeshIo, RejectsBinaryStlShorterThanHeader) {
  expect_input_error(write_file("stl", std::string(40, '\x01')), "shorter than its 84-byte header");
}

TEST(MeshIo, ReadsBinaryStlWithExtraBytesWithWarning) {
  std::string s = stl_binary("bin", 4, square_facets()) + std::string(17, '\0');
  auto r = read_mesh(write_file("stl", s));
  expect_square(r);
  ASSERT_FALSE(r.repairs.warnings.empty());
  bool found = false;
  for (const auto& w : r.repairs.warnings)
    found |= w.find("17 trailing bytes") != std::string::npos;
  EXPECT_TRUE(found);
}

TEST(MeshIo, ReadsBinaryStlWithZeroOrSmallCountUsingSize) {
  for (uint32_t count : {0u, 2u}) {
    auto r = read_mesh(write_file("stl", stl_binary("solid zero", count, square_facets())));
    EXPECT_EQ(r.format, "stl-binary");
    expect_square(r);
    bool found = false;
    for (const auto& w : r.repairs.warnings)
      found |= w.find("the file's size holds 4") != std::string::npos;
    EXPECT_TRUE(found) << "count " << count;
  }
}

TEST(MeshIo, RejectsPlyLyingHeader) {
  std::string s = ply_binary();
  s.replace(s.find("element face 4"), 14, "element face 2000000000");
  expect_input_error(write_file("ply", s), "PLY header declares 2000000000 face records");
  std::string a = ply_ascii();
  a.replace(a.find("element vertex 5"), 16, "element vertex 99999999");
  expect_input_error(write_file("ply", a), "declares 99999999 vertex records");
}

TEST(MeshIo, RejectsPlyHugeListLength) {
  std::string s = ply_binary();
  const size_t body = s.find("end_header\n") + 11;
  s[body + 5 * 12 + 13] = static_cast<char>(0xff);  // second face: list length 255
  expect_input_error(write_file("ply", s), "face 1: list 'vertex_indices' says 255 items");
}

TEST(MeshIo, RejectsTruncatedOff) {
  expect_input_error(write_file("off", "OFF\n3 5 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
                     "header says 5 faces, file holds 1 face record");
}

TEST(MeshIo, RejectsWrongPlyMagic) {
  expect_input_error(write_file("ply", "plx\nformat ascii 1.0\nend_header\n"), "not a PLY file");
}

TEST(MeshIo, RejectsUnknownExtension) {
  expect_input_error(write_file("3mf", "whatever"),
                     "unsupported file extension '.3mf' (supported: .obj, .stl, .ply, .off)");
}

TEST(MeshIo, RejectsMissingFile) {
  expect_input_error("/nonexistent/dir/part.stl", "/nonexistent/dir/part.stl: no such file");
}

// ---- Repairs ------------------------------------------------------------------------------------

TEST(MeshIo, TriangulatesQuads) {
  auto r = read_mesh(write_file("obj",
                                "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 1 1 0\nv 2 1 0\n"
                                "f 1 2 5 4\nf 2 3 6 5\n"));
  EXPECT_EQ(r.repairs.triangulated_polygons, 2);
  EXPECT_EQ(r.mesh.n_faces(), 4u);
  ASSERT_EQ(r.repairs.warnings.size(), 1u);
  EXPECT_NE(r.repairs.warnings[0].find("fan-triangulated 2 polygons"), std::string::npos);
  EXPECT_NEAR(surface_area(r.mesh), 2.0, 1e-12);
}

TEST(MeshIo, WeldsDuplicateStlVertices) {
  // 4 facets × 3 corners = 12 records for 5 distinct points: 7 merges. One corner is off by less
  // than the tolerance and is welded too.
  auto f = square_facets();
  f[2][2].x() += 1e-7;
  auto r = read_mesh(write_file("stl", stl_binary("bin", 4, f)));
  EXPECT_EQ(r.repairs.welded_vertices, 7);
  EXPECT_EQ(r.mesh.n_vertices(), 5u);
  EXPECT_EQ(boundary_loop_count(r.mesh), 1);
  EXPECT_GT(r.repairs.weld_tolerance_mm, 0.0);
  bool found = false;
  for (const auto& w : r.repairs.warnings) found |= w.find("merged 7 duplicate vertices") == 0;
  EXPECT_TRUE(found);
}

TEST(MeshIo, WeldsExactDuplicatesButNotNearOnesInIndexedMesh) {
  // A fan of 4 triangles around vertex 0 with a slit along the spoke to (1, 0, 0): vertex 6 is 1e-9
  // from vertex 1 and must stay separate (an indexed mesh's connectivity is the author's), while
  // vertex 5 duplicates vertex 4 exactly and is welded.
  auto r = mesh_from_soup(
      {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {0, -1, 0}, {1, 1e-9, 0}},
      {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 5, 6}}, "gen");
  EXPECT_EQ(r.repairs.welded_vertices, 1);
  EXPECT_EQ(r.repairs.weld_tolerance_mm, 0.0);
  EXPECT_EQ(r.mesh.n_vertices(), 6u);
  EXPECT_EQ(r.repairs.dropped_unused_vertices, 0);
  EXPECT_EQ(r.source_vertex, (std::vector<int>{0, 1, 2, 3, 4, 6}));
  EXPECT_EQ(boundary_loop_count(r.mesh), 1);
  EXPECT_EQ(r.repairs.flipped_faces, 0);
}

TEST(MeshIo, ToleranceWeldsASoupWithoutSharedVertices) {
  // Two triangles, each with its own corners, meeting along an edge up to 1e-9.
  auto r = mesh_from_soup({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1e-9, 0}, {1, 1, 0}, {0, 1, 0}},
                          {{0, 1, 2}, {3, 4, 5}}, "gen");
  EXPECT_EQ(r.repairs.welded_vertices, 2);
  EXPECT_GT(r.repairs.weld_tolerance_mm, 0.0);
  EXPECT_EQ(r.mesh.n_vertices(), 4u);
}

TEST(MeshIo, DropsUnusedVerticesKeepingOrder) {
  auto r =
      mesh_from_soup({{9, 9, 9}, {0, 0, 0}, {5, 5, 5}, {1, 0, 0}, {0, 1, 0}}, {{1, 3, 4}}, "gen");
  EXPECT_EQ(r.repairs.dropped_unused_vertices, 2);
  EXPECT_EQ(r.source_vertex, (std::vector<int>{1, 3, 4}));
  EXPECT_EQ(r.mesh.point(r.mesh.vertex_handle(1)), Vec3(1, 0, 0));
}

TEST(MeshIo, DropsZeroAreaFace) {
  // Face 3 is a sliver with collinear corners.
  auto r = read_mesh(write_file(
      "obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nf 1 2 3\nf 1 3 4\nf 1 2 5\n"));
  EXPECT_EQ(r.repairs.dropped_degenerate_faces, 1);
  EXPECT_EQ(r.mesh.n_faces(), 2u);
  bool found = false;
  for (const auto& w : r.repairs.warnings) found |= w.find("dropped 1 zero-area face") == 0;
  EXPECT_TRUE(found);
  EXPECT_EQ(r.repairs.dropped_unused_vertices, 1);
}

TEST(MeshIo, CountsFacesWithRepeatedCornerAsDegenerate) {
  // OpenMesh's OBJ reader drops "f 1 1 2" silently; we still count it.
  auto r = read_mesh(write_file("obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 1 2\n"));
  EXPECT_EQ(r.repairs.dropped_degenerate_faces, 1);
  EXPECT_EQ(r.mesh.n_faces(), 1u);
}

TEST(MeshIo, DropsDuplicateFace) {
  auto r = mesh_from_soup({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {1, 2, 0}}, "gen");
  EXPECT_EQ(r.repairs.dropped_duplicate_faces, 1);
  EXPECT_EQ(r.mesh.n_faces(), 1u);
}

TEST(MeshIo, RepairsInconsistentOrientation) {
  // The square of 4 triangles with faces 1 and 2 reversed: the majority orientation wins.
  auto r = read_mesh(write_file("obj",
                                "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0.5 0.25\n"
                                "f 1 2 5\nf 2 5 3\nf 3 5 4\nf 4 1 5\n"));
  EXPECT_EQ(r.repairs.flipped_faces, 2);
  EXPECT_EQ(boundary_loop_count(r.mesh), 1);
  for (auto f : r.mesh.faces()) EXPECT_GT(face_normal(r.mesh, f).z(), 0.0);
  bool found = false;
  for (const auto& w : r.repairs.warnings) found |= w.find("flipped 2 faces") == 0;
  EXPECT_TRUE(found);
}

namespace {
/// A closed tetrahedron, optionally inside-out.
std::string tetra_obj(bool inside_out) {
  std::string s = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n";
  const char* out = "f 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n";
  const char* in = "f 1 2 3\nf 1 4 2\nf 2 4 3\nf 3 4 1\n";
  return s + (inside_out ? in : out);
}
}  // namespace

TEST(MeshIo, OrientsClosedMeshOutward) {
  auto r = read_mesh(write_file("obj", tetra_obj(true)));
  EXPECT_EQ(r.repairs.flipped_faces, 4);
  auto ok = read_mesh(write_file("obj", tetra_obj(false)));
  EXPECT_EQ(ok.repairs.flipped_faces, 0);
  // Outward: the face on z = 0 points down.
  for (auto f : r.mesh.faces()) {
    const auto p = face_points(r.mesh, f);
    if (p[0].z() == 0 && p[1].z() == 0 && p[2].z() == 0) {
      EXPECT_LT(face_normal(r.mesh, f).z(), 0);
    }
  }
}

TEST(MeshIo, RejectsNonManifoldEdge) {
  expect_input_error(write_file("obj",
                                "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\n"
                                "f 1 2 3\nf 2 1 4\nf 1 2 5\n"),
                     "non-manifold edge between vertex 0 (0, 0, 0) and vertex 1 (1, 0, 0): shared "
                     "by 3 faces (allowed: at most 2)");
}

TEST(MeshIo, RejectsNonManifoldVertexBowTie) {
  expect_input_error(write_file("obj",
                                "v 0 0 0\nv 1 0 0\nv 1 1 0\nv -1 0 0\nv -1 -1 0\n"
                                "f 1 2 3\nf 1 4 5\n"),
                     "non-manifold vertex: two fans of faces meet at vertex 0 (0, 0, 0)");
}

TEST(MeshIo, RejectsMoebiusStrip) {
  // A strip of 5 quads (10 triangles) closed with a half twist.
  const int n = 5;
  std::string s;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    for (int side : {-1, 1}) {
      const double w = 0.3 * side;
      const double r = 1 + w * std::cos(t / 2);
      s += "v " + std::to_string(r * std::cos(t)) + " " + std::to_string(r * std::sin(t)) + " " +
           std::to_string(w * std::sin(t / 2)) + "\n";
    }
  }
  for (int i = 0; i < n; ++i) {
    const int a = 2 * i + 1, b = 2 * i + 2;
    // After a full turn the strip's sides swap: the last quad joins a to the other side's b.
    const int c = i + 1 < n ? 2 * (i + 1) + 1 : 2, d = i + 1 < n ? 2 * (i + 1) + 2 : 1;
    s += "f " + std::to_string(a) + " " + std::to_string(c) + " " + std::to_string(d) + " " +
         std::to_string(b) + "\n";
  }
  expect_input_error(write_file("obj", s), "non-orientable surface (like a Möbius strip)");
}

TEST(MeshIo, RejectsClosedMeshWhenOpenSurfaceRequired) {
  MeshReadOptions o;
  o.require_open_surface = true;
  expect_input_error(
      write_file("obj", tetra_obj(false)),
      "the surface is closed (no boundary loop); bdm and spiral need an open working "
      "surface",
      o);
  EXPECT_NO_THROW(read_mesh(write_file("obj", tetra_obj(false))));
  EXPECT_NO_THROW(read_mesh(write_file("obj", obj_text()), o));
}

TEST(MeshIo, MutatedFilesGiveResultOrInputErrorNeverCrash) {
  // A small mutation fuzz over every reader: each mutated file must either read or throw
  // InputError.
  std::mt19937 rng(12345);
  const std::vector<std::pair<std::string, std::string>> seeds = {
      {"obj", obj_text()},       {"off", off_text()},
      {"stl", stl_ascii_text()}, {"stl", stl_binary("bin", 4, square_facets())},
      {"ply", ply_ascii()},      {"ply", ply_binary()}};
  int read_ok = 0, rejected = 0;
  for (const auto& [ext, seed] : seeds) {
    for (int trial = 0; trial < 60; ++trial) {
      std::string s = seed;
      const int edits = 1 + static_cast<int>(rng() % 4);
      for (int e = 0; e < edits; ++e) {
        const size_t at = rng() % s.size();
        switch (rng() % 3) {
          case 0:
            s[at] = static_cast<char>(rng() % 256);
            break;
          case 1:
            s.erase(at, 1 + rng() % 8);
            break;
          default:
            s.resize(at + 1);
            break;
        }
        if (s.empty()) s = "x";
      }
      try {
        read_mesh(write_file(ext, s));
        ++read_ok;
      } catch (const InputError&) {
        ++rejected;
      }
    }
  }
  EXPECT_EQ(read_ok + rejected, 360);
}
