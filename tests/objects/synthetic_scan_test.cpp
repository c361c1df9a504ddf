#include "palpate/objects/synthetic_scan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "palpate/core/input_error.hpp"
#include "palpate/evaluate/bump.hpp"

namespace palpate::objects {
namespace {

// A square at height z_m, two triangles facing +z.
core::TriangleMesh flat_square(double half_side_m, double z_m) {
  core::TriangleMesh mesh;
  mesh.vertices.resize(4, 3);
  mesh.vertices << -half_side_m, -half_side_m, z_m, half_side_m, -half_side_m, z_m, half_side_m, half_side_m, z_m,
      -half_side_m, half_side_m, z_m;
  mesh.faces.resize(2, 3);
  mesh.faces << 0, 1, 2, 0, 2, 3;
  return mesh;
}

constexpr double kHeight = 0.010;
constexpr double kRadius = 0.015;
const Eigen::Vector2d kCenter(0.012, 0.004);

// A 0.12 × 0.12 m table top at z = 0 on a 1 mm grid with a raised-cosine bump.
core::TriangleMesh table_with_bump() {
  constexpr int kCells = 120;
  constexpr double kCell = 0.001;
  const int side = kCells + 1;
  core::TriangleMesh mesh;
  mesh.vertices.resize(side * side, 3);
  for (int j = 0; j < side; ++j) {
    for (int i = 0; i < side; ++i) {
      const Eigen::Vector2d xy(-0.06 + i * kCell, -0.06 + j * kCell);
      const double r = (xy - kCenter).norm();
      const double z = r < kRadius ? 0.5 * kHeight * (1.0 + std::cos(std::numbers::pi * r / kRadius)) : 0.0;
      mesh.vertices.row(j * side + i) << xy.x(), xy.y(), z;
    }
  }
  mesh.faces.resize(2 * kCells * kCells, 3);
  int f = 0;
  for (int j = 0; j < kCells; ++j) {
    for (int i = 0; i < kCells; ++i) {
      const int a = j * side + i;
      mesh.faces.row(f++) << a, a + 1, a + side + 1;
      mesh.faces.row(f++) << a, a + side + 1, a + side;
    }
  }
  return mesh;
}

TEST(SyntheticScan, FlatSquareGivesTheWholePath) {
  RasterScanOptions options;
  options.rectangle_min_m = {-0.05, -0.05};
  options.rectangle_max_m = {0.05, 0.05};
  // Strokes at y = −0.05 and 0.03; the hand (±0.03 in y) stays over the square.
  const core::TactileCloud cloud = synthesize_raster_scan(flat_square(0.2, 0.02), options);

  const double path_m = 2 * 0.10 + 0.08;
  const double expected_per_finger = path_m * options.rate_Hz / options.speed_m_per_s;
  EXPECT_NEAR(static_cast<double>(cloud.size()), expected_per_finger * options.num_fingers, 2.0 * options.num_fingers);
  EXPECT_EQ(cloud.size() % options.num_fingers, 0u);

  std::map<int, int> per_finger;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const core::TactileSample& s = cloud.samples[i];
    EXPECT_DOUBLE_EQ(s.position.z(), 0.02);
    EXPECT_LT((s.normal - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
    EXPECT_GE(s.force_N, 0.0);
    ASSERT_GE(s.link, 0);
    ASSERT_LT(s.link, options.num_fingers);
    ++per_finger[s.link];
    // Every step of 1 ms senses all fingers, finger 0 first.
    const auto step = static_cast<double>(i / options.num_fingers);
    EXPECT_NEAR(s.t_s, step * 1e-3, 1e-12);
    EXPECT_EQ(s.link, static_cast<int>(i % options.num_fingers));
  }
  for (const auto& [finger, count] : per_finger) EXPECT_EQ(count, per_finger.at(0)) << finger;

  // The fingers sit side by side, 0.02 m apart in y, centred on the hand.
  EXPECT_NEAR(cloud.samples[0].position.y(), -0.05 - 0.03, 1e-12);
  EXPECT_NEAR(cloud.samples[3].position.y(), -0.05 + 0.03, 1e-12);
  EXPECT_NEAR(cloud.samples[0].position.x(), -0.05, 1e-12);
  // Boustrophedon: the last sample is at the end of the second (backward) stroke.
  EXPECT_NEAR(cloud.samples.back().position.x(), -0.05, 1e-4);
  EXPECT_NEAR(cloud.samples.back().position.y(), 0.03 + 0.03, 1e-12);
}

TEST(SyntheticScan, RaysThatMissTheMeshGiveNoSample) {
  RasterScanOptions options;
  options.rectangle_min_m = {-0.05, 0.0};
  options.rectangle_max_m = {0.05, 0.0};  // one stroke along y = 0
  options.num_fingers = 1;
  // The square covers x in [−0.02, 0.02]: 40% of the stroke.
  const core::TactileCloud cloud = synthesize_raster_scan(flat_square(0.02, 0.0), options);
  EXPECT_NEAR(static_cast<double>(cloud.size()), 0.4 * 0.1 * options.rate_Hz / options.speed_m_per_s, 2.0);
  for (const auto& s : cloud.samples) EXPECT_LE(std::abs(s.position.x()), 0.02 + 1e-12);
}

TEST(SyntheticScan, ForceNoiseIsSeededAndAsAsked) {
  RasterScanOptions options;
  options.rectangle_min_m = {-0.05, -0.05};
  options.rectangle_max_m = {0.05, 0.05};
  options.position_noise_m = 0.0005;
  const core::TriangleMesh mesh = flat_square(0.2, 0.0);
  const core::TactileCloud a = synthesize_raster_scan(mesh, options);
  const core::TactileCloud b = synthesize_raster_scan(mesh, options);
  ASSERT_EQ(a.size(), b.size());
  double force_sum = 0.0, force_squares = 0.0, z_squares = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.samples[i].position, b.samples[i].position);
    ASSERT_EQ(a.samples[i].force_N, b.samples[i].force_N);
    force_sum += a.samples[i].force_N;
    force_squares += a.samples[i].force_N * a.samples[i].force_N;
    z_squares += a.samples[i].position.z() * a.samples[i].position.z();
  }
  const auto n = static_cast<double>(a.size());
  const double mean = force_sum / n;
  EXPECT_NEAR(mean, options.force_N, 0.001);
  EXPECT_NEAR(std::sqrt(force_squares / n - mean * mean), options.force_noise_N, 0.001);
  EXPECT_NEAR(std::sqrt(z_squares / n), options.position_noise_m, 0.00002);

