#include "palpate/evaluate/bump.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <random>

#include "palpate/core/input_error.hpp"

namespace palpate::evaluate {
namespace {

// The bump of every test: a raised cosine 10 mm high and 15 mm in radius,
// off the table's centre.
constexpr double kHeight = 0.010;
constexpr double kRadius = 0.015;
const Eigen::Vector2d kCenter(0.047, -0.031);
constexpr double kHalfSide = 0.15;  // the table top is 0.3 × 0.3 m

double bump_height(const Eigen::Vector2d& xy, const Eigen::Vector2d& center) {
  const double r = (xy - center).norm();
  return r < kRadius ? 0.5 * kHeight * (1.0 + std::cos(std::numbers::pi * r / kRadius)) : 0.0;
}

// Outward unit normal of the surface z = bump_height(x, y).
Eigen::Vector3d bump_normal(const Eigen::Vector2d& xy, const Eigen::Vector2d& center) {
  const Eigen::Vector2d d = xy - center;
  const double r = d.norm();
  if (r >= kRadius || r == 0.0) return Eigen::Vector3d::UnitZ();
  const double slope = -0.5 * kHeight * std::numbers::pi / kRadius * std::sin(std::numbers::pi * r / kRadius);
  const Eigen::Vector2d gradient = slope * d / r;
  return Eigen::Vector3d(-gradient.x(), -gradient.y(), 1.0).normalized();
}

// A sample of the table top at xy, with the bump at bump_center (none when absent).
core::TactileSample surface_sample(const Eigen::Vector2d& xy, double t_s, double noise_m, std::mt19937_64& rng,
                                   const std::optional<Eigen::Vector2d>& bump_center = kCenter) {
  std::normal_distribution<double> noise(0.0, noise_m);
  core::TactileSample s;
  s.position = Eigen::Vector3d(xy.x(), xy.y(), bump_center ? bump_height(xy, *bump_center) : 0.0);
  if (noise_m > 0.0) s.position += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
  s.normal = bump_center ? bump_normal(xy, *bump_center) : Eigen::Vector3d::UnitZ();
  s.force_N = 0.5;
  s.t_s = t_s;
  s.link = 0;
  return s;
}

struct TableOptions {
  bool with_bump = true;
  double noise_m = 0.0;
  int table_points = 20000;
  int extra_bump_points = 500;  // uniform over the bump's footprint
};

// Random points on the table top (and on the bump), times in arrival order.
core::TactileCloud table_cloud(const TableOptions& options, std::uint64_t seed = 7) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> side(-kHalfSide, kHalfSide);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  core::TactileCloud cloud;
  int k = 0;
  for (int i = 0; i < options.table_points; ++i) {
    const Eigen::Vector2d xy(side(rng), side(rng));
    cloud.samples.push_back(surface_sample(xy, 1e-3 * k++, options.noise_m, rng,
                                           options.with_bump ? std::optional(kCenter) : std::nullopt));
  }
  if (options.with_bump) {
    for (int i = 0; i < options.extra_bump_points; ++i) {
      const double r = kRadius * std::sqrt(unit(rng));
      const double angle = 2.0 * std::numbers::pi * unit(rng);
      const Eigen::Vector2d xy = kCenter + r * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      cloud.samples.push_back(surface_sample(xy, 1e-3 * k++, options.noise_m, rng));
    }
  }
  return cloud;
}

const Eigen::Vector3d kTrueCenter(kCenter.x(), kCenter.y(), 0.0);

TEST(Bump, FindsCenterAndHeightOnATable) {
  const BumpEstimate e = estimate_bump(table_cloud({}), BumpOptions{});
  ASSERT_TRUE(e.detected);
  EXPECT_LT((e.center - kTrueCenter).norm(), 0.002);
  EXPECT_NEAR(e.height_m, kHeight, 0.001);
  EXPECT_NEAR(e.radius_m, kRadius, 0.002);
  EXPECT_EQ(e.false_bumps, 0);
  EXPECT_NEAR(e.plane.normal.z(), 1.0, 1e-6);
  EXPECT_NEAR(e.plane.offset_m, 0.0, 1e-5);
}

TEST(Bump, TiltedAndMovedTableGivesTheMovedBump) {
  const Eigen::Isometry3d T_world_table =
      Eigen::Translation3d(0.3, -0.2, 0.8) * Eigen::AngleAxisd(0.4, Eigen::Vector3d(1.0, 2.0, 0.5).normalized());
  core::TactileCloud cloud = table_cloud({.noise_m = 0.0001});
  for (auto& s : cloud.samples) {
    s.position = T_world_table * s.position;
    s.normal = T_world_table.linear() * s.normal;
  }
  const BumpEstimate e = estimate_bump(cloud, BumpOptions{});
  ASSERT_TRUE(e.detected);
  EXPECT_LT((e.center - T_world_table * kTrueCenter).norm(), 0.002);
  EXPECT_NEAR(e.height_m, kHeight, 0.001);
  EXPECT_GT(e.plane.normal.dot(T_world_table.linear() * Eigen::Vector3d::UnitZ()), 1.0 - 1e-6);
  // The center is the foot of the axis: on the fitted plane.
  EXPECT_NEAR(e.plane.normal.dot(e.center) + e.plane.offset_m, 0.0, 1e-9);
}

TEST(Bump, FlatNoisyTableHasNoBump) {
  const BumpEstimate e = estimate_bump(table_cloud({.with_bump = false, .noise_m = 0.0003}), BumpOptions{});
  EXPECT_FALSE(e.detected);
  EXPECT_EQ(e.false_bumps, 0);
  EXPECT_EQ(e.bump_samples, 0u);
}

TEST(Bump, NormalPointsOutOfTheObjectEvenWithoutSensedNormals) {
  core::TactileCloud cloud = table_cloud({});
  cloud.has_normals = false;
  for (auto& s : cloud.samples) s.normal.setZero();
  const BumpEstimate e = estimate_bump(cloud, BumpOptions{});
  ASSERT_TRUE(e.detected);
  EXPECT_GT(e.plane.normal.z(), 0.0);
  EXPECT_LT((e.center - kTrueCenter).norm(), 0.002);
}

TEST(Bump, HalfTouchedBumpStillGivesTheAxis) {
  core::TactileCloud cloud = table_cloud({});
  // Nothing was sensed over the bump's −x half: its axis is on the edge of the data.
  std::erase_if(cloud.samples, [](const core::TactileSample& s) {
    const Eigen::Vector2d xy = s.position.head<2>();
    return (xy - kCenter).norm() < kRadius && xy.x() < kCenter.x();
  });
  const BumpEstimate e = estimate_bump(cloud, BumpOptions{});
  ASSERT_TRUE(e.detected);
  EXPECT_LT((e.center - kTrueCenter).norm(), 0.001);
  EXPECT_NEAR(e.height_m, kHeight, 0.001);
}

TEST(Bump, FewStrokesOverTheBumpAreEnough) {
  // Straight strokes along x, 1 mm sampling, 7 mm apart in y: three of them
  // cross the raised part of the bump (rise > 2 mm within 10.6 mm of the axis).
  std::mt19937_64 rng(3);
  core::TactileCloud cloud;
  double t = 0.0;
  for (double y = -kHalfSide; y <= kHalfSide; y += 0.007) {
    for (double x = -kHalfSide; x <= kHalfSide; x += 0.001, t += 0.02) {
      cloud.samples.push_back(surface_sample({x, y}, t, 0.0001, rng));
    }
  }
  const BumpEstimate e = estimate_bump(cloud, BumpOptions{});
  ASSERT_TRUE(e.detected);
  EXPECT_LT((e.center - kTrueCenter).norm(), 0.002);
  EXPECT_NEAR(e.height_m, kHeight, 0.001);
  EXPECT_EQ(e.false_bumps, 0);
}

// 5% of the samples on the table's four vertical sides (0.05 m deep), as
// when fingers slide over the table's edge.
void add_side_samples(core::TactileCloud& cloud) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> along(-kHalfSide, kHalfSide);
  std::uniform_real_distribution<double> depth(-0.05, 0.0);
  const std::size_t count = cloud.size() / 19;  // 5% of the total
  for (std::size_t i = 0; i < count; ++i) {
    core::TactileSample s;
    const int side = static_cast<int>(i % 4);
    const double sign = side < 2 ? 1.0 : -1.0;
    s.position = side % 2 == 0 ? Eigen::Vector3d(sign * kHalfSide, along(rng), depth(rng))
                               : Eigen::Vector3d(along(rng), sign * kHalfSide, depth(rng));
    s.normal = side % 2 == 0 ? Eigen::Vector3d(sign, 0.0, 0.0) : Eigen::Vector3d(0.0, sign, 0.0);
    s.force_N = 0.5;
    s.t_s = 100.0 + 1e-3 * static_cast<double>(i);
    cloud.samples.push_back(s);
  }
}

