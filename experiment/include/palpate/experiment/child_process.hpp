#pragma once
// Child processes of the palpate program (sweep runs palpate explore, report
// runs gnuplot): started with posix_spawn, waited for by pid.

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace palpate::experiment {

struct ChildOptions {
  /// Both stdout and stderr go to this file (truncated) when set.
  std::optional<std::filesystem::path> output;
  /// The child's working directory when set.
  std::optional<std::filesystem::path> directory;
  /// A palpate child asks the kernel to end it when this process dies
  /// (PALPATE_DIE_WITH_PARENT, cli/signal_cleanup.hpp), so that no run of a
  /// killed sweep goes on writing.
  bool die_with_parent = false;
};

/// Starts `program` (a path, or a name looked up on PATH) with `arguments`
/// (argv[1…]), no signal blocked in it. Throws std::runtime_error when it
/// cannot be started.
pid_t start_child(const std::string& program, const std::vector<std::string>& arguments,
                  const ChildOptions& options = {});

struct FinishedChild {
  pid_t pid = -1;
  /// Exited with status 0.
  bool succeeded = false;
  /// The exit status, or −1 when a signal ended it.
  int exit_code = -1;
};

/// Waits for the child `pid`, or for any child when −1.
FinishedChild wait_for_child(pid_t pid = -1);

/// The last non-empty line a child wrote to its output file (a run's
/// summary, or its error), without a progress line's carriage returns.
[[nodiscard]] std::string last_output_line(const std::filesystem::path& file);

/// This program's own executable (/proc/self/exe).
[[nodiscard]] std::string own_executable();

}  // namespace palpate::experiment
