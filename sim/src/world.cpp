#include "palpate/sim/world.hpp"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "bullet_colliders.hpp"
#include "bullet_multibody.hpp"
#include "multibody_kernels.hpp"
#include "palpate/core/input_error.hpp"
#include "size_checks.hpp"

namespace palpate::sim {
namespace {

[[noreturn]] void bad_option(const char* field, const std::string& requirement, double value) {
  std::ostringstream text;
  text << requirement << ", got " << value;
  throw core::InputError(std::string(field), text.str());
}

}  // namespace

void WorldOptions::validate() const {
  if (!(time_step_s > 0.0) || !std::isfinite(time_step_s)) bad_option("time_step_s", "must be > 0 s", time_step_s);
  if (!gravity_m_s2.allFinite()) throw core::InputError(std::string("gravity_m_s2"), "must be finite");
  if (solver_iterations <= 0) bad_option("solver_iterations", "must be > 0", solver_iterations);
  if (!(contact_erp > 0.0 && contact_erp <= 1.0)) bad_option("contact_erp", "must be in (0, 1]", contact_erp);
  if (!(friction_coefficient >= 0.0) || !std::isfinite(friction_coefficient))
    bad_option("friction_coefficient", "must be ≥ 0", friction_coefficient);
  if (!(collision_margin_m > 0.0) || !std::isfinite(collision_margin_m))
    bad_option("collision_margin_m", "must be > 0 m", collision_margin_m);
  if (!(contact_processing_threshold_m > 0.0) || !std::isfinite(contact_processing_threshold_m))
    bad_option("contact_processing_threshold_m", "must be > 0 m", contact_processing_threshold_m);
}

struct World::Impl {
  Impl(const RobotModel& robot, const Eigen::Isometry3d& T_world_base, const WorldOptions& world_options)
      : options(world_options),
        n(robot.num_dofs()),
        configuration(std::make_unique<btDefaultCollisionConfiguration>()),
        dispatcher(std::make_unique<btCollisionDispatcher>(configuration.get())),
        broadphase(std::make_unique<btDbvtBroadphase>()),
        solver(std::make_unique<btMultiBodyConstraintSolver>()),
        world(std::make_unique<btMultiBodyDynamicsWorld>(dispatcher.get(), broadphase.get(), solver.get(),
                                                         configuration.get())),
        multibody(build_multibody(robot, T_world_base, clamped_zero_posture(robot))),
        kernels(multibody),
        colliders(build_colliders(robot, multibody,
                                  ColliderOptions{options.collision_margin_m, options.friction_coefficient,
                                                  options.contact_processing_threshold_m})),
        q(clamped_zero_posture(robot)),
        qdot(Eigen::VectorXd::Zero(n)),
        tau_applied(Eigen::VectorXd::Zero(n)),
        effort(n),
        damping(n),
        M_inv(n, n),
        implicit_damping(n, n),
        lu(n),
        damped_qdot(Eigen::VectorXd::Zero(n)) {
    world->setGravity(to_bullet(options.gravity_m_s2));
    btContactSolverInfo& info = world->getSolverInfo();
    info.m_numIterations = options.solver_iterations;
    info.m_erp2 = options.contact_erp;

    btMultiBody& body = *multibody.body;
    world->addMultiBody(&body);
    for (const auto& collider : colliders.colliders) {
      // The fixed base never needs contacts with static things.
      const bool is_base = collider->m_link < 0;
      const int group = is_base ? btBroadphaseProxy::StaticFilter : btBroadphaseProxy::DefaultFilter;
      const int mask = is_base ? btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter
                               : btBroadphaseProxy::AllFilter;
      world->addCollisionObject(collider.get(), group, mask);
    }
    for (int d = 0; d < n; ++d) {
      const JointInfo& joint = robot.dof_joint(d);
      const int link = multibody.dof_bullet_link[d];
      effort[d] = joint.effort_N_m;
      damping[d] = joint.damping_N_m_s;
      joint_constraints.push_back(
          std::make_unique<btMultiBodyJointLimitConstraint>(&body, link, joint.lower_rad, joint.upper_rad));
      if (joint.friction_N_m > 0.0)
        // Coulomb friction: a motor holding q̇ = 0 with at most the friction torque.
        joint_constraints.push_back(
            std::make_unique<btMultiBodyJointMotor>(&body, link, 0.0, joint.friction_N_m * options.time_step_s));
    }
    for (const auto& constraint : joint_constraints) world->addMultiBodyConstraint(constraint.get());
    has_damping = (damping.array() > 0.0).any();
  }

  ~Impl() {
    // The world's destructor visits its objects: take them out first.
    for (const auto& constraint : joint_constraints) world->removeMultiBodyConstraint(constraint.get());
    for (const auto& rigid : static_bodies) world->removeRigidBody(rigid.get());
    for (const auto& collider : colliders.colliders) world->removeCollisionObject(collider.get());
    world->removeMultiBody(multibody.body.get());
  }

  void read_state() {
    const btMultiBody& body = *multibody.body;
    for (int d = 0; d < n; ++d) {
      q[d] = body.getJointPos(multibody.dof_bullet_link[d]);
      qdot[d] = body.getJointVel(multibody.dof_bullet_link[d]);
    }
  }

