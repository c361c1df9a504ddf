#pragma once
// Running gnuplot on a script of palpate's (the box plots, the report's
// figures): its notices kept off the terminal, its outputs appearing whole.

#include <filesystem>
#include <string>
#include <vector>

namespace palpate::experiment {

/// Gnuplot's double-quoted string of `text` (a backslash or quote escaped).
[[nodiscard]] std::string gnuplot_string(const std::string& text);

/// Runs `gnuplot -e "suffix='.tmp'" SCRIPT` in `dir`, where SCRIPT (a file of
/// `dir`) sets each output to NAME.suffix, then renames each of `outputs`
/// (files of `dir`) from NAME.tmp to NAME. Throws std::runtime_error, with
/// gnuplot's last line, when it cannot be run or fails.
void run_gnuplot(const std::filesystem::path& dir, const std::string& script, const std::vector<std::string>& outputs);

}  // namespace palpate::experiment
