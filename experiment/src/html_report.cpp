#include "palpate/experiment/html_report.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <vector>

#include "palpate/core/atomic_file.hpp"
#include "palpate/core/temporary_paths.hpp"
#include "palpate/experiment/box_plots.hpp"
#include "palpate/experiment/coverage_comparison.hpp"
#include "palpate/experiment/gnuplot.hpp"
#include "palpate/experiment/run_view.hpp"
#include "html_text.hpp"
#include "number_text.hpp"

namespace palpate::experiment {
namespace {

constexpr int kSeriesWidth_px = 560;
constexpr int kSeriesHeight_px = 250;

constexpr const char* kStyle = R"(body { font: 14px/1.45 sans-serif; color: #222; margin: 1.5em auto; max-width: 1200px; padding: 0 1em; }
h1 { font-size: 1.5em; } h2 { font-size: 1.2em; margin-top: 1.6em; border-bottom: 1px solid #ccc; }
table { border-collapse: collapse; margin: 0.6em 0; font-size: 13px; }
th, td { border: 1px solid #ccc; padding: 3px 7px; text-align: left; } th { background: #f0f0f0; }
.figures { display: flex; flex-wrap: wrap; gap: 12px; }
.figure { flex: 0 1 auto; } .figure svg { width: 100%; height: auto; display: block; }
.caption { font-size: 12px; color: #444; }
)";

/// A relative URL of `path`: its bytes outside the unreserved ones %-escaped.
std::string url_of(const std::filesystem::path& path) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string url;
  for (const unsigned char c : path.generic_string()) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      url += static_cast<char>(c);
    } else {
      url += '%';
      url += kHex[c >> 4];
      url += kHex[c & 15];
    }
  }
  return url;
}

/// report_markdown's text as HTML: its pipe tables as tables (the first row
/// the header, the separator row dropped), its other lines as headings.
std::string markdown_html(const std::string& markdown) {
  std::istringstream lines(markdown);
  std::ostringstream out;
  bool in_table = false;
  int row = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("|", 0) != 0) {
      if (in_table) out << "</table>\n";
      in_table = false;
      if (!line.empty()) out << "<h2>" << html_text(line.back() == ':' ? line.substr(0, line.size() - 1) : line) << "</h2>\n";
      continue;
    }
    if (!in_table) out << "<table>\n";
    if (!in_table) row = 0;
    in_table = true;
    if (row++ == 1) continue;  // |---|---|
    const char* cell = row == 1 ? "th" : "td";
    out << "<tr>";
    std::size_t at = 1;
    for (std::size_t bar = line.find('|', at); bar != std::string::npos; bar = line.find('|', at)) {
      std::string text = line.substr(at, bar - at);
      const std::size_t first = text.find_first_not_of(' '), last = text.find_last_not_of(' ');
      text = first == std::string::npos ? "" : text.substr(first, last - first + 1);
      out << '<' << cell << '>' << html_text(text) << "</" << cell << '>';
      at = bar + 1;
    }
    out << "</tr>\n";
  }
  if (in_table) out << "</table>\n";
  return out.str();
}

/// An SVG file of gnuplot's without its XML prologue, for inlining.
std::string inline_svg(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  const std::string svg = text.str();
  const std::size_t start = svg.find("<svg");
  return start == std::string::npos ? std::string() : svg.substr(start);
}

std::string run_title(const ReportedRun& run) {
  const std::string strategy = run.record.strategy == "fixed" ? std::string() : ", " + run.record.strategy;
  return run.scene + ", " + run.record.controller + strategy + ", seed " + std::to_string(run.record.seed);
}

