#pragma once
// An empty directory of the test's own under the system temp directory,
// named after the test and the process so parallel ctest runs stay apart.

#include <unistd.h>

#include <filesystem>
#include <string>

namespace palpate::testing {

inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("palpate_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace palpate::testing
