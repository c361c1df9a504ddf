#pragma once
// Runs the built `palpate` as a user would, capturing its exit code, stdout
// and stderr (PALPATE_BINARY is the executable's path, set by CMake).

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace palpate::testing {

struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// `palpate ARGUMENTS` (quoted by the caller as a shell would need), with its
/// output captured in files of `scratch`; started by `launcher` (such as
/// `mpirun -np 2`) when one is given.
inline CliResult run_palpate(const std::string& arguments, const std::filesystem::path& scratch,
                             const std::string& launcher = "") {
  const std::filesystem::path out = scratch / "stdout", err = scratch / "stderr";
  const std::string command = launcher + (launcher.empty() ? "" : " ") + "\"" + PALPATE_BINARY + "\" " + arguments +
                              " > \"" + out.string() + "\" 2> \"" + err.string() + "\"";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(out), read_text(err)};
}

/// `path` in single quotes, for a command line.
inline std::string quoted(const std::filesystem::path& path) {
  // Built with append: GCC 12 warns (-Wrestrict, a false positive) on "'" + string.
  std::string text = "'";
  text.append(path.string()).append("'");
  return text;
}

/// The contract for bad input: exit code 2, one line on stderr that names
/// `culprit`, and no `output` written.
inline void expect_rejected(const CliResult& result, const std::string& culprit, const std::filesystem::path& output) {
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_NE(result.err.find(culprit), std::string::npos) << result.err;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  EXPECT_FALSE(std::filesystem::exists(output)) << output;
}

}  // namespace palpate::testing
