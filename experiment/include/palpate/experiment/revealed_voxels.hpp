#pragma once
// How much unfelt surface a touch is expected to meet, from the occupancy the
// hand has built so far: the touch is a bundle of rays (where its links come
// down); each ray crosses voxels the hand has swept (free) until it meets one
// it has felt (occupied: nothing new there) or one nobody knows (unknown: the
// surface may be there, unfelt). The score is the number of distinct unknown
// voxels the rays meet first, less those next to a felt voxel (the surface
// there is most likely within a voxel of what was felt, so touching it again
// adds little), and less those the touch cannot reach: a touch stops at its
// first contact, so where one of its rays meets a felt voxel the others get
// only a little further (a hand on a cup's rim does not feel its inside). A
// ray that leaves its segment through free voxels only meets nothing.

#include <Eigen/Core>
#include <span>

#include "palpate/reconstruct/occupancy.hpp"

namespace palpate::experiment {

/// A segment of a ray, world frame: origin + s · direction for s in [0, length_m].
struct RaySegment {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  /// Unit.
  Eigen::Vector3d direction = -Eigen::Vector3d::UnitZ();
  double length_m = 0.0;
};

/// The distinct unknown voxels of `map`, none of whose 26 neighbours is
/// occupied, that the rays meet first no further along them than
/// `beyond_felt_m` past the nearest occupied voxel any ray meets first (all,
/// when none does). Each ray is walked in steps of half the map's resolution
/// from its origin (give the rays of one touch origins on one plane across
/// them, so that their distances compare), passing points outside
/// `known_box` (the region: nothing of the object lies outside it) as free.
[[nodiscard]] int count_revealed_voxels(const reconstruct::OccupancyRecorder& map, std::span<const RaySegment> rays,
                                        const Eigen::AlignedBox3d& known_box, double beyond_felt_m);

/// How far along the ray (in steps of half the map's resolution, at most
/// ray.length_m) every point is clear: its voxel and the 26 around it known
/// free or outside `known_box` (nothing of the object lies outside the
/// region), m. A voxel the hand swept may still hold part of the object
/// (a rim in its corner), and a link is as wide as a voxel: a link moving
/// along the ray meets nothing there.
[[nodiscard]] double clear_run_m(const reconstruct::OccupancyRecorder& map, const RaySegment& ray,
                                const Eigen::AlignedBox3d& known_box);

/// How far along the ray (in steps of half the map's resolution, at most
/// ray.length_m) no point inside `known_box` is occupied: where the ray
/// first meets surface already felt, m.
[[nodiscard]] double felt_free_run_m(const reconstruct::OccupancyRecorder& map, const RaySegment& ray,
                                     const Eigen::AlignedBox3d& known_box);

/// The part of the line origin + s · direction (unit direction) inside `box`
/// as [s_in, s_out]; s_in > s_out when the line misses it.
[[nodiscard]] std::pair<double, double> clip_line_to_box(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                                         const Eigen::AlignedBox3d& box);

}  // namespace palpate::experiment
