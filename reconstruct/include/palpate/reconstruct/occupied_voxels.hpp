#pragma once
// The occupied voxels of an occupancy map (occupancy.bt), for drawing them:
// OctoMap stays inside reconstruct/'s .cpp files.

#include <Eigen/Core>
#include <filesystem>
#include <vector>

namespace palpate::reconstruct {

struct OccupiedVoxel {
  /// Centre of the cube, world frame, m.
  Eigen::Vector3d center_m = Eigen::Vector3d::Zero();
  /// Its edge, m: the map's resolution, or a multiple of it for a pruned node.
  double size_m = 0.0;
};

/// The occupied leaves of the map (.bt, or a run directory holding
/// occupancy.bt), in OctoMap's leaf order. Throws core::InputError naming the
/// file when it is missing or not an OctoMap binary file.
[[nodiscard]] std::vector<OccupiedVoxel> read_occupied_voxels(const std::filesystem::path& map_path);

}  // namespace palpate::reconstruct
