#include "step/step_part.h"

#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Tool.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <Poly_Triangulation.hxx>
#include <STEPControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/errors.h"
#include "core/format.h"
#include "step/muted_messenger.h"

namespace spiralcool {

namespace {

/// OpenCASCADE's STEP parser takes a NaN or an infinity where a real belongs, and its transfer
/// then hangs or crashes (design/bad-input.md): the file's numbers are checked first, as text.
/// Each bare word or number outside strings and comments in the DATA section is looked at; a
/// number that is not finite or beyond 1e12 mm, or a word NAN or INF, is refused with its line.
void check_step_numbers(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot be opened");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  size_t i = text.find("DATA;");
  if (i == std::string::npos) return;  // the reader says what is wrong with it
  int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + i, '\n'));
  auto word_char = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '+' ||
           c == '-';
  };
  const size_t n = text.size();
  while (i < n) {
    const char c = text[i];
    if (c == '\n') {
      ++line, ++i;
    } else if (c == '\'') {  // a string; '' inside it is a quote
      for (++i; i < n; ++i) {
        if (text[i] == '\n') ++line;
        if (text[i] == '\'') {
          if (i + 1 < n && text[i + 1] == '\'') {
            ++i;
            continue;
          }
          break;
        }
      }
      ++i;
    } else if (c == '/' && i + 1 < n && text[i + 1] == '*') {
      const size_t end = text.find("*/", i + 2);
      const size_t stop = end == std::string::npos ? n : end + 2;
      line += static_cast<int>(std::count(text.begin() + i, text.begin() + stop, '\n'));
      i = stop;
    } else if (c == '#') {  // an entity name or reference
      for (++i; i < n && std::isdigit(static_cast<unsigned char>(text[i])); ++i) {
      }
    } else if (word_char(c)) {
      size_t j = i;
      while (j < n && word_char(text[j])) ++j;
      const std::string token = text.substr(i, j - i);
      std::string upper = token;
      for (char& ch : upper) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
      const bool enum_word = token.size() >= 2 && token.front() == '.' && token.back() == '.';
      const bool entity = j < n && text[j] == '(';
      auto refuse = [&](const std::string& what) {
        throw InputError(path + ": line " + std::to_string(line) + ": " + what +
                         " (allowed: finite numbers with |x| <= 1e12)");
      };
      if (!enum_word && !entity) {
        std::string bare = upper;
        if (!bare.empty() && (bare[0] == '+' || bare[0] == '-')) bare.erase(0, 1);
        if (bare == "NAN" || bare == "INF" || bare == "INFINITY")
          refuse("a non-finite number '" + token + "'");
        if (std::isdigit(static_cast<unsigned char>(bare.empty() ? 'x' : bare[0])) ||
            (bare.size() > 1 && bare[0] == '.' &&
             std::isdigit(static_cast<unsigned char>(bare[1])))) {
          const double v = std::strtod(token.c_str(), nullptr);
          if (!std::isfinite(v) || std::abs(v) > 1e12) refuse("the number " + token);
        }
      }
      i = j;
    } else {
      ++i;
    }
  }
}

}  // namespace

