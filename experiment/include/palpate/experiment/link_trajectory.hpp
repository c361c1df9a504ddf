#pragma once
// The robot's motion as a run records it, for replaying the hand: every
// link's pose and the object's at 50 Hz (trajectory.csv) and the links'
// collision primitives (links.json). One type, one writer, one reader;
// docs/ARCHITECTURE.md gives both files' contracts.

#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "palpate/geometry/primitive_shape.hpp"

namespace palpate::experiment {

/// How often a run records the poses, Hz (every 20 ms of simulated time).
inline constexpr double kTrajectoryRate_Hz = 50.0;
/// The name of the object's rows in trajectory.csv.
inline constexpr const char* kTrajectoryObjectName = "object";

/// One link of the robot as links.json describes it.
struct TrajectoryLink {
  std::string name;
  /// Model link index of the parent link, −1 for the root.
  int parent = -1;
  /// Whether the tactile skin senses its contacts.
  bool tactile = false;
  /// Its collision primitives in the link frame (LinkPrimitive::link is this
  /// link's model index); a link without primitives has none.
  std::vector<geometry::LinkPrimitive> shapes;
};

struct LinkTrajectory {
  /// The robot's links in model order (index = model link index).
  std::vector<TrajectoryLink> links;
  /// Simulated times of the frames, s, increasing.
  std::vector<double> t_s;
  /// Frame-major poses: T_world_link of links[b] at t_s[f] is
  /// T_world_body[f · bodies() + b], and b = links.size() is the object.
  std::vector<Eigen::Isometry3d> T_world_body;

  /// Links and the object.
  [[nodiscard]] std::size_t bodies() const { return links.size() + 1; }
  [[nodiscard]] std::size_t frames() const { return t_s.size(); }
  [[nodiscard]] const Eigen::Isometry3d& pose(std::size_t frame, std::size_t body) const {
    return T_world_body[frame * bodies() + body];
  }
};

/// Writes links.json and trajectory.csv (atomically, each): see
/// docs/ARCHITECTURE.md. Positions with 1 µm, quaternions with 1e-7
/// resolution, times with 1 µs, so equal runs give byte-identical files.
void write_link_trajectory(const LinkTrajectory& trajectory, const std::filesystem::path& links_json,
                           const std::filesystem::path& trajectory_csv);

/// Whether `run_dir` holds a recorded trajectory (runs from before it do not).
[[nodiscard]] bool has_link_trajectory(const std::filesystem::path& run_dir);

/// Reads RUN_DIR/links.json and RUN_DIR/trajectory.csv. Throws core::InputError
/// naming the file (and line) when one is missing or malformed: not JSON, a
/// missing or mistyped key, an unknown shape type, a non-positive size; a row
/// that is not `t,body,7 numbers`, a body out of the links' order, a frame
/// missing a body, times not increasing, a quaternion far from unit length.
[[nodiscard]] LinkTrajectory read_link_trajectory(const std::filesystem::path& run_dir);

}  // namespace palpate::experiment
