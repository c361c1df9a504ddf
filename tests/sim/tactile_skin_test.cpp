// The tactile skin: merging manifold points into one contact per link, the
// sensor model, and a fingertip pressed on a static triangle mesh.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <utility>
#include <vector>

#include "palpate/core/input_error.hpp"
#include "palpate/sim/tactile_skin.hpp"
#include "sim_test_scenes.hpp"

namespace palpate::sim {
namespace {

constexpr double kStep_s = 1e-3;

/// A real manifold point of `link` with force force_N.
LinkContactPoint point_of(int link, const Eigen::Vector3d& p, double force_N,
                          const Eigen::Vector3d& normal = Eigen::Vector3d::UnitZ(), double distance_m = -1e-5) {
  LinkContactPoint point;
  point.link = link;
  point.object = 0;
  point.p_object_world = p;
  point.p_link_world = p;
  point.normal_world = normal;
  point.distance_m = distance_m;
  point.impulse_N_s = force_N * kStep_s;
  return point;
}

TEST(TactileSkin, MergesALinksPointsByForce) {
  const RobotModel hand = load_urdf(test::robot_file("allegro.urdf"));
  TactileSkin skin(hand, SensorModel{}, kStep_s, 1);
  const int tip = *hand.find_link("index_tip");
  const Eigen::Vector3d tilted = Eigen::Vector3d(1, 0, 1).normalized();
  const std::vector<LinkContactPoint> points = {
      point_of(tip, {0, 0, 0}, 0.3),
      point_of(tip, {0.01, 0, 0}, 0.1, tilted),
      // Speculative: ahead of contact, no impulse. Must change nothing.
      point_of(tip, {1, 1, 1}, 0.0, Eigen::Vector3d::UnitX(), 5e-4),
  };
  const auto contacts = skin.sense(points);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].link, tip);
  EXPECT_NEAR(contacts[0].force_N, 0.4, 1e-12);
  EXPECT_TRUE(contacts[0].position.isApprox(Eigen::Vector3d(0.0025, 0, 0), 1e-12));
  EXPECT_TRUE(contacts[0].normal.isApprox((0.3 * Eigen::Vector3d::UnitZ() + 0.1 * tilted).normalized(), 1e-12));
  EXPECT_NEAR(contacts[0].normal.norm(), 1.0, 1e-12);
}

TEST(TactileSkin, SpeculativePointsAloneReportNothing) {
  const RobotModel hand = load_urdf(test::robot_file("allegro.urdf"));
  TactileSkin skin(hand, SensorModel{.force_threshold_N = 0.0}, kStep_s, 1);
  const std::vector<LinkContactPoint> points = {point_of(3, {0, 0, 0}, 0.0, Eigen::Vector3d::UnitZ(), 5e-4)};
  EXPECT_TRUE(skin.sense(points).empty());
}

TEST(TactileSkin, ForceThresholdDropsWeakContactsAndNonTactileLinksAreIgnored) {
  RobotModel hand = load_urdf(test::robot_file("allegro.urdf"));
  hand.links[5].tactile = false;
  TactileSkin skin(hand, SensorModel{.force_threshold_N = 0.05}, kStep_s, 1);
  const std::vector<LinkContactPoint> points = {
      point_of(2, {0, 0, 0}, 0.02), point_of(2, {0, 0, 0}, 0.02),  // 0.04 N in all: below
      point_of(3, {0, 0, 0}, 0.03), point_of(3, {0, 0, 0}, 0.03),  // 0.06 N: above
      point_of(5, {0, 0, 0}, 1.0),                                 // not tactile
  };
  const auto contacts = skin.sense(points);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].link, 3);
  EXPECT_NEAR(contacts[0].force_N, 0.06, 1e-12);
}

std::vector<core::Contact> noisy_samples(std::uint64_t seed, int steps) {
  const RobotModel hand = load_urdf(test::robot_file("allegro.urdf"));
  const SensorModel sensor{.force_threshold_N = 0.0, .position_noise_m = 1e-3, .normal_noise = 0.05,
                           .force_noise_N = 0.02};
  TactileSkin skin(hand, sensor, kStep_s, seed);
  const std::vector<LinkContactPoint> points = {point_of(2, {0.1, 0.2, 0.3}, 0.5), point_of(7, {0, 0, 0}, 0.5)};
  std::vector<core::Contact> out;
  for (int k = 0; k < steps; ++k)
    for (const core::Contact& contact : skin.sense(points)) out.push_back(contact);
  return out;
}

