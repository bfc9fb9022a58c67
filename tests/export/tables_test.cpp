#include "export/tables.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "bending/machine_table.h"
#include "bending/tube_path.h"
#include "core/samples/shapes.h"

using namespace spiralcool;

namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

/// The number a field holds, requiring the whole field to be one number.
double number(const std::string& field) {
  char* end = nullptr;
  const double v = std::strtod(field.c_str(), &end);
  EXPECT_TRUE(!field.empty() && *end == '\0') << '"' << field << '"';
  return v;
}

/// Significant digits written in a field ("0.000123456789" → 9).
int significant_digits(const std::string& field) {
  std::string mantissa = field.substr(0, field.find_first_of("eE"));
  int digits = 0;
  bool leading = true;
  for (char c : mantissa) {
    if (c < '0' || c > '9') continue;
    if (leading && c == '0') continue;
    leading = false;
    ++digits;
  }
  return digits;
}

TubePath two_bends() {
  TubePath p;
  p.points = {{0, 0, 0}, {200, 0, 0}, {200, 150, 0}, {200, 150, 120}};
  p.clr = {0, 30, 40, 0};
  return p;
}

}  // namespace

// ---- Numbers ------------------------------------------------------------------------------------

TEST(Tables, NumbersKeepAtLeastNineSignificantDigits) {
  // contract.md: at least 9 significant digits, '.' decimals.
  for (double v : {1.0 / 3.0, -2.0 / 7.0, 123456.789012345, 1e-7 * M_PI, 6.02214076e23, 0.1}) {
    const std::string s = format_number(v);
    EXPECT_NEAR(number(s), v, 1e-9 * std::abs(v)) << s;
    EXPECT_EQ(s.find(','), std::string::npos) << s;
  }
  EXPECT_GE(significant_digits(format_number(1.0 / 3.0)), 9);
  EXPECT_GE(significant_digits(format_number(123456.789012345)), 9);
  EXPECT_EQ(format_number(0.5), "0.5");  // no padding where none is needed
  EXPECT_EQ(format_number(12), "12");
}

TEST(Tables, SpecialValuesAreWrittenAsWords) {
  EXPECT_EQ(format_number(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(format_number(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(format_number(std::nan("")), "nan");
  EXPECT_EQ(format_number(-0.0), "0");
}

// ---- bdm.csv ------------------------------------------------------------------------------------

TEST(Tables, BdmHasOneRowPerVertexInOrder) {
  const Mesh disk = make_disk(20.0, {2.0, 0.3, 1});
  std::vector<double> distance(disk.n_vertices());
  for (auto v : disk.vertices()) distance[v.idx()] = 20.0 - disk.point(v).head<2>().norm();
  const auto rows = lines(bdm_csv(disk, distance, {}));
  ASSERT_EQ(rows.size(), disk.n_vertices() + 1);
  EXPECT_EQ(rows[0], "vertex,x,y,z,distance");
  for (auto v : disk.vertices()) {
    const auto f = fields(rows[v.idx() + 1]);
    ASSERT_EQ(f.size(), 5u);
    EXPECT_EQ(f[0], std::to_string(v.idx()));
    const Vec3 p = disk.point(v);
    EXPECT_NEAR(number(f[1]), p.x(), 1e-10);
    EXPECT_NEAR(number(f[2]), p.y(), 1e-10);
    EXPECT_NEAR(number(f[3]), p.z(), 1e-10);
    EXPECT_NEAR(number(f[4]), distance[v.idx()], 1e-10);
  }
}

TEST(Tables, BdmNumbersVerticesAsInTheInputFile) {
  const Mesh m = make_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}});
  const auto rows = lines(bdm_csv(m, {0, 0, 0.25}, {4, 7, 9}));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[1], "4,0,0,0,0");
  EXPECT_EQ(rows[2], "7,1,0,0,0");
  EXPECT_EQ(rows[3], "9,0,1,0,0.25");
}

// ---- axes.csv and regions.csv -------------------------------------------------------------------

