#include "palpate/sim/world.hpp"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionDispatch/btInternalEdgeUtility.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btBvhTriangleMeshShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btTriangleInfoMap.h>
#include <BulletCollision/CollisionShapes/btTriangleMesh.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "box_triangle_filter.hpp"
#include "bullet_colliders.hpp"
#include "bullet_multibody.hpp"
#include "multibody_kernels.hpp"
#include "palpate/core/input_error.hpp"
#include "palpate/core/option_check.hpp"
#include "palpate/geometry/coplanar_merge.hpp"
#include "size_checks.hpp"

namespace palpate::sim {
namespace {


/// gContactAddedCallback for static meshes flagged CF_CUSTOM_MATERIAL_CALLBACK.
/// Static objects are added after the robot's colliders, so their broadphase
/// proxies have the larger ids and Bullet makes them body B (wrapper 1) of
/// every manifold with a link: the side btAdjustInternalEdgeContacts expects
/// the mesh on.
bool adjust_internal_edge_contact(btManifoldPoint& point, const btCollisionObjectWrapper* link_wrapper, int, int,
                                  const btCollisionObjectWrapper* mesh_wrapper, int mesh_part, int mesh_triangle) {
  btAdjustInternalEdgeContacts(point, mesh_wrapper, link_wrapper, mesh_part, mesh_triangle);
  return true;
}

/// Whether the object collides through spheres only.
bool spheres_only(const btCollisionObject* object) {
  const btCollisionShape* shape = object->getCollisionShape();
  if (!shape->isCompound()) return shape->getShapeType() == SPHERE_SHAPE_PROXYTYPE;
  const auto* compound = static_cast<const btCompoundShape*>(shape);
  for (int child = 0; child < compound->getNumChildShapes(); ++child)
    if (compound->getChildShape(child)->getShapeType() != SPHERE_SHAPE_PROXYTYPE) return false;
  return compound->getNumChildShapes() > 0;
}

/// A dispatcher that gives every contact manifold the breaking threshold of
/// WorldOptions, where Bullet scales it with each shape's size through a
/// process-wide factor.
class ManifoldDispatcher : public btCollisionDispatcher {
 public:
  ManifoldDispatcher(btCollisionConfiguration* configuration, const WorldOptions& options)
      : btCollisionDispatcher(configuration),
        breaking_threshold_m_(options.contact_breaking_threshold_m),
        sphere_breaking_threshold_m_(options.sphere_contact_breaking_threshold_m) {}

  btPersistentManifold* getNewManifold(const btCollisionObject* body0, const btCollisionObject* body1) override {
    btPersistentManifold* manifold = btCollisionDispatcher::getNewManifold(body0, body1);
    const bool sphere = spheres_only(body0) || spheres_only(body1);
    manifold->setContactBreakingThreshold(sphere ? sphere_breaking_threshold_m_ : breaking_threshold_m_);
    return manifold;
  }

 private:
  double breaking_threshold_m_;
  double sphere_breaking_threshold_m_;
};

/// Bullet's multibody world, aware of the colliders of folded links
/// (bullet_colliders.hpp): it moves them with their bodies after every step,
/// and keeps the robot one simulation island. Bullet joins a multibody's
/// islands through the colliders it moves (one per body); without the
/// others, their contacts could be solved apart from the rest of the robot.
/// The world holds no dynamic rigid bodies and no typed constraints, so the
/// robot's colliders and its multibody constraints are all that join islands.
class RobotWorld : public btMultiBodyDynamicsWorld {
 public:
  RobotWorld(btDispatcher* dispatcher, btBroadphaseInterface* broadphase, btMultiBodyConstraintSolver* solver,
             btCollisionConfiguration* configuration, LinkColliders& robot, const WorldOptions& options)
      : btMultiBodyDynamicsWorld(dispatcher, broadphase, solver, configuration),
        robot_(robot),
        skin_stiffness_N_m_(options.skin_stiffness_N_m),
        skin_damping_N_s_m_(options.skin_damping_N_s_m) {}

