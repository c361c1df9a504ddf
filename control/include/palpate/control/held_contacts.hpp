#pragma once
// Which contacts the hand cannot take off by itself. A contact is held when
// the hand's joints cannot move its point out of the surface without driving
// another of its contacts in: the joints that would are on their limits in
// that direction, or every way out presses another contact (a finger wedged
// between two faces of a wall, on its abduction limit), or the hand barely
// moves it along the normal at all (the palm, a finger's base pressed on its
// side). Its force is then whatever the arm pushes, and only the arm can
// lower it.

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "palpate/control/dynamics.hpp"
#include "palpate/core/contact.hpp"

namespace palpate::control {

class HeldContacts {
 public:
  /// The hand is the joints [first_hand_dof, n); at most the first
  /// `max_contacts` of an update are judged (any beyond are not held).
  HeldContacts(int first_hand_dof, int n, int max_contacts);

  /// Judges `contacts` at the dynamics' state; held() then has a flag per contact.
  void update(const Dynamics& dynamics, std::span<const core::Contact> contacts);
  [[nodiscard]] std::span<const std::uint8_t> held() const { return held_; }

 private:
  int first_hand_dof_;
  int max_contacts_;
  /// Per contact, its normal's row over the hand's joints (out of the surface
  /// per radian, m/rad); the rows of the contacts the way out would press,
  /// orthonormalized over the joints free for the contact judged; that way
  /// out; a scratch Jacobian; the joints free for it and the contacts taken
  /// in. Sized once: the arm task runs at 1 kHz.
  Eigen::MatrixXd rows_, basis_;
  Eigen::VectorXd free_row_;
  Eigen::Matrix3Xd J_;
  std::vector<std::uint8_t> movable_;
  std::vector<std::uint8_t> pressed_;
  std::vector<std::uint8_t> held_;
};

}  // namespace palpate::control
