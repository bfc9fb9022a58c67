#include "export/output_dir.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.h"
#include "export/export_error.h"

using namespace spiralcool;
namespace fs = std::filesystem;

namespace {

/// A fresh, empty directory for the running test.
fs::path scratch() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(::testing::TempDir()) / "spiralcool_output_dir" / info->name();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const fs::path& p, const std::string& content) {
  std::ofstream(p, std::ios::binary) << content;
}

/// Names of the entries of a directory, sorted.
std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

// ---- StagedDirectory ----------------------------------------------------------------------------

TEST(OutputDir, CommitPutsTheFilesInPlace) {
  const fs::path dir = scratch(), out = dir / "out";
  {
    StagedDirectory staged(out, {});
    EXPECT_TRUE(fs::is_directory(staged.path()));
    EXPECT_EQ(staged.path().parent_path(), fs::weakly_canonical(dir));
    EXPECT_EQ(staged.file("axes.csv"), staged.path() / "axes.csv");
    write_file(staged.file("axes.csv"), "channel,point,x,y,z\n");
    write_file(staged.file("report.json"), "{}");
    EXPECT_FALSE(fs::exists(out));  // nothing looks finished before the commit
    staged.commit();
    EXPECT_FALSE(fs::exists(staged.path()));
  }
  EXPECT_EQ(entries(out), (std::vector<std::string>{kManifest, "axes.csv", "report.json"}));
  EXPECT_EQ(read(out / "axes.csv"), "channel,point,x,y,z\n");
  EXPECT_EQ(entries(dir), std::vector<std::string>{"out"});  // no staging or old folder left
  // The manifest lists what was written.
  const std::string manifest = read(out / kManifest);
  EXPECT_NE(manifest.find("axes.csv\n"), std::string::npos);
  EXPECT_NE(manifest.find("report.json\n"), std::string::npos);
}

TEST(OutputDir, CommitReplacesItsOwnFilesAndKeepsTheUsers) {
  const fs::path dir = scratch(), out = dir / "out";
  {
    StagedDirectory first(out, {});
    write_file(first.file("stale.csv"), "old");
    write_file(first.file("axes.csv"), "old");
    first.commit();
  }
  write(out / "notes.txt", "the user's");
  {
    StagedDirectory staged(out, {});
    write_file(staged.file("axes.csv"), "new");
    staged.commit();
  }
  // Its own files of the earlier run replaced (the one not written again removed), the user's kept.
  EXPECT_EQ(entries(out), (std::vector<std::string>{kManifest, "axes.csv", "notes.txt"}));
  EXPECT_EQ(read(out / "axes.csv"), "new");
  EXPECT_EQ(read(out / "notes.txt"), "the user's");
  EXPECT_EQ(entries(dir), std::vector<std::string>{"out"});
}

TEST(OutputDir, FilesInASubdirectoryAreListedReplacedAndRemoved) {
  const fs::path dir = scratch(), out = dir / "out";
  {
    StagedDirectory first(out, {});
    write_file(first.file("maps/cavity.svg"), "old cavity");  // the folder is made on the way
    write_file(first.file("maps/core.svg"), "old core");
    write_file(first.file("axes.csv"), "old");
    first.commit();
  }
  EXPECT_EQ(entries(out / "maps"), (std::vector<std::string>{"cavity.svg", "core.svg"}));
  EXPECT_NE(read(out / kManifest).find("\nmaps/cavity.svg\n"), std::string::npos);
  write(out / "maps" / "notes.txt", "the user's");
  {
    StagedDirectory second(out, {});
    write_file(second.file("maps/cavity.svg"), "new cavity");
    write_file(second.file("axes.csv"), "new");
    second.commit();
  }
  // Its own map replaced, the one not written again removed, the user's file in the folder kept.
  EXPECT_EQ(entries(out / "maps"), (std::vector<std::string>{"cavity.svg", "notes.txt"}));
  EXPECT_EQ(read(out / "maps" / "cavity.svg"), "new cavity");
  {
    StagedDirectory third(out, {});
    write_file(third.file("axes.csv"), "newer");
    third.commit();
  }
  EXPECT_EQ(entries(out / "maps"), std::vector<std::string>{"notes.txt"});
  fs::remove(out / "maps" / "notes.txt");
  {
    StagedDirectory fourth(out, {});
    write_file(fourth.file("maps/cavity.svg"), "again");
    fourth.commit();
  }
  {
    StagedDirectory fifth(out, {});
    write_file(fifth.file("axes.csv"), "last");
    fifth.commit();
  }
  // A folder that held only SpiralCool's maps goes with them.
  EXPECT_EQ(entries(out), (std::vector<std::string>{kManifest, "axes.csv"}));
  EXPECT_EQ(entries(dir), std::vector<std::string>{"out"});
}

