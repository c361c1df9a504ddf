// The committed ground-truth objects of data/objects/: each loads, bounds a
// solid, has the size the catalog says, and its regions are its own faces.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <set>

#include "palpate/core/ground_truth.hpp"
#include "palpate/geometry/mesh_validity.hpp"
#include "palpate/objects/object_catalog.hpp"

namespace palpate::objects {
namespace {

namespace fs = std::filesystem;

const fs::path kObjectsDir = fs::path(PALPATE_DATA_DIR) / "objects";

/// Float coordinates in the PLY files: 1e-6 m covers their rounding and more.
constexpr double kFileTolerance_m = 1e-6;

/// Each committed object, loaded once for all the tests.
const core::GroundTruthObject& committed(const std::string& name) {
  static std::map<std::string, core::GroundTruthObject> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, core::load_ground_truth(kObjectsDir / (name + ".yaml"))).first;
  return it->second;
}

/// Enclosed volume by the divergence theorem (signed, m³): cheaper than
/// check_mesh_validity, which the watertightness test runs once per object.
double enclosed_volume(const core::TriangleMesh& mesh) {
  double six_volumes = 0.0;
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.faces(f, 0));
    const Eigen::Vector3d b = mesh.vertices.row(mesh.faces(f, 1));
    const Eigen::Vector3d c = mesh.vertices.row(mesh.faces(f, 2));
    six_volumes += a.dot(b.cross(c));
  }
  return six_volumes / 6.0;
}

double radius_xy(const core::TriangleMesh& mesh, Eigen::Index v) {
  return std::hypot(mesh.vertices(v, 0), mesh.vertices(v, 1));
}

double max_radius_xy(const core::TriangleMesh& mesh) {
  double best = 0.0;
  for (Eigen::Index v = 0; v < mesh.num_vertices(); ++v) best = std::max(best, radius_xy(mesh, v));
  return best;
}

/// A face as its three corners, rotated to start at the smallest (winding kept).
using FaceKey = std::array<double, 9>;
FaceKey face_key(const core::TriangleMesh& mesh, Eigen::Index f) {
  std::array<std::array<double, 3>, 3> corners;
  for (int k = 0; k < 3; ++k) {
    for (int c = 0; c < 3; ++c) corners[k][c] = mesh.vertices(mesh.faces(f, k), c);
  }
  int first = 0;
  for (int k = 1; k < 3; ++k) {
    if (corners[k] < corners[first]) first = k;
  }
  FaceKey key;
  for (int k = 0; k < 3; ++k) {
    for (int c = 0; c < 3; ++c) key[3 * k + c] = corners[(first + k) % 3][c];
  }
  return key;
}

class CommittedObject : public ::testing::TestWithParam<std::string> {};

// ctest runs every test in its own process: each test loads what it needs,
// and the expensive check (self-intersections) runs once per object.
TEST_P(CommittedObject, LoadsAsAWatertightSolidInOnePieceOnTheGround) {
  const core::GroundTruthObject& object = committed(GetParam());
  EXPECT_EQ(object.name, GetParam());
  EXPECT_GT(object.mesh.num_faces(), 1000);
  const geometry::MeshValidity validity = geometry::check_mesh_validity(object.mesh);
  EXPECT_TRUE(validity.oriented_manifold);
  EXPECT_TRUE(validity.closed);
  EXPECT_TRUE(validity.self_intersection_free);
  EXPECT_TRUE(validity.outward_oriented);
  EXPECT_GT(validity.volume_m3, 0.0);
  EXPECT_NEAR(enclosed_volume(object.mesh), validity.volume_m3, 1e-12);
  EXPECT_EQ(validity.connected_components, 1u);
  EXPECT_EQ(object.mesh.vertices.col(2).minCoeff(), 0.0);
}

/// The regions the thesis' experiments score, besides `all`, and `exposed`,
/// which every object has.
std::set<std::string> expected_regions(const std::string& name) {
  if (name == "table-bump") return {"top", "exposed"};
  if (name.rfind("cup", 0) == 0 || name.rfind("mug", 0) == 0) return {"inside", "exposed"};
  return {"exposed"};
}

