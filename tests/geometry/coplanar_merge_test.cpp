// merge_coplanar_faces keeps the surface (area, every point of either mesh on
// the other, the side the normals face) and only ever removes triangles.

#include "palpate/geometry/coplanar_merge.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <utility>
#include <vector>

#include "palpate/core/mesh_io.hpp"
#include "support/test_meshes.hpp"

namespace palpate::geometry {
namespace {

Eigen::Vector3d corner(const core::TriangleMesh& mesh, Eigen::Index f, int c) {
  return mesh.vertices.row(mesh.faces(f, c)).transpose();
}

/// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denominator = 1.0 / (va + vb + vc);
  return a + ab * (vb * denominator) + ac * (vc * denominator);
}

/// Distance from p to the mesh (faces with bounding boxes `boxes`), m, and
/// the unit normal of the nearest face.
std::pair<double, Eigen::Vector3d> nearest_face(const core::TriangleMesh& mesh,
                                                const std::vector<Eigen::AlignedBox3d>& boxes, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    if (boxes[static_cast<std::size_t>(f)].squaredExteriorDistance(p) > best * best) continue;
    const Eigen::Vector3d a = corner(mesh, f, 0), b = corner(mesh, f, 1), c = corner(mesh, f, 2);
    const double d = (closest_on_triangle(p, a, b, c) - p).norm();
    if (d < best) {
      best = d;
      normal = (b - a).cross(c - a).normalized();
    }
  }
  return {best, normal};
}

/// Asserts that every sample point of `from` (inside each face, off its
/// edges) lies on `to` with the same facing.
void expect_on_surface(const core::TriangleMesh& from, const core::TriangleMesh& to) {
  std::vector<Eigen::AlignedBox3d> boxes;
  for (Eigen::Index f = 0; f < to.num_faces(); ++f) {
    Eigen::AlignedBox3d& box = boxes.emplace_back(corner(to, f, 0));
    box.extend(corner(to, f, 1));
    box.extend(corner(to, f, 2));
  }
  const std::vector<Eigen::Vector3d> barycentric = {{1.0 / 3, 1.0 / 3, 1.0 / 3}, {0.8, 0.1, 0.1}, {0.15, 0.7, 0.15}};
  for (Eigen::Index f = 0; f < from.num_faces(); ++f) {
    const Eigen::Vector3d a = corner(from, f, 0), b = corner(from, f, 1), c = corner(from, f, 2);
    const Eigen::Vector3d normal = (b - a).cross(c - a).normalized();
    for (const Eigen::Vector3d& w : barycentric) {
      const auto [distance, to_normal] = nearest_face(to, boxes, w[0] * a + w[1] * b + w[2] * c);
      ASSERT_LE(distance, 1e-12) << "face " << f;
      ASSERT_GT(to_normal.dot(normal), 1.0 - 1e-9) << "face " << f;
    }
  }
}

/// Asserts that no vertex lies inside an edge (a T-junction: the faces on
/// either side of that edge would not share it).
void expect_no_t_junctions(const core::TriangleMesh& mesh) {
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f)
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3d a = corner(mesh, f, c), b = corner(mesh, f, (c + 1) % 3);
      for (Eigen::Index v = 0; v < mesh.num_vertices(); ++v) {
        const Eigen::Vector3d p = mesh.vertices.row(v).transpose();
        const double t = (p - a).dot(b - a) / (b - a).squaredNorm();
        ASSERT_FALSE(t > 1e-9 && t < 1 - 1e-9 && (a + t * (b - a) - p).norm() < 1e-12)
            << "vertex " << v << " inside an edge of face " << f;
      }
    }
}

void expect_same_surface(const core::TriangleMesh& original, const core::TriangleMesh& merged) {
  EXPECT_NEAR(core::face_areas(merged).sum(), core::face_areas(original).sum(), 1e-12);
  expect_on_surface(original, merged);
  expect_on_surface(merged, original);
  expect_no_t_junctions(merged);
}

