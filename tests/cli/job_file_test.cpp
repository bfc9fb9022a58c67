#include "cli/job_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/errors.h"

using namespace spiralcool;
using namespace spiralcool::cli;
namespace fs = std::filesystem;

namespace {

Job job_of(const std::string& name, const std::string& text) {
  // The process id in the name: the release and sanitizer suites may run side by side.
  const fs::path p = fs::temp_directory_path() / ("spiralcool_job_file_test_" +
                                                  std::to_string(getpid()) + "_" + name + ".toml");
  std::ofstream(p) << text;
  Job j = read_job(p.string());
  fs::remove(p);
  return j;
}

}  // namespace

// The coolant runs in the tube: the bore the rules and the flow use is the tube's inner diameter.
TEST(JobFile, TheBoreAndTheTubeFollowEachOther) {
  // Neither given: the helmet's 10 mm bore in its 12 × 1 tube.
  Job j = job_of("none", "");
  EXPECT_EQ(j.bore_mm, 10);
  EXPECT_EQ(j.tube_od_mm, 12);
  // The od given: the bore follows it.
  j = job_of("od", "[tube]\nod = 15\n");
  EXPECT_EQ(j.bore_mm, 13);
  // The bore given, or the part's: the od follows it at the job's wall, and min_clr the od.
  j = job_of("bore", "[channel]\nbore = 6\n");
  EXPECT_EQ(j.tube_od_mm, 8);
  EXPECT_EQ(j.min_clr(), 24);
  j = job_of("bore_wall", "[channel]\nbore = 8\n[tube]\nwall = 1.5\n");
  EXPECT_EQ(j.tube_od_mm, 11);
  j = job_of("cover", "[part]\nbuiltin = \"phone-cover\"\n");
  EXPECT_EQ(j.bore_mm, 8);
  EXPECT_EQ(j.tube_od_mm, 10);
  EXPECT_EQ(part_job("phone-cover").tube_od_mm, 10);
  EXPECT_EQ(part_job("helmet").tube_od_mm, 12);
  // Both given and agreeing: kept.
  j = job_of("both", "[channel]\nbore = 7.5\n[tube]\nod = 9.5\nwall = 1\n");
  EXPECT_EQ(j.bore_mm, 7.5);
  // Both given and not agreeing: refused, naming both.
  try {
    job_of("clash", "[channel]\nbore = 10\n[tube]\nod = 0.5\nwall = 0.1\n");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("[channel] bore: 10 mm is not the tube's inner diameter"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("[tube] od: od 0.5 mm - 2 x wall 0.1 mm = 0.3 mm"), std::string::npos)
        << what;
  }
}
