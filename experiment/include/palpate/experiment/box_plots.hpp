#pragma once
// The box plots of a set of runs (the thesis' Figure 4.14), drawn by gnuplot:
// one box per scene and controller (its seeds pooled), the controllers side by
// side in each scene's group in colours of their own, and, when there are
// several scenes, a group of every scene pooled per controller.

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "palpate/experiment/experiment_table.hpp"

namespace palpate::experiment {

/// One box of the plots: the steps with a contact of the runs of one scene
/// and controller pooled (scene "all scenes": of every scene). Quartiles and
/// median as box_summary's, whiskers at the 5th and 95th percentiles (Tukey's
/// collapse onto the box when most steps have one number of contacts).
struct PooledBox {
  std::string scene;
  std::string controller;
  int runs = 0;
  BoxSummary contacts;
  BoxSummary max_force_N;
  double contacts_mean = 0.0;
  double max_force_mean_N = 0.0;
};

/// The boxes in scene order, each scene's controllers in the order they first
/// appear in `runs`, then "all scenes" when there are several.
[[nodiscard]] std::vector<PooledBox> pooled_boxes(std::span<const ReportedRun> runs);

/// The colour of a controller in every plot (#rrggbb): active blue,
/// low-compliance orange, high-compliance green, others from a fixed list by
/// their order in `controllers`.
[[nodiscard]] std::string controller_colour(const std::string& controller, const std::vector<std::string>& controllers);

/// The data file (a line per box) and the gnuplot script that draws
/// `contacts.svg` and `max_force.svg` from it (each output set to NAME.suffix,
/// see run_gnuplot).
[[nodiscard]] std::string box_plot_data(std::span<const ReportedRun> runs);
[[nodiscard]] std::string box_plot_script(std::span<const ReportedRun> runs, const std::string& data_file);

/// Makes DIR (and its parents) for the plots. Throws core::InputError naming
/// DIR when it cannot be made or a file is in its place.
void make_plots_directory(const std::filesystem::path& dir);

/// Writes DIR/box_plots.dat and DIR/box_plots.gp, then runs gnuplot on them
/// for DIR/contacts.svg and DIR/max_force.svg. Each file appears whole
/// (gnuplot draws to temporaries, renamed when it is done). Throws
/// std::runtime_error when gnuplot cannot be run or fails.
void write_box_plots(const std::vector<ReportedRun>& runs, const std::filesystem::path& dir);

}  // namespace palpate::experiment
