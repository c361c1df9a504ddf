// Occupied / free / unknown volumes of an OctoMap inside a box.

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "octree_volumes.hpp"
#include "palpate/core/input_error.hpp"

namespace palpate::reconstruct {

OccupancyVolumes measure_tree(const octomap::OcTree& tree, const Eigen::AlignedBox3d& box) {
  OccupancyVolumes volumes;
  volumes.box = box;
  volumes.resolution_m = tree.getResolution();
  for (auto leaf = tree.begin_leafs(), end = tree.end_leafs(); leaf != end; ++leaf) {
    const Eigen::Vector3d centre(leaf.getX(), leaf.getY(), leaf.getZ());
    const Eigen::Vector3d half = Eigen::Vector3d::Constant(leaf.getSize() / 2.0);
    const Eigen::AlignedBox3d cube(centre - half, centre + half);
    const bool occupied = tree.isNodeOccupied(*leaf);
    if (occupied) volumes.occupied_bounds.extend(cube);
    const Eigen::AlignedBox3d inside = cube.intersection(box);
    if (inside.isEmpty()) continue;
    (occupied ? volumes.occupied_m3 : volumes.free_m3) += inside.volume();
  }
  volumes.unknown_m3 = box.isEmpty() ? 0.0 : box.volume() - volumes.occupied_m3 - volumes.free_m3;
  return volumes;
}

std::unique_ptr<octomap::OcTree> read_occupancy_file(const std::filesystem::path& map_path) {
  const std::filesystem::path file =
      std::filesystem::is_directory(map_path) ? map_path / "occupancy.bt" : map_path;
  std::ifstream in(file, std::ios::binary);
  if (!in) throw core::InputError(file, "no such file");
  // Checked here because OctoMap reports a bad header on stderr rather than to its caller.
  std::string first_line;
  std::getline(in, first_line);
  if (first_line.rfind("# Octomap OcTree binary file", 0) != 0) {
    throw core::InputError(file, "not an OctoMap binary file (.bt)");
  }
  in.seekg(0);
  auto tree = std::make_unique<octomap::OcTree>(0.1);
  bool read = false;
  {
    const MutedStdErr muted;
    read = tree->readBinary(in);
  }
  if (!read) throw core::InputError(file, "cannot read the OctoMap binary file (truncated or corrupt)");
  return tree;
}

OccupancyVolumes measure_occupancy(const std::filesystem::path& map_path,
                                   const std::optional<Eigen::AlignedBox3d>& box) {
  const std::unique_ptr<octomap::OcTree> read = read_occupancy_file(map_path);
  const octomap::OcTree& tree = *read;
  const std::filesystem::path file =
      std::filesystem::is_directory(map_path) ? map_path / "occupancy.bt" : map_path;
  Eigen::AlignedBox3d measured_box;
  if (box) {
    measured_box = *box;
  } else {
    measured_box = measure_tree(tree, Eigen::AlignedBox3d()).occupied_bounds;
    if (measured_box.isEmpty()) {
      throw core::InputError(file, "no occupied voxel (no contact), so no box to measure: give the object (--gt)");
    }
  }
  return measure_tree(tree, measured_box);
}

}  // namespace palpate::reconstruct
