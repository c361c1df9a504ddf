#include "palpate/experiment/revealed_voxels.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

namespace palpate::experiment {

namespace {

/// Whether `test` holds at a point of one of the 26 voxels around p's (and
/// of p's own, `with_own`).
template <class Test>
bool any_around(const reconstruct::OccupancyRecorder& map, const Eigen::Vector3d& p, bool with_own, Test test) {
  const double resolution_m = map.resolution_m();
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      for (int k = -1; k <= 1; ++k)
        if ((with_own || i != 0 || j != 0 || k != 0) && test(Eigen::Vector3d(p + resolution_m * Eigen::Vector3d(i, j, k))))
          return true;
  return false;
}

/// Whether one of the 26 voxels around p's is occupied.
bool next_to_felt(const reconstruct::OccupancyRecorder& map, const Eigen::Vector3d& p) {
  return any_around(map, p, false,
                    [&](const Eigen::Vector3d& q) { return map.state_at(q) == reconstruct::VoxelState::occupied; });
}

/// How far along the ray (in steps of half the map's resolution, at most its
/// length) no point `stops`.
template <class Stops>
double run_until(const reconstruct::OccupancyRecorder& map, const RaySegment& ray, Stops stops) {
  const double step_m = map.resolution_m() / 2.0;
  double s_m = 0.0;
  for (; s_m < ray.length_m; s_m += step_m)
    if (stops(Eigen::Vector3d(ray.origin + s_m * ray.direction))) break;
  return std::min(s_m, ray.length_m);
}

}  // namespace

int count_revealed_voxels(const reconstruct::OccupancyRecorder& map, std::span<const RaySegment> rays,
                          const Eigen::AlignedBox3d& known_box, double beyond_felt_m) {
  const double resolution_m = map.resolution_m();
  const double step_m = resolution_m / 2.0;
  // Each ray's first voxel that is not free: where, how far along, and what.
  struct FirstMet {
    Eigen::Vector3d p;
    double s_m;
    reconstruct::VoxelState state;
  };
  std::vector<FirstMet> met;
  met.reserve(rays.size());
  double stop_m = std::numeric_limits<double>::infinity();
  for (const RaySegment& ray : rays) {
    const int steps = static_cast<int>(std::floor(ray.length_m / step_m));
    for (int k = 0; k <= steps; ++k) {
      const Eigen::Vector3d p = ray.origin + (k * step_m) * ray.direction;
      if (!known_box.contains(p)) continue;
      const reconstruct::VoxelState state = map.state_at(p);
      if (state == reconstruct::VoxelState::free) continue;
      met.push_back({p, k * step_m, state});
      if (state == reconstruct::VoxelState::occupied) stop_m = std::min(stop_m, k * step_m);
      break;
    }
  }
  std::set<std::tuple<long, long, long>> revealed;
  for (const FirstMet& first : met)
    if (first.state == reconstruct::VoxelState::unknown && first.s_m <= stop_m + beyond_felt_m &&
        !next_to_felt(map, first.p))
      revealed.emplace(std::lround(std::floor(first.p.x() / resolution_m)),
                       std::lround(std::floor(first.p.y() / resolution_m)),
                       std::lround(std::floor(first.p.z() / resolution_m)));
  return static_cast<int>(revealed.size());
}

double clear_run_m(const reconstruct::OccupancyRecorder& map, const RaySegment& ray, const Eigen::AlignedBox3d& known_box) {
  const auto not_free = [&](const Eigen::Vector3d& q) {
    return known_box.contains(q) && map.state_at(q) != reconstruct::VoxelState::free;
  };
  return run_until(map, ray, [&](const Eigen::Vector3d& p) { return any_around(map, p, true, not_free); });
}

double felt_free_run_m(const reconstruct::OccupancyRecorder& map, const RaySegment& ray,
                       const Eigen::AlignedBox3d& known_box) {
  return run_until(map, ray, [&](const Eigen::Vector3d& p) {
    return known_box.contains(p) && map.state_at(p) == reconstruct::VoxelState::occupied;
  });
}

std::pair<double, double> clip_line_to_box(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                           const Eigen::AlignedBox3d& box) {
  double s_in = -std::numeric_limits<double>::infinity();
  double s_out = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    if (direction[axis] == 0.0) {
      if (origin[axis] < box.min()[axis] || origin[axis] > box.max()[axis]) return {1.0, 0.0};
      continue;
    }
    double a = (box.min()[axis] - origin[axis]) / direction[axis];
    double b = (box.max()[axis] - origin[axis]) / direction[axis];
    if (a > b) std::swap(a, b);
    s_in = std::max(s_in, a);
    s_out = std::min(s_out, b);
  }
  return {s_in, s_out};
}

}  // namespace palpate::experiment
