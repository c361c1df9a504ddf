#pragma once
// Tactile clouds drawn on the committed ground-truth objects, shared by the
// reconstruct suites.

#include <Eigen/Core>
#include <random>
#include <string>

#include "palpate/core/tactile_cloud.hpp"
#include "palpate/core/ground_truth.hpp"
#include "palpate/evaluate/mesh_comparison.hpp"
#include "palpate/evaluate/surface_sampling.hpp"

namespace palpate::testing {

inline core::GroundTruthObject load_object(const std::string& name) {
  return core::load_ground_truth(std::string(PALPATE_DATA_DIR) + "/objects/" + name + ".yaml");
}

/// One sample per row of `samples`, with its face's outward normal when `with_normals`.
inline core::TactileCloud cloud_from(const evaluate::SurfaceSamples& samples, bool with_normals = true) {
  core::TactileCloud cloud;
  cloud.has_normals = with_normals;
  for (Eigen::Index i = 0; i < samples.size(); ++i) {
    core::TactileSample sample;
    sample.position = samples.points.row(i).transpose();
    if (with_normals) sample.normal = samples.normals.row(i).transpose();
    sample.force_N = 1.0;
    sample.link = 0;
    cloud.samples.push_back(sample);
  }
  return cloud;
}

/// Uniform samples of `mesh` with normals.
inline core::TactileCloud dense_cloud(const core::TriangleMesh& mesh, Eigen::Index count, std::uint64_t seed = 7) {
  return cloud_from(evaluate::sample_surface_uniformly(mesh, count, seed));
}

/// What touch gives inside cup1: a band 20 mm high half-way up the inner
/// wall, four times denser on the side x < 0 than on the other.
inline core::TactileCloud cup_band_cloud() {
  const core::GroundTruthObject cup = load_object("cup1");
  const evaluate::SurfaceSamples samples =
      evaluate::sample_surface_uniformly(core::region_mesh(cup, "inside"), 40000, 11);
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  core::TactileCloud cloud;
  for (Eigen::Index i = 0; i < samples.size(); ++i) {
    const Eigen::Vector3d p = samples.points.row(i).transpose();
    if (p.z() < 0.05 || p.z() > 0.07) continue;
    if (p.x() > 0.0 && uniform(random) > 0.25) continue;
    core::TactileSample sample;
    sample.position = p;
    sample.normal = samples.normals.row(i).transpose();
    sample.force_N = 1.0;
    sample.link = 0;
    cloud.samples.push_back(sample);
  }
  return cloud;
}

/// `count` uniform samples of region `region` of `object`, each moved along its
/// normal by N(0, noise_m²) (noise_m > 0), with the exact normals: a noisy open patch.
inline core::TactileCloud noisy_region_cloud(const core::GroundTruthObject& object, const std::string& region,
                                             Eigen::Index count, double noise_m, std::uint64_t seed) {
  evaluate::SurfaceSamples samples = evaluate::sample_surface_uniformly(core::region_mesh(object, region), count, seed);
  std::mt19937_64 random(seed + 1);
  std::normal_distribution<double> noise(0.0, noise_m);
  for (Eigen::Index i = 0; i < samples.size(); ++i) samples.points.row(i) += noise(random) * samples.normals.row(i);
  return cloud_from(samples);
}

/// F-score at τ of `reconstruction` against `truth`, from 20,000 samples of each.
inline double fscore_at(const core::TriangleMesh& reconstruction, const core::TriangleMesh& truth, double tau_m) {
  evaluate::MeshComparisonOptions options;
  options.taus_m = {tau_m};
  options.reconstruction_samples = 20000;
  const evaluate::MeshComparison comparison =
      evaluate::compare_meshes(reconstruction, truth, evaluate::sample_surface_uniformly(truth, 20000, 3), options);
  return comparison.fscores.front().f;
}

}  // namespace palpate::testing
