#include "core/stage_timer.h"

#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <string>
#include <thread>

using namespace spiralcool;

TEST(StageTimer, LapsShareTheElapsedTimeWithoutGapsOrOverlaps) {
  std::map<std::string, double> ms;
  const auto start = std::chrono::steady_clock::now();
  {
    StageTimer t(ms);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    t.lap("bdm");
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    t.lap("spiral");
    t.lap("checks");
  }
  const double elapsed =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(ms.size(), 3u);
  EXPECT_GE(ms["bdm"], 5.0);
  EXPECT_GE(ms["spiral"], 5.0);
  EXPECT_GE(ms["checks"], 0.0);
  EXPECT_LT(ms["checks"], ms["spiral"]);
  EXPECT_LE(ms["bdm"] + ms["spiral"] + ms["checks"], elapsed);
}

TEST(StageTimer, AStageLappedTwiceAddsUp) {
  std::map<std::string, double> ms = {{"spiral", 1000.0}};  // an earlier surface's time
  StageTimer t(ms);
  std::this_thread::sleep_for(std::chrono::milliseconds(3));
  t.lap("spiral");
  const double once = ms["spiral"];
  EXPECT_GE(once, 1003.0);
  std::this_thread::sleep_for(std::chrono::milliseconds(3));
  t.lap("spiral");
  EXPECT_GE(ms["spiral"], once + 3.0);
  EXPECT_EQ(ms.size(), 1u);
}
