#pragma once
// The temporaries a process writes before renaming them into place (a run's
// directory, every atomically written file), named "<target>.tmp-HOST-PID-N".
// A process registers the ones it holds so that a signal can remove them
// (cli: remove_temporaries_on_signals); a process killed outright (SIGKILL)
// leaves them behind, and the next writer of the same target removes those
// whose process is gone. The host in the name keeps processes of other
// machines writing to a shared file system apart: only this host's
// temporaries are judged.

#include <filesystem>
#include <optional>
#include <string>

namespace palpate::core {

/// `prefix` + ".tmp-HOST-PID-N", N counting this process's temporaries.
[[nodiscard]] std::filesystem::path temporary_path(const std::filesystem::path& prefix);

/// Remembers `path` (file or directory) until release_temporary(path).
void register_temporary(const std::filesystem::path& path);
void release_temporary(const std::filesystem::path& path);

/// A scratch directory at temporary_path(prefix), registered while it lives
/// and removed, with everything in it, however its scope ends.
class TemporaryDirectory {
 public:
  explicit TemporaryDirectory(const std::filesystem::path& prefix);
  ~TemporaryDirectory();
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// Removes every registered temporary. Safe to call from the one thread that
/// handles signals while others run (it takes the registry's lock).
void remove_registered_temporaries();

/// The temporaries of `prefix` (see temporary_path) left by processes of this
/// host that no longer run are removed. Returns the pid of a live process
/// that holds one, if any: the target is being written by someone else.
std::optional<int> clean_stale_temporaries(const std::filesystem::path& prefix);

}  // namespace palpate::core
