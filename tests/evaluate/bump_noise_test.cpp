// Bump localization under sensor position noise: the thresholds follow the
// noise estimated from the plane, so a noisy flat patch shows no bump and the
// bump of the shipped table-bump object (data/objects/table-bump.yaml) is
// still found at σ = 1.5 mm per axis.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "palpate/evaluate/bump.hpp"

namespace palpate::evaluate {
namespace {

// table-bump's bump: a raised cosine 10 mm high, 15 mm in radius, here off
// the centre of a 120 mm square patch at z = 0.
constexpr double kHeight = 0.010;
constexpr double kRadius = 0.015;
constexpr double kHalfSide = 0.06;
const Eigen::Vector2d kCenter(0.021, -0.013);
const Eigen::Vector3d kTrueCenter(kCenter.x(), kCenter.y(), 0.0);

double bump_height(const Eigen::Vector2d& xy) {
  const double r = (xy - kCenter).norm();
  return r < kRadius ? 0.5 * kHeight * (1.0 + std::cos(std::numbers::pi * r / kRadius)) : 0.0;
}

enum class Sampling {
  uniform,        // 4000 samples drawn uniformly over the patch
  strokes,        // strokes along x 5 mm apart, a sample every 1 mm: 2904 samples
  dense_strokes,  // strokes along x 10 mm apart, a sample every 0.1 mm (a skin at 1 kHz): 14412 samples
};

std::string name_of(Sampling sampling) {
  switch (sampling) {
    case Sampling::uniform: return "uniform";
    case Sampling::strokes: return "strokes";
    case Sampling::dense_strokes: return "dense_strokes";
  }
  return "";
}

std::vector<Eigen::Vector2d> sample_sites(Sampling sampling, std::mt19937& rng) {
  std::vector<Eigen::Vector2d> sites;
  if (sampling == Sampling::uniform) {
    std::uniform_real_distribution<double> side(-kHalfSide, kHalfSide);
    for (int i = 0; i < 4000; ++i) sites.emplace_back(side(rng), side(rng));
    return sites;
  }
  const double spacing_m = sampling == Sampling::strokes ? 0.005 : 0.010;
  const double step_m = sampling == Sampling::strokes ? 0.001 : 0.0001;
  const int strokes = static_cast<int>(std::round(2.0 * kHalfSide / spacing_m));
  const int steps = static_cast<int>(std::round(2.0 * kHalfSide / step_m));
  for (int k = 0; k < strokes; ++k) {
    const double y = -kHalfSide + (k + 0.5) * spacing_m;
    for (int i = 0; i <= steps; ++i) sites.emplace_back(-kHalfSide + i * step_m, y);
  }
  return sites;
}

// The patch sampled at `sampling`'s sites, with the bump or flat, each
// position displaced by Gaussian noise of sigma_m per axis.
core::TactileCloud noisy_patch(Sampling sampling, bool with_bump, double sigma_m, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  core::TactileCloud cloud;
  cloud.has_normals = false;
  const std::vector<Eigen::Vector2d> sites = sample_sites(sampling, rng);
  double t_s = 0.0;
  for (const Eigen::Vector2d& xy : sites) {
    core::TactileSample s;
    s.position = Eigen::Vector3d(xy.x(), xy.y(), with_bump ? bump_height(xy) : 0.0);
    if (sigma_m > 0.0) s.position += sigma_m * Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    s.normal.setZero();
    s.force_N = 0.5;
    s.t_s = t_s;
    t_s += 1e-3;
    cloud.samples.push_back(s);
  }
  return cloud;
}

constexpr double kSigmas_m[] = {0.0, 0.0005, 0.0010, 0.0015};

struct NoiseCase {
  Sampling sampling;
  double sigma_m;
};

void PrintTo(const NoiseCase& c, std::ostream* out) {
  *out << name_of(c.sampling) << ", sigma " << c.sigma_m << " m";
}

std::vector<NoiseCase> all_cases() {
  std::vector<NoiseCase> cases;
  for (Sampling sampling : {Sampling::uniform, Sampling::strokes, Sampling::dense_strokes})
    for (double sigma_m : kSigmas_m) cases.push_back({sampling, sigma_m});
  return cases;
}

std::string case_name(const ::testing::TestParamInfo<NoiseCase>& info) {
  return name_of(info.param.sampling) + "_sigma_" + std::to_string(static_cast<int>(std::round(info.param.sigma_m * 1e6))) +
         "um";
}

class NoisyPatch : public ::testing::TestWithParam<NoiseCase> {};

TEST_P(NoisyPatch, BumpIsFoundWithinThreeMillimetres) {
  const auto [sampling, sigma_m] = GetParam();
  for (unsigned seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const BumpEstimate e = estimate_bump(noisy_patch(sampling, true, sigma_m, seed), BumpOptions{});
    ASSERT_TRUE(e.detected);
    EXPECT_LT((e.center - kTrueCenter).norm(), 0.003);
    EXPECT_EQ(e.false_bumps, 0);
    EXPECT_NEAR(e.height_m, kHeight, 0.002);
  }
}

TEST_P(NoisyPatch, FlatPatchHasNoBump) {
  const auto [sampling, sigma_m] = GetParam();
  for (unsigned seed = 1; seed <= 10; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const BumpEstimate e = estimate_bump(noisy_patch(sampling, false, sigma_m, seed), BumpOptions{});
    EXPECT_FALSE(e.detected);
    EXPECT_EQ(e.false_bumps, 0);
  }
}

TEST_P(NoisyPatch, NoiseEstimateIsWithinAQuarterOfTheTruth) {
  const auto [sampling, sigma_m] = GetParam();
  for (const bool with_bump : {false, true}) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
      SCOPED_TRACE(std::string(with_bump ? "bump" : "flat") + ", seed " + std::to_string(seed));
      const BumpEstimate e = estimate_bump(noisy_patch(sampling, with_bump, sigma_m, seed), BumpOptions{});
      if (sigma_m == 0.0) {
        // Only the bump's foot, inside the band, spreads the residuals.
        EXPECT_LT(e.plane.noise_sigma_m, 2e-5);
      } else {
        EXPECT_NEAR(e.plane.noise_sigma_m, sigma_m, 0.25 * sigma_m);
      }
    }
  }
}

