#pragma once
// Exp 2 of the thesis: cups whose inside the hand explores, fingers first
// along the cup's axis. Each is a solid of revolution (outer wall, rounded
// rim, inner wall, inner bottom, solid base), a mug with a handle fused to it.

#include <string>

#include "palpate/objects/generated_object.hpp"

namespace palpate::objects {

enum class CupShape {
  cylinder,  ///< straight inner wall
  tapered,   ///< inner diameter grows linearly from the bottom to the rim
  bowl,      ///< straight wall over a hemispherical inner bottom, on a flat foot
  waisted,   ///< inner wall narrows smoothly to a waist at mid-height (non-convex)
};

struct CupParams {
  CupShape shape = CupShape::cylinder;
  /// Inner diameter at the top of the inner wall, m.
  double rim_inner_diameter_m = 0.095;
  /// tapered: inner diameter at the inner bottom, m (others ignore it).
  double bottom_inner_diameter_m = 0.080;
  /// waisted: inner diameter at mid-height of the inner wall, m (others ignore it).
  double waist_inner_diameter_m = 0.084;
  /// bowl: diameter of the flat foot the bowl stands on, m (others ignore it).
  double foot_diameter_m = 0.070;
  /// From the top of the rim down to the lowest inner point, m.
  double depth_m = 0.110;
  /// Wall thickness measured horizontally, m; the rim is a half circle of this diameter.
  double wall_m = 0.005;
  /// Thickness of the solid base under the lowest inner point, m.
  double bottom_m = 0.008;
  /// Longest step along the profile, m.
  double profile_step_m = 0.0025;
  /// Steps around the axis.
  int segments = 128;
  /// A mug's handle (cylinder and tapered cups): a ring of round section in
  /// the xz plane on the +x side, fused with the outer wall at mid-height.
  /// Diameter of its section, m (0: no handle), and of its centre line, m.
  double handle_thickness_m = 0.0;
  double handle_diameter_m = 0.055;

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

/// Radius of the inner surface at height z (metres, object frame) for z from
/// the inner bottom to the top of the inner wall (at the inner bottom: the
/// edge of the flat bottom, 0 for the bowl); NaN outside that range. What the
/// mesh's `inside` vertices lie on.
[[nodiscard]] double cup_inner_radius_at(const CupParams& params, double z_m);

/// The cup, with regions `inside` (inner wall and inner bottom: not the rim,
/// not the outside) and `exposed` (add_exposed_region: all but the base). `name` is the object's name (cup1…cup4).
[[nodiscard]] GeneratedObject build_cup(const CupParams& params, const std::string& name);

}  // namespace palpate::objects