namespace {

/// The soup of a STEP file's solids, tessellated: what the child process computes.
struct StepSoup {
  std::vector<Vec3> points;
  std::vector<std::vector<int>> faces;
};

StepSoup read_step_soup(const std::string& path, const StepReadOptions& o) {
  StepSoup soup;
  std::vector<Vec3>& points = soup.points;
  std::vector<std::vector<int>>& faces = soup.faces;
  const MutedMessenger muted;
  try {
    STEPControl_Reader reader;
    if (reader.ReadFile(path.c_str()) != IFSelect_RetDone)
      throw InputError(path + ": not a readable STEP file");
    reader.TransferRoots();
    const TopoDS_Shape shape = reader.OneShape();
    int solids = 0;
    for (TopExp_Explorer e(shape, TopAbs_SOLID); e.More(); e.Next()) ++solids;
    if (solids == 0)
      throw InputError(path + ": the STEP file holds no solid (a part must be a closed solid)");
    BRepMesh_IncrementalMesh mesher(shape, o.deflection_mm, false, o.angle_deg * M_PI / 180.0,
                                    false);
    // Only the faces of solids: loose faces and wires beside them are not the part.
    for (TopExp_Explorer s(shape, TopAbs_SOLID); s.More(); s.Next())
      for (TopExp_Explorer e(s.Current(), TopAbs_FACE); e.More(); e.Next()) {
        const TopoDS_Face face = TopoDS::Face(e.Current());
        TopLoc_Location loc;
        const Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(face, loc);
        if (tri.IsNull()) continue;
        const gp_Trsf trsf = loc.Transformation();
        const int base = static_cast<int>(points.size());
        for (int i = 1; i <= tri->NbNodes(); ++i) {
          const gp_Pnt p = tri->Node(i).Transformed(trsf);
          points.emplace_back(p.X(), p.Y(), p.Z());
        }
        const bool reversed = face.Orientation() == TopAbs_REVERSED;
        for (int i = 1; i <= tri->NbTriangles(); ++i) {
          int a = 0, b = 0, c = 0;
          tri->Triangle(i).Get(a, b, c);
          if (reversed) std::swap(b, c);
          faces.push_back({base + a - 1, base + b - 1, base + c - 1});
        }
      }
  } catch (const Standard_Failure& e) {
    throw InputError(path + ": OpenCASCADE could not read it: " +
                     std::string(e.GetMessageString() ? e.GetMessageString() : "unknown failure"));
  }
  if (faces.empty()) throw InputError(path + ": the STEP solids tessellate to no triangle");
  return soup;
}

/// Writes all of `n` bytes, or fails quietly (the parent then reads a short message).
void write_all(int fd, const void* data, size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t k = ::write(fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return;
    p += k;
    n -= static_cast<size_t>(k);
  }
}

/// The child's side: the soup, or the one-line refusal, down the pipe. Its first byte says which.
/// The child's first acts: a crash is its own death, not a report of the parent's sanitizer or
/// fuzzer (their handlers are inherited through fork, and would print or write files); it prints
/// nothing (the parent says what went wrong, in one line); it dies with its parent, and within
/// its time limit of CPU even if nobody waits for it.
void become_reader_child(int keep_fd, double time_limit_s) {
  for (int sig : {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT, SIGTERM}) std::signal(sig, SIG_DFL);
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  const int null = ::open("/dev/null", O_WRONLY);
  if (null >= 0) {
    ::dup2(null, 1);
    ::dup2(null, 2);
    if (null > 2) ::close(null);
  }
  // Other descriptors inherited from the parent (another reader's pipe) are not ours to hold.
  for (int fd = 3; fd < 1024; ++fd)
    if (fd != keep_fd) ::close(fd);
  const rlim_t cpu = static_cast<rlim_t>(std::ceil(time_limit_s)) + 1;
  const rlimit limit{cpu, cpu};
  ::setrlimit(RLIMIT_CPU, &limit);
}

void send_soup(int fd, const std::string& path, const StepReadOptions& o) {
  try {
    const StepSoup soup = read_step_soup(path, o);
    const uint64_t np = soup.points.size(), nf = soup.faces.size();
    write_all(fd, "S", 1);
    write_all(fd, &np, sizeof np);
    write_all(fd, &nf, sizeof nf);
    for (const Vec3& q : soup.points) write_all(fd, q.data(), 3 * sizeof(double));
    for (const auto& f : soup.faces) {
      const int32_t t[3] = {f[0], f[1], f[2]};
      write_all(fd, t, sizeof t);
    }
  } catch (const std::exception& e) {
    // InputError names the file already; anything else (bad_alloc) gets it here.
    std::string what = e.what();
    if (what.rfind(path + ":", 0) != 0) what = path + ": OpenCASCADE failed reading it: " + what;
    write_all(fd, "E", 1);
    write_all(fd, what.data(), what.size());
  } catch (...) {
    const std::string what = path + ": OpenCASCADE failed reading it";
    write_all(fd, "E", 1);
    write_all(fd, what.data(), what.size());
  }
}

}  // namespace

