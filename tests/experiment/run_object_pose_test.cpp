// The object pose of a run's record (written by the one writer), and the
// ground truth placed with it.

#include "palpate/experiment/run_record.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "palpate/core/input_error.hpp"
#include "palpate/core/ground_truth.hpp"
#include "support/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;
using palpate::experiment::read_run_object_pose;
using palpate::experiment::RunRecord;

/// A run directory whose run.json is the writer's record of an object at T_world_object.
fs::path run_with_object(const std::string& name, const Eigen::Isometry3d& T_world_object) {
  const fs::path dir = palpate::testing::fresh_dir("run_object_pose_" + name);
  RunRecord record;
  record.scene = "/scenes/s.yaml";
  record.controller = "active";
  record.object_mesh = "/objects/cup1.ply";
  record.T_world_object = T_world_object;
  palpate::experiment::write_run_record(dir / "run.json", record);
  return dir / "tactile.pcd";
}

/// The same run.json with `from` replaced by `to` (the writer's text, corrupted).
fs::path corrupted(const std::string& name, const std::string& from, const std::string& to) {
  const fs::path cloud = run_with_object(name, Eigen::Isometry3d::Identity());
  std::ifstream in(cloud.parent_path() / "run.json");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  std::ofstream(cloud.parent_path() / "run.json") << text;
  return cloud;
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
  // A quarter turn about z at (0.1, -0.2, 0.05).
  const Eigen::Isometry3d T = Eigen::Translation3d(0.1, -0.2, 0.05) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
  const fs::path cloud = run_with_object("read", T);
  const auto pose = read_run_object_pose(cloud);
  ASSERT_TRUE(pose);
  EXPECT_EQ(pose->run_json, cloud.parent_path() / "run.json");
  const Eigen::Vector3d x_axis = pose->T_world_object.linear() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR((x_axis - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((pose->T_world_object.translation() - Eigen::Vector3d(0.1, -0.2, 0.05)).norm(), 0.0, 1e-15);
  const std::string placement = palpate::evaluate::describe_placement(pose).value_or("");
  EXPECT_NE(placement.find("turned 90.0 deg"), std::string::npos) << placement;
}

TEST(RunObjectPose, IsAbsentOutsideARunAndForRecordsWithoutAnObject) {
  EXPECT_FALSE(read_run_object_pose(palpate::testing::fresh_dir("run_object_pose_none") / "cloud.pcd"));
  EXPECT_FALSE(read_run_object_pose(corrupted("no_object", "\"object\"", "\"no_object\"")));
}

TEST(RunObjectPose, RejectsAMalformedRecordNamingIt) {
  const fs::path bad_json = corrupted("bad_json", "\"object\": {", "\"object\": {{");
  EXPECT_NE(what_of(bad_json).find((bad_json.parent_path() / "run.json").string() + ": malformed JSON"),
            std::string::npos)
      << what_of(bad_json);
  EXPECT_NE(what_of(corrupted("short_xyz", "\"xyz\": [\n        0.0,", "\"xyz\": [")).find(
                "object.pose.xyz: expected a list of 3 numbers"),
            std::string::npos)
      << what_of(corrupted("short_xyz2", "\"xyz\": [\n        0.0,", "\"xyz\": ["));
  EXPECT_NE(what_of(corrupted("not_unit", "1.0\n      ],\n      \"rpy\"", "2.0\n      ],\n      \"rpy\""))
                .find("not a unit quaternion"),
            std::string::npos);
  EXPECT_NE(what_of(corrupted("no_pose", "\"pose\"", "\"no_pose\"")).find("object.pose"), std::string::npos);
  EXPECT_NE(what_of(corrupted("no_seed", "\"seed\"", "\"no_seed\"")).find("no key 'seed'"), std::string::npos);
}

TEST(PlacedObject, MovesTheMeshTheRegionsAndTheBump) {
  palpate::core::GroundTruthObject object;
  object.mesh.vertices = Eigen::MatrixX3d::Identity(3, 3);
  object.mesh.faces = Eigen::MatrixX3i(1, 3);
  object.mesh.faces << 0, 1, 2;
  object.regions["top"] = object.mesh;
  object.bump = palpate::core::BumpTruth{Eigen::Vector3d(0.06, -0.04, 0.05), Eigen::Vector3d::UnitZ(), 0.015, 0.01};

  const Eigen::Isometry3d T = Eigen::Translation3d(0.1, 0.2, 0.3) * Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized());
  const palpate::core::GroundTruthObject world = palpate::core::placed(object, T);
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
