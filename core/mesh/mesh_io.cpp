#include "core/mesh/mesh_io.h"

#include <sys/stat.h>
#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>
#include <string>
#include <unordered_map>
#include <utility>

#include "core/errors.h"
#include "core/union_find.h"

namespace spiralcool {
namespace {

/// Largest coordinate magnitude we accept (mm). Anything bigger is a unit or export bug, and
/// squaring it (areas, diagonals) would overflow long before the geometry made sense.
constexpr double kMaxCoordinate = 1e12;

[[noreturn]] void fail(const std::string& what, const std::string& problem) {
  throw InputError(what + ": " + problem);
}

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

std::string point_str(const Vec3& p) {
  return "(" + num(p.x()) + ", " + num(p.y()) + ", " + num(p.z()) + ")";
}

std::string plural(long long n, const std::string& word) {
  if (n == 1) return "1 " + word;
  const bool ex = word.size() > 2 && word.compare(word.size() - 2, 2, "ex") == 0;
  return std::to_string(n) + " " + (ex ? word.substr(0, word.size() - 2) + "ices" : word + "s");
}

/// Checks one coordinate; `where` describes the element ("line 7: vertex 3").
void check_coordinate(const std::string& what, const std::string& where, double x) {
  if (!std::isfinite(x))
    fail(what, where + " has a non-finite coordinate " + num(x) +
                   " (allowed: finite numbers with |x| <= 1e12)");
  if (std::fabs(x) > kMaxCoordinate)
    fail(what, where + " has coordinate " + num(x) + " (allowed: |x| <= 1e12)");
}

void check_point(const std::string& what, const std::string& where, const Vec3& p) {
  for (int k = 0; k < 3; ++k) check_coordinate(what, where, p[k]);
}

// ---------------------------------------------------------------------------------------------
// Soup collection through OpenMesh.

struct Soup {
  std::vector<Vec3> points;
  std::vector<std::vector<int>> polygons;
};

/// Collects what an OpenMesh reader produces as a raw soup instead of a half-edge mesh, because the
/// mesh importer silently refuses (or detaches) non-manifold faces, which we must detect and
/// report. Invalid handles are kept as index -1 so the validation can name them. Header counts
/// passed to reserve() are ignored: a lying header must not allocate.
class SoupImporter : public OpenMesh::IO::BaseImporter {
 public:
  Soup soup;
  bool used_halfedge_faces = false;

  OpenMesh::VertexHandle add_vertex(const OpenMesh::Vec3f& p) override {
    return push(Vec3(p[0], p[1], p[2]));
  }
  OpenMesh::VertexHandle add_vertex(const OpenMesh::Vec3d& p) override {
    return push(Vec3(p[0], p[1], p[2]));
  }
  OpenMesh::VertexHandle add_vertex() override { return push(Vec3::Zero()); }
  void set_point(OpenMesh::VertexHandle v, const OpenMesh::Vec3f& p) override {
    if (v.idx() >= 0 && v.idx() < static_cast<int>(soup.points.size()))
      soup.points[v.idx()] = Vec3(p[0], p[1], p[2]);
  }
  OpenMesh::FaceHandle add_face(const VHandles& vs) override {
    std::vector<int> f;
    f.reserve(vs.size());
    for (auto v : vs) f.push_back(v.idx());
    soup.polygons.push_back(std::move(f));
    return OpenMesh::FaceHandle(static_cast<int>(soup.polygons.size()) - 1);
  }
  OpenMesh::FaceHandle add_face(OpenMesh::HalfedgeHandle) override {
    used_halfedge_faces = true;  // only the OM format builds faces this way; we never read it
    return OpenMesh::FaceHandle();
  }
  OpenMesh::HalfedgeHandle add_edge(OpenMesh::VertexHandle, OpenMesh::VertexHandle) override {
    return OpenMesh::HalfedgeHandle();
  }
  size_t n_vertices() const override { return soup.points.size(); }
  size_t n_faces() const override { return soup.polygons.size(); }
  size_t n_edges() const override { return 0; }
  void reserve(unsigned int, unsigned int, unsigned int) override {}

