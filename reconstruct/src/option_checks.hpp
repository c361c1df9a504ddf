#pragma once
// Checks shared by the validate() of reconstruct's options structs; private to reconstruct/.

#include <cmath>
#include <cstdio>
#include <string>

#include "palpate/core/input_error.hpp"

namespace palpate::reconstruct {

inline std::string format_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

/// Throws core::InputError("<name>: must be > 0, got <value>") unless value is finite and > 0.
inline void require_positive(double value, const std::string& name) {
  if (value > 0.0 && std::isfinite(value)) return;
  throw core::InputError(name, "must be > 0, got " + format_number(value));
}

/// Same for ≥ 0 (0 meaning "off" or "automatic", as the field documents).
inline void require_non_negative(double value, const std::string& name) {
  if (value >= 0.0 && std::isfinite(value)) return;
  throw core::InputError(name, "must be >= 0, got " + format_number(value));
}

/// Throws core::InputError unless low ≤ value ≤ high.
inline void require_in_range(double value, double low, double high, const std::string& name) {
  if (value >= low && value <= high) return;
  throw core::InputError(name, "must be in [" + format_number(low) + ", " + format_number(high) + "], got " +
                                   format_number(value));
}

}  // namespace palpate::reconstruct
