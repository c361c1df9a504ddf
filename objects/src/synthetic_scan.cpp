#include "palpate/objects/synthetic_scan.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "palpate/core/input_error.hpp"
#include "palpate/core/option_check.hpp"
#include "palpate/geometry/ray_cast.hpp"

namespace palpate::objects {
namespace {

// More samples than a 24 h run at 1 kHz means the options are a mistake.
constexpr double kMaxSteps = 1e8;
// Rays start this far above the mesh's highest vertex, m.
constexpr double kRayStartClearance_m = 0.1;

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

/// The hand's path, walked at a constant speed.
class ScanPath {
 public:
  explicit ScanPath(std::vector<Eigen::Vector2d> waypoints) : waypoints_(std::move(waypoints)), arc_at_{0.0} {
    for (std::size_t i = 1; i < waypoints_.size(); ++i)
      arc_at_.push_back(arc_at_.back() + (waypoints_[i] - waypoints_[i - 1]).norm());
  }
  [[nodiscard]] double length_m() const { return arc_at_.back(); }

  /// The point `arc_m` along the path; calls go in increasing arc_m.
  Eigen::Vector2d at(double arc_m) {
    while (segment_ + 2 < waypoints_.size() && arc_at_[segment_ + 1] <= arc_m) ++segment_;
    const double length_m = arc_at_[segment_ + 1] - arc_at_[segment_];
    const double along = length_m > 0.0 ? std::clamp((arc_m - arc_at_[segment_]) / length_m, 0.0, 1.0) : 0.0;
    return waypoints_[segment_] + along * (waypoints_[segment_ + 1] - waypoints_[segment_]);
  }

 private:
  std::vector<Eigen::Vector2d> waypoints_;
  std::vector<double> arc_at_;  ///< cumulative length at each waypoint, m
  std::size_t segment_ = 0;
};

/// The tree of the mesh to scan; throws core::InputError("mesh: …") for a mesh without surface.
geometry::RayCastTree scanned_surface(const core::TriangleMesh& mesh) {
  if (mesh.num_faces() == 0) throw core::InputError(std::string("mesh"), "has no faces");
  if (const std::string defect = core::find_mesh_defect(mesh); !defect.empty())
    throw core::InputError(std::string("mesh"), defect);
  try {
    return geometry::RayCastTree(mesh);
  } catch (const std::invalid_argument&) {
    throw core::InputError(std::string("mesh"), "every face is degenerate");
  }
}

}  // namespace

void RasterScanOptions::validate() const {
  core::require(rectangle_min_m.allFinite() && rectangle_max_m.allFinite(), "RasterScanOptions::rectangle_min_m",
                "the rectangle's corners must be finite");
  core::require(rectangle_max_m.x() > rectangle_min_m.x(), "RasterScanOptions::rectangle_max_m",
                "x must exceed rectangle_min_m's x");
  core::require(rectangle_max_m.y() >= rectangle_min_m.y(), "RasterScanOptions::rectangle_max_m",
                "y must be at least rectangle_min_m's y");
  core::require_positive(stroke_spacing_m, "RasterScanOptions::stroke_spacing_m");
  core::require_positive(speed_m_per_s, "RasterScanOptions::speed_m_per_s");
  core::require_positive(rate_Hz, "RasterScanOptions::rate_Hz");
  core::require_at_least(num_fingers, 1, "RasterScanOptions::num_fingers");
  core::require_non_negative(finger_spacing_m, "RasterScanOptions::finger_spacing_m");
  core::require_non_negative(force_N, "RasterScanOptions::force_N");
  core::require_non_negative(force_noise_N, "RasterScanOptions::force_noise_N");
  core::require_non_negative(position_noise_m, "RasterScanOptions::position_noise_m");
}

core::TactileCloud synthesize_raster_scan(const core::TriangleMesh& mesh, const RasterScanOptions& options) {
  options.validate();
  const geometry::RayCastTree surface = scanned_surface(mesh);
  const Eigen::MatrixX3d normals = core::face_normals(mesh);
  const double ray_start_z = mesh.vertices.col(2).maxCoeff() + kRayStartClearance_m;

  ScanPath path(path_waypoints(options));
  const double step_m = options.speed_m_per_s / options.rate_Hz;
  const double num_steps = std::floor(path.length_m() / step_m) + 1.0;
  core::require(num_steps <= kMaxSteps, "RasterScanOptions::speed_m_per_s",
                "the path would take more than 1e8 samples per finger; raise the speed or lower rate_Hz");

  std::mt19937_64 rng(options.seed);
  std::normal_distribution<double> force_noise(0.0, options.force_noise_N);
  std::normal_distribution<double> position_noise(0.0, options.position_noise_m);
  core::TactileCloud cloud;
  cloud.samples.reserve(static_cast<std::size_t>(num_steps) * options.num_fingers);
  for (long long k = 0; k < static_cast<long long>(num_steps); ++k) {
    const Eigen::Vector2d hand_xy = path.at(static_cast<double>(k) * step_m);
    for (int finger = 0; finger < options.num_fingers; ++finger) {
      const double offset_m = (finger - 0.5 * (options.num_fingers - 1)) * options.finger_spacing_m;
      const std::optional<geometry::RayHit> hit =
          surface.first_hit({hand_xy.x(), hand_xy.y() + offset_m, ray_start_z}, -Eigen::Vector3d::UnitZ());
      if (!hit) continue;
      core::TactileSample sample;
      sample.normal = normals.row(hit->face).transpose();
      sample.force_N = std::max(0.0, options.force_N + (options.force_noise_N > 0.0 ? force_noise(rng) : 0.0));
      sample.position = hit->point;
      if (options.position_noise_m > 0.0)
        sample.position += Eigen::Vector3d(position_noise(rng), position_noise(rng), position_noise(rng));
      sample.t_s = static_cast<double>(k) / options.rate_Hz;
      sample.link = finger;
      cloud.samples.push_back(sample);
    }
  }
  return cloud;
}

}  // namespace palpate::objects
