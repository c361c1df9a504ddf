#pragma once
// The live progress line of a run on stderr (simulated time, contacts now,
// real-time factor, and, when a planner makes touches, the touch under way
// and the volume felt occupied so far): rewritten in place on a terminal, one
// line every few seconds in a pipe or a CI log.

#include <chrono>
#include <functional>

#include "palpate/core/step_recorder.hpp"

namespace palpate::experiment {

class ProgressLine final : public core::StepRecorder {
 public:
  struct Touches {
    /// Touches begun.
    int begun = 0;
    /// Volume of the planner's map felt occupied, m³.
    double occupied_m3 = 0.0;
  };
  /// `touches`, when given, tells how the planner's touches stand.
  explicit ProgressLine(double duration_s, std::function<Touches()> touches = {});
  void record(const core::StepRecord& step) override;
  void finish() override;

 private:
  using Clock = std::chrono::steady_clock;
  void print(double t_s, int contacts, Clock::time_point now) const;
  double duration_s_;
  std::function<Touches()> touches_;
  bool terminal_;
  Clock::time_point start_, last_;
};

}  // namespace palpate::experiment
