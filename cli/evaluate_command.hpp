#pragma once
// What `palpate evaluate` runs, for the commands that score a run themselves
// (`palpate demo`).

#include <filesystem>
#include <string>

#include "palpate/evaluate/evaluation.hpp"
#include "palpate/evaluate/metrics_report.hpp"

namespace palpate::cli {

struct EvaluateArguments {
  evaluate::EvaluationFiles files;
  std::string reconstruction;
  evaluate::EvaluationOptions options;
  /// --samples as CLI11 reads it; run_evaluate copies it into options.
  long long samples = evaluate::EvaluationOptions{}.samples;
  std::filesystem::path out;
};

/// Scores the files, writes metrics.json to `arguments.out` atomically and
/// prints the brief.
evaluate::MetricsReport run_evaluate(EvaluateArguments& arguments);

}  // namespace palpate::cli
