#include "palpate/evaluate/coverage.hpp"

#include <gtest/gtest.h>

#include "support/test_meshes.hpp"
#include "palpate/core/input_error.hpp"
#include "palpate/evaluate/surface_sampling.hpp"

namespace palpate::evaluate {
namespace {

constexpr double kSide = 0.1;
constexpr double kSpacing = 0.001;

/// Tactile samples on a grid of spacing 1 mm over x ∈ [0, 0.05] of the square
/// [0, 0.1]², sample (i, j) at t = i · 0.1 s: a sweep along x taking 5 s.
core::TactileCloud left_half_sweep() {
  const int columns = 51;  // x = 0 … 0.050
  const int rows = 101;    // y = 0 … 0.100
  Eigen::MatrixX3d positions(columns * rows, 3);
  std::vector<double> times;
  for (int i = 0; i < columns; ++i) {
    for (int j = 0; j < rows; ++j) {
      positions.row(i * rows + j) << i * kSpacing, j * kSpacing, 0.0;
      times.push_back(0.1 * i);
    }
  }
  return testing::cloud_at(positions, times);
}

TEST(Coverage, HalfAPlaneIsHalfCovered) {
  // Every point within δ of the swept half x ≤ 0.05 is covered (the grid is
  // denser than δ), so the covered area is (0.05 + δ) · 0.1 of 0.01 m²:
  // coverage = 0.5 + δ / 0.1. With 50 000 samples the binomial standard
  // error is ≤ 0.0023; the tolerance 0.01 is over 4 σ.
  const SurfaceSamples region = sample_surface_uniformly(testing::plane_grid(kSide, kSide, 10), 50000, 1);
  const CoverageResult result = compute_coverage(region.points, left_half_sweep(), CoverageOptions{});
  ASSERT_EQ(result.by_delta.size(), 3U);
  EXPECT_NEAR(result.at(0.002), 0.5 + 0.002 / kSide, 0.01);
  EXPECT_NEAR(result.at(0.005), 0.5 + 0.005 / kSide, 0.01);
  EXPECT_NEAR(result.at(0.010), 0.5 + 0.010 / kSide, 0.01);
}

TEST(Coverage, CurveIsNonDecreasingAndEndsAtTheFinalCoverage) {
  const SurfaceSamples region = sample_surface_uniformly(testing::plane_grid(kSide, kSide, 10), 20000, 2);
  const CoverageResult result = compute_coverage(region.points, left_half_sweep(), CoverageOptions{});
  // Samples span t = 0 … 5 s: seconds 0 … 5.
  ASSERT_EQ(result.over_time.size(), 6U);
  for (std::size_t k = 0; k < result.over_time.size(); ++k) {
    EXPECT_EQ(result.over_time[k].t_s, static_cast<double>(k));
    if (k > 0) {
      EXPECT_GE(result.over_time[k].coverage, result.over_time[k - 1].coverage);
    }
  }
  EXPECT_EQ(result.over_time.back().coverage, result.at(0.005));
  // By second k the sweep has reached x = 0.01 k, so coverage ≈ (0.01 k + δ) / 0.1.
  for (std::size_t k = 0; k < result.over_time.size(); ++k) {
    EXPECT_NEAR(result.over_time[k].coverage, (0.01 * static_cast<double>(k) + 0.005) / kSide, 0.015) << k;
  }
}

TEST(Coverage, ExtraCurveDeltaIsReported) {
  const SurfaceSamples region = sample_surface_uniformly(testing::plane_grid(kSide, kSide, 10), 20000, 3);
  CoverageOptions options;
  options.curve_delta_m = 0.0025;
  const CoverageResult result = compute_coverage(region.points, left_half_sweep(), options);
  ASSERT_EQ(result.by_delta.size(), 4U);
  EXPECT_NEAR(result.at(0.0025), 0.525, 0.01);
  EXPECT_EQ(result.over_time.back().coverage, result.at(0.0025));
}

TEST(Coverage, FarCloudCoversNothing) {
  const SurfaceSamples region = sample_surface_uniformly(testing::plane_grid(kSide, kSide, 10), 1000, 4);
  const core::TactileCloud far = testing::cloud_at((Eigen::MatrixX3d(1, 3) << 0.05, 0.05, 1.0).finished());
  const CoverageResult result = compute_coverage(region.points, far, CoverageOptions{});
  EXPECT_EQ(result.at(0.010), 0.0);
  ASSERT_EQ(result.over_time.size(), 1U);  // no times: only second 0
  EXPECT_EQ(result.over_time[0].coverage, 0.0);
}

TEST(Coverage, NonPositiveDeltaIsRejected) {
  CoverageOptions options;
  options.curve_delta_m = 0.0;
  EXPECT_THROW(options.validate(), core::InputError);
  options.curve_delta_m = 0.005;
  options.deltas_m = {0.002, -0.001};
  EXPECT_THROW(options.validate(), core::InputError);
}

}  // namespace
}  // namespace palpate::evaluate
