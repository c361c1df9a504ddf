// The occupancy recorder: contacts → occupied voxels, link volumes → free voxels.

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "octree_volumes.hpp"
#include "palpate/core/option_check.hpp"
#include "palpate/core/atomic_file.hpp"
#include "palpate/core/input_error.hpp"
#include "palpate/reconstruct/occupancy.hpp"

namespace palpate::reconstruct {
namespace {

/// The steps k ∈ [0, last] for which p + k·step lies in the box
/// |x| ≤ half + slack, as [first, last]; first > last when there are none.
std::pair<int, int> steps_inside(const Eigen::Vector3d& p, const Eigen::Vector3d& step, const Eigen::Vector3d& half,
                                 int last, double slack) {
  double k_low = 0.0;
  double k_high = last;
  for (int axis = 0; axis < 3; ++axis) {
    const double bound = half[axis] + slack;
    if (step[axis] == 0.0) {
      if (std::abs(p[axis]) > bound) return {1, 0};
      continue;
    }
    double a = (-bound - p[axis]) / step[axis];
    double b = (bound - p[axis]) / step[axis];
    if (a > b) std::swap(a, b);
    k_low = std::max(k_low, a);
    k_high = std::min(k_high, b);
  }
  if (k_low > k_high) return {1, 0};
  return {static_cast<int>(std::ceil(k_low)), static_cast<int>(std::floor(k_high))};
}

void check_volume(const geometry::LinkPrimitive& volume) {
  if (volume.link < 0) throw std::invalid_argument("LinkPrimitive: negative link index");
  const Eigen::Vector3d half = geometry::half_extents(volume.shape);
  if (!(half.minCoeff() > 0.0) || !half.allFinite()) {
    throw std::invalid_argument("LinkPrimitive of link " + std::to_string(volume.link) + ": size must be > 0");
  }
}

struct TrackedVolume {
  geometry::LinkPrimitive volume;
  /// Largest distance of a point of the shape from its origin, m.
  double reach_m = 0.0;
  bool marked = false;
  Eigen::Isometry3d T_world_shape_marked = Eigen::Isometry3d::Identity();
};

}  // namespace

struct OccupancyRecorder::Map {
  OccupancyOptions options;
  std::filesystem::path out_path;
  std::vector<TrackedVolume> volumes;
  octomap::OcTree tree;
  float occupied_log_odds;
  float free_log_odds;
  long long markings = 0;

  Map(const OccupancyOptions& options_in, std::filesystem::path out)
      : options(options_in),
        out_path(std::move(out)),
        tree(options_in.resolution_m),
        occupied_log_odds(tree.getClampingThresMaxLog()),
        free_log_odds(tree.getClampingThresMinLog()) {}

