// The expected surface of a bundle of rays, on a small occupancy map built by
// hand: a ray through swept voxels that meets a felt one reveals nothing, one
// that meets an unknown voxel reveals it (unless a felt one is next to it),
// rays meeting the same voxel count it once, an unknown voxel far beyond the
// felt surface another ray meets is out of the touch's reach, and a ray that
// leaves through swept voxels only reveals nothing; a ray's clear run ends a
// voxel before anything not swept, its run clear of felt surface where it
// meets a felt one.

#include "palpate/experiment/revealed_voxels.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace palpate::experiment {
namespace {

constexpr double kBeyond_m = 0.03;
const Eigen::AlignedBox3d kEverywhere(Eigen::Vector3d::Constant(-1.0), Eigen::Vector3d::Constant(1.0));

/// A 2 cm column, the one link of the maps below.
std::vector<geometry::LinkPrimitive> column_volume() {
  geometry::LinkPrimitive column;
  column.link = 0;
  column.shape = geometry::Box{Eigen::Vector3d(0.009, 0.009, 0.02)};
  return {column};
}

reconstruct::OccupancyOptions centimetre_voxels() {
  reconstruct::OccupancyOptions map;
  map.resolution_m = 0.01;
  return map;
}

/// Sweeps the column down from z 0.10 to z 0.02 at (x, 0.005), then feels the surface at `felt`.
void sweep_column_then_feel(reconstruct::OccupancyRecorder& map, double x, const Eigen::Vector3d& felt) {
  std::vector<Eigen::Isometry3d> T_world_link(1);
  for (double z = 0.10; z >= 0.02; z -= 0.005) {
    T_world_link[0] = Eigen::Translation3d(x, 0.005, z);
    map.record({z, {}, T_world_link, -1});
  }
  std::vector<core::Contact> contacts(1);
  contacts[0].position = felt;
  contacts[0].link = 0;
  map.record({1.0, contacts, T_world_link, -1});
}

class RevealedVoxels : public ::testing::Test {
 protected:
  // The column swept at x = y = 0.005, the surface felt at its foot.
  RevealedVoxels() : map_(column_volume(), {}, centimetre_voxels()) {
    sweep_column_then_feel(map_, 0.005, Eigen::Vector3d(0.005, 0.005, 0.005));
  }
  static RaySegment down_from(double x, double y) { return {Eigen::Vector3d(x, y, 0.095), -Eigen::Vector3d::UnitZ(), 0.09}; }
  reconstruct::OccupancyRecorder map_;
};

TEST_F(RevealedVoxels, AFeltSurfaceUnderSweptSpaceRevealsNothing) {
  ASSERT_EQ(map_.state_at(Eigen::Vector3d(0.005, 0.005, 0.05)), reconstruct::VoxelState::free);
  ASSERT_EQ(map_.state_at(Eigen::Vector3d(0.005, 0.005, 0.005)), reconstruct::VoxelState::occupied);
  const RaySegment ray = down_from(0.005, 0.005);
  EXPECT_EQ(count_revealed_voxels(map_, std::span(&ray, 1), kEverywhere, kBeyond_m), 0);
}

TEST_F(RevealedVoxels, AnUnknownVoxelIsRevealedOnceHoweverManyRaysMeetIt) {
  const std::vector<RaySegment> rays = {down_from(0.025, 0.005), down_from(0.026, 0.006), down_from(0.045, 0.005)};
  EXPECT_EQ(count_revealed_voxels(map_, std::span(rays.data(), 1), kEverywhere, kBeyond_m), 1);
  EXPECT_EQ(count_revealed_voxels(map_, std::span(rays.data(), 2), kEverywhere, kBeyond_m), 1) << "the same voxel at the top";
  EXPECT_EQ(count_revealed_voxels(map_, rays, kEverywhere, kBeyond_m), 2);
}

TEST_F(RevealedVoxels, AnUnknownVoxelNextToAFeltOneRevealsNothing) {
  const RaySegment beside_the_felt{Eigen::Vector3d(0.015, 0.005, 0.012), -Eigen::Vector3d::UnitZ(), 0.01};
  ASSERT_EQ(map_.state_at(beside_the_felt.origin), reconstruct::VoxelState::unknown);
  EXPECT_EQ(count_revealed_voxels(map_, std::span(&beside_the_felt, 1), kEverywhere, kBeyond_m), 0);
  const RaySegment two_voxels_away{Eigen::Vector3d(0.025, 0.005, 0.012), -Eigen::Vector3d::UnitZ(), 0.01};
  EXPECT_EQ(count_revealed_voxels(map_, std::span(&two_voxels_away, 1), kEverywhere, kBeyond_m), 1);
}

TEST(RevealedVoxelsOfOneTouch, UnknownVoxelsFarBeyondWhereAnotherRayMeetsAFeltOneAreOutOfReach) {
  // A column swept free from z 0.01 up (unknown below it), and beside it a
  // surface felt high, at z 0.095: a touch whose rays meet both stops on the
  // high surface, 9 cm before the column's foot.
  reconstruct::OccupancyRecorder map(column_volume(), {}, centimetre_voxels());
  sweep_column_then_feel(map, 0.065, Eigen::Vector3d(0.025, 0.005, 0.095));

  const RaySegment deep{Eigen::Vector3d(0.065, 0.005, 0.0999), -Eigen::Vector3d::UnitZ(), 0.099};
  const RaySegment high{Eigen::Vector3d(0.025, 0.005, 0.0999), -Eigen::Vector3d::UnitZ(), 0.099};
  ASSERT_EQ(count_revealed_voxels(map, std::span(&deep, 1), kEverywhere, kBeyond_m), 1) << "alone it reaches the foot";
  const std::vector<RaySegment> both = {deep, high};
  EXPECT_EQ(count_revealed_voxels(map, both, kEverywhere, kBeyond_m), 0);
  EXPECT_EQ(count_revealed_voxels(map, both, kEverywhere, 0.1), 1) << "unless the touch presses on that far";
}

TEST_F(RevealedVoxels, ARayThatLeavesThroughSweptSpaceRevealsNothing) {
  const RaySegment short_ray{Eigen::Vector3d(0.005, 0.005, 0.095), -Eigen::Vector3d::UnitZ(), 0.06};
  EXPECT_EQ(count_revealed_voxels(map_, std::span(&short_ray, 1), kEverywhere, kBeyond_m), 0);
}

TEST_F(RevealedVoxels, RunsEndAVoxelBeforeWhatWasNotSweptOrAtTheFirstFelt) {
  // Down the swept column, one voxel wide: not clear anywhere (unknown
  // space beside it), clear of felt surface down to the felt voxel (z < 0.01).
  const RaySegment column = down_from(0.005, 0.005);
  EXPECT_EQ(clear_run_m(map_, column, kEverywhere), 0.0);
  EXPECT_NEAR(felt_free_run_m(map_, column, kEverywhere), 0.085, 0.006);
  // Beside it: unknown from the start, and nothing felt all the way down.
  const RaySegment beside = down_from(0.035, 0.005);
  EXPECT_EQ(clear_run_m(map_, beside, kEverywhere), 0.0);
  EXPECT_EQ(felt_free_run_m(map_, beside, kEverywhere), beside.length_m);
  // Outside the known box every point counts as free, felt or not.
  const Eigen::AlignedBox3d above(Eigen::Vector3d(-1, -1, 0.05), Eigen::Vector3d(1, 1, 1));
  EXPECT_EQ(felt_free_run_m(map_, column, above), column.length_m);
  // Clear down to a voxel above the known box.
  const Eigen::AlignedBox3d below(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 0.05));
  EXPECT_NEAR(clear_run_m(map_, column, below), 0.035, 0.006);
}

