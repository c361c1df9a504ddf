#include "palpate/core/ground_truth.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "support/test_meshes.hpp"
#include "palpate/core/input_error.hpp"
#include "palpate/core/mesh_io.hpp"
#include "support/scratch_dir.hpp"

namespace palpate::core {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;

/// A temporary directory holding an object mesh (a plane) and a region mesh (half of it).
class GroundTruthFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::fresh_test_dir();
    object_mesh_ = testing::plane_grid(0.2, 0.2, 4);
    Eigen::VectorXi half(16);
    for (int f = 0; f < 16; ++f) half[f] = f;
    region_mesh_ = core::submesh(object_mesh_, half);
    core::write_mesh(object_mesh_, dir_ / "table.ply");
    core::write_mesh(region_mesh_, dir_ / "table.top.ply");
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write_yaml(const std::string& text) const {
    const fs::path path = dir_ / "table.yaml";
    std::ofstream(path) << text;
    return path;
  }

  /// Message of the InputError that loading `text` throws ("" when none).
  std::string load_error(const std::string& text) const {
    try {
      static_cast<void>(core::load_ground_truth(write_yaml(text)));
    } catch (const core::InputError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
  core::TriangleMesh object_mesh_;
  core::TriangleMesh region_mesh_;
};

constexpr const char* kGoodYaml = R"(name: table
description: a square table
units: m
mesh: table.ply
frame: z up
regions:
  top:
    mesh: table.top.ply
    description: half of the top
bump:
  center: [0.1, 0.1, 0]
  radius: 0.015
  height: 0.01
  plane_normal: [0, 0, 1]
)";

TEST_F(GroundTruthFiles, LoadsAGoodFile) {
  const core::GroundTruthObject object = core::load_ground_truth(write_yaml(kGoodYaml));
  EXPECT_EQ(object.name, "table");
  EXPECT_EQ(object.mesh.num_faces(), object_mesh_.num_faces());
  ASSERT_EQ(object.regions.count("top"), 1U);
  EXPECT_EQ(core::region_mesh(object, "top").num_faces(), 16);
  EXPECT_EQ(core::region_mesh(object, "all").num_faces(), 32);
  ASSERT_TRUE(object.bump.has_value());
  EXPECT_DOUBLE_EQ(object.bump->radius_m, 0.015);
  EXPECT_DOUBLE_EQ(object.bump->height_m, 0.01);
  EXPECT_TRUE(object.bump->center.isApprox(Eigen::Vector3d(0.1, 0.1, 0.0)));
}

TEST_F(GroundTruthFiles, BareMeshHasOnlyTheWholeRegion) {
  const core::GroundTruthObject object = core::load_ground_truth(dir_ / "table.ply");
  EXPECT_EQ(object.name, "table");
  EXPECT_TRUE(object.regions.empty());
  EXPECT_EQ(core::region_mesh(object, "all").num_faces(), 32);
  EXPECT_THROW(static_cast<void>(core::region_mesh(object, "top")), core::InputError);
}

TEST_F(GroundTruthFiles, UnknownKeyNamesFileLineAndKey) {
  const std::string message = load_error("name: table\nunits: m\nmesh: table.ply\ncolour: red\n");
  EXPECT_THAT(message, AllOf(HasSubstr("table.yaml:4:"), HasSubstr("colour"), HasSubstr("unknown key")));
}

TEST_F(GroundTruthFiles, UnknownNestedKeyNamesItsPath) {
  const std::string message =
      load_error("name: table\nunits: m\nmesh: table.ply\nregions:\n  top:\n    mesh: table.top.ply\n    area: 1\n");
  EXPECT_THAT(message, AllOf(HasSubstr("table.yaml:7:"), HasSubstr("regions.top.area")));
}

TEST_F(GroundTruthFiles, WrongTypeNamesFileLineAndKey) {
  const std::string message = load_error(
      "name: table\nunits: m\nmesh: table.ply\nbump:\n  center: [0, 0, 0]\n  radius: wide\n  height: 0.01\n");
  EXPECT_THAT(message, AllOf(HasSubstr("table.yaml:6:"), HasSubstr("bump.radius"), HasSubstr("number")));
  const std::string vector_message = load_error(
      "name: table\nunits: m\nmesh: table.ply\nbump:\n  center: [0, 0]\n  radius: 0.01\n  height: 0.01\n");
  EXPECT_THAT(vector_message, AllOf(HasSubstr("table.yaml:5:"), HasSubstr("bump.center")));
}

TEST_F(GroundTruthFiles, MissingKeyIsNamed) {
  const std::string message = load_error("name: table\nunits: m\n");
  EXPECT_THAT(message, AllOf(HasSubstr("table.yaml:"), HasSubstr("mesh"), HasSubstr("missing")));
}

TEST_F(GroundTruthFiles, UnitsOtherThanMetresAreRejected) {
  const std::string message = load_error("name: table\nunits: mm\nmesh: table.ply\n");
  EXPECT_THAT(message, AllOf(HasSubstr("table.yaml:2:"), HasSubstr("units"), HasSubstr("metres")));
}

TEST_F(GroundTruthFiles, MeshThatDoesNotLoadIsNamedWithItsKey) {
  const std::string message = load_error("name: table\nunits: m\nmesh: nowhere.ply\n");
  EXPECT_THAT(message, AllOf(HasSubstr("table.yaml:3:"), HasSubstr("mesh:"), HasSubstr("nowhere.ply")));
}

TEST_F(GroundTruthFiles, MalformedYamlNamesTheLine) {
  const std::string message = load_error("name: table\nunits: [m\nmesh: table.ply\n");
  EXPECT_THAT(message, AllOf(HasSubstr("table.yaml:"), HasSubstr("YAML")));
}

TEST_F(GroundTruthFiles, UnknownRegionListsTheRegions) {
  const core::GroundTruthObject object = core::load_ground_truth(write_yaml(kGoodYaml));
  try {
    static_cast<void>(core::region_mesh(object, "inside"));
    FAIL() << "no InputError";
  } catch (const core::InputError& e) {
    EXPECT_THAT(std::string(e.what()),
                AllOf(HasSubstr("table.yaml"), HasSubstr("'inside'"), HasSubstr("all"), HasSubstr("top")));
  }
}

TEST_F(GroundTruthFiles, MissingFileIsNamed) {
  EXPECT_THROW(static_cast<void>(core::load_ground_truth(dir_ / "absent.yaml")), core::InputError);
}

TEST_F(GroundTruthFiles, WriteThenLoadRoundTrips) {
  core::GroundTruthObject object;
  object.name = "table";
  object.mesh = object_mesh_;
  object.regions["top"] = region_mesh_;
  object.bump = core::BumpTruth{Eigen::Vector3d(0.1, 0.05, 0.0), Eigen::Vector3d(0.0, 0.6, 0.8), 0.015, 0.0123456789};
  const fs::path yaml = dir_ / "written.yaml";
  core::write_ground_truth_metadata(object, {{"", "table.ply"}, {"top", "table.top.ply"}}, "a table: square", "z up",
                              {{"top", "half of the top"}}, yaml);

  const core::GroundTruthObject loaded = core::load_ground_truth(yaml);
  EXPECT_EQ(loaded.name, object.name);
  EXPECT_EQ(loaded.source, yaml);
  EXPECT_TRUE(loaded.mesh.vertices.isApprox(object.mesh.vertices, 1e-6));
  ASSERT_EQ(loaded.regions.count("top"), 1U);
  EXPECT_EQ(loaded.regions.at("top").num_faces(), region_mesh_.num_faces());
  ASSERT_TRUE(loaded.bump.has_value());
  EXPECT_EQ(loaded.bump->center, object.bump->center);
  EXPECT_EQ(loaded.bump->plane_normal, object.bump->plane_normal);
  EXPECT_EQ(loaded.bump->radius_m, object.bump->radius_m);
  EXPECT_EQ(loaded.bump->height_m, object.bump->height_m);
}

}  // namespace
}  // namespace palpate::core
