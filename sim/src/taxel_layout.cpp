#include "palpate/sim/taxel_layout.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <variant>

namespace palpate::sim {
namespace {

/// How many taxels `pitch_m` apart fit strictly inside an edge of `length_m`, centred: at least one.
int taxels_along(double length_m, double pitch_m) {
  // The tolerance keeps a whole number of pitches whole despite rounding.
  return std::max(1, static_cast<int>(std::ceil(length_m / pitch_m - 1e-9)));
}

/// Offset of taxel i of n, pitch_m apart and centred on 0.
double centred_offset(int i, int n, double pitch_m) { return (i - 0.5 * (n - 1)) * pitch_m; }

/// A unit vector perpendicular to the unit `axis` (the same one for the same axis).
Eigen::Vector3d perpendicular(const Eigen::Vector3d& axis) {
  const Eigen::Vector3d other = std::abs(axis.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return axis.cross(other).normalized();
}

class LayoutBuilder {
 public:
  LayoutBuilder(const geometry::LinkPrimitive& primitive, const TaxelLayoutOptions& options, std::vector<Taxel>& out)
      : primitive_(primitive), options_(options), out_(out),
        palm_side_shape_(primitive.T_link_shape.linear().transpose() * options.palm_side_link) {}

  void operator()(const geometry::Box& box) {
    const Eigen::Vector3d half = 0.5 * box.size_m;
    for (int axis = 0; axis < 3; ++axis)
      for (const double sign : {1.0, -1.0}) {
        const Eigen::Vector3d normal = sign * Eigen::Vector3d::Unit(axis);
        if (!faces_palm_side(normal)) continue;
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        const int nu = taxels_along(box.size_m[u], options_.pitch_m);
        const int nv = taxels_along(box.size_m[v], options_.pitch_m);
        for (int i = 0; i < nu; ++i)
          for (int j = 0; j < nv; ++j) {
            Eigen::Vector3d p = normal * half[axis];
            p[u] = centred_offset(i, nu, options_.pitch_m);
            p[v] = centred_offset(j, nv, options_.pitch_m);
            add(p, normal);
          }
      }
  }

  void operator()(const geometry::Sphere& sphere) {
    const double r = sphere.radius_m;
    // Rings about the palm side (its pole first), pitch_m of arc apart.
    const Eigen::Vector3d pole = palm_side_shape_;
    const Eigen::Vector3d e1 = perpendicular(pole), e2 = pole.cross(e1);
    const double max_polar_rad = options_.faces == TaxelFaces::all ? std::numbers::pi : 0.5 * std::numbers::pi;
    const double ring_step_rad = options_.pitch_m / r;
    const int rings = static_cast<int>(std::floor(max_polar_rad / ring_step_rad + 1e-9));
    for (int k = 0; k <= rings; ++k) {
      const double polar_rad = k * ring_step_rad;
      const double ring_radius_m = r * std::sin(polar_rad);
      const int count = ring_radius_m < 1e-9 * r ? 1 : std::max(1, static_cast<int>(std::lround(
                                                                  2.0 * std::numbers::pi * ring_radius_m / options_.pitch_m)));
      for (int j = 0; j < count; ++j) {
        // Alternate rings start half a step on, so neighbours interleave.
        const double azimuth_rad = (j + 0.5 * (k % 2)) * 2.0 * std::numbers::pi / count;
        const Eigen::Vector3d normal = std::cos(polar_rad) * pole +
                                       std::sin(polar_rad) * (std::cos(azimuth_rad) * e1 + std::sin(azimuth_rad) * e2);
        add(r * normal, normal);
      }
    }
  }

  void operator()(const geometry::Cylinder& cylinder) {
    const double r = cylinder.radius_m;
    const int rings = taxels_along(cylinder.length_m, options_.pitch_m);
    const int around = std::max(1, static_cast<int>(std::lround(2.0 * std::numbers::pi * r / options_.pitch_m)));
    for (int i = 0; i < rings; ++i)
      for (int j = 0; j < around; ++j) {
        const double azimuth_rad = j * 2.0 * std::numbers::pi / around;
        const Eigen::Vector3d normal(std::cos(azimuth_rad), std::sin(azimuth_rad), 0.0);
        // The half facing the palm side, its boundary included.
        if (options_.faces == TaxelFaces::palm && normal.dot(palm_side_shape_) < -1e-9) continue;
        add(r * normal + Eigen::Vector3d(0, 0, centred_offset(i, rings, options_.pitch_m)), normal);
      }
    for (const double sign : {1.0, -1.0}) {
      const Eigen::Vector3d normal(0, 0, sign);
      if (!faces_palm_side(normal)) continue;
      const int n = taxels_along(2.0 * r, options_.pitch_m);
      int added = 0;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const double x = centred_offset(i, n, options_.pitch_m), y = centred_offset(j, n, options_.pitch_m);
          if (x * x + y * y >= r * r) continue;
          add(Eigen::Vector3d(x, y, sign * 0.5 * cylinder.length_m), normal);
          ++added;
        }
      if (added == 0) add(Eigen::Vector3d(0, 0, sign * 0.5 * cylinder.length_m), normal);
    }
  }

 private:
  /// Whether a flat face of outward normal `normal_shape` carries taxels.
  [[nodiscard]] bool faces_palm_side(const Eigen::Vector3d& normal_shape) const {
    return options_.faces == TaxelFaces::all || normal_shape.dot(palm_side_shape_) > 1e-6;
  }

  void add(const Eigen::Vector3d& p_shape, const Eigen::Vector3d& n_shape) {
    out_.push_back(Taxel{primitive_.link, primitive_.T_link_shape * p_shape,
                         (primitive_.T_link_shape.linear() * n_shape).normalized()});
  }

  const geometry::LinkPrimitive& primitive_;
  const TaxelLayoutOptions& options_;
  std::vector<Taxel>& out_;
  Eigen::Vector3d palm_side_shape_;
};

}  // namespace

std::string_view taxel_faces_name(TaxelFaces faces) { return faces == TaxelFaces::palm ? "palm" : "all"; }

std::vector<Taxel> taxel_layout(std::span<const geometry::LinkPrimitive> primitives, const TaxelLayoutOptions& options) {
  if (!(options.pitch_m > 0.0) || !std::isfinite(options.pitch_m))
    throw std::invalid_argument("taxel_layout: pitch_m must be > 0");
  if (!(std::abs(options.palm_side_link.norm() - 1.0) < 1e-9))
    throw std::invalid_argument("taxel_layout: palm_side_link must be a unit vector");
  std::vector<Taxel> taxels;
  for (const geometry::LinkPrimitive& primitive : primitives) {
    LayoutBuilder builder(primitive, options, taxels);
    std::visit(builder, primitive.shape);
  }
  return taxels;
}

}  // namespace palpate::sim