TEST(TactileSkin, SeededNoiseRepeatsWithTheSeedAndHasItsStandardDeviation) {
  const auto a = noisy_samples(7, 2000), b = noisy_samples(7, 2000), c = noisy_samples(8, 2000);
  ASSERT_EQ(a.size(), 4000u);
  ASSERT_EQ(c.size(), a.size());
  int differing = 0;
  double position_var = 0.0, force_var = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].position, b[i].position);
    EXPECT_EQ(a[i].normal, b[i].normal);
    EXPECT_EQ(a[i].force_N, b[i].force_N);
    differing += a[i].position != c[i].position;
    EXPECT_NEAR(a[i].normal.norm(), 1.0, 1e-12);
    if (a[i].link == 2) {
      position_var += (a[i].position - Eigen::Vector3d(0.1, 0.2, 0.3)).squaredNorm() / 3.0;
      force_var += (a[i].force_N - 0.5) * (a[i].force_N - 0.5);
    }
  }
  EXPECT_EQ(differing, static_cast<int>(a.size()));
  // 2000 samples: the standard deviations within a few percent.
  EXPECT_NEAR(std::sqrt(position_var / 2000), 1e-3, 0.05e-3);
  EXPECT_NEAR(std::sqrt(force_var / 2000), 0.02, 0.002);
}

TEST(TactileSkin, SensorModelNamesTheBadField) {
  EXPECT_THAT([] { SensorModel{.force_threshold_N = -1.0}.validate(); },
              ::testing::ThrowsMessage<core::InputError>(::testing::HasSubstr("force_threshold_N")));
  EXPECT_THAT([] { SensorModel{.normal_noise = -0.1}.validate(); },
              ::testing::ThrowsMessage<core::InputError>(::testing::HasSubstr("normal_noise")));
}

struct PressResult {
  double mean_force_N = 0.0;
  double max_plane_distance_m = 0.0;
  double max_normal_angle_rad = 0.0;
  int steps_sensed = 0;
  int other_link_contacts = 0;
};

/// Presses the index tip with 0.5 N onto a flat square of `cells`² cells, 1 mm
/// below it, for 2 s; reads the skin over the last 0.5 s. Unmerged, the
/// cells collide as given, as on a curved mesh.
PressResult press_on_flat_mesh(int cells, bool merge_coplanar_faces) {
  const test::PalmDownHand scene;
  WorldOptions options;
  options.merge_coplanar_faces = merge_coplanar_faces;
  World world(scene.hand, scene.T_world_base, options);
  MultibodyDynamics dynamics(scene.hand, scene.T_world_base, options.gravity_m_s2);
  world.set_state(scene.q0, Eigen::VectorXd::Zero(scene.hand.num_dofs()));
  const Eigen::Isometry3d T_world_plane = scene.plane_below_tip(0.001);
  // Shifted so that the tip does not sit on a vertex or the diagonal.
  Eigen::Isometry3d T_world_mesh = T_world_plane;
  T_world_mesh.translation() += Eigen::Vector3d(0.0031, -0.0017, 0.0);
  world.add_static_mesh(test::flat_square(0.08, cells), T_world_mesh);
  TactileSkin skin(scene.hand, SensorModel{}, options.time_step_s, 1);
  test::PressController controller(scene.tip, 0.5);

  PressResult result;
  Eigen::VectorXd tau(scene.hand.num_dofs());
  const double plane_z = T_world_plane.translation().z();
  double force_sum_N = 0.0;
  for (int k = 0; k < 2000; ++k) {
    dynamics.set_state(world.q(), world.qdot());
    controller.compute(dynamics, skin.contacts(), world.time_s(), tau);
    world.step(tau);
    const auto contacts = skin.sense(world);
    if (k < 1500) continue;
    for (const core::Contact& contact : contacts) {
      if (contact.link != scene.tip) {
        ++result.other_link_contacts;
        continue;
      }
      ++result.steps_sensed;
      force_sum_N += contact.force_N;
      result.max_plane_distance_m = std::max(result.max_plane_distance_m, std::abs(contact.position.z() - plane_z));
      result.max_normal_angle_rad =
          std::max(result.max_normal_angle_rad, std::acos(std::min(1.0, contact.normal.dot(Eigen::Vector3d::UnitZ()))));
    }
  }
  result.mean_force_N = force_sum_N / std::max(1, result.steps_sensed);
  return result;
}