  options.seed = 2;
  const core::TactileCloud c = synthesize_raster_scan(mesh, options);
  EXPECT_NE(a.samples[0].force_N, c.samples[0].force_N);
}

TEST(SyntheticScan, ScanOfABumpReproducesIt) {
  RasterScanOptions options;
  // Fingertip lines every 0.01 m in y (the strokes interleave), one through y = 0.004.
  options.rectangle_min_m = {-0.05, -0.026};
  options.rectangle_max_m = {0.05, 0.034};
  options.stroke_spacing_m = 0.01;
  options.rate_Hz = 250.0;  // a sample every 0.2 mm is plenty here
  const core::TactileCloud cloud = synthesize_raster_scan(table_with_bump(), options);
  ASSERT_GT(cloud.size(), 1000u);

  double max_z = 0.0;
  for (const auto& s : cloud.samples) {
    max_z = std::max(max_z, s.position.z());
    EXPECT_NEAR(s.normal.norm(), 1.0, 1e-9);
    EXPECT_GT(s.normal.z(), 0.0);
    EXPECT_GE(s.position.z(), -1e-12);
  }
  // The line through y = 0.004 passes over the apex vertex.
  EXPECT_LE(max_z, kHeight + 1e-9);
  EXPECT_GT(max_z, kHeight - 0.0002);

  const evaluate::BumpEstimate e = evaluate::estimate_bump(cloud, evaluate::BumpOptions{});
  ASSERT_TRUE(e.detected);
  EXPECT_LT((e.center - Eigen::Vector3d(kCenter.x(), kCenter.y(), 0.0)).norm(), 0.001);
  EXPECT_NEAR(e.height_m, kHeight, 0.0005);
  EXPECT_EQ(e.false_bumps, 0);
}

std::string error_of(const core::TriangleMesh& mesh, const RasterScanOptions& options) {
  try {
    (void)synthesize_raster_scan(mesh, options);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SyntheticScan, BadInputNamesTheOptionOrMesh) {
  const core::TriangleMesh square = flat_square(0.2, 0.0);
  EXPECT_NE(error_of(core::TriangleMesh{}, {}).find("mesh"), std::string::npos);
  core::TriangleMesh broken = square;
  broken.faces(1, 2) = 7;
  EXPECT_NE(error_of(broken, {}).find("mesh"), std::string::npos);

  const auto option_error = [&](auto mutate) {
    RasterScanOptions options;
    mutate(options);
    return error_of(square, options);
  };
  EXPECT_NE(option_error([](RasterScanOptions& o) { o.rectangle_max_m.x() = -1.0; }).find("rectangle_max_m"),
            std::string::npos);
  EXPECT_NE(option_error([](RasterScanOptions& o) { o.rectangle_min_m.y() = std::nan(""); }).find("rectangle_min_m"),
            std::string::npos);
  EXPECT_NE(option_error([](RasterScanOptions& o) { o.stroke_spacing_m = 0.0; }).find("stroke_spacing_m"),
            std::string::npos);
  EXPECT_NE(option_error([](RasterScanOptions& o) { o.speed_m_per_s = -0.05; }).find("speed_m_per_s"),
            std::string::npos);
  EXPECT_NE(option_error([](RasterScanOptions& o) { o.speed_m_per_s = 1e-12; }).find("speed_m_per_s"),
            std::string::npos);
  EXPECT_NE(option_error([](RasterScanOptions& o) { o.rate_Hz = 0.0; }).find("rate_Hz"), std::string::npos);
  EXPECT_NE(option_error([](RasterScanOptions& o) { o.num_fingers = 0; }).find("num_fingers"), std::string::npos);
  EXPECT_NE(option_error([](RasterScanOptions& o) { o.finger_spacing_m = -0.02; }).find("finger_spacing_m"),
            std::string::npos);
  EXPECT_NE(option_error([](RasterScanOptions& o) { o.force_N = -1.0; }).find("force_N"), std::string::npos);
  EXPECT_NE(option_error([](RasterScanOptions& o) { o.force_noise_N = -1.0; }).find("force_noise_N"),
            std::string::npos);
  EXPECT_NE(option_error([](RasterScanOptions& o) { o.position_noise_m = -1.0; }).find("position_noise_m"),
            std::string::npos);
}

}  // namespace
}  // namespace palpate::objects
