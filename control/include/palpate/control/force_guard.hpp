#pragma once
// The arm's guard against pressing too hard, in every arm mode (held or
// impedance) and under every controller. Two limits on the tactile contacts'
// forces:
//   soft: the palm's target yields along the pressing contacts' normals,
//     Σᵢ max(0, fᵢ − soft) nᵢ at `admittance` m/s per newton of excess, and
//     returns when nothing presses too hard (time constant relax_time_s);
//     a contact the hand's joints cannot relieve (held_contacts.hpp: its
//     link pressed onto their limits, every way out pressing another contact
//     in, or not moved by them at all) counts from the lower
//     held_soft_limit_N, since only the arm can take it off;
//   hard: above it for hold_s in all within the last hold_window_s (a jam,
//     steady or hammering a step in three; not the one-step impulse of a
//     strike), the commanded frame retreats along the pressing contacts'
//     mean normal until every contact has stayed under release_N for a hold
//     window (or after max_retreat_m) — where those normals cancel (the
//     links pinch what they press), along the pinched wall toward the palm
//     instead; then the task resumes the reference
//     from where the hand backed off to, or, at the retreats_to_abandon-th
//     retreat on it, goes on with the next one.
// Each yield and retreat is an event of the run.

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "palpate/core/contact.hpp"

namespace palpate::control {

struct ForceGuardOptions {
  /// The soft limit, N (≥ 0; 0 turns yielding off), how fast the target
  /// yields per newton above it (m/s/N, > 0) and the time constant of its
  /// return (s, > 0), which runs only while no contact is above the limit:
  /// a slower return let a stroke over a bump ratchet the palm up, off the
  /// table's distal links (docs/NOTES.md, "The world").
  double soft_limit_N = 1.0;
  double admittance_m_s_N = 0.3;
  double relax_time_s = 0.3;
  /// The soft limit of a held contact, N (≥ 0; 0, or above soft_limit_N:
  /// the soft limit; make_controller sets it to 1.2 f_d unless the scene
  /// gives arm_held_force_limit_N). A finger pressed by a wall onto its
  /// abduction limit is held there at whatever the arm pushes, and the
  /// controller's force target cannot bring it down (docs/NOTES.md, "Held
  /// contacts").
  double held_soft_limit_N = 0.6;
  /// The hard limit, N (≥ 0; 0 turns retreats off), and how long the
  /// contacts must be above it in all within the last hold_window_s before the
  /// hand retreats, s (≥ 0; the window ≥ hold_s): a single step's impulse is no jam.
  double hard_limit_N = 2.0;
  double hold_s = 0.003;
  double hold_window_s = 0.01;
  /// The retreat: its speed (m/s, > 0), the force under which every contact
  /// must be for it to end (N, ≥ 0), and its longest distance (m, > 0).
  double retreat_speed_m_s = 0.05;
  double release_N = 0.5;
  double max_retreat_m = 0.03;
  /// The retreat that abandons the current reference (≥ 0; 0: none does):
  /// the earlier ones resume it from where the hand backed off to (a bump in
  /// a stroke), this one moves on to the next (a frame the hand cannot
  /// reach; the reference's timeout ends it too). Resuming kept more contacts
  /// on the shipped scenes (docs/NOTES.md, "The force guard").
  int retreats_to_abandon = 0;
  /// A resumed reference is approached at this fraction of the arm's speeds,
  /// in (0, 1], for twice the distance the hand backed off, so that a fast
  /// approach comes back to what stopped it gently. Full speed by default:
  /// slower cost contacts on the shipped scenes (docs/NOTES.md).
  double resume_speed_fraction = 1.0;

  /// Throws core::OptionError naming the bad field ("ForceGuardOptions::hold_s").
  void validate() const;
};

struct ArmEvent {
  enum class Kind { yield, retreat };
  double t_s = 0.0;
  Kind kind = Kind::yield;
  /// The model link pressing hardest, and its force, N.
  int link = -1;
  double force_N = 0.0;
};

[[nodiscard]] const char* arm_event_name(ArmEvent::Kind kind);

class ForceGuard {
 public:
  explicit ForceGuard(const ForceGuardOptions& options);

  /// What the arm task is to do after update().
  enum class Action { track, retreat, retreat_done };

  /// Updates the guard with the contacts sensed at t_s, dt after the last
  /// update. `approach_m_s` is the commanded frame's velocity: a retreat
  /// without contact normals to go by goes back along it. `p_palm_world`: the
  /// palm's position; a retreat from a pinch backs out toward it. `held`:
  /// empty, or one flag per contact, nonzero for a held contact.
  Action update(std::span<const core::Contact> contacts, double t_s, double dt, const Eigen::Vector3d& approach_m_s,
                const Eigen::Vector3d& p_palm_world, std::span<const std::uint8_t> held = {});

  /// While retreating: the commanded frame's displacement for a tick of dt.
  [[nodiscard]] Eigen::Vector3d retreat_step(double dt);

  /// The soft limit's offset of the palm's target from the commanded frame, world, m.
  [[nodiscard]] const Eigen::Vector3d& offset() const { return offset_m_; }
  /// Returns the offset and zeroes it, for the caller to move its commanded
  /// frame by: the target stays where it yielded to instead of returning.
  [[nodiscard]] Eigen::Vector3d take_offset() {
    const Eigen::Vector3d offset = offset_m_;
    offset_m_.setZero();
    return offset;
  }
  [[nodiscard]] bool retreating() const { return retreating_; }
  /// How far the last retreat backed off, m.
  [[nodiscard]] double last_retreat_m() const { return retreated_m_; }
  [[nodiscard]] const std::vector<ArmEvent>& events() const { return events_; }
  [[nodiscard]] const ForceGuardOptions& options() const { return options_; }

 private:
  /// The soft limit's offset and yield events; `pressing` is the hardest of `contacts`.
  void yield(std::span<const core::Contact> contacts, std::span<const std::uint8_t> held,
             const core::Contact* pressing, double t_s, double dt);

  ForceGuardOptions options_;
  Eigen::Vector3d offset_m_ = Eigen::Vector3d::Zero();
  /// Yielding since the last yield event, and the last time anything pressed
  /// above the soft limit (a new yield event needs a quiet spell first).
  bool yielding_ = false;
  double last_excess_s_ = 0.0;
  /// The ticks (their time and length) with a contact above the hard limit,
  /// within the last hold_window_s.
  std::vector<std::pair<double, double>> over_ticks_;
  bool retreating_ = false;
  Eigen::Vector3d retreat_direction_ = Eigen::Vector3d::UnitZ();
  double retreated_m_ = 0.0;
  /// While retreating: the last time a contact was above release_N.
  double pressed_s_ = 0.0;
  std::vector<ArmEvent> events_;
};

}  // namespace palpate::control
