#pragma once
// Occupancy from touch (OctoMap inside the .cpp files): voxels at contact
// points are occupied; voxels whose centre lay inside one of the hand's links
// during the run are free (negative information: the object cannot be where
// the hand has been); the rest is unknown. A voxel ever touched stays occupied.

#include <Eigen/Geometry>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "palpate/core/step_recorder.hpp"
#include "palpate/geometry/primitive_shape.hpp"

namespace palpate::reconstruct {

struct OccupancyOptions {
  /// Edge of the finest voxels, m; in [0.0005, 0.1]. The hand's volume is
  /// marked free voxel by voxel: below the bound that is tens of millions of
  /// voxels a step, and memory to match.
  double resolution_m = 0.002;
  /// A link's volume is marked free again once any point of it may have moved
  /// this many voxels since its last marking; in (0, 1]. Half a voxel keeps the
  /// gaps between markings below the voxel size while skipping most 1 ms steps.
  double remark_voxels = 0.5;

  /// Throws core::OptionError naming the bad field ("Struct::field").
  void validate() const;
};

/// Volumes of a box's voxels by state.
struct OccupancyVolumes {
  /// The box measured, m (world frame).
  Eigen::AlignedBox3d box;
  double occupied_m3 = 0.0;
  double free_m3 = 0.0;
  /// box volume − occupied − free.
  double unknown_m3 = 0.0;
  /// Of the map that was measured.
  double resolution_m = 0.0;
  /// Bounding box of the occupied voxels (empty when there are none), m.
  Eigen::AlignedBox3d occupied_bounds;
};

/// What the map says of a point: touched (occupied), swept by the hand (free),
/// or neither.
enum class VoxelState { unknown, free, occupied };

/// A core::StepRecorder for the episode loop: per step it marks each contact's
/// voxel occupied (with a taxel skin, each taxel sample's too: the patch each
/// link presses, as the cloud records it) and, for every link volume that has moved enough since its
/// last marking, the voxels whose centres lie inside it free (unless occupied).
/// Cost per marking: a containment test per voxel that the shape's own box
/// covers, along the world bounding box's voxel columns (for a box shape,
/// less the part each column had at the previous marking), and an octree
/// update only for the voxels the shape newly covers (which allocates
/// OctoMap nodes); give it the hand's links rather than the arm's. finish()
/// writes `out_path` (OctoMap binary, .bt, maximum likelihood; octovis reads
/// it) atomically; an empty `out_path` keeps the map in memory only (a
/// planner's own map).
class OccupancyRecorder final : public core::StepRecorder {
 public:
  /// Throws core::InputError for bad options and std::invalid_argument for a
  /// volume with a negative link index or a non-positive size.
  OccupancyRecorder(std::vector<geometry::LinkPrimitive> volumes, std::filesystem::path out_path, OccupancyOptions options = {});
  ~OccupancyRecorder() override;
  OccupancyRecorder(const OccupancyRecorder&) = delete;
  OccupancyRecorder& operator=(const OccupancyRecorder&) = delete;

  /// Throws std::out_of_range when a volume's link is not in step.T_world_link.
  void record(const core::StepRecord& step) override;
  void finish() override;

  /// Volumes of the map so far inside `box` (see measure_occupancy).
  [[nodiscard]] OccupancyVolumes measure(const Eigen::AlignedBox3d& box) const;
  /// The state so far of the finest voxel that holds p_world.
  [[nodiscard]] VoxelState state_at(const Eigen::Vector3d& p_world) const;
  /// Edge of the finest voxels, m.
  [[nodiscard]] double resolution_m() const;
  /// Free markings of link volumes so far (how often the sweep was paid for).
  [[nodiscard]] long long markings() const;

 private:
  struct Map;
  std::unique_ptr<Map> map_;
};

/// Reads an occupancy map (.bt, or a run directory holding occupancy.bt) and
/// measures it inside `box`, or, when none is given, inside the bounding box of
/// its occupied voxels. Throws core::InputError naming the file when it is
/// missing or not an OctoMap binary file, or when no box is given and nothing
/// is occupied.
[[nodiscard]] OccupancyVolumes measure_occupancy(const std::filesystem::path& map_path,
                                                 const std::optional<Eigen::AlignedBox3d>& box);

}  // namespace palpate::reconstruct
