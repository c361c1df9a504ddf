#include "palpate/experiment/touch_strategy.hpp"

#include <algorithm>

namespace palpate::experiment {

const std::vector<std::string>& touch_strategy_names() {
  static const std::vector<std::string> names = {"fixed", "random", "next-best-touch"};
  return names;
}

std::string touch_strategy_name_list(std::string_view separator) {
  std::string text;
  for (const std::string& name : touch_strategy_names()) {
    if (!text.empty()) text += separator;
    text += name;
  }
  return text;
}

std::string touch_strategy_problem(std::string_view name) {
  const auto& names = touch_strategy_names();
  if (std::find(names.begin(), names.end(), name) != names.end()) return "";
  return "unknown strategy '" + std::string(name) + "' (strategies: " + touch_strategy_name_list() + ")";
}

}  // namespace palpate::experiment
