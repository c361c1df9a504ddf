#pragma once
// The words of a line of text and the numbers they hold, shared by every text
// format core reads (PLY and PCD, OBJ, OFF, STL). A number is taken only when
// the whole word is one: "0.01x" is refused where a stream or std::stod would
// read 0.01 and stop.

#include <charconv>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace palpate::core::detail {

/// The value of `word` (decimal, optional sign, exponent, "nan", "inf"),
/// nothing when any character of it is not part of the number.
inline std::optional<double> parse_number(std::string_view word) {
  if (word.starts_with('+')) word.remove_prefix(1);
  double value = 0.0;
  const auto [stop, error] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (error != std::errc{} || stop != word.data() + word.size() || word.empty()) return std::nullopt;
  return value;
}

/// The value of `word` as a whole number in int64's range, nothing otherwise.
inline std::optional<std::int64_t> parse_integer(std::string_view word) {
  if (word.starts_with('+')) word.remove_prefix(1);
  std::int64_t value = 0;
  const auto [stop, error] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (error != std::errc{} || stop != word.data() + word.size() || word.empty()) return std::nullopt;
  return value;
}

/// The words of `line` between spaces and tabs (a trailing '\r' is a space).
inline std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

/// split_words, each word copied: for headers whose words outlive the line.
inline std::vector<std::string> split_words_copied(std::string_view line) {
  const std::vector<std::string_view> words = split_words(line);
  return {words.begin(), words.end()};
}

}  // namespace palpate::core::detail
