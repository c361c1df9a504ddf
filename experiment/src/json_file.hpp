#pragma once
// The JSON files of a run directory (run.json, metrics.json, bump.json), read
// with the one error line palpate gives for bad input.

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "palpate/core/input_error.hpp"

namespace palpate::experiment {

/// Throws core::InputError naming `file` when it cannot be opened or is not JSON.
inline nlohmann::json read_json_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw core::InputError(file, "cannot open the run's record (is this a run directory of palpate explore?)");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw core::InputError(file, std::string("malformed JSON: ") + e.what());
  }
}

}  // namespace palpate::experiment
