#pragma once
// The one error line for an input path that is not a readable file: missing,
// a directory, or something else (a device, a socket).

#include <filesystem>
#include <string>

namespace palpate::core {

/// Throws InputError naming `file`: "no such file", "is a directory, not a
/// KIND file" or "not a regular file". `kind` is what the file should hold
/// ("mesh", "cloud", "scene", ...).
void require_input_file(const std::filesystem::path& file, const std::string& kind);

}  // namespace palpate::core
