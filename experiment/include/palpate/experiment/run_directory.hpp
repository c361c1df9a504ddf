#pragma once
// The directory one run writes (docs/ARCHITECTURE.md, "A run directory"): tactile.pcd,
// tactile.ply, timeseries.csv, trajectory.csv, links.json (written by the
// recorders' finish()), run.json
// (written by commit()), and whatever other recorders add.
//
// All-or-nothing: files are written into a temporary sibling directory
// "DIR.tmp-<host>-<pid>-<n>" (core/temporary_paths.hpp), and commit() writes run.json last and then renames the
// directory to DIR. A run that throws before commit() (bad input, I/O error,
// a crash) leaves no DIR, and the destructor removes the temporary directory.
// A run that diverged is committed all the same, with status "diverged" and
// the error in run.json, because what it recorded up to then is valid.

#include <filesystem>
#include <string>
#include <string_view>

#include "palpate/experiment/run_record.hpp"

namespace palpate::experiment {

class RunDirectory {
 public:
  /// Creates the temporary directory beside `dir`, after removing those of
  /// dead processes. Throws core::InputError when `dir` names no directory,
  /// already exists, its parent does not, a live process is writing it, or
  /// the temporary cannot be made (a read-only or virtual file system).
  explicit RunDirectory(std::filesystem::path dir);
  /// Removes the temporary directory unless commit() succeeded.
  ~RunDirectory();
  RunDirectory(const RunDirectory&) = delete;
  RunDirectory& operator=(const RunDirectory&) = delete;

  /// Where a file called `name` goes before commit (inside the temporary directory).
  [[nodiscard]] std::filesystem::path file(std::string_view name) const;

  /// Writes run.json (write_run_record) and renames the temporary directory
  /// to the final one. Call once, after the recorders' finish().
  void commit(const RunRecord& record);

  [[nodiscard]] const std::filesystem::path& final_path() const { return dir_; }
  [[nodiscard]] const std::filesystem::path& temporary_path() const { return tmp_; }

 private:
  std::filesystem::path dir_;
  std::filesystem::path tmp_;
  bool committed_ = false;
};

}  // namespace palpate::experiment