TEST(RevealedVoxelsOfOneTouch, AClearRunEndsAVoxelAboveTheFirstVoxelNotSwept) {
  // Nine columns side by side, swept down to z 0.01, the surface felt under
  // the middle one: down the middle, clear to a voxel above the felt one.
  reconstruct::OccupancyRecorder map(column_volume(), {}, centimetre_voxels());
  for (const double x : {-0.005, 0.005, 0.015})
    for (const double y : {-0.005, 0.005, 0.015}) {
      std::vector<Eigen::Isometry3d> T_world_link(1);
      for (double z = 0.10; z >= 0.02; z -= 0.005) {
        T_world_link[0] = Eigen::Translation3d(x, y, z);
        map.record({z, {}, T_world_link, -1});
      }
    }
  std::vector<core::Contact> contacts(1);
  contacts[0].position = Eigen::Vector3d(0.005, 0.005, 0.005);
  contacts[0].link = 0;
  std::vector<Eigen::Isometry3d> T_world_link(1, Eigen::Isometry3d(Eigen::Translation3d(0.005, 0.005, 0.02)));
  map.record({1.0, contacts, T_world_link, -1});
  const RaySegment middle{Eigen::Vector3d(0.005, 0.005, 0.095), -Eigen::Vector3d::UnitZ(), 0.09};
  EXPECT_NEAR(clear_run_m(map, middle, kEverywhere), 0.075, 0.006);
  EXPECT_NEAR(felt_free_run_m(map, middle, kEverywhere), 0.085, 0.006);
  // At the edge of the swept block the neighbours beyond it are unknown.
  const RaySegment edge{Eigen::Vector3d(0.015, 0.005, 0.095), -Eigen::Vector3d::UnitZ(), 0.09};
  EXPECT_EQ(clear_run_m(map, edge, kEverywhere), 0.0);
}

TEST(ClipLineToBox, GivesTheSegmentInsideAndMissesOutside) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-1, -1, 0), Eigen::Vector3d(1, 1, 2));
  const auto [s_in, s_out] = clip_line_to_box(Eigen::Vector3d(0, 0, 5), -Eigen::Vector3d::UnitZ(), box);
  EXPECT_DOUBLE_EQ(s_in, 3.0);
  EXPECT_DOUBLE_EQ(s_out, 5.0);
  const Eigen::Vector3d slant = Eigen::Vector3d(1, 0, -1).normalized();
  // In through x = -1 (z 1.5 there), out through z = 0 (x 0.5 there).
  const auto [a, b] = clip_line_to_box(Eigen::Vector3d(-3, 0, 3.5), slant, box);
  EXPECT_NEAR(a, 2.0 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(b, 3.5 * std::sqrt(2.0), 1e-12);
  const auto [c, d] = clip_line_to_box(Eigen::Vector3d(5, 0, 5), -Eigen::Vector3d::UnitZ(), box);
  EXPECT_GT(c, d);
}

}  // namespace
}  // namespace palpate::experiment