TEST(Bump, SamplesOnTheTableSidesMakeNoFalseBumps) {
  core::TactileCloud with_bump = table_cloud({.noise_m = 0.0002});
  add_side_samples(with_bump);
  const BumpEstimate e = estimate_bump(with_bump, BumpOptions{});
  ASSERT_TRUE(e.detected);
  EXPECT_EQ(e.false_bumps, 0);
  EXPECT_LT((e.center - kTrueCenter).norm(), 0.002);
  EXPECT_NEAR(e.plane.normal.z(), 1.0, 1e-5);

  core::TactileCloud flat = table_cloud({.with_bump = false, .noise_m = 0.0002});
  add_side_samples(flat);
  const BumpEstimate none = estimate_bump(flat, BumpOptions{});
  EXPECT_FALSE(none.detected);
  EXPECT_EQ(none.false_bumps, 0);
}

TEST(Bump, SecondRaisedSpotIsCountedAsFalseBump) {
  core::TactileCloud cloud = table_cloud({});
  // A smaller raised patch (a pebble) 0.1 m away: 4 mm high, 5 mm across.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> patch(-0.0025, 0.0025);
  for (int i = 0; i < 40; ++i) {
    core::TactileSample s;
    s.position = Eigen::Vector3d(-0.06 + patch(rng), 0.05 + patch(rng), 0.004);
    s.normal = Eigen::Vector3d::UnitZ();
    cloud.samples.push_back(s);
  }
  const BumpEstimate e = estimate_bump(cloud, BumpOptions{});
  ASSERT_TRUE(e.detected);
  EXPECT_EQ(e.false_bumps, 1);
  EXPECT_LT((e.center - kTrueCenter).norm(), 0.002);  // the better-supported cluster wins
}

