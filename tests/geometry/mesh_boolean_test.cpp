#include "palpate/geometry/mesh_boolean.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "palpate/geometry/mesh_validity.hpp"

namespace palpate::geometry {
namespace {

/// Axis-aligned box [lo, hi] as 12 outward triangles.
core::TriangleMesh box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  core::TriangleMesh mesh;
  mesh.vertices.resize(8, 3);
  for (int i = 0; i < 8; ++i) {
    mesh.vertices.row(i) << ((i & 1) ? hi.x() : lo.x()), ((i & 2) ? hi.y() : lo.y()), ((i & 4) ? hi.z() : lo.z());
  }
  mesh.faces.resize(12, 3);
  mesh.faces << 0, 2, 1, 1, 2, 3,  // z = lo
      4, 5, 6, 5, 7, 6,            // z = hi
      0, 1, 4, 1, 5, 4,            // y = lo
      2, 6, 3, 3, 6, 7,            // y = hi
      0, 4, 2, 2, 4, 6,            // x = lo
      1, 3, 5, 3, 7, 5;            // x = hi
  return mesh;
}

double volume(const core::TriangleMesh& mesh) {
  const geometry::MeshValidity validity = geometry::check_mesh_validity(mesh);
  EXPECT_TRUE(validity.watertight()) << validity.first_failure();
  return validity.volume_m3;
}

TEST(MeshBoolean, BoxHelperIsASolid) { EXPECT_DOUBLE_EQ(volume(box({0, 0, 0}, {1, 2, 3})), 6.0); }

TEST(MeshBoolean, UnionOfOverlappingBoxesHasTheInclusionExclusionVolume) {
  // 1 + 1 − overlap 0.5·0.5·0.5.
  const core::TriangleMesh united = geometry::mesh_union({box({0, 0, 0}, {1, 1, 1}), box({0.5, 0.5, 0.5}, {1.5, 1.5, 1.5})});
  EXPECT_NEAR(volume(united), 2.0 - 0.125, 1e-12);
  EXPECT_EQ(geometry::check_mesh_validity(united).connected_components, 1u);
}

TEST(MeshBoolean, UnionOfThreeSolidsIsOneSurface) {
  // Binary fractions: every coordinate and intersection is exact in double.
  const core::TriangleMesh united = geometry::mesh_union({box({0, 0, 0}, {1, 1, 1}), box({0.875, 0.25, 0.25}, {2, 0.75, 0.75}),
                                                box({1.875, 0.125, 0.375}, {2.5, 0.625, 1.5})});
  const double expected = 1.0 + 1.125 * 0.25 + 0.625 * 0.5 * 1.125 - 0.125 * 0.25 - 0.125 * 0.375 * 0.375;
  EXPECT_NEAR(volume(united), expected, 1e-12);
  EXPECT_EQ(geometry::check_mesh_validity(united).connected_components, 1u);
}

TEST(MeshBoolean, RefusesAResultThatRoundingBreaks) {
  // In decimal 0.2 + 0.8 = 1, so the second box's edge y = 0.2, z = 0.8 would
  // cross the first box's face diagonal y + z = 1 on x = 1; in double it misses
  // by 1e-17, and the exact union has two vertices that round to one point.
  EXPECT_THROW(static_cast<void>(geometry::mesh_union({box({0, 0, 0}, {1, 1, 1}), box({0.9, 0.2, 0.2}, {2, 0.8, 0.8})})),
               std::runtime_error);
}

TEST(MeshBoolean, DisjointUnionKeepsBothComponents) {
  const core::TriangleMesh united = geometry::mesh_union({box({0, 0, 0}, {1, 1, 1}), box({2, 0, 0}, {3, 1, 1})});
  EXPECT_NEAR(volume(united), 2.0, 1e-12);
  EXPECT_EQ(geometry::check_mesh_validity(united).connected_components, 2u);
}

TEST(MeshBoolean, DifferenceCutsAPocket) {
  // A pocket 0.5 × 0.5 × 0.25 cut from the top of the unit cube, open at the top.
  const core::TriangleMesh cut =
      geometry::mesh_difference(box({0, 0, 0}, {1, 1, 1}), box({0.25, 0.25, 0.75}, {0.75, 0.75, 1.5}));
  EXPECT_NEAR(volume(cut), 1.0 - 0.5 * 0.5 * 0.25, 1e-12);
  EXPECT_EQ(cut.vertices.col(2).maxCoeff(), 1.0);
}

TEST(MeshBoolean, SameInputsGiveTheSameMesh) {
  const core::TriangleMesh a = box({0, 0, 0}, {1, 1, 1});
  const core::TriangleMesh b = box({0.3, -0.2, 0.4}, {0.7, 1.3, 0.6});
  const core::TriangleMesh first = geometry::mesh_union({a, b});
  const core::TriangleMesh second = geometry::mesh_union({a, b});
  EXPECT_EQ(first.vertices, second.vertices);
  EXPECT_EQ(first.faces, second.faces);
}

TEST(MeshBoolean, RejectsInputsThatAreNotSolids) {
  core::TriangleMesh open = box({0, 0, 0}, {1, 1, 1});
  open.faces.conservativeResize(11, 3);
  EXPECT_THROW(static_cast<void>(geometry::mesh_union({box({0, 0, 0}, {1, 1, 1}), open})), std::invalid_argument);
  EXPECT_THROW(static_cast<void>(geometry::mesh_difference(open, box({0, 0, 0}, {1, 1, 1}))), std::invalid_argument);
  EXPECT_THROW(static_cast<void>(geometry::mesh_union({})), std::invalid_argument);
}

}  // namespace
}  // namespace palpate::geometry
