#pragma once
// Numbers as text, shared by the tables, the report page, its figures and the
// run view, so that one number reads the same wherever it is printed.

#include <charconv>
#include <cstdio>
#include <string>

#include "palpate/core/time_series_recorder.hpp"

namespace palpate::experiment {

/// `value` with `digits` digits after the point (printf's %.*f).
inline std::string fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, value);
  return buffer;
}

/// "mean ± std", each with two digits after the point.
inline std::string mean_std(const core::MeanStd& value) { return fixed(value.mean, 2) + " ± " + fixed(value.std, 2); }

/// A fraction as "mean ± std" in percent, each with one digit after the point.
inline std::string percent(const core::MeanStd& value) {
  return fixed(100.0 * value.mean, 1) + " ± " + fixed(100.0 * value.std, 1);
}

/// The shortest text that reads back as `value` exactly (std::to_chars), for
/// CSV files and gnuplot data.
inline std::string exact(double value) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof(buffer), value).ptr;
  return std::string(buffer, end);
}

}  // namespace palpate::experiment