// Strokes along x over [−0.05, 0.10], one per second, 5 mm apart in y from
// y = −0.15 to 0: stroke k runs during [k, k + 1) s.
core::TactileCloud scan_over_time(const std::optional<Eigen::Vector2d>& bump_center) {
  std::mt19937_64 rng(13);
  core::TactileCloud cloud;
  for (int k = 0; k <= 30; ++k) {
    const double y = -kHalfSide + 0.005 * k;
    for (int i = 0; i <= 150; ++i) {
      const double x = -0.05 + 0.001 * i;
      cloud.samples.push_back(surface_sample({x, y}, k + i / 151.0, 0.0001, rng, bump_center));
    }
  }
  return cloud;
}

TEST(Bump, FirstDetectedTimeIsWhenTheBumpIsTouchedAndSettled) {
  // The bump's footprint starts just past stroke 10 (y = −0.10), which is the
  // first to touch it; stroke 15 (y = −0.075) is the last.
  const core::TactileCloud cloud = scan_over_time(Eigen::Vector2d(0.02, -0.10 + kRadius - 0.0005));
  const BumpReport report = localize_bump(cloud, BumpOptions{});
  ASSERT_TRUE(report.estimate.detected);
  ASSERT_TRUE(report.first_detected_t_s.has_value());
  EXPECT_GE(*report.first_detected_t_s, 10.0);
  EXPECT_LE(*report.first_detected_t_s, 16.0 + report.options.time_step_s);
  // On the grid.
  const double steps = *report.first_detected_t_s / report.options.time_step_s;
  EXPECT_NEAR(steps, std::round(steps), 1e-9);
}

