#pragma once
// Checks shared by the validate() of the metric options structs; private to evaluate/.

#include <cmath>
#include <cstdio>
#include <string>

#include "palpate/core/input_error.hpp"

namespace palpate::evaluate {

/// Throws core::InputError("<name>: must be a positive distance in metres, got <value>").
inline void require_positive_distance(double value_m, const std::string& name) {
  if (value_m > 0.0 && std::isfinite(value_m)) return;
  char text[32];
  std::snprintf(text, sizeof text, "%g", value_m);
  throw core::InputError(name, std::string("must be a positive distance in metres, got ") + text);
}

/// Throws core::InputError("<name>: must be > 0, got <count>").
inline void require_positive_count(long long count, const std::string& name) {
  if (count > 0) return;
  throw core::InputError(name, "must be > 0, got " + std::to_string(count));
}

}  // namespace palpate::evaluate
