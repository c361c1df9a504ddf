#pragma once
// Where a tactile link's taxels sit: a grid on the surfaces of its collision
// primitives, computed once from the shapes and a pitch. A pure function, so
// that the skin (tactile_skin.hpp), the run directory's taxels.json and the
// tests share one layout.

#include <Eigen/Core>
#include <span>
#include <string_view>
#include <vector>

#include "palpate/geometry/primitive_shape.hpp"

namespace palpate::sim {

/// Which parts of a link's surface carry taxels.
enum class TaxelFaces {
  /// The side facing the palm's normal: the flat faces (boxes, cylinder
  /// caps) whose outward normal has a positive component along
  /// TaxelLayoutOptions::palm_side_link, and the half of a curved surface
  /// (spheres, cylinder sides) on that side, its boundary included.
  palm,
  /// Every face of every primitive.
  all,
};

/// "palm" or "all".
[[nodiscard]] std::string_view taxel_faces_name(TaxelFaces faces);

struct TaxelLayoutOptions {
  /// Spacing of neighbouring taxels, m; > 0.
  double pitch_m = 0.004;
  TaxelFaces faces = TaxelFaces::palm;
  /// The palm side of every link, unit, in the link's frame. palpate's hand
  /// models (data/robots/) put the palm's normal along the palm's +x, and
  /// every finger flexes about its links' y axes toward their +x, so +x is
  /// the side that meets the object when a finger closes.
  Eigen::Vector3d palm_side_link = Eigen::Vector3d::UnitX();
};

struct Taxel {
  /// Model link index.
  int link = -1;
  /// The taxel's centre on the primitive's surface, link frame, m.
  Eigen::Vector3d p_link = Eigen::Vector3d::Zero();
  /// Unit outward normal of the surface there, link frame.
  Eigen::Vector3d n_link = Eigen::Vector3d::UnitX();
};

/// The taxels of `primitives`, in their order. On each face or surface patch
/// the taxels are `pitch_m` apart along each of its directions, centred on
/// it, as many as fit strictly inside (at least one): a box face of edges a ×
/// b carries ⌈a/pitch⌉ × ⌈b/pitch⌉ taxels (⌈x⌉ rounded down when x is whole).
/// A sphere carries rings at pitch_m of arc about palm_side_link (all: the
/// whole sphere), each ring as many taxels as its circumference holds; a
/// cylinder carries rings along its axis and, with TaxelFaces::all, square
/// grids on its caps. Throws std::invalid_argument for a pitch ≤ 0 or a
/// palm_side_link that is not unit.
[[nodiscard]] std::vector<Taxel> taxel_layout(std::span<const geometry::LinkPrimitive> primitives,
                                              const TaxelLayoutOptions& options);

}  // namespace palpate::sim
