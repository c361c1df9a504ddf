#pragma once
// The Bullet world in which a robot moves: btMultiBodyDynamicsWorld, PGS
// multibody solver, fixed time step, static objects (boxes and triangle
// meshes). One step is
//   actuate (clamp τ to the effort limits, add joint damping and friction)
//   → integrate (one Bullet step) → read back q, q̇.
// The tactile skin (tactile_skin.hpp) reads contact_points(); the episode
// loop (episode.hpp) is built on top of it.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "palpate/core/triangle_mesh.hpp"
#include "palpate/sim/robot_model.hpp"

namespace palpate::sim {

struct WorldOptions {
  /// Integration step, s; in [0.0005, 0.01]. Each step() is exactly one Bullet
  /// step; below the bound a run's step count (and memory) grows without use.
  double time_step_s = 1e-3;
  /// Gravity in the world frame, m/s².
  Eigen::Vector3d gravity_m_s2{0.0, 0.0, -9.81};
  /// PGS iterations of the multibody constraint solver; > 0.
  int solver_iterations = 10;
  /// Contact error reduction (Bullet's erp2), in (0, 1]: the fraction of a
  /// penetration removed per step.
  double contact_erp = 0.2;
  /// Coulomb friction coefficient of robot links and static colliders (their
  /// product applies to a contact); ≥ 0.
  double friction_coefficient = 1.0;
  /// The compliance of the robot's surface (its tactile skin): a link's
  /// contact with an object acts as a spring of this stiffness, N/m, and a
  /// damper of this damping, N·s/m, in parallel, shared among the contact's
  /// points (Bullet keeps up to four) by their penetrations (Bullet turns
  /// each share into the point's error reduction and constraint mixing);
  /// both ≥ 0, and stiffness 0 makes the contacts rigid. A rigid link that
  /// strikes the object is stopped within one step, and that step's impulse
  /// reads as a force spike; the skin spreads it over a few steps, and a link sliding
  /// onto a slope presses into it at k times its speed. The defaults are a
  /// soft silicone skin, damped about critically for a fingertip's 30 g
  /// (docs/NOTES.md, "The world").
  double skin_stiffness_N_m = 1e4;
  double skin_damping_N_s_m = 40.0;
  /// Collision margin of boxes, cylinders and meshes, m; > 0. Bullet's 0.04 m
  /// default is wider than a phalanx. Boxes and cylinders keep their outer
  /// size; a mesh's convex hull grows by the margin.
  double collision_margin_m = 1e-3;
  /// Contact points farther apart than this are not processed, m; > 0
  /// (Bullet's default of infinity costs steps, 0 chatters).
  double contact_processing_threshold_m = 1e-4;
  /// A cached contact point of a box or cylinder is dropped once its two
  /// sides separate or slide apart by more than this, m; > 0; it is also how
  /// far apart new points are found. Bullet's default (2 % of a shape's
  /// extent) keeps stale points while a link slides over a curved mesh, until
  /// they are dropped all at once and the link hits back.
  double contact_breaking_threshold_m = 5e-5;
  /// The same for spheres (the fingertips), m; > 0. A sphere's one point is
  /// found anew each step, so staleness matters less than finding the surface
  /// ahead: too small a threshold loses the contact for a step as a tip slides.
  double sphere_contact_breaking_threshold_m = 2e-4;
  /// Bullet's internal-edge utility on static meshes: contact normals at the
  /// edges shared by two triangles are corrected toward the mesh's surface
  /// normal, so that sliding across triangulated surfaces gives no force
  /// spikes. Off only to measure what it does.
  bool internal_edge_correction = true;
  /// Static meshes collide as merge_coplanar_faces(mesh) (coplanar_merge.hpp):
  /// the same surface in fewer triangles where it is flat, since the
  /// narrowphase cost of a link grows with the triangles under it. Off to
  /// collide with the triangles as given.
  bool merge_coplanar_faces = true;

