#include "palpate/experiment/touch_strategy.hpp"

#include <algorithm>

namespace palpate::experiment {

const std::vector<std::string>& touch_strategy_names() {
  static const std::vector<std::string> names = {"fixed", "random", "next-best-touch"};
  return names;
}

std::string touch_strategy_problem(std::string_view name) {
  static constexpr const char* kBuilt = "strategies: fixed, random";
  if (name == "next-best-touch") return "strategy 'next-best-touch' is not built yet (" + std::string(kBuilt) + ")";
  const auto& names = touch_strategy_names();
  if (std::find(names.begin(), names.end(), name) == names.end())
    return "unknown strategy '" + std::string(name) + "' (" + kBuilt + ")";
  return "";
}

}  // namespace palpate::experiment