TEST(Bump, NoFirstDetectedTimeWithoutBumpOrTimes) {
  const BumpReport flat = localize_bump(scan_over_time(std::nullopt), BumpOptions{});
  EXPECT_FALSE(flat.estimate.detected);
  EXPECT_FALSE(flat.first_detected_t_s.has_value());

  core::TactileCloud timeless = table_cloud({});
  timeless.has_time = false;
  const BumpReport report = localize_bump(timeless, BumpOptions{});
  EXPECT_TRUE(report.estimate.detected);
  EXPECT_FALSE(report.first_detected_t_s.has_value());
}

TEST(Bump, ComparisonWithTruth) {
  BumpEstimate e;
  e.detected = true;
  e.center = Eigen::Vector3d(0.1 + 0.4 * kRadius, 0.0, 0.0);
  e.height_m = 0.009;
  core::BumpTruth truth;
  truth.center = Eigen::Vector3d(0.1, 0.0, 0.0);
  truth.radius_m = kRadius;
  truth.height_m = kHeight;
  BumpTruthComparison c = compare_with_truth(e, truth);
  ASSERT_TRUE(c.center_error_m && c.height_error_m);
  EXPECT_NEAR(*c.center_error_m, 0.4 * kRadius, 1e-12);
  EXPECT_NEAR(*c.height_error_m, -0.001, 1e-12);  // signed: an underestimate is negative
  EXPECT_TRUE(c.hit);

  e.center.x() = 0.1 + 0.6 * kRadius;
  EXPECT_FALSE(compare_with_truth(e, truth).hit);

  e.detected = false;
  c = compare_with_truth(e, truth);
  EXPECT_FALSE(c.hit);
  EXPECT_FALSE(c.center_error_m.has_value());
}

TEST(Bump, JsonCarriesTheEstimate) {
  BumpReport report = localize_bump(table_cloud({.table_points = 5000}), BumpOptions{});
  core::BumpTruth truth;
  truth.center = kTrueCenter;
  truth.radius_m = kRadius;
  truth.height_m = kHeight;
  report.truth = compare_with_truth(report.estimate, truth);
  const nlohmann::json j = nlohmann::json::parse(report.to_json());
  EXPECT_TRUE(j.at("detected").get<bool>());
  EXPECT_DOUBLE_EQ(j.at("center").at(0).get<double>(), report.estimate.center.x());
  EXPECT_DOUBLE_EQ(j.at("height").get<double>(), report.estimate.height_m);
  EXPECT_DOUBLE_EQ(j.at("first_detected_t").get<double>(), *report.first_detected_t_s);
  EXPECT_EQ(j.at("false_bumps").get<int>(), 0);
  EXPECT_EQ(j.at("plane").at("inliers").get<std::size_t>(), report.estimate.plane.inliers);
  EXPECT_DOUBLE_EQ(j.at("plane").at("normal").at(2).get<double>(), report.estimate.plane.normal.z());
  EXPECT_DOUBLE_EQ(j.at("options").at("min_rise_m").get<double>(), 0.002);
  EXPECT_DOUBLE_EQ(j.at("options").at("rise_per_noise").get<double>(), report.options.rise_per_noise);
  EXPECT_DOUBLE_EQ(j.at("noise_sigma").get<double>(), report.estimate.plane.noise_sigma_m);
  EXPECT_DOUBLE_EQ(j.at("thresholds").at("plane_band").get<double>(), report.estimate.plane.band_m);
  EXPECT_DOUBLE_EQ(j.at("thresholds").at("lone_sample_rise").get<double>(), report.estimate.lone_sample_rise_m);
  EXPECT_DOUBLE_EQ(j.at("thresholds").at("rise_cell").get<double>(), report.options.rise_cell_m);
  EXPECT_NE(report.brief().find("noise sigma"), std::string::npos) << report.brief();
  EXPECT_DOUBLE_EQ(j.at("center_error").get<double>(), *report.truth->center_error_m);
  EXPECT_TRUE(j.at("hit").get<bool>());
  EXPECT_NE(report.brief().find("center error"), std::string::npos);

  const nlohmann::json flat =
      nlohmann::json::parse(localize_bump(table_cloud({.with_bump = false}), BumpOptions{}).to_json());
  EXPECT_FALSE(flat.at("detected").get<bool>());
  EXPECT_TRUE(flat.at("center").is_null());
  EXPECT_TRUE(flat.at("first_detected_t").is_null());
}