  /// Marks the voxels whose centres lie inside the shape at T_world_shape,
  /// skipping those that were inside at `T_world_shape_before` (the previous
  /// marking, if any): they were marked then, and contacts since only made
  /// some of them occupied, which marking must not undo anyway.
  void mark_free(const geometry::LinkPrimitive& volume, const Eigen::Isometry3d& T_world_shape,
                 const std::optional<Eigen::Isometry3d>& T_world_shape_before) {
    ++markings;
    const Eigen::Vector3d half_world = T_world_shape.linear().cwiseAbs() * geometry::half_extents(volume.shape);
    const Eigen::Vector3d centre = T_world_shape.translation();
    octomap::OcTreeKey low;
    octomap::OcTreeKey high;
    const Eigen::Vector3d lo = centre - half_world;
    const Eigen::Vector3d hi = centre + half_world;
    if (!tree.coordToKeyChecked(octomap::point3d(lo.x(), lo.y(), lo.z()), low) ||
        !tree.coordToKeyChecked(octomap::point3d(hi.x(), hi.y(), hi.z()), high)) {
      return;  // outside the map's ±(2^15 · resolution) range: nothing the hand can reach
    }
    // Voxel centres are visited in key order, so their shape-frame
    // coordinates advance by fixed steps: p_shape = p_first + i·step_x + j·step_y + k·step_z.
    const Eigen::Vector3d p_first_world(tree.keyToCoord(low[0]), tree.keyToCoord(low[1]), tree.keyToCoord(low[2]));
    const double resolution = tree.getResolution();
    const Eigen::Isometry3d T_shape_world = T_world_shape.inverse();
    const Eigen::Matrix3d steps = T_shape_world.linear() * resolution;
    const Eigen::Vector3d p_first = T_shape_world * p_first_world;
    const Eigen::Isometry3d T_before_world =
        T_world_shape_before ? T_world_shape_before->inverse() : Eigen::Isometry3d::Identity();
    const Eigen::Matrix3d steps_before = T_before_world.linear() * resolution;
    const Eigen::Vector3d p_first_before = T_before_world * p_first_world;
    const Eigen::Vector3d half = geometry::half_extents(volume.shape);
    octomap::OcTreeKey key;
    for (key[0] = low[0]; key[0] <= high[0]; ++key[0]) {
      const int i = key[0] - low[0];
      for (key[1] = low[1]; key[1] <= high[1]; ++key[1]) {
        const int j = key[1] - low[1];
        const Eigen::Vector3d p_row = p_first + i * steps.col(0) + j * steps.col(1);
        const Eigen::Vector3d p_row_before = p_first_before + i * steps_before.col(0) + j * steps_before.col(1);
        // Candidates: the column's span in the shape's bounding box, widened
        // (each is tested exactly); a box's span at the previous marking,
        // narrowed, holds only voxels marked then, and is skipped.
        constexpr double kSlack = 1e-9;
        const auto [k_first, k_last] = steps_inside(p_row, steps.col(2), half, high[2] - low[2], kSlack);
        const auto [skip_first, skip_last] =
            T_world_shape_before && std::holds_alternative<geometry::Box>(volume.shape)
                ? steps_inside(p_row_before, steps_before.col(2), half, high[2] - low[2], -kSlack)
                : std::pair{1, 0};
        for (int k = k_first; k <= k_last; ++k) {
          if (k >= skip_first && k <= skip_last) {
            k = skip_last;
            continue;
          }
          key[2] = static_cast<octomap::key_type>(low[2] + k);
          if (!geometry::contains(volume.shape, p_row + k * steps.col(2))) continue;
          if (T_world_shape_before && geometry::contains(volume.shape, p_row_before + k * steps_before.col(2))) continue;
          const octomap::OcTreeNode* node = tree.search(key);
          if (node != nullptr && (tree.isNodeOccupied(node) || node->getLogOdds() <= free_log_odds)) continue;
          tree.setNodeValue(key, free_log_odds, /*lazy_eval=*/true);
        }
      }
    }
  }
};

void OccupancyOptions::validate() const {
  core::require_in_range(resolution_m, 0.0005, 0.1, "OccupancyOptions::resolution_m");
  core::require(remark_voxels > 0.0 && remark_voxels <= 1.0, "OccupancyOptions::remark_voxels",
                "must be in (0, 1], got " + core::format_number(remark_voxels));
}

OccupancyRecorder::OccupancyRecorder(std::vector<geometry::LinkPrimitive> volumes, std::filesystem::path out_path,
                                     OccupancyOptions options) {
  options.validate();
  map_ = std::make_unique<Map>(options, std::move(out_path));
  for (geometry::LinkPrimitive& volume : volumes) {
    check_volume(volume);
    TrackedVolume tracked;
    tracked.reach_m = geometry::half_extents(volume.shape).norm();
    tracked.volume = std::move(volume);
    map_->volumes.push_back(std::move(tracked));
  }
}

OccupancyRecorder::~OccupancyRecorder() = default;

void OccupancyRecorder::record(const core::StepRecord& step) {
  Map& map = *map_;
  const auto mark_occupied = [&](const Eigen::Vector3d& p) {
    map.tree.setNodeValue(octomap::point3d(p.x(), p.y(), p.z()), map.occupied_log_odds, /*lazy_eval=*/true);
  };
  for (const core::Contact& contact : step.contacts) mark_occupied(contact.position);
  for (const core::TactileSample& sample : step.taxel_samples) mark_occupied(sample.position);
  const double remark_m = map.options.remark_voxels * map.options.resolution_m;
  for (TrackedVolume& tracked : map.volumes) {
    const auto link = static_cast<std::size_t>(tracked.volume.link);
    if (link >= step.T_world_link.size()) {
      throw std::out_of_range("OccupancyRecorder: link " + std::to_string(link) + " not in the step's " +
                              std::to_string(step.T_world_link.size()) + " links");
    }
    const Eigen::Isometry3d T_world_shape = step.T_world_link[link] * tracked.volume.T_link_shape;
    if (tracked.marked) {
      // Any point of the shape moved at most |Δp| + θ · reach.
      const double moved_m =
          (T_world_shape.translation() - tracked.T_world_shape_marked.translation()).norm() +
          Eigen::AngleAxisd(tracked.T_world_shape_marked.linear().transpose() * T_world_shape.linear()).angle() *
              tracked.reach_m;
      if (moved_m < remark_m) continue;
    }
    map.mark_free(tracked.volume, T_world_shape,
                  tracked.marked ? std::optional(tracked.T_world_shape_marked) : std::nullopt);
    tracked.marked = true;
    tracked.T_world_shape_marked = T_world_shape;
  }
}

void OccupancyRecorder::finish() {
  Map& map = *map_;
  if (map.out_path.empty()) return;
  map.tree.updateInnerOccupancy();
  map.tree.toMaxLikelihood();
  map.tree.prune();
  // OctoMap's writeBinary prints " done." on stderr (fprintf, so it cannot be
  // muted); this is its header, field for field, followed by its data writer.
  core::write_file_atomically(map.out_path, [&](std::ostream& out) {
    out << "# Octomap OcTree binary file\n# written by palpate\nid " << map.tree.getTreeType()
        << "\nsize " << map.tree.size() << "\nres " << std::setprecision(17) << map.tree.getResolution()
        << "\ndata\n";
    map.tree.writeBinaryData(out);
    if (!out) throw std::runtime_error("could not write " + map.out_path.string());
  });
}

OccupancyVolumes OccupancyRecorder::measure(const Eigen::AlignedBox3d& box) const { return measure_tree(map_->tree, box); }

VoxelState OccupancyRecorder::state_at(const Eigen::Vector3d& p_world) const {
  const octomap::OcTree& tree = map_->tree;
  octomap::OcTreeKey key;
  if (!tree.coordToKeyChecked(octomap::point3d(p_world.x(), p_world.y(), p_world.z()), key)) return VoxelState::unknown;
  const octomap::OcTreeNode* node = tree.search(key);
  if (node == nullptr) return VoxelState::unknown;
  return tree.isNodeOccupied(node) ? VoxelState::occupied : VoxelState::free;
}

double OccupancyRecorder::resolution_m() const { return map_->tree.getResolution(); }

long long OccupancyRecorder::markings() const { return map_->markings; }

}  // namespace palpate::reconstruct