TEST(OutputDir, RefusesAFileOfTheUsersWhereASubdirectoryGoes) {
  const fs::path dir = scratch(), out = dir / "out";
  {
    StagedDirectory first(out, {});
    write_file(first.file("axes.csv"), "old");
    first.commit();
  }
  write(out / "maps", "the user's file");
  StagedDirectory second(out, {});
  write_file(second.file("maps/cavity.svg"), "map");
  EXPECT_THROW(second.commit(), InputError);
  EXPECT_EQ(read(out / "maps"), "the user's file");
  EXPECT_EQ(read(out / "axes.csv"), "old");
}

TEST(OutputDir, RefusesANonEmptyDirectoryItDidNotWrite) {
  const fs::path dir = scratch(), out = dir / "out";
  fs::create_directories(out);
  write(out / "part.step", "the user's CAD file");
  EXPECT_THROW(StagedDirectory(out, {}), InputError);
  EXPECT_EQ(entries(out), std::vector<std::string>{"part.step"});
  EXPECT_EQ(entries(dir), std::vector<std::string>{"out"});  // nothing staged
}

TEST(OutputDir, WithoutCommitNothingIsLeftAndTheOldResultStays) {
  const fs::path dir = scratch(), out = dir / "out";
  {
    StagedDirectory staged(out, {});
    write_file(staged.file("axes.csv"), "half");
  }  // a failed run: destroyed without commit
  EXPECT_TRUE(entries(dir).empty());
  {
    StagedDirectory earlier(out, {});
    write_file(earlier.file("axes.csv"), "previous");
    earlier.commit();
  }
  {
    StagedDirectory staged(out, {});
    write_file(staged.file("axes.csv"), "half");
  }
  EXPECT_EQ(entries(dir), std::vector<std::string>{"out"});
  EXPECT_EQ(read(out / "axes.csv"), "previous");
}

TEST(OutputDir, CreatesMissingParentDirectories) {
  const fs::path dir = scratch(), out = dir / "a" / "b" / "out";
  StagedDirectory staged(out, {});
  write_file(staged.file("x.csv"), "x");
  staged.commit();
  EXPECT_EQ(read(out / "x.csv"), "x");
}

TEST(OutputDir, RefusesAnOutDirThatHoldsAnInput) {
  const fs::path dir = scratch(), out = dir / "out";
  fs::create_directories(out / "parts");
  write(out / "parts" / "part.stl", "solid");
  for (const fs::path& input :
       {out / "parts" / "part.stl", out / "." / "parts" / "part.stl", dir / "x" / ".." / "out"}) {
    EXPECT_THROW(StagedDirectory(out, {input}), InputError) << input;
  }
  // Given relative to the working directory, too.
  const fs::path cwd = fs::current_path();
  fs::current_path(dir);
  EXPECT_THROW(StagedDirectory("out", {"out/parts/part.stl"}), InputError);
  fs::current_path(cwd);
  // Nothing was staged, and the input is untouched.
  EXPECT_EQ(entries(dir), std::vector<std::string>{"out"});
  EXPECT_EQ(read(out / "parts" / "part.stl"), "solid");
}

