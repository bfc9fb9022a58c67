#include "core/check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

using namespace spiralcool;

TEST(Check, AtLeastPassesFromTheLimitUp) {
  const Check c = Check::at_least("coverage", 0.95, 0.9);
  EXPECT_EQ(c.name, "coverage");
  EXPECT_EQ(c.value, 0.95);
  EXPECT_EQ(c.limit, 0.9);
  EXPECT_EQ(c.compare, Compare::kAtLeast);
  EXPECT_TRUE(c.pass);
  EXPECT_TRUE(Check::at_least("x", 0.9, 0.9).pass);  // the limit itself passes
  EXPECT_FALSE(Check::at_least("x", 0.8999, 0.9).pass);
}

TEST(Check, AtMostPassesFromTheLimitDown) {
  const Check c = Check::at_most("tube_tolerance", 0.4, 0.5);
  EXPECT_EQ(c.compare, Compare::kAtMost);
  EXPECT_TRUE(c.pass);
  EXPECT_TRUE(Check::at_most("x", 0.5, 0.5).pass);
  EXPECT_FALSE(Check::at_most("x", 0.5001, 0.5).pass);
}

TEST(Check, SlackWidensTheBoundOnlyByItself) {
  EXPECT_TRUE(Check::at_least("x", 9.99, 10, 0.01).pass);
  EXPECT_FALSE(Check::at_least("x", 9.98, 10, 0.01).pass);
  EXPECT_TRUE(Check::at_most("x", 10.01, 10, 0.01).pass);
  EXPECT_FALSE(Check::at_most("x", 10.02, 10, 0.01).pass);
  // The slack decides the pass only; value and limit are reported as measured and as set.
  const Check c = Check::at_least("x", 9.99, 10, 0.01);
  EXPECT_EQ(c.value, 9.99);
  EXPECT_EQ(c.limit, 10);
}

TEST(Check, ANanMeasurementNeverPasses) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(Check::at_least("x", nan, 1).pass);
  EXPECT_FALSE(Check::at_most("x", nan, 1).pass);
  EXPECT_FALSE(Check::at_least("x", nan, 1, 1e9).pass);
}

TEST(Check, InfiniteValuesCompareAsNumbers) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(Check::at_least("turn_gap", inf, 14).pass);  // no neighbouring turn at all
  EXPECT_FALSE(Check::at_most("x", inf, 14).pass);
}

TEST(Check, OnAndNearSayWhichChannelAndWhere) {
  Check c = Check::at_least("leg_clearance", 3, 5);
  EXPECT_TRUE(c.channel.empty());
  EXPECT_FALSE(c.at.has_value());
  EXPECT_TRUE(c.to.empty());
  EXPECT_EQ(c.bend, 0);
  c.on("core-1").near(Vec3(1, 2, 3), "part");
  EXPECT_EQ(c.channel, "core-1");
  ASSERT_TRUE(c.at.has_value());
  EXPECT_EQ(*c.at, Vec3(1, 2, 3));
  EXPECT_EQ(c.to, "part");
  EXPECT_FALSE(c.pass);  // saying where changes nothing else
  EXPECT_EQ(c.value, 3);
}

TEST(Check, CompareIsWrittenAsInReportJson) {
  EXPECT_EQ(std::string(to_string(Compare::kAtLeast)), ">=");
  EXPECT_EQ(std::string(to_string(Compare::kAtMost)), "<=");
}

TEST(Check, AllPassOnlyWhenEveryCheckPasses) {
  EXPECT_TRUE(all_pass({}));
  std::vector<Check> checks = {Check::at_least("a", 1, 0), Check::at_most("b", 0, 1)};
  EXPECT_TRUE(all_pass(checks));
  checks.push_back(Check::at_least("c", 0, 1));
  EXPECT_FALSE(all_pass(checks));
  checks.insert(checks.begin(), Check::at_most("d", 2, 1));
  checks.pop_back();
  EXPECT_FALSE(all_pass(checks));
}
