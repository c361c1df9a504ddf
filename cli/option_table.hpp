#pragma once
// A subcommand's option table. A flag that sets a field of a library options
// struct is declared with that field's name, so that the OptionError of the
// struct's validate() reaches the user under the flag they wrote.

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <string>
#include <utility>

#include "palpate/core/option_check.hpp"

namespace palpate::cli {

/// A whole number >= 0 for an unsigned option: CLI11 would wrap "-1" round
/// to 2^64 - 1.
inline CLI::Validator whole_number() {
  return CLI::Validator(
      [](const std::string& text) {
        const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
        return digits ? std::string() : "must be a whole number >= 0, got " + text;
      },
      "UINT");
}

class OptionTable {
 public:
  explicit OptionTable(CLI::App* command) : command_(command), names_(std::make_shared<core::OptionNames>()) {}

  /// Declares `flag` for `value`, which is (or is copied into) options field `field`.
  template <class T>
  CLI::Option* add(const std::string& flag, T& value, const char* field, const std::string& description) {
    names_->add(field, flag);
    return command_->add_option(flag, value, description);
  }

  /// Names a further field that `flag` sets (one flag may feed several structs).
  void also(const std::string& flag, const char* field) { names_->add(field, flag); }

  /// Sets the command's callback: `run`, its option errors naming flags.
  void on_run(std::function<void()> run) {
    command_->callback([names = names_, run = std::move(run)] { names->translate(run); });
  }

  [[nodiscard]] CLI::App* command() const { return command_; }

 private:
  CLI::App* command_;
  std::shared_ptr<core::OptionNames> names_;
};

}  // namespace palpate::cli
