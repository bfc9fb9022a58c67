#include "export/ply.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "core/samples/shapes.h"

using namespace spiralcool;

namespace {

template <class T>
T get(const std::string& bytes, size_t& at) {
  T v;
  std::memcpy(&v, bytes.data() + at, sizeof(T));
  at += sizeof(T);
  return v;
}

struct Surfaces {
  Mesh a = make_disk(10.0, {2.0, 0.2, 1});
  Mesh b = make_square(8.0, {2.0, 0.2, 2});
  std::vector<double> bdm_a, bdm_b;
  std::vector<int> region_a, region_b;
  Surfaces() {
    for (auto v : a.vertices()) bdm_a.push_back(0.5 * v.idx());
    for (auto v : b.vertices()) bdm_b.push_back(-1.0 * v.idx());
    for (auto f : a.faces()) region_a.push_back(f.idx() % 3);
    region_b.assign(b.n_faces(), 7);
  }
  std::vector<PlySurface> list() const {
    return {{"cavity", &a, &bdm_a, &region_a}, {"core", &b, &bdm_b, &region_b}};
  }
};

}  // namespace

TEST(Ply, HeaderNamesTheSurfacesAndCountsEveryElement) {
  const Surfaces s;
  const std::string ply = working_surfaces_ply(s.list());
  const size_t end = ply.find("end_header\n");
  ASSERT_NE(end, std::string::npos);
  const std::string header = ply.substr(0, end + 11);
  const size_t nv = s.a.n_vertices() + s.b.n_vertices(), nf = s.a.n_faces() + s.b.n_faces();
  EXPECT_EQ(header,
            "ply\n"
            "format binary_little_endian 1.0\n"
            "comment SpiralCool working surfaces, mm\n"
            "comment surface 0 cavity\n"
            "comment surface 1 core\n"
            "element vertex " +
                std::to_string(nv) +
                "\n"
                "property double x\nproperty double y\nproperty double z\nproperty double bdm\n"
                "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                "element face " +
                std::to_string(nf) +
                "\n"
                "property list uchar int vertex_indices\nproperty int surface\n"
                "property int region\n"
                "end_header\n");
  // 4 doubles and 3 colour bytes per vertex; per face a count byte, three indices, surface and
  // region.
  EXPECT_EQ(ply.size(), header.size() + nv * (4 * 8 + 3) + nf * (1 + 5 * 4));
}

TEST(Ply, BodyHoldsEachSurfacesPointsBdmAndRegionsInOrder) {
  const Surfaces s;
  const std::string ply = working_surfaces_ply(s.list());
  size_t at = ply.find("end_header\n") + 11;
  for (const Mesh* m : {&s.a, &s.b}) {
    const auto& bdm = m == &s.a ? s.bdm_a : s.bdm_b;
    for (auto v : m->vertices()) {
      const Vec3 p = m->point(v);
      EXPECT_EQ(get<double>(ply, at), p.x());
      EXPECT_EQ(get<double>(ply, at), p.y());
      EXPECT_EQ(get<double>(ply, at), p.z());
      EXPECT_EQ(get<double>(ply, at), bdm[v.idx()]);
      // viridis from the surface's smallest (dark purple #440154) to its largest (yellow
      // #fde725) distance: a's grows with the vertex index, b's falls.
      const std::uint8_t r = get<std::uint8_t>(ply, at), g = get<std::uint8_t>(ply, at),
                         b = get<std::uint8_t>(ply, at);
      const bool lowest = bdm[v.idx()] == *std::min_element(bdm.begin(), bdm.end());
      const bool highest = bdm[v.idx()] == *std::max_element(bdm.begin(), bdm.end());
      if (lowest) {
        EXPECT_EQ((std::array<int, 3>{r, g, b}), (std::array<int, 3>{0x44, 0x01, 0x54}));
      }
      if (highest) {
        EXPECT_EQ((std::array<int, 3>{r, g, b}), (std::array<int, 3>{0xfd, 0xe7, 0x25}));
      }
    }
  }
  int base = 0, surface = 0;
  for (const Mesh* m : {&s.a, &s.b}) {
    const auto& region = m == &s.a ? s.region_a : s.region_b;
    for (auto f : m->faces()) {
      ASSERT_EQ(get<std::uint8_t>(ply, at), 3);
      for (auto v : m->fv_range(f)) EXPECT_EQ(get<std::int32_t>(ply, at), base + v.idx());
      EXPECT_EQ(get<std::int32_t>(ply, at), surface);
      EXPECT_EQ(get<std::int32_t>(ply, at), region[f.idx()]);
    }
    base += static_cast<int>(m->n_vertices());
    ++surface;
  }
  EXPECT_EQ(at, ply.size());
}

TEST(Ply, NoSurfacesGiveAnEmptyButValidFile) {
  const std::string ply = working_surfaces_ply({});
  EXPECT_NE(ply.find("element vertex 0\n"), std::string::npos);
  EXPECT_NE(ply.find("element face 0\n"), std::string::npos);
  EXPECT_EQ(ply.size(), ply.find("end_header\n") + 11);
}

TEST(Ply, ThePartsMapCarriesItsValueAndItsColourGreyWhereNotJudged) {
  const Mesh m = make_disk(10.0, {2.0, 0.2, 1});
  std::vector<double> values(m.n_vertices());
  for (size_t i = 0; i < values.size(); ++i) values[i] = static_cast<double>(i);
  values[1] = std::nan("");  // not judged
  const std::string ply = part_map_ply(m, values, "delta_t", "test map");
  EXPECT_NE(ply.find("comment test map\n"), std::string::npos);
  EXPECT_NE(ply.find("element vertex " + std::to_string(m.n_vertices()) + "\n"), std::string::npos);
  EXPECT_NE(ply.find("property double delta_t\n"), std::string::npos);
  const size_t body = ply.find("end_header\n") + 11;
  ASSERT_NE(body, std::string::npos + 11);
  // Vertex records: 4 doubles and 3 colour bytes; then a face record of 1 + 3 × 4 bytes each.
  EXPECT_EQ(ply.size(), body + m.n_vertices() * (4 * 8 + 3) + m.n_faces() * 13);
  auto vertex = [&](size_t i, double& value, std::array<uint8_t, 3>& rgb) {
    size_t at = body + i * 35 + 24;
    value = get<double>(ply, at);
    for (auto& c : rgb) c = get<uint8_t>(ply, at);
  };
  double v;
  std::array<uint8_t, 3> rgb;
  vertex(1, v, rgb);
  EXPECT_TRUE(std::isnan(v));
  EXPECT_EQ(rgb, (std::array<uint8_t, 3>{0xb0, 0xb0, 0xb0}));
  vertex(0, v, rgb);
  EXPECT_EQ(v, 0.0);
  EXPECT_EQ(rgb, (std::array<uint8_t, 3>{68, 1, 84}));  // viridis at the low end
}
