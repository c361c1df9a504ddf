// All of palpate's corefinement lives in this file: it is CGAL's slowest
// header to compile.
#include "palpate/geometry/mesh_boolean.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "palpate/geometry/mesh_validity.hpp"
#include "surface_mesh_conversion.hpp"

namespace palpate::geometry {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
// Exact constructions: the intersection points corefinement inserts are exact,
// so chained operations never see rounding until the final conversion.
using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using ExactMesh = CGAL::Surface_mesh<Kernel::Point_3>;

void require_solid(const core::TriangleMesh& mesh, const std::string& what) {
  const MeshValidity validity = check_mesh_validity(mesh);
  if (!validity.watertight()) throw std::invalid_argument(what + " is not a solid: " + validity.first_failure());
}

ExactMesh to_exact(const core::TriangleMesh& mesh) { return to_surface_mesh<Kernel::Point_3>(mesh); }

/// Corefinement visits intersecting faces in an order set by memory addresses
/// (CGAL's Box_intersection_d::ID_FROM_BOX_ADDRESS breaks ties), so the
/// result's geometry is reproducible but its element order is not. Sorting the
/// vertices by coordinates and the faces by vertex indices (each face rotated
/// to start at its smallest index, winding kept) makes the output identical
/// from run to run, and so whatever is computed from it.
core::TriangleMesh in_canonical_order(ExactMesh& exact) {
  const core::TriangleMesh mesh = to_triangle_mesh(exact);
  std::vector<int> order(static_cast<std::size_t>(mesh.num_vertices()));
  std::iota(order.begin(), order.end(), 0);
  const auto coordinates = [&](int v) {
    return std::array<double, 3>{mesh.vertices(v, 0), mesh.vertices(v, 1), mesh.vertices(v, 2)};
  };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return coordinates(a) < coordinates(b); });
  std::vector<int> new_index(order.size());
  core::TriangleMesh out;
  out.vertices.resize(mesh.num_vertices(), 3);
  for (std::size_t i = 0; i < order.size(); ++i) {
    new_index[static_cast<std::size_t>(order[i])] = static_cast<int>(i);
    out.vertices.row(static_cast<Eigen::Index>(i)) = mesh.vertices.row(order[i]);
  }
  std::vector<std::array<int, 3>> faces;
  faces.reserve(static_cast<std::size_t>(mesh.num_faces()));
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    std::array<int, 3> face{new_index[mesh.faces(f, 0)], new_index[mesh.faces(f, 1)], new_index[mesh.faces(f, 2)]};
    std::rotate(face.begin(), std::min_element(face.begin(), face.end()), face.end());
    faces.push_back(face);
  }
  std::sort(faces.begin(), faces.end());
  out.faces.resize(mesh.num_faces(), 3);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    out.faces.row(static_cast<Eigen::Index>(f)) << faces[f][0], faces[f][1], faces[f][2];
  }
  return out;
}

/// The exact result is a valid solid, but two of its vertices a hair apart
/// (from near-coincident input features) can round to one double point.
core::TriangleMesh rounded_solid(ExactMesh& exact, const std::string& operation) {
  core::TriangleMesh mesh = in_canonical_order(exact);
  const MeshValidity validity = check_mesh_validity(mesh);
  if (!validity.watertight()) {
    throw std::runtime_error(operation + ": rounding the exact result to double breaks it (" +
                             validity.first_failure() +
                             "): the inputs have nearly coincident features; move one of them a little");
  }
  return mesh;
}

}  // namespace

core::TriangleMesh mesh_union(const std::vector<core::TriangleMesh>& solids) {
  if (solids.empty()) throw std::invalid_argument("mesh_union: no solids");
  for (std::size_t i = 0; i < solids.size(); ++i) require_solid(solids[i], "mesh_union: solid " + std::to_string(i));
  ExactMesh result = to_exact(solids.front());
  for (std::size_t i = 1; i < solids.size(); ++i) {
    ExactMesh next = to_exact(solids[i]);
    if (!PMP::corefine_and_compute_union(result, next, result)) {
      throw std::runtime_error("mesh_union: the union with solid " + std::to_string(i) + " is not a manifold mesh");
    }
  }
  return rounded_solid(result, "mesh_union");
}

core::TriangleMesh mesh_difference(const core::TriangleMesh& solid, const core::TriangleMesh& removed) {
  require_solid(solid, "mesh_difference: the solid");
  require_solid(removed, "mesh_difference: the removed solid");
  ExactMesh result = to_exact(solid);
  ExactMesh cut = to_exact(removed);
  if (!PMP::corefine_and_compute_difference(result, cut, result)) {
    throw std::runtime_error("mesh_difference: the difference is not a manifold mesh");
  }
  return rounded_solid(result, "mesh_difference");
}

}  // namespace palpate::geometry