TEST_P(CommittedObject, RegionsAreNonEmptySetsOfTheObjectsFaces) {
  const core::GroundTruthObject& object = committed(GetParam());
  std::set<std::string> names;
  for (const auto& [name, region] : object.regions) names.insert(name);
  EXPECT_EQ(names, expected_regions(GetParam()));
  std::set<FaceKey> object_faces;
  for (Eigen::Index f = 0; f < object.mesh.num_faces(); ++f) object_faces.insert(face_key(object.mesh, f));
  for (const auto& [name, region] : object.regions) {
    EXPECT_GT(region.num_faces(), 0) << name;
    // `exposed` is the whole surface of an object that stands on a point (the spheres).
    if (name != "exposed") {
      EXPECT_LT(region.num_faces(), object.mesh.num_faces()) << name;
    }
    EXPECT_LE(region.num_faces(), object.mesh.num_faces()) << name;
    std::size_t foreign = 0;
    for (Eigen::Index f = 0; f < region.num_faces(); ++f) foreign += object_faces.count(face_key(region, f)) == 0;
    EXPECT_EQ(foreign, 0u) << "faces of region " << name << " that the object does not have";
  }
}

INSTANTIATE_TEST_SUITE_P(DataObjects, CommittedObject, ::testing::ValuesIn(object_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           for (char& c : name) c = (c == '-') ? '_' : c;
                           return name;
                         });

TEST(CommittedObjects, FilesAreSmallEnoughToCommit) {
  int files = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(kObjectsDir)) {
    EXPECT_LT(entry.file_size(), 2'000'000u) << entry.path();
    ++files;
  }
  EXPECT_GE(files, 2 * static_cast<int>(object_names().size()));
}

TEST(CommittedObjects, TableTopIsThirtyCentimetresSquare) {
  const TableBumpParams params = table_bump_params();
  const core::GroundTruthObject& table = committed("table-bump");
  const core::TriangleMesh& top = table.regions.at("top");
  EXPECT_NEAR(params.top_size_m, 0.30, 1e-12);
  for (int axis = 0; axis < 2; ++axis) {
    EXPECT_NEAR(top.vertices.col(axis).minCoeff(), -0.15, kFileTolerance_m);
    EXPECT_NEAR(top.vertices.col(axis).maxCoeff(), 0.15, kFileTolerance_m);
    EXPECT_NEAR(table.mesh.vertices.col(axis).maxCoeff() - table.mesh.vertices.col(axis).minCoeff(), 0.30,
                kFileTolerance_m);
  }
  // The top region is the top face only: nothing below the top plane.
  EXPECT_NEAR(top.vertices.col(2).minCoeff(), params.height_m, kFileTolerance_m);
}

TEST(CommittedObjects, TableBumpTruthMatchesTheMesh) {
  const TableBumpParams params = table_bump_params();
  const core::GroundTruthObject& table = committed("table-bump");
  ASSERT_TRUE(table.bump.has_value());
  const core::BumpTruth& bump = *table.bump;
  EXPECT_NEAR(bump.center.x(), params.bump_offset_m.x(), 1e-12);
  EXPECT_NEAR(bump.center.y(), params.bump_offset_m.y(), 1e-12);
  EXPECT_NEAR(bump.center.z(), params.height_m, 1e-12);
  EXPECT_NEAR(bump.radius_m, 0.015, 1e-12);
  EXPECT_NEAR(bump.height_m, 0.010, 1e-12);
  EXPECT_EQ(bump.plane_normal, Eigen::Vector3d::UnitZ());

  // The top's highest vertex is the apex: bump centre + height along the normal.
  const core::TriangleMesh& top = table.regions.at("top");
  Eigen::Index apex = 0;
  top.vertices.col(2).maxCoeff(&apex);
  const Eigen::Vector3d expected_apex = bump.center + bump.height_m * bump.plane_normal;
  EXPECT_LT((top.vertices.row(apex).transpose() - expected_apex).norm(), kFileTolerance_m);

  // Every vertex of the top lies on the raised-cosine surface.
  int on_bump = 0;
  for (Eigen::Index v = 0; v < top.num_vertices(); ++v) {
    const double r = std::hypot(top.vertices(v, 0) - bump.center.x(), top.vertices(v, 1) - bump.center.y());
    const double expected =
        r < bump.radius_m ? bump.height_m * 0.5 * (1.0 + std::cos(std::numbers::pi * r / bump.radius_m)) : 0.0;
    EXPECT_NEAR(top.vertices(v, 2) - bump.center.z(), expected, kFileTolerance_m);
    on_bump += r < bump.radius_m;
  }
  // Fine enough to be smooth: edges of about 2.5 mm over a 15 mm radius.
  EXPECT_GT(on_bump, 80);
}

