#pragma once
// The live progress line of a run on stderr (simulated time, contacts now,
// real-time factor, and the touch under way when a planner makes touches): rewritten in place on a terminal, one line every few
// seconds in a pipe or a CI log.

#include <chrono>
#include <functional>

#include "palpate/core/step_recorder.hpp"

namespace palpate::experiment {

class ProgressLine final : public core::StepRecorder {
 public:
  /// `touches`, when given, tells how many touches have begun.
  explicit ProgressLine(double duration_s, std::function<int()> touches = {});
  void record(const core::StepRecord& step) override;
  void finish() override;

 private:
  using Clock = std::chrono::steady_clock;
  void print(double t_s, int contacts, Clock::time_point now) const;
  double duration_s_;
  std::function<int()> touches_;
  bool terminal_;
  Clock::time_point start_, last_;
};

}  // namespace palpate::experiment
