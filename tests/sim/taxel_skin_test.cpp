// The taxel skin: a flat pad pressed on a plane with 0.5 N senses the patch
// with every taxel over it and none beside it, its taxels' forces add up to
// the link's force, and samples are recorded only as taxels move.

#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "palpate/geometry/surface_distance.hpp"
#include "palpate/sim/multibody_dynamics.hpp"
#include "palpate/sim/tactile_skin.hpp"
#include "palpate/sim/urdf_loader.hpp"
#include "palpate/sim/world.hpp"
#include "support/test_meshes.hpp"

namespace palpate::sim {
namespace {

constexpr double kLever_m = 1.0;
constexpr double kPitch_m = 0.004;
/// The pad: a phalanx' palm face, 27.5 mm wide (y) and 20 mm long (the link's z), 4 mm thick (x).
const Eigen::Vector3d kPadSize_m(0.004, 0.0275, 0.02);

/// A pad at the end of a 1 m lever about the world's y axis, its palm side
/// (the link's +x) facing down (world −z), its centre at (1, 0, 0.3) m at q = 0.
RobotModel pad_on_lever() {
  RobotModel model = parse_urdf(R"(<?xml version="1.0"?>
<robot name="pad">
  <link name="base"/>
  <link name="pad">
    <inertial><origin xyz="0 0 1"/><mass value="0.05"/>
      <inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
    <collision><origin xyz="0 0 1"/><geometry><box size="0.004 0.0275 0.02"/></geometry></collision>
  </link>
  <joint name="hinge" type="revolute">
    <parent link="base"/><child link="pad"/>
    <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="10"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>
</robot>)",
                                "pad.urdf");
  model.links[1].tactile = true;
  return model;
}

Eigen::Isometry3d base_pose() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0, 0, 0.3);
  return T;
}

struct PressedPad {
  std::vector<Taxel> taxels;
  std::vector<double> taxel_force_N;
  double link_force_N = 0.0;
  double plane_z_m = 0.0;
  std::vector<core::TactileSample> last_samples;
};

/// Presses the pad with 0.5 N (a constant joint torque, no gravity) for 1 s
/// onto a horizontal plane 0.5 mm below it that covers world y < edge_y_m,
/// and reads the skin at the last step.
PressedPad press_pad(double edge_y_m) {
  const RobotModel model = pad_on_lever();
  WorldOptions options;
  options.gravity_m_s2.setZero();
  World world(model, base_pose(), options);
  MultibodyDynamics dynamics(model, base_pose(), options.gravity_m_s2);
  PressedPad result;
  result.plane_z_m = 0.3 - 0.5 * kPadSize_m.x() - 0.0005;
  // A 6 cm square whose +y edge is at edge_y_m, under the pad.
  Eigen::Isometry3d T_world_plane = Eigen::Isometry3d::Identity();
  T_world_plane.translation() = Eigen::Vector3d(1.0, edge_y_m - 0.03, result.plane_z_m);
  const core::TriangleMesh plane = testing::flat_square(0.06, 6);
  world.add_static_mesh(plane, T_world_plane);
  TactileSkin skin(model, SensorModel{.taxel_pitch_m = kPitch_m}, options.time_step_s, 1);
  skin.set_object(plane, T_world_plane);
  world.set_state(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1));
  const Eigen::VectorXd tau = Eigen::VectorXd::Constant(1, 0.5 * kLever_m);
  std::vector<Eigen::Isometry3d> T_world_link(model.links.size());
  for (int k = 0; k < 1000; ++k) {
    world.step(tau);
    skin.sense(world);
    dynamics.set_state(world.q(), world.qdot());
    for (int link = 0; link < model.num_links(); ++link) T_world_link[link] = dynamics.link_pose(link);
    const auto samples = skin.sense_taxels(T_world_link, world.time_s());
    result.last_samples.assign(samples.begin(), samples.end());
  }
  result.taxels = skin.taxels();
  result.taxel_force_N.assign(skin.taxel_forces().begin(), skin.taxel_forces().end());
  for (const core::Contact& contact : skin.contacts()) result.link_force_N += contact.force_N;
  return result;
}

