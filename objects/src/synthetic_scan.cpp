#include "palpate/objects/synthetic_scan.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "palpate/core/input_error.hpp"

namespace palpate::objects {
namespace {

// Exact predicates: a ray through the shared edge of two triangles hits one of them.
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangles = std::vector<Kernel::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

// More samples than a 24 h run at 1 kHz means the options are a mistake.
constexpr double kMaxSteps = 1e8;
// Rays start this far above the mesh's highest vertex, m.
constexpr double kRayStartClearance_m = 0.1;

void require(bool ok, const std::string& field, const std::string& problem) {
  if (!ok) throw core::InputError(field, problem);
}

bool finite_positive(double v) { return std::isfinite(v) && v > 0.0; }
bool finite_non_negative(double v) { return std::isfinite(v) && v >= 0.0; }

// The boustrophedon path of the hand's centre as a polyline in the xy plane.
std::vector<Eigen::Vector2d> path_waypoints(const RasterScanOptions& o) {
  const double height_m = o.rectangle_max_m.y() - o.rectangle_min_m.y();
  // The epsilon keeps a stroke that lands on the far side by construction.
  const int num_strokes = static_cast<int>(std::floor(height_m / o.stroke_spacing_m + 1e-9)) + 1;
  std::vector<Eigen::Vector2d> waypoints;
  for (int k = 0; k < num_strokes; ++k) {
    const double y = o.rectangle_min_m.y() + k * o.stroke_spacing_m;
    const bool forward = k % 2 == 0;
    waypoints.emplace_back(forward ? o.rectangle_min_m.x() : o.rectangle_max_m.x(), y);
    waypoints.emplace_back(forward ? o.rectangle_max_m.x() : o.rectangle_min_m.x(), y);
  }
  return waypoints;
}

}  // namespace

void RasterScanOptions::validate() const {
  require(rectangle_min_m.allFinite() && rectangle_max_m.allFinite(), "rectangle_min_m",
          "the rectangle's corners must be finite");
  require(rectangle_max_m.x() > rectangle_min_m.x(), "rectangle_max_m", "x must exceed rectangle_min_m's x");
  require(rectangle_max_m.y() >= rectangle_min_m.y(), "rectangle_max_m", "y must be at least rectangle_min_m's y");
  require(finite_positive(stroke_spacing_m), "stroke_spacing_m", "must be a positive finite number");
  require(finite_positive(speed_m_per_s), "speed_m_per_s", "must be a positive finite number");
  require(finite_positive(rate_Hz), "rate_Hz", "must be a positive finite number");
  require(num_fingers >= 1, "num_fingers", "must be at least 1, got " + std::to_string(num_fingers));
  require(finite_non_negative(finger_spacing_m), "finger_spacing_m", "must be a finite number >= 0");
  require(finite_non_negative(force_N), "force_N", "must be a finite number >= 0");
  require(finite_non_negative(force_noise_N), "force_noise_N", "must be a finite number >= 0");
  require(finite_non_negative(position_noise_m), "position_noise_m", "must be a finite number >= 0");
}

core::TactileCloud synthesize_raster_scan(const core::TriangleMesh& mesh, const RasterScanOptions& options) {
  options.validate();
  if (mesh.num_faces() == 0) throw core::InputError(std::string("mesh"), "has no faces");
  if (const std::string defect = core::find_mesh_defect(mesh); !defect.empty()) {
    throw core::InputError(std::string("mesh"), defect);
  }

  const Eigen::MatrixX3d normals = core::face_normals(mesh);
  Triangles triangles;
  std::vector<Eigen::Index> face_of_triangle;  // CGAL rejects degenerate triangles: skip them
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    auto corner = [&](int c) {
      const Eigen::Vector3d p = mesh.vertices.row(mesh.faces(f, c));
      return Kernel::Point_3(p.x(), p.y(), p.z());
    };
    Kernel::Triangle_3 triangle(corner(0), corner(1), corner(2));
    if (triangle.is_degenerate()) continue;
    triangles.push_back(triangle);
    face_of_triangle.push_back(f);
  }
  if (triangles.empty()) throw core::InputError(std::string("mesh"), "every face is degenerate");
  const Tree tree(triangles.cbegin(), triangles.cend());
  const double ray_start_z = mesh.vertices.col(2).maxCoeff() + kRayStartClearance_m;

  const std::vector<Eigen::Vector2d> waypoints = path_waypoints(options);
  std::vector<double> arc_at_waypoint{0.0};  // cumulative path length, m
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    arc_at_waypoint.push_back(arc_at_waypoint.back() + (waypoints[i] - waypoints[i - 1]).norm());
  }
  const double step_m = options.speed_m_per_s / options.rate_Hz;
  const double num_steps = std::floor(arc_at_waypoint.back() / step_m) + 1.0;
  if (num_steps > kMaxSteps) {
    throw core::InputError(std::string("speed_m_per_s"),
                           "the path would take more than 1e8 samples per finger; raise the speed or lower rate_Hz");
  }

  std::mt19937_64 rng(options.seed);
  std::normal_distribution<double> force_noise(0.0, options.force_noise_N);
  std::normal_distribution<double> position_noise(0.0, options.position_noise_m);
  core::TactileCloud cloud;
  cloud.samples.reserve(static_cast<std::size_t>(num_steps) * options.num_fingers);
  std::size_t segment = 0;
  for (long long k = 0; k < static_cast<long long>(num_steps); ++k) {
    const double arc_m = static_cast<double>(k) * step_m;
    while (segment + 2 < waypoints.size() && arc_at_waypoint[segment + 1] <= arc_m) ++segment;
    const double length_m = arc_at_waypoint[segment + 1] - arc_at_waypoint[segment];
    const double along = length_m > 0.0 ? std::clamp((arc_m - arc_at_waypoint[segment]) / length_m, 0.0, 1.0) : 0.0;
    const Eigen::Vector2d hand_xy = waypoints[segment] + along * (waypoints[segment + 1] - waypoints[segment]);

    for (int finger = 0; finger < options.num_fingers; ++finger) {
      const double offset_m = (finger - 0.5 * (options.num_fingers - 1)) * options.finger_spacing_m;
      const Kernel::Ray_3 ray(Kernel::Point_3(hand_xy.x(), hand_xy.y() + offset_m, ray_start_z),
                              Kernel::Direction_3(0.0, 0.0, -1.0));
      const auto hit = tree.first_intersection(ray);
      if (!hit) continue;
      Eigen::Vector3d position;
      if (const auto* point = boost::get<Kernel::Point_3>(&hit->first)) {
        position = {point->x(), point->y(), point->z()};
      } else {
        // The ray runs inside a vertical face: it first touches the top end.
        const auto& segment_hit = boost::get<Kernel::Segment_3>(hit->first);
        const auto& top =
            segment_hit.source().z() > segment_hit.target().z() ? segment_hit.source() : segment_hit.target();
        position = {top.x(), top.y(), top.z()};
      }
      core::TactileSample sample;
      sample.normal = normals.row(face_of_triangle[hit->second - triangles.cbegin()]).transpose();
      sample.force_N = std::max(0.0, options.force_N + (options.force_noise_N > 0.0 ? force_noise(rng) : 0.0));
      if (options.position_noise_m > 0.0) {
        position += Eigen::Vector3d(position_noise(rng), position_noise(rng), position_noise(rng));
      }
      sample.position = position;
      sample.t_s = static_cast<double>(k) / options.rate_Hz;
      sample.link = finger;
      cloud.samples.push_back(sample);
    }
  }
  return cloud;
}

}  // namespace palpate::objects
