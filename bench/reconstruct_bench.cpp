// Poisson and alpha wrapping of 20,000 oriented points drawn uniformly on cup1
// and on the spheres object (target: each ≤ 3 s on one core), and the
// preprocessing of a 100,000-sample cloud.

#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <utility>

#include "palpate/evaluate/ground_truth.hpp"
#include "palpate/evaluate/surface_sampling.hpp"
#include "palpate/reconstruct/surface_reconstruction.hpp"

namespace palpate::bench {
namespace {

constexpr Eigen::Index kPoints = 20000;

const char* object_name(std::int64_t index) { return index == 0 ? "cup1" : "spheres"; }

const evaluate::SurfaceSamples& samples_on(std::int64_t object, Eigen::Index count) {
  static std::map<std::pair<std::int64_t, Eigen::Index>, evaluate::SurfaceSamples> cache;
  auto& samples = cache[{object, count}];
  if (samples.size() == 0) {
    const evaluate::GroundTruthObject truth = evaluate::load_ground_truth(
        std::string(PALPATE_DATA_DIR) + "/objects/" + object_name(object) + ".yaml");
    samples = evaluate::sample_surface_uniformly(truth.mesh, count, 1);
  }
  return samples;
}

reconstruct::OrientedPoints oriented_points(std::int64_t object) {
  const evaluate::SurfaceSamples& samples = samples_on(object, kPoints);
  reconstruct::OrientedPoints points;
  points.points = samples.points;
  points.normals = samples.normals;
  points.source = object_name(object);
  return points;
}

void BM_Poisson(benchmark::State& state) {
  const reconstruct::OrientedPoints points = oriented_points(state.range(0));
  state.SetLabel(object_name(state.range(0)));
  Eigen::Index faces = 0;
  for (auto _ : state) {
    const core::TriangleMesh mesh = reconstruct::reconstruct_poisson(points, {});
    faces = mesh.num_faces();
    benchmark::DoNotOptimize(faces);
  }
  state.counters["faces"] = static_cast<double>(faces);
}
BENCHMARK(BM_Poisson)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_AlphaWrap(benchmark::State& state) {
  const reconstruct::OrientedPoints points = oriented_points(state.range(0));
  state.SetLabel(object_name(state.range(0)));
  Eigen::Index faces = 0;
  for (auto _ : state) {
    const core::TriangleMesh mesh = reconstruct::reconstruct_alpha_wrap(points, {});
    faces = mesh.num_faces();
    benchmark::DoNotOptimize(faces);
  }
  state.counters["faces"] = static_cast<double>(faces);
}
BENCHMARK(BM_AlphaWrap)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(2);

// Voxel grid and outlier removal of 100,000 samples with normals (what a run
// of a few minutes of touch yields) down to the points the methods get.
void BM_Preprocess(benchmark::State& state) {
  const evaluate::SurfaceSamples& samples = samples_on(0, 100000);
  core::TactileCloud cloud;
  for (Eigen::Index i = 0; i < samples.size(); ++i) {
    core::TactileSample sample;
    sample.position = samples.points.row(i).transpose();
    sample.normal = samples.normals.row(i).transpose();
    cloud.samples.push_back(sample);
  }
  Eigen::Index kept = 0;
  for (auto _ : state) {
    kept = reconstruct::preprocess(cloud, {}, /*need_normals=*/true, "cup1").size();
    benchmark::DoNotOptimize(kept);
  }
  state.counters["points"] = static_cast<double>(kept);
}
BENCHMARK(BM_Preprocess)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace palpate::bench