/// The world y of a taxel of the pad (its link frame's y is the world's).
double world_y(const Taxel& taxel) { return taxel.p_link.y(); }

TEST(TaxelSkin, PadPressedOnAPlaneSensesThePatchWithEveryTaxelAndItsForce) {
  // Edge beyond the pad: the whole face is the patch. Edge at y = −2 mm,
  // between two rows of taxels (4 mm apart, one on y = 0): the patch is the
  // part of the face over the plane.
  for (const double edge_y_m : {0.03, -0.002}) {
    const PressedPad pad = press_pad(edge_y_m);
    ASSERT_EQ(pad.taxels.size(), 7u * 5u);
    double sum_N = 0.0;
    int active = 0;
    for (std::size_t t = 0; t < pad.taxels.size(); ++t) {
      const bool over_patch = world_y(pad.taxels[t]) < edge_y_m;
      if (over_patch) {
        EXPECT_GT(pad.taxel_force_N[t], 0.0) << "taxel " << t << " over the patch";
      } else {
        EXPECT_EQ(pad.taxel_force_N[t], 0.0) << "taxel " << t << " off the patch";
      }
      active += pad.taxel_force_N[t] > 0.0;
      sum_N += pad.taxel_force_N[t];
    }
    std::printf("plane edge at y = %+.3f m: %d of %zu taxels pressed, their forces add up to %.5f N (link %.5f N)\n",
                edge_y_m, active, pad.taxels.size(), sum_N, pad.link_force_N);
    EXPECT_NEAR(sum_N, 0.5, 0.005);
    EXPECT_NEAR(sum_N, pad.link_force_N, 1e-12);
    // On a flat patch every pressed taxel is compressed alike.
    for (std::size_t t = 0; t < pad.taxels.size(); ++t)
      if (pad.taxel_force_N[t] > 0.0) {
        EXPECT_NEAR(pad.taxel_force_N[t], sum_N / active, 0.01 * sum_N / active);
      }
  }
}

TEST(TaxelSkin, SamplesLieOnThePlaneAndRepeatOnlyWhenATaxelMoves) {
  const PressedPad pad = press_pad(0.03);
  // At rest for the last steps: no taxel moved 1 mm since its first sample.
  EXPECT_TRUE(pad.last_samples.empty());

  // The same skin from given manifold points, the pad slid along world x by
  // 0.3 mm a step: each taxel gives a sample on its first step and then
  // every 4th step (1.2 mm ≥ 1 mm; 0.9 mm < 1 mm).
  const RobotModel model = pad_on_lever();
  TactileSkin skin(model, SensorModel{.taxel_pitch_m = kPitch_m}, 1e-3, 1);
  Eigen::Isometry3d T_world_plane = Eigen::Isometry3d::Identity();
  T_world_plane.translation() = Eigen::Vector3d(1.0, 0.0, pad.plane_z_m);
  skin.set_object(testing::flat_square(0.2, 4), T_world_plane);
  std::vector<Eigen::Isometry3d> T_world_link(2, base_pose());
  T_world_link[1].linear() = Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitY()).toRotationMatrix();
  // The pad's palm face 5 µm into the plane.
  T_world_link[1].translation().z() = pad.plane_z_m + 0.5 * kPadSize_m.x() - 5e-6;
  std::vector<int> samples_per_step;
  for (int k = 0; k < 9; ++k) {
    LinkContactPoint point;
    point.link = 1;
    point.object = 0;
    point.p_object_world = Eigen::Vector3d(1.0 + 0.0003 * k, 0, pad.plane_z_m);
    point.p_link_world = point.p_object_world;
    point.distance_m = -5e-6;
    point.impulse_N_s = 0.5e-3;
    skin.sense(std::vector<LinkContactPoint>{point});
    const auto samples = skin.sense_taxels(T_world_link, 0.001 * k);
    samples_per_step.push_back(static_cast<int>(samples.size()));
    for (const core::TactileSample& sample : samples) {
      EXPECT_NEAR(sample.position.z(), pad.plane_z_m, 1e-12);
      EXPECT_TRUE(sample.normal.isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
      EXPECT_NEAR(sample.force_N, 0.5 / 35, 1e-9);
      EXPECT_EQ(sample.link, 1);
      EXPECT_GE(sample.taxel, 0);
      EXPECT_DOUBLE_EQ(sample.t_s, 0.001 * k);
    }
    T_world_link[1].translation().x() = base_pose().translation().x() + 0.0003 * (k + 1);
  }
  EXPECT_EQ(samples_per_step, (std::vector<int>{35, 0, 0, 0, 35, 0, 0, 0, 35}));
}