 protected:
  void solveConstraints(btContactSolverInfo& info) override {
    share_skin_among_points();
    btMultiBodyDynamicsWorld::solveConstraints(info);
  }

  void integrateTransforms(btScalar time_step) override {
    btMultiBodyDynamicsWorld::integrateTransforms(time_step);
    sync_carried_colliders(robot_);
  }

  void calculateSimulationIslands() override {
    btSimulationIslandManager& islands = *getSimulationIslandManager();
    islands.updateActivationState(getCollisionWorld(), getDispatcher());
    const btCollisionObject* first = nullptr;
    for (const auto& collider : robot_.colliders) {
      if (collider->isStaticOrKinematicObject()) continue;
      if (first != nullptr) islands.getUnionFind().unite(first->getIslandTag(), collider->getIslandTag());
      first = collider.get();
    }
    for (int c = 0; c < getNumMultiBodyConstraints(); ++c) {
      const btMultiBodyConstraint* constraint = getMultiBodyConstraint(c);
      if (constraint->getIslandIdA() >= 0 && constraint->getIslandIdB() >= 0)
        islands.getUnionFind().unite(constraint->getIslandIdA(), constraint->getIslandIdB());
    }
    islands.storeIslandActivationState(getCollisionWorld());
  }

 private:
  /// Bullet gives each point of a manifold the whole spring and damper, so a
  /// link face lying on a surface (up to four points) presses four times as
  /// stiff and as damped as a tip on it (one point), and a phalanx meeting a
  /// slope flat strikes it four times as hard (docs/NOTES.md, "The world").
  /// The manifold's points share one skin instead, each by its share of their
  /// penetrations: a link presses as one spring however many points the
  /// manifold keeps, and a point found or dropped at the surface (no
  /// penetration) changes little, where equal shares made the force jump with
  /// the point count as a pad slid over a mesh's edges.
  void share_skin_among_points() {
    if (skin_stiffness_N_m_ <= 0.0) return;
    btDispatcher& dispatcher = *getDispatcher();
    for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
      btPersistentManifold& manifold = *dispatcher.getManifoldByIndexInternal(m);
      double total_m = 0.0;
      for (int p = 0; p < manifold.getNumContacts(); ++p) total_m += skin_share_m(manifold.getContactPoint(p));
      // Each step anew from the skin's own values: a point keeps its
      // combined values from the step it was found in.
      for (int p = 0; p < manifold.getNumContacts(); ++p) {
        btManifoldPoint& point = manifold.getContactPoint(p);
        if (!(point.m_contactPointFlags & BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING)) continue;
        const double share = skin_share_m(point) / total_m;
        point.m_combinedContactStiffness1 = share * skin_stiffness_N_m_;
        point.m_combinedContactDamping1 = share * skin_damping_N_s_m_;
      }
    }
  }

  /// A point's weight in its manifold's skin: its penetration, plus a
  /// micrometre so that points at the surface share evenly.
  static double skin_share_m(const btManifoldPoint& point) {
    if (!(point.m_contactPointFlags & BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING)) return 0.0;
    return std::max(0.0, -static_cast<double>(point.getDistance())) + 1e-6;
  }

  LinkColliders& robot_;
  double skin_stiffness_N_m_;
  double skin_damping_N_s_m_;
};

}  // namespace

