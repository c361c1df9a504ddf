#include "palpate/control/force_guard.hpp"

#include <algorithm>
#include <cmath>

#include "palpate/core/option_check.hpp"

namespace palpate::control {
namespace {

/// A yield event starts a new episode of yielding only after this long with
/// nothing above the soft limit, s: a force hovering at the limit is one event.
constexpr double kQuietBeforeNewYield_s = 0.1;

/// The contacts pinch what they press when their force-weighted normals add
/// up to less than this fraction of their forces' sum (opposite normals cancel).
constexpr double kPinchedFraction = 0.5;

/// Sums of tick lengths compare with this slack, s.
constexpr double kTimeTolerance_s = 1e-9;

/// The contact pressing hardest; nullptr when there is none.
const core::Contact* hardest_contact(std::span<const core::Contact> contacts) {
  const auto it = std::max_element(contacts.begin(), contacts.end(),
                                   [](const core::Contact& a, const core::Contact& b) { return a.force_N < b.force_N; });
  return it == contacts.end() ? nullptr : &*it;
}

}  // namespace

void ForceGuardOptions::validate() const {
  core::require_non_negative(soft_limit_N, "ForceGuardOptions::soft_limit_N");
  core::require_positive(admittance_m_s_N, "ForceGuardOptions::admittance_m_s_N");
  core::require_positive(relax_time_s, "ForceGuardOptions::relax_time_s");
  core::require_non_negative(held_soft_limit_N, "ForceGuardOptions::held_soft_limit_N");
  core::require_non_negative(hard_limit_N, "ForceGuardOptions::hard_limit_N");
  core::require_non_negative(hold_s, "ForceGuardOptions::hold_s");
  core::require(std::isfinite(hold_window_s) && hold_window_s >= hold_s, "ForceGuardOptions::hold_window_s",
                "must be at least hold_s (" + core::format_number(hold_s) + " s), got " +
                    core::format_number(hold_window_s));
  core::require_positive(retreat_speed_m_s, "ForceGuardOptions::retreat_speed_m_s");
  core::require_non_negative(release_N, "ForceGuardOptions::release_N");
  core::require_positive(max_retreat_m, "ForceGuardOptions::max_retreat_m");
  core::require_at_least(retreats_to_abandon, 0, "ForceGuardOptions::retreats_to_abandon");
  core::require(resume_speed_fraction > 0.0 && resume_speed_fraction <= 1.0, "ForceGuardOptions::resume_speed_fraction",
                "must be in (0, 1], got " + core::format_number(resume_speed_fraction));
  core::require(hard_limit_N == 0.0 || release_N < hard_limit_N, "ForceGuardOptions::release_N",
                "must be below the hard limit (" + core::format_number(hard_limit_N) + " N), got " +
                    core::format_number(release_N));
}

const char* arm_event_name(ArmEvent::Kind kind) { return kind == ArmEvent::Kind::yield ? "yield" : "retreat"; }

ForceGuard::ForceGuard(const ForceGuardOptions& options) : options_(options) {
  options_.validate();
  // The window holds a tick per millisecond at 1 kHz: sized here, not in the loop.
  constexpr double kTicksPerSecond = 1000.0;
  over_ticks_.reserve(static_cast<std::size_t>(options_.hold_window_s * kTicksPerSecond) + 2);
}

void ForceGuard::yield(std::span<const core::Contact> contacts, std::span<const std::uint8_t> held,
                       const core::Contact* pressing, double t_s, double dt) {
  if (options_.soft_limit_N <= 0.0 || dt <= 0.0) return;
  const double held_limit_N = options_.held_soft_limit_N > 0.0
                                  ? std::min(options_.held_soft_limit_N, options_.soft_limit_N)
                                  : options_.soft_limit_N;
  Eigen::Vector3d excess_N = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const double limit_N = i < held.size() && held[i] != 0 ? held_limit_N : options_.soft_limit_N;
    excess_N += std::max(0.0, contacts[i].force_N - limit_N) * contacts[i].normal;
  }
  if (excess_N.squaredNorm() > 0.0) {
    if (!yielding_) {
      events_.push_back({t_s, ArmEvent::Kind::yield, pressing->link, pressing->force_N});
      yielding_ = true;
    }
    last_excess_s_ = t_s;
    offset_m_ += options_.admittance_m_s_N * dt * excess_N;
  } else {
    offset_m_ *= std::exp(-dt / options_.relax_time_s);
    if (yielding_ && t_s - last_excess_s_ >= kQuietBeforeNewYield_s) yielding_ = false;
  }
}