TEST(TaxelSkin, SamplesStayOnACurvedSurfaceAsThePadSlidesSlowlyOverIt) {
  // The pad's palm face rolled slowly over the top of a ball of 5 cm
  // (a faceted mesh), 20 µm a step for 1000 steps: every sample lies on the
  // mesh, however many steps reuse a taxel's last query: a reused query
  // slides its point along its face's plane for less than 0.1 mm, and the
  // facets (2.7 mm) bend by 0.05 rad, so within 10 µm.
  const RobotModel model = pad_on_lever();
  const double radius_m = 0.05;
  const core::TriangleMesh ball = testing::icosphere(radius_m, 4);
  TactileSkin skin(model, SensorModel{.taxel_pitch_m = kPitch_m, .taxel_min_move_m = 0.0}, 1e-3, 1);
  skin.set_object(ball, Eigen::Isometry3d::Identity());
  const geometry::SurfaceDistanceTree tree(ball);
  std::vector<Eigen::Isometry3d> T_world_link(2, Eigen::Isometry3d::Identity());
  double worst_m = 0.0;
  std::size_t samples = 0;
  for (int k = 0; k < 1000; ++k) {
    // The pad's centre on the ball at polar angle θ (about y), its palm side
    // (link +x) toward the centre, 5 µm into the mesh's facets' hull.
    const double theta_rad = -0.2 + 0.4 * k / 1000.0;
    const Eigen::Vector3d out(std::sin(theta_rad), 0.0, std::cos(theta_rad));
    Eigen::Isometry3d T_world_pad = Eigen::Isometry3d::Identity();
    T_world_pad.linear().col(0) = -out;
    T_world_pad.linear().col(1) = Eigen::Vector3d::UnitY();
    T_world_pad.linear().col(2) = (-out).cross(Eigen::Vector3d::UnitY());
    T_world_pad.translation() = (radius_m + 0.5 * kPadSize_m.x() - 5e-6) * out;
    // The link frame sits 1 m behind the pad along its z.
    T_world_link[1] = T_world_pad * Eigen::Translation3d(0, 0, -1.0);
    LinkContactPoint point;
    point.link = 1;
    point.object = 0;
    point.p_object_world = radius_m * out;
    point.normal_world = out;
    point.distance_m = -5e-6;
    point.impulse_N_s = 0.5e-3;
    skin.sense(std::vector<LinkContactPoint>{point});
    for (const core::TactileSample& sample : skin.sense_taxels(T_world_link, 0.001 * k)) {
      ++samples;
      Eigen::MatrixX3d at(1, 3);
      at.row(0) = sample.position.transpose();
      worst_m = std::max(worst_m, tree.distances(at)[0]);
    }
  }
  std::printf("%zu samples, the farthest %.3g m off the mesh\n", samples, worst_m);
  EXPECT_GT(samples, 1000u);
  EXPECT_LT(worst_m, 1e-5);
}

