// A wall-clock budget shared by the stages of one plan().
#pragma once

#include <chrono>

namespace narrowgap::planner_ompl {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  explicit Deadline(double seconds)
      : start_(Clock::now()),
        end_(start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds))) {}
  bool passed() const { return Clock::now() >= end_; }
  double remainingS() const { return std::chrono::duration<double>(end_ - Clock::now()).count(); }
  double elapsedS() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  Clock::time_point start_;
  Clock::time_point end_;
};

}  // namespace narrowgap::planner_ompl
