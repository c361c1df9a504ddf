#include "palpate/experiment/box_plots.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "palpate/core/atomic_file.hpp"
#include "palpate/core/input_error.hpp"
#include "palpate/experiment/gnuplot.hpp"
#include "number_text.hpp"

namespace palpate::experiment {
namespace {

constexpr const char* kAllScenes = "all scenes";
/// Space above and below the whiskers, as a fraction of their span, so that no
/// box sits on the frame.
constexpr double kRangeMargin = 0.08;
/// The plots' whiskers, as quantiles.
constexpr double kWhiskerLow = 0.05;
constexpr double kWhiskerHigh = 0.95;

std::vector<std::string> controllers_of(std::span<const ReportedRun> runs) {
  std::vector<std::string> controllers;
  for (const ReportedRun& run : runs)
    if (std::find(controllers.begin(), controllers.end(), run.record.controller) == controllers.end())
      controllers.push_back(run.record.controller);
  return controllers;
}

std::vector<std::string> scenes_of(std::span<const ReportedRun> runs) {
  std::vector<std::string> scenes;
  for (const ReportedRun& run : runs)
    if (std::find(scenes.begin(), scenes.end(), run.scene) == scenes.end()) scenes.push_back(run.scene);
  return scenes;
}

/// The box's x in the plots: scene groups of one slot per controller and a gap.
struct Layout {
  std::vector<std::string> groups;  // scenes, then kAllScenes
  std::vector<std::string> controllers;
  [[nodiscard]] int x(const PooledBox& box) const {
    const auto g = std::find(groups.begin(), groups.end(), box.scene) - groups.begin();
    const auto c = std::find(controllers.begin(), controllers.end(), box.controller) - controllers.begin();
    return static_cast<int>(g) * (static_cast<int>(controllers.size()) + 1) + static_cast<int>(c) + 1;
  }
  [[nodiscard]] double center(std::size_t group) const {
    const double m = static_cast<double>(controllers.size());
    return static_cast<double>(group) * (m + 1.0) + (m + 1.0) / 2.0;
  }
  [[nodiscard]] int slots() const { return static_cast<int>(groups.size() * (controllers.size() + 1)) - 1; }
};

Layout layout_of(std::span<const ReportedRun> runs, const std::vector<PooledBox>& boxes) {
  Layout layout{scenes_of(runs), controllers_of(runs)};
  if (std::any_of(boxes.begin(), boxes.end(), [](const PooledBox& b) { return b.scene == kAllScenes; }))
    layout.groups.push_back(kAllScenes);
  return layout;
}

/// [low, high] of the whiskers with a margin, for one plot.
std::pair<double, double> y_range(const std::vector<PooledBox>& boxes, BoxSummary PooledBox::*member) {
  double low = 0.0, high = 0.0;
  bool first = true;
  for (const PooledBox& box : boxes) {
    const BoxSummary& s = box.*member;
    low = first ? s.whisker_low : std::min(low, s.whisker_low);
    high = first ? s.whisker_high : std::max(high, s.whisker_high);
    first = false;
  }
  const double span = high - low > 1e-12 ? high - low : std::max(std::abs(high), 1.0);
  return {low - kRangeMargin * span, high + kRangeMargin * span};
}

/// Quartiles and median as box_summary, whiskers at the 5th and 95th
/// percentiles: the number of contacts is mostly one whole number, so that
/// Tukey's whiskers (1.5 interquartile ranges) collapse onto a box of no height.
BoxSummary plotted_box(std::vector<double> values) {
  BoxSummary box = box_summary(values);
  if (values.empty()) return box;
  std::sort(values.begin(), values.end());
  box.whisker_low = quantile_of_sorted(values, kWhiskerLow);
  box.whisker_high = quantile_of_sorted(values, kWhiskerHigh);
  return box;
}

}  // namespace

std::vector<PooledBox> pooled_boxes(std::span<const ReportedRun> runs) {
  const std::vector<std::string> scenes = scenes_of(runs), controllers = controllers_of(runs);
  std::vector<PooledBox> boxes;
  const auto pool = [&](const std::string& scene, const std::string& controller, bool any_scene) {
    PooledBox box;
    box.scene = scene;
    box.controller = controller;
    std::vector<double> contacts, max_force;
    for (const ReportedRun& run : runs) {
      if (run.record.controller != controller || (!any_scene && run.scene != scene)) continue;
      ++box.runs;
      contacts.insert(contacts.end(), run.contacts_steps.begin(), run.contacts_steps.end());
      max_force.insert(max_force.end(), run.max_force_steps_N.begin(), run.max_force_steps_N.end());
    }
    if (box.runs == 0) return;
    box.contacts_mean = mean_std_of(contacts).mean;
    box.max_force_mean_N = mean_std_of(max_force).mean;
    box.contacts = plotted_box(std::move(contacts));
    box.max_force_N = plotted_box(std::move(max_force));
    boxes.push_back(box);
  };
  for (const std::string& scene : scenes)
    for (const std::string& controller : controllers) pool(scene, controller, false);
  if (scenes.size() > 1)
    for (const std::string& controller : controllers) pool(kAllScenes, controller, true);
  return boxes;
}

std::string controller_colour(const std::string& controller, const std::vector<std::string>& controllers) {
  if (controller == "active") return "#1f77b4";
  if (controller == "low-compliance") return "#ff7f0e";
  if (controller == "high-compliance") return "#2ca02c";
  static const char* const kOthers[] = {"#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#17becf", "#bcbd22"};
  const auto at = std::find(controllers.begin(), controllers.end(), controller) - controllers.begin();
  return kOthers[static_cast<std::size_t>(at) % std::size(kOthers)];
}

std::string box_plot_data(std::span<const ReportedRun> runs) {
  const std::vector<PooledBox> boxes = pooled_boxes(runs);
  const Layout layout = layout_of(runs, boxes);
  std::ostringstream out;
  out << "# x colour(0xRRGGBB) scene controller runs | contacts: whisker_low q1 median q3 whisker_high mean | max "
         "force (N): the same\n";
  for (const PooledBox& box : boxes) {
    const std::string colour = controller_colour(box.controller, layout.controllers);
    out << layout.x(box) << ' ' << std::stol(colour.substr(1), nullptr, 16) << ' ' << gnuplot_string(box.scene) << ' '
        << gnuplot_string(box.controller) << ' ' << box.runs;
    for (const auto& [s, m] : {std::pair{&box.contacts, box.contacts_mean}, std::pair{&box.max_force_N, box.max_force_mean_N}})
      out << ' ' << exact(s->whisker_low) << ' ' << exact(s->q1) << ' ' << exact(s->median) << ' ' << exact(s->q3) << ' '
          << exact(s->whisker_high) << ' ' << exact(m);
    out << '\n';
  }
  return out.str();
}

std::string box_plot_script(std::span<const ReportedRun> runs, const std::string& data_file) {
  const std::vector<PooledBox> boxes = pooled_boxes(runs);
  const Layout layout = layout_of(runs, boxes);
  std::ostringstream out;
  out << "# Written by palpate report; run: gnuplot box_plots.gp (in this folder)\n"
      << "if (!exists(\"suffix\")) suffix = ''\n"
      << "set terminal svg size " << std::max(560, 300 + 34 * layout.slots()) << ",460 dynamic font 'sans,12' "
      << "background '#ffffff'\n"
      // Box borders and whiskers in the controller's colour, so that a box of
      // no height (most steps with one number of contacts) still shows it.
      << "set style fill solid 0.45 border\nset boxwidth 0.75\nset grid ytics lc rgb '#dddddd'\n"
      << "set key outside right top vertical noenhanced\nset border 3\nset tics nomirror\nset bmargin 7\n"
      << "set xrange [0.2:" << layout.slots() + 0.8 << "]\nset xtics scale 0 noenhanced (";
  for (std::size_t g = 0; g < layout.groups.size(); ++g)
    out << (g ? ", " : "") << gnuplot_string(layout.groups[g]) << ' ' << exact(layout.center(g));
  out << ")\n";
  if (layout.groups.size() > 3) out << "set xtics rotate by -25\n";
  const auto plot = [&](const char* output, const char* title, const char* ylabel, BoxSummary PooledBox::*member,
                        int first) {
    const auto [low, high] = y_range(boxes, member);
    // candlesticks: x:box_min:whisker_min:whisker_max:box_max, then the colour.
    out << "set output '" << output << "'.suffix\nset title '" << title << "'\nset ylabel '" << ylabel << "'\n"
        << "set yrange [" << exact(low) << ':' << exact(high) << "]\n"
        << "plot " << gnuplot_string(data_file) << " using 1:" << first + 1 << ':' << first << ':' << first + 4 << ':'
        << first + 3 << ":2 with candlesticks lc rgb variable lw 1.5 notitle whiskerbars 0.5, \\\n"
        << "  '' using 1:" << first + 2 << ':' << first + 2 << ':' << first + 2 << ':' << first + 2
        << ":2 with candlesticks lc rgb variable lw 4 notitle, \\\n"
        << "  '' using 1:" << first + 5 << " with points pt 7 ps 0.6 lc rgb '#000000' title 'mean'";
    for (const std::string& controller : layout.controllers)
      out << ", \\\n  NaN with boxes lc rgb '" << controller_colour(controller, layout.controllers) << "' title "
          << gnuplot_string(controller);
    out << '\n';
  };
  out << "set label 1 'box: quartiles, median (thick); whiskers: 5th and 95th percentiles; dot: mean' at screen 0.01, "
         "screen 0.03 font ',10'\n";
  plot("contacts.svg", "Number of simultaneous contacts (steps with a contact)", "contacts", &PooledBox::contacts, 6);
  plot("max_force.svg", "Maximum contact force (steps with a contact)", "max force (N)", &PooledBox::max_force_N, 12);
  return out.str();
}

void make_plots_directory(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw core::InputError(dir, "cannot make the plots directory (" + ec.message() + ")");
  if (!std::filesystem::is_directory(dir, ec)) throw core::InputError(dir, "is a file, not a plots directory");
}

void write_box_plots(const std::vector<ReportedRun>& runs, const std::filesystem::path& dir) {
  make_plots_directory(dir);
  core::write_file_atomically(dir / "box_plots.dat", [&](std::ostream& out) { out << box_plot_data(runs); });
  core::write_file_atomically(dir / "box_plots.gp",
                              [&](std::ostream& out) { out << box_plot_script(runs, "box_plots.dat"); });
  run_gnuplot(dir, "box_plots.gp", {"contacts.svg", "max_force.svg"});
}

}  // namespace palpate::experiment
