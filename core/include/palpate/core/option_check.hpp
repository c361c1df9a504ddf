#pragma once
// One way to check an options struct. Its validate() names the field it
// rejects ("OccupancyOptions::resolution_m"), because a library does not know
// what the user wrote; whoever read the value (a command's option table, the
// scene reader) keeps an OptionNames and renames the error to the flag or the
// key the user gave, with its file and line.

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <utility>

#include "palpate/core/input_error.hpp"

namespace palpate::core {

/// A value out of its range. what() is "NAME: PROBLEM".
class OptionError : public InputError {
 public:
  OptionError(std::string name, std::string problem);
  [[nodiscard]] const std::string& name() const noexcept { return name_; }
  [[nodiscard]] const std::string& problem() const noexcept { return problem_; }

 private:
  std::string name_;
  std::string problem_;
};

/// "%g" of a value, as the checks print it.
std::string format_number(double value);

/// The checks of a validate(); each throws OptionError(field, "must be …, got VALUE").
void require_positive(double value, std::string_view field);      // finite and > 0
void require_non_negative(double value, std::string_view field);  // finite and >= 0
void require_in_range(double value, double low, double high, std::string_view field);
void require_at_least(long long value, long long minimum, std::string_view field);
void require_count_in_range(long long value, long long low, long long high, std::string_view field);
void require_positive_at_most(double value, double high, std::string_view field);  // in (0, high]
void require_finite(double value, std::string_view field);
/// Throws OptionError(field, problem) unless condition holds.
void require(bool condition, std::string_view field, const std::string& problem);

/// What the user wrote for each options field.
class OptionNames {
 public:
  /// `field` was given as `name`: a command-line flag, or a name another
  /// reader renames in turn (the rethrown error stays an OptionError).
  void add(std::string field, std::string name);
  /// `field` was given as key `key` of `file`, on 1-based `line` (0: unknown).
  void add(std::string field, std::string key, std::filesystem::path file, int line);

  /// Rethrows `error` under the name the user wrote for its field; unchanged
  /// when this table does not know the field.
  [[noreturn]] void rethrow(const OptionError& error) const;

  /// Runs f(), renaming any OptionError it throws.
  template <class F>
  decltype(auto) translate(F&& f) const {
    try {
      return std::forward<F>(f)();
    } catch (const OptionError& error) {
      rethrow(error);
    }
  }

 private:
  struct Written {
    std::string name;
    std::filesystem::path file;  // empty for a flag
    int line = 0;
  };
  std::map<std::string, Written, std::less<>> names_;
};

}  // namespace palpate::core