  // Attributes we deliberately ignore: normals are recomputed, colours and textures are irrelevant.
  void add_face_texcoords(OpenMesh::FaceHandle, OpenMesh::VertexHandle,
                          const std::vector<OpenMesh::Vec2f>&) override {}
  void add_face_texcoords(OpenMesh::FaceHandle, OpenMesh::VertexHandle,
                          const std::vector<OpenMesh::Vec3f>&) override {}
  void set_face_texindex(OpenMesh::FaceHandle, int) override {}
  void set_halfedge(OpenMesh::VertexHandle, OpenMesh::HalfedgeHandle) override {}
  void set_normal(OpenMesh::VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_normal(OpenMesh::VertexHandle, const OpenMesh::Vec3d&) override {}
  void set_color(OpenMesh::VertexHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(OpenMesh::VertexHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(OpenMesh::VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_color(OpenMesh::VertexHandle, const OpenMesh::Vec4f&) override {}
  void set_texcoord(OpenMesh::VertexHandle, const OpenMesh::Vec2f&) override {}
  void set_status(OpenMesh::VertexHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_next(OpenMesh::HalfedgeHandle, OpenMesh::HalfedgeHandle) override {}
  void set_face(OpenMesh::HalfedgeHandle, OpenMesh::FaceHandle) override {}
  void request_face_texcoords2D() override {}
  void set_texcoord(OpenMesh::HalfedgeHandle, const OpenMesh::Vec2f&) override {}
  void set_texcoord(OpenMesh::VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_texcoord(OpenMesh::HalfedgeHandle, const OpenMesh::Vec3f&) override {}
  void set_status(OpenMesh::HalfedgeHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_color(OpenMesh::EdgeHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(OpenMesh::EdgeHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(OpenMesh::EdgeHandle, const OpenMesh::Vec3f&) override {}
  void set_color(OpenMesh::EdgeHandle, const OpenMesh::Vec4f&) override {}
  void set_status(OpenMesh::EdgeHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_normal(OpenMesh::FaceHandle, const OpenMesh::Vec3f&) override {}
  void set_normal(OpenMesh::FaceHandle, const OpenMesh::Vec3d&) override {}
  void set_color(OpenMesh::FaceHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(OpenMesh::FaceHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(OpenMesh::FaceHandle, const OpenMesh::Vec3f&) override {}
  void set_color(OpenMesh::FaceHandle, const OpenMesh::Vec4f&) override {}
  void set_status(OpenMesh::FaceHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void add_texture_information(int, std::string) override {}

 private:
  OpenMesh::VertexHandle push(const Vec3& p) {
    soup.points.push_back(p);
    return OpenMesh::VertexHandle(static_cast<int>(soup.points.size()) - 1);
  }
};

/// Runs OpenMesh's reader for `ext` on an in-memory copy of the file. The stream overload lets us
/// hand over a format we decided ourselves (binary vs ASCII STL) and a pre-sanitised text (OFF).
/// OpenMesh's readers tell their complaints to its own streams (stderr), several lines each; the
/// file's problem is told in SpiralCool's one line, so they are silenced while it reads.
class MutedOpenMesh {
 public:
  MutedOpenMesh() {
    for (int i = 0; i < 3; ++i) {
      was_[i] = stream(i).is_enabled();
      stream(i).disable();
    }
  }
  ~MutedOpenMesh() {
    for (int i = 0; i < 3; ++i)
      if (was_[i]) stream(i).enable();
  }
  MutedOpenMesh(const MutedOpenMesh&) = delete;
  MutedOpenMesh& operator=(const MutedOpenMesh&) = delete;

 private:
  static OpenMesh::mostream& stream(int i) { return i == 0 ? omerr() : i == 1 ? omlog() : omout(); }
  bool was_[3] = {};
};

Soup openmesh_read(const std::string& what, const std::string& bytes, const std::string& ext,
                   bool binary) {
  const MutedOpenMesh muted;
  SoupImporter importer;
  OpenMesh::IO::Options opt;
  if (binary) opt += OpenMesh::IO::Options::Binary;
  std::istringstream in(bytes, std::ios::in | std::ios::binary);
  const bool ok = OpenMesh::IO::IOManager().read(in, ext, importer, opt);
  if (!ok) fail(what, "OpenMesh's " + ext + " reader could not read the file (malformed content)");
  if (importer.used_halfedge_faces) fail(what, "unexpected half-edge face records");
  return std::move(importer.soup);
}

// ---------------------------------------------------------------------------------------------
// Text helpers for the pre-scans.

/// Splits into lines, accepting LF, CRLF and a trailing line without newline.
std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < s.size()) {
    size_t end = s.find('\n', start);
    if (end == std::string::npos) end = s.size();
    size_t stop = end;
    if (stop > start && s[stop - 1] == '\r') --stop;
    lines.emplace_back(s, start, stop - start);
    start = end + 1;
  }
  return lines;
}

std::vector<std::string> tokens(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  std::string t;
  while (in >> t) out.push_back(t);
  return out;
}

/// Parses a whole token as a number; "nan", "inf", "1e999" and garbage are all caught here rather
/// than left to istream, which fails silently and leaves zeros or stale values behind.
double parse_coordinate(const std::string& what, const std::string& where, const std::string& tok) {
  const char* begin = tok.c_str();
  char* end = nullptr;
  const double x = std::strtod(begin, &end);
  if (end == begin || *end != '\0')
    fail(what, where + " has coordinate '" + tok + "', which is not a number");
  if (!std::isfinite(x))
    fail(what, where + " has a non-finite coordinate '" + tok +
                   "' (allowed: finite numbers with |x| <= 1e12)");
  check_coordinate(what, where, x);
  return x;
}

bool parse_int(const std::string& tok, long long& out) {
  const char* begin = tok.c_str();
  char* end = nullptr;
  errno = 0;
  out = std::strtoll(begin, &end, 10);
  return end != begin && *end == '\0' && errno == 0;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string strip_comment(const std::string& line) {
  const size_t hash = line.find('#');
  return hash == std::string::npos ? line : line.substr(0, hash);
}

/// Facts a pre-scan learned that the validation uses: the exact (double) coordinates where the text
/// has them, and how many faces the file holds so faces a reader dropped silently can be counted.
struct ScanInfo {
  std::vector<Vec3> exact_points;  // empty when the format's reader is trusted for coordinates
  long long faces_in_file = -1;    // -1: unknown
  long long stl_vertex_records = -1;
};

// ---------------------------------------------------------------------------------------------
// OBJ

ScanInfo scan_obj(const std::string& what, const std::string& text) {
  ScanInfo info;
  info.faces_in_file = 0;
  const auto lines = split_lines(text);
  struct FaceRef {
    size_t line;
    long long face;
    std::vector<long long> idx;
  };
  std::vector<FaceRef> faces;
  for (size_t li = 0; li < lines.size(); ++li) {
    const auto t = tokens(strip_comment(lines[li]));
    if (t.empty()) continue;
    const std::string where_line = "line " + std::to_string(li + 1);
    if (t[0] == "v") {
      const std::string where =
          where_line + ": vertex " + std::to_string(info.exact_points.size() + 1);
      if (t.size() < 4)
        fail(what, where + " has " + plural(t.size() - 1, "coordinate") + " (3 needed)");
      Vec3 p = Vec3::Zero();
      for (int k = 0; k < 3; ++k) p[k] = parse_coordinate(what, where, t[k + 1]);
      info.exact_points.push_back(p);
    } else if (t[0] == "f") {
      FaceRef f{li + 1, info.faces_in_file + 1, {}};
      const long long n_so_far = static_cast<long long>(info.exact_points.size());
      for (size_t k = 1; k < t.size(); ++k) {
        long long i = 0;
        const std::string first = t[k].substr(0, t[k].find('/'));
        if (!parse_int(first, i))
          fail(what, where_line + ": face " + std::to_string(f.face) + " has vertex reference '" +
                         t[k] + "', which is not an integer");
        if (i == 0)
          fail(what, where_line + ": face " + std::to_string(f.face) +
                         " uses vertex index 0 (OBJ indices start at 1)");
        // Negative indices are relative to the vertices defined so far, as OpenMesh resolves them.
        if (i < 0 && -i > n_so_far)
          fail(what, where_line + ": face " + std::to_string(f.face) + " uses relative index " +
                         std::to_string(i) + ", but only " + plural(n_so_far, "vertex") +
                         " precede it (allowed -1.." + std::to_string(-n_so_far) + ")");
        f.idx.push_back(i < 0 ? n_so_far + i + 1 : i);
      }
      if (f.idx.size() < 3)
        fail(what, where_line + ": face " + std::to_string(f.face) + " has " +
                       plural(f.idx.size(), "vertex") + " (at least 3 needed)");
      faces.push_back(std::move(f));
      ++info.faces_in_file;
    }
  }
  // Positive indices may point forward, so they are checked against the final count.
  const long long n = static_cast<long long>(info.exact_points.size());
  for (const auto& f : faces)
    for (long long i : f.idx)
      if (i > n)
        fail(what, "line " + std::to_string(f.line) + ": face " + std::to_string(f.face) +
                       " refers to vertex " + std::to_string(i) + ", but the file has " +
                       plural(n, "vertex") + " (allowed 1.." + std::to_string(n) + ")");
  return info;
}

// ---------------------------------------------------------------------------------------------
// OFF: OpenMesh's OFF reader silently reads nothing when a comment follows the header keyword or
// the counts share its line, and repeats the last face when the file holds fewer faces than its
// header says. So we validate the structure here and hand it a canonical text (keyword, counts, one
// record per line, no comments).

/// (line number, tokens) of each non-blank line of a text.
using TextRecords = std::vector<std::pair<size_t, std::vector<std::string>>>;

/// The records of a text, its comments stripped.
TextRecords text_records(const std::string& text) {
  const auto lines = split_lines(text);
  TextRecords records;
  for (size_t li = 0; li < lines.size(); ++li) {
    auto t = tokens(strip_comment(lines[li]));
    if (!t.empty()) records.emplace_back(li + 1, std::move(t));
  }
  return records;
}

/// An OFF header: its keyword, its counts, and the index of the first vertex record.
struct OffHeader {
  std::string keyword;
  long long nv = -1, nf = -1, ne = 0;
  size_t next = 1;
};

/// The OFF header of the records; fails on a bad keyword or counts, or fewer records than counted.
OffHeader off_header(const std::string& what, const TextRecords& records) {
  if (records.empty()) fail(what, "no OFF header (the file holds only comments or blank lines)");
  OffHeader h;
  const std::vector<std::string>& head = records[0].second;
  h.keyword = head[0];
  const size_t off_pos = h.keyword.rfind("OFF");
  if (off_pos == std::string::npos || off_pos + 3 != h.keyword.size() ||
      h.keyword.find_first_not_of("STCN") < off_pos)
    fail(what, "line " + std::to_string(records[0].first) + ": header keyword is '" + h.keyword +
                   "' (allowed: OFF, COFF, NOFF, CNOFF, STOFF, ...)");
  std::vector<std::string> counts(head.begin() + 1, head.end());
  if (!counts.empty() && counts[0] == "BINARY")
    fail(what, "binary OFF is not supported (allowed: ASCII OFF)");
  if (counts.empty()) {
    if (records.size() < 2) fail(what, "OFF header has no vertex/face counts");
    counts = records[1].second;
    h.next = 2;
  }
  if (counts.size() < 2 || !parse_int(counts[0], h.nv) || !parse_int(counts[1], h.nf) ||
      (counts.size() > 2 && !parse_int(counts[2], h.ne)) || h.nv < 0 || h.nf < 0)
    fail(what, "OFF counts line is not 'vertices faces edges' with non-negative integers");
  const long long records_left = static_cast<long long>(records.size() - h.next);
  if (records_left < h.nv)
    fail(what, "header says " + plural(h.nv, "vertex") + ", file holds " +
                   plural(records_left, "vertex record"));
  if (records_left - h.nv < h.nf)
    fail(what, "header says " + plural(h.nf, "face") + ", file holds " +
                   plural(records_left - h.nv, "face record"));
  return h;
}

/// Appends the vertex records to canon and their exact coordinates to info; fails on a bad one.
void scan_off_vertices(const std::string& what, const TextRecords& records, const OffHeader& h,
                       ScanInfo& info, std::string& canon) {
  for (long long v = 0; v < h.nv; ++v) {
    const auto& [line, t] = records[h.next + v];
    const std::string where = "line " + std::to_string(line) + ": vertex " + std::to_string(v);
    if (t.size() < 3) fail(what, where + " has " + plural(t.size(), "coordinate") + " (3 needed)");
    Vec3 p = Vec3::Zero();
    for (int k = 0; k < 3; ++k) p[k] = parse_coordinate(what, where, t[k]);
    info.exact_points.push_back(p);
    for (const auto& tok : t) canon += tok + " ";
    canon += "\n";
  }
}

/// Appends the face records to canon; fails on a bad corner count or vertex index.
void scan_off_faces(const std::string& what, const TextRecords& records, const OffHeader& h,
                    std::string& canon) {
  for (long long f = 0; f < h.nf; ++f) {
    const auto& [line, t] = records[h.next + h.nv + f];
    const std::string where = "line " + std::to_string(line) + ": face " + std::to_string(f);
    long long k = 0;
    if (!parse_int(t[0], k) || k < 3)
      fail(what, where + " has corner count '" + t[0] + "' (allowed: an integer >= 3)");
    if (static_cast<long long>(t.size()) - 1 < k)
      fail(what, where + " announces " + plural(k, "vertex") + " but lists " +
                     std::to_string(t.size() - 1));
    for (long long c = 1; c <= k; ++c) {
      long long i = 0;
      if (!parse_int(t[c], i))
        fail(what, where + " has vertex index '" + t[c] + "', which is not an integer");
      if (i < 0 || i >= h.nv)
        fail(what, where + " refers to vertex " + std::to_string(i) + ", but there are " +
                       plural(h.nv, "vertex") + " (allowed 0.." + std::to_string(h.nv - 1) + ")");
    }
    for (long long c = 0; c <= k; ++c) canon += t[c] + " ";
    canon += "\n";
  }
}

/// The canonical text of a checked OFF file (keyword, counts, one record per line, no comments).
std::string scan_off(const std::string& what, const std::string& text, ScanInfo& info) {
  const auto records = text_records(text);
  const OffHeader h = off_header(what, records);
  std::string canon = h.keyword + "\n" + std::to_string(h.nv) + " " + std::to_string(h.nf) + " " +
                      std::to_string(h.ne) + "\n";
  scan_off_vertices(what, records, h, info, canon);
  scan_off_faces(what, records, h, canon);
  info.faces_in_file = h.nf;
  return canon;
}

// ---------------------------------------------------------------------------------------------
// STL

uint32_t read_u32_le(const unsigned char* p) {
  return static_cast<uint32_t>(p[0]) | static_cast<uint32_t>(p[1]) << 8 |
         static_cast<uint32_t>(p[2]) << 16 | static_cast<uint32_t>(p[3]) << 24;
}

float read_f32_le(const unsigned char* p) {
  const uint32_t u = read_u32_le(p);
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}

/// True when the start of the file is plausibly ASCII STL: "solid" and no control bytes. A binary
/// STL whose header begins with "solid" fails this on its binary facet data.
bool looks_like_ascii_stl(const std::string& bytes) {
  size_t i = bytes.find_first_not_of(" \t\r\n");
  if (i == std::string::npos || lower(bytes.substr(i, 5)) != "solid") return false;
  const size_t n = std::min<size_t>(bytes.size(), 4096);
  for (size_t k = 0; k < n; ++k) {
    const unsigned char c = static_cast<unsigned char>(bytes[k]);
    if (c < 32 && c != '\n' && c != '\r' && c != '\t') return false;
  }
  return true;
}

void scan_stl_ascii(const std::string& what, const std::string& text, ScanInfo& info) {
  const auto lines = split_lines(text);
  long long facets = 0;
  for (size_t li = 0; li < lines.size(); ++li) {
    const std::string l = lower(lines[li]);
    // OpenMesh takes the three lines after any line containing "outer" as the corners, blindly.
    if (l.find("outer") == std::string::npos) continue;
    ++facets;
    for (int c = 0; c < 3; ++c) {
      const size_t vl = li + 1 + c;
      const std::string where = "line " + std::to_string(vl + 1) + ": facet " +
                                std::to_string(facets - 1) + " corner " + std::to_string(c);
      const auto t = vl < lines.size() ? tokens(lines[vl]) : std::vector<std::string>{};
      if (t.size() < 4 || lower(t[0]) != "vertex")
        fail(what, where + " is not a 'vertex x y z' line (3 corners needed per facet)");
      for (int k = 0; k < 3; ++k) parse_coordinate(what, where, t[k + 1]);
    }
    li += 3;
    // A file cut short mid-facet would otherwise give its last corners as a whole facet.
    const size_t end = li + 1;
    if (end >= lines.size() || lower(lines[end]).find("endloop") == std::string::npos)
      fail(what, "line " + std::to_string(end + 1) + ": facet " + std::to_string(facets - 1) +
                     " has no 'endloop' after its three corners (a truncated ASCII STL?)");
  }
  // A file cut short between facets: the end of the solid is missing.
  size_t last = lines.size();
  while (last > 0 && lines[last - 1].find_first_not_of(" \t\r") == std::string::npos) --last;
  if (last == 0 || lower(lines[last - 1]).find("endsolid") == std::string::npos)
    fail(what, "the ASCII STL ends without 'endsolid', after " + plural(facets, "facet") +
                   " (a truncated file?)");
  info.faces_in_file = facets;
  info.stl_vertex_records = 3 * facets;
}

/// Checks a binary STL's size against its header count; returns the bytes to hand to OpenMesh with
/// the count patched to what the file really holds.
std::string prepare_stl_binary(const std::string& what, const std::string& bytes, ScanInfo& info,
                               std::vector<std::string>& warnings) {
  if (bytes.size() < 84)
    fail(what, "binary STL of " + plural(static_cast<long long>(bytes.size()), "byte") +
                   " is shorter than its 84-byte header");
  const auto* u = reinterpret_cast<const unsigned char*>(bytes.data());
  const long long header_count = read_u32_le(u + 80);
  const long long held = static_cast<long long>((bytes.size() - 84) / 50);
  const long long trailing = static_cast<long long>((bytes.size() - 84) % 50);
  if (header_count > held)
    fail(what, "header says " + plural(header_count, "facet") + ", file holds " +
                   std::to_string(held) + " (truncated binary STL)");
  long long use = header_count;
  if (header_count < held || header_count == 0) {
    use = held;
    warnings.push_back("binary STL header says " + plural(header_count, "facet") +
                       ", but the file's size holds " + std::to_string(held) + "; read " +
                       std::to_string(held));
  } else if (trailing != 0) {
    warnings.push_back("binary STL has " + plural(trailing, "trailing byte") +
                       " after its facets; ignored");
  }
  for (long long f = 0; f < use; ++f)
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) {
        const double x = read_f32_le(u + 84 + 50 * f + 12 + 12 * c + 4 * k);
        if (!std::isfinite(x) || std::fabs(x) > kMaxCoordinate)
          check_coordinate(what, "facet " + std::to_string(f) + " corner " + std::to_string(c), x);
      }
  info.faces_in_file = use;
  info.stl_vertex_records = 3 * use;
  std::string out = bytes.substr(0, 84 + 50 * use);
  const uint32_t n = static_cast<uint32_t>(use);
  for (int k = 0; k < 4; ++k) out[80 + k] = static_cast<char>((n >> (8 * k)) & 0xff);
  return out;
}

// ---------------------------------------------------------------------------------------------
// PLY: the header is parsed here so that counts can be checked against the file size before any
// reader reserves memory, and the binary body is walked record by record so that a lying list
// length (0xFFFFFFFF) is caught before OpenMesh's reader sees it.

struct PlyProperty {
  std::string name;
  bool is_list = false;
  int size = 0;        // scalar or list item size (bytes)
  int count_size = 0;  // list count size (bytes)
};
struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> props;
};

int ply_type_size(const std::string& t) {
  static const std::map<std::string, int> sizes = {
      {"char", 1},  {"uchar", 1},   {"int8", 1},   {"uint8", 1},  {"short", 2}, {"ushort", 2},
      {"int16", 2}, {"uint16", 2},  {"int", 4},    {"uint", 4},   {"int32", 4}, {"uint32", 4},
      {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  auto it = sizes.find(t);
  return it == sizes.end() ? 0 : it->second;
}

uint64_t read_uint(const unsigned char* p, int size, bool big_endian) {
  uint64_t v = 0;
  for (int k = 0; k < size; ++k) {
    const int b = big_endian ? k : size - 1 - k;
    v = v << 8 | p[b];
  }
  return v;
}

/// A PLY header: its lines with their numbers, the body's offset, the format and the elements.
struct PlyHeader {
  std::vector<std::pair<size_t, std::string>> lines;  // (line number, text), up to end_header
  size_t body = std::string::npos;                    // offset of the first byte after end_header
  std::string format;
  std::vector<PlyElement> elements;
};

/// The header lines up to "end_header" and the body's offset; fails without "ply" or end_header.
void read_ply_header_lines(const std::string& what, const std::string& bytes, PlyHeader& h) {
  // Header lines end with LF or CRLF; find "end_header" as a whole line.
  size_t pos = 0;
  size_t line_no = 0;
  while (pos < bytes.size()) {
    size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) break;
    std::string line = bytes.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    h.lines.emplace_back(++line_no, line);
    pos = end + 1;
    if (line == "end_header") {
      h.body = pos;
      break;
    }
    if (h.lines.size() > 100000) break;
  }
  if (h.lines.empty() || h.lines[0].second != "ply")
    fail(what, "not a PLY file (the first line must be 'ply')");
  if (h.body == std::string::npos) fail(what, "PLY header has no 'end_header' line");
}

/// The property a "property" line declares (tokens t); fails on an unknown type.
PlyProperty ply_property(const std::string& what, const std::string& where,
                         const std::vector<std::string>& t) {
  PlyProperty p;
  if (t[1] == "list") {
    p.is_list = true;
    p.count_size = ply_type_size(t[2]);
    p.size = ply_type_size(t[3]);
    p.name = t[4];
    if (p.count_size == 0 || p.size == 0)
      fail(what, where + ": unknown list types '" + t[2] + " " + t[3] + "'");
    // OpenMesh 9's PLY reader takes only these list counts (measured: char, short, ushort, uint,
    // int8, int16, uint32, int32 are "unsupported"); say so rather than "malformed".
    if (t[2] != "uchar" && t[2] != "uint8" && t[2] != "uint16" && t[2] != "int")
      fail(what, where + ": a list count of type '" + t[2] +
                     "' cannot be read (allowed: uchar, uint8, uint16, int)");
  } else {
    p.size = ply_type_size(t[1]);
    p.name = t[2];
    if (p.size == 0) fail(what, where + ": unknown property type '" + t[1] + "'");
  }
  return p;
}

/// The format and elements the header lines declare; fails on any malformed structural line.
void parse_ply_header(const std::string& what, PlyHeader& h) {
  for (size_t i = 1; i < h.lines.size(); ++i) {
    const auto t = tokens(h.lines[i].second);
    const std::string where = "line " + std::to_string(h.lines[i].first);
    if (t.empty() || t[0] == "comment" || t[0] == "obj_info" || t[0] == "end_header") continue;
    // OpenMesh's header parser loops forever on some unexpected tokens (found by fuzzing), so every
    // structural line must have exactly the shape the PLY spec gives it.
    const size_t want = t[0] == "property" && t.size() > 1 && t[1] == "list" ? 5 : 3;
    if (t.size() != want)
      fail(what, where + ": '" + t[0] + "' line has " + plural(t.size(), "token") + " (expected " +
                     std::to_string(want) + ")");
    if (t[0] == "format") {
      if (t[2] != "1.0") fail(what, where + ": PLY version '" + t[2] + "' (allowed: 1.0)");
      h.format = t[1];
      if (h.format != "ascii" && h.format != "binary_little_endian" &&
          h.format != "binary_big_endian")
        fail(what, where + ": PLY format '" + h.format +
                       "' (allowed: ascii, binary_little_endian, binary_big_endian)");
    } else if (t[0] == "element") {
      long long n = -1;
      if (!parse_int(t[2], n) || n < 0)
        fail(what, where + ": element line needs a name and a non-negative count");
      h.elements.push_back({t[1], n, {}});
    } else if (t[0] == "property") {
      if (h.elements.empty()) fail(what, where + ": property before any element");
      h.elements.back().props.push_back(ply_property(what, where, t));
    } else {
      fail(what, where + ": unknown header keyword '" + t[0] + "'");
    }
  }
  if (h.format.empty()) fail(what, "PLY header has no format line");
}

/// Fails when the declared records cannot fit in the `remaining` bytes after the header.
void check_ply_counts_fit(const std::string& what, const std::vector<PlyElement>& elements,
                          bool ascii, long double remaining) {
  // Minimum bytes per record: binary the scalar sizes plus list counts (plus 3 indices for faces,
  // which need them to be faces at all); ASCII at least one digit and one separator per value.
  long double needed = 0;
  for (const auto& e : elements) {
    long long rec = 0;
    for (const auto& p : e.props) {
      const int min_items = (e.name == "face" && p.is_list) ? 3 : 0;
      if (ascii)
        rec += p.is_list ? 2 * (1 + min_items) : 2;
      else
        rec += p.is_list ? p.count_size + min_items * p.size : p.size;
    }
    needed += static_cast<long double>(e.count) * rec;
    if (needed > remaining)
      fail(what, "PLY header declares " + std::to_string(e.count) + " " + e.name +
                     " records (at least " + std::to_string(rec) + " bytes each), but only " +
                     plural(static_cast<long long>(remaining), "byte") + " follow the header");
  }
}

/// The count of the (last) "face" element; 0 without one.
long long ply_face_count(const std::vector<PlyElement>& elements) {
  long long faces = 0;
  for (const auto& e : elements)
    if (e.name == "face") faces = e.count;
  return faces;
}

/// Walks a binary body record by record; fails on a list or record running past the end.
void check_ply_binary_body(const std::string& what, const std::string& bytes, const PlyHeader& h) {
  const bool big = h.format == "binary_big_endian";
  const auto* u = reinterpret_cast<const unsigned char*>(bytes.data());
  size_t at = h.body;
  for (const auto& e : h.elements)
    for (long long r = 0; r < e.count; ++r)
      for (const auto& p : e.props) {
        if (!p.is_list) {
          at += p.size;
        } else {
          if (at + p.count_size > bytes.size()) break;
          const uint64_t n = read_uint(u + at, p.count_size, big);
          at += p.count_size;
          if (n > (bytes.size() - std::min(at, bytes.size())) / p.size)
            fail(what, e.name + " " + std::to_string(r) + ": list '" + p.name + "' says " +
                           std::to_string(n) + " items, but only " +
                           plural(static_cast<long long>(bytes.size() - std::min(at, bytes.size())),
                                  "byte") +
                           " remain");
          at += n * p.size;
        }
        if (at > bytes.size())
          fail(what, e.name + " " + std::to_string(r) + " runs past the end of the file");
      }
}

/// Columns of x, y and z among an element's properties before its first list (-1: not there).
std::array<int, 3> ply_xyz_columns(const PlyElement& e) {
  std::array<int, 3> ix = {-1, -1, -1};
  for (size_t k = 0; k < e.props.size(); ++k) {
    if (e.props[k].is_list) break;  // positions after a list are not fixed; rely on the reader
    for (int c = 0; c < 3; ++c)
      if (e.props[k].name == std::string(1, static_cast<char>('x' + c)))
        ix[c] = static_cast<int>(k);
  }
  return ix;
}

/// One record of an ASCII body, on its own line as every writer puts it, against its element's
/// properties: a number per scalar, and per list a count (a whole number no larger than the line
/// holds) and that many numbers; nothing left over. OpenMesh reads the body token by token, so a
/// line with one value too many or too few shifts every later record, and a coordinate read as a
/// list count once grew to 9 GB (found by fuzz_ply).
void check_ply_ascii_record(const std::string& what, size_t line_number, const PlyElement& e,
                            long long r, const std::string& line) {
  const auto t = tokens(line);
  const std::string where =
      "line " + std::to_string(line_number) + ": " + e.name + " " + std::to_string(r);
  size_t k = 0;
  auto take = [&](const std::string& property) -> const std::string& {
    if (k >= t.size())
      fail(what, where + " has " + plural(static_cast<long long>(t.size()), "value") +
                     ", too few for its '" + property + "'");
    return t[k++];
  };
  for (const PlyProperty& p : e.props) {
    const std::string& first = take(p.name);
    if (!p.is_list) continue;
    char* end = nullptr;
    const long long n = std::strtoll(first.c_str(), &end, 10);
    if (end == first.c_str() || *end != '\0' || n < 0)
      fail(what, where + ": list '" + p.name + "' count '" + first + "' is not a whole number");
    if (n > static_cast<long long>(t.size() - k))
      fail(what, where + ": list '" + p.name + "' says " + plural(n, "item") + ", but its line " +
                     "holds " + std::to_string(t.size() - k));
    k += static_cast<size_t>(n);
  }
  if (k != t.size())
    fail(what, where + " has " + plural(static_cast<long long>(t.size()), "value") +
                   ", more than its header declares (" + std::to_string(k) + ")");
}

/// The exact vertex coordinates of an ASCII body (one record per line), into info.exact_points;
/// every record of every element checked against the header.
void scan_ply_ascii_vertices(const std::string& what, const std::string& bytes, const PlyHeader& h,
                             ScanInfo& info) {
  // Check the vertex coordinates ourselves, since istream turns "nan" into a silent failure that
  // leaves zeros behind.
  const auto lines = split_lines(bytes.substr(h.body));
  size_t li = 0;
  for (const auto& e : h.elements) {
    if (e.name != "vertex") {
      for (long long r = 0; r < e.count && li < lines.size(); ++r, ++li)
        check_ply_ascii_record(what, h.lines.size() + li + 1, e, r, lines[li]);
      continue;
    }
    const std::array<int, 3> ix = ply_xyz_columns(e);
    for (long long v = 0; v < e.count; ++v, ++li) {
      if (li < lines.size()) check_ply_ascii_record(what, h.lines.size() + li + 1, e, v, lines[li]);
      const std::string where =
          "line " + std::to_string(h.lines.size() + li + 1) + ": vertex " + std::to_string(v);
      if (li >= lines.size())
        fail(what,
             "header says " + plural(e.count, "vertex") + ", file holds " + std::to_string(v));
      const auto t = tokens(lines[li]);
      Vec3 p = Vec3::Zero();
      for (int c = 0; c < 3; ++c) {
        if (ix[c] < 0) continue;
        if (ix[c] >= static_cast<int>(t.size()))
          fail(what, where + " has " + plural(t.size(), "value") + " (the header needs " +
                         std::to_string(e.props.size()) + ")");
        p[c] = parse_coordinate(what, where, t[ix[c]]);
      }
      if (ix[0] >= 0 && ix[1] >= 0 && ix[2] >= 0) info.exact_points.push_back(p);
    }
  }
}

/// Checks a PLY file's header and body before OpenMesh reads it; records what the validation needs.
void scan_ply(const std::string& what, const std::string& bytes, ScanInfo& info) {
  PlyHeader h;
  read_ply_header_lines(what, bytes, h);
  parse_ply_header(what, h);
  const bool ascii = h.format == "ascii";
  check_ply_counts_fit(what, h.elements, ascii, static_cast<long double>(bytes.size() - h.body));
  info.faces_in_file = ply_face_count(h.elements);
  if (ascii)
    scan_ply_ascii_vertices(what, bytes, h, info);
  else
    check_ply_binary_body(what, bytes, h);
}

// ---------------------------------------------------------------------------------------------
// File access

std::string read_bytes(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) fail(path, "no such file");
  if (S_ISDIR(st.st_mode)) fail(path, "is a directory, not a mesh file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot be opened for reading (check the permissions)");
  std::string bytes;
  bytes.resize(static_cast<size_t>(st.st_size));
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (in.gcount() != static_cast<std::streamsize>(bytes.size()))
    fail(path, "could only read " + std::to_string(in.gcount()) + " of " +
                   plural(static_cast<long long>(bytes.size()), "byte"));
  if (bytes.empty()) fail(path, "the file is empty (0 bytes)");
  return bytes;
}

// ---------------------------------------------------------------------------------------------
// Validation and repair

struct Vec3Hash {
  size_t operator()(const std::array<uint64_t, 3>& k) const {
    return std::hash<uint64_t>()(k[0] * 0x9E3779B97F4A7C15ull ^ k[1] * 0xC2B2AE3D27D4EB4Full ^
                                 k[2] * 0x165667B19E3779F9ull);
  }
};

std::array<uint64_t, 3> exact_key(const Vec3& p) {
  std::array<uint64_t, 3> k{};
  for (int c = 0; c < 3; ++c) {
    const double x = p[c] == 0.0 ? 0.0 : p[c];  // -0 and +0 are the same place
    std::memcpy(&k[c], &x, sizeof x);
  }
  return k;
}

uint64_t edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return static_cast<uint64_t>(a) << 32 | static_cast<uint32_t>(b);
}

/// +1 when the face runs a→b, -1 when it runs b→a (the face contains both).
int direction(const Face& f, int a, int b) {
  for (int k = 0; k < 3; ++k)
    if (f[k] == a) return f[(k + 1) % 3] == b ? 1 : -1;
  return 0;
}

// The steps of build(), in the order they run. Each fails with an InputError or returns what the
// next step needs; repairs are counted (and their warnings written) into the MeshRepairs given.

/// Step 1: fails on a soup without vertices or faces, or with a non-finite or absurd coordinate.
void check_not_empty(const Soup& soup, const std::string& what) {
  const int n = static_cast<int>(soup.points.size());
  if (soup.points.empty()) fail(what, "the mesh has no vertices");
  if (soup.polygons.empty()) fail(what, "the mesh has " + plural(n, "vertex") + " but no faces");
  for (int v = 0; v < n; ++v) check_point(what, "vertex " + std::to_string(v), soup.points[v]);
}

/// Step 2: fails on a polygon with fewer than 3 corners or a corner outside the n vertices.
void check_polygon_indices(const std::vector<std::vector<int>>& polygons, int n,
                           const std::string& what) {
  for (size_t f = 0; f < polygons.size(); ++f) {
    const auto& poly = polygons[f];
    if (poly.size() < 3)
      fail(what, "face " + std::to_string(f) + " has " + plural(poly.size(), "vertex") +
                     " (at least 3 needed)");
    for (int i : poly)
      if (i < 0 || i >= n)
        fail(what, "face " + std::to_string(f) + " refers to vertex " + std::to_string(i) +
                       ", but there are " + plural(n, "vertex") + " (allowed 0.." +
                       std::to_string(n - 1) + ")");
  }
}

/// Step 3: the polygons fan-triangulated from their first corner; counts the polygons split.
std::vector<Face> fan_triangles(const std::vector<std::vector<int>>& polygons, MeshRepairs& rep) {
  std::vector<Face> tris;
  tris.reserve(polygons.size());
  for (const auto& poly : polygons) {
    if (poly.size() > 3) ++rep.triangulated_polygons;
    for (size_t k = 1; k + 1 < poly.size(); ++k) tris.push_back({poly[0], poly[k], poly[k + 1]});
  }
  if (rep.triangulated_polygons > 0)
    rep.warnings.push_back("fan-triangulated " + plural(rep.triangulated_polygons, "polygon") +
                           " with more than 3 vertices");
  return tris;
}

/// Axis-aligned bounding box: its low corner and its diagonal (the model size, in mm).
struct Bounds {
  Vec3 lo = Vec3::Zero();
  double diag_mm = 0;
};

/// The bounding box of (non-empty) points; the weld grid starts at its low corner.
Bounds bounding_box(const std::vector<Vec3>& pts) {
  Vec3 lo = pts[0], hi = pts[0];
  for (const auto& p : pts) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return {lo, (hi - lo).norm()};
}

/// Welding's outcome: remap[v] = the vertex v merged into (v itself if kept); `welded` = merges.
struct Weld {
  std::vector<int> remap;
  int welded = 0;
};

/// Step 4a: maps every vertex to the first vertex at the same coordinates (-0 equal to +0).
Weld exact_weld(const std::vector<Vec3>& pts) {
  const int n = static_cast<int>(pts.size());
  Weld weld;
  weld.remap.resize(n);
  std::unordered_map<std::array<uint64_t, 3>, int, Vec3Hash> first;
  first.reserve(pts.size());
  for (int v = 0; v < n; ++v) {
    auto [it, inserted] = first.emplace(exact_key(pts[v]), v);
    weld.remap[v] = it->second;
    if (!inserted) ++weld.welded;
  }
  return weld;
}

/// True for a triangle soup: an STL file, or polygons of which no two share a vertex.
bool is_soup(const std::vector<std::vector<int>>& polygons, int n, bool triangle_soup) {
  if (triangle_soup) return true;
  if (polygons.size() <= 1) return false;
  std::vector<int> uses(n, 0);
  for (const auto& poly : polygons)
    for (int i : poly) ++uses[i];
  return std::all_of(uses.begin(), uses.end(), [](int u) { return u <= 1; });
}

/// Step 4b: merges each vertex the exact weld kept into the lowest-index such vertex within tol_mm.
void tolerance_weld(const std::vector<Vec3>& pts, const Vec3& lo, double tol_mm, Weld& weld) {
  const int n = static_cast<int>(pts.size());
  auto& remap = weld.remap;
  // Hash grid with cell = tolerance: a vertex within tolerance lies in one of the 27 cells
  // around. Vertices are visited in index order and only survivors are inserted, so the lowest
  // index wins.
  CellGrid grid(tol_mm, lo);
  for (int v = 0; v < n; ++v) {
    if (remap[v] != v) continue;  // already an exact duplicate
    int found = -1;
    // The first cell (in the grid's fixed order) that holds a vertex within tolerance decides.
    grid.visit_near(pts[v], [&](const std::vector<size_t>& cell) {
      for (size_t w : cell)
        if ((pts[w] - pts[v]).norm() <= tol_mm && (found < 0 || static_cast<int>(w) < found))
          found = static_cast<int>(w);
      return found >= 0;
    });
    if (found >= 0) {
      remap[v] = found;
      ++weld.welded;
    } else {
      grid.insert(pts[v], static_cast<size_t>(v));
    }
  }
  for (int v = 0; v < n; ++v) remap[v] = remap[remap[v]];
}

/// Step 4: the weld of the soup's vertices (exact, plus tolerance for soups); counts the merges.
Weld weld_vertices(const Soup& soup, const Bounds& box, const MeshReadOptions& options,
                   bool triangle_soup, MeshRepairs& rep) {
  // Exact duplicates always; a tolerance weld only for triangle soups (STL, or a soup in which no
  // vertex is shared by two polygons), because in an indexed mesh the connectivity is the author's:
  // two close but distinct vertices may be the two sides of a deliberate slit.
  Weld weld = exact_weld(soup.points);
  const int n = static_cast<int>(soup.points.size());
  const bool soup_like = is_soup(soup.polygons, n, triangle_soup);
  const double tol_mm = options.weld_tolerance_rel * box.diag_mm;
  if (soup_like && tol_mm > 0) {
    rep.weld_tolerance_mm = tol_mm;
    tolerance_weld(soup.points, box.lo, tol_mm, weld);
  }
  rep.welded_vertices += weld.welded;
  if (rep.welded_vertices > 0)
    rep.warnings.push_back("merged " + plural(rep.welded_vertices, "duplicate vertex") +
                           (rep.weld_tolerance_mm > 0
                                ? " (exact, or within " + num(rep.weld_tolerance_mm) +
                                      " mm = " + num(options.weld_tolerance_rel) + " × model size)"
                                : " (exact duplicates)"));
  return weld;
}

/// Replaces every corner index i of the faces by index[i].
void renumber_corners(std::vector<Face>& faces, const std::vector<int>& index) {
  for (auto& t : faces)
    for (int& i : t) i = index[i];
}

/// Step 5a: the triangles minus zero-area and duplicate ones (counted), in order; fails if none.
std::vector<Face> nondegenerate_unique_faces(const std::vector<Face>& tris,
                                             const std::vector<Vec3>& pts, double diag_mm,
                                             MeshRepairs& rep, const std::string& what) {
  const double min_area2 =
      1e-12 * diag_mm * diag_mm;  // area threshold (mm²), relative to model size
  std::vector<Face> kept;
  kept.reserve(tris.size());
  std::unordered_map<std::array<uint64_t, 3>, int, Vec3Hash> seen_faces;
  int degenerate = 0, duplicates = 0;
  for (const auto& t : tris) {
    const double area_mm2 = 0.5 * (pts[t[1]] - pts[t[0]]).cross(pts[t[2]] - pts[t[0]]).norm();
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || area_mm2 <= min_area2) {
      ++degenerate;
      continue;
    }
    std::array<int, 3> s = t;
    std::sort(s.begin(), s.end());
    if (!seen_faces
             .emplace(std::array<uint64_t, 3>{uint64_t(s[0]), uint64_t(s[1]), uint64_t(s[2])}, 1)
             .second) {
      ++duplicates;
      continue;
    }
    kept.push_back(t);
  }
  rep.dropped_degenerate_faces += degenerate;
  rep.dropped_duplicate_faces += duplicates;
  if (rep.dropped_degenerate_faces > 0)
    rep.warnings.push_back("dropped " + plural(rep.dropped_degenerate_faces, "zero-area face") +
                           " (area <= 1e-12 × model size², or a repeated vertex)");
  if (rep.dropped_duplicate_faces > 0)
    rep.warnings.push_back("dropped " + plural(rep.dropped_duplicate_faces, "duplicate face"));
  if (kept.empty()) fail(what, "no face is left after dropping zero-area and duplicate faces");
  return kept;
}

/// The mesh's vertices: points[i] is vertex i, source[i] its index in the input's vertex list.
struct Vertices {
  std::vector<Vec3> points;
  std::vector<int> source;
};

/// How error messages name vertex v: its input index and its coordinates.
std::string vertex_name(const Vertices& vs, int v) {
  return "vertex " + std::to_string(vs.source[v]) + " " + point_str(vs.points[v]);
}

/// Step 5b: the vertices some face uses, in input order, with the faces renumbered to them.
Vertices used_vertices(std::vector<Face>& faces, const std::vector<Vec3>& pts, int welded,
                       MeshRepairs& rep) {
  // Unused vertices (welded-away duplicates, isolated points) are removed because an isolated
  // vertex has no boundary distance and makes the later linear systems singular. Survivors keep
  // their relative order, so a file without such vertices keeps its indices exactly.
  const int n = static_cast<int>(pts.size());
  std::vector<int> new_index(n, -1);
  for (const auto& t : faces)
    for (int i : t) new_index[i] = 0;
  Vertices vs;
  for (int v = 0; v < n; ++v)
    if (new_index[v] == 0) {
      new_index[v] = static_cast<int>(vs.points.size());
      vs.points.push_back(pts[v]);
      vs.source.push_back(v);
    }
  const int unused = n - static_cast<int>(vs.points.size()) - welded;
  rep.dropped_unused_vertices = std::max(0, unused);
  if (rep.dropped_unused_vertices > 0)
    rep.warnings.push_back("dropped " + plural(rep.dropped_unused_vertices, "unused vertex") +
                           " (the others keep their order)");
  renumber_corners(faces, new_index);
  return vs;
}

/// edge_key(a, b) → the faces with a and b as consecutive corners, in face order.
using EdgeFaces = std::unordered_map<uint64_t, std::vector<int>>;

/// The faces on each edge.
EdgeFaces edge_faces_of(const std::vector<Face>& faces) {
  EdgeFaces edge_faces;
  edge_faces.reserve(faces.size() * 2);
  for (size_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 3; ++k)
      edge_faces[edge_key(faces[f][k], faces[f][(k + 1) % 3])].push_back(int(f));
  return edge_faces;
}

/// Step 6a: fails on the first edge (in face order) that more than two faces share.
void check_manifold_edges(const std::vector<Face>& faces, const EdgeFaces& edge_faces,
                          const Vertices& vs, const std::string& what) {
  for (size_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = faces[f][k], b = faces[f][(k + 1) % 3];
      const auto& fs = edge_faces.at(edge_key(a, b));
      if (fs.size() > 2)
        fail(what, "non-manifold edge between " + vertex_name(vs, a) + " and " +
                       vertex_name(vs, b) + ": shared by " + std::to_string(fs.size()) +
                       " faces (allowed: at most 2)");
    }
}

/// Index 3f + k of the corner of face f at vertex v (-1 when f does not contain v).
int corner_index(const std::vector<Face>& faces, int f, int v) {
  for (int k = 0; k < 3; ++k)
    if (faces[f][k] == v) return 3 * f + k;
  return -1;
}

/// Step 6b: fails on the first vertex (in corner order) where two fans of faces meet.
void check_manifold_vertices(const std::vector<Face>& faces, const EdgeFaces& edge_faces,
                             const Vertices& vs, const std::string& what) {
  // Corners united across every edge with two faces form the fans; a manifold vertex has one.
  UnionFind fans(3 * faces.size());
  for (const auto& [key, fs] : edge_faces) {
    if (fs.size() != 2) continue;
    const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
    fans.unite(corner_index(faces, fs[0], a), corner_index(faces, fs[1], a));
    fans.unite(corner_index(faces, fs[0], b), corner_index(faces, fs[1], b));
  }
  std::vector<int> fan_of(vs.points.size(), -1);
  for (size_t c = 0; c < 3 * faces.size(); ++c) {
    const int v = faces[c / 3][c % 3];
    const int root = fans.find(static_cast<int>(c));
    if (fan_of[v] < 0)
      fan_of[v] = root;
    else if (fan_of[v] != root)
      fail(what, "non-manifold vertex: two fans of faces meet at " + vertex_name(vs, v) +
                     " (allowed: one disk or half-disk of faces per vertex)");
  }
}

/// A connected component: its faces in visiting order; closed when no edge has a single face.
struct Component {
  std::vector<int> faces;
  bool closed = true;
};

/// Step 7a: the component of `seed`, with flip[f] (0 keep, 1 flip) consistent across its edges.
Component propagate_orientation(size_t seed, const std::vector<Face>& faces,
                                const EdgeFaces& edge_faces, std::vector<int>& flip,
                                const Vertices& vs, const std::string& what) {
  Component comp{{static_cast<int>(seed)}, true};
  flip[seed] = 0;
  for (size_t q = 0; q < comp.faces.size(); ++q) {
    const int f = comp.faces[q];
    for (int k = 0; k < 3; ++k) {
      const int a = faces[f][k], b = faces[f][(k + 1) % 3];
      const auto& fs = edge_faces.at(edge_key(a, b));
      if (fs.size() < 2) {
        comp.closed = false;
        continue;
      }
      const int g = fs[0] == f ? fs[1] : fs[0];
      const int dir_f = direction(faces[f], a, b) * (flip[f] ? -1 : 1);
      const int dir_g_raw = direction(faces[g], a, b);
      // Consistent neighbours run the shared edge in opposite directions.
      const int want = dir_g_raw == -dir_f ? 0 : 1;
      if (flip[g] < 0) {
        flip[g] = want;
        comp.faces.push_back(g);
      } else if (flip[g] != want) {
        fail(what, "non-orientable surface (like a Möbius strip): the component containing face " +
                       std::to_string(seed) + " cannot be oriented consistently across the edge " +
                       vertex_name(vs, a) + " - " + vertex_name(vs, b));
      }
    }
  }
  return comp;
}

/// Step 7b: whether the whole component must be reversed after propagation (closed: outward).
bool reverse_component(const Component& comp, const std::vector<int>& flip,
                       const std::vector<Face>& faces, const std::vector<Vec3>& points) {
  if (comp.closed) {
    // Outward: positive signed volume (divergence theorem over the closed component).
    double volume6 = 0;
    for (int f : comp.faces) {
      const Face& t = faces[f];
      const double s = points[t[0]].dot(points[t[1]].cross(points[t[2]]));
      volume6 += flip[f] ? -s : s;
    }
    return volume6 < 0;
  }
  // An open surface has no outside; keep the orientation most of its faces already have.
  int flips = 0;
  for (int f : comp.faces) flips += flip[f];
  return 2 * flips > static_cast<int>(comp.faces.size());
}

/// Step 7c: reverses the component's faces that need it; returns how many were reversed.
int apply_flips(const Component& comp, bool reverse_all, std::vector<int>& flip,
                std::vector<Face>& faces) {
  int flipped = 0;
  for (int f : comp.faces) {
    if (reverse_all) flip[f] = 1 - flip[f];
    if (flip[f]) {
      std::swap(faces[f][1], faces[f][2]);
      ++flipped;
    }
  }
  return flipped;
}

/// Step 7: orients the faces consistently by propagation, per component; counts the flips.
void orient_consistently(std::vector<Face>& faces, const EdgeFaces& edge_faces, const Vertices& vs,
                         const std::string& what, MeshRepairs& rep) {
  std::vector<int> flip(faces.size(), -1);  // -1 unvisited, 0 keep, 1 flip
  int flipped_total = 0;
  for (size_t seed = 0; seed < faces.size(); ++seed) {
    if (flip[seed] >= 0) continue;
    const Component comp = propagate_orientation(seed, faces, edge_faces, flip, vs, what);
    const bool reverse_all = reverse_component(comp, flip, faces, vs.points);
    flipped_total += apply_flips(comp, reverse_all, flip, faces);
  }
  rep.flipped_faces = flipped_total;
  if (flipped_total > 0)
    rep.warnings.push_back("flipped " + plural(flipped_total, "face") +
                           " to a consistent orientation (outward for closed parts)");
}

/// Step 9: fails when a working surface is required and the mesh has no boundary loop.
void check_open_surface(const Mesh& mesh, const MeshReadOptions& options, const std::string& what) {
  if (options.require_open_surface && boundary_loop_count(mesh) == 0)
    fail(what,
         "the surface is closed (no boundary loop); bdm and spiral need an open working surface");
}

/// The shared validation/repair pipeline. `triangle_soup` forces the tolerance weld (STL); `prior`
/// carries repairs already made by the reader (OpenMesh's own exact STL merge, dropped faces).
MeshReadResult build(Soup soup, const std::string& what, const MeshReadOptions& options,
                     bool triangle_soup, MeshRepairs prior) {
  MeshReadResult result;
  MeshRepairs& rep = result.repairs;
  rep = std::move(prior);
  const auto& pts = soup.points;

  check_not_empty(soup, what);
  check_polygon_indices(soup.polygons, static_cast<int>(pts.size()), what);
  std::vector<Face> tris = fan_triangles(soup.polygons, rep);
  const Bounds box = bounding_box(pts);
  const Weld weld = weld_vertices(soup, box, options, triangle_soup, rep);
  renumber_corners(tris, weld.remap);
  std::vector<Face> faces = nondegenerate_unique_faces(tris, pts, box.diag_mm, rep, what);
  Vertices vs = used_vertices(faces, pts, weld.welded, rep);
  const EdgeFaces edge_faces = edge_faces_of(faces);
  check_manifold_edges(faces, edge_faces, vs, what);
  check_manifold_vertices(faces, edge_faces, vs, what);
  orient_consistently(faces, edge_faces, vs, what, rep);
  result.mesh = make_mesh(vs.points, faces, what);
  check_open_surface(result.mesh, options, what);
  result.source_vertex = std::move(vs.source);
  return result;
}

// ---------------------------------------------------------------------------------------------
// File reading: format by extension, pre-scan, OpenMesh's reader, then the check of one by the
// other.

/// The lower-case extension of a path; fails unless it is one of the supported mesh formats.
std::string mesh_extension(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  const size_t slash = path.find_last_of("/\\");
  const std::string ext = (dot == std::string::npos || (slash != std::string::npos && dot < slash))
                              ? ""
                              : lower(path.substr(dot + 1));
  if (ext != "obj" && ext != "stl" && ext != "ply" && ext != "off")
    fail(path, "unsupported file extension '" + (ext.empty() ? std::string() : "." + ext) +
                   "' (supported: .obj, .stl, .ply, .off)");
  return ext;
}

/// A file as its format's reader produced it, with what the pre-scan learned and prior repairs.
struct ParsedFile {
  ScanInfo info;
  MeshRepairs prior;
  std::string format;
  Soup soup;
  bool triangle_soup = false;
};

/// Scans and reads an STL file, binary or ASCII, counting OpenMesh's own corner merges as welds.
void read_stl(const std::string& path, const std::string& bytes, ParsedFile& in) {
  in.triangle_soup = true;
  // Evidence first: the exact binary size test beats a "solid" at the start of the header.
  const bool exact_binary_size =
      bytes.size() >= 84 &&
      bytes.size() ==
          84 + 50ull * read_u32_le(reinterpret_cast<const unsigned char*>(bytes.data()) + 80);
  if (!exact_binary_size && looks_like_ascii_stl(bytes)) {
    scan_stl_ascii(path, bytes, in.info);
    in.format = "stl-ascii";
    in.soup = openmesh_read(path, bytes, "stl", false);
  } else {
    const std::string patched = prepare_stl_binary(path, bytes, in.info, in.prior.warnings);
    in.format = "stl-binary";
    in.soup = openmesh_read(path, patched, "stl", true);
  }
  // OpenMesh's STL reader merges exactly equal corners itself; count those merges as welds.
  in.prior.welded_vertices = static_cast<int>(std::max<long long>(
      0, in.info.stl_vertex_records - static_cast<long long>(in.soup.points.size())));
}

/// The file's soup by its extension's pre-scan and reader.
ParsedFile parse_file(const std::string& path, const std::string& ext, const std::string& bytes) {
  ParsedFile in;
  if (ext == "obj") {
    if (bytes.find('\0') != std::string::npos)
      fail(path, "binary data (a NUL byte at offset " + std::to_string(bytes.find('\0')) +
                     ") in a text OBJ file");
    in.info = scan_obj(path, bytes);
    in.format = "obj";
    in.soup = openmesh_read(path, bytes, "obj", false);
  } else if (ext == "off") {
    const std::string canon = scan_off(path, bytes, in.info);
    in.format = "off";
    in.soup = openmesh_read(path, canon, "off", false);
  } else if (ext == "ply") {
    scan_ply(path, bytes, in.info);
    in.format = "ply";
    in.soup = openmesh_read(path, bytes, "ply", false);
  } else {
    read_stl(path, bytes, in);
  }
  return in;
}

/// Checks the reader's soup against the pre-scan; takes the exact coordinates, counts lost faces.
void reconcile_with_scan(const std::string& path, const ScanInfo& info, Soup& soup,
                         MeshRepairs& prior) {
  // The reader must have seen what the scan saw; otherwise it failed silently somewhere.
  if (!info.exact_points.empty()) {
    if (info.exact_points.size() != soup.points.size())
      fail(path, "OpenMesh's reader returned " + plural(soup.points.size(), "vertex") +
                     ", but the file holds " + std::to_string(info.exact_points.size()));
    soup.points = info.exact_points;  // full double precision; OpenMesh's readers pass floats
  }
  if (info.faces_in_file >= 0) {
    const long long got = static_cast<long long>(soup.polygons.size());
    if (got > info.faces_in_file)
      fail(path, "OpenMesh's reader returned " + plural(got, "face") + ", but the file holds " +
                     std::to_string(info.faces_in_file));
    // OpenMesh drops faces with a repeated corner without saying so; count them as degenerate.
    prior.dropped_degenerate_faces = static_cast<int>(info.faces_in_file - got);
  }
  for (size_t v = 0; v < soup.points.size(); ++v)
    check_point(path, "vertex " + std::to_string(v), soup.points[v]);
}

}  // namespace

MeshReadResult mesh_from_soup(std::vector<Vec3> points, std::vector<std::vector<int>> polygons,
                              const std::string& what, const MeshReadOptions& options) {
  MeshReadResult r = build(Soup{std::move(points), std::move(polygons)}, what, options, false, {});
  r.format = "soup";
  return r;
}

MeshReadResult read_mesh(const std::string& path, const MeshReadOptions& options) {
  const std::string ext = mesh_extension(path);
  const std::string bytes = read_bytes(path);
  ParsedFile in = parse_file(path, ext, bytes);
  reconcile_with_scan(path, in.info, in.soup, in.prior);
  MeshReadResult r =
      build(std::move(in.soup), path, options, in.triangle_soup, std::move(in.prior));
  r.format = in.format;
  return r;
}

}  // namespace spiralcool
