#pragma once
// Exp 1 of the thesis: a flat square table top with one small smooth bump to
// localize. The top is one conforming triangulation, fine over the bump and
// coarser far from it.

#include <Eigen/Core>

#include "palpate/objects/generated_object.hpp"

namespace palpate::objects {

struct TableBumpParams {
  /// Side of the square top, m; the table is a block of this footprint.
  double top_size_m = 0.30;
  /// Height of the top above the ground (block thickness), m.
  double height_m = 0.05;
  /// Bump centre relative to the centre of the top, (x, y), m. Must keep the
  /// bump's fine patch (radius + fine_margin_m) inside the top.
  Eigen::Vector2d bump_offset_m{0.06, -0.04};
  /// Raised-cosine bump h·(1 + cos(π r / R))/2 for r < R: footprint radius R, m.
  double bump_radius_m = 0.015;
  /// Apex height h above the top, m.
  double bump_height_m = 0.010;
  /// Triangle edge length over the bump and `fine_margin_m` around it, m.
  double fine_edge_m = 0.0025;
  /// Width of the fine band around the bump's footprint, m.
  double fine_margin_m = 0.010;
  /// Largest edge length, far from the bump and on the sides and bottom, m.
  double coarse_edge_m = 0.015;
  /// Ratio of the edge lengths of consecutive rings outside the fine patch (> 1).
  double growth = 1.2;

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

/// The table, regions `top` (the top face with the bump) and
/// `exposed` (add_exposed_region: all but the bottom face), and the bump truth
/// (centre on the top plane, radius, height, normal +z). The bump's apex is a
/// vertex. Named `table-bump`.
[[nodiscard]] GeneratedObject build_table_bump(const TableBumpParams& params);

}  // namespace palpate::objects
