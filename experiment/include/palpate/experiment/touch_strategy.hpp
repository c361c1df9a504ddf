#pragma once
// The names of the ways a run chooses its touches (a scene's
// `exploration.strategy`, `palpate explore --strategy`):
//   fixed            the scene's reference frames, in sequence
//   random           touches drawn uniformly in the region (random_touch_planner.hpp)
//   next-best-touch  recognized, not built yet: refused

#include <string>
#include <string_view>
#include <vector>

namespace palpate::experiment {

/// "fixed", "random", "next-best-touch".
[[nodiscard]] const std::vector<std::string>& touch_strategy_names();

/// Why `name` cannot run (unknown, or not built yet), naming the strategies
/// that can; empty when it can.
[[nodiscard]] std::string touch_strategy_problem(std::string_view name);

}  // namespace palpate::experiment
