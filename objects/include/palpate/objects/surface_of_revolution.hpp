#pragma once
// Solids of revolution (cups, the vacuum robot's body): a profile in the
// (r, z) half-plane swept around the z axis into a closed triangle mesh.

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "palpate/core/triangle_mesh.hpp"

namespace palpate::objects {

/// A closed profile: the polyline runs from a point on the axis, away from it
/// and back to another point on the axis; the segment along the axis closes it.
struct RevolutionProfile {
  /// (r, z), metres. The first and last points have r = 0, all others r > 0.
  /// Walking the points, the solid lies on the left (counter-clockwise in the
  /// (r, z) plane), which gives outward normals after the sweep.
  std::vector<Eigen::Vector2d> points_rz;
  /// One tag per segment (points_rz.size() − 1), passed to the faces it sweeps.
  std::vector<int> segment_tags;

  /// Throws std::invalid_argument naming the first bad point or segment
  /// (ends off the axis, an inner point on or across it, a zero-length
  /// segment, a tag count that does not match).
  void validate() const;
};

/// Starts a profile at `start_rz` (on the axis).
[[nodiscard]] RevolutionProfile start_profile(const Eigen::Vector2d& start_rz);

/// Appends the straight segment from the last point to `end_rz`, split into
/// equal pieces no longer than `max_step_m`, all tagged `tag`.
void append_line(RevolutionProfile& profile, const Eigen::Vector2d& end_rz, double max_step_m, int tag);

/// Appends the curve `point_at(t)`, t from 0 to 1, with point_at(0) equal to the
/// last point, sampled at equal steps of t so that no chord exceeds `max_step_m`
/// (estimated from 1024 samples); all pieces tagged `tag`.
void append_curve(RevolutionProfile& profile, const std::function<Eigen::Vector2d(double t)>& point_at,
                  double max_step_m, int tag);

/// Appends the circular arc around `center_rz` from the last point, turning
/// counter-clockwise in (r, z) by `sweep_rad` (negative: clockwise).
void append_arc(RevolutionProfile& profile, const Eigen::Vector2d& center_rz, double sweep_rad, double max_step_m,
                int tag);

struct RevolvedMesh {
  /// Closed, outward-oriented mesh; vertex (r cos θ, r sin θ, z) for θ = 2πk/segments,
  /// one vertex for each point on the axis.
  core::TriangleMesh mesh;
  /// F tags: the segment tag of the profile segment each face comes from.
  Eigen::VectorXi face_tags;
};

/// Sweeps `profile` (validated) around the z axis in `segments` ≥ 3 equal steps.
/// Faces: 2·segments per segment between off-axis points, `segments` per
/// segment ending on the axis.
[[nodiscard]] RevolvedMesh revolve_profile(const RevolutionProfile& profile, int segments);

}  // namespace palpate::objects
