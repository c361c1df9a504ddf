// Coverage of 1,000,000 region samples against 100,000 tactile samples on a
// cup-sized mesh, tree build included (target: ≤ 0.5 s on one thread).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

#include "metric_bench_meshes.hpp"
#include "palpate/evaluate/coverage.hpp"
#include "palpate/evaluate/earliest_time_index.hpp"
#include "palpate/evaluate/point_index.hpp"

namespace palpate::bench {
namespace {

constexpr Eigen::Index kRegionSamples = 1000000;
constexpr Eigen::Index kTactileSamples = 100000;

struct CoverageCase {
  evaluate::SurfaceSamples region;
  core::TactileCloud cloud;
};

/// The tactile samples, times spread over 35 s: 0 = over the whole cup in
/// random order; 1 = only over the half x < 0 (half the region samples have
/// no tactile sample near them); 2 = over the whole cup in a sweep around its
/// axis (time grows with the angle, as when a hand circles the cup).
const CoverageCase& coverage_case(std::int64_t kind) {
  static const core::TriangleMesh cup = cup_like_mesh(240, 104);
  static const CoverageCase whole{evaluate::sample_surface_uniformly(cup, kRegionSamples, 1),
                                  tactile_cloud_on(cup, kTactileSamples, 0.0005, 35.0, 2)};
  static const CoverageCase halved = [] {
    CoverageCase c{whole.region, tactile_cloud_on(cup, 2 * kTactileSamples, 0.0005, 35.0, 3)};
    std::erase_if(c.cloud.samples, [](const core::TactileSample& s) { return s.position.x() >= 0.0; });
    return c;
  }();
  static const CoverageCase sweep = [] {
    CoverageCase c = whole;
    for (core::TactileSample& s : c.cloud.samples) {
      s.t_s = 35.0 * (std::atan2(s.position.y(), s.position.x()) + M_PI) / (2.0 * M_PI);
    }
    return c;
  }();
  return kind == 0 ? whole : kind == 1 ? halved : sweep;
}

/// compute_coverage: tree build, one bounded nearest query per region sample
/// for δ = 2, 5, 10 mm, and the earliest-time search for coverage_over_time.
void BM_ComputeCoverage(benchmark::State& state) {
  const CoverageCase& c = coverage_case(state.range(0));
  for (auto _ : state) {
    const evaluate::CoverageResult result = evaluate::compute_coverage(c.region.points, c.cloud, {});
    benchmark::DoNotOptimize(result.by_delta.data());
  }
  state.counters["tactile"] = static_cast<double>(c.cloud.size());
  state.counters["coverage@5mm"] = evaluate::compute_coverage(c.region.points, c.cloud, {}).at(0.005);
}
BENCHMARK(BM_ComputeCoverage)->ArgName("cloud")->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

/// Coverage at δ only (what Open3D's 0.55 s compares with): tree build and
/// one bounded nearest query per region sample.
void BM_CoverageAtDeltas(benchmark::State& state) {
  const CoverageCase& c = coverage_case(state.range(0));
  const Eigen::MatrixX3d tactile = core::positions(c.cloud);
  for (auto _ : state) {
    const evaluate::PointIndex index(tactile);
    const Eigen::VectorXd nearest = index.nearest_distances_within(c.region.points, 0.010);
    benchmark::DoNotOptimize(nearest.data());
  }
}
BENCHMARK(BM_CoverageAtDeltas)->ArgName("cloud")->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

/// The coverage-over-time search alone: earliest second of a tactile sample
/// within 5 mm of each region sample, tree build included.
void BM_EarliestTimeWithin(benchmark::State& state) {
  const CoverageCase& c = coverage_case(state.range(0));
  const Eigen::MatrixX3d tactile = core::positions(c.cloud);
  Eigen::VectorXd times(tactile.rows());
  // Whole seconds, as compute_coverage searches them.
  for (Eigen::Index i = 0; i < times.size(); ++i) {
    times[i] = std::ceil(c.cloud.samples[static_cast<std::size_t>(i)].t_s);
  }
  for (auto _ : state) {
    const Eigen::VectorXd earliest = evaluate::EarliestTimeIndex(tactile, times).earliest_within(c.region.points, 0.005);
    benchmark::DoNotOptimize(earliest.data());
  }
}
BENCHMARK(BM_EarliestTimeWithin)->ArgName("cloud")->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_PointIndexBuild(benchmark::State& state) {
  const Eigen::MatrixX3d tactile = core::positions(coverage_case(0).cloud);
  for (auto _ : state) {
    const evaluate::PointIndex index(tactile);
    benchmark::DoNotOptimize(index.size());
  }
}
BENCHMARK(BM_PointIndexBuild)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace palpate::bench
