#pragma once
// What every fuzz target shares: a scratch file per process for the readers
// that take a path, and the one exception a reader may throw on bad input.
//
// A target returns normally when a reader accepts its input or rejects it
// with core::InputError (the readers' contract). Anything else is a finding
// that libFuzzer reports and saves: another exception escaping (libFuzzer
// sees the abort of std::terminate), a crash, an AddressSanitizer or
// UndefinedBehaviorSanitizer report, a leak at exit, a timeout or an OOM.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "palpate/core/input_error.hpp"

namespace palpate::fuzz {

/// A folder of its own under the system's temporary directory,
/// "palpate-fuzz-<pid>", removed with everything in it at exit.
class ScratchDirectory {
 public:
  ScratchDirectory()
      : path_(std::filesystem::temp_directory_path() / ("palpate-fuzz-" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path_);
  }
  ~ScratchDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

  /// Overwrites `name` in the folder with `size` bytes at `data`; returns its path.
  std::filesystem::path write(const std::string& name, const std::uint8_t* data, std::size_t size) const {
    const std::filesystem::path file = path_ / name;
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return file;
  }

 private:
  std::filesystem::path path_;
};

/// The one folder of this process, created on first use (reused across
/// iterations, so an iteration costs one write).
inline const ScratchDirectory& scratch() {
  static const ScratchDirectory directory;
  return directory;
}

/// The scratch folder with the tiny meshes of tests/fuzz/fixtures copied
/// into it (tetra.ply, a closed tetrahedron, and tetra.base.ply, its base
/// face), for readers that load the meshes a file names: the seeds name them,
/// so valid inputs reach the mesh loading at little cost per iteration.
inline const ScratchDirectory& scratch_with_fixtures() {
  static const bool copied = [] {
    for (const char* name : {"tetra.ply", "tetra.base.ply"}) {
      std::filesystem::copy_file(std::filesystem::path(PALPATE_FUZZ_FIXTURE_DIR) / name, scratch().path() / name,
                                 std::filesystem::copy_options::overwrite_existing);
    }
    return true;
  }();
  (void)copied;
  return scratch();
}

/// Calls `read()`; returns normally for success and for core::InputError.
template <typename Read>
void expect_success_or_input_error(Read read) {
  try {
    read();
  } catch (const core::InputError&) {
    // Bad input, rejected as the contract says.
  }
}

}  // namespace palpate::fuzz