TEST(Tables, AxesListEveryPointOfEveryChannelInletFirst) {
  ChannelAxis a, b;
  a.id = "cavity-1";
  a.points = {{0, 0, 0}, {1.0 / 3.0, 2, 3}, {4, 5, 6}};
  b.id = "core-1";
  b.points = {{-1, -2, -3.5}};
  const auto rows = lines(axes_csv({a, b}));
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0], "channel,point,x,y,z");
  EXPECT_EQ(rows[1], "cavity-1,0,0,0,0");
  const auto f = fields(rows[2]);
  ASSERT_EQ(f.size(), 5u);
  EXPECT_EQ(f[0], "cavity-1");
  EXPECT_EQ(f[1], "1");
  EXPECT_NEAR(number(f[2]), 1.0 / 3.0, 1e-12);
  EXPECT_GE(significant_digits(f[2]), 9);
  EXPECT_EQ(rows[3], "cavity-1,2,4,5,6");
  EXPECT_EQ(rows[4], "core-1,0,-1,-2,-3.5");
  EXPECT_EQ(lines(axes_csv({})), std::vector<std::string>{"channel,point,x,y,z"});
}

TEST(Tables, RegionsListEveryFace) {
  const auto rows = lines(regions_csv("core-2", {1, 1, 0, 3}));
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0], "surface,face,region");
  EXPECT_EQ(rows[1], "core-2,0,1");
  EXPECT_EQ(rows[3], "core-2,2,0");
  EXPECT_EQ(rows[4], "core-2,3,3");
}

// ---- Tube tables --------------------------------------------------------------------------------

TEST(Tables, TubeXyzGivesEndPointsAnEmptyRadius) {
  const TubePath p = two_bends();
  const auto rows = lines(tube_xyz_csv(p));
  ASSERT_EQ(rows.size(), p.points.size() + 1);
  EXPECT_EQ(rows[0], "point,x,y,z,clr");
  EXPECT_EQ(rows[1], "0,0,0,0,");
  EXPECT_EQ(rows[2], "1,200,0,0,30");
  EXPECT_EQ(rows[3], "2,200,150,0,40");
  EXPECT_EQ(rows[4], "3,200,150,120,");
  EXPECT_EQ(fields(rows[4]).size(), 5u);
}

TEST(Tables, TubeLraRowsEndWithTheLastStraightAlone) {
  const LraTable lra = lra_from_path(two_bends());
  const auto rows = lines(tube_lra_csv(lra));
  ASSERT_EQ(rows.size(), lra.rows.size() + 1);
  EXPECT_EQ(rows[0], "bend,l,r,a,clr");
  for (size_t i = 0; i < lra.rows.size(); ++i) {
    const auto f = fields(rows[i + 1]);
    ASSERT_EQ(f.size(), 5u) << rows[i + 1];
    EXPECT_EQ(f[0], std::to_string(lra.rows[i].bend));
    EXPECT_NEAR(number(f[1]), lra.rows[i].l, 1e-9 * std::abs(lra.rows[i].l));
    if (i + 1 < lra.rows.size()) {
      EXPECT_NEAR(number(f[2]), lra.rows[i].r, 1e-9);
      EXPECT_NEAR(number(f[3]), lra.rows[i].a, 1e-9);
      EXPECT_NEAR(number(f[4]), lra.rows[i].clr, 1e-9);
    } else {
      EXPECT_EQ(f[2] + f[3] + f[4], "") << rows[i + 1];
    }
  }
}

TEST(Tables, TubeMachineRowsAreTheProgram) {
  const LraTable lra = lra_from_path(two_bends());
  MachineOptions o;
  o.springback_fixed_deg = 1.5;
  o.springback_per_deg = 0.02;
  const MachineTable m = machine_table(lra, o);
  const auto rows = lines(tube_machine_csv(m));
  ASSERT_EQ(rows.size(), m.rows.size() + 1);
  EXPECT_EQ(rows[0], "bend,y,b,c,clr");
  const auto first = fields(rows[1]);
  ASSERT_EQ(first.size(), 5u);
  EXPECT_EQ(first[0], "1");
  EXPECT_NEAR(number(first[1]), m.rows[0].y, 1e-9);
  EXPECT_EQ(first[2], "0");
  EXPECT_NEAR(number(first[3]), 93.3, 1e-9);
  EXPECT_EQ(first[4], "30");
  const auto last = fields(rows.back());
  ASSERT_EQ(last.size(), 5u);
  EXPECT_EQ(last[0], "3");
  EXPECT_NEAR(number(last[1]), m.rows.back().y, 1e-9);
  EXPECT_EQ(last[2] + last[3] + last[4], "");
}
