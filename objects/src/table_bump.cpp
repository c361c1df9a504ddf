#include "palpate/objects/table_bump.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "palpate/geometry/planar_triangulation.hpp"
#include "primitive_meshes.hpp"

namespace palpate::objects {
namespace {

constexpr int kTopPart = 2;  // prism_mesh's part for the top cap

/// Edge length wanted at distance d from the bump centre: fine over the
/// bump's patch, then growing by `growth` per ring (dh/dd = growth − 1), capped.
double edge_at(const TableBumpParams& params, double distance_m) {
  const double fine_radius = params.bump_radius_m + params.fine_margin_m;
  if (distance_m <= fine_radius) return params.fine_edge_m;
  return std::min(params.coarse_edge_m, params.fine_edge_m + (params.growth - 1.0) * (distance_m - fine_radius));
}

double bump_height_at(const TableBumpParams& params, double distance_m) {
  if (distance_m >= params.bump_radius_m) return 0.0;
  return params.bump_height_m * 0.5 * (1.0 + std::cos(std::numbers::pi * distance_m / params.bump_radius_m));
}

/// Points along each side of the square, spaced by edge_at, corners included:
/// the number of pieces is the integral of 1/h along the side, rounded, and
/// points sit at equal fractions of that integral.
std::vector<Eigen::Vector2d> outline_points(const TableBumpParams& params, const Eigen::Vector2d& bump) {
  const double half = params.top_size_m / 2.0;
  const std::vector<Eigen::Vector2d> corners{{-half, -half}, {half, -half}, {half, half}, {-half, half}};
  constexpr int kSamples = 2000;
  std::vector<Eigen::Vector2d> points;
  for (std::size_t side = 0; side < corners.size(); ++side) {
    const Eigen::Vector2d a = corners[side];
    const Eigen::Vector2d b = corners[(side + 1) % corners.size()];
    std::vector<double> cumulative(kSamples + 1, 0.0);
    for (int i = 1; i <= kSamples; ++i) {
      const Eigen::Vector2d mid = a + (b - a) * ((i - 0.5) / kSamples);
      cumulative[i] = cumulative[i - 1] + ((b - a).norm() / kSamples) / edge_at(params, (mid - bump).norm());
    }
    const int pieces = std::max(1, static_cast<int>(std::lround(cumulative.back())));
    points.push_back(a);
    int sample = 0;
    for (int k = 1; k < pieces; ++k) {
      const double target = cumulative.back() * k / pieces;
      while (cumulative[sample + 1] < target) ++sample;
      const double t = (sample + (target - cumulative[sample]) / (cumulative[sample + 1] - cumulative[sample])) /
                       kSamples;
      points.push_back(a + (b - a) * t);
    }
  }
  return points;
}

/// Rings of points around the bump centre, one edge length apart radially and
/// along each ring, clipped to the top with a clearance from its edges. The
/// centre itself is the first point, so the bump's apex is a vertex.
std::vector<Eigen::Vector2d> top_interior_points(const TableBumpParams& params, const Eigen::Vector2d& bump,
                                                 const std::vector<Eigen::Vector2d>& outline) {
  const double half = params.top_size_m / 2.0;
  const double farthest = (bump.cwiseAbs() + Eigen::Vector2d(half, half)).norm();
  const double fine_radius = params.bump_radius_m + params.fine_margin_m;
  std::vector<Eigen::Vector2d> points{bump};
  double radius = 0.0;
  double edge = params.fine_edge_m;
  for (int ring = 1; radius < farthest + edge; ++ring) {
    if (radius + params.fine_edge_m <= fine_radius + 1e-12) {
      radius = ring * params.fine_edge_m;
    } else {
      edge = std::min(params.coarse_edge_m, edge * params.growth);
      radius += edge;
    }
    const int count = std::max(6, static_cast<int>(std::lround(2.0 * std::numbers::pi * radius / edge)));
    const double offset = (ring % 2) * std::numbers::pi / count;  // stagger rings for better triangles
    for (int k = 0; k < count; ++k) {
      const double angle = offset + 2.0 * std::numbers::pi * k / count;
      const Eigen::Vector2d p = bump + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      if (std::abs(p.x()) >= half || std::abs(p.y()) >= half) continue;
      if (geometry::distance_to_polygon(outline, p) < 0.6 * edge_at(params, (p - bump).norm())) continue;
      points.push_back(p);
    }
  }
  return points;
}

std::string describe(const TableBumpParams& params) {
  std::ostringstream text;
  text.setf(std::ios::fixed);
  text.precision(3);
  text << "Exp 1 table: a " << params.top_size_m << " x " << params.top_size_m << " m block, top face at z = "
       << params.height_m << " m, with one smooth raised-cosine bump h*(1+cos(pi*r/R))/2 of height h = "
       << params.bump_height_m << " m and radius R = " << params.bump_radius_m << " m ("
       << 2.0 * params.bump_radius_m << " m wide), centred at (x, y) = (" << params.bump_offset_m.x() << ", "
       << params.bump_offset_m.y() << ") m from the centre of the top.";
  text.precision(1);
  text << " Triangles of about " << params.fine_edge_m * 1000.0 << " mm over the bump, growing to "
       << params.coarse_edge_m * 1000.0 << " mm far from it.";
  return text.str();
}

}  // namespace

void TableBumpParams::validate() const {
  const auto fail = [](const std::string& field, const std::string& rule) {
    throw std::invalid_argument("TableBumpParams." + field + " " + rule);
  };
  if (!(top_size_m > 0.0)) fail("top_size_m", "must be > 0");
  if (!(height_m > 0.0)) fail("height_m", "must be > 0");
  if (!(bump_radius_m > 0.0)) fail("bump_radius_m", "must be > 0");
  if (!(bump_height_m > 0.0)) fail("bump_height_m", "must be > 0");
  if (!(fine_edge_m > 0.0)) fail("fine_edge_m", "must be > 0");
  if (!(fine_margin_m >= 0.0)) fail("fine_margin_m", "must be >= 0");
  if (!(coarse_edge_m >= fine_edge_m)) fail("coarse_edge_m", "must be >= fine_edge_m");
  if (!(growth > 1.0)) fail("growth", "must be > 1");
  if (!bump_offset_m.allFinite() ||
      bump_offset_m.cwiseAbs().maxCoeff() + bump_radius_m + fine_margin_m + coarse_edge_m > top_size_m / 2.0) {
    fail("bump_offset_m", "must keep the bump's fine patch and one coarse edge inside the top");
  }
}

GeneratedObject build_table_bump(const TableBumpParams& params) {
  params.validate();
  const Eigen::Vector2d bump = params.bump_offset_m;
  const std::vector<Eigen::Vector2d> outline = outline_points(params, bump);
  const std::vector<Eigen::Vector2d> top = top_interior_points(params, bump, outline);
  const std::vector<Eigen::Vector2d> bottom =
      geometry::lattice_points_inside(outline, params.coarse_edge_m, 0.6 * params.coarse_edge_m);
  Prism prism = prism_mesh(outline, even_levels(0.0, params.height_m, params.coarse_edge_m), bottom, top);

  // The top's interior points are the last rows of the prism; the outline stays flat.
  core::TriangleMesh& mesh = prism.mesh;
  const Eigen::Index top_start = mesh.num_vertices() - static_cast<Eigen::Index>(top.size());
  for (Eigen::Index v = top_start; v < mesh.num_vertices(); ++v) {
    const Eigen::Vector2d p(mesh.vertices(v, 0), mesh.vertices(v, 1));
    mesh.vertices(v, 2) += bump_height_at(params, (p - bump).norm());
  }
  round_to_float(mesh);

  std::vector<int> top_faces;
  for (Eigen::Index f = 0; f < prism.face_part.size(); ++f) {
    if (prism.face_part[f] == kTopPart) top_faces.push_back(static_cast<int>(f));
  }
  GeneratedObject object;
  object.truth.name = "table-bump";
  object.truth.mesh = mesh;
  object.truth.regions["top"] =
      core::submesh(mesh, Eigen::Map<const Eigen::VectorXi>(top_faces.data(), static_cast<Eigen::Index>(top_faces.size())));
  core::BumpTruth truth;
  truth.center = Eigen::Vector3d(bump.x(), bump.y(), params.height_m);
  truth.plane_normal = Eigen::Vector3d::UnitZ();
  truth.radius_m = params.bump_radius_m;
  truth.height_m = params.bump_height_m;
  object.truth.bump = truth;
  object.description = describe(params);
  object.region_descriptions["top"] = "the top face of the table, bump included";
  add_exposed_region(object);
  return object;
}

}  // namespace palpate::objects