void WorldOptions::validate() const {
  core::require_in_range(time_step_s, 0.0005, 0.01, "WorldOptions::time_step_s");
  core::require(gravity_m_s2.allFinite(), "WorldOptions::gravity_m_s2", "must be finite");
  core::require_at_least(solver_iterations, 1, "WorldOptions::solver_iterations");
  core::require(contact_erp > 0.0 && contact_erp <= 1.0, "WorldOptions::contact_erp",
                "must be in (0, 1], got " + core::format_number(contact_erp));
  core::require_non_negative(friction_coefficient, "WorldOptions::friction_coefficient");
  core::require_non_negative(skin_stiffness_N_m, "WorldOptions::skin_stiffness_N_m");
  core::require_non_negative(skin_damping_N_s_m, "WorldOptions::skin_damping_N_s_m");
  core::require_positive(collision_margin_m, "WorldOptions::collision_margin_m");
  core::require_positive(contact_processing_threshold_m, "WorldOptions::contact_processing_threshold_m");
  core::require_positive(contact_breaking_threshold_m, "WorldOptions::contact_breaking_threshold_m");
  core::require_positive(sphere_contact_breaking_threshold_m, "WorldOptions::sphere_contact_breaking_threshold_m");
}

struct World::Impl {
  /// Broadphase group of the robot's colliders (Bullet's predefined groups use bits 0–5).
  static constexpr int robot_filter = 1 << 6;

