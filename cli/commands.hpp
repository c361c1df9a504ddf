#pragma once
// Each subcommand is one thin file that declares its options on a CLI11
// subcommand and, in the callback, calls the library. Bad input is reported by
// throwing core::InputError; main() turns it into one line and exit code 2.

#include <CLI/CLI.hpp>
#include <exception>

namespace palpate::cli {

void add_explore_command(CLI::App& app);
void add_evaluate_command(CLI::App& app);
void add_bump_command(CLI::App& app);
void add_objects_command(CLI::App& app);
void add_reconstruct_command(CLI::App& app);
void add_report_command(CLI::App& app);
void add_sweep_command(CLI::App& app);
void add_demo_command(CLI::App& app);
void add_view_command(CLI::App& app);

/// Prints the one error line of `e` as main() does (bad input, or an
/// internal failure) and returns its exit code, 2 or 1.
int print_failure(const std::exception& e);

}  // namespace palpate::cli
