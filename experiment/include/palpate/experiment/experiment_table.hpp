#pragma once
// Tables of exploration runs, as the thesis reports them (Table 4.3): for each
// controller, the number of simultaneous contacts and the largest and mean
// contact force of each time step, mean ± std over the steps with a contact,
// pooled over all of that controller's runs (the thesis pools its four cups).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "palpate/core/time_series_recorder.hpp"
#include "palpate/experiment/run_record.hpp"

namespace palpate::experiment {

/// A box plot's five numbers (Tukey): quartiles, median, and the whiskers at
/// the most extreme values within 1.5 interquartile ranges of the box.
struct BoxSummary {
  double whisker_low = 0.0;
  double q1 = 0.0;
  double median = 0.0;
  double q3 = 0.0;
  double whisker_high = 0.0;
};

/// Of `values` (any order; all zero when empty). Quartiles interpolate
/// linearly between order statistics.
[[nodiscard]] BoxSummary box_summary(std::vector<double> values);

/// The p-quantile (p in [0, 1]) of `sorted` (ascending, not empty),
/// interpolating linearly between order statistics.
[[nodiscard]] double quantile_of_sorted(const std::vector<double>& sorted, double p);

/// The width of the bins of ReportedRun::series, s.
inline constexpr double kSeriesBin_s = 0.1;

/// The time series' steps in [t_s, t_s + kSeriesBin_s).
struct SeriesBin {
  double t_s = 0.0;
  /// The mean number of contacts of the bin's steps.
  double contacts = 0.0;
  /// The highest max force of its steps, N.
  double max_force_N = 0.0;
  /// The mean of the mean force of its steps with a contact (0 without one), N.
  double mean_force_N = 0.0;
};

/// What one run directory (palpate explore) holds for the tables: its
/// record, the statistics of its time series and its scores.
struct ReportedRun {
  std::filesystem::path dir;
  /// DIR/run.json.
  RunRecord record;
  /// The scene file's stem ("exp2-cup1").
  std::string scene;
  /// The object's mesh stem ("cup1"; empty when run.json names no object).
  std::string object;
  /// Recomputed from timeseries.csv, the per-step record.
  core::ContactStatistics statistics;
  /// Distributions over the steps with a contact (the thesis' Figure 4.14).
  BoxSummary contacts_box;
  BoxSummary max_force_box;
  /// The number of contacts and the max force (N) of each step with a
  /// contact, in time order: what box plots pool across runs.
  std::vector<float> contacts_steps;
  std::vector<float> max_force_steps_N;
  /// The time series in bins of kSeriesBin_s, for plots over time.
  std::vector<SeriesBin> series;
  /// From DIR/metrics.json when it is there: coverage at its
  /// coverage_over_time_delta (a fraction) at t = 0, 1, 2 … s.
  std::vector<std::pair<double, double>> coverage_over_time;
  double coverage_over_time_delta_m = 0.0;
  /// The highest max force of any step, N (the thesis' "maximum of 1.32 N").
  double peak_force_N = 0.0;
  /// From DIR/metrics.json (palpate evaluate, or sweep --score) when it is
  /// there: coverage at 5 mm of its region, a fraction.
  std::optional<double> coverage_5mm;
  std::string coverage_region;
  /// From DIR/bump.json when it holds a comparison with the truth: whether
  /// it was a hit, and the center error when the bump was detected, m.
  std::optional<bool> bump_hit;
  std::optional<double> bump_center_error_m;
};

/// Reads DIR/run.json and DIR/timeseries.csv, and DIR/metrics.json and
/// DIR/bump.json when they are there. Throws core::InputError naming the file
/// on a missing record, malformed JSON, a missing or mistyped key, or a
/// malformed time series.
[[nodiscard]] ReportedRun read_reported_run(const std::filesystem::path& dir);

/// The run directories `paths` name, for palpate report: a path that holds
/// a run.json is one; a path that does not, but has subdirectories that do (a
/// sweep's output directory), stands for those, in name order (temporaries
/// of runs under way left out); any other path is kept as it is, for
/// read_reported_run to name what is missing.
[[nodiscard]] std::vector<std::filesystem::path> run_directories(std::span<const std::filesystem::path> paths);

/// How many of the record's events are of `kind` ("yield", "retreat").
[[nodiscard]] int count_events(const RunRecord& record, std::string_view kind);

struct ControllerPool {
  /// Empty when the pool spans scenes and strategies (pool_by_controller).
  std::string scene;
  std::string controller;
  std::string strategy;
  int runs = 0;
  core::ContactStatistics statistics;
  /// The highest peak_force_N of the runs, N.
  double peak_force_N = 0.0;
  /// The force guard's events of the runs (RunRecord::events), by kind.
  int yields = 0;
  int retreats = 0;
  /// Over the runs that have them: coverage at 5 mm (mean, population std;
  /// `scored` runs), and how many bumps were compared and hit, with the
  /// center errors of those detected.
  core::MeanStd coverage_5mm;
  int scored = 0;
  int bumps = 0;
  int bump_hits = 0;
  core::MeanStd bump_center_error_m;
  int bumps_detected = 0;
};

/// One pool per controller, across scenes, in the order the controllers
/// first appear in `runs`.
[[nodiscard]] std::vector<ControllerPool> pool_by_controller(std::span<const ReportedRun> runs);
/// One pool per scene, controller and strategy (a scene's seeds pooled), in
/// the order they first appear in `runs`.
[[nodiscard]] std::vector<ControllerPool> pool_by_scene_and_controller(std::span<const ReportedRun> runs);

/// Mean and population std of `values` (all zero when empty).
[[nodiscard]] core::MeanStd mean_std_of(const std::vector<double>& values);
/// Mean and population std of the union of two samples of n_a and n_b values.
[[nodiscard]] core::MeanStd pooled(const core::MeanStd& a, long long n_a, const core::MeanStd& b, long long n_b);

/// Markdown: one row per run (scene, controller, strategy when some run's is
/// not `fixed`, seed, steps in contact, the three statistics, real-time
/// factor, status).
[[nodiscard]] std::string runs_markdown(std::span<const ReportedRun> runs);
/// Markdown, Table 4.3's layout: a column per controller, a row per statistic.
[[nodiscard]] std::string controllers_markdown(std::span<const ControllerPool> pools);
/// Markdown: one row per pool of pool_by_scene_and_controller (scene,
/// controller, strategy when some pool's is not `fixed`, runs, steps in
/// contact, the three statistics, peak force).
[[nodiscard]] std::string scenes_markdown(std::span<const ControllerPool> pools);
/// The tables under headings: what palpate report prints and sweep writes.
/// The per-scene table appears when some scene and controller has more than
/// one run (seeds); the coverage per object and strategy
/// (coverage_comparison.hpp) when some run has a coverage curve.
[[nodiscard]] std::string report_markdown(std::span<const ReportedRun> runs);
/// CSV, one row per run, full precision: dir,scene,controller,seed,status,
/// steps_in_contact,contacts_mean,contacts_std,max_force_mean,max_force_std,
/// mean_force_mean,mean_force_std,peak_force,sim_s,real_time_factor,
/// coverage_5mm,bump_hit,bump_center_error (these three empty when the
/// run has no metrics.json / bump.json),yields,retreats,strategy.
[[nodiscard]] std::string runs_csv(std::span<const ReportedRun> runs);

}  // namespace palpate::experiment