TEST(TaxelSkin, AMeshWoundTheOtherWaySensesAlike) {
  // The plane's faces turned over (normals −z): the link's contact, from
  // above, says which side is out.
  const RobotModel model = pad_on_lever();
  core::TriangleMesh plane = testing::flat_square(0.2, 4);
  plane.faces.col(1).swap(plane.faces.col(2));
  TactileSkin skin(model, SensorModel{.taxel_pitch_m = kPitch_m}, 1e-3, 1);
  skin.set_object(plane, Eigen::Isometry3d::Identity());
  std::vector<Eigen::Isometry3d> T_world_link(2, Eigen::Isometry3d::Identity());
  T_world_link[1].linear() = Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitY()).toRotationMatrix();
  T_world_link[1].translation() = Eigen::Vector3d(-1.0, 0.0, 0.002 - 5e-6);
  LinkContactPoint point;
  point.link = 1;
  point.object = 0;
  point.distance_m = -5e-6;
  point.impulse_N_s = 0.5e-3;
  skin.sense(std::vector<LinkContactPoint>{point});
  const auto samples = skin.sense_taxels(T_world_link, 0.0);
  ASSERT_EQ(samples.size(), 35u);
  for (const core::TactileSample& sample : samples) EXPECT_TRUE(sample.normal.isApprox(Eigen::Vector3d::UnitZ()));
}

TEST(TaxelSkin, AContactNoTaxelSeesGivesTheLinksMergedSample) {
  // The pad's back (its −x face, no taxels with palm faces) on the plane.
  const RobotModel model = pad_on_lever();
  TactileSkin skin(model, SensorModel{.taxel_pitch_m = kPitch_m}, 1e-3, 1);
  skin.set_object(testing::flat_square(0.2, 4), Eigen::Isometry3d::Identity());
  std::vector<Eigen::Isometry3d> T_world_link(2, Eigen::Isometry3d::Identity());
  T_world_link[1].linear() = Eigen::AngleAxisd(-0.5 * M_PI, Eigen::Vector3d::UnitY()).toRotationMatrix();
  // Its centre 1 m along its z: over the plane's centre.
  T_world_link[1].translation() = Eigen::Vector3d(1.0, 0.0, 0.002 - 5e-6);
  LinkContactPoint point;
  point.link = 1;
  point.object = 0;
  point.p_object_world = Eigen::Vector3d(0, 0, 0);
  point.distance_m = -5e-6;
  point.impulse_N_s = 0.5e-3;
  skin.sense(std::vector<LinkContactPoint>{point});
  const auto samples = skin.sense_taxels(T_world_link, 0.0);
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_EQ(samples[0].taxel, -1);
  EXPECT_EQ(samples[0].link, 1);
  EXPECT_NEAR(samples[0].force_N, 0.5, 1e-9);
  for (const double force_N : skin.taxel_forces()) EXPECT_EQ(force_N, 0.0);
}

TEST(TaxelSkin, WithoutTaxelsNothingChangesAndTaxelsNeedAnObject) {
  const RobotModel model = pad_on_lever();
  TactileSkin plain(model, SensorModel{}, 1e-3, 1);
  EXPECT_FALSE(plain.has_taxels());
  const std::vector<Eigen::Isometry3d> T_world_link(2, Eigen::Isometry3d::Identity());
  EXPECT_TRUE(plain.sense_taxels(T_world_link, 0.0).empty());
  TactileSkin taxels(model, SensorModel{.taxel_pitch_m = kPitch_m}, 1e-3, 1);
  EXPECT_TRUE(taxels.has_taxels());
  EXPECT_THROW(static_cast<void>(taxels.sense_taxels(T_world_link, 0.0)), std::logic_error);
}

TEST(TaxelSkin, SensorModelNamesTheBadTaxelField) {
  for (const double pitch_m : {0.0005, 0.03, -0.004}) {
    try {
      SensorModel{.taxel_pitch_m = pitch_m}.validate();
      ADD_FAILURE() << pitch_m;
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find("SensorModel::taxel_pitch_m"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(SensorModel{.taxel_compression_m = 0.0}.validate(), std::exception);
  EXPECT_THROW(SensorModel{.taxel_min_move_m = -0.001}.validate(), std::exception);
}

}  // namespace
}  // namespace palpate::sim
