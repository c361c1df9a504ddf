#include "palpate/objects/vacuum_robot.hpp"

#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "palpate/geometry/mesh_boolean.hpp"
#include "palpate/geometry/mesh_remeshing.hpp"
#include "palpate/objects/surface_of_revolution.hpp"
#include "primitive_meshes.hpp"

namespace palpate::objects {
namespace {

/// Straight parts of the profile are single segments: the final remeshing
/// refines them, and few vertices keep clear of near-coincidences with the cut
/// box (a vertex 1e-17 off the box's plane makes the exact difference build an
/// edge that short).
constexpr double kWholeSegment_m = std::numeric_limits<double>::infinity();

/// The cut box overshoots the body at the back and above the top by this much,
/// so no face of the box lies in a face of the body.
constexpr double kOvershoot_m = 0.02;

std::string describe(const VacuumRobotParams& params) {
  std::ostringstream text;
  text.setf(std::ios::fixed);
  text.precision(3);
  text << "Exp 3 vacuum-cleaning robot (iRobot-Create-like): a disk " << params.diameter_m << " m in diameter and "
       << params.height_m << " m tall, top edge rounded with radius " << params.top_edge_radius_m
       << " m, with the concave box-shaped pocket of its removed dust holder at the back (-x): "
       << params.pocket_width_m << " m wide (y), reaching " << params.pocket_reach_m
       << " m in from the back rim (to x = " << -params.diameter_m / 2.0 + params.pocket_reach_m << " m), "
       << params.pocket_depth_m << " m deep, open at the top and at the back.";
  return text.str();
}

}  // namespace

void VacuumRobotParams::validate() const {
  const auto fail = [](const std::string& field, const std::string& rule) {
    throw std::invalid_argument("VacuumRobotParams." + field + " " + rule);
  };
  if (!(diameter_m > 0.0)) fail("diameter_m", "must be > 0");
  if (!(height_m > 0.0)) fail("height_m", "must be > 0");
  if (!(top_edge_radius_m > 0.0 && top_edge_radius_m < height_m && top_edge_radius_m < diameter_m / 2.0)) {
    fail("top_edge_radius_m", "must be > 0 and below the height and the radius");
  }
  if (!(pocket_width_m > 0.0 && pocket_width_m < diameter_m)) fail("pocket_width_m", "must be in (0, diameter_m)");
  if (!(pocket_reach_m > 0.0 && pocket_reach_m < diameter_m)) fail("pocket_reach_m", "must be in (0, diameter_m)");
  if (!(pocket_depth_m > 0.0 && pocket_depth_m < height_m)) fail("pocket_depth_m", "must be in (0, height_m)");
  if (!(edge_m > 0.0)) fail("edge_m", "must be > 0");
  if (segments < 8) fail("segments", "must be >= 8");
}

GeneratedObject build_vacuum_robot(const VacuumRobotParams& params) {
  params.validate();
  const double radius = params.diameter_m / 2.0;
  const double fillet = params.top_edge_radius_m;
  RevolutionProfile profile = start_profile({0.0, 0.0});
  append_line(profile, {radius, 0.0}, kWholeSegment_m, 0);
  append_line(profile, {radius, params.height_m - fillet}, kWholeSegment_m, 0);
  append_arc(profile, {radius - fillet, params.height_m - fillet}, std::numbers::pi / 2.0, params.edge_m, 0);
  profile.points_rz.back() = {radius - fillet, params.height_m};
  append_line(profile, {0.0, params.height_m}, kWholeSegment_m, 0);
  const core::TriangleMesh body = revolve_profile(profile, params.segments).mesh;

  const Eigen::Vector3d pocket_min(-radius - kOvershoot_m, -params.pocket_width_m / 2.0,
                                   params.height_m - params.pocket_depth_m);
  const Eigen::Vector3d pocket_max(-radius + params.pocket_reach_m, params.pocket_width_m / 2.0,
                                   params.height_m + kOvershoot_m);
  const core::TriangleMesh pocket = box_mesh(pocket_min, pocket_max);

  GeneratedObject object;
  object.truth.name = "vacuum-robot";
  geometry::RemeshOptions remesh;
  remesh.target_edge_m = params.edge_m;
  object.truth.mesh = geometry::remesh_isotropic(geometry::mesh_difference(body, pocket), remesh);
  round_to_float(object.truth.mesh);
  object.description = describe(params);
  add_exposed_region(object);
  return object;
}

}  // namespace palpate::objects
