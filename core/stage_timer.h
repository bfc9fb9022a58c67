#pragma once
/// \file stage_timer.h
/// Wall time per pipeline stage, as report.json's `timing_ms` lists it: each lap adds the time
/// since the previous lap (or the timer's start) to its stage.

#include <chrono>
#include <map>
#include <string>

namespace spiralcool {

class StageTimer {
 public:
  explicit StageTimer(std::map<std::string, double>& out) : out_(out) {}
  void lap(const std::string& stage) {
    const auto now = std::chrono::steady_clock::now();
    out_[stage] += std::chrono::duration<double, std::milli>(now - last_).count();
    last_ = now;
  }

 private:
  std::map<std::string, double>& out_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace spiralcool