/// The data files and the script of the figures over time: a figure per run
/// (contacts, max and mean force) on common axes, and the coverage of the
/// scored runs. Returns the script; the outputs are series-<i>.svg and, when
/// some run is scored, coverage.svg.
std::string write_series_figures(std::span<const ReportedRun> runs, const std::filesystem::path& dir) {
  double most_contacts = 1.0, highest_force_N = 0.1, longest_s = 0.0;
  for (const ReportedRun& run : runs) {
    for (const SeriesBin& bin : run.series) {
      most_contacts = std::max(most_contacts, bin.contacts);
      highest_force_N = std::max(highest_force_N, bin.max_force_N);
    }
    longest_s = std::max(longest_s, run.series.empty() ? 0.0 : run.series.back().t_s + kSeriesBin_s);
  }
  std::ostringstream script;
  script << "if (!exists(\"suffix\")) suffix = ''\n"
         << "set terminal svg size " << kSeriesWidth_px << ',' << kSeriesHeight_px
         << " dynamic font 'sans,10' background '#ffffff'\n"
         << "set xlabel 't (s)'\nset ylabel 'contacts'\nset y2label 'force (N)'\nset ytics nomirror\nset y2tics\n"
         << "set border 11\nset grid ytics lc rgb '#e4e4e4'\nset key top left horizontal font ',9' noenhanced\n"
         << "set xrange [0:" << exact(std::max(longest_s, 0.1)) << "]\nset yrange [0:" << exact(most_contacts * 1.35 + 0.5)
         << "]\nset y2range [0:" << exact(highest_force_N * 1.1) << "]\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string data = "series-" + std::to_string(i) + ".dat";
    core::write_file_atomically(dir / data, [&](std::ostream& out) {
      out << "# t_s contacts(mean over the bin) max_force_N(max) mean_force_N(mean over steps in contact)\n";
      for (const SeriesBin& bin : runs[i].series)
        out << exact(bin.t_s) << ' ' << exact(bin.contacts) << ' ' << exact(bin.max_force_N) << ' '
            << exact(bin.mean_force_N) << '\n';
    });
    script << "set output 'series-" << i << ".svg'.suffix\nset title " << gnuplot_string(run_title(runs[i]))
           << " noenhanced\nplot '" << data
           << "' using 1:2 with steps lw 1.5 lc rgb '#1f77b4' title 'contacts (mean per 0.1 s)', '' using 1:3 axes x1y2 "
              "with lines lw 1 lc rgb '#d62728' title 'max force', '' using 1:4 axes x1y2 with lines lw 1 lc rgb "
              "'#ff7f0e' title 'mean force'\n";
  }
  std::vector<std::size_t> scored;
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (!runs[i].coverage_over_time.empty()) scored.push_back(i);
  if (!scored.empty()) {
    std::vector<std::string> controllers;
    for (const ReportedRun& run : runs)
      if (std::find(controllers.begin(), controllers.end(), run.record.controller) == controllers.end())
        controllers.push_back(run.record.controller);
    script << "set output 'coverage.svg'.suffix\nset terminal svg size 760,420 dynamic font 'sans,10' background "
              "'#ffffff'\nset title 'Coverage of the scored region over time'\nset ylabel 'coverage (%)'\n"
              "unset y2label\nunset y2tics\nset border 3\nset autoscale y\nset yrange [0:*]\nset key outside right "
              "vertical\nplot ";
    // Dash types tell the scenes of one controller apart.
    std::vector<std::string> scenes;
    for (std::size_t k = 0; k < scored.size(); ++k) {
      const ReportedRun& run = runs[scored[k]];
      if (std::find(scenes.begin(), scenes.end(), run.scene) == scenes.end()) scenes.push_back(run.scene);
      const auto dash = std::find(scenes.begin(), scenes.end(), run.scene) - scenes.begin();
      const std::string data = "coverage-" + std::to_string(scored[k]) + ".dat";
      core::write_file_atomically(dir / data, [&](std::ostream& out) {
        for (const auto& [t_s, coverage] : run.coverage_over_time) out << exact(t_s) << ' ' << exact(coverage) << '\n';
      });
      script << (k ? ", \\\n  " : "") << '\'' << data << "' using 1:($2*100) with lines lw 1.5 dt " << dash % 5 + 1
             << " lc rgb '" << controller_colour(run.record.controller, controllers) << "' title "
             << gnuplot_string(run_title(run));
    }
    script << '\n';
  }
  return script.str();
}

