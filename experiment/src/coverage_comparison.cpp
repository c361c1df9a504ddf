#include "palpate/experiment/coverage_comparison.hpp"

#include <algorithm>
#include <iterator>
#include <sstream>

#include "palpate/experiment/touch_strategy.hpp"
#include "number_text.hpp"

namespace palpate::experiment {
namespace {

/// Half a step of the episode's 1 ms would do; a whole one costs nothing.
constexpr double kEndTolerance_s = 1e-3;

/// The position of `strategy` in touch_strategy_names(), the others after.
std::size_t strategy_rank(const std::string& strategy) {
  const std::vector<std::string>& names = touch_strategy_names();
  return static_cast<std::size_t>(std::find(names.begin(), names.end(), strategy) - names.begin());
}

/// The group's curves and its coverage at the run's end; `members` not empty.
StrategyCoverage summarize(const std::string& strategy, const std::vector<const ReportedRun*>& members,
                           const std::optional<double>& fixed_end_s) {
  StrategyCoverage group;
  group.strategy = strategy;
  double last_second = 0.0, total_end_s = 0.0;
  std::vector<double> at_end, at_fixed_end;
  for (const ReportedRun* run : members) {
    group.runs.push_back(run->dir);
    last_second = std::max(last_second, run->coverage_over_time.back().first);
    total_end_s += run->record.sim_s;
    at_end.push_back(coverage_at(*run, run->record.sim_s));
    if (fixed_end_s) at_fixed_end.push_back(coverage_at(*run, *fixed_end_s));
  }
  for (double second = 0.0; second <= last_second; second += 1.0) {
    std::vector<double> values;
    for (const ReportedRun* run : members) values.push_back(coverage_at(*run, second));
    group.t_s.push_back(second);
    group.mean.push_back(mean_std_of(values).mean);
    group.low.push_back(*std::min_element(values.begin(), values.end()));
    group.high.push_back(*std::max_element(values.begin(), values.end()));
  }
  group.at_end = mean_std_of(at_end);
  if (fixed_end_s) group.at_fixed_end = mean_std_of(at_fixed_end);
  group.end_s = total_end_s / static_cast<double>(members.size());
  return group;
}

}  // namespace

double coverage_at(const ReportedRun& run, double t_s) {
  const std::vector<std::pair<double, double>>& curve = run.coverage_over_time;
  // The curve's seconds ascend: the last point at or before t_s.
  const auto after = std::upper_bound(curve.begin(), curve.end(), t_s + kEndTolerance_s,
                                      [](double t, const std::pair<double, double>& point) { return t < point.first; });
  return after == curve.begin() ? 0.0 : std::prev(after)->second;
}

std::vector<ObjectCoverage> coverage_by_object_and_strategy(std::span<const ReportedRun> runs) {
  struct Members {
    std::string object, region;
    double delta_m = 0.0;
    std::vector<const ReportedRun*> runs;
  };
  std::vector<Members> groups;
  for (const ReportedRun& run : runs) {
    if (run.coverage_over_time.empty()) continue;
    auto group = std::find_if(groups.begin(), groups.end(), [&](const Members& g) {
      return g.object == run.object && g.region == run.coverage_region;
    });
    if (group == groups.end()) {
      groups.push_back({run.object, run.coverage_region, run.coverage_over_time_delta_m, {}});
      group = groups.end() - 1;
    }
    group->runs.push_back(&run);
  }

  std::vector<ObjectCoverage> objects;
  for (const Members& group : groups) {
    ObjectCoverage object;
    object.object = group.object;
    object.region = group.region;
    object.delta_m = group.delta_m;
    std::vector<std::string> strategies;
    for (const ReportedRun* run : group.runs) {
      const std::string& strategy = run->record.strategy;
      if (std::find(strategies.begin(), strategies.end(), strategy) == strategies.end()) strategies.push_back(strategy);
      if (strategy == "fixed") object.fixed_end_s = std::max(object.fixed_end_s.value_or(0.0), run->record.sim_s);
    }
    std::stable_sort(strategies.begin(), strategies.end(),
                     [](const std::string& a, const std::string& b) { return strategy_rank(a) < strategy_rank(b); });
    for (const std::string& strategy : strategies) {
      std::vector<const ReportedRun*> members;
      for (const ReportedRun* run : group.runs)
        if (run->record.strategy == strategy) members.push_back(run);
      object.strategies.push_back(summarize(strategy, members, object.fixed_end_s));
    }
    objects.push_back(std::move(object));
  }
  return objects;
}

std::string coverage_markdown(std::span<const ObjectCoverage> objects) {
  if (objects.empty()) return "";
  std::ostringstream delta;
  delta << 1e3 * objects.front().delta_m;
  const std::string coverage = "coverage@" + delta.str() + "mm";
  std::ostringstream out;
  out << "| object | region | strategy | runs | fixed runs' end (s) | " << coverage << " then (%) | end (s) | "
      << coverage << " at the end (%) |\n|---|---|---|---|---|---|---|---|\n";
  for (const ObjectCoverage& object : objects) {
    for (const StrategyCoverage& group : object.strategies) {
      out << "| " << (object.object.empty() ? "(no object)" : object.object) << " | " << object.region << " | "
          << group.strategy << " | " << group.runs.size() << " | "
          << (object.fixed_end_s ? fixed(*object.fixed_end_s, 1) : "") << " | "
          << (group.at_fixed_end ? percent(*group.at_fixed_end) : "") << " | " << fixed(group.end_s, 1) << " | "
          << percent(group.at_end) << " |\n";
    }
  }
  return out.str();
}

}  // namespace palpate::experiment