TEST(CommittedObjects, SpheresAreFusedIntoOneSurface) {
  const SphereUnionParams params = spheres_params();
  const core::TriangleMesh& mesh = committed("spheres").mesh;
  ASSERT_GE(params.spheres.size(), 4u);
  ASSERT_LE(params.spheres.size(), 6u);
  double sum_of_areas = 0.0;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9);
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-1e9);
  for (const Sphere& sphere : params.spheres) {
    EXPECT_GE(sphere.radius_m, 0.03);
    EXPECT_LE(sphere.radius_m, 0.08);
    sum_of_areas += 4.0 * std::numbers::pi * sphere.radius_m * sphere.radius_m;
    lo = lo.cwiseMin(sphere.center_m - Eigen::Vector3d::Constant(sphere.radius_m));
    hi = hi.cwiseMax(sphere.center_m + Eigen::Vector3d::Constant(sphere.radius_m));
  }
  // One connected surface (checked for every object above) with less area
  // than its spheres: the overlaps are gone.
  EXPECT_LT(core::surface_area(mesh), 0.9 * sum_of_areas);

  // Inscribed facets of 3.5 mm sag under 0.1 mm: the mesh's box is the spheres' box.
  const Eigen::Vector3d mesh_lo = mesh.vertices.colwise().minCoeff();
  const Eigen::Vector3d mesh_hi = mesh.vertices.colwise().maxCoeff();
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_NEAR(mesh_lo[axis], lo[axis], 5e-4) << "axis " << axis;
    EXPECT_NEAR(mesh_hi[axis], hi[axis], 5e-4) << "axis " << axis;
  }
  // Every vertex is on the union's surface: on one sphere and inside none
  // (a soup would keep vertices buried inside other spheres).
  for (Eigen::Index v = 0; v < mesh.num_vertices(); ++v) {
    double signed_distance = 1e9;
    for (const Sphere& sphere : params.spheres) {
      signed_distance =
          std::min(signed_distance, (mesh.vertices.row(v).transpose() - sphere.center_m).norm() - sphere.radius_m);
    }
    ASSERT_NEAR(signed_distance, 0.0, 2e-4) << "vertex " << v;
  }
}

