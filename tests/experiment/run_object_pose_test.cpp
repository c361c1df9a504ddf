// The object pose of a run's run.json, and the ground truth placed with it.

#include "palpate/evaluate/run_object_pose.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "palpate/core/input_error.hpp"
#include "palpate/core/ground_truth.hpp"
#include "support/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;
using palpate::evaluate::placed;
using palpate::experiment::read_run_object_pose;

fs::path run_with(const std::string& name, const std::string& run_json) {
  const fs::path dir = palpate::testing::fresh_dir("run_object_pose_" + name);
  std::ofstream(dir / "run.json") << run_json;
  return dir / "tactile.pcd";
}

std::string what_of(const fs::path& cloud) {
  try {
    static_cast<void>(read_run_object_pose(cloud));
  } catch (const palpate::core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RunObjectPose, ReadsTheObjectPoseBesideTheCloud) {
  // A quarter turn about z (quaternion (0, 0, sin 45°, cos 45°)) at (0.1, -0.2, 0.05).
  const double s = std::sqrt(0.5);
  const fs::path cloud =
      run_with("read", "{\"scene\": \"s.yaml\", \"object\": {\"mesh\": \"cup1.ply\", \"pose\": {\"xyz\": [0.1, -0.2, "
                       "0.05], \"quaternion_xyzw\": [0, 0, " + std::to_string(s) + ", " + std::to_string(s) +
                       "], \"rpy\": [0, 0, 1.5707963]}}}");
  const auto pose = read_run_object_pose(cloud);
  ASSERT_TRUE(pose);
  EXPECT_EQ(pose->run_json, cloud.parent_path() / "run.json");
  const Eigen::Vector3d x_axis = pose->T_world_object.linear() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR((x_axis - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-6);
  EXPECT_NEAR((pose->T_world_object.translation() - Eigen::Vector3d(0.1, -0.2, 0.05)).norm(), 0.0, 1e-15);
  const std::string placement = palpate::evaluate::describe_placement(pose).value_or("");
  EXPECT_NE(placement.find("turned 90.0 deg"), std::string::npos) << placement;
}

TEST(RunObjectPose, IsAbsentOutsideARunAndForRecordsWithoutAnObject) {
  EXPECT_FALSE(read_run_object_pose(palpate::testing::fresh_dir("run_object_pose_none") / "cloud.pcd"));
  EXPECT_FALSE(read_run_object_pose(run_with("old", "{\"scene\": \"s.yaml\", \"seed\": 1}")));
}

TEST(RunObjectPose, RejectsAMalformedRecordNamingIt) {
  const fs::path bad_json = run_with("bad_json", "{\"object\": ");
  EXPECT_NE(what_of(bad_json).find((bad_json.parent_path() / "run.json").string() + ": malformed JSON"),
            std::string::npos)
      << what_of(bad_json);
  EXPECT_NE(what_of(run_with("short_xyz", "{\"object\": {\"pose\": {\"xyz\": [0, 0], \"quaternion_xyzw\": [0, 0, 0, "
                                          "1]}}}"))
                .find("object.pose.xyz: expected a list of 3 numbers"),
            std::string::npos);
  EXPECT_NE(what_of(run_with("not_unit", "{\"object\": {\"pose\": {\"xyz\": [0, 0, 0], \"quaternion_xyzw\": [0, 0, "
                                         "0, 2]}}}"))
                .find("not a unit quaternion"),
            std::string::npos);
  EXPECT_NE(what_of(run_with("no_pose", "{\"object\": {\"mesh\": \"cup1.ply\"}}")).find("object.pose"),
            std::string::npos);
}

TEST(PlacedObject, MovesTheMeshTheRegionsAndTheBump) {
  palpate::core::GroundTruthObject object;
  object.mesh.vertices = Eigen::MatrixX3d::Identity(3, 3);
  object.mesh.faces = Eigen::MatrixX3i(1, 3);
  object.mesh.faces << 0, 1, 2;
  object.regions["top"] = object.mesh;
  object.bump = palpate::core::BumpTruth{Eigen::Vector3d(0.06, -0.04, 0.05), Eigen::Vector3d::UnitZ(), 0.015, 0.01};

  const Eigen::Isometry3d T = Eigen::Translation3d(0.1, 0.2, 0.3) * Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized());
  const palpate::core::GroundTruthObject world = core::placed(object, T);
  for (int v = 0; v < 3; ++v) {
    const Eigen::Vector3d expected = T * object.mesh.vertices.row(v).transpose();
    EXPECT_NEAR((world.mesh.vertices.row(v).transpose() - expected).norm(), 0.0, 1e-15);
    EXPECT_NEAR((world.regions.at("top").vertices.row(v).transpose() - expected).norm(), 0.0, 1e-15);
  }
  EXPECT_EQ(world.mesh.faces, object.mesh.faces);
  EXPECT_NEAR((world.bump->center - T * object.bump->center).norm(), 0.0, 1e-15);
  EXPECT_NEAR((world.bump->plane_normal - T.linear() * Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-15);
  EXPECT_EQ(world.bump->radius_m, 0.015);
}

}  // namespace
