// The bad-input corpus (tests/corpus/bad, made by tests/corpus/make_corpus.py): every malformed,
// hostile or hopeless file gets the contract's treatment, each within 2 s and 200 MB.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Row {
  std::string file, command, expect;
  int status = 0;
};

std::vector<Row> corpus_rows() {
  std::ifstream in(std::string(SPIRALCOOL_CORPUS) + "/bad-inputs.tsv");
  std::vector<Row> rows;
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, '\t')) cells.push_back(cell);
    if (cells.size() < 3) continue;
    cells.resize(4);
    rows.push_back({cells[0], cells[1], cells[3], std::stoi(cells[2])});
  }
  return rows;
}

struct Ran {
  int status = -1;
  double seconds = 0, peak_mb = 0;
  std::string err;
};

/// Runs the tool with `args`, stderr to a file, and measures the child's own wall time and peak
/// resident memory (wait4's rusage).
Ran run_measured(const std::vector<std::string>& args, const fs::path& err_file) {
  std::vector<char*> argv;
  std::string exe = SPIRALCOOL_EXE;
  argv.push_back(exe.data());
  std::vector<std::string> copy = args;
  for (std::string& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    // A hang ends in SIGXCPU after 30 s of CPU and fails the row, instead of stalling the suite.
    const rlimit cpu{30, 30};
    setrlimit(RLIMIT_CPU, &cpu);
    const int fd = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int null = ::open("/dev/null", O_WRONLY);
    dup2(fd, 2);
    dup2(null, 1);
    execv(argv[0], argv.data());
    _exit(127);
  }
  Ran r;
  if (pid < 0) return r;  // status -1: the row fails
  int st = 0;
  rusage use{};
  wait4(pid, &st, 0, &use);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.peak_mb = use.ru_maxrss / 1024.0;
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream in(err_file);
  r.err.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return r;
}

int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace

TEST(Corpus, EveryBadInputGetsItsTreatment) {
  const std::vector<Row> rows = corpus_rows();
  ASSERT_GE(rows.size(), 40u);
  // Sanitizers slow the tool several times and add their shadow memory.
#ifdef SPIRALCOOL_SANITIZED
  const double slack = 8;
#else
  const double slack = 1;
#endif
  const fs::path scratch =
      fs::temp_directory_path() / ("spiralcool_corpus_" + std::to_string(getpid()));
  fs::create_directories(scratch);
  int refused = 0, hopeless = 0, repaired = 0;
  double slowest = 0, largest = 0;
  for (const Row& row : rows) {
    SCOPED_TRACE(row.file);
    const std::string file = std::string(SPIRALCOOL_CORPUS) + "/bad/" + row.file;
    const fs::path out = scratch / (row.file + "_out");
    std::vector<std::string> args;
    if (row.command == "spiral")
      args = {"spiral", file, "--pitch", "20", "--out", out.string()};
    else if (row.command == "run")
      args = {"run", file, "--out", out.string()};
    else
      args = {"run", "--job", file, "--out", out.string()};
    const Ran r = run_measured(args, scratch / "stderr.txt");
    EXPECT_EQ(r.status, row.status) << r.err;
    EXPECT_NE(r.err.find(row.expect), std::string::npos) << row.expect << " in\n" << r.err;
    EXPECT_LT(r.seconds, 2.0 * slack);
    EXPECT_LT(r.peak_mb, 200.0 * slack);
    slowest = std::max(slowest, r.seconds);
    largest = std::max(largest, r.peak_mb);
    if (row.status == 2) {
      ++refused;
      // One line, naming the file, and nothing written.
      EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
      EXPECT_NE(r.err.find(row.file), std::string::npos) << r.err;
      EXPECT_EQ(count_lines(r.err.substr(r.err.find("error: "))), 1) << r.err;
      EXPECT_FALSE(fs::exists(out));
    } else {
      (row.status == 1 ? hopeless : repaired) += 1;
      // Written whole: the report is the last file in, by the output's staged rename.
      EXPECT_TRUE(fs::exists(out / "report.json"));
    }
    // No staging folder (".NAME.partial-…", export/output_dir.h) left beside the output.
    for (const auto& e : fs::directory_iterator(scratch))
      EXPECT_EQ(e.path().filename().string().find(".partial-"), std::string::npos) << e.path();
  }
  std::printf(
      "corpus: %zu files: %d refused (exit 2), %d hopeless (exit 1), %d read with repairs "
      "(exit 0); slowest %.2f s, largest %.0f MB\n",
      rows.size(), refused, hopeless, repaired, slowest, largest);
  fs::remove_all(scratch);
}
