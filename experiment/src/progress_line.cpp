#include "palpate/experiment/progress_line.hpp"

#include <unistd.h>

#include <cstdio>
#include <utility>

namespace palpate::experiment {

ProgressLine::ProgressLine(double duration_s, std::function<Touches()> touches)
    : duration_s_(duration_s), touches_(std::move(touches)), terminal_(isatty(STDERR_FILENO) == 1), start_(Clock::now()), last_(start_) {}

void ProgressLine::record(const core::StepRecord& step) {
  const Clock::time_point now = Clock::now();
  if (now - last_ < (terminal_ ? std::chrono::milliseconds(200) : std::chrono::seconds(5))) return;
  last_ = now;
  print(step.t_s, static_cast<int>(step.contacts.size()), now);
}

void ProgressLine::finish() {
  if (terminal_) std::fputs("\n", stderr);
}

void ProgressLine::print(double t_s, int contacts, Clock::time_point now) const {
  const double wall_s = std::chrono::duration<double>(now - start_).count();
  char touch[64] = "";
  if (touches_) {
    const Touches touches = touches_();
    std::snprintf(touch, sizeof touch, "  touch %d, felt %.1f cm³", touches.begun, touches.occupied_m3 * 1e6);
  }
  std::fprintf(stderr, "%s%7.2f / %.2f s%s  contacts %2d  real-time factor %.2f%s", terminal_ ? "\r" : "", t_s,
               duration_s_, touch, contacts, wall_s > 0 ? t_s / wall_s : 0.0, terminal_ ? "" : "\n");
  std::fflush(stderr);
}

}  // namespace palpate::experiment