core::TriangleMesh transformed(core::TriangleMesh mesh, const Eigen::Isometry3d& T) {
  for (Eigen::Index v = 0; v < mesh.num_vertices(); ++v)
    mesh.vertices.row(v) = (T * Eigen::Vector3d(mesh.vertices.row(v).transpose())).transpose();
  return mesh;
}

core::TriangleMesh concatenated(const std::vector<core::TriangleMesh>& parts) {
  core::TriangleMesh out;
  out.vertices.resize(0, 3);
  out.faces.resize(0, 3);
  for (const core::TriangleMesh& part : parts) {
    const Eigen::Index v0 = out.num_vertices(), f0 = out.num_faces();
    out.vertices.conservativeResize(v0 + part.num_vertices(), 3);
    out.vertices.bottomRows(part.num_vertices()) = part.vertices;
    out.faces.conservativeResize(f0 + part.num_faces(), 3);
    out.faces.bottomRows(part.num_faces()) = part.faces.array() + static_cast<int>(v0);
  }
  return out;
}

/// The faces of `mesh` for which keep(centroid) holds.
template <class Keep>
core::TriangleMesh filtered(const core::TriangleMesh& mesh, Keep keep) {
  core::TriangleMesh out = mesh;
  Eigen::Index kept = 0;
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f)
    if (keep(Eigen::Vector3d((corner(mesh, f, 0) + corner(mesh, f, 1) + corner(mesh, f, 2)) / 3.0)))
      out.faces.row(kept++) = mesh.faces.row(f);
  out.faces.conservativeResize(kept, 3);
  return out;
}

TEST(CoplanarMerge, OpenBoxOfSeparateGridsBecomesTwoTrianglesPerSide) {
  // An open cube of side 0.1 m, inside facing, each side its own 12×12 grid
  // (seams with duplicate vertices, as a generator writes them).
  // Quarter turns as exact signed permutations, so that the seams match to the bit.
  const core::TriangleMesh side = transformed(testing::flat_square(0.1, 12), Eigen::Isometry3d(Eigen::Translation3d(0, 0, -0.05)));
  Eigen::Isometry3d quarter_x = Eigen::Isometry3d::Identity(), quarter_z = Eigen::Isometry3d::Identity();
  quarter_x.linear() << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  quarter_z.linear() << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  std::vector<core::TriangleMesh> sides = {side};
  Eigen::Isometry3d T = quarter_x;
  for (int k = 0; k < 4; ++k, T = quarter_z * T) sides.push_back(transformed(side, T));
  const core::TriangleMesh box = concatenated(sides);
  const core::TriangleMesh merged = geometry::merge_coplanar_faces(box);
  EXPECT_EQ(merged.num_faces(), 10);
  EXPECT_EQ(merged.num_vertices(), 8);
  expect_same_surface(box, merged);
}

TEST(CoplanarMerge, NonConvexFlatOutlineIsClippedInsideIt) {
  // An L: the square without its +x +y quarter.
  const core::TriangleMesh square = testing::flat_square(0.08, 8);
  const core::TriangleMesh l_shape = filtered(square, [](const Eigen::Vector3d& c) { return c.x() < 0 || c.y() < 0; });
  const core::TriangleMesh merged = geometry::merge_coplanar_faces(l_shape);
  EXPECT_EQ(merged.num_faces(), 4);  // six corners
  expect_same_surface(l_shape, merged);
}

TEST(CoplanarMerge, FlatRingWithAHoleKeepsItsFaces) {
  const core::TriangleMesh square = testing::flat_square(0.08, 8);
  const core::TriangleMesh ring =
      filtered(square, [](const Eigen::Vector3d& c) { return std::max(std::abs(c.x()), std::abs(c.y())) > 0.02; });
  const core::TriangleMesh merged = geometry::merge_coplanar_faces(ring);
  EXPECT_EQ(merged.num_faces(), ring.num_faces());
  expect_same_surface(ring, merged);
}

