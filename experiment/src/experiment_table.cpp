#include "palpate/experiment/experiment_table.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "json_file.hpp"
#include "number_text.hpp"
#include "palpate/experiment/coverage_comparison.hpp"
#include "palpate/core/input_error.hpp"

namespace palpate::experiment {
namespace {

/// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}


/// metrics.json's coverage at 5 mm and bump.json's comparison, when the run has them.
void read_scores(const std::filesystem::path& dir, ReportedRun& record) {
  const std::filesystem::path metrics_file = dir / "metrics.json";
  if (std::filesystem::exists(metrics_file)) {
    const nlohmann::json metrics = read_json_file(metrics_file);
    const auto coverage = metrics.find("coverage");
    if (coverage == metrics.end() || !coverage->is_object() || !coverage->contains("0.005") ||
        !(*coverage)["0.005"].is_number())
      throw core::InputError(metrics_file, "no number at coverage.0.005 (is it palpate evaluate's metrics.json?)");
    record.coverage_5mm = (*coverage)["0.005"].get<double>();
    const auto over_time = metrics.find("coverage_over_time");
    const auto delta = metrics.find("coverage_over_time_delta");
    if (over_time != metrics.end() && over_time->is_array()) {
      for (const nlohmann::json& point : *over_time) {
        if (!point.is_object() || !point.contains("t") || !point["t"].is_number() || !point.contains("coverage") ||
            !point["coverage"].is_number())
          throw core::InputError(metrics_file, "coverage_over_time: expected {t, coverage} numbers");
        record.coverage_over_time.emplace_back(point["t"].get<double>(), point["coverage"].get<double>());
      }
      if (delta != metrics.end() && delta->is_number()) record.coverage_over_time_delta_m = delta->get<double>();
    }
    const auto region = metrics.find("region");
    if (region != metrics.end() && region->is_object() && region->contains("name") && (*region)["name"].is_string())
      record.coverage_region = (*region)["name"].get<std::string>();
  }
  const std::filesystem::path bump_file = dir / "bump.json";
  if (std::filesystem::exists(bump_file)) {
    const nlohmann::json bump = read_json_file(bump_file);
    const auto hit = bump.find("hit");
    if (hit != bump.end()) {
      if (!hit->is_boolean()) throw core::InputError(bump_file, "key 'hit' has the wrong type");
      record.bump_hit = hit->get<bool>();
      const auto error = bump.find("center_error");
      if (error != bump.end() && error->is_number()) record.bump_center_error_m = error->get<double>();
    }
  }
}

/// The rows in bins of kSeriesBin_s from t = 0.
std::vector<SeriesBin> series_bins(const std::vector<core::TimeSeriesRow>& rows) {
  std::vector<SeriesBin> bins;
  long long steps = 0, in_contact = 0;
  long long current = -1;
  const auto close = [&] {
    if (steps == 0) return;
    bins.back().contacts /= static_cast<double>(steps);
    if (in_contact > 0) bins.back().mean_force_N /= static_cast<double>(in_contact);
  };
  for (const core::TimeSeriesRow& row : rows) {
    const long long bin = static_cast<long long>(std::floor(row.t_s / kSeriesBin_s + 1e-9));
    if (bin != current) {
      close();
      bins.push_back({static_cast<double>(bin) * kSeriesBin_s, 0.0, 0.0, 0.0});
      current = bin;
      steps = in_contact = 0;
    }
    SeriesBin& b = bins.back();
    ++steps;
    b.contacts += row.n_contacts;
    b.max_force_N = std::max(b.max_force_N, row.max_force_N);
    if (row.n_contacts > 0) {
      ++in_contact;
      b.mean_force_N += row.mean_force_N;
    }
  }
  close();
  return bins;
}

}  // namespace

double quantile_of_sorted(const std::vector<double>& sorted, double p) {
  const double position = p * static_cast<double>(sorted.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  return sorted[below] + (position - static_cast<double>(below)) * (sorted[above] - sorted[below]);
}

BoxSummary box_summary(std::vector<double> values) {
  if (values.empty()) return {};
  std::sort(values.begin(), values.end());
  BoxSummary box{0.0, quantile_of_sorted(values, 0.25), quantile_of_sorted(values, 0.5), quantile_of_sorted(values, 0.75), 0.0};
  const double reach = 1.5 * (box.q3 - box.q1);
  box.whisker_low = *std::lower_bound(values.begin(), values.end(), box.q1 - reach);
  box.whisker_high = *(std::upper_bound(values.begin(), values.end(), box.q3 + reach) - 1);
  return box;
}

ReportedRun read_reported_run(const std::filesystem::path& dir) {
  ReportedRun record;
  record.dir = dir;
  record.record = read_run_record(dir / "run.json");
  record.scene = std::filesystem::path(record.record.scene).stem().string();
  record.object = std::filesystem::path(record.record.object_mesh).stem().string();
  const std::vector<core::TimeSeriesRow> rows = core::read_time_series_csv(dir / "timeseries.csv");
  record.statistics = core::contact_statistics(rows);
  std::vector<double> contacts, max_force;
  for (const core::TimeSeriesRow& row : rows) {
    if (row.n_contacts < 1) continue;
    contacts.push_back(row.n_contacts);
    max_force.push_back(row.max_force_N);
  }
  record.contacts_steps.assign(contacts.begin(), contacts.end());
  record.max_force_steps_N.assign(max_force.begin(), max_force.end());
  record.series = series_bins(rows);
  if (!max_force.empty()) record.peak_force_N = *std::max_element(max_force.begin(), max_force.end());
  read_scores(dir, record);
  record.contacts_box = box_summary(std::move(contacts));
  record.max_force_box = box_summary(std::move(max_force));
  return record;
}

core::MeanStd mean_std_of(const std::vector<double>& values) {
  if (values.empty()) return {};
  double sum = 0.0;
  for (const double v : values) sum += v;
  const double mean = sum / static_cast<double>(values.size());
  double squares = 0.0;
  for (const double v : values) squares += (v - mean) * (v - mean);
  return {mean, std::sqrt(squares / static_cast<double>(values.size()))};
}

core::MeanStd pooled(const core::MeanStd& a, long long n_a, const core::MeanStd& b, long long n_b) {
  const long long n = n_a + n_b;
  if (n == 0) return {};
  const double wa = static_cast<double>(n_a) / static_cast<double>(n), wb = 1.0 - wa;
  const double mean = wa * a.mean + wb * b.mean;
  const double variance = wa * (a.std * a.std + (a.mean - mean) * (a.mean - mean)) +
                          wb * (b.std * b.std + (b.mean - mean) * (b.mean - mean));
  return {mean, std::sqrt(std::max(0.0, variance))};
}

namespace {

/// Pools `runs` by (scene, controller, strategy of the pool); with
/// `per_scene` false every scene and strategy is pooled (the pools' scene and
/// strategy empty).
std::vector<ControllerPool> pool_runs(std::span<const ReportedRun> runs, bool per_scene) {
  std::vector<ControllerPool> pools;
  for (const ReportedRun& run : runs) {
    const std::string scene = per_scene ? run.scene : std::string();
    const std::string strategy = per_scene ? run.record.strategy : std::string();
    auto pool = std::find_if(pools.begin(), pools.end(), [&](const ControllerPool& p) {
      return p.scene == scene && p.controller == run.record.controller && p.strategy == strategy;
    });
    if (pool == pools.end()) {
      ControllerPool fresh;
      fresh.scene = scene;
      fresh.controller = run.record.controller;
      fresh.strategy = strategy;
      pools.push_back(fresh);
      pool = pools.end() - 1;
    }
    core::ContactStatistics& total = pool->statistics;
    const core::ContactStatistics& add = run.statistics;
    total.contacts = pooled(total.contacts, total.steps_in_contact, add.contacts, add.steps_in_contact);
    total.max_force_N = pooled(total.max_force_N, total.steps_in_contact, add.max_force_N, add.steps_in_contact);
    total.mean_force_N = pooled(total.mean_force_N, total.steps_in_contact, add.mean_force_N, add.steps_in_contact);
    total.steps_in_contact += add.steps_in_contact;
    pool->peak_force_N = std::max(pool->peak_force_N, run.peak_force_N);
    pool->yields += count_events(run.record, "yield");
    pool->retreats += count_events(run.record, "retreat");
    if (run.coverage_5mm) {
      pool->coverage_5mm = pooled(pool->coverage_5mm, pool->scored, {*run.coverage_5mm, 0.0}, 1);
      ++pool->scored;
    }
    if (run.bump_hit) {
      ++pool->bumps;
      pool->bump_hits += *run.bump_hit ? 1 : 0;
      if (run.bump_center_error_m) {
        pool->bump_center_error_m =
            pooled(pool->bump_center_error_m, pool->bumps_detected, {*run.bump_center_error_m, 0.0}, 1);
        ++pool->bumps_detected;
      }
    }
    ++pool->runs;
  }
  return pools;
}

}  // namespace

int count_events(const RunRecord& record, std::string_view kind) {
  return static_cast<int>(
      std::count_if(record.events.begin(), record.events.end(), [&](const RunEvent& e) { return e.kind == kind; }));
}

std::vector<ControllerPool> pool_by_controller(std::span<const ReportedRun> runs) {
  return pool_runs(runs, false);
}

std::vector<ControllerPool> pool_by_scene_and_controller(std::span<const ReportedRun> runs) {
  return pool_runs(runs, true);
}

std::string runs_markdown(std::span<const ReportedRun> runs) {
  const bool coverage = std::any_of(runs.begin(), runs.end(), [](const ReportedRun& r) { return r.coverage_5mm.has_value(); });
  const bool bump = std::any_of(runs.begin(), runs.end(), [](const ReportedRun& r) { return r.bump_hit.has_value(); });
  const bool strategies =
      std::any_of(runs.begin(), runs.end(), [](const ReportedRun& r) { return r.record.strategy != "fixed"; });
  std::ostringstream out;
  out << "| scene | controller |" << (strategies ? " strategy |" : "")
      << " seed | steps in contact | contacts | max force (N) | mean force (N) | peak force (N) "
         "| guard: yields / retreats | real-time factor | status |"
      << (coverage ? " coverage@5mm |" : "") << (bump ? " bump center error |" : "")
      << "\n|---|---|---|---|---|---|---|---|---|---|---|" << (strategies ? "---|" : "")
      << (coverage ? "---|" : "") << (bump ? "---|" : "") << "\n";
  for (const ReportedRun& run : runs) {
    const core::ContactStatistics& s = run.statistics;
    out << "| " << run.scene << " | " << run.record.controller << " | "
        << (strategies ? run.record.strategy + " | " : "") << run.record.seed << " | " << s.steps_in_contact << " | "
        << mean_std(s.contacts) << " | " << mean_std(s.max_force_N) << " | " << mean_std(s.mean_force_N) << " | "
        << fixed(run.peak_force_N, 2) << " | " << count_events(run.record, "yield") << " / "
        << count_events(run.record, "retreat") << " | " << fixed(run.record.real_time_factor, 2) << " | "
        << run.record.status << " |";
    if (coverage)
      out << ' ' << (run.coverage_5mm ? fixed(100.0 * *run.coverage_5mm, 1) + " % of " + run.coverage_region : "") << " |";
    if (bump) {
      out << ' ';
      if (run.bump_hit) {
        out << (run.bump_center_error_m ? fixed(1e3 * *run.bump_center_error_m, 1) + " mm, " : "not detected, ")
            << (*run.bump_hit ? "hit" : "miss");
      }
      out << " |";
    }
    out << '\n';
  }
  return out.str();
}

std::string controllers_markdown(std::span<const ControllerPool> pools) {
  std::ostringstream out;
  out << "| |";
  for (const ControllerPool& pool : pools) out << ' ' << pool.controller << " |";
  out << "\n|---|";
  for (std::size_t i = 0; i < pools.size(); ++i) out << "---|";
  const auto row = [&](const char* name, auto value) {
    out << "\n| " << name << " |";
    for (const ControllerPool& pool : pools) out << ' ' << value(pool) << " |";
  };
  row("Nb. contacts", [](const ControllerPool& p) { return mean_std(p.statistics.contacts); });
  row("Max force (N)", [](const ControllerPool& p) { return mean_std(p.statistics.max_force_N); });
  row("Average force (N)", [](const ControllerPool& p) { return mean_std(p.statistics.mean_force_N); });
  row("Peak force (N)", [](const ControllerPool& p) { return fixed(p.peak_force_N, 2); });
  row("Guard: yields / retreats",
      [](const ControllerPool& p) { return std::to_string(p.yields) + " / " + std::to_string(p.retreats); });
  row("runs / steps in contact", [](const ControllerPool& p) {
    return std::to_string(p.runs) + " / " + std::to_string(p.statistics.steps_in_contact);
  });
  out << '\n';
  return out.str();
}

std::string scenes_markdown(std::span<const ControllerPool> pools) {
  const bool coverage = std::any_of(pools.begin(), pools.end(), [](const ControllerPool& p) { return p.scored > 0; });
  const bool bump = std::any_of(pools.begin(), pools.end(), [](const ControllerPool& p) { return p.bumps > 0; });
  const bool strategies =
      std::any_of(pools.begin(), pools.end(), [](const ControllerPool& p) { return p.strategy != "fixed"; });
  std::ostringstream out;
  out << "| scene | controller |" << (strategies ? " strategy |" : "")
      << " runs | steps in contact | contacts | max force (N) | mean force (N) | peak force (N) "
         "| guard: yields / retreats |"
      << (coverage ? " coverage@5mm (%) |" : "") << (bump ? " bump: hits, center error (mm) |" : "")
      << "\n|---|---|---|---|---|---|---|---|---|" << (strategies ? "---|" : "") << (coverage ? "---|" : "")
      << (bump ? "---|" : "") << "\n";
  for (const ControllerPool& pool : pools) {
    const core::ContactStatistics& s = pool.statistics;
    out << "| " << pool.scene << " | " << pool.controller << " | " << (strategies ? pool.strategy + " | " : "")
        << pool.runs << " | " << s.steps_in_contact
        << " | " << mean_std(s.contacts) << " | " << mean_std(s.max_force_N) << " | " << mean_std(s.mean_force_N)
        << " | " << fixed(pool.peak_force_N, 2) << " | " << pool.yields << " / " << pool.retreats << " |";
    if (coverage)
      out << ' ' << (pool.scored > 0 ? mean_std({100.0 * pool.coverage_5mm.mean, 100.0 * pool.coverage_5mm.std}) : "")
          << " |";
    if (bump) {
      out << ' ';
      if (pool.bumps > 0) {
        out << pool.bump_hits << '/' << pool.bumps;
        if (pool.bumps_detected > 0)
          out << ", " << mean_std({1e3 * pool.bump_center_error_m.mean, 1e3 * pool.bump_center_error_m.std});
      }
      out << " |";
    }
    out << '\n';
  }
  return out.str();
}

std::string report_markdown(std::span<const ReportedRun> runs) {
  std::string text = "Per controller (mean ± std over the steps with a contact, all runs pooled):\n\n" +
                     controllers_markdown(pool_by_controller(runs));
  const std::vector<ControllerPool> scenes = pool_by_scene_and_controller(runs);
  if (std::any_of(scenes.begin(), scenes.end(), [](const ControllerPool& p) { return p.runs > 1; })) {
    text += "\nPer scene and controller (its seeds pooled, each strategy apart; peak: the highest max force of any step):\n\n" +
            scenes_markdown(scenes);
  }
  const std::vector<ObjectCoverage> coverage = coverage_by_object_and_strategy(runs);
  if (!coverage.empty()) {
    text += "\nCoverage per object and strategy (mean ± std over the runs; at the time the object's fixed-strategy "
            "runs end, and at each run's end):\n\n" +
            coverage_markdown(coverage);
  }
  return text + "\nPer run:\n\n" + runs_markdown(runs);
}

std::vector<std::filesystem::path> run_directories(std::span<const std::filesystem::path> paths) {
  namespace fs = std::filesystem;
  std::vector<fs::path> dirs;
  for (const fs::path& path : paths) {
    std::error_code ec;
    std::vector<fs::path> runs;
    if (fs::is_directory(path, ec) && !fs::exists(path / "run.json", ec)) {
      for (const fs::directory_entry& entry : fs::directory_iterator(path, ec)) {
        const std::string name = entry.path().filename().string();
        if (name.find(".tmp-") == std::string::npos && entry.is_directory(ec) && fs::exists(entry.path() / "run.json", ec))
          runs.push_back(entry.path());
      }
    }
    std::sort(runs.begin(), runs.end());
    if (runs.empty()) runs.push_back(path);
    dirs.insert(dirs.end(), runs.begin(), runs.end());
  }
  return dirs;
}

std::string runs_csv(std::span<const ReportedRun> runs) {
  std::ostringstream out;
  out << "dir,scene,controller,seed,status,steps_in_contact,contacts_mean,contacts_std,max_force_mean,max_force_std,"
         "mean_force_mean,mean_force_std,peak_force,sim_s,real_time_factor,coverage_5mm,bump_hit,bump_center_error,"
         "yields,retreats,strategy\n";
  for (const ReportedRun& run : runs) {
    const core::ContactStatistics& s = run.statistics;
    out << csv_field(run.dir.string()) << ',' << csv_field(run.scene) << ',' << csv_field(run.record.controller) << ','
        << run.record.seed << ',' << csv_field(run.record.status) << ',' << s.steps_in_contact << ',' << exact(s.contacts.mean)
        << ',' << exact(s.contacts.std) << ',' << exact(s.max_force_N.mean) << ',' << exact(s.max_force_N.std) << ','
        << exact(s.mean_force_N.mean) << ',' << exact(s.mean_force_N.std) << ',' << exact(run.peak_force_N) << ','
        << exact(run.record.sim_s) << ',' << exact(run.record.real_time_factor) << ','
        << (run.coverage_5mm ? exact(*run.coverage_5mm) : "") << ','
        << (run.bump_hit ? (*run.bump_hit ? "1" : "0") : "") << ','
        << (run.bump_center_error_m ? exact(*run.bump_center_error_m) : "") << ',' << count_events(run.record, "yield")
        << ',' << count_events(run.record, "retreat") << ',' << csv_field(run.record.strategy) << '\n';
  }
  return out.str();
}

}  // namespace palpate::experiment
