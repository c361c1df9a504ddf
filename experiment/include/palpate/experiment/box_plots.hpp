#pragma once
// The box plots of a set of runs (the thesis' Figure 4.14), drawn by gnuplot.

#include <filesystem>
#include <vector>

#include "palpate/experiment/experiment_table.hpp"

namespace palpate::experiment {

/// Makes DIR (and its parents) for the plots. Throws core::InputError naming
/// DIR when it cannot be made or a file is in its place.
void make_plots_directory(const std::filesystem::path& dir);

/// Writes DIR/box_plots.dat and DIR/box_plots.gp, then runs gnuplot on them
/// for DIR/contacts.svg and DIR/max_force.svg. Each file appears whole
/// (gnuplot draws to temporaries, renamed when it is done). Throws
/// std::runtime_error when gnuplot cannot be run or fails.
void write_box_plots(const std::vector<ReportedRun>& runs, const std::filesystem::path& dir);

}  // namespace palpate::experiment