TEST(TactileSkinOnMesh, PressedFingertipMeasuresTheCommandedForceOnTheMeshPlane) {
  for (const auto& [cells, merge] : {std::pair{1, false}, std::pair{16, false}, std::pair{16, true}}) {
    const PressResult result = press_on_flat_mesh(cells, merge);
    std::printf("%2d×%-2d cells%s: force %.4f N over %d steps, point off plane ≤ %.2g m, normal off ≤ %.2g rad\n",
                cells, cells, merge ? " merged" : "", result.mean_force_N, result.steps_sensed,
                result.max_plane_distance_m, result.max_normal_angle_rad);
    EXPECT_EQ(result.steps_sensed, 500) << cells << " cells";
    EXPECT_NEAR(result.mean_force_N, 0.5, 0.05) << cells << " cells";
    EXPECT_LE(result.max_plane_distance_m, 1e-4) << cells << " cells";
    // Unmerged, the 16 × 16 grid's internal edges lie under the tip: sunk
    // 50 µm into the skin, the tip touches the neighbouring triangles too, and
    // their edge normals, corrected by Bullet's internal-edge utility, still
    // tilt the merged contact by about 0.01 rad (0 with rigid contacts).
    EXPECT_LE(result.max_normal_angle_rad, cells > 1 && !merge ? 0.015 : 1e-3) << cells << " cells";
    EXPECT_EQ(result.other_link_contacts, 0) << cells << " cells";
  }
}

struct HoverResult {
  int speculative_points = 0;
  int reported = 0;
};

/// Holds the hand by gravity compensation with the index tip 0.5 mm above a
/// flat mesh (or a box) for 0.5 s; counts speculative manifold points and
/// reported contacts.
HoverResult hover_above(double contact_processing_threshold_m, bool box) {
  const test::PalmDownHand scene;
  WorldOptions options;
  options.contact_processing_threshold_m = contact_processing_threshold_m;
  World world(scene.hand, scene.T_world_base, options);
  MultibodyDynamics dynamics(scene.hand, scene.T_world_base, options.gravity_m_s2);
  world.set_state(scene.q0, Eigen::VectorXd::Zero(scene.hand.num_dofs()));
  const double gap_m = 5e-4;
  if (box) {
    Eigen::Isometry3d T_world_box = scene.plane_below_tip(gap_m);
    T_world_box.translation().z() -= 0.01;
    world.add_static_box(T_world_box, Eigen::Vector3d(0.08, 0.08, 0.02));
  } else {
    world.add_static_mesh(test::flat_square(0.08, 4), scene.plane_below_tip(gap_m));
  }
  TactileSkin skin(scene.hand, SensorModel{.force_threshold_N = 0.0}, options.time_step_s, 1);
  test::PressController hold(scene.tip, 0.0);
  Eigen::VectorXd tau(scene.hand.num_dofs());
  std::vector<LinkContactPoint> points;
  HoverResult result;
  for (int k = 0; k < 500; ++k) {
    dynamics.set_state(world.q(), world.qdot());
    hold.compute(dynamics, {}, world.time_s(), tau);
    world.step(tau);
    world.contact_points(points);
    for (const LinkContactPoint& point : points)
      result.speculative_points += point.distance_m > 0.0 && point.impulse_N_s == 0.0;
    result.reported += static_cast<int>(skin.sense(world).size());
  }
  return result;
}

TEST(TactileSkinOnMesh, LinkJustAboveTheSurfaceReportsNothing) {
  // Even with no force threshold, with the default contact processing
  // threshold (0.1 mm) and a wide one (1 cm). Measured: Bullet keeps no
  // speculative point for a sphere tip here (its sphere–triangle and
  // sphere–box paths report only touching points), so the skin's filter of
  // speculative points is checked on given points above.
  for (const double threshold_m : {1e-4, 1e-2})
    for (const bool box : {false, true}) {
      const HoverResult result = hover_above(threshold_m, box);
      std::printf("tip 0.5 mm above a %s, processing threshold %.0e m: %d speculative points in 500 steps, %d reported\n",
                  box ? "box " : "mesh", threshold_m, result.speculative_points, result.reported);
      EXPECT_EQ(result.reported, 0) << threshold_m << " m, box " << box;
    }
}

}  // namespace
}  // namespace palpate::sim
