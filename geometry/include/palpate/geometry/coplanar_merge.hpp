#pragma once
// Fewer triangles for the same surface: the collision copy of a static mesh.
// Bullet's narrowphase tests every triangle under a link one by one, so a
// flat wall triangulated in 3 mm cells costs a box link hundreds of tests per
// step where two would describe the same plane.

#include "palpate/core/triangle_mesh.hpp"

namespace palpate::geometry {

/// The same surface as `mesh` with each planar patch retriangulated from its
/// outline. A patch is a set of edge-connected faces (across edges shared by
/// exactly two consistently wound faces) whose vertices lie within 1 nm of
/// one plane and whose normals agree; a patch whose boundary is one simple
/// loop becomes an ear-clipped triangulation of that loop, without the loop's
/// vertices that lie on a straight edge of every patch using them (so that no
/// vertex of a neighbour lies inside a new edge). Patches with holes, with a
/// boundary that touches itself, or whose new triangulation would not have
/// their area to 1e-9 keep their faces. Vertices equal in all coordinates are
/// merged first; unused vertices are dropped. Winding is kept. Scanned
/// (noisy) surfaces have no planar patches and come back unchanged but for
/// the vertex merge.
[[nodiscard]] core::TriangleMesh merge_coplanar_faces(const core::TriangleMesh& mesh);

}  // namespace palpate::geometry
