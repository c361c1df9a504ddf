#include "palpate/objects/cups.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "palpate/geometry/mesh_boolean.hpp"
#include "palpate/objects/surface_of_revolution.hpp"
#include "primitive_meshes.hpp"

namespace palpate::objects {
namespace {

// Profile segment tags.
constexpr int kOutside = 0;
constexpr int kRim = 1;
constexpr int kInside = 2;

/// Heights of the profile, object frame: inner bottom (lowest inner point),
/// top of the inner wall (where the rim's half circle starts), rim top.
struct CupHeights {
  double inner_bottom_m;
  double wall_top_m;
  double rim_top_m;
};

CupHeights heights_of(const CupParams& params) {
  const double rim_top = params.bottom_m + params.depth_m;
  return {params.bottom_m, rim_top - params.wall_m / 2.0, rim_top};
}

/// Inner radius on the inner wall, for z from the wall's bottom to wall_top_m.
/// The bowl's wall is straight down to its hemisphere's equator.
double wall_radius_at(const CupParams& params, double z_m) {
  const CupHeights h = heights_of(params);
  const double rim = params.rim_inner_diameter_m / 2.0;
  switch (params.shape) {
    case CupShape::cylinder:
    case CupShape::bowl:
      return rim;
    case CupShape::tapered: {
      const double bottom = params.bottom_inner_diameter_m / 2.0;
      return bottom + (rim - bottom) * (z_m - h.inner_bottom_m) / (h.wall_top_m - h.inner_bottom_m);
    }
    case CupShape::waisted: {
      const double waist = params.waist_inner_diameter_m / 2.0;
      const double s = (z_m - h.inner_bottom_m) / (h.wall_top_m - h.inner_bottom_m);
      return rim - (rim - waist) * std::sin(std::numbers::pi * s);
    }
  }
  return rim;
}

double bottom_inner_radius(const CupParams& params) { return wall_radius_at(params, heights_of(params).inner_bottom_m); }

/// The closed profile: base from the axis outward, outer wall up, rim half
/// circle, inner wall down, inner bottom back to the axis.
RevolutionProfile cup_profile(const CupParams& params) {
  const CupHeights h = heights_of(params);
  const double step = params.profile_step_m;
  // Straight parts of the profile are single pieces: rows of faces on a flat
  // or conical wall add no shape, only triangles for the simulation's
  // narrowphase to test (a finger link's box overlapped about 250 of them).
  // The waist bends with a radius of at least 0.13 m: chords of twice the
  // step deviate from it by 0.025 mm, as much as the segments' chords from
  // the circle (0.023 mm at 128).
  constexpr double straight = std::numeric_limits<double>::infinity();
  const bool straight_wall = params.shape == CupShape::cylinder || params.shape == CupShape::tapered;
  const double wall_step = straight_wall ? straight : 2.0 * step;
  const double rim = params.rim_inner_diameter_m / 2.0;
  const double wall = params.wall_m;
  RevolutionProfile profile = start_profile({0.0, 0.0});

  if (params.shape == CupShape::bowl) {
    // Hemispherical inside of radius `rim` centred on the axis at the equator;
    // outside the same sphere grown by the wall, standing on a flat foot.
    const double equator = h.inner_bottom_m + rim;
    const double outer = rim + wall;
    const double foot = params.foot_diameter_m / 2.0;
    const double foot_top = equator - std::sqrt(outer * outer - foot * foot);
    append_line(profile, {foot, 0.0}, straight, kOutside);
    append_line(profile, {foot, foot_top}, straight, kOutside);
    const double start_angle = std::atan2(foot_top - equator, foot);
    append_arc(profile, {0.0, equator}, -start_angle, step, kOutside);
    profile.points_rz.back() = {outer, equator};  // exact equator, so the straight wall is vertical
    append_line(profile, {outer, h.wall_top_m}, straight, kOutside);
    append_arc(profile, {rim + wall / 2.0, h.wall_top_m}, std::numbers::pi, step, kRim);
    profile.points_rz.back() = {rim, h.wall_top_m};
    append_line(profile, {rim, equator}, straight, kInside);
    append_arc(profile, {0.0, equator}, -std::numbers::pi / 2.0, step, kInside);
    profile.points_rz.back() = {0.0, h.inner_bottom_m};
    return profile;
  }

  // Cylinder, tapered and waisted: vertical outside below the inner bottom,
  // then the inner wall's curve shifted out by the wall thickness.
  const double base = bottom_inner_radius(params) + wall;
  append_line(profile, {base, 0.0}, straight, kOutside);
  append_line(profile, {base, h.inner_bottom_m}, straight, kOutside);
  const auto wall_point = [&](double t, double shift) {
    const double z = h.inner_bottom_m + (h.wall_top_m - h.inner_bottom_m) * t;
    return Eigen::Vector2d(wall_radius_at(params, z) + shift, z);
  };
  append_curve(profile, [&](double t) { return wall_point(t, wall); }, wall_step, kOutside);
  append_arc(profile, {rim + wall / 2.0, h.wall_top_m}, std::numbers::pi, step, kRim);
  profile.points_rz.back() = {rim, h.wall_top_m};
  append_curve(profile, [&](double t) { return wall_point(1.0 - t, 0.0); }, wall_step, kInside);
  append_line(profile, {0.0, h.inner_bottom_m}, straight, kInside);
  return profile;
}

const char* shape_words(CupShape shape) {
  switch (shape) {
    case CupShape::cylinder:
      return "straight cylindrical cup";
    case CupShape::tapered:
      return "tapered cup, wider at the rim";
    case CupShape::bowl:
      return "bowl: straight wall over a hemispherical bottom, on a flat foot";
    case CupShape::waisted:
      return "waisted cup (non-convex): the inner wall narrows smoothly to a waist at mid-height";
  }
  return "cup";
}

std::string describe(const CupParams& params) {
  std::ostringstream text;
  text.setf(std::ios::fixed);
  text.precision(3);
  text << "Exp 2 " << shape_words(params.shape) << ". Inner diameter " << params.rim_inner_diameter_m
       << " m at the rim";
  if (params.shape == CupShape::tapered) text << ", " << params.bottom_inner_diameter_m << " m at the bottom";
  if (params.shape == CupShape::waisted) {
    text << " and at the bottom, " << params.waist_inner_diameter_m << " m at the waist";
  }
  if (params.shape == CupShape::bowl) {
    text << ", hemispherical bottom of radius " << params.rim_inner_diameter_m / 2.0 << " m, foot diameter "
         << params.foot_diameter_m << " m";
  }
  const CupHeights h = heights_of(params);
  text << "; depth " << params.depth_m << " m from the rim top (z = " << h.rim_top_m
       << " m) to the inner bottom (z = " << h.inner_bottom_m << " m); wall " << params.wall_m
       << " m (horizontal), rim rounded as a half circle of that diameter; solid base " << params.bottom_m
       << " m thick. Axis along z.";
  if (params.handle_thickness_m > 0.0)
    text << " Handle on the +x side: a ring of " << params.handle_diameter_m << " m in the xz plane, "
         << params.handle_thickness_m << " m thick, fused with the outer wall at mid-height.";
  return text.str();
}

}  // namespace

void CupParams::validate() const {
  const auto fail = [](const std::string& field, const std::string& rule) {
    throw std::invalid_argument("CupParams." + field + " " + rule);
  };
  if (!(rim_inner_diameter_m > 0.0)) fail("rim_inner_diameter_m", "must be > 0");
  if (!(wall_m > 0.0)) fail("wall_m", "must be > 0");
  if (!(bottom_m > 0.0)) fail("bottom_m", "must be > 0");
  if (!(profile_step_m > 0.0)) fail("profile_step_m", "must be > 0");
  if (segments < 8) fail("segments", "must be >= 8");
  if (!(depth_m > wall_m)) fail("depth_m", "must exceed wall_m");
  if (shape == CupShape::tapered && !(bottom_inner_diameter_m > 0.0)) fail("bottom_inner_diameter_m", "must be > 0");
  if (shape == CupShape::waisted &&
      !(waist_inner_diameter_m > 0.0 && waist_inner_diameter_m < rim_inner_diameter_m)) {
    fail("waist_inner_diameter_m", "must be > 0 and below rim_inner_diameter_m");
  }
  if (handle_thickness_m != 0.0) {
    if (shape != CupShape::cylinder) fail("handle_thickness_m", "a handle needs the straight cylinder");
    if (!(handle_thickness_m > 0.0 && handle_thickness_m / 2.0 < wall_m))
      fail("handle_thickness_m", "must be > 0 and fuse inside the wall (thickness / 2 < wall_m)");
    const double reach = handle_diameter_m / 2.0 + handle_thickness_m / 2.0;
    if (!(handle_diameter_m > handle_thickness_m && 2.0 * reach < depth_m))
      fail("handle_diameter_m", "must exceed the thickness and fit the cup's height");
  }
  if (shape == CupShape::bowl) {
    if (!(depth_m - wall_m / 2.0 > rim_inner_diameter_m / 2.0)) {
      fail("depth_m", "must leave a straight wall above the bowl's hemisphere (depth > rim radius + wall/2)");
    }
    const double outer = rim_inner_diameter_m / 2.0 + wall_m;
    const double equator = bottom_m + rim_inner_diameter_m / 2.0;
    const double foot = foot_diameter_m / 2.0;
    if (!(foot > 0.0 && foot < outer && equator - std::sqrt(outer * outer - foot * foot) > 0.0)) {
      fail("foot_diameter_m", "must put the foot's top on the outer hemisphere above the ground");
    }
  }
}

double cup_inner_radius_at(const CupParams& params, double z_m) {
  const CupHeights h = heights_of(params);
  if (z_m < h.inner_bottom_m || z_m > h.wall_top_m) return std::numeric_limits<double>::quiet_NaN();
  if (params.shape == CupShape::bowl) {
    const double rim = params.rim_inner_diameter_m / 2.0;
    const double below_equator = h.inner_bottom_m + rim - z_m;
    if (below_equator > 0.0) return std::sqrt(rim * rim - below_equator * below_equator);
  }
  return wall_radius_at(params, z_m);
}

GeneratedObject build_cup(const CupParams& params, const std::string& name) {
  params.validate();
  RevolvedMesh revolved = revolve_profile(cup_profile(params), params.segments);
  round_to_float(revolved.mesh);
  std::vector<int> inside;
  for (Eigen::Index f = 0; f < revolved.face_tags.size(); ++f) {
    if (revolved.face_tags[f] == kInside) inside.push_back(static_cast<int>(f));
  }
  GeneratedObject object;
  object.truth.name = name;
  object.truth.mesh = revolved.mesh;
  // The handle stays outside: the inside's faces come through the union as they are.
  object.truth.regions["inside"] = core::submesh(
      revolved.mesh, Eigen::Map<const Eigen::VectorXi>(inside.data(), static_cast<Eigen::Index>(inside.size())));
  if (params.handle_thickness_m > 0.0) {
    const CupHeights h = heights_of(params);
    const double ring = params.handle_diameter_m / 2.0;
    const double outer = params.rim_inner_diameter_m / 2.0 + params.wall_m;
    // The ring's inner centre line runs on the outer wall: half its section is in the wall.
    const Eigen::Vector3d center(outer + ring, 0.0, (h.inner_bottom_m + h.rim_top_m) / 2.0);
    constexpr int kRingSegments = 48, kTubeSegments = 16;
    object.truth.mesh = geometry::mesh_union(
        {revolved.mesh, torus_mesh(center, Eigen::Vector3d::UnitY(), ring, params.handle_thickness_m / 2.0,
                                   kRingSegments, kTubeSegments)});
    round_to_float(object.truth.mesh);
  }
  object.description = describe(params);
  object.region_descriptions["inside"] = "inner wall and inner bottom (not the rim top, not the outside)";
  add_exposed_region(object);
  return object;
}

}  // namespace palpate::objects
