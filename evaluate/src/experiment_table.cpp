#include "palpate/evaluate/experiment_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "palpate/core/input_error.hpp"

namespace palpate::evaluate {
namespace {

nlohmann::json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw core::InputError(file, "cannot open the run's record (is this a run directory of palpate explore?)");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw core::InputError(file, std::string("malformed JSON: ") + e.what());
  }
}

template <typename T>
T required(const nlohmann::json& run, const char* key, const std::filesystem::path& file) {
  if (!run.contains(key)) throw core::InputError(file, std::string("no key '") + key + "'");
  try {
    return run.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw core::InputError(file, std::string("key '") + key + "' has the wrong type");
  }
}

std::string fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, value);
  return buffer;
}

std::string mean_std(const core::MeanStd& value) { return fixed(value.mean, 2) + " ± " + fixed(value.std, 2); }

std::string exact(double value) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof(buffer), value).ptr;
  return std::string(buffer, end);
}

/// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

RunRecord read_run_record(const std::filesystem::path& dir) {
  const std::filesystem::path json_file = dir / "run.json";
  const nlohmann::json run = read_json(json_file);
  RunRecord record;
  record.dir = dir;
  record.scene = std::filesystem::path(required<std::string>(run, "scene", json_file)).stem().string();
  record.controller = required<std::string>(run, "controller", json_file);
  record.seed = required<std::uint64_t>(run, "seed", json_file);
  record.status = required<std::string>(run, "status", json_file);
  record.sim_s = required<double>(run, "sim_s", json_file);
  record.real_time_factor = required<double>(run, "real_time_factor", json_file);
  const std::vector<core::TimeSeriesRow> rows = core::read_time_series_csv(dir / "timeseries.csv");
  record.statistics = core::contact_statistics(rows);
  return record;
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

std::vector<ControllerPool> pool_by_controller(std::span<const RunRecord> runs) {
  std::vector<ControllerPool> pools;
  for (const RunRecord& run : runs) {
    auto pool = std::find_if(pools.begin(), pools.end(),
                             [&](const ControllerPool& p) { return p.controller == run.controller; });
    if (pool == pools.end()) {
      pools.push_back({run.controller, 0, {}});
      pool = pools.end() - 1;
    }
    core::ContactStatistics& total = pool->statistics;
    const core::ContactStatistics& add = run.statistics;
    total.contacts = pooled(total.contacts, total.steps_in_contact, add.contacts, add.steps_in_contact);
    total.max_force_N = pooled(total.max_force_N, total.steps_in_contact, add.max_force_N, add.steps_in_contact);
    total.mean_force_N = pooled(total.mean_force_N, total.steps_in_contact, add.mean_force_N, add.steps_in_contact);
    total.steps_in_contact += add.steps_in_contact;
    ++pool->runs;
  }
  return pools;
}

std::string runs_markdown(std::span<const RunRecord> runs) {
  std::ostringstream out;
  out << "| scene | controller | seed | steps in contact | contacts | max force (N) | mean force (N) | real-time factor "
         "| status |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const RunRecord& run : runs) {
    const core::ContactStatistics& s = run.statistics;
    out << "| " << run.scene << " | " << run.controller << " | " << run.seed << " | " << s.steps_in_contact << " | "
        << mean_std(s.contacts) << " | " << mean_std(s.max_force_N) << " | " << mean_std(s.mean_force_N) << " | "
        << fixed(run.real_time_factor, 2) << " | " << run.status << " |\n";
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
  row("runs / steps in contact", [](const ControllerPool& p) {
    return std::to_string(p.runs) + " / " + std::to_string(p.statistics.steps_in_contact);
  });
  out << '\n';
  return out.str();
}

std::string runs_csv(std::span<const RunRecord> runs) {
  std::ostringstream out;
  out << "dir,scene,controller,seed,status,steps_in_contact,contacts_mean,contacts_std,max_force_mean,max_force_std,"
         "mean_force_mean,mean_force_std,sim_s,real_time_factor\n";
  for (const RunRecord& run : runs) {
    const core::ContactStatistics& s = run.statistics;
    out << csv_field(run.dir.string()) << ',' << csv_field(run.scene) << ',' << csv_field(run.controller) << ','
        << run.seed << ',' << csv_field(run.status) << ',' << s.steps_in_contact << ',' << exact(s.contacts.mean)
        << ',' << exact(s.contacts.std) << ',' << exact(s.max_force_N.mean) << ',' << exact(s.max_force_N.std) << ','
        << exact(s.mean_force_N.mean) << ',' << exact(s.mean_force_N.std) << ',' << exact(run.sim_s) << ','
        << exact(run.real_time_factor) << '\n';
  }
  return out.str();
}

}  // namespace palpate::evaluate
