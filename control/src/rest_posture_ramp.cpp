#include "palpate/control/rest_posture_ramp.hpp"

#include <algorithm>
#include <stdexcept>

namespace palpate::control {

RestPostureRamp::RestPostureRamp(const Eigen::VectorXd& rest, double speed_rad_s)
    : start_(rest), current_(rest), speed_rad_s_(speed_rad_s) {
  if (!(speed_rad_s > 0.0)) throw std::invalid_argument("RestPostureRamp: speed_rad_s must be > 0");
}

void RestPostureRamp::update(const Eigen::VectorXd& target, double dt_s) {
  if (target.size() != current_.size()) throw std::invalid_argument("RestPostureRamp: target size mismatch");
  const double step = speed_rad_s_ * std::max(0.0, dt_s);
  for (int d = 0; d < current_.size(); ++d) current_[d] += std::clamp(target[d] - current_[d], -step, step);
}

}  // namespace palpate::control
