#include "palpate/objects/mailbox.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "palpate/geometry/mesh_boolean.hpp"
#include "palpate/geometry/mesh_remeshing.hpp"
#include "primitive_meshes.hpp"

namespace palpate::objects {
namespace {

// Flag layout near the back (−x) end; the small offsets keep the faces of the
// fused pieces out of each other's planes.
constexpr double kFlagFromBack_m = 0.04;
constexpr double kPivotHeight_m = 0.09;
constexpr double kPivotHalfHeight_m = 0.015;
constexpr double kPivotMargin_m = 0.005;  // pivot block wider than the arm, and sunk into the wall
constexpr double kOverlap_m = 0.001;

/// The body: the "tombstone" cross-section (walls, half-circle roof) in the
/// (y, z) plane swept along x. Only the roof is subdivided: the final
/// remeshing refines the flat parts, and few vertices keep clear of
/// near-coincidences with the flag's pieces (a vertex 1e-17 off a piece's
/// plane makes the exact union build an edge that short).
core::TriangleMesh body_mesh(const MailboxParams& params) {
  const double half_width = params.width_m / 2.0;
  const double roof_base = params.height_m - half_width;
  // Counter-clockwise seen from +x: floor, right wall, roof, left wall.
  std::vector<Eigen::Vector2d> outline{{-half_width, 0.0}, {half_width, 0.0}};
  const int arc_pieces = static_cast<int>(std::ceil(std::numbers::pi * half_width / params.edge_m));
  for (int k = 0; k < arc_pieces; ++k) {
    const double angle = std::numbers::pi * k / arc_pieces;
    outline.emplace_back(half_width * std::cos(angle), roof_base + half_width * std::sin(angle));
  }
  outline.emplace_back(-half_width, roof_base);
  Prism prism = prism_mesh(outline, {-params.length_m / 2.0, params.length_m / 2.0}, {}, {});
  // Prism frame (u, v, w) = (y, z, x): a cyclic permutation, so the winding stays outward.
  core::TriangleMesh& mesh = prism.mesh;
  for (Eigen::Index v = 0; v < mesh.num_vertices(); ++v) {
    const Eigen::Vector3d uvw = mesh.vertices.row(v);
    mesh.vertices.row(v) << uvw.z(), uvw.x(), uvw.y();
  }
  return mesh;
}

std::string describe(const MailboxParams& params) {
  std::ostringstream text;
  text.setf(std::ios::fixed);
  text.precision(3);
  const double half_width = params.width_m / 2.0;
  text << "Exp 3 mailbox: body " << params.length_m << " m long (x) and " << params.width_m
       << " m wide (y), flat walls up to z = " << params.height_m - half_width
       << " m under a half-cylinder roof of radius " << half_width << " m (top at z = " << params.height_m
       << " m); a raised flag on the +y side near the back (-x end): a vertical arm " << params.flag_arm_width_m
       << " x " << params.flag_thickness_m << " m held " << params.flag_gap_m
       << " m off the wall by a pivot block at z = " << kPivotHeight_m << " m, carrying a plate "
       << params.flag_plate_length_m << " m (x) x " << params.flag_plate_height_m
       << " m (z) pointing to +x, top at z = " << params.flag_top_m << " m. Sharp edges throughout.";
  return text.str();
}

}  // namespace

void MailboxParams::validate() const {
  const auto fail = [](const std::string& field, const std::string& rule) {
    throw std::invalid_argument("MailboxParams." + field + " " + rule);
  };
  if (!(length_m > 2.0 * kFlagFromBack_m + flag_arm_width_m + flag_plate_length_m)) {
    fail("length_m", "must leave room for the flag");
  }
  if (!(width_m > 0.0)) fail("width_m", "must be > 0");
  if (!(height_m - width_m / 2.0 > kPivotHeight_m + kPivotHalfHeight_m)) {
    fail("height_m", "must put the roof above the flag's pivot block (height - width/2 > 0.105 m)");
  }
  if (!(flag_arm_width_m > 0.0)) fail("flag_arm_width_m", "must be > 0");
  if (!(flag_thickness_m > 2.0 * kOverlap_m)) fail("flag_thickness_m", "must be > 0.002 m");
  if (!(flag_gap_m > 0.0)) fail("flag_gap_m", "must be > 0");
  if (!(flag_plate_length_m > 0.0)) fail("flag_plate_length_m", "must be > 0");
  if (!(flag_plate_height_m > 0.0 && flag_top_m - flag_plate_height_m > kPivotHeight_m + kPivotHalfHeight_m)) {
    fail("flag_plate_height_m", "must be > 0 and keep the plate above the pivot block");
  }
  if (!(edge_m > 0.0)) fail("edge_m", "must be > 0");
}

GeneratedObject build_mailbox(const MailboxParams& params) {
  params.validate();
  const double wall_y = params.width_m / 2.0;
  const double arm_x = -params.length_m / 2.0 + kFlagFromBack_m;
  const double arm_y = wall_y + params.flag_gap_m;  // the arm's inner face

  const core::TriangleMesh pivot =
      box_mesh({arm_x - kPivotMargin_m, wall_y - kPivotMargin_m, kPivotHeight_m - kPivotHalfHeight_m},
               {arm_x + params.flag_arm_width_m + kPivotMargin_m, arm_y + kOverlap_m, kPivotHeight_m + kPivotHalfHeight_m});
  const core::TriangleMesh arm =
      box_mesh({arm_x, arm_y, kPivotHeight_m - kPivotHalfHeight_m + kPivotMargin_m},
               {arm_x + params.flag_arm_width_m, arm_y + params.flag_thickness_m, params.flag_top_m - 2.0 * kOverlap_m});
  // The plate is a hair thicker than the arm and starts a hair past its back edge.
  const core::TriangleMesh plate =
      box_mesh({arm_x + 2.0 * kOverlap_m, arm_y - kOverlap_m / 2.0, params.flag_top_m - params.flag_plate_height_m},
               {arm_x + 2.0 * kOverlap_m + params.flag_plate_length_m,
                arm_y + params.flag_thickness_m + kOverlap_m / 2.0, params.flag_top_m});

  GeneratedObject object;
  object.truth.name = "mailbox";
  geometry::RemeshOptions remesh;
  remesh.target_edge_m = params.edge_m;
  object.truth.mesh = geometry::remesh_isotropic(geometry::mesh_union({body_mesh(params), pivot, arm, plate}), remesh);
  round_to_float(object.truth.mesh);
  object.description = describe(params);
  add_exposed_region(object);
  return object;
}

}  // namespace palpate::objects
