// A run's placement of its object: exactly the scene's pose without noise;
// otherwise a seeded draw, the same for the same seed, shifted in the ground
// plane and turned about the vertical with the standard deviations asked for.

#include "palpate/experiment/object_placement.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace palpate::experiment {
namespace {

const Eigen::Isometry3d kScenePose =
    Eigen::Translation3d(0.3, -0.1, 0.02) * Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 1, 0).normalized());

TEST(ObjectPlacement, WithoutNoiseIsTheScenePose) {
  EXPECT_TRUE(draw_object_pose(kScenePose, {}, 7).isApprox(kScenePose, 0.0));
}

TEST(ObjectPlacement, IsTheSameDrawForTheSameSeedAndAnotherForAnother) {
  const PlacementNoise noise{0.005, 0.03};
  EXPECT_TRUE(draw_object_pose(kScenePose, noise, 3).isApprox(draw_object_pose(kScenePose, noise, 3), 0.0));
  EXPECT_FALSE(draw_object_pose(kScenePose, noise, 3).isApprox(draw_object_pose(kScenePose, noise, 4), 1e-9));
}

TEST(ObjectPlacement, ShiftsInTheGroundPlaneAndTurnsAboutTheVerticalWithTheGivenSpread) {
  const PlacementNoise noise{0.005, 0.03};
  constexpr int kSeeds = 4000;
  double sum_x = 0, sum_xx = 0, sum_yy = 0, sum_yaw2 = 0;
  for (int seed = 0; seed < kSeeds; ++seed) {
    const Eigen::Isometry3d placed = draw_object_pose(kScenePose, noise, static_cast<std::uint64_t>(seed));
    const Eigen::Vector3d shift = placed.translation() - kScenePose.translation();
    EXPECT_EQ(shift.z(), 0.0);
    // The turn between the two orientations is about world z only.
    const Eigen::AngleAxisd turn(placed.linear() * kScenePose.linear().transpose());
    if (turn.angle() > 1e-12) {
      EXPECT_NEAR(std::abs(turn.axis().z()), 1.0, 1e-9);
    }
    const double yaw = turn.angle() * (turn.axis().z() < 0 ? -1.0 : 1.0);
    sum_x += shift.x();
    sum_xx += shift.x() * shift.x();
    sum_yy += shift.y() * shift.y();
    sum_yaw2 += yaw * yaw;
  }
  // Sample standard deviations within 5 % of the asked ones (their own
  // relative spread at 4000 draws is about 1.1 %).
  EXPECT_NEAR(std::sqrt(sum_xx / kSeeds), noise.xy_m, 0.05 * noise.xy_m);
  EXPECT_NEAR(std::sqrt(sum_yy / kSeeds), noise.xy_m, 0.05 * noise.xy_m);
  EXPECT_NEAR(std::sqrt(sum_yaw2 / kSeeds), noise.yaw_rad, 0.05 * noise.yaw_rad);
  EXPECT_NEAR(sum_x / kSeeds, 0.0, 4.0 * noise.xy_m / std::sqrt(kSeeds));
}

}  // namespace
}  // namespace palpate::experiment
