#pragma once
// What the episode loop asks of a controller each step: joint torques from
// the robot's dynamics at the current state and the contacts sensed.
// Implementations keep their workspaces preallocated (no allocation per step).

#include <Eigen/Core>
#include <span>

#include "palpate/control/dynamics.hpp"
#include "palpate/control/force_guard.hpp"
#include "palpate/core/contact.hpp"

namespace palpate::control {

class Controller {
 public:
  virtual ~Controller() = default;

  /// Writes τ (size n, N·m) for the state `dynamics` holds at time t_s (s).
  /// `contacts` are the tactile skin's, sensed at t_s from the step just
  /// taken (one step late, as on a real robot), at most one per link.
  /// Torques beyond the effort limits are clamped by the simulator.
  virtual void compute(const Dynamics& dynamics, std::span<const core::Contact> contacts, double t_s,
                       Eigen::Ref<Eigen::VectorXd> tau_N_m) = 0;

  /// Index of the reference frame (or trajectory segment) tracked after the
  /// last compute(); −1 when the controller tracks none.
  [[nodiscard]] virtual int reference_index() const { return -1; }

  /// The arm's force-guard events so far (yields and retreats); none for a
  /// controller without an arm task.
  [[nodiscard]] virtual std::span<const ArmEvent> arm_events() const { return {}; }
};

}  // namespace palpate::control