MeshReadResult read_step_part(const std::string& path, const StepReadOptions& o) {
  if (!(o.deflection_mm > 0) || !std::isfinite(o.deflection_mm))
    throw InputError(path + ": deflection " + std::to_string(o.deflection_mm) + " mm; must be > 0");
  check_step_numbers(path);
  // OpenCASCADE's translator dereferences what a malformed file leaves null (a segmentation fault
  // found by fuzz_step within 36 inputs) and can loop on others (design/bad-input.md). It reads in
  // a child process, so that a crash or a hang there is one line here and the tool lives on.
  if (!(o.time_limit_s > 0) || !std::isfinite(o.time_limit_s))
    throw InputError(path + ": time limit " + short_number(o.time_limit_s) + " s; must be > 0");
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    throw InputError(path + ": cannot start the STEP reader (pipe)");
  std::fflush(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw InputError(path + ": cannot start the STEP reader (fork)");
  }
  if (pid == 0) {
    become_reader_child(fds[1], o.time_limit_s);
    if (::getppid() != parent) ::_exit(1);  // the parent died before PR_SET_PDEATHSIG took hold
    send_soup(fds[1], path, o);
    ::close(fds[1]);
    ::_exit(0);  // no destructors or atexit handlers of the parent's state
  }
  ::close(fds[1]);
  // Whatever happens below (an allocation failing included), the child is stopped and reaped and
  // the pipe closed.
  struct Reaper {
    pid_t pid;
    int fd;
    bool reaped = false;
    int status = 0;
    void reap(bool kill_first) {
      if (fd >= 0) ::close(fd), fd = -1;
      if (reaped) return;
      if (kill_first) ::kill(pid, SIGKILL);
      while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      reaped = true;
    }
    ~Reaper() { reap(true); }
  } child{pid, fds[0]};
  std::string bytes;
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(o.time_limit_s);
  bool timed_out = false;
  char buf[1 << 16];
  for (;;) {
    const double left =
        std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) {
      timed_out = true;
      break;
    }
    pollfd pfd{child.fd, POLLIN, 0};
    const int ready = ::poll(&pfd, 1, static_cast<int>(std::min(left, 1.0) * 1000) + 1);
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    const ssize_t k = ::read(child.fd, buf, sizeof buf);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) break;
    bytes.append(buf, static_cast<size_t>(k));
  }
  child.reap(timed_out);
  const int status = child.status;
  // The child's own CPU limit (SIGXCPU) is the same deadline seen from inside.
  if (timed_out || (WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU))
    throw InputError(path + ": OpenCASCADE did not finish reading it in " +
                     short_number(o.time_limit_s) + " s (stopped)");
  if (WIFSIGNALED(status))
    throw InputError(path + ": OpenCASCADE crashed reading it (signal " +
                     std::to_string(WTERMSIG(status)) + "): the file is malformed");
  if (bytes.empty() || (bytes[0] != 'S' && bytes[0] != 'E'))
    throw InputError(path + ": OpenCASCADE failed reading it (its reader ended with status " +
                     std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                     " and no answer): the file is malformed");
  if (bytes[0] == 'E') throw InputError(bytes.substr(1));
  size_t at = 1;
  auto take = [&](void* out, size_t n) {
    if (at + n > bytes.size()) throw InputError(path + ": the STEP reader's answer is short");
    std::memcpy(out, bytes.data() + at, n);
    at += n;
  };
  uint64_t np = 0, nf = 0;
  take(&np, sizeof np);
  take(&nf, sizeof nf);
  if (np > bytes.size() || nf > bytes.size())
    throw InputError(path + ": the STEP reader's answer is short");
  std::vector<Vec3> points(np);
  std::vector<std::vector<int>> faces(nf);
  for (Vec3& q : points) take(q.data(), 3 * sizeof(double));
  for (auto& f : faces) {
    int32_t t[3];
    take(t, sizeof t);
    f = {t[0], t[1], t[2]};
  }
  if (faces.empty()) throw InputError(path + ": the STEP solids tessellate to no triangle");
  MeshReadResult r = mesh_from_soup(std::move(points), std::move(faces), path);
  r.format = "step";
  return r;
}

}  // namespace spiralcool
