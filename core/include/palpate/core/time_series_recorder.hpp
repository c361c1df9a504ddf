#pragma once
// The per-step contact statistics of a run (timeseries.csv) and their summary
// over time (run.json), as in the thesis' Table 4.3: mean ± std over the time
// steps with at least one contact.

#include <filesystem>
#include <optional>
#include <span>
#include <vector>

#include "palpate/core/step_recorder.hpp"

namespace palpate::core {

struct TimeSeriesRow {
  /// s
  double t_s = 0.0;
  int n_contacts = 0;
  /// Largest and mean contact force among the contacts of the step, N; 0 without contacts.
  double max_force_N = 0.0;
  double mean_force_N = 0.0;
  int reference_index = -1;
};

/// Mean and standard deviation (population, over time steps) of one quantity.
struct MeanStd {
  double mean = 0.0;
  double std = 0.0;
};

struct ContactStatistics {
  /// Number of steps with at least one contact, over which the rest is taken.
  long long steps_in_contact = 0;
  MeanStd contacts;
  MeanStd max_force_N;
  MeanStd mean_force_N;
};

/// Statistics over the rows with n_contacts ≥ 1 (all zero when there are none).
[[nodiscard]] ContactStatistics contact_statistics(std::span<const TimeSeriesRow> rows);

/// Reads a file written by write_time_series_csv. Throws InputError naming the
/// file and line on a missing file, another header, a short or long line, a
/// field that is not a finite number, or a negative count or force.
[[nodiscard]] std::vector<TimeSeriesRow> read_time_series_csv(const std::filesystem::path& path);

/// CSV with the header `t,n_contacts,max_force,mean_force,reference_index`
/// and one line per row; numbers in their shortest exact decimal form (so
/// equal runs give byte-identical files). Written atomically.
void write_time_series_csv(std::span<const TimeSeriesRow> rows, const std::filesystem::path& path);

class TimeSeriesRecorder final : public StepRecorder {
 public:
  /// `csv`: written at finish() with write_time_series_csv, if given.
  explicit TimeSeriesRecorder(std::optional<std::filesystem::path> csv = std::nullopt);

  /// Reserves a row per step to come.
  void begin(long long steps) override;
  /// Appends one row (allocation amortized: reserve() for a run of known length).
  void record(const StepRecord& step) override;
  void finish() override;

  void reserve(std::size_t steps) { rows_.reserve(steps); }
  [[nodiscard]] const std::vector<TimeSeriesRow>& rows() const { return rows_; }

 private:
  std::optional<std::filesystem::path> csv_;
  std::vector<TimeSeriesRow> rows_;
};

}  // namespace palpate::core