  /// Throws core::OptionError naming the bad field.
  void validate() const;
};

/// One point of a contact manifold between a robot link and a static object,
/// from the step just taken. Written by World::contact_points.
struct LinkContactPoint {
  /// Model link index (RobotModel::links).
  int link = -1;
  /// Static object index: the value add_static_box / add_static_mesh returned.
  int object = -1;
  /// The point on the object's surface, world frame, m.
  Eigen::Vector3d p_object_world = Eigen::Vector3d::Zero();
  /// The point on the link's collision shape, world frame, m.
  Eigen::Vector3d p_link_world = Eigen::Vector3d::Zero();
  /// Unit contact normal pointing out of the object (toward the link), world frame.
  Eigen::Vector3d normal_world = Eigen::Vector3d::UnitZ();
  /// Signed separation along normal_world, m; ≤ 0 when touching or penetrating.
  /// Bullet also keeps speculative points ahead of contact (> 0, no impulse).
  double distance_m = 0.0;
  /// Normal impulse of the step just taken, N·s, ≥ 0 (force = impulse / time step).
  double impulse_N_s = 0.0;
};

/// The state stopped being finite or ran away. Names the time and the joint;
/// the run that throws it stops, and what was recorded up to then stays valid.
class SimulationDiverged : public std::runtime_error {
 public:
  SimulationDiverged(double t_s, std::string joint, const std::string& what)
      : std::runtime_error("simulation diverged at t = " + std::to_string(t_s) + " s: joint " + joint + " " + what),
        t_s_(t_s),
        joint_(std::move(joint)) {}
  /// Simulated time of the step that diverged, s.
  [[nodiscard]] double t_s() const { return t_s_; }
  [[nodiscard]] const std::string& joint() const { return joint_; }

 private:
  double t_s_;
  std::string joint_;
};

class World {
 public:
  /// The robot's root link is fixed at T_world_base; it starts at q = 0
  /// clamped into the joint limits, q̇ = 0. Links of the robot do not collide
  /// with each other. Joint limits are Bullet joint-limit constraints.
  World(const RobotModel& robot, const Eigen::Isometry3d& T_world_base, const WorldOptions& options);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Adds a static box (full edge lengths size_m, metres) at T_world_box.
  /// Returns its object index (static objects are numbered 0, 1, … in the
  /// order they are added).
  int add_static_box(const Eigen::Isometry3d& T_world_box, const Eigen::Vector3d& size_m);

  /// Adds a static triangle mesh (btBvhTriangleMeshShape: concave allowed,
  /// the mesh frame placed at T_world_object). The mesh has no collision
  /// margin, so contact points on its side lie on its triangles. Throws
  /// std::invalid_argument when it has no faces or find_mesh_defect rejects
  /// it (read_mesh has already checked a file's mesh). Returns its object index.
  int add_static_mesh(const core::TriangleMesh& mesh, const Eigen::Isometry3d& T_world_object);

  /// Teleports the robot to q (rad), q̇ (rad/s), size n each.
  void set_state(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qdot);

  /// Advances one time step with joint torques tau (size n, N·m), which are
  /// clamped to ±effort. Joint damping is applied implicitly (backward Euler:
  /// explicit damping of the light Allegro phalanges is at the stability
  /// limit at 1 kHz); Coulomb joint friction is a velocity motor bounded by
  /// the friction torque. Velocity limits are model data, not enforced here.
  /// Throws SimulationDiverged naming the first joint whose q or q̇ stops
  /// being finite. Allocates nothing.
  void step(const Eigen::Ref<const Eigen::VectorXd>& tau_N_m);

  [[nodiscard]] int n() const;
  [[nodiscard]] const Eigen::VectorXd& q() const;
  [[nodiscard]] const Eigen::VectorXd& qdot() const;
  /// Simulated time, s: the number of steps taken times time_step_s.
  [[nodiscard]] double time_s() const;
  /// The torques applied in the last step after clamping (without damping
  /// and friction), N·m, size n.
  [[nodiscard]] const Eigen::VectorXd& applied_torques() const;

  /// Per link (size num_links), the sum of the normal forces of its contact
  /// points in the step just taken, N (impulse / time step).
  void contact_normal_forces(Eigen::Ref<Eigen::VectorXd> force_N) const;

  /// Every manifold point between a robot link and a static object, from the
  /// step just taken, speculative ones included, in Bullet's manifold order
  /// (deterministic). `points` is overwritten; its capacity is reused.
  void contact_points(std::vector<LinkContactPoint>& points) const;

  [[nodiscard]] const WorldOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace palpate::sim