ForceGuard::Action ForceGuard::update(std::span<const core::Contact> contacts, double t_s, double dt,
                                      const Eigen::Vector3d& approach_m_s, const Eigen::Vector3d& p_palm_world,
                                      std::span<const std::uint8_t> held) {
  const core::Contact* pressing = hardest_contact(contacts);
  yield(contacts, held, pressing, t_s, dt);
  if (retreating_) {
    // Released once every contact has stayed under release_N for a whole
    // hold window: a hammering contact is under it between its blows.
    if (pressing != nullptr && pressing->force_N > options_.release_N) pressed_s_ = t_s;
    const bool released = t_s - pressed_s_ >= options_.hold_window_s - kTimeTolerance_s;
    if (!released && retreated_m_ < options_.max_retreat_m) return Action::retreat;
    retreating_ = false;
    over_ticks_.clear();
    return Action::retreat_done;
  }
  if (options_.hard_limit_N <= 0.0) return Action::track;
  std::erase_if(over_ticks_, [&](const auto& tick) { return tick.first <= t_s - options_.hold_window_s; });
  if (pressing == nullptr || pressing->force_N <= options_.hard_limit_N) return Action::track;
  over_ticks_.emplace_back(t_s, dt);
  double over_s = 0.0;
  for (const auto& tick : over_ticks_) over_s += tick.second;
  // The tolerance keeps hold_s of whole ticks from failing by rounding.
  if (over_s < options_.hold_s - kTimeTolerance_s) return Action::track;

  // Away from the surfaces that press: their normals point out of the object.
  Eigen::Vector3d away = Eigen::Vector3d::Zero();
  double pressed_N = 0.0;
  for (const core::Contact& contact : contacts) {
    away += contact.force_N * contact.normal;
    pressed_N += contact.force_N;
  }
  // Where the normals cancel, the links pinch what they press: a finger
  // hooked over a thin rim, its distal link on the inside and its tip on the
  // outside, squeezed as the arm goes on. Nothing out of the pinch is in the
  // normals (a retreat along what is left of them drags the hook along the
  // rim). The hand backs out along the pinched wall, toward the palm: the
  // way the finger came over it.
  const Eigen::Vector3d to_palm = p_palm_world - pressing->position;
  const Eigen::Vector3d along_wall = to_palm - to_palm.dot(pressing->normal) * pressing->normal;
  if (away.norm() < kPinchedFraction * pressed_N && along_wall.norm() > 1e-9) {
    retreat_direction_ = along_wall.normalized();
  } else if (away.norm() > 1e-12) {
    retreat_direction_ = away.normalized();
  } else if (approach_m_s.norm() > 1e-12) {
    retreat_direction_ = -approach_m_s.normalized();
  } else {
    retreat_direction_ = Eigen::Vector3d::UnitZ();
  }
  retreating_ = true;
  retreated_m_ = 0.0;
  pressed_s_ = t_s;
  events_.push_back({t_s, ArmEvent::Kind::retreat, pressing->link, pressing->force_N});
  return Action::retreat;
}

Eigen::Vector3d ForceGuard::retreat_step(double dt) {
  if (!retreating_) return Eigen::Vector3d::Zero();
  const double step_m = std::min(options_.retreat_speed_m_s * dt, options_.max_retreat_m - retreated_m_);
  retreated_m_ += step_m;
  return step_m * retreat_direction_;
}

}  // namespace palpate::control
