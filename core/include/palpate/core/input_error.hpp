#pragma once
// Bad input from a user's file or option: the CLI prints what() on one line
// and exits with code 2. Internal failures use other exception types (exit 1).

#include <filesystem>
#include <stdexcept>
#include <string>

namespace palpate::core {

class InputError : public std::runtime_error {
 public:
  /// "SOURCE: MESSAGE", SOURCE being a file path or an option such as "--delta".
  InputError(const std::string& source, const std::string& message);
  /// "FILE:LINE: MESSAGE"; line is 1-based.
  InputError(const std::filesystem::path& file, int line, const std::string& message);
  InputError(const std::filesystem::path& file, const std::string& message);
};

}  // namespace palpate::core
