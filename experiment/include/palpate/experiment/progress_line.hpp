#pragma once
// The live progress line of a run on stderr (simulated time, contacts now,
// real-time factor): rewritten in place on a terminal, one line every few
// seconds in a pipe or a CI log.

#include <chrono>

#include "palpate/core/step_recorder.hpp"

namespace palpate::experiment {

class ProgressLine final : public core::StepRecorder {
 public:
  explicit ProgressLine(double duration_s);
  void record(const core::StepRecord& step) override;
  void finish() override;

 private:
  using Clock = std::chrono::steady_clock;
  void print(double t_s, int contacts, Clock::time_point now) const;
  double duration_s_;
  bool terminal_;
  Clock::time_point start_, last_;
};

}  // namespace palpate::experiment
