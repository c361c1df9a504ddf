#pragma once
// Closed, outward-oriented meshes of the simple solids the objects are built
// from, before boolean operations fuse them.

#include <Eigen/Core>
#include <vector>

#include "palpate/core/triangle_mesh.hpp"

namespace palpate::objects {

/// Axis-aligned box [min, max] (m) as 12 triangles: the pieces of boolean
/// operations, whose result is remeshed anyway. Few, long edges also keep
/// clear of near-coincidences with the other solid's vertices.
[[nodiscard]] core::TriangleMesh box_mesh(const Eigen::Vector3d& min_m, const Eigen::Vector3d& max_m);

/// Geodesic sphere: an icosahedron with a vertex at each pole (z = c ± r),
/// each face split into n² triangles (n the smallest giving edges no longer
/// than about `max_edge_m`), vertices projected onto the sphere.
[[nodiscard]] core::TriangleMesh geodesic_sphere(const Eigen::Vector3d& center_m, double radius_m,
                                                 double max_edge_m);

/// The prism swept by the polygon `outline_uv` (counter-clockwise seen from
/// +w) through the `levels_w` (increasing, at least two): in the prism's own
/// frame (u, v, w), a ring of outline vertices per level, quads between rings,
/// and the two caps triangulated over the outline with the given interior
/// points (see triangulate_polygon). Rows of `vertices`: ring by ring (level
/// order, outline order), then the bottom cap's interior points, then the
/// top's. `face_part`: 0 bottom cap, 1 side, 2 top cap.
struct Prism {
  core::TriangleMesh mesh;
  Eigen::VectorXi face_part;
};
[[nodiscard]] Prism prism_mesh(const std::vector<Eigen::Vector2d>& outline_uv, const std::vector<double>& levels_w,
                               const std::vector<Eigen::Vector2d>& bottom_interior_uv,
                               const std::vector<Eigen::Vector2d>& top_interior_uv);

/// Torus around the axis through `center_m` along `axis` (unit), of centre-line
/// radius `ring_radius_m` and section radius `tube_radius_m` < ring radius,
/// with `ring_segments` × `tube_segments` quads split in two.
[[nodiscard]] core::TriangleMesh torus_mesh(const Eigen::Vector3d& center_m, const Eigen::Vector3d& axis,
                                            double ring_radius_m, double tube_radius_m, int ring_segments,
                                            int tube_segments);

/// Levels from `from` to `to` in equal steps no longer than `max_step`, both ends included.
[[nodiscard]] std::vector<double> even_levels(double from, double to, double max_step);


}  // namespace palpate::objects
