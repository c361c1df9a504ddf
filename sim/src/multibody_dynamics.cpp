#include "palpate/sim/multibody_dynamics.hpp"

#include "bullet_multibody.hpp"
#include "multibody_kernels.hpp"
#include "size_checks.hpp"

namespace palpate::sim {

struct MultibodyDynamics::Impl {
  Impl(const RobotModel& model, const Eigen::Isometry3d& T_world_base, const Eigen::Vector3d& gravity)
      : multibody(build_multibody(model, T_world_base, clamped_zero_posture(model))),
        kernels(multibody),
        gravity_world(gravity),
        q(clamped_zero_posture(model)),
        qdot(Eigen::VectorXd::Zero(model.num_dofs())),
        q_lower(model.num_dofs()),
        q_upper(model.num_dofs()),
        effort(model.num_dofs()) {
    for (int d = 0; d < model.num_dofs(); ++d) {
      const JointInfo& joint = model.dof_joint(d);
      q_lower[d] = joint.lower_rad;
      q_upper[d] = joint.upper_rad;
      effort[d] = joint.effort_N_m;
    }
    for (const LinkInfo& link : model.links) link_names.push_back(link.name);
  }

  void check_link(int link) const {
    if (link < 0 || link >= static_cast<int>(link_names.size()))
      throw std::out_of_range("link index " + std::to_string(link) + " out of range");
  }

  /// Refreshes the articulated-body inertias if set_state ran since the last refresh:
  /// the pass costs about 6 µs (23 DOF), and many controllers never ask for M⁻¹.
  void refresh_articulated_inertia_if_stale() {
    if (!articulated_inertia_stale) return;
    kernels.refresh_articulated_inertia(*multibody.body);
    articulated_inertia_stale = false;
  }

  BulletMultibody multibody;
  MultibodyKernels kernels;
  bool articulated_inertia_stale = true;
  Eigen::Vector3d gravity_world;
  Eigen::VectorXd q, qdot, q_lower, q_upper, effort;
  std::vector<std::string> link_names;
};

MultibodyDynamics::MultibodyDynamics(const RobotModel& model, const Eigen::Isometry3d& T_world_base,
                                     const Eigen::Vector3d& gravity_world_m_s2)
    : impl_(std::make_unique<Impl>(model, T_world_base, gravity_world_m_s2)) {}

MultibodyDynamics::~MultibodyDynamics() = default;

void MultibodyDynamics::set_state(const Eigen::Ref<const Eigen::VectorXd>& q,
                                  const Eigen::Ref<const Eigen::VectorXd>& qdot) {
  require_size(q.size(), n(), "q");
  require_size(qdot.size(), n(), "qdot");
  Impl& s = *impl_;
  s.q = q;
  s.qdot = qdot;
  btMultiBody& body = *s.multibody.body;
  for (int d = 0; d < n(); ++d) {
    body.setJointPos(s.multibody.dof_bullet_link[d], q[d]);
    body.setJointVel(s.multibody.dof_bullet_link[d], qdot[d]);
  }
  s.kernels.update_kinematics(body);
  s.articulated_inertia_stale = true;
}

int MultibodyDynamics::n() const { return static_cast<int>(impl_->q.size()); }
const Eigen::VectorXd& MultibodyDynamics::q() const { return impl_->q; }
const Eigen::VectorXd& MultibodyDynamics::qdot() const { return impl_->qdot; }
const Eigen::VectorXd& MultibodyDynamics::q_lower() const { return impl_->q_lower; }
const Eigen::VectorXd& MultibodyDynamics::q_upper() const { return impl_->q_upper; }
const Eigen::VectorXd& MultibodyDynamics::effort_limit() const { return impl_->effort; }
int MultibodyDynamics::num_links() const { return static_cast<int>(impl_->link_names.size()); }

const std::string& MultibodyDynamics::link_name(int link) const {
  impl_->check_link(link);
  return impl_->link_names[link];
}

std::optional<int> MultibodyDynamics::find_link(std::string_view name) const {
  for (int i = 0; i < num_links(); ++i)
    if (impl_->link_names[i] == name) return i;
  return std::nullopt;
}

Eigen::Isometry3d MultibodyDynamics::link_pose(int link) const {
  impl_->check_link(link);
  return impl_->kernels.link_pose(*impl_->multibody.body, link);
}

void MultibodyDynamics::gravity_torques(Eigen::Ref<Eigen::VectorXd> tau_N_m) const {
  require_size(tau_N_m.size(), n(), "tau_N_m");
  impl_->kernels.gravity_torques(*impl_->multibody.body, impl_->gravity_world, tau_N_m);
}

void MultibodyDynamics::apply_inverse_mass(const Eigen::Ref<const Eigen::VectorXd>& f,
                                           Eigen::Ref<Eigen::VectorXd> out) const {
  require_size(f.size(), n(), "f");
  require_size(out.size(), n(), "out");
  impl_->refresh_articulated_inertia_if_stale();
  impl_->kernels.apply_inverse_mass(*impl_->multibody.body, f, out);
}

void MultibodyDynamics::inverse_mass_matrix(Eigen::Ref<Eigen::MatrixXd> M_inv) const {
  require_size(M_inv.rows(), n(), "M_inv rows");
  require_size(M_inv.cols(), n(), "M_inv cols");
  impl_->refresh_articulated_inertia_if_stale();
  impl_->kernels.inverse_mass_matrix(*impl_->multibody.body, M_inv);
}

void MultibodyDynamics::mass_matrix(Eigen::Ref<Eigen::MatrixXd> M) const {
  require_size(M.rows(), n(), "M rows");
  require_size(M.cols(), n(), "M cols");
  impl_->kernels.mass_matrix(*impl_->multibody.body, M);
}

void MultibodyDynamics::point_jacobian(int link, const Eigen::Vector3d& p_world,
                                       Eigen::Ref<Eigen::Matrix3Xd> J) const {
  impl_->check_link(link);
  require_size(J.cols(), n(), "J cols");
  impl_->kernels.point_jacobian(*impl_->multibody.body, link, p_world, J);
}

}  // namespace palpate::sim