TEST_P(NoisyPatch, ThresholdsFollowTheNoise) {
  const auto [sampling, sigma_m] = GetParam();
  const BumpOptions options;
  const core::TactileCloud cloud = noisy_patch(sampling, true, sigma_m, 1);
  const BumpEstimate e = estimate_bump(cloud, options);
  const double sigma_hat_m = e.plane.noise_sigma_m;
  EXPECT_DOUBLE_EQ(e.lone_sample_rise_m, std::max(options.min_rise_m, options.rise_per_noise * sigma_hat_m));
  // The band is set from the scale of the refit before the last one.
  EXPECT_NEAR(e.plane.band_m, std::max(options.plane_distance_threshold_m, options.plane_band_per_noise * sigma_hat_m),
              0.02 * e.plane.band_m);
  // Nearly every sample of the flat 95 % of the patch supports the plane.
  EXPECT_GT(static_cast<double>(e.plane.inliers), 0.9 * static_cast<double>(cloud.size()));
}

INSTANTIATE_TEST_SUITE_P(Bump, NoisyPatch, ::testing::ValuesIn(all_cases()), case_name);

TEST(BumpNoise, WithoutTheNoiseTestTheNoiseSwampsTheBump) {
  // The fixed thresholds alone (2 mm rise) raise 9 % of a flat patch at
  // σ = 1.5 mm: the raised samples chain across the patch into one cluster
  // too wide to be a bump, and the bump is lost in it.
  BumpOptions fixed;
  fixed.rise_per_noise = 0.0;
  const core::TactileCloud cloud = noisy_patch(Sampling::uniform, true, 0.0015, 1);
  EXPECT_FALSE(estimate_bump(cloud, fixed).detected);
  EXPECT_TRUE(estimate_bump(cloud, BumpOptions{}).detected);
}

TEST(BumpNoise, MinRiseStaysAFloor) {
  // A floor above the bump's apex: nothing rises that high, noise or not.
  BumpOptions high_floor;
  high_floor.min_rise_m = 0.015;
  for (double sigma_m : {0.0, 0.001}) {
    EXPECT_FALSE(estimate_bump(noisy_patch(Sampling::uniform, true, sigma_m, 2), high_floor).detected) << sigma_m;
  }
  // Noiseless, the floor alone decides: the lone-sample threshold is the floor.
  const BumpEstimate e = estimate_bump(noisy_patch(Sampling::uniform, true, 0.0, 2), BumpOptions{});
  EXPECT_DOUBLE_EQ(e.lone_sample_rise_m, BumpOptions{}.min_rise_m);
  EXPECT_DOUBLE_EQ(e.plane.band_m, BumpOptions{}.plane_distance_threshold_m);
}

TEST(BumpNoise, PlaneBandPerNoiseWidensTheBand) {
  const core::TactileCloud cloud = noisy_patch(Sampling::uniform, false, 0.001, 3);
  BumpOptions wide;
  wide.plane_band_per_noise = 5.0;
  const BumpEstimate narrow_band = estimate_bump(cloud, BumpOptions{});
  const BumpEstimate wide_band = estimate_bump(cloud, wide);
  EXPECT_GT(wide_band.plane.band_m, 1.5 * narrow_band.plane.band_m);
  EXPECT_GT(wide_band.plane.inliers, narrow_band.plane.inliers);
  EXPECT_NEAR(wide_band.plane.noise_sigma_m, 0.001, 0.00025);
}

}  // namespace
}  // namespace palpate::evaluate