TEST(CommittedObjects, CupsHaveTheirInnerShapeDepthAndWall) {
  for (int number = 1; number <= 4; ++number) {
    SCOPED_TRACE("cup" + std::to_string(number));
    const CupParams params = cup_params(number);
    const core::GroundTruthObject& cup = committed("cup" + std::to_string(number));
    const core::TriangleMesh& inside = cup.regions.at("inside");

    // Sized for the hand: wider than its row of fingers (0.134 m), narrower
    // than its bent fingertips' rest span (0.17 m), deep enough for the fingers.
    const double rim_inner_diameter = 2.0 * max_radius_xy(inside);
    EXPECT_NEAR(rim_inner_diameter, params.rim_inner_diameter_m, 2e-6);
    EXPECT_GE(rim_inner_diameter, 0.14);
    EXPECT_LE(rim_inner_diameter, 0.17);
    const double depth = cup.mesh.vertices.col(2).maxCoeff() - inside.vertices.col(2).minCoeff();
    EXPECT_NEAR(depth, params.depth_m, kFileTolerance_m);
    EXPECT_GE(depth, 0.10);
    EXPECT_LE(depth, 0.12);
    const double wall = max_radius_xy(cup.mesh) - max_radius_xy(inside);
    EXPECT_NEAR(wall, params.wall_m, 2e-6);
    EXPECT_GE(wall, 0.004 - 1e-6);
    EXPECT_LE(wall, 0.005 + 1e-6);
    EXPECT_NEAR(inside.vertices.col(2).minCoeff(), params.bottom_m, kFileTolerance_m);

    // Every vertex of `inside` is on the intended inner profile (the flat
    // bottom's vertices sit at the bottom height, inside its radius): no rim,
    // no outside.
    const double wall_top = params.bottom_m + params.depth_m - params.wall_m / 2.0;
    for (Eigen::Index v = 0; v < inside.num_vertices(); ++v) {
      // Clamped: float rounding may lift the top ring a hair above the wall's top.
      const double z = std::clamp(inside.vertices(v, 2), params.bottom_m, wall_top);
      const double r = radius_xy(inside, v);
      if (std::abs(z - params.bottom_m) < kFileTolerance_m) {
        EXPECT_LE(r, cup_inner_radius_at(params, params.bottom_m) + kFileTolerance_m);
      } else {
        ASSERT_NEAR(r, cup_inner_radius_at(params, z), 2e-6) << "vertex " << v << " at z = " << z;
      }
    }
  }
}

TEST(CommittedObjects, CupShapesDifferAsTheSeedsDo) {
  const auto radius_at_fraction = [](int number, double fraction) {
    const CupParams params = cup_params(number);
    const double rim_top = params.bottom_m + params.depth_m;
    return cup_inner_radius_at(params, params.bottom_m + fraction * (rim_top - params.wall_m / 2.0 - params.bottom_m));
  };
  EXPECT_DOUBLE_EQ(radius_at_fraction(1, 0.01), radius_at_fraction(1, 0.99));  // straight
  EXPECT_LT(radius_at_fraction(2, 0.01), radius_at_fraction(2, 0.99));        // tapered, wider at the rim
  EXPECT_LT(radius_at_fraction(3, 0.05), 0.5 * radius_at_fraction(3, 0.99));  // bowl: rounded bottom
  EXPECT_LT(radius_at_fraction(4, 0.5), radius_at_fraction(4, 0.99));         // waisted: non-convex
  EXPECT_LT(radius_at_fraction(4, 0.5), radius_at_fraction(4, 0.01));
}

