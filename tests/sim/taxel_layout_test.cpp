// The taxel layout: counts at a pitch, normals outward, every taxel on the
// surface of its primitive and on the side the options ask for.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "palpate/sim/taxel_layout.hpp"

namespace palpate::sim {
namespace {

geometry::LinkPrimitive primitive_of(geometry::PrimitiveShape shape,
                                     const Eigen::Isometry3d& T_link_shape = Eigen::Isometry3d::Identity()) {
  return geometry::LinkPrimitive{3, T_link_shape, shape};
}

/// The Allegro-like phalanx: 19.6 mm toward the palm side (x), 27.5 mm wide, 38.4 mm long.
const geometry::Box kPhalanx{Eigen::Vector3d(0.0196, 0.0275, 0.0384)};

TEST(TaxelLayout, PalmFaceOfABoxHasAGridAtThePitchInsideTheFace) {
  const std::vector<geometry::LinkPrimitive> shapes = {primitive_of(kPhalanx)};
  const std::vector<Taxel> taxels = taxel_layout(shapes, {.pitch_m = 0.004});
  // ⌈27.5 / 4⌉ × ⌈38.4 / 4⌉ on the +x face only.
  ASSERT_EQ(taxels.size(), 7u * 10u);
  for (const Taxel& taxel : taxels) {
    EXPECT_EQ(taxel.link, 3);
    EXPECT_TRUE(taxel.n_link.isApprox(Eigen::Vector3d::UnitX()));
    EXPECT_DOUBLE_EQ(taxel.p_link.x(), 0.5 * kPhalanx.size_m.x());
    EXPECT_LT(std::abs(taxel.p_link.y()), 0.5 * kPhalanx.size_m.y());
    EXPECT_LT(std::abs(taxel.p_link.z()), 0.5 * kPhalanx.size_m.z());
  }
  // Neighbours are one pitch apart.
  double nearest_m = 1.0;
  for (std::size_t j = 1; j < taxels.size(); ++j) nearest_m = std::min(nearest_m, (taxels[j].p_link - taxels[0].p_link).norm());
  EXPECT_NEAR(nearest_m, 0.004, 1e-12);
}

TEST(TaxelLayout, AWholeNumberOfPitchesStaysInsideTheFace) {
  const std::vector<geometry::LinkPrimitive> shapes = {primitive_of(geometry::Box{Eigen::Vector3d(0.01, 0.016, 0.008)})};
  const std::vector<Taxel> taxels = taxel_layout(shapes, {.pitch_m = 0.004});
  ASSERT_EQ(taxels.size(), 4u * 2u);
  for (const Taxel& taxel : taxels) {
    EXPECT_LT(std::abs(taxel.p_link.y()), 0.008);
    EXPECT_LT(std::abs(taxel.p_link.z()), 0.004);
  }
}

TEST(TaxelLayout, AllFacesOfABoxFollowTheShapesPose) {
  Eigen::Isometry3d T_link_shape = Eigen::Isometry3d::Identity();
  T_link_shape.translation() = Eigen::Vector3d(0.001, -0.002, 0.02);
  T_link_shape.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const std::vector<geometry::LinkPrimitive> shapes = {primitive_of(kPhalanx, T_link_shape)};
  const std::vector<Taxel> taxels = taxel_layout(shapes, {.pitch_m = 0.004, .faces = TaxelFaces::all});
  EXPECT_EQ(taxels.size(), 2u * (7 * 10 + 5 * 10 + 5 * 7));
  const Eigen::Vector3d half = 0.5 * kPhalanx.size_m;
  for (const Taxel& taxel : taxels) {
    const Eigen::Vector3d p_shape = T_link_shape.inverse() * taxel.p_link;
    const Eigen::Vector3d n_shape = T_link_shape.linear().transpose() * taxel.n_link;
    EXPECT_NEAR(taxel.n_link.norm(), 1.0, 1e-12);
    // On the boundary, and the normal points out of the face it sits on.
    EXPECT_TRUE(geometry::contains(kPhalanx, p_shape - 1e-9 * n_shape));
    EXPECT_FALSE(geometry::contains(kPhalanx, p_shape + 1e-9 * n_shape));
    EXPECT_NEAR((p_shape.cwiseAbs() - half).cwiseAbs().minCoeff(), 0.0, 1e-12);
  }
}

TEST(TaxelLayout, SpherePalmSideIsAHemisphereOfOutwardNormals) {
  const double r = 0.012;
  const std::vector<geometry::LinkPrimitive> shapes = {primitive_of(geometry::Sphere{r})};
  const std::vector<Taxel> palm = taxel_layout(shapes, {.pitch_m = 0.004});
  const std::vector<Taxel> all = taxel_layout(shapes, {.pitch_m = 0.004, .faces = TaxelFaces::all});
  ASSERT_FALSE(palm.empty());
  // The full sphere holds about twice the half; both about its area over pitch².
  EXPECT_GT(all.size(), 2 * palm.size() - 30);
  EXPECT_NEAR(static_cast<double>(all.size()), 4 * M_PI * r * r / (0.004 * 0.004), 0.2 * all.size());
  for (const Taxel& taxel : palm) {
    EXPECT_NEAR(taxel.p_link.norm(), r, 1e-12);
    EXPECT_TRUE(taxel.n_link.isApprox(taxel.p_link / r, 1e-12));
    EXPECT_GE(taxel.n_link.x(), -1e-12);
  }
}

TEST(TaxelLayout, CylinderSideAndCaps) {
  const geometry::Cylinder cylinder{0.01, 0.03};
  const std::vector<geometry::LinkPrimitive> shapes = {primitive_of(cylinder)};
  const std::vector<Taxel> palm = taxel_layout(shapes, {.pitch_m = 0.004});
  const std::vector<Taxel> all = taxel_layout(shapes, {.pitch_m = 0.004, .faces = TaxelFaces::all});
  EXPECT_GT(all.size(), palm.size());
  for (const Taxel& taxel : all) {
    EXPECT_NEAR(taxel.n_link.norm(), 1.0, 1e-12);
    EXPECT_TRUE(geometry::contains(cylinder, taxel.p_link - 1e-9 * taxel.n_link));
    EXPECT_FALSE(geometry::contains(cylinder, taxel.p_link + 1e-9 * taxel.n_link));
  }
  for (const Taxel& taxel : palm) EXPECT_GE(taxel.n_link.x(), -1e-12);
}

TEST(TaxelLayout, RefusesABadPitch) {
  const std::vector<geometry::LinkPrimitive> shapes = {primitive_of(kPhalanx)};
  EXPECT_THROW(static_cast<void>(taxel_layout(shapes, {.pitch_m = 0.0})), std::invalid_argument);
  EXPECT_THROW(static_cast<void>(taxel_layout(shapes, {.pitch_m = 0.004, .palm_side_link = Eigen::Vector3d(1, 1, 0)})),
               std::invalid_argument);
}

}  // namespace
}  // namespace palpate::sim
