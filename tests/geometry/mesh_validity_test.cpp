#include "palpate/geometry/mesh_validity.hpp"

#include <gtest/gtest.h>

namespace palpate::geometry {
namespace {

/// The tetrahedron (0,0,0), (1,0,0), (0,1,0), (0,0,1) shifted by `offset`,
/// outward winding; volume 1/6.
core::TriangleMesh tetrahedron(const Eigen::Vector3d& offset = Eigen::Vector3d::Zero()) {
  core::TriangleMesh mesh;
  mesh.vertices.resize(4, 3);
  mesh.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  mesh.vertices.rowwise() += offset.transpose();
  mesh.faces.resize(4, 3);
  mesh.faces << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  return mesh;
}

/// Both meshes in one, without welding.
core::TriangleMesh both(core::TriangleMesh a, const core::TriangleMesh& b) {
  core::append(a, b);
  return a;
}

TEST(MeshValidity, TetrahedronIsWatertightWithItsVolume) {
  const geometry::MeshValidity validity = geometry::check_mesh_validity(tetrahedron());
  EXPECT_TRUE(validity.watertight()) << validity.first_failure();
  EXPECT_NEAR(validity.volume_m3, 1.0 / 6.0, 1e-15);
  EXPECT_EQ(validity.connected_components, 1u);
  EXPECT_EQ(validity.first_failure(), "");
}

TEST(MeshValidity, InwardWindingIsNotOutwardOriented) {
  core::TriangleMesh mesh = tetrahedron();
  mesh.faces.col(1).swap(mesh.faces.col(2));
  const geometry::MeshValidity validity = geometry::check_mesh_validity(mesh);
  EXPECT_TRUE(validity.closed);
  EXPECT_FALSE(validity.outward_oriented);
  EXPECT_NEAR(validity.volume_m3, -1.0 / 6.0, 1e-15);
  EXPECT_FALSE(validity.watertight());
  EXPECT_EQ(validity.first_failure(), "normals point inward");
}

TEST(MeshValidity, MissingFaceIsNotClosed) {
  core::TriangleMesh mesh = tetrahedron();
  mesh.faces.conservativeResize(3, 3);
  const geometry::MeshValidity validity = geometry::check_mesh_validity(mesh);
  EXPECT_TRUE(validity.oriented_manifold);
  EXPECT_FALSE(validity.closed);
  EXPECT_FALSE(validity.watertight());
}

TEST(MeshValidity, OneFlippedFaceIsNotAnOrientedManifold) {
  core::TriangleMesh mesh = tetrahedron();
  std::swap(mesh.faces(3, 1), mesh.faces(3, 2));
  EXPECT_FALSE(geometry::check_mesh_validity(mesh).oriented_manifold);
}

TEST(MeshValidity, TetrahedraSharingOnlyAVertexArePinched) {
  // The second tetrahedron is the first reflected through the origin (winding
  // reversed to stay outward), sharing vertex 0 and nothing else.
  core::TriangleMesh mesh = tetrahedron();
  const core::TriangleMesh single = mesh;
  mesh.vertices.conservativeResize(7, 3);
  mesh.vertices.bottomRows(3) = -single.vertices.bottomRows(3);
  mesh.faces.conservativeResize(8, 3);
  const auto reflected = [](int v) { return v == 0 ? 0 : v + 3; };
  for (Eigen::Index f = 0; f < 4; ++f) {
    mesh.faces.row(4 + f) << reflected(single.faces(f, 0)), reflected(single.faces(f, 2)),
        reflected(single.faces(f, 1));
  }
  EXPECT_FALSE(geometry::check_mesh_validity(mesh).oriented_manifold);
}

TEST(MeshValidity, OverlappingSoupSelfIntersects) {
  const geometry::MeshValidity validity = geometry::check_mesh_validity(both(tetrahedron(), tetrahedron({0.2, 0.2, 0.2})));
  EXPECT_TRUE(validity.oriented_manifold);
  EXPECT_TRUE(validity.closed);
  EXPECT_FALSE(validity.self_intersection_free);
  EXPECT_EQ(validity.connected_components, 2u);
  EXPECT_FALSE(validity.watertight());
}

TEST(MeshValidity, DisjointSolidsAreWatertightWithTwoComponents) {
  const geometry::MeshValidity validity = geometry::check_mesh_validity(both(tetrahedron(), tetrahedron({3, 0, 0})));
  EXPECT_TRUE(validity.watertight()) << validity.first_failure();
  EXPECT_EQ(validity.connected_components, 2u);
  EXPECT_NEAR(validity.volume_m3, 2.0 / 6.0, 1e-15);
}

TEST(MeshValidity, ZeroAreaFaceCountsAsAnIntersection) {
  core::TriangleMesh mesh = tetrahedron();
  mesh.vertices.row(3) << 0.5, 0.5, 0.0;  // the apex drops into the base plane, onto the hypotenuse
  EXPECT_FALSE(geometry::check_mesh_validity(mesh).self_intersection_free);
}

TEST(MeshValidity, EmptyMeshIsNothing) {
  const geometry::MeshValidity validity = geometry::check_mesh_validity(core::TriangleMesh{});
  EXPECT_FALSE(validity.oriented_manifold);
  EXPECT_FALSE(validity.watertight());
}

}  // namespace
}  // namespace palpate::geometry
