// Poisson and alpha wrapping of 20,000 oriented points drawn uniformly on cup1
// and on the spheres object (target: each ≤ 3 s on one core), Poisson of a
// noisy open patch scored beside PCL's Poisson (its ratio and F-scores), the
// preprocessing of a 100,000-sample cloud, and one 1 ms episode step of the
// occupancy recorder with a hand's worth of links.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "metric_bench_meshes.hpp"
#include "palpate/core/ground_truth.hpp"
#include "palpate/evaluate/mesh_comparison.hpp"
#include "palpate/evaluate/surface_sampling.hpp"
#include "palpate/reconstruct/occupancy.hpp"
#include "palpate/reconstruct/pcl_poisson.hpp"
#include "palpate/reconstruct/surface_reconstruction.hpp"

namespace palpate::bench {
namespace {

constexpr Eigen::Index kPoints = 20000;

const char* object_name(std::int64_t index) { return index == 0 ? "cup1" : "spheres"; }

const evaluate::SurfaceSamples& samples_on(std::int64_t object, Eigen::Index count) {
  static std::map<std::pair<std::int64_t, Eigen::Index>, evaluate::SurfaceSamples> cache;
  auto& samples = cache[{object, count}];
  if (samples.size() == 0) {
    const core::GroundTruthObject truth = core::load_ground_truth(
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

/// One surface method (a reconstruct_* function with default options) on the
/// object state.range(0).
template <class Method>
void run_method(benchmark::State& state, Method method) {
  const reconstruct::OrientedPoints points = oriented_points(state.range(0));
  state.SetLabel(object_name(state.range(0)));
  Eigen::Index faces = 0;
  for (auto _ : state) {
    faces = method(points).num_faces();
    benchmark::DoNotOptimize(faces);
  }
  state.counters["faces"] = static_cast<double>(faces);
}

void BM_Poisson(benchmark::State& state) {
  run_method(state, [](const reconstruct::OrientedPoints& p) { return reconstruct::reconstruct_poisson(p, {}); });
}
BENCHMARK(BM_Poisson)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_AlphaWrap(benchmark::State& state) {
  run_method(state, [](const reconstruct::OrientedPoints& p) { return reconstruct::reconstruct_alpha_wrap(p, {}); });
}
BENCHMARK(BM_AlphaWrap)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(2);

// Poisson of an open patch, as touch gives it: 20,000 samples of one region
// (a cup's inside) offset along the normal by N(0, σ²), preprocessed as
// `palpate reconstruct` does, then palpate's Poisson and, beside it, PCL's on
// the same points. Scored against the whole object: precision (and the
// reconstruction's side of Chamfer and Hausdorff) against the whole mesh,
// recall against the sampled region. Args: case (0 cup4 inside, 1 mug-100
// inside, 2 the whole spheres object), σ in µm. Counters: F5mm, precision,
// recall, chamfer_mm, hausdorff_mm, faces, wall_s and cpu_s (the mean wall and
// process CPU time of the method alone, preprocessing excluded), and for PCL
// pcl_over_palpate_wall and _cpu, its times over palpate's on the same case
// (run BM_PoissonPatch with it).
struct PatchCase {
  const char* object;
  const char* region;
};
constexpr PatchCase kPatchCases[] = {{"cup4", "inside"}, {"mug-100", "inside"}, {"spheres", "all"}};

struct Patch {
  core::GroundTruthObject truth;
  evaluate::SurfaceSamples region_samples;
  reconstruct::OrientedPoints points;
  std::string label;
};

const Patch& patch(std::int64_t index, std::int64_t noise_um) {
  static std::map<std::pair<std::int64_t, std::int64_t>, Patch> cache;
  Patch& p = cache[{index, noise_um}];
  if (p.label.empty()) {
    const PatchCase& c = kPatchCases[index];
    p.truth = core::load_ground_truth(std::string(PALPATE_DATA_DIR) + "/objects/" + c.object + ".yaml");
    const core::TriangleMesh& region = core::region_mesh(p.truth, c.region);
    // std::normal_distribution needs σ > 0: "noiseless" is 1 nm.
    const double noise_m = std::max(1e-6 * static_cast<double>(noise_um), 1e-9);
    const core::TactileCloud cloud = tactile_cloud_on(region, kPoints, noise_m, 1.0, 1);
    p.points = reconstruct::preprocess(cloud, {}, /*need_normals=*/true, c.object);
    p.region_samples = evaluate::sample_surface_uniformly(region, 100000, 3);
    p.label = std::string(c.object) + " " + c.region + " sigma " + std::to_string(noise_um) + " um";
  }
  return p;
}

/// Mean wall and process CPU time of one run of a method, s.
struct RunTimes {
  double wall_s = 0.0;
  double cpu_s = 0.0;
};

/// palpate's Poisson times per (case, σ), for the peer's ratio.
std::map<std::pair<std::int64_t, std::int64_t>, RunTimes>& palpate_times() {
  static std::map<std::pair<std::int64_t, std::int64_t>, RunTimes> times;
  return times;
}

void score(benchmark::State& state, const Patch& p, const core::TriangleMesh& mesh, const RunTimes& times) {
  evaluate::MeshComparisonOptions options;
  options.taus_m = {0.005};
  options.reconstruction_samples = 100000;
  const evaluate::MeshComparison comparison = evaluate::compare_meshes(mesh, p.truth.mesh, p.region_samples, options);
  state.counters["F5mm"] = comparison.fscores.front().f;
  state.counters["precision"] = comparison.fscores.front().precision;
  state.counters["recall"] = comparison.fscores.front().recall;
  state.counters["chamfer_mm"] = 1e3 * comparison.chamfer_m;
  state.counters["hausdorff_mm"] = 1e3 * comparison.hausdorff_m;
  state.counters["faces"] = static_cast<double>(mesh.num_faces());
  state.counters["wall_s"] = times.wall_s;
  state.counters["cpu_s"] = times.cpu_s;
  state.SetLabel(p.label);
}

template <class Method>
RunTimes timed_runs(benchmark::State& state, Method method, core::TriangleMesh& mesh) {
  RunTimes total;
  int runs = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpu_start = std::clock();
    mesh = method();
    total.cpu_s += static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    total.wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++runs;
  }
  return {total.wall_s / runs, total.cpu_s / runs};
}

void BM_PoissonPatch(benchmark::State& state) {
  const Patch& p = patch(state.range(0), state.range(1));
  core::TriangleMesh mesh;
  const RunTimes times = timed_runs(state, [&] { return reconstruct::reconstruct_poisson(p.points, {}); }, mesh);
  palpate_times()[{state.range(0), state.range(1)}] = times;
  score(state, p, mesh, times);
}

// The closed level set (--poisson-trim 0) on the same points.
void BM_PoissonClosedPatch(benchmark::State& state) {
  const Patch& p = patch(state.range(0), state.range(1));
  reconstruct::PoissonOptions closed;
  closed.trim_distance_spacings = 0.0;
  core::TriangleMesh mesh;
  const RunTimes times = timed_runs(state, [&] { return reconstruct::reconstruct_poisson(p.points, closed); }, mesh);
  score(state, p, mesh, times);
}

// On a shared machine the CPU ratio is the steadier of the two.
void BM_PclPoissonPatch(benchmark::State& state) {
  const Patch& p = patch(state.range(0), state.range(1));
  core::TriangleMesh mesh;
  const RunTimes times = timed_runs(state, [&] { return reconstruct::reconstruct_pcl_poisson(p.points, {}); }, mesh);
  score(state, p, mesh, times);
  const auto palpate = palpate_times().find({state.range(0), state.range(1)});
  if (palpate != palpate_times().end()) {
    state.counters["pcl_over_palpate_wall"] = times.wall_s / palpate->second.wall_s;
    state.counters["pcl_over_palpate_cpu"] = times.cpu_s / palpate->second.cpu_s;
  }
}

void patch_args(benchmark::internal::Benchmark* b) {
  b->Args({0, 1000})->Args({0, 0})->Args({0, 2000})->Args({1, 1000})->Args({2, 1000});
  b->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
}
BENCHMARK(BM_PoissonPatch)->Apply(patch_args);
BENCHMARK(BM_PoissonClosedPatch)->Args({0, 1000})->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
BENCHMARK(BM_PclPoissonPatch)->Apply(patch_args);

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

// 20 finger-segment boxes (20 × 20 × 40 mm) 25 mm apart, all moving at
// 0.05 m/s (0.05 mm per 1 ms step), 2 mm voxels, four contacts per step:
// each link is re-marked every 20 steps, so this is the mean step cost.
void BM_OccupancyStep(benchmark::State& state) {
  constexpr int kLinks = 20;
  std::vector<geometry::LinkPrimitive> volumes;
  for (int link = 0; link < kLinks; ++link) {
    geometry::LinkPrimitive volume;
    volume.link = link;
    volume.shape = geometry::Box{Eigen::Vector3d(0.02, 0.02, 0.04)};
    volumes.push_back(volume);
  }
  reconstruct::OccupancyRecorder recorder(volumes, "/dev/null");
  std::vector<Eigen::Isometry3d> T_world_link(kLinks, Eigen::Isometry3d::Identity());
  std::vector<core::Contact> contacts(4);
  long long step = 0;
  for (auto _ : state) {
    const double x_m = 0.00005 * static_cast<double>(step++);
    for (int link = 0; link < kLinks; ++link) {
      T_world_link[link].translation() = Eigen::Vector3d(x_m, 0.025 * (link % 5), 0.05 * (link / 5));
    }
    for (std::size_t c = 0; c < contacts.size(); ++c) {
      contacts[c].position = Eigen::Vector3d(x_m, 0.025 * static_cast<double>(c) + 0.011, 0.0);
    }
    core::StepRecord record;
    record.t_s = 0.001 * static_cast<double>(step);
    record.contacts = contacts;
    record.T_world_link = T_world_link;
    recorder.record(record);
  }
  state.counters["markings"] = static_cast<double>(recorder.markings());
}
BENCHMARK(BM_OccupancyStep)->Unit(benchmark::kMicrosecond)->Iterations(4000);

}  // namespace
}  // namespace palpate::bench
