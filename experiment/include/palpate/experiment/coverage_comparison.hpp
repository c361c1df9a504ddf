#pragma once
// Comparing the ways a run chooses its touches (touch_strategy.hpp) object by
// object: the scored runs grouped by object (run.json's object mesh stem) and
// the region they were scored on, then by strategy (run.json's `strategy`);
// each group's coverage over time (metrics.json's coverage_over_time, at
// whole seconds) over its seeds, and its coverage at the time the object's
// fixed-strategy runs end and at its runs' own end. palpate report prints
// the table (coverage_markdown); its --html page draws a plot per object.

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "palpate/experiment/experiment_table.hpp"

namespace palpate::experiment {

/// The coverage (a fraction) of `run` at t_s, from its coverage_over_time:
/// the value at the last whole second ≤ t_s (a sample sensed at t counts
/// from second ceil(t) on, so the curve at a second holds every sample up to
/// it), 0 before the first, and the last value after the curve ends (nothing
/// was sensed later, or the run had ended). A tolerance of 1 ms lets a run
/// that ended at 34.9999 s count its 35th second. Precondition: the run has
/// a curve.
[[nodiscard]] double coverage_at(const ReportedRun& run, double t_s);

/// The runs of one object and one strategy.
struct StrategyCoverage {
  std::string strategy;
  /// The runs' directories, in the order given.
  std::vector<std::filesystem::path> runs;
  /// The whole seconds 0, 1, … up to the end of the longest run's curve,
  /// and at each the runs' mean, lowest and highest coverage_at (fractions).
  std::vector<double> t_s;
  std::vector<double> mean;
  std::vector<double> low;
  std::vector<double> high;
  /// coverage_at the object's fixed_end_s over the runs (mean and population
  /// std); absent when the object has no fixed-strategy run.
  std::optional<core::MeanStd> at_fixed_end;
  /// The coverage at each run's own end (its sim_s: the budget, or the
  /// scene's duration for `fixed`), mean and population std over the runs.
  core::MeanStd at_end;
  /// The mean of the runs' sim_s, s.
  double end_s = 0.0;
};

struct ObjectCoverage {
  /// The object's mesh stem ("table-bump") and the region its runs were scored on.
  std::string object;
  std::string region;
  /// The curves' δ (metrics.json's coverage_over_time_delta; score_run's is
  /// 5 mm), m, of the group's first run.
  double delta_m = 0.0;
  /// When the object's fixed-strategy runs end: the latest sim_s among those
  /// scored, s; absent without one.
  std::optional<double> fixed_end_s;
  /// In the order of touch_strategy_names(), then any other in the order of `runs`.
  std::vector<StrategyCoverage> strategies;
};

/// The runs that have a coverage curve, by object and region in the order
/// they first appear in `runs`, then by strategy. Runs without a curve (not
/// scored, or scored before curves were written) are left out.
[[nodiscard]] std::vector<ObjectCoverage> coverage_by_object_and_strategy(std::span<const ReportedRun> runs);

/// Markdown, a row per object and strategy: object, region, strategy, runs,
/// when the object's fixed runs end (s) and the coverage then (%), the
/// runs' mean end (s) and the coverage then (%), each coverage mean ± std over
/// the runs, the header naming the first object's δ. Empty for no objects.
[[nodiscard]] std::string coverage_markdown(std::span<const ObjectCoverage> objects);

}  // namespace palpate::experiment
