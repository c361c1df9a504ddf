#pragma once
// Cup-sized meshes and clouds for the metric benchmarks.

#include <Eigen/Core>
#include <cmath>
#include <random>

#include "palpate/core/tactile_cloud.hpp"
#include "palpate/core/triangle_mesh.hpp"
#include "palpate/evaluate/surface_sampling.hpp"

namespace palpate::bench {

/// A cup-like open cylinder (radius 0.045 m, height 0.1 m) with a fan bottom:
/// 2 · around · up + around triangles, about 0.035 m².
inline core::TriangleMesh cup_like_mesh(int around, int up) {
  constexpr double kRadius = 0.045;
  constexpr double kHeight = 0.1;
  core::TriangleMesh mesh;
  mesh.vertices.resize(around * (up + 1) + 1, 3);
  for (int k = 0; k <= up; ++k) {
    for (int i = 0; i < around; ++i) {
      const double angle = 2.0 * M_PI * i / around;
      mesh.vertices.row(k * around + i) << kRadius * std::cos(angle), kRadius * std::sin(angle), kHeight * k / up;
    }
  }
  const int centre = around * (up + 1);
  mesh.vertices.row(centre) << 0.0, 0.0, 0.0;
  mesh.faces.resize(2 * around * up + around, 3);
  int f = 0;
  for (int k = 0; k < up; ++k) {
    for (int i = 0; i < around; ++i) {
      const int a = k * around + i;
      const int b = k * around + (i + 1) % around;
      mesh.faces.row(f++) << a, b, b + around;
      mesh.faces.row(f++) << a, b + around, a + around;
    }
  }
  for (int i = 0; i < around; ++i) mesh.faces.row(f++) << centre, (i + 1) % around, i;
  return mesh;
}

/// `count` tactile samples on `mesh` (uniform over area, then shuffled so
/// consecutive samples are not neighbours on the surface), offset along the
/// normal by N(0, noise_m²), times spread over [0, duration_s].
inline core::TactileCloud tactile_cloud_on(const core::TriangleMesh& mesh, Eigen::Index count, double noise_m,
                                           double duration_s, std::uint64_t seed) {
  const evaluate::SurfaceSamples samples = evaluate::sample_surface_uniformly(mesh, count, seed);
  std::mt19937_64 rng(seed + 1);
  std::normal_distribution<double> noise(0.0, noise_m);
  std::vector<Eigen::Index> order(static_cast<std::size_t>(count));
  for (Eigen::Index i = 0; i < count; ++i) order[static_cast<std::size_t>(i)] = i;
  std::shuffle(order.begin(), order.end(), rng);
  core::TactileCloud cloud;
  cloud.samples.resize(static_cast<std::size_t>(count));
  for (Eigen::Index k = 0; k < count; ++k) {
    const Eigen::Index i = order[static_cast<std::size_t>(k)];
    core::TactileSample& sample = cloud.samples[static_cast<std::size_t>(k)];
    sample.normal = samples.normals.row(i).transpose();
    sample.position = samples.points.row(i).transpose() + noise(rng) * sample.normal;
    sample.t_s = duration_s * static_cast<double>(k) / static_cast<double>(count);
  }
  return cloud;
}

}  // namespace palpate::bench