TEST(CommittedObjects, VacuumRobotIsAPocketedDisk) {
  const VacuumRobotParams params = vacuum_robot_params();
  const core::GroundTruthObject& robot = committed("vacuum-robot");
  const core::TriangleMesh& mesh = robot.mesh;
  EXPECT_NEAR(2.0 * max_radius_xy(mesh), 0.34, kFileTolerance_m);
  EXPECT_NEAR(mesh.vertices.col(2).maxCoeff(), 0.09, kFileTolerance_m);

  // Volume: the rounded disk (Pappus for the fillet) minus the part of the
  // body the pocket box takes, integrated over the pocket's footprint.
  const double radius = params.diameter_m / 2.0;
  const double fillet = params.top_edge_radius_m;
  const double fillet_loss_area = fillet * fillet * (1.0 - std::numbers::pi / 4.0);
  const double fillet_loss_centroid = radius - fillet + fillet / (6.0 * (1.0 - std::numbers::pi / 4.0));
  const double body = std::numbers::pi * radius * radius * params.height_m -
                      2.0 * std::numbers::pi * fillet_loss_centroid * fillet_loss_area;
  const auto body_height_at = [&](double r) {
    if (r <= radius - fillet) return params.height_m;
    if (r >= radius) return 0.0;
    const double d = r - (radius - fillet);
    return params.height_m - fillet + std::sqrt(fillet * fillet - d * d);
  };
  const double floor_z = params.height_m - params.pocket_depth_m;
  const int cells = 600;
  const double x0 = -radius;
  const double x1 = -radius + params.pocket_reach_m;
  const double y0 = -params.pocket_width_m / 2.0;
  double pocket = 0.0;
  for (int i = 0; i < cells; ++i) {
    for (int j = 0; j < cells; ++j) {
      const double x = x0 + (x1 - x0) * (i + 0.5) / cells;
      const double y = y0 + params.pocket_width_m * (j + 0.5) / cells;
      pocket += std::max(0.0, body_height_at(std::hypot(x, y)) - floor_z);
    }
  }
  pocket *= (x1 - x0) * params.pocket_width_m / (cells * cells);
  // 128 segments around inscribe the circle: 0.04 % less area; 0.5 % covers it.
  EXPECT_NEAR(enclosed_volume(mesh), body - pocket, 0.005 * (body - pocket));
  EXPECT_GT(pocket, 0.0003);  // the pocket is there: about 0.12 × 0.08 × 0.05 m, less the rim's curve

  // The pocket floor is flat at its depth, inside the footprint.
  int on_floor = 0;
  for (Eigen::Index v = 0; v < mesh.num_vertices(); ++v) {
    if (std::abs(mesh.vertices(v, 2) - floor_z) > kFileTolerance_m) continue;
    ++on_floor;
    EXPECT_LE(mesh.vertices(v, 0), x1 + kFileTolerance_m);
    EXPECT_LE(std::abs(mesh.vertices(v, 1)), params.pocket_width_m / 2.0 + kFileTolerance_m);
  }
  EXPECT_GT(on_floor, 50);
}

TEST(CommittedObjects, MailboxHasItsBodyRoofAndFlag) {
  const MailboxParams params = mailbox_params();
  const core::TriangleMesh& mesh = committed("mailbox").mesh;
  const Eigen::Vector3d lo = mesh.vertices.colwise().minCoeff();
  const Eigen::Vector3d hi = mesh.vertices.colwise().maxCoeff();
  EXPECT_NEAR(lo.x(), -params.length_m / 2.0, kFileTolerance_m);
  EXPECT_NEAR(hi.x(), params.length_m / 2.0, kFileTolerance_m);
  EXPECT_NEAR(lo.y(), -params.width_m / 2.0, kFileTolerance_m);
  // The flag sticks out on +y and above the roof.
  EXPECT_NEAR(hi.y(), params.width_m / 2.0 + params.flag_gap_m + params.flag_thickness_m + 0.0005, kFileTolerance_m);
  EXPECT_NEAR(hi.z(), params.flag_top_m, kFileTolerance_m);
  EXPECT_GT(params.flag_top_m, params.height_m);
  // Real-mailbox size, within the brief's 0.45 × 0.17 × 0.22 m.
  EXPECT_LE(params.length_m, 0.45);
  EXPECT_LE(params.width_m, 0.17);
  EXPECT_LE(params.height_m, 0.22);

  // Volume: the body's cross-section (walls, half-circle roof as the
  // inscribed polygon: under 0.1 % less) times its length, plus the flag's
  // few cm³; the roof is at its height.
  const double half_width = params.width_m / 2.0;
  const double section = params.width_m * (params.height_m - half_width) + std::numbers::pi * half_width * half_width / 2.0;
  const double body = section * params.length_m;
  const double volume = enclosed_volume(mesh);
  EXPECT_GT(volume, 0.998 * body);
  EXPECT_LT(volume, body + 5e-5);
  int on_roof_top = 0;
  for (Eigen::Index v = 0; v < mesh.num_vertices(); ++v) {
    on_roof_top += std::abs(mesh.vertices(v, 2) - params.height_m) < kFileTolerance_m;
  }
  EXPECT_GT(on_roof_top, 20);
}

}  // namespace
}  // namespace palpate::objects
