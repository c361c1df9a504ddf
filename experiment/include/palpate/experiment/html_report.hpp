#pragma once
// palpate report --html: one self-contained HTML page of a set of runs (a
// sweep), nothing fetched: the tables of report_markdown (the thesis' Table
// 4.3 block, per scene and controller with coverage and the bump's error, per
// run), the box plots pooled per scene and controller (box_plots.hpp), each
// run's contacts and forces over time, the coverage over time of the scored
// runs, a plot per object of its coverage over time with a curve per
// strategy (coverage_comparison.hpp), and a link to each run's view (palpate
// view). Figures are drawn by gnuplot as SVG and inlined.

#include <filesystem>
#include <span>
#include <string>

#include "palpate/experiment/coverage_comparison.hpp"
#include "palpate/experiment/experiment_table.hpp"

namespace palpate::experiment {

struct HtmlReportOptions {
  /// Also write each run's view page, RUN/view.html (run_view.hpp), which the
  /// report links to; otherwise the links name the pages palpate view would
  /// write there.
  bool write_views = false;
};

/// Checks `out` (core::check_output_file) and, with write_views, makes every
/// view page in memory before anything is written; then draws the figures in a
/// temporary directory beside `out` (removed after) and writes the page
/// atomically. Throws core::InputError for bad input (a run's view), and
/// std::runtime_error when gnuplot fails.
void write_html_report(std::span<const ReportedRun> runs, const std::filesystem::path& out,
                       const HtmlReportOptions& options = {});

/// The page's HTML for `runs` with the given inline SVG figures (box plots,
/// one per run over time, coverage, one per object of `objects` in its
/// order): what write_html_report writes, apart from drawing. `objects` is
/// coverage_by_object_and_strategy(runs), which the caller has for drawing
/// those figures; `views_dir` is the directory the view links are relative to.
[[nodiscard]] std::string html_report_page(std::span<const ReportedRun> runs, const std::filesystem::path& views_dir,
                                           const std::string& contacts_svg, const std::string& max_force_svg,
                                           std::span<const std::string> series_svgs, const std::string& coverage_svg,
                                           std::span<const ObjectCoverage> objects,
                                           std::span<const std::string> object_coverage_svgs);

}  // namespace palpate::experiment