std::string error_of(const core::TactileCloud& cloud, const BumpOptions& options) {
  try {
    (void)estimate_bump(cloud, options, "run/tactile.pcd");
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Bump, BadInputNamesTheFileOrOption) {
  EXPECT_NE(error_of({}, {}).find("run/tactile.pcd"), std::string::npos);

  core::TactileCloud with_nan = table_cloud({.table_points = 100, .extra_bump_points = 0});
  with_nan.samples[42].position.y() = std::numeric_limits<double>::quiet_NaN();
  const std::string nan_error = error_of(with_nan, {});
  EXPECT_NE(nan_error.find("run/tactile.pcd"), std::string::npos);
  EXPECT_NE(nan_error.find("42"), std::string::npos) << nan_error;

  core::TactileCloud collinear;
  for (int i = 0; i < 10; ++i) collinear.samples.push_back({.position = Eigen::Vector3d(0.01 * i, 0.0, 0.0)});
  EXPECT_NE(error_of(collinear, {}).find("run/tactile.pcd"), std::string::npos);

  const core::TactileCloud fine = table_cloud({.table_points = 100, .extra_bump_points = 0});
  const auto option_error = [&](auto mutate) {
    BumpOptions options;
    mutate(options);
    return error_of(fine, options);
  };
  EXPECT_NE(option_error([](BumpOptions& o) { o.plane_distance_threshold_m = 0.0; }).find("BumpOptions::plane_distance_threshold_m: must be"),
            std::string::npos);
  EXPECT_NE(option_error([](BumpOptions& o) { o.ransac_max_iterations = 0; }).find("BumpOptions::ransac_max_iterations: must be"),
            std::string::npos);
  EXPECT_NE(option_error([](BumpOptions& o) { o.plane_band_per_noise = 0.0; }).find("BumpOptions::plane_band_per_noise: must be"),
            std::string::npos);
  EXPECT_NE(option_error([](BumpOptions& o) { o.min_rise_m = -0.002; }).find("BumpOptions::min_rise_m: must be"), std::string::npos);
  EXPECT_NE(option_error([](BumpOptions& o) { o.rise_per_noise = -1.0; }).find("BumpOptions::rise_per_noise: must be"),
            std::string::npos);
  EXPECT_NE(option_error([](BumpOptions& o) { o.rise_cell_m = 0.0; }).find("BumpOptions::rise_cell_m: must be"),
            std::string::npos);
  EXPECT_NE(option_error([](BumpOptions& o) { o.cluster_tolerance_m = std::nan(""); }).find("BumpOptions::cluster_tolerance_m: must be"),
            std::string::npos);
  EXPECT_NE(option_error([](BumpOptions& o) { o.min_cluster_size = 0; }).find("BumpOptions::min_cluster_size: must be"), std::string::npos);
  EXPECT_NE(option_error([](BumpOptions& o) { o.max_footprint_m = 0.0; }).find("BumpOptions::max_footprint_m: must be"), std::string::npos);
  EXPECT_NE(option_error([](BumpOptions& o) { o.fit_margin_m = -1.0; }).find("BumpOptions::fit_margin_m: must be"), std::string::npos);
  EXPECT_NE(option_error([](BumpOptions& o) { o.time_step_s = 0.0; }).find("BumpOptions::time_step_s: must be"), std::string::npos);
  EXPECT_NE(option_error([](BumpOptions& o) { o.settle_center_tolerance_m = -1.0; }).find("BumpOptions::settle_center_tolerance_m: must be"),
            std::string::npos);
  EXPECT_NE(option_error([](BumpOptions& o) {
              o.settle_height_tolerance_m = std::numeric_limits<double>::infinity();
            }).find("BumpOptions::settle_height_tolerance_m: must be"),
            std::string::npos);
}

}  // namespace
}  // namespace palpate::evaluate
