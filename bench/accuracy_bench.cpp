// Accuracy of 100,000 tactile samples against a 50,000-triangle cup-sized
// mesh, tree build included (target: ≤ 0.2 s on one thread).

#include <benchmark/benchmark.h>

#include "metric_bench_meshes.hpp"
#include "palpate/evaluate/accuracy.hpp"

namespace palpate::bench {
namespace {

const core::TriangleMesh& cup() {
  static const core::TriangleMesh mesh = cup_like_mesh(240, 104);  // 50,160 triangles
  return mesh;
}

/// 100,000 samples off the surface by N(0, σ²) along the normal, in shuffled
/// order; σ = noise_um micrometres. The cost of a query grows with its
/// distance to the surface (more triangles lie within that distance).
Eigen::MatrixX3d tactile_positions(std::int64_t noise_um) {
  return core::positions(tactile_cloud_on(cup(), 100000, 1e-6 * static_cast<double>(noise_um), 35.0, 5));
}

void BM_ComputeAccuracy(benchmark::State& state) {
  const Eigen::MatrixX3d positions = tactile_positions(state.range(0));
  for (auto _ : state) {
    const evaluate::DistanceSummary accuracy = evaluate::compute_accuracy(positions, cup());
    benchmark::DoNotOptimize(accuracy.mean_m);
  }
  state.counters["triangles"] = static_cast<double>(cup().num_faces());
}
BENCHMARK(BM_ComputeAccuracy)->ArgName("noise_um")->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

void BM_SurfaceDistanceTreeBuild(benchmark::State& state) {
  for (auto _ : state) {
    const geometry::SurfaceDistanceTree tree(cup());
    benchmark::DoNotOptimize(&tree);
  }
}
BENCHMARK(BM_SurfaceDistanceTreeBuild)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace palpate::bench