TEST(OutputDir, RefusesAnOutDirThatIsTheInputFile) {
  const fs::path dir = scratch(), part = dir / "part.stl";
  write(part, "solid");
  EXPECT_THROW(StagedDirectory(part, {part}), InputError);
  EXPECT_EQ(read(part), "solid");
}

TEST(OutputDir, AcceptsAnInputBesideTheOutDirWhoseNameStartsTheSame) {
  // "out" does not hold "outside/part.stl", nor does "out" hold its parent's files.
  const fs::path dir = scratch(), out = dir / "out";
  fs::create_directories(dir / "outside");
  write(dir / "outside" / "part.stl", "solid");
  write(dir / "part.stl", "solid");
  EXPECT_NO_THROW(StagedDirectory(out, {dir / "outside" / "part.stl", dir / "part.stl", ""}));
}

TEST(OutputDir, RefusesAnOutDirThatIsAFile) {
  // A user mistake, found before any work: an input error, and the file untouched.
  const fs::path dir = scratch(), out = dir / "out";
  write(out, "a file, not a directory");
  EXPECT_THROW(StagedDirectory(out, {}), InputError);
  EXPECT_EQ(read(out), "a file, not a directory");
  EXPECT_EQ(entries(dir), std::vector<std::string>{"out"});
}

TEST(OutputDir, RefusesAnOutDirBelowAFile) {
  const fs::path dir = scratch();
  write(dir / "file", "x");
  EXPECT_THROW(StagedDirectory(dir / "file" / "out", {}), InputError);
  EXPECT_EQ(read(dir / "file"), "x");
}

// ---- Single files -------------------------------------------------------------------------------

TEST(OutputDir, WriteFileAtomicallyReplacesTheFileWhole) {
  const fs::path dir = scratch(), path = dir / "bdm.csv";
  write_file_atomically(path, "first\n", {});
  EXPECT_EQ(read(path), "first\n");
  write_file_atomically(path, "second\n", {});
  EXPECT_EQ(read(path), "second\n");
  EXPECT_EQ(entries(dir), std::vector<std::string>{"bdm.csv"});  // no partial sibling left
  write_file_atomically(dir / "new" / "deeper.csv", "x", {});    // parents are created
  EXPECT_EQ(read(dir / "new" / "deeper.csv"), "x");
}

TEST(OutputDir, WriteFileAtomicallyRefusesToOverwriteAnInput) {
  const fs::path dir = scratch(), part = dir / "part.obj";
  write(part, "v 0 0 0\n");
  EXPECT_THROW(write_file_atomically(part, "x", {part}), InputError);
  EXPECT_THROW(write_file_atomically(dir / "." / "part.obj", "x", {part}), InputError);
  EXPECT_EQ(read(part), "v 0 0 0\n");
  EXPECT_EQ(entries(dir), std::vector<std::string>{"part.obj"});
  EXPECT_NO_THROW(write_file_atomically(dir / "other.csv", "x", {part}));
}

TEST(OutputDir, AFailedWriteLeavesNoPartialFile) {
  const fs::path dir = scratch();
  // The destination is a directory: refused as the user's mistake before anything is written.
  fs::create_directories(dir / "taken");
  EXPECT_THROW(write_file_atomically(dir / "taken", "x", {}), InputError);
  EXPECT_EQ(entries(dir), std::vector<std::string>{"taken"});
  EXPECT_TRUE(entries(dir / "taken").empty());
  // Below a regular file nothing can be written at all.
  write(dir / "file", "keep");
  EXPECT_ANY_THROW(write_file_atomically(dir / "file" / "x.csv", "x", {}));
  EXPECT_EQ(entries(dir), (std::vector<std::string>{"file", "taken"}));
  EXPECT_EQ(read(dir / "file"), "keep");
}

TEST(OutputDir, WriteFileIntoAMissingDirectoryIsAnExportError) {
  const fs::path dir = scratch();
  EXPECT_THROW(write_file(dir / "missing" / "x.csv", "x"), ExportError);
}