  Impl(const RobotModel& robot, const Eigen::Isometry3d& T_world_base, const WorldOptions& world_options)
      : options(world_options),
        n(robot.num_dofs()),
        configuration(std::make_unique<btDefaultCollisionConfiguration>()),
        dispatcher(std::make_unique<ManifoldDispatcher>(configuration.get(), options)),
        box_triangle_filter(*configuration->getCollisionAlgorithmCreateFunc(BOX_SHAPE_PROXYTYPE, TRIANGLE_SHAPE_PROXYTYPE)),
        broadphase(std::make_unique<btDbvtBroadphase>()),
        solver(std::make_unique<btMultiBodyConstraintSolver>()),
        multibody(build_multibody(robot, T_world_base, clamped_zero_posture(robot))),
        kernels(multibody),
        colliders(build_colliders(robot, multibody,
                                  ColliderOptions{options.collision_margin_m, options.friction_coefficient,
                                                  options.contact_processing_threshold_m, options.skin_stiffness_N_m,
                                                  options.skin_damping_N_s_m})),
        world(std::make_unique<RobotWorld>(dispatcher.get(), broadphase.get(), solver.get(),
                                                 configuration.get(), colliders, options)),
        q(clamped_zero_posture(robot)),
        qdot(Eigen::VectorXd::Zero(n)),
        tau_applied(Eigen::VectorXd::Zero(n)),
        effort(n),
        damping(n),
        mass(n, n),
        cholesky(n),
        momentum(n),
        damped_qdot(Eigen::VectorXd::Zero(n)) {
    dispatcher->registerCollisionCreateFunc(BOX_SHAPE_PROXYTYPE, TRIANGLE_SHAPE_PROXYTYPE, &box_triangle_filter);
    world->setGravity(to_bullet(options.gravity_m_s2));
    btContactSolverInfo& info = world->getSolverInfo();
    info.m_numIterations = options.solver_iterations;
    info.m_erp2 = options.contact_erp;

    btMultiBody& body = *multibody.body;
    world->addMultiBody(&body);
    for (const auto& collider : colliders.colliders) {
      // Links never collide with each other, and the fixed base needs no
      // contacts at all: broadphase filters keep such pairs out of the pair
      // cache, which the dispatcher would otherwise visit every step only to
      // reject them (many overlap in a bent hand).
      const bool is_base = collider->m_link < 0;
      const int mask = is_base ? 0 : btBroadphaseProxy::AllFilter ^ robot_filter;
      world->addCollisionObject(collider.get(), robot_filter, mask);
    }
    for (int d = 0; d < n; ++d) {
      const JointInfo& joint = robot.dof_joint(d);
      dof_names.push_back(joint.name);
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
  /// (I + dt M⁻¹ D)⁻¹ q̇ = (M + dt D)⁻¹ M q̇, so that τ_damping = −D · that is
  /// unconditionally stable. M by the composite-rigid-body algorithm and a
  /// Cholesky solve, where the full M⁻¹ from n articulated-body products and
  /// an LU solve took about 32 µs for 23 DOF.
  void update_damped_velocity() {
    // Bullet's step leaves the link transforms of the previous q in the cache.
    kernels.update_kinematics(*multibody.body);
    kernels.mass_matrix(*multibody.body, mass);
    momentum.noalias() = mass * qdot;
    mass.diagonal() += options.time_step_s * damping;
    cholesky.compute(mass);
    damped_qdot = cholesky.solve(momentum);
  }

  /// Adds a static body of `shape` at T_world_object; returns its object
  /// index, which the body carries as its user index.
  int add_static_body(std::unique_ptr<btCollisionShape> shape, const Eigen::Isometry3d& T_world_object,
                      int extra_collision_flags) {
    auto body = std::make_unique<btRigidBody>(0.0, nullptr, shape.get());
    body->setWorldTransform(to_bullet(T_world_object));
    body->setFriction(options.friction_coefficient);
    body->setContactProcessingThreshold(options.contact_processing_threshold_m);
    body->setCollisionFlags(body->getCollisionFlags() | extra_collision_flags);
    const int object = static_cast<int>(static_bodies.size());
    body->setUserIndex(object);
    world->addRigidBody(body.get());
    static_shapes.push_back(std::move(shape));
    static_bodies.push_back(std::move(body));
    return object;
  }

  WorldOptions options;
  int n;
  // Declared in construction order and destroyed in reverse; ~Impl takes the
  // world's contents out of it first.
  std::unique_ptr<btDefaultCollisionConfiguration> configuration;
  std::unique_ptr<ManifoldDispatcher> dispatcher;
  BoxTriangleFilter box_triangle_filter;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  BulletMultibody multibody;
  MultibodyKernels kernels;
  LinkColliders colliders;
  std::unique_ptr<RobotWorld> world;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> joint_constraints;
  // Triangle data and edge information of the static meshes, used by their shapes.
  std::vector<std::unique_ptr<btTriangleMesh>> mesh_triangles;
  std::vector<std::unique_ptr<btTriangleInfoMap>> mesh_edge_infos;
  std::vector<std::unique_ptr<btCollisionShape>> static_shapes;
  std::vector<std::unique_ptr<btRigidBody>> static_bodies;

  /// Per DOF, the name of its joint (for messages).
  std::vector<std::string> dof_names;
  Eigen::VectorXd q, qdot, tau_applied, effort, damping;
  bool has_damping = false;
  // Scratch of the implicit damping: M, then M + dt D (n × n), and M q̇.
  Eigen::MatrixXd mass;
  Eigen::LLT<Eigen::MatrixXd> cholesky;
  Eigen::VectorXd momentum;
  Eigen::VectorXd damped_qdot;
  long long steps = 0;
};

World::World(const RobotModel& robot, const Eigen::Isometry3d& T_world_base, const WorldOptions& options) {
  options.validate();
  impl_ = std::make_unique<Impl>(robot, T_world_base, options);
}

World::~World() = default;

int World::add_static_box(const Eigen::Isometry3d& T_world_box, const Eigen::Vector3d& size_m) {
  if (!(size_m.array() > 0.0).all()) throw std::invalid_argument("static box sizes must be positive");
  auto shape = std::make_unique<btBoxShape>(to_bullet(Eigen::Vector3d(0.5 * size_m)));
  shape->setMargin(impl_->options.collision_margin_m);
  return impl_->add_static_body(std::move(shape), T_world_box, 0);
}

int World::add_static_mesh(const core::TriangleMesh& mesh, const Eigen::Isometry3d& T_world_object) {
  if (mesh.num_faces() == 0) throw std::invalid_argument("static mesh has no faces");
  if (const std::string defect = core::find_mesh_defect(mesh); !defect.empty())
    throw std::invalid_argument("static mesh: " + defect);
  Impl& s = *impl_;
  const core::TriangleMesh merged = s.options.merge_coplanar_faces ? geometry::merge_coplanar_faces(mesh) : core::TriangleMesh{};
  const core::TriangleMesh& collision = s.options.merge_coplanar_faces ? merged : mesh;
  // 32-bit indices, 4-component vertices: Bullet then stores btVector3, i.e.
  // doubles (its 3-component storage is float).
  auto triangles = std::make_unique<btTriangleMesh>(/*use32bitIndices=*/true, /*use4componentVertices=*/true);
  for (Eigen::Index v = 0; v < collision.num_vertices(); ++v)
    triangles->findOrAddVertex(to_bullet(Eigen::Vector3d(collision.vertices.row(v).transpose())),
                               /*removeDuplicates=*/false);
  for (Eigen::Index f = 0; f < collision.num_faces(); ++f)
    for (int c = 0; c < 3; ++c) triangles->addIndex(collision.faces(f, c));
  triangles->getIndexedMeshArray()[0].m_numTriangles = static_cast<int>(collision.num_faces());
  auto shape = std::make_unique<btBvhTriangleMeshShape>(triangles.get(), /*useQuantizedAabbCompression=*/true);
  // No margin: the object-side contact points lie on the triangles themselves.
  shape->setMargin(0.0);
  int flags = 0;
  if (s.options.internal_edge_correction) {
    auto edge_info = std::make_unique<btTriangleInfoMap>();
    btGenerateInternalEdgeInfo(shape.get(), edge_info.get());
    s.mesh_edge_infos.push_back(std::move(edge_info));
    gContactAddedCallback = adjust_internal_edge_contact;
    flags = btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK;
  }
  s.mesh_triangles.push_back(std::move(triangles));
  return s.add_static_body(std::move(shape), T_world_object, flags);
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
  sync_carried_colliders(s.colliders);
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
  for (int d = 0; d < s.n; ++d)
    if (!std::isfinite(s.q[d]) || !std::isfinite(s.qdot[d]))
      throw SimulationDiverged(time_s(), s.dof_names[d], "has a non-finite position or velocity");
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
        force_N[collider->getUserIndex()] += manifold->getContactPoint(p).getAppliedImpulse() / s.options.time_step_s;
    }
  }
}

