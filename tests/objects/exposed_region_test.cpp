// The `exposed` region every generator adds (add_exposed_region): the
// object's surface without the faces it stands on. A cup loses its outer
// bottom and keeps its inside, rim and outer wall; the table loses its bottom
// face only; the ground tolerance decides what lies on the ground.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <set>

#include "palpate/objects/object_catalog.hpp"

namespace palpate::objects {
namespace {

using FaceKey = std::array<double, 9>;

/// A face as its corners' coordinates, in winding order from the smallest corner.
FaceKey face_key(const core::TriangleMesh& mesh, Eigen::Index f) {
  std::array<std::array<double, 3>, 3> corners;
  for (int k = 0; k < 3; ++k)
    for (int c = 0; c < 3; ++c) corners[k][c] = mesh.vertices(mesh.faces(f, k), c);
  int first = 0;
  for (int k = 1; k < 3; ++k)
    if (corners[k] < corners[first]) first = k;
  FaceKey key;
  for (int k = 0; k < 3; ++k)
    for (int c = 0; c < 3; ++c) key[3 * k + c] = corners[(first + k) % 3][c];
  return key;
}

std::set<FaceKey> face_keys(const core::TriangleMesh& mesh) {
  std::set<FaceKey> keys;
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) keys.insert(face_key(mesh, f));
  return keys;
}

/// The faces of `mesh` that `region` does not hold.
core::TriangleMesh faces_not_in(const core::TriangleMesh& mesh, const core::TriangleMesh& region) {
  const std::set<FaceKey> kept = face_keys(region);
  std::vector<int> left;
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f)
    if (kept.count(face_key(mesh, f)) == 0) left.push_back(static_cast<int>(f));
  return core::submesh(mesh, Eigen::Map<const Eigen::VectorXi>(left.data(), static_cast<Eigen::Index>(left.size())));
}

/// Whether every face lies on z = 0 with its normal pointing down.
bool all_on_ground_facing_down(const core::TriangleMesh& mesh) {
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.faces(f, 0));
    const Eigen::Vector3d b = mesh.vertices.row(mesh.faces(f, 1));
    const Eigen::Vector3d c = mesh.vertices.row(mesh.faces(f, 2));
    if (a.z() != 0.0 || b.z() != 0.0 || c.z() != 0.0) return false;
    if (!((b - a).cross(c - a).normalized().z() < -0.999)) return false;
  }
  return true;
}

TEST(ExposedRegion, ACupLosesItsOuterBottomAndKeepsItsInsideRimAndOuterWall) {
  const GeneratedObject cup = generate_object("cup1");
  const CupParams params = cup_params(1);
  const core::TriangleMesh& mesh = cup.truth.mesh;
  ASSERT_TRUE(cup.truth.regions.count("exposed"));
  const core::TriangleMesh& exposed = cup.truth.regions.at("exposed");

  // What is left out is the base: a regular polygon of `segments` sides on the ground.
  const core::TriangleMesh removed = faces_not_in(mesh, exposed);
  ASSERT_GT(removed.num_faces(), 0);
  EXPECT_TRUE(all_on_ground_facing_down(removed));
  const double base_radius_m = params.rim_inner_diameter_m / 2.0 + params.wall_m;
  const double n = params.segments;
  const double base_area_m2 = n / 2.0 * base_radius_m * base_radius_m * std::sin(2.0 * std::numbers::pi / n);
  EXPECT_NEAR(core::surface_area(removed), base_area_m2, 1e-8);
  EXPECT_EQ(exposed.num_faces() + removed.num_faces(), mesh.num_faces());

  // The inside is all there, and so are the rim's top and the outer wall.
  EXPECT_TRUE(faces_not_in(cup.truth.regions.at("inside"), exposed).num_faces() == 0);
  EXPECT_EQ(exposed.vertices.col(2).maxCoeff(), mesh.vertices.col(2).maxCoeff());
  double outer_wall_m2 = 0.0;
  const Eigen::VectorXd areas = core::face_areas(exposed);
  for (Eigen::Index f = 0; f < exposed.num_faces(); ++f) {
    bool on_wall = true;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d p = exposed.vertices.row(exposed.faces(f, k));
      on_wall = on_wall && std::hypot(p.x(), p.y()) > base_radius_m - 1e-6;
    }
    if (on_wall) outer_wall_m2 += areas[f];
  }
  const double wall_height_m = params.bottom_m + params.depth_m - params.wall_m / 2.0;  // up to the rim's half circle
  const double perimeter_m = 2.0 * n * base_radius_m * std::sin(std::numbers::pi / n);
  EXPECT_NEAR(outer_wall_m2, perimeter_m * wall_height_m, 1e-6);
  EXPECT_FALSE(cup.region_descriptions.at("exposed").empty());
}

TEST(ExposedRegion, TheTableLosesOnlyItsBottomFace) {
  const GeneratedObject table = generate_object("table-bump");
  const core::TriangleMesh& mesh = table.truth.mesh;
  const core::TriangleMesh& exposed = table.truth.regions.at("exposed");
  const core::TriangleMesh removed = faces_not_in(mesh, exposed);
  EXPECT_TRUE(all_on_ground_facing_down(removed));
  const double side_m = table_bump_params().top_size_m;
  EXPECT_NEAR(core::surface_area(removed), side_m * side_m, 1e-8);
  EXPECT_NEAR(core::surface_area(exposed), core::surface_area(mesh) - side_m * side_m, 1e-8);
  EXPECT_TRUE(faces_not_in(table.truth.regions.at("top"), exposed).num_faces() == 0);
  EXPECT_EQ(exposed.vertices.col(2).minCoeff(), 0.0);  // the sides still reach the ground
}

/// A unit cube standing `lift_m` above the ground, outward faces.
GeneratedObject cube_at(double lift_m) {
  GeneratedObject object;
  core::TriangleMesh& mesh = object.truth.mesh;
  mesh.vertices.resize(8, 3);
  for (int i = 0; i < 8; ++i) mesh.vertices.row(i) << (i & 1), (i >> 1 & 1), (i >> 2 & 1) + lift_m;
  mesh.faces.resize(12, 3);
  mesh.faces << 0, 2, 1, 1, 2, 3,  // bottom (z = lift), facing down
      4, 5, 6, 5, 7, 6,            // top
      0, 1, 4, 1, 5, 4, 2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5;
  return object;
}

TEST(ExposedRegion, AFaceIsOnTheGroundWithinTheToleranceAndOnlyFacingDown) {
  GeneratedObject on_ground = cube_at(0.5 * kGroundTolerance_m);
  add_exposed_region(on_ground);
  EXPECT_EQ(on_ground.truth.regions.at("exposed").num_faces(), 10);
  EXPECT_NE(on_ground.region_descriptions.at("exposed").find("2 faces"), std::string::npos);

  GeneratedObject lifted = cube_at(2.0 * kGroundTolerance_m);
  add_exposed_region(lifted);
  EXPECT_EQ(lifted.truth.regions.at("exposed").num_faces(), 12);

  // The same cube upside down in its winding: its bottom faces point up and are kept.
  GeneratedObject inverted = cube_at(0.0);
  inverted.truth.mesh.faces.col(1).swap(inverted.truth.mesh.faces.col(2));
  add_exposed_region(inverted);
  EXPECT_EQ(inverted.truth.regions.at("exposed").num_faces(), 12);
}

}  // namespace
}  // namespace palpate::objects
