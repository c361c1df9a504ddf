#pragma once
// The rest posture a hand controller holds, moving toward the one the arm
// task's reference asks for at a bounded joint speed: a finger row that
// closed to enter an opening opens again at that speed instead of springing
// against the wall.

#include <Eigen/Core>

namespace palpate::control {

class RestPostureRamp {
 public:
  /// Starts at `rest` (size n); `speed_rad_s` > 0.
  RestPostureRamp(const Eigen::VectorXd& rest, double speed_rad_s);

  /// Moves every joint toward `target` (size n) by at most speed · dt_s.
  void update(const Eigen::VectorXd& target, double dt_s);
  [[nodiscard]] const Eigen::VectorXd& current() const { return current_; }
  /// Whether joint d rests away from where it started (a reference moved it).
  [[nodiscard]] bool moved(int d) const { return current_[d] != start_[d]; }

 private:
  Eigen::VectorXd start_, current_;
  double speed_rad_s_;
};

}  // namespace palpate::control
