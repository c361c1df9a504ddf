#pragma once
// Runs the built `palpate` as a user would, capturing its exit code, stdout
// and stderr (PALPATE_BINARY is the executable's path, set by CMake).

#include <sys/wait.h>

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
/// output captured in files of `scratch`.
inline CliResult run_palpate(const std::string& arguments, const std::filesystem::path& scratch) {
  const std::filesystem::path out = scratch / "stdout", err = scratch / "stderr";
  const std::string command = std::string("\"") + PALPATE_BINARY + "\" " + arguments + " > \"" + out.string() +
                              "\" 2> \"" + err.string() + "\"";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(out), read_text(err)};
}

}  // namespace palpate::testing