TEST(CoplanarMerge, CurvedSurfaceComesBackUnchanged) {
  core::TriangleMesh bowl = testing::flat_square(0.08, 10);
  for (Eigen::Index v = 0; v < bowl.num_vertices(); ++v)
    bowl.vertices(v, 2) = 5.0 * (bowl.vertices(v, 0) * bowl.vertices(v, 0) + bowl.vertices(v, 1) * bowl.vertices(v, 1));
  const core::TriangleMesh merged = geometry::merge_coplanar_faces(bowl);
  EXPECT_EQ(merged.num_faces(), bowl.num_faces());
  EXPECT_EQ(merged.num_vertices(), bowl.num_vertices());
  expect_same_surface(bowl, merged);
}

TEST(CoplanarMerge, FlatStripNextToACurvedOneKeepsTheSharedVertices) {
  // A flat half and a bent half sharing one row of vertices: the flat half
  // may not drop them, or the bent half's corners would sit inside its edges.
  core::TriangleMesh mesh = testing::flat_square(0.08, 8);
  for (Eigen::Index v = 0; v < mesh.num_vertices(); ++v)
    if (mesh.vertices(v, 0) > 0) mesh.vertices(v, 2) = 10.0 * mesh.vertices(v, 0) * mesh.vertices(v, 0) + 1e-4 * (v % 3);
  const core::TriangleMesh merged = geometry::merge_coplanar_faces(mesh);
  EXPECT_LT(merged.num_faces(), mesh.num_faces());
  expect_same_surface(mesh, merged);
}

/// Each triangle split into four at its edges' midpoints, shared by the
/// neighbours across each edge.
core::TriangleMesh subdivided(const core::TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> midpoint_of;
  std::vector<Eigen::Vector3d> vertices;
  for (Eigen::Index v = 0; v < mesh.num_vertices(); ++v) vertices.push_back(mesh.vertices.row(v).transpose());
  const auto midpoint = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    const auto [it, added] = midpoint_of.try_emplace({key.first, key.second}, static_cast<int>(vertices.size()));
    if (added) vertices.push_back(0.5 * (vertices[a] + vertices[b]));
    return it->second;
  };
  core::TriangleMesh out;
  out.faces.resize(4 * mesh.num_faces(), 3);
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    const int a = mesh.faces(f, 0), b = mesh.faces(f, 1), c = mesh.faces(f, 2);
    const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    out.faces.row(4 * f) << a, ab, ca;
    out.faces.row(4 * f + 1) << ab, b, bc;
    out.faces.row(4 * f + 2) << ca, bc, c;
    out.faces.row(4 * f + 3) << ab, bc, ca;
  }
  out.vertices.resize(static_cast<Eigen::Index>(vertices.size()), 3);
  for (std::size_t v = 0; v < vertices.size(); ++v) out.vertices.row(static_cast<Eigen::Index>(v)) = vertices[v].transpose();
  return out;
}

TEST(CoplanarMerge, FacettedCupKeepsItsSurface) {
  // The modelled cup's wall is a prism of planar facets, each a single
  // column of two triangles; split into a grid of cells, it merges back.
  const core::TriangleMesh cup = core::read_mesh(std::filesystem::path(PALPATE_DATA_DIR) / "objects/cup1.inside.ply");
  const core::TriangleMesh fine = subdivided(subdivided(cup));
  const core::TriangleMesh merged = geometry::merge_coplanar_faces(fine);
  std::printf("cup1.inside: %ld faces, split %ld, merged %ld\n", static_cast<long>(cup.num_faces()),
              static_cast<long>(fine.num_faces()), static_cast<long>(merged.num_faces()));
  EXPECT_LT(merged.num_faces(), fine.num_faces() / 4);
  expect_same_surface(fine, merged);
}

}  // namespace
}  // namespace palpate::geometry
