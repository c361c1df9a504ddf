#pragma once
// The whole text of an input file (scenes, sweeps, URDFs, object metadata),
// with the one error line palpate gives when it is not a file or cannot be read.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "palpate/core/input_error.hpp"
#include "palpate/core/input_file.hpp"

namespace palpate::core {

/// Throws core::InputError naming `file` when it is missing, a directory
/// (`kind` says what it should be: "scene", "URDF", ...) or cannot be opened.
inline std::string read_text_file(const std::filesystem::path& file, const std::string& kind) {
  require_input_file(file, kind);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw core::InputError(file, "cannot open the " + kind + " file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace palpate::core