std::string strategy_colour(const std::string& strategy, std::size_t index) {
  if (strategy == "fixed") return "#1f77b4";
  if (strategy == "random") return "#ff7f0e";
  if (strategy == "next-best-touch") return "#2ca02c";
  static const char* const kOthers[] = {"#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};
  return kOthers[index % std::size(kOthers)];
}

std::string object_title(const ObjectCoverage& object) {
  return (object.object.empty() ? std::string("(no object)") : object.object) + " (" + object.region + ")";
}

/// The data files and the script of the coverage plots per object: one
/// curve per strategy (the mean over its runs, the band between their lowest
/// and highest), and a dashed line where the object's fixed runs end.
/// Outputs coverage-object-<i>.svg.
std::string write_object_coverage_figures(std::span<const ObjectCoverage> objects, const std::filesystem::path& dir) {
  std::ostringstream script;
  script << "if (!exists(\"suffix\")) suffix = ''\n"
         << "set terminal svg size " << kSeriesWidth_px << ",320 dynamic font 'sans,10' background '#ffffff'\n"
         << "set xlabel 't (s)'\nset ylabel 'coverage (%)'\nset border 3\nset xtics nomirror\nset ytics nomirror\n"
         << "set grid ytics lc rgb '#e4e4e4'\nset xrange [0:*]\nset yrange [0:*]\nset key top left font ',9' noenhanced\n";
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const ObjectCoverage& object = objects[i];
    script << "set output 'coverage-object-" << i << ".svg'.suffix\nset title "
           << gnuplot_string(object_title(object) + ", coverage at " + exact(1e3 * object.delta_m) + " mm") << " noenhanced\n";
    if (object.fixed_end_s)
      script << "set arrow 1 from " << exact(*object.fixed_end_s) << ", graph 0 to " << exact(*object.fixed_end_s)
             << ", graph 1 nohead dt 2 lc rgb '#888888'\n";
    script << "plot ";
    for (std::size_t k = 0; k < object.strategies.size(); ++k) {
      const StrategyCoverage& group = object.strategies[k];
      const std::string data = "coverage-object-" + std::to_string(i) + "-" + std::to_string(k) + ".dat";
      core::write_file_atomically(dir / data, [&](std::ostream& out) {
        out << "# t_s mean low high (coverage fractions over the runs)\n";
        for (std::size_t j = 0; j < group.t_s.size(); ++j)
          out << exact(group.t_s[j]) << ' ' << exact(group.mean[j]) << ' ' << exact(group.low[j]) << ' '
              << exact(group.high[j]) << '\n';
      });
      const std::string colour = strategy_colour(group.strategy, k);
      const std::string title =
          group.strategy + " (" + std::to_string(group.runs.size()) + " run" + (group.runs.size() == 1 ? "" : "s") + ")";
      script << (k ? ", \\\n  " : "") << '\'' << data << "' using 1:($3*100):($4*100) with filledcurves fc rgb '"
             << colour << "' fs transparent solid 0.18 noborder notitle, '' using 1:($2*100) with lines lw 2 lc rgb '"
             << colour << "' title " << gnuplot_string(title);
    }
    script << "\nunset arrow 1\n";
  }
  return script.str();
}

}  // namespace

std::string html_report_page(std::span<const ReportedRun> runs, const std::filesystem::path& views_dir,
                             const std::string& contacts_svg, const std::string& max_force_svg,
                             std::span<const std::string> series_svgs, const std::string& coverage_svg,
                             std::span<const ObjectCoverage> objects,
                             std::span<const std::string> object_coverage_svgs) {
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      << "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'; img-src "
         "data:\">\n"
      << "<title>palpate report: " << runs.size() << " runs</title>\n<style>\n" << kStyle << "</style>\n</head>\n<body>\n"
      << "<h1>palpate report: " << runs.size() << " run" << (runs.size() == 1 ? "" : "s") << "</h1>\n"
      << "<p>Statistics over the time steps with a contact (mean ± std), pooled over each controller's runs as the "
         "thesis' Table 4.3 pools its cups.</p>\n"
      << markdown_html(report_markdown(runs));
  out << "<h2>Box plots per scene and controller</h2>\n<p class=\"caption\">Each box pools the steps with a contact of "
         "the runs of one scene and controller (its seeds); box: quartiles and median (thick line); whiskers: 5th and 95th "
         "percentiles; dot: mean. The last group pools every scene.</p>\n<div class=\"figures\">\n"
      << "<div class=\"figure\" style=\"flex:1 1 560px\">" << contacts_svg
      << "</div>\n<div class=\"figure\" style=\"flex:1 1 560px\">" << max_force_svg
      << "</div>\n</div>\n";
  out << "<h2>Contacts and forces over time</h2>\n<p class=\"caption\">Per run, in 0.1 s bins: the mean number of "
         "contacts, the highest max force and the mean force (of the steps with a contact); common axes.</p>\n"
      << "<div class=\"figures\">\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::filesystem::path view =
        std::filesystem::absolute(runs[i].dir / "view.html").lexically_normal().lexically_relative(views_dir);
    out << "<div class=\"figure\" style=\"width:" << kSeriesWidth_px << "px\">"
        << (i < series_svgs.size() ? series_svgs[i] : std::string()) << "<div class=\"caption\">"
        << html_text(runs[i].dir.string()) << ": <a href=\"" << html_text(url_of(view)) << "\">view the run</a>"
        << (std::filesystem::exists(runs[i].dir / "view.html") ? "" : " (make it: palpate view RUN --out RUN/view.html)")
        << "</div></div>\n";
  }
  out << "</div>\n";
  if (!coverage_svg.empty()) {
    const auto scored = std::find_if(runs.begin(), runs.end(), [](const ReportedRun& r) { return r.coverage_over_time_delta_m > 0; });
    out << "<h2>Coverage over time</h2>\n<p class=\"caption\">The fraction of each scored run's region within "
        << (scored != runs.end() ? exact(1e3 * scored->coverage_over_time_delta_m) + " mm" : std::string("δ"))
        << " of a tactile sample sensed up to t (palpate evaluate's coverage_over_time).</p>\n<div class=\"figure\" "
           "style=\"max-width:760px\">"
        << coverage_svg << "</div>\n";
  }
  if (!objects.empty() && !object_coverage_svgs.empty()) {
    out << "<h2>Coverage over time per object and strategy</h2>\n<p class=\"caption\">Per object, one curve per "
           "strategy: the mean over its runs (seeds) of the coverage at each whole second, and the band between the "
           "lowest and the highest; the dashed line marks when the object's fixed-strategy runs end. The table "
           "\"Coverage per object and strategy\" above gives the values there and at the runs' end.</p>\n"
           "<div class=\"figures\">\n";
    for (std::size_t i = 0; i < objects.size() && i < object_coverage_svgs.size(); ++i)
      out << "<div class=\"figure\" style=\"width:" << kSeriesWidth_px << "px\">" << object_coverage_svgs[i]
          << "<div class=\"caption\">" << html_text(object_title(objects[i])) << "</div></div>\n";
    out << "</div>\n";
  }
  out << "</body>\n</html>\n";
  return out.str();
}

