#pragma once
// An empty directory of the test's own under the system temp directory,
// named after the test and the process so parallel ctest runs stay apart.

#include <gtest/gtest.h>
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

/// fresh_dir named after the running test ("Suite.Name").
inline std::filesystem::path fresh_test_dir() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return fresh_dir(std::string(info->test_suite_name()) + "." + info->name());
}

}  // namespace palpate::testing
