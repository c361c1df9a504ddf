#include "palpate/core/time_series_recorder.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <ostream>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>

#include "palpate/core/atomic_file.hpp"
#include "palpate/core/input_error.hpp"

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

constexpr const char* kHeader = "t,n_contacts,max_force,mean_force,reference_index";

/// Parses the next comma-separated field of `rest` whole as T and drops it from `rest`.
template <typename T>
bool parse_field(std::string_view& rest, T& value) {
  const std::size_t comma = rest.find(',');
  const std::string_view field = rest.substr(0, comma);
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (error != std::errc() || end != field.data() + field.size() || field.empty()) return false;
  rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
  if constexpr (std::is_floating_point_v<T>) return std::isfinite(value);
  return true;
}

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

std::vector<TimeSeriesRow> read_time_series_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open the time series");
  std::string line;
  if (!std::getline(in, line) || line != kHeader)
    throw InputError(path, 1, std::string("expected the header '") + kHeader + "'");
  std::vector<TimeSeriesRow> rows;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::string_view rest = line;
    TimeSeriesRow row;
    const bool parsed = parse_field(rest, row.t_s) && parse_field(rest, row.n_contacts) &&
                        parse_field(rest, row.max_force_N) && parse_field(rest, row.mean_force_N) &&
                        parse_field(rest, row.reference_index) && rest.empty() && line.back() != ',';
    if (!parsed) throw InputError(path, number, std::string("expected 5 numbers: ") + kHeader);
    if (row.n_contacts < 0 || row.max_force_N < 0.0 || row.mean_force_N < 0.0)
      throw InputError(path, number, "negative contact count or force");
    rows.push_back(row);
  }
  return rows;
}

void write_time_series_csv(std::span<const TimeSeriesRow> rows, const std::filesystem::path& path) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << kHeader << '\n';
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
