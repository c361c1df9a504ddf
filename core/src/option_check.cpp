#include "palpate/core/option_check.hpp"

#include <cmath>
#include <cstdio>

namespace palpate::core {

OptionError::OptionError(std::string name, std::string problem)
    : InputError(name, problem), name_(std::move(name)), problem_(std::move(problem)) {}

std::string format_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

void require(bool condition, std::string_view field, const std::string& problem) {
  if (!condition) throw OptionError(std::string(field), problem);
}

void require_positive(double value, std::string_view field) {
  require(std::isfinite(value) && value > 0.0, field, "must be > 0, got " + format_number(value));
}

void require_non_negative(double value, std::string_view field) {
  require(std::isfinite(value) && value >= 0.0, field, "must be >= 0, got " + format_number(value));
}

void require_in_range(double value, double low, double high, std::string_view field) {
  require(value >= low && value <= high, field,
          "must be in [" + format_number(low) + ", " + format_number(high) + "], got " + format_number(value));
}

void require_at_least(long long value, long long minimum, std::string_view field) {
  require(value >= minimum, field, "must be >= " + std::to_string(minimum) + ", got " + std::to_string(value));
}

void require_count_in_range(long long value, long long low, long long high, std::string_view field) {
  require(value >= low && value <= high, field,
          "must be in [" + std::to_string(low) + ", " + std::to_string(high) + "], got " + std::to_string(value));
}

void require_positive_at_most(double value, double high, std::string_view field) {
  require(value > 0.0 && value <= high, field,
          "must be in (0, " + format_number(high) + "], got " + format_number(value));
}

void require_finite(double value, std::string_view field) {
  require(std::isfinite(value), field, "must be finite, got " + format_number(value));
}

void OptionNames::add(std::string field, std::string name) {
  names_.insert_or_assign(std::move(field), Written{std::move(name), {}, 0});
}

void OptionNames::add(std::string field, std::string key, std::filesystem::path file, int line) {
  names_.insert_or_assign(std::move(field), Written{std::move(key), std::move(file), line});
}

void OptionNames::rethrow(const OptionError& error) const {
  const auto it = names_.find(error.name());
  if (it == names_.end()) throw error;
  const Written& written = it->second;
  if (written.file.empty()) throw OptionError(written.name, error.problem());
  const std::string message = "key '" + written.name + "': " + error.problem();
  if (written.line > 0) throw InputError(written.file, written.line, message);
  throw InputError(written.file, message);
}

}  // namespace palpate::core
