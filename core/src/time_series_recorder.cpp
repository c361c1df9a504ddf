#include "palpate/core/time_series_recorder.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <ostream>
#include <string>

#include "palpate/core/atomic_file.hpp"

namespace palpate::core {
namespace {

/// Accumulates a mean and a population variance (Welford: stable for long runs).
struct RunningMeanStd {
  long long count = 0;
  double mean = 0.0;
  double m2 = 0.0;
  void add(double x) {
    ++count;
    const double delta = x - mean;
    mean += delta / static_cast<double>(count);
    m2 += delta * (x - mean);
  }
  [[nodiscard]] MeanStd result() const {
    return count == 0 ? MeanStd{} : MeanStd{mean, std::sqrt(m2 / static_cast<double>(count))};
  }
};

void put_number(std::ostream& out, double value) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof(buffer), value).ptr;
  out.write(buffer, end - buffer);
}

}  // namespace

ContactStatistics contact_statistics(std::span<const TimeSeriesRow> rows) {
  RunningMeanStd contacts, max_force, mean_force;
  for (const TimeSeriesRow& row : rows) {
    if (row.n_contacts < 1) continue;
    contacts.add(row.n_contacts);
    max_force.add(row.max_force_N);
    mean_force.add(row.mean_force_N);
  }
  return ContactStatistics{contacts.count, contacts.result(), max_force.result(), mean_force.result()};
}

void write_time_series_csv(std::span<const TimeSeriesRow> rows, const std::filesystem::path& path) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << "t,n_contacts,max_force,mean_force,reference_index\n";
    for (const TimeSeriesRow& row : rows) {
      put_number(out, row.t_s);
      out << ',' << row.n_contacts << ',';
      put_number(out, row.max_force_N);
      out << ',';
      put_number(out, row.mean_force_N);
      out << ',' << row.reference_index << '\n';
    }
  });
}

TimeSeriesRecorder::TimeSeriesRecorder(std::optional<std::filesystem::path> csv) : csv_(std::move(csv)) {}

void TimeSeriesRecorder::begin(long long steps) {
  if (steps > 0) reserve(rows_.size() + static_cast<std::size_t>(steps));
}

void TimeSeriesRecorder::record(const StepRecord& step) {
  TimeSeriesRow row;
  row.t_s = step.t_s;
  row.n_contacts = static_cast<int>(step.contacts.size());
  row.reference_index = step.reference_index;
  double sum_N = 0.0;
  for (const Contact& contact : step.contacts) {
    row.max_force_N = std::max(row.max_force_N, contact.force_N);
    sum_N += contact.force_N;
  }
  if (row.n_contacts > 0) row.mean_force_N = sum_N / row.n_contacts;
  rows_.push_back(row);
}

void TimeSeriesRecorder::finish() {
  if (csv_) write_time_series_csv(rows_, *csv_);
}

}  // namespace palpate::core
