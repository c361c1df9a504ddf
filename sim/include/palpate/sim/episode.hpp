#pragma once
// The episode loop (MuJoCo-style named stages). Each fixed time step is
//   sense     skin reads the contacts of the step just taken; the controller's
//             dynamics model is set to the world's q, q̇; with taxels, the
//             skin samples the surface under the links in contact
//   control   the controller computes τ
//   actuate   τ is checked (non-finite → divergence); the world clamps it
//   integrate one world step; a non-finite or runaway joint → divergence
//   record    every recorder gets (t, contacts, link poses, reference index,
//             taxel samples)
// single-threaded and deterministic: equal inputs give equal records. t, the
// contacts and the poses of one record all belong to the state at the start
// of the step.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "palpate/control/controller.hpp"
#include "palpate/core/contact.hpp"
#include "palpate/core/step_recorder.hpp"
#include "palpate/sim/multibody_dynamics.hpp"
#include "palpate/sim/robot_model.hpp"
#include "palpate/sim/tactile_skin.hpp"
#include "palpate/sim/world.hpp"

namespace palpate::sim {

struct EpisodeOptions {
  /// Simulated duration, s; in (0, 1800]. The episode takes round(duration /
  /// time step) steps, and its recorders reserve a row a step: the bound keeps
  /// that memory within a few hundred MB (the thesis' runs last under a minute).
  double duration_s = 1.0;
  /// A joint faster than this has run away, rad/s; > 0. Below Bullet's own
  /// clamp of 100 rad/s, which would otherwise hide a runaway; the Allegro's
  /// fastest joints are rated about 6 rad/s.
  double max_joint_speed_rad_s = 50.0;

  /// Throws core::OptionError naming the bad field ("Struct::field").
  void validate() const;
};

class Episode {
 public:
  /// Borrows everything; all must outlive the episode. `dynamics` is the
  /// controller's model of the same robot as `world`.
  Episode(const RobotModel& model, World& world, MultibodyDynamics& dynamics, TactileSkin& skin,
          control::Controller& controller);

  /// Adds a recorder (borrowed); recorders are called in the order added.
  void add_recorder(core::StepRecorder& recorder);

  /// Runs options.duration_s of steps, then calls finish() on every recorder.
  /// On divergence it stops, calls finish() all the same (what was recorded
  /// stays valid) and rethrows the SimulationDiverged naming the time and joint.
  /// Returns the number of steps taken.
  long long run(const EpisodeOptions& options);

  /// One step: the five stages in order. Allocates nothing in the steady state.
  void step();

  // The stages, in order.
  void sense();
  void control();
  void actuate();
  void integrate();
  void record();

  [[nodiscard]] const Eigen::VectorXd& torques() const { return tau_N_m_; }
  [[nodiscard]] std::span<const core::Contact> contacts() const { return contacts_; }

 private:
  const RobotModel& model_;
  World& world_;
  MultibodyDynamics& dynamics_;
  TactileSkin& skin_;
  control::Controller& controller_;
  std::vector<core::StepRecorder*> recorders_;
  double max_joint_speed_rad_s_ = EpisodeOptions{}.max_joint_speed_rad_s;

  /// Written by sense: the time of the state and contacts, s.
  double t_s_ = 0.0;
  /// Written by sense: the skin's contacts (its buffer), in link order.
  std::span<const core::Contact> contacts_;
  /// Written by control, read by actuate and integrate: τ, size n, N·m.
  Eigen::VectorXd tau_N_m_;
  /// Written by sense: T_world_link per model link at t_s_.
  std::vector<Eigen::Isometry3d> T_world_link_;
  /// Written by sense: the skin's taxel samples (its buffer; empty without taxels).
  std::span<const core::TactileSample> taxel_samples_;
};

}  // namespace palpate::sim
