#pragma once
// The whole text of an input file (scenes, sweeps, URDFs), with the one error
// line palpate gives when it cannot be opened.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "palpate/core/input_error.hpp"

namespace palpate::core {

/// Throws core::InputError(file, cannot_open) when it cannot be opened.
inline std::string read_text_file(const std::filesystem::path& file, const std::string& cannot_open) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw core::InputError(file, cannot_open);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace palpate::core
