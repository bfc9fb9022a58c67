#include "step/step_part.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/errors.h"
#include "tests/step/step_fixtures.h"

using namespace spiralcool;
namespace fs = std::filesystem;

namespace {
fs::path scratch() {
  const fs::path p = fs::temp_directory_path() / ("spiralcool_step_" + std::to_string(::getpid()));
  fs::create_directories(p);
  return p;
}
}  // namespace

TEST(StepPart, BoxIsReadAsAClosedMeshOfItsSize) {
  const fs::path p = scratch() / "box.step";
  ASSERT_TRUE(fixtures::write_box_step(p.string(), 120, 80, 40));
  const MeshReadResult r = read_step_part(p.string());
  EXPECT_EQ(r.format, "step");
  EXPECT_EQ(boundary_loop_count(r.mesh), 0);  // the faces' shared edges are welded
  EXPECT_NEAR(surface_area(r.mesh), 2 * (120 * 80 + 80 * 40 + 40 * 120), 1e-6);
  Vec3 lo = r.mesh.point(*r.mesh.vertices_begin()), hi = lo;
  for (auto v : r.mesh.vertices()) {
    lo = lo.cwiseMin(r.mesh.point(v));
    hi = hi.cwiseMax(r.mesh.point(v));
  }
  EXPECT_NEAR((hi - lo).x(), 120, 1e-9);
  EXPECT_NEAR((hi - lo).y(), 80, 1e-9);
  EXPECT_NEAR((hi - lo).z(), 40, 1e-9);
  // Outward: the normals of the top faces point up.
  for (auto f : r.mesh.faces()) {
    const auto c = face_points(r.mesh, f);
    if (std::abs(c[0].z() - 40) < 1e-9 && std::abs(c[1].z() - 40) < 1e-9 &&
        std::abs(c[2].z() - 40) < 1e-9) {
      EXPECT_GT(face_normal(r.mesh, f).z(), 0.99);
    }
  }
}

TEST(StepPart, FilesWithoutASolidOrNotStepAreRefused) {
  const fs::path face = scratch() / "face.step";
  ASSERT_TRUE(fixtures::write_face_step(face.string()));
  try {
    read_step_part(face.string());
    FAIL() << "a STEP file without solid was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("holds no solid"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("face.step"), std::string::npos) << e.what();
  }
  const fs::path junk = scratch() / "junk.stp";
  std::ofstream(junk) << "this is not STEP\n";
  EXPECT_THROW(read_step_part(junk.string()), InputError);
  std::ofstream(scratch() / "empty.step");
  EXPECT_THROW(read_step_part((scratch() / "empty.step").string()), InputError);
  EXPECT_TRUE(is_step_path("A.STP"));
  EXPECT_FALSE(is_step_path("a.stl"));
}
