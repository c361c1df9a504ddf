// Bump localization on the shipped-demo kind of run: the default raster scan
// (4 fingertips, 29 s at 1 kHz, ~100k samples) over a 0.3 × 0.3 m table with
// a raised-cosine bump (10 mm high, radius 15 mm) where the table-bump object
// has it. Target: palpate bump, first_detected_t included, well under 5 s.
// Counters give the accuracy, so a speed-up that breaks it shows.

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "palpate/evaluate/bump.hpp"
#include "palpate/objects/synthetic_scan.hpp"

namespace {

using namespace palpate;

const Eigen::Vector2d kBumpCenter(0.06, -0.04);  // off every fingertip line when shifted (below)
constexpr double kBumpRadius = 0.015;
constexpr double kBumpHeight = 0.010;

// A 2 mm grid over the table top, z = 0, with the bump centred at `center`.
core::TriangleMesh table_with_bump(const Eigen::Vector2d& center) {
  constexpr int kCells = 150;
  constexpr double kCell = 0.002;
  const int side = kCells + 1;
  core::TriangleMesh mesh;
  mesh.vertices.resize(side * side, 3);
  for (int j = 0; j < side; ++j) {
    for (int i = 0; i < side; ++i) {
      const Eigen::Vector2d xy(-0.15 + i * kCell, -0.15 + j * kCell);
      const double r = (xy - center).norm();
      const double z = r < kBumpRadius ? 0.5 * kBumpHeight * (1.0 + std::cos(std::numbers::pi * r / kBumpRadius)) : 0.0;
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

// Range(0): offset of the bump from the nearest fingertip line, mm (the
// default scan's lines are 20 mm apart, one through y = −0.04).
Eigen::Vector2d bump_center(const benchmark::State& state) {
  return kBumpCenter + Eigen::Vector2d(0.0, 0.001 * static_cast<double>(state.range(0)));
}

void BM_SynthesizeRasterScan(benchmark::State& state) {
  const core::TriangleMesh mesh = table_with_bump(bump_center(state));
  std::size_t samples = 0;
  for (auto _ : state) {
    const core::TactileCloud cloud = objects::synthesize_raster_scan(mesh, {});
    samples = cloud.size();
    benchmark::DoNotOptimize(cloud.samples.data());
  }
  state.counters["samples"] = static_cast<double>(samples);
  state.counters["rays_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * static_cast<double>(samples), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SynthesizeRasterScan)->Arg(0)->Unit(benchmark::kMillisecond);

void report_accuracy(benchmark::State& state, const evaluate::BumpEstimate& e) {
  const Eigen::Vector3d truth(bump_center(state).x(), bump_center(state).y(), 0.0);
  state.counters["center_error_mm"] = e.detected ? 1e3 * (e.center - truth).norm() : NAN;
  state.counters["height_error_mm"] = e.detected ? 1e3 * (e.height_m - kBumpHeight) : NAN;
  state.counters["false_bumps"] = e.false_bumps;
}

void BM_EstimateBump(benchmark::State& state) {
  const core::TactileCloud cloud = objects::synthesize_raster_scan(table_with_bump(bump_center(state)), {});
  evaluate::BumpEstimate estimate;
  for (auto _ : state) {
    estimate = evaluate::estimate_bump(cloud, evaluate::BumpOptions{});
    benchmark::DoNotOptimize(estimate);
  }
  state.counters["samples"] = static_cast<double>(cloud.size());
  report_accuracy(state, estimate);
}
BENCHMARK(BM_EstimateBump)->Arg(0)->Arg(5)->Arg(10)->Unit(benchmark::kMillisecond);

// With first_detected_t: estimate_bump on each 0.25 s prefix, walking back
// from the end until the estimate disagrees.
void BM_LocalizeBump(benchmark::State& state) {
  const core::TactileCloud cloud = objects::synthesize_raster_scan(table_with_bump(bump_center(state)), {});
  evaluate::BumpReport report;
  for (auto _ : state) {
    report = evaluate::localize_bump(cloud, evaluate::BumpOptions{});
    benchmark::DoNotOptimize(report);
  }
  report_accuracy(state, report.estimate);
  state.counters["first_detected_t_s"] = report.first_detected_t_s.value_or(NAN);
  state.counters["last_t_s"] = cloud.samples.back().t_s;
}
BENCHMARK(BM_LocalizeBump)->Arg(0)->Unit(benchmark::kMillisecond);

}  // namespace