void write_html_report(std::span<const ReportedRun> runs, const std::filesystem::path& out,
                       const HtmlReportOptions& options) {
  core::check_output_file(out);
  // Every view is made before anything is written, so bad input writes nothing.
  std::vector<std::string> views;
  if (options.write_views)
    for (const ReportedRun& run : runs) views.push_back(run_view_html(run.dir, ViewOptions{}));

  const core::TemporaryDirectory scratch_directory(out);
  const std::filesystem::path& scratch = scratch_directory.path();
  const std::vector<ReportedRun> list(runs.begin(), runs.end());
  write_box_plots(list, scratch);
  const std::string series_script = write_series_figures(runs, scratch);
  core::write_file_atomically(scratch / "series.gp", [&](std::ostream& stream) { stream << series_script; });
  std::vector<std::string> outputs;
  for (std::size_t i = 0; i < runs.size(); ++i) outputs.push_back("series-" + std::to_string(i) + ".svg");
  const bool coverage = series_script.find("coverage.svg") != std::string::npos;
  if (coverage) outputs.push_back("coverage.svg");
  run_gnuplot(scratch, "series.gp", outputs);

  const std::vector<ObjectCoverage> objects = coverage_by_object_and_strategy(runs);
  std::vector<std::string> object_outputs;
  if (!objects.empty()) {
    const std::string coverage_script = write_object_coverage_figures(objects, scratch);
    core::write_file_atomically(scratch / "coverage.gp", [&](std::ostream& stream) { stream << coverage_script; });
    for (std::size_t i = 0; i < objects.size(); ++i) object_outputs.push_back("coverage-object-" + std::to_string(i) + ".svg");
    run_gnuplot(scratch, "coverage.gp", object_outputs);
  }

  std::vector<std::string> series, object_coverage;
  for (std::size_t i = 0; i < runs.size(); ++i) series.push_back(inline_svg(scratch / outputs[i]));
  for (const std::string& output : object_outputs) object_coverage.push_back(inline_svg(scratch / output));
  for (std::size_t i = 0; i < views.size(); ++i)
    core::write_file_atomically(runs[i].dir / "view.html", [&](std::ostream& stream) { stream << views[i]; });
  const std::string page =
      html_report_page(runs, std::filesystem::absolute(out).lexically_normal().parent_path(),
                       inline_svg(scratch / "contacts.svg"), inline_svg(scratch / "max_force.svg"), series,
                       coverage ? inline_svg(scratch / "coverage.svg") : std::string(), objects,
                       object_coverage);
  core::write_file_atomically(out, [&](std::ostream& stream) { stream << page; });
}

}  // namespace palpate::experiment
