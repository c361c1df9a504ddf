#include "palpate/core/triangle_mesh.hpp"

#include <gtest/gtest.h>

namespace palpate::core {
namespace {

// Unit square in the z = 0 plane, two CCW triangles seen from +z.
TriangleMesh unit_square() {
  TriangleMesh mesh;
  mesh.vertices.resize(4, 3);
  mesh.vertices << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  mesh.faces.resize(2, 3);
  mesh.faces << 0, 1, 2, 0, 2, 3;
  return mesh;
}

TEST(TriangleMesh, AreaAndNormalsOfUnitSquare) {
  const TriangleMesh mesh = unit_square();
  EXPECT_DOUBLE_EQ(surface_area(mesh), 1.0);
  const Eigen::MatrixX3d normals = face_normals(mesh);
  EXPECT_TRUE(normals.row(0).isApprox(Eigen::RowVector3d(0, 0, 1)));
  EXPECT_TRUE(normals.row(1).isApprox(Eigen::RowVector3d(0, 0, 1)));
}

TEST(TriangleMesh, DefectsAreFound) {
  TriangleMesh mesh = unit_square();
  EXPECT_EQ(find_mesh_defect(mesh), "");
  mesh.faces(1, 2) = 7;
  EXPECT_NE(find_mesh_defect(mesh).find("face 1"), std::string::npos);
  mesh = unit_square();
  mesh.vertices(2, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(find_mesh_defect(mesh).find("vertex 2"), std::string::npos);
}

TEST(TriangleMesh, SubmeshKeepsOnlyUsedVertices) {
  const TriangleMesh mesh = unit_square();
  Eigen::VectorXi second(1);
  second << 1;
  const TriangleMesh part = submesh(mesh, second);
  EXPECT_EQ(part.num_faces(), 1);
  EXPECT_EQ(part.num_vertices(), 3);
  EXPECT_DOUBLE_EQ(surface_area(part), 0.5);
}

TEST(TriangleMesh, AppendRenumbersFaces) {
  TriangleMesh a = unit_square();
  TriangleMesh b = unit_square();
  b.vertices.col(2).array() += 1.0;
  append(a, b);
  EXPECT_EQ(a.num_vertices(), 8);
  EXPECT_EQ(a.num_faces(), 4);
  EXPECT_EQ(a.faces(2, 0), 4);
  EXPECT_EQ(find_mesh_defect(a), "");
  EXPECT_DOUBLE_EQ(surface_area(a), 2.0);
}

}  // namespace
}  // namespace palpate::core
