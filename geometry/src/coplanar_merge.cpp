#include "palpate/geometry/coplanar_merge.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace palpate::geometry {
namespace {

/// How far from a patch's plane (and from a straight edge) a vertex may lie, m.
constexpr double kDistanceTolerance_m = 1e-9;
/// 1 − cos of the largest angle between the normals of one patch.
constexpr double kNormalTolerance = 1e-12;
/// Longest outline ear clipping (cubic in it) is run on.
constexpr std::size_t kMaxOutline = 1000;

using Face = std::array<int, 3>;

std::uint64_t edge_key(int a, int b) {
  const auto [lo, hi] = std::minmax(a, b);
  return (static_cast<std::uint64_t>(lo) << 32) | static_cast<std::uint32_t>(hi);
}

double cross_2d(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Triangles (indices of `p`, counter-clockwise) of the simple polygon with
/// the counter-clockwise corners `p`, or nothing if ear clipping finds no ear.
std::optional<std::vector<Face>> ear_clip(const std::vector<Eigen::Vector2d>& p) {
  std::vector<int> outline(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) outline[i] = static_cast<int>(i);
  std::vector<Face> triangles;
  while (outline.size() > 3) {
    bool clipped = false;
    const std::size_t k = outline.size();
    for (std::size_t i = 0; i < k && !clipped; ++i) {
      const int a = outline[(i + k - 1) % k], b = outline[i], c = outline[(i + 1) % k];
      const Eigen::Vector2d ab = p[b] - p[a], bc = p[c] - p[b], ca = p[a] - p[c];
      // Strictly convex corners only: a straight corner is no ear.
      if (!(cross_2d(ab, bc) > 1e-12 * ab.norm() * bc.norm())) continue;
      const double tolerance = 1e-12 * (ab.squaredNorm() + bc.squaredNorm());
      bool empty = true;
      for (std::size_t j = 0; j < k && empty; ++j) {
        const int q = outline[j];
        if (q == a || q == b || q == c) continue;
        // Points on the ear's border count as inside: they would be T-junctions.
        empty = !(cross_2d(ab, p[q] - p[a]) >= -tolerance && cross_2d(bc, p[q] - p[b]) >= -tolerance &&
                  cross_2d(ca, p[q] - p[c]) >= -tolerance);
      }
      if (!empty) continue;
      triangles.push_back({a, b, c});
      outline.erase(outline.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    if (!clipped) return std::nullopt;
  }
  triangles.push_back({outline[0], outline[1], outline[2]});
  return triangles;
}

double area(const std::vector<Eigen::Vector3d>& points, const Face& f) {
  return 0.5 * (points[f[1]] - points[f[0]]).cross(points[f[2]] - points[f[0]]).norm();
}

/// The mesh with its vertices welded, and how its faces meet.
struct WeldedMesh {
  std::vector<Eigen::Vector3d> points;
  std::vector<Face> faces;
  std::vector<Eigen::Vector3d> normals;  ///< unit; zero for a degenerate face
  std::vector<bool> degenerate;
  std::unordered_map<std::uint64_t, std::vector<int>> edge_faces;  ///< by edge_key
  std::vector<std::vector<int>> vertex_faces;

  [[nodiscard]] bool has_directed_edge(int f, int a, int b) const {
    const Face& face = faces[static_cast<std::size_t>(f)];
    for (int c = 0; c < 3; ++c)
      if (face[c] == a && face[(c + 1) % 3] == b) return true;
    return false;
  }
};

/// Vertices equal in all coordinates become one, so that patches connect
/// across the seams of separately triangulated parts.
WeldedMesh weld(const core::TriangleMesh& mesh) {
  WeldedMesh welded_mesh;
  std::vector<Eigen::Vector3d>& points = welded_mesh.points;
  std::vector<int> welded(static_cast<std::size_t>(mesh.num_vertices()));
  std::map<std::array<double, 3>, int> index;
  for (Eigen::Index v = 0; v < mesh.num_vertices(); ++v) {
    const std::array<double, 3> key = {mesh.vertices(v, 0), mesh.vertices(v, 1), mesh.vertices(v, 2)};
    const auto [it, inserted] = index.try_emplace(key, static_cast<int>(points.size()));
    if (inserted) points.emplace_back(mesh.vertices.row(v).transpose());
    welded[static_cast<std::size_t>(v)] = it->second;
  }
  const int num_faces = static_cast<int>(mesh.num_faces());
  welded_mesh.faces.resize(static_cast<std::size_t>(num_faces));
  welded_mesh.normals.resize(welded_mesh.faces.size());
  welded_mesh.degenerate.resize(welded_mesh.faces.size());
  welded_mesh.vertex_faces.resize(points.size());
  for (int f = 0; f < num_faces; ++f) {
    Face& face = welded_mesh.faces[static_cast<std::size_t>(f)];
    for (int c = 0; c < 3; ++c) face[c] = welded[static_cast<std::size_t>(mesh.faces(f, c))];
    const Eigen::Vector3d e1 = points[face[1]] - points[face[0]], e2 = points[face[2]] - points[face[0]];
    const Eigen::Vector3d normal = e1.cross(e2);
    const bool degenerate = !(normal.norm() > 1e-12 * e1.norm() * e2.norm()) || face[0] == face[1] ||
                            face[1] == face[2] || face[2] == face[0];
    welded_mesh.degenerate[f] = degenerate;
    welded_mesh.normals[f] = degenerate ? Eigen::Vector3d::Zero() : Eigen::Vector3d(normal.normalized());
    for (int c = 0; c < 3; ++c) {
      welded_mesh.edge_faces[edge_key(face[c], face[(c + 1) % 3])].push_back(f);
      if (c == 0 || face[c] != face[c - 1]) welded_mesh.vertex_faces[face[c]].push_back(f);
    }
  }
  return welded_mesh;
}

/// Faces grouped into planar patches.
struct Patches {
  std::vector<int> patch_of;  ///< per face
  std::vector<std::vector<int>> faces;
  std::vector<Eigen::Vector3d> normals;
};

/// Patches grown from seeds across manifold, consistently wound edges to
/// faces on the seed's plane; a degenerate face is a patch of its own.
Patches grow_patches(const WeldedMesh& mesh) {
  Patches patches;
  const int num_faces = static_cast<int>(mesh.faces.size());
  patches.patch_of.assign(mesh.faces.size(), -1);
  std::vector<int>& patch_of = patches.patch_of;
  for (int seed = 0; seed < num_faces; ++seed) {
    if (patch_of[seed] >= 0) continue;
    const int patch = static_cast<int>(patches.faces.size());
    patches.faces.push_back({seed});
    patches.normals.push_back(mesh.normals[seed]);
    patch_of[seed] = patch;
    if (mesh.degenerate[seed]) continue;
    const Eigen::Vector3d& n = mesh.normals[seed];
    const double offset = n.dot(mesh.points[mesh.faces[seed][0]]);
    std::vector<int>& members = patches.faces[patch];
    for (std::size_t next = 0; next < members.size(); ++next) {
      const Face face = mesh.faces[static_cast<std::size_t>(members[next])];
      for (int c = 0; c < 3; ++c) {
        const int a = face[c], b = face[(c + 1) % 3];
        const std::vector<int>& sharing = mesh.edge_faces.at(edge_key(a, b));
        if (sharing.size() != 2) continue;
        const int g = sharing[0] == members[next] ? sharing[1] : sharing[0];
        if (patch_of[g] >= 0 || mesh.degenerate[g] || !mesh.has_directed_edge(g, b, a) ||
            mesh.normals[g].dot(n) < 1.0 - kNormalTolerance)
          continue;
        const Face& other = mesh.faces[static_cast<std::size_t>(g)];
        if (std::any_of(other.begin(), other.end(),
                        [&](int v) { return std::abs(n.dot(mesh.points[v]) - offset) > kDistanceTolerance_m; }))
          continue;
        patch_of[g] = patch;
        members.push_back(g);
      }
    }
  }
  return patches;
}

/// A patch's boundary as one simple loop of vertices, and the loop's vertices
/// that lie on a straight stretch of it.
struct Outline {
  std::vector<int> loop;  ///< empty: the patch keeps its faces
  std::unordered_set<int> straight;
};

/// The outline of a patch of two faces or more, if its boundary is one simple
/// loop of at most kMaxOutline vertices.
Outline trace_outline(const WeldedMesh& mesh, const Patches& patches, int patch) {
  Outline outline;
  const std::vector<int>& members = patches.faces[static_cast<std::size_t>(patch)];
  if (members.size() < 2) return outline;
  std::unordered_map<int, int> next_vertex;
  bool simple = true;
  std::size_t boundary_edges = 0;
  for (int f : members) {
    const Face& face = mesh.faces[static_cast<std::size_t>(f)];
    for (int c = 0; c < 3 && simple; ++c) {
      const int a = face[c], b = face[(c + 1) % 3];
      const std::vector<int>& sharing = mesh.edge_faces.at(edge_key(a, b));
      const bool interior =
          sharing.size() == 2 && patches.patch_of[sharing[0]] == patch && patches.patch_of[sharing[1]] == patch;
      if (interior) continue;
      simple = next_vertex.emplace(a, b).second;
      ++boundary_edges;
    }
  }
  if (!simple || boundary_edges < 3) return outline;
  std::vector<int> loop;
  int v = next_vertex.begin()->first;
  do {
    loop.push_back(v);
    const auto it = next_vertex.find(v);
    if (it == next_vertex.end() || loop.size() > boundary_edges) break;
    v = it->second;
  } while (v != loop.front());
  if (v != loop.front() || loop.size() != boundary_edges || loop.size() > kMaxOutline) return outline;
  const std::size_t k = loop.size();
  for (std::size_t i = 0; i < k; ++i) {
    const Eigen::Vector3d& a = mesh.points[loop[(i + k - 1) % k]];
    const Eigen::Vector3d& b = mesh.points[loop[i]];
    const Eigen::Vector3d& c = mesh.points[loop[(i + 1) % k]];
    const Eigen::Vector3d ac = c - a;
    const bool between = (b - a).dot(ac) > 0.0 && (c - b).dot(ac) > 0.0;
    if (between && (b - a).cross(ac).norm() <= kDistanceTolerance_m * ac.norm()) outline.straight.insert(loop[i]);
  }
  outline.loop = std::move(loop);
  return outline;
}

/// The ear-clipped triangulation of `loop` (its vertices on plane normal n),
/// or nothing when there is no ear or it would not keep the patch's area.
std::optional<std::vector<Face>> retriangulate(const WeldedMesh& mesh, const std::vector<int>& patch_faces,
                                               const Eigen::Vector3d& n, const std::vector<int>& loop) {
  if (loop.size() < 3) return std::nullopt;
  // Plane coordinates with u × w = n, so that counter-clockwise in (u, w)
  // keeps the faces' winding.
  const Eigen::Vector3d u = n.unitOrthogonal(), w = n.cross(u);
  std::vector<Eigen::Vector2d> p;
  for (int v : loop) p.emplace_back(u.dot(mesh.points[v]), w.dot(mesh.points[v]));
  std::optional<std::vector<Face>> triangles = ear_clip(p);
  if (!triangles) return std::nullopt;
  for (Face& t : *triangles)
    for (int& corner : t) corner = loop[static_cast<std::size_t>(corner)];
  double before = 0.0, after = 0.0;
  for (int f : patch_faces) before += area(mesh.points, mesh.faces[static_cast<std::size_t>(f)]);
  for (const Face& t : *triangles) after += area(mesh.points, t);
  if (!(std::abs(after - before) <= 1e-9 * before)) return std::nullopt;
  return triangles;
}

/// `faces` over `points`, without the points no face uses.
core::TriangleMesh compact_mesh(const std::vector<Eigen::Vector3d>& points, std::vector<Face> faces) {
  core::TriangleMesh out;
  std::vector<int> compact(points.size(), -1);
  int used = 0;
  for (Face& face : faces)
    for (int& v : face) {
      if (compact[v] < 0) compact[v] = used++;
      v = compact[v];
    }
  out.vertices.resize(used, 3);
  for (std::size_t v = 0; v < points.size(); ++v)
    if (compact[v] >= 0) out.vertices.row(compact[v]) = points[v].transpose();
  out.faces.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f)
    out.faces.row(static_cast<Eigen::Index>(f)) << faces[f][0], faces[f][1], faces[f][2];
  return out;
}

}  // namespace

core::TriangleMesh merge_coplanar_faces(const core::TriangleMesh& mesh) {
  const WeldedMesh welded = weld(mesh);
  const Patches patches = grow_patches(welded);
  const std::size_t num_patches = patches.faces.size();
  std::vector<Outline> outlines(num_patches);
  for (std::size_t patch = 0; patch < num_patches; ++patch)
    outlines[patch] = trace_outline(welded, patches, static_cast<int>(patch));
  // A vertex leaves the outlines only if it lies on a straight stretch of
  // every patch around it: a neighbour keeping it would leave a T-junction.
  const auto droppable = [&](int v) {
    return std::all_of(welded.vertex_faces[v].begin(), welded.vertex_faces[v].end(), [&](int f) {
      const Outline& outline = outlines[static_cast<std::size_t>(patches.patch_of[f])];
      return !outline.loop.empty() && outline.straight.contains(v);
    });
  };

  std::vector<Face> out_faces;
  for (std::size_t patch = 0; patch < num_patches; ++patch) {
    std::optional<std::vector<Face>> triangles;
    if (!outlines[patch].loop.empty()) {
      std::vector<int> loop;
      std::copy_if(outlines[patch].loop.begin(), outlines[patch].loop.end(), std::back_inserter(loop),
                   [&](int v) { return !droppable(v); });
      triangles = retriangulate(welded, patches.faces[patch], patches.normals[patch], loop);
    }
    if (triangles) {
      out_faces.insert(out_faces.end(), triangles->begin(), triangles->end());
    } else {
      for (int f : patches.faces[patch]) out_faces.push_back(welded.faces[static_cast<std::size_t>(f)]);
    }
  }
  return compact_mesh(welded.points, std::move(out_faces));
}

}  // namespace palpate::geometry
