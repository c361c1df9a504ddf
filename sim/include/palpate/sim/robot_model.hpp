#pragma once
// A robot as loaded from URDF (Pinocchio's Model): links, joints, limits,
// inertias, collision shapes and which links carry tactile skin. Immutable
// once built: algorithms take `const RobotModel&`, and mutable state
// (q, q̇, scratch) lives in the objects that simulate or query it.
//
// Invariants (established by load_urdf and compose_robot):
// - links[0] is the root (fixed base); every other link i has exactly one
//   parent joint, joints[i − 1], and its parent link comes before it;
// - degrees of freedom are numbered in link order; joints[j].dof indexes q.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "palpate/core/triangle_mesh.hpp"
#include "palpate/geometry/primitive_shape.hpp"

namespace palpate::sim {

/// A mesh read with core::read_mesh; vertices already scaled, in the shape
/// frame. A moving link collides with its convex hull.
struct MeshGeometry {
  core::TriangleMesh mesh;
  std::filesystem::path file;
};
/// A URDF <geometry>: one of the primitives, or a mesh.
using Geometry = std::variant<geometry::Box, geometry::Cylinder, geometry::Sphere, MeshGeometry>;

struct CollisionShape {
  /// The shape's frame in its link's frame.
  Eigen::Isometry3d T_link_shape = Eigen::Isometry3d::Identity();
  Geometry geometry;
};

/// Mass properties of a link; mass_kg == 0 marks a massless frame (allowed
/// for the root and for links attached by fixed joints only).
struct LinkInertia {
  double mass_kg = 0.0;
  /// Centre of mass in the link frame, metres.
  Eigen::Vector3d com_link_m = Eigen::Vector3d::Zero();
  /// Rotational inertia about the centre of mass, axes of the link frame,
  /// kg·m²; symmetric positive definite when mass_kg > 0.
  Eigen::Matrix3d inertia_link_kg_m2 = Eigen::Matrix3d::Zero();
};

struct LinkInfo {
  std::string name;
  /// Index of the parent link, −1 for the root.
  int parent = -1;
  LinkInertia inertia;
  std::vector<CollisionShape> collisions;
  /// Whether the link's contacts are sensed by the tactile skin.
  bool tactile = false;
};

enum class JointType { revolute, fixed };

struct JointInfo {
  std::string name;
  JointType type = JointType::fixed;
  int parent_link = -1;
  int child_link = -1;
  /// The child link's frame in the parent link's frame at q = 0 (URDF origin).
  Eigen::Isometry3d T_parent_child_zero = Eigen::Isometry3d::Identity();
  /// Unit rotation axis in the child frame (revolute only); the child frame
  /// is T_parent_child_zero · Rotation(axis, q).
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  /// Index into q, −1 for a fixed joint.
  int dof = -1;
  /// Revolute only: position limits (rad, lower < upper), actuator torque
  /// limit (N·m, > 0), velocity limit (rad/s), viscous damping (N·m·s/rad,
  /// ≥ 0) and Coulomb friction (N·m, ≥ 0).
  double lower_rad = 0.0;
  double upper_rad = 0.0;
  double effort_N_m = 0.0;
  double velocity_rad_s = 0.0;
  double damping_N_m_s = 0.0;
  double friction_N_m = 0.0;
};

struct RobotModel {
  std::string name;
  /// Where the model came from (URDF files joined by '+'), for messages.
  std::string source;
  std::vector<LinkInfo> links;
  /// joints[i] is the parent joint of links[i + 1].
  std::vector<JointInfo> joints;
  /// dof_joints[d] is the index in `joints` of the joint moving q[d].
  std::vector<int> dof_joints;

  /// n, the number of joint coordinates.
  [[nodiscard]] int num_dofs() const { return static_cast<int>(dof_joints.size()); }
  [[nodiscard]] int num_links() const { return static_cast<int>(links.size()); }
  [[nodiscard]] std::optional<int> find_link(std::string_view link_name) const;
  /// The joint moving q[dof].
  [[nodiscard]] const JointInfo& dof_joint(int dof) const { return joints[dof_joints[dof]]; }
};

/// Whether `link` is `root` or hangs from it (model link indices).
[[nodiscard]] bool in_subtree(const RobotModel& robot, int link, int root);

/// The primitive collision shapes of `link`, in the order the URDF gives
/// them; mesh shapes are left out (neither the controller nor the occupancy
/// recorder models them).
[[nodiscard]] std::vector<geometry::LinkPrimitive> link_primitives(const RobotModel& robot, int link);

}  // namespace palpate::sim
