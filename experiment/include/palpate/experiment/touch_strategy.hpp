#pragma once
// The names of the ways a run chooses its touches (a scene's
// `exploration.strategy`, `palpate explore --strategy`):
//   fixed            the scene's reference frames, in sequence
//   random           touches drawn uniformly in the region (touch_planner.hpp)
//   next-best-touch  the drawn touch expected to meet the most unfelt surface (touch_planner.hpp)

#include <string>
#include <string_view>
#include <vector>

namespace palpate::experiment {

/// "fixed", "random", "next-best-touch".
[[nodiscard]] const std::vector<std::string>& touch_strategy_names();
/// The same, joined by `separator` (", " for messages, "|" for a command's help).
[[nodiscard]] std::string touch_strategy_name_list(std::string_view separator = ", ");

/// Why `name` cannot run (it is unknown), naming the strategies that can;
/// empty when it can.
[[nodiscard]] std::string touch_strategy_problem(std::string_view name);

}  // namespace palpate::experiment
