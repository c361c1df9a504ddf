#pragma once
// A key given twice in one YAML mapping: yaml-cpp keeps both and a lookup
// finds the first, so the second would be silently ignored. Every YAML file
// palpate reads (objects, scenes, sweeps) is checked with this first.

#include <filesystem>
#include <string>

namespace palpate::core {

/// Throws InputError(file, line, "key 'K' is given twice (first on line L)")
/// for the first repeated key of any mapping in `text`. Text that is not
/// well-formed YAML passes: the file's own parser reports it.
void check_unique_yaml_keys(const std::string& text, const std::filesystem::path& file);

}  // namespace palpate::core
