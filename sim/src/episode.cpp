#include "palpate/sim/episode.hpp"

#include <cmath>
#include <sstream>

#include "palpate/core/option_check.hpp"

namespace palpate::sim {

void EpisodeOptions::validate() const {
  core::require_positive_at_most(duration_s, 1800.0, "EpisodeOptions::duration_s");
  core::require_positive(max_joint_speed_rad_s, "EpisodeOptions::max_joint_speed_rad_s");
}

Episode::Episode(const RobotModel& model, World& world, MultibodyDynamics& dynamics, TactileSkin& skin,
                 control::Controller& controller)
    : model_(model),
      world_(world),
      dynamics_(dynamics),
      skin_(skin),
      controller_(controller),
      tau_N_m_(Eigen::VectorXd::Zero(world.n())),
      T_world_link_(model.links.size(), Eigen::Isometry3d::Identity()) {
  if (dynamics.n() != world.n() || model.num_dofs() != world.n())
    throw std::invalid_argument("Episode: world, dynamics and model have different numbers of joints");
}

void Episode::add_recorder(core::StepRecorder& recorder) { recorders_.push_back(&recorder); }

long long Episode::run(const EpisodeOptions& options) {
  options.validate();
  max_joint_speed_rad_s_ = options.max_joint_speed_rad_s;
  const long long steps = std::llround(options.duration_s / world_.options().time_step_s);
  long long taken = 0;
  for (core::StepRecorder* recorder : recorders_) recorder->begin(steps);
  try {
    for (; taken < steps; ++taken) step();
  } catch (const SimulationDiverged&) {
    for (core::StepRecorder* recorder : recorders_) recorder->finish();
    throw;
  }
  for (core::StepRecorder* recorder : recorders_) recorder->finish();
  return taken;
}

void Episode::step() {
  sense();
  control();
  actuate();
  integrate();
  record();
}

void Episode::sense() {
  t_s_ = world_.time_s();
  contacts_ = skin_.sense(world_);
  dynamics_.set_state(world_.q(), world_.qdot());
  // The poses of the state sensed at t_s_, for the taxels and the recorders.
  for (int link = 0; link < static_cast<int>(T_world_link_.size()); ++link)
    T_world_link_[link] = dynamics_.link_pose(link);
  taxel_samples_ = skin_.sense_taxels(T_world_link_, t_s_);
}

void Episode::control() { controller_.compute(dynamics_, contacts_, t_s_, tau_N_m_); }

void Episode::actuate() {
  for (int d = 0; d < tau_N_m_.size(); ++d)
    if (!std::isfinite(tau_N_m_[d]))
      throw SimulationDiverged(t_s_, model_.dof_joint(d).name, "got a non-finite torque from the controller");
}

void Episode::integrate() {
  world_.step(tau_N_m_);
  const Eigen::VectorXd& qdot = world_.qdot();
  for (int d = 0; d < qdot.size(); ++d)
    if (std::abs(qdot[d]) > max_joint_speed_rad_s_) {
      std::ostringstream text;
      text << "ran away at " << qdot[d] << " rad/s (limit " << max_joint_speed_rad_s_ << " rad/s)";
      throw SimulationDiverged(world_.time_s(), model_.dof_joint(d).name, text.str());
    }
}

void Episode::record() {
  const core::StepRecord step{t_s_, contacts_, T_world_link_, controller_.reference_index(), skin_.has_taxels(),
                              taxel_samples_};
  for (core::StepRecorder* recorder : recorders_) recorder->record(step);
}

}  // namespace palpate::sim
