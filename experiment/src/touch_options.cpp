#include "palpate/experiment/touch_options.hpp"

#include <numbers>

#include "palpate/core/option_check.hpp"

namespace palpate::experiment {

void TouchOptions::validate() const {
  core::require_positive(clearance_m, "TouchOptions::clearance_m");
  core::require_non_negative(press_m, "TouchOptions::press_m");
  core::require_non_negative(stroke_m, "TouchOptions::stroke_m");
  core::require_positive(stroke_off_contact_m, "TouchOptions::stroke_off_contact_m");
  core::require_non_negative(max_yaw_rad, "TouchOptions::max_yaw_rad");
  core::require_in_range(max_tilt_rad, 0.0, 1.2, "TouchOptions::max_tilt_rad");
  core::require_at_least(max_draws, 1, "TouchOptions::max_draws");
  core::require_at_least(candidates, 1, "TouchOptions::candidates");
  core::require(candidates <= max_draws, "TouchOptions::candidates", "must be at most max_draws");
  core::require_in_range(map_resolution_m, 0.002, 0.05, "TouchOptions::map_resolution_m");
  core::require_positive(travel_scale_m, "TouchOptions::travel_scale_m");
  core::require(descent_speed_fraction > 0.0 && descent_speed_fraction <= 1.0, "TouchOptions::descent_speed_fraction",
                "must be in (0, 1], got " + core::format_number(descent_speed_fraction));
  core::require(press_speed_fraction > 0.0 && press_speed_fraction <= 1.0, "TouchOptions::press_speed_fraction",
                "must be in (0, 1], got " + core::format_number(press_speed_fraction));
  core::require(stroke_speed_fraction > 0.0 && stroke_speed_fraction <= 1.0, "TouchOptions::stroke_speed_fraction",
                "must be in (0, 1], got " + core::format_number(stroke_speed_fraction));
  core::require_in_range(plunge_fraction, 0.0, 1.0, "TouchOptions::plunge_fraction");
  core::require_in_range(side_fraction, 0.0, 1.0, "TouchOptions::side_fraction");
  core::require_non_negative(plunge_open_s, "TouchOptions::plunge_open_s");
  core::require_in_range(plunge_turn_rad, 0.0, std::numbers::pi, "TouchOptions::plunge_turn_rad");
  core::require(plunge_turn_speed_fraction > 0.0 && plunge_turn_speed_fraction <= 1.0,
                "TouchOptions::plunge_turn_speed_fraction",
                "must be in (0, 1], got " + core::format_number(plunge_turn_speed_fraction));
}

}  // namespace palpate::experiment
