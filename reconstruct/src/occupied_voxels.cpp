#include "palpate/reconstruct/occupied_voxels.hpp"

#include <memory>

#include "octree_volumes.hpp"

namespace palpate::reconstruct {

std::vector<OccupiedVoxel> read_occupied_voxels(const std::filesystem::path& map_path) {
  const std::unique_ptr<octomap::OcTree> tree = read_occupancy_file(map_path);
  std::vector<OccupiedVoxel> voxels;
  for (auto leaf = tree->begin_leafs(), end = tree->end_leafs(); leaf != end; ++leaf)
    if (tree->isNodeOccupied(*leaf)) voxels.push_back({Eigen::Vector3d(leaf.getX(), leaf.getY(), leaf.getZ()), leaf.getSize()});
  return voxels;
}

}  // namespace palpate::reconstruct
