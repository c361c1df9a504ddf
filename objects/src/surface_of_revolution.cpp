#include "palpate/objects/surface_of_revolution.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace palpate::objects {
namespace {

std::string point_name(std::size_t i) { return "RevolutionProfile: point " + std::to_string(i); }

int pieces_for(double length_m, double max_step_m) {
  if (!(max_step_m > 0.0)) throw std::invalid_argument("profile step must be > 0");
  return std::max(1, static_cast<int>(std::ceil(length_m / max_step_m - 1e-9)));
}

/// (cos θ, sin θ) for θ = 2πk/n, exact at quarter turns: sin π is not 0 in
/// floating point, and a vertex 1e-17 off a plane that another solid's edges
/// lie in makes boolean operations build edges of that length.
std::pair<double, double> unit_circle_point(int k, int n) {
  if (4 * k == n) return {0.0, 1.0};
  if (2 * k == n) return {-1.0, 0.0};
  if (4 * k == 3 * n) return {0.0, -1.0};
  const double theta = 2.0 * std::numbers::pi * k / n;
  return {std::cos(theta), std::sin(theta)};
}

}  // namespace

void RevolutionProfile::validate() const {
  if (points_rz.size() < 3) throw std::invalid_argument("RevolutionProfile: needs at least 3 points");
  if (segment_tags.size() + 1 != points_rz.size()) {
    throw std::invalid_argument("RevolutionProfile: segment_tags has " + std::to_string(segment_tags.size()) +
                                " entries for " + std::to_string(points_rz.size() - 1) + " segments");
  }
  for (std::size_t i = 0; i < points_rz.size(); ++i) {
    const Eigen::Vector2d& p = points_rz[i];
    if (!p.allFinite()) throw std::invalid_argument(point_name(i) + " is not finite");
    const bool end = i == 0 || i + 1 == points_rz.size();
    if (end && p.x() != 0.0) throw std::invalid_argument(point_name(i) + " must lie on the axis (r = 0)");
    if (!end && !(p.x() > 0.0)) throw std::invalid_argument(point_name(i) + " must lie off the axis (r > 0)");
    if (i > 0 && p == points_rz[i - 1]) throw std::invalid_argument(point_name(i) + " repeats the previous point");
  }
}

RevolutionProfile start_profile(const Eigen::Vector2d& start_rz) { return RevolutionProfile{{start_rz}, {}}; }

void append_line(RevolutionProfile& profile, const Eigen::Vector2d& end_rz, double max_step_m, int tag) {
  const Eigen::Vector2d start = profile.points_rz.back();
  const int pieces = pieces_for((end_rz - start).norm(), max_step_m);
  for (int i = 1; i <= pieces; ++i) {
    // The last point is end_rz itself, not start + 1·(end − start), so joints stay exact.
    profile.points_rz.push_back(i == pieces ? end_rz : Eigen::Vector2d(start + (end_rz - start) * i / pieces));
    profile.segment_tags.push_back(tag);
  }
}

void append_curve(RevolutionProfile& profile, const std::function<Eigen::Vector2d(double t)>& point_at,
                  double max_step_m, int tag) {
  constexpr int kLengthSamples = 1024;
  double length_m = 0.0;
  for (int i = 1; i <= kLengthSamples; ++i) {
    length_m += (point_at(double(i) / kLengthSamples) - point_at(double(i - 1) / kLengthSamples)).norm();
  }
  // The polyline of the estimate is shorter than the curve, and chords at equal
  // t are uneven: a 10 % margin keeps every chord under max_step_m.
  const int pieces = pieces_for(1.1 * length_m, max_step_m);
  for (int i = 1; i <= pieces; ++i) {
    profile.points_rz.push_back(point_at(double(i) / pieces));
    profile.segment_tags.push_back(tag);
  }
}

void append_arc(RevolutionProfile& profile, const Eigen::Vector2d& center_rz, double sweep_rad, double max_step_m,
                int tag) {
  const Eigen::Vector2d start = profile.points_rz.back() - center_rz;
  const double radius = start.norm();
  const double start_angle = std::atan2(start.y(), start.x());
  const int pieces = pieces_for(radius * std::abs(sweep_rad), max_step_m);
  for (int i = 1; i <= pieces; ++i) {
    const double angle = start_angle + sweep_rad * i / pieces;
    profile.points_rz.push_back(center_rz + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
    profile.segment_tags.push_back(tag);
  }
}

RevolvedMesh revolve_profile(const RevolutionProfile& profile, int segments) {
  profile.validate();
  if (segments < 3) throw std::invalid_argument("revolve_profile: segments must be >= 3");
  const std::size_t n = profile.points_rz.size();

  // Vertex numbering: the two poles, then one ring of `segments` per inner point.
  const auto ring_vertex = [&](std::size_t point, int k) {
    return static_cast<int>(2 + (point - 1) * static_cast<std::size_t>(segments) +
                            static_cast<std::size_t>(k % segments));
  };
  const int first_pole = 0;
  const int last_pole = 1;

  RevolvedMesh out;
  core::TriangleMesh& mesh = out.mesh;
  mesh.vertices.resize(static_cast<Eigen::Index>(2 + (n - 2) * static_cast<std::size_t>(segments)), 3);
  mesh.vertices.row(first_pole) << 0.0, 0.0, profile.points_rz.front().y();
  mesh.vertices.row(last_pole) << 0.0, 0.0, profile.points_rz.back().y();
  for (int k = 0; k < segments; ++k) {
    const auto [c, s] = unit_circle_point(k, segments);
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const Eigen::Vector2d& p = profile.points_rz[i];
      mesh.vertices.row(ring_vertex(i, k)) << p.x() * c, p.x() * s, p.y();
    }
  }

  // With P(i, k) the point i at angle k, the outward normal is ∂P/∂θ × ∂P/∂s
  // for a counter-clockwise profile: triangles (P(i,k), P(i,k+1), P(i+1,k)).
  const std::size_t segment_count = n - 1;
  const std::size_t face_count = (segment_count - 2) * 2 * static_cast<std::size_t>(segments) +
                                 2 * static_cast<std::size_t>(segments);
  mesh.faces.resize(static_cast<Eigen::Index>(face_count), 3);
  out.face_tags.resize(static_cast<Eigen::Index>(face_count));
  Eigen::Index f = 0;
  const auto add = [&](int a, int b, int c, int tag) {
    mesh.faces.row(f) << a, b, c;
    out.face_tags[f++] = tag;
  };
  for (std::size_t i = 0; i < segment_count; ++i) {
    const int tag = profile.segment_tags[i];
    for (int k = 0; k < segments; ++k) {
      if (i == 0) {
        add(first_pole, ring_vertex(1, k + 1), ring_vertex(1, k), tag);
      } else if (i + 1 == segment_count) {
        add(ring_vertex(i, k), ring_vertex(i, k + 1), last_pole, tag);
      } else {
        add(ring_vertex(i, k), ring_vertex(i, k + 1), ring_vertex(i + 1, k), tag);
        add(ring_vertex(i, k + 1), ring_vertex(i + 1, k + 1), ring_vertex(i + 1, k), tag);
      }
    }
  }
  return out;
}

}  // namespace palpate::objects