  /// The joint velocities that backward-Euler damping leads to,
  /// (I + dt M⁻¹ D)⁻¹ q̇, so that τ_damping = −D · that is unconditionally stable.
  void update_damped_velocity() {
    btMultiBody& body = *multibody.body;
    kernels.refresh_articulated_inertia(body);
    kernels.inverse_mass_matrix(body, M_inv);
    implicit_damping.noalias() = options.time_step_s * M_inv * damping.asDiagonal();
    implicit_damping.diagonal().array() += 1.0;
    lu.compute(implicit_damping);
    damped_qdot = lu.solve(qdot);
  }

  WorldOptions options;
  int n;
  // Declared in construction order; destroyed in reverse, world after its contents.
  std::unique_ptr<btDefaultCollisionConfiguration> configuration;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  BulletMultibody multibody;
  MultibodyKernels kernels;
  LinkColliders colliders;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> joint_constraints;
  std::vector<std::unique_ptr<btCollisionShape>> static_shapes;
  std::vector<std::unique_ptr<btRigidBody>> static_bodies;

  Eigen::VectorXd q, qdot, tau_applied, effort, damping;
  bool has_damping = false;
  // Scratch of the implicit damping, n × n.
  Eigen::MatrixXd M_inv, implicit_damping;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  Eigen::VectorXd damped_qdot;
  long long steps = 0;
};

World::World(const RobotModel& robot, const Eigen::Isometry3d& T_world_base, const WorldOptions& options) {
  options.validate();
  impl_ = std::make_unique<Impl>(robot, T_world_base, options);
}

World::~World() = default;

void World::add_static_box(const Eigen::Isometry3d& T_world_box, const Eigen::Vector3d& size_m) {
  if (!(size_m.array() > 0.0).all()) throw std::invalid_argument("static box sizes must be positive");
  Impl& s = *impl_;
  auto shape = std::make_unique<btBoxShape>(to_bullet(Eigen::Vector3d(0.5 * size_m)));
  shape->setMargin(s.options.collision_margin_m);
  auto body = std::make_unique<btRigidBody>(0.0, nullptr, shape.get());
  body->setWorldTransform(to_bullet(T_world_box));
  body->setFriction(s.options.friction_coefficient);
  body->setContactProcessingThreshold(s.options.contact_processing_threshold_m);
  s.world->addRigidBody(body.get());
  s.static_shapes.push_back(std::move(shape));
  s.static_bodies.push_back(std::move(body));
}

void World::set_state(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qdot) {
  require_size(q.size(), n(), "q");
  require_size(qdot.size(), n(), "qdot");
  Impl& s = *impl_;
  btMultiBody& body = *s.multibody.body;
  for (int d = 0; d < s.n; ++d) {
    body.setJointPos(s.multibody.dof_bullet_link[d], q[d]);
    body.setJointVel(s.multibody.dof_bullet_link[d], qdot[d]);
  }
  s.kernels.update_kinematics(body);
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  body.updateCollisionObjectWorldTransforms(world_to_local, local_origin);
  s.read_state();
}

void World::step(const Eigen::Ref<const Eigen::VectorXd>& tau_N_m) {
  require_size(tau_N_m.size(), n(), "tau_N_m");
  Impl& s = *impl_;
  btMultiBody& body = *s.multibody.body;
  s.tau_applied = tau_N_m.cwiseMax(-s.effort).cwiseMin(s.effort);
  if (s.has_damping) s.update_damped_velocity();
  for (int d = 0; d < s.n; ++d)
    // Bullet clears joint torques after every step.
    body.addJointTorque(s.multibody.dof_bullet_link[d], s.tau_applied[d] - s.damping[d] * s.damped_qdot[d]);
  // maxSubSteps = 0: exactly one internal step of time_step_s.
  s.world->stepSimulation(s.options.time_step_s, 0, s.options.time_step_s);
  s.read_state();
  ++s.steps;
  if (!s.q.allFinite() || !s.qdot.allFinite())
    throw std::runtime_error("simulation diverged at t = " + std::to_string(time_s()) + " s");
}

int World::n() const { return impl_->n; }
const Eigen::VectorXd& World::q() const { return impl_->q; }
const Eigen::VectorXd& World::qdot() const { return impl_->qdot; }
double World::time_s() const { return static_cast<double>(impl_->steps) * impl_->options.time_step_s; }
const Eigen::VectorXd& World::applied_torques() const { return impl_->tau_applied; }
const WorldOptions& World::options() const { return impl_->options; }

void World::contact_normal_forces(Eigen::Ref<Eigen::VectorXd> force_N) const {
  const Impl& s = *impl_;
  require_size(force_N.size(), static_cast<Eigen::Index>(s.multibody.T_link_body.size()), "force_N");
  force_N.setZero();
  const btMultiBody* body = s.multibody.body.get();
  for (int m = 0; m < s.dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = s.dispatcher->getManifoldByIndexInternal(m);
    for (const btCollisionObject* object : {manifold->getBody0(), manifold->getBody1()}) {
      const btMultiBodyLinkCollider* collider = btMultiBodyLinkCollider::upcast(object);
      if (collider == nullptr || collider->m_multiBody != body) continue;
      // Speculative points (ahead of contact) carry zero impulse.
      for (int p = 0; p < manifold->getNumContacts(); ++p)
        force_N[collider->m_link + 1] += manifold->getContactPoint(p).getAppliedImpulse() / s.options.time_step_s;
    }
  }
}

}  // namespace palpate::sim