void World::contact_points(std::vector<LinkContactPoint>& points) const {
  const Impl& s = *impl_;
  points.clear();
  const btMultiBody* body = s.multibody.body.get();
  for (int m = 0; m < s.dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = s.dispatcher->getManifoldByIndexInternal(m);
    const btMultiBodyLinkCollider* link0 = btMultiBodyLinkCollider::upcast(manifold->getBody0());
    const btMultiBodyLinkCollider* link1 = btMultiBodyLinkCollider::upcast(manifold->getBody1());
    const bool link_is_a = link0 != nullptr && link0->m_multiBody == body;
    const btMultiBodyLinkCollider* link = link_is_a ? link0 : link1;
    const btCollisionObject* object = link_is_a ? manifold->getBody1() : manifold->getBody0();
    if (link == nullptr || link->m_multiBody != body || btMultiBodyLinkCollider::upcast(object) != nullptr) continue;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& point = manifold->getContactPoint(p);
      LinkContactPoint& out = points.emplace_back();
      out.link = link->getUserIndex();
      out.object = object->getUserIndex();
      // m_normalWorldOnB points from B to A.
      const Eigen::Vector3d normal_b_to_a = to_eigen(point.m_normalWorldOnB);
      out.normal_world = link_is_a ? normal_b_to_a : Eigen::Vector3d(-normal_b_to_a);
      out.p_object_world = to_eigen(link_is_a ? point.getPositionWorldOnB() : point.getPositionWorldOnA());
      out.p_link_world = to_eigen(link_is_a ? point.getPositionWorldOnA() : point.getPositionWorldOnB());
      out.distance_m = point.getDistance();
      out.impulse_N_s = point.getAppliedImpulse();
    }
  }
}

}  // namespace palpate::sim
