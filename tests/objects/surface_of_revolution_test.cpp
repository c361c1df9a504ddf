#include "palpate/objects/surface_of_revolution.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "palpate/geometry/mesh_validity.hpp"

namespace palpate::objects {
namespace {

/// Closed cylinder of radius r and height h: bottom (tag 0), side (1), top (2).
RevolutionProfile cylinder_profile(double r, double h, double step) {
  RevolutionProfile profile = start_profile({0.0, 0.0});
  append_line(profile, {r, 0.0}, step, 0);
  append_line(profile, {r, h}, step, 1);
  append_line(profile, {0.0, h}, step, 2);
  return profile;
}

TEST(SurfaceOfRevolution, CylinderIsWatertightWithThePrismVolume) {
  const double r = 0.05;
  const double h = 0.1;
  const int segments = 64;
  const RevolvedMesh revolved = revolve_profile(cylinder_profile(r, h, 0.01), segments);
  const geometry::MeshValidity validity = geometry::check_mesh_validity(revolved.mesh);
  ASSERT_TRUE(validity.watertight()) << validity.first_failure();
  // The mesh is the prism over the inscribed regular 64-gon.
  const double polygon_area = 0.5 * segments * r * r * std::sin(2.0 * std::numbers::pi / segments);
  EXPECT_NEAR(validity.volume_m3, polygon_area * h, 1e-15);
  EXPECT_EQ(validity.connected_components, 1u);
}

TEST(SurfaceOfRevolution, FacesCarryTheirSegmentsTags) {
  const int segments = 32;
  const RevolvedMesh revolved = revolve_profile(cylinder_profile(0.05, 0.1, 0.01), segments);
  ASSERT_EQ(revolved.face_tags.size(), revolved.mesh.num_faces());
  const Eigen::MatrixX3d normals = core::face_normals(revolved.mesh);
  int side_faces = 0;
  for (Eigen::Index f = 0; f < revolved.mesh.num_faces(); ++f) {
    const int tag = revolved.face_tags[f];
    if (tag == 0) {
      EXPECT_NEAR(normals(f, 2), -1.0, 1e-12);
    } else if (tag == 2) {
      EXPECT_NEAR(normals(f, 2), 1.0, 1e-12);
    } else {
      EXPECT_NEAR(normals(f, 2), 0.0, 1e-12);
      ++side_faces;
    }
  }
  // 10 side segments of 1 cm, two triangles each per step around.
  EXPECT_EQ(side_faces, 10 * 2 * segments);
}

TEST(SurfaceOfRevolution, QuarterTurnsLieExactlyOnTheAxesPlanes) {
  const RevolvedMesh revolved = revolve_profile(cylinder_profile(0.05, 0.1, 0.1), 8);
  int on_x_axis_plane = 0;
  for (Eigen::Index v = 0; v < revolved.mesh.num_vertices(); ++v) {
    if (revolved.mesh.vertices(v, 1) == 0.0) ++on_x_axis_plane;
  }
  // Two poles, and at θ = 0 and θ = π the ring vertices of every off-axis point.
  EXPECT_EQ(on_x_axis_plane, 2 + 2 * 2);
}

TEST(SurfaceOfRevolution, ArcEndsWhereItShould) {
  RevolutionProfile profile = start_profile({0.0, 0.0});
  append_line(profile, {0.1, 0.0}, 0.01, 0);
  append_arc(profile, {0.0, 0.0}, std::numbers::pi / 2.0, 0.001, 0);
  EXPECT_NEAR(profile.points_rz.back().x(), 0.0, 1e-15);
  EXPECT_NEAR(profile.points_rz.back().y(), 0.1, 1e-15);
  for (std::size_t i = 1; i < profile.points_rz.size(); ++i) {
    EXPECT_LE((profile.points_rz[i] - profile.points_rz[i - 1]).norm(), 0.01 + 1e-12);
  }
}

TEST(SurfaceOfRevolution, CurveChordsStayUnderTheStep) {
  RevolutionProfile profile = start_profile({0.0, 0.0});
  append_line(profile, {0.05, 0.0}, 1.0, 0);
  append_curve(profile, [](double t) { return Eigen::Vector2d(0.05 + 0.02 * std::sin(std::numbers::pi * t), 0.1 * t); },
               0.002, 1);
  EXPECT_DOUBLE_EQ(profile.points_rz.back().y(), 0.1);
  EXPECT_GE(profile.points_rz.size(), 2u + 50u);  // the curve is over 0.1 m long
  for (std::size_t i = 2; i < profile.points_rz.size(); ++i) {
    EXPECT_LE((profile.points_rz[i] - profile.points_rz[i - 1]).norm(), 0.002);
  }
}

TEST(SurfaceOfRevolution, ValidateNamesTheBadPoint) {
  RevolutionProfile open = start_profile({0.0, 0.0});
  append_line(open, {0.1, 0.0}, 1.0, 0);
  append_line(open, {0.1, 0.1}, 1.0, 0);
  EXPECT_THROW(open.validate(), std::invalid_argument);  // ends off the axis
  try {
    open.validate();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "RevolutionProfile: point 2 must lie on the axis (r = 0)");
  }
  RevolutionProfile crossing{{{0.0, 0.0}, {0.1, 0.0}, {-0.1, 0.1}, {0.0, 0.1}}, {0, 0, 0}};
  EXPECT_THROW(crossing.validate(), std::invalid_argument);
  RevolutionProfile untagged{{{0.0, 0.0}, {0.1, 0.0}, {0.0, 0.1}}, {0}};
  EXPECT_THROW(untagged.validate(), std::invalid_argument);
  EXPECT_THROW(static_cast<void>(revolve_profile(cylinder_profile(0.05, 0.1, 0.1), 2)), std::invalid_argument);
}

}  // namespace
}  // namespace palpate::objects
