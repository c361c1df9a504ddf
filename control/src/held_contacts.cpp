#include "palpate/control/held_contacts.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "palpate/control/joint_limit.hpp"

namespace palpate::control {
namespace {

/// What the free joints can do for a contact without pressing its other
/// contacts in must be at least this fraction of what the whole hand could
/// (the norm of its row)...
constexpr double kFreeFraction = 0.5;

/// ...and the hand must move it by at least this much per radian, m.
constexpr double kLeastLever_m = 0.002;

/// A row whose part left after the earlier ones is shorter than this (m/rad)
/// adds no direction of its own.
constexpr double kDependentRow_m = 1e-9;

/// A way out drives another contact in when the cosine between the two
/// rows is below minus this.
constexpr double kPressedInCosine = 1e-3;

}  // namespace

HeldContacts::HeldContacts(int first_hand_dof, int n, int max_contacts)
    : first_hand_dof_(first_hand_dof),
      max_contacts_(max_contacts),
      rows_(max_contacts, n - first_hand_dof),
      basis_(max_contacts, n - first_hand_dof),
      free_row_(n - first_hand_dof),
      J_(3, n),
      movable_(static_cast<std::size_t>(n - first_hand_dof)),
      pressed_(static_cast<std::size_t>(max_contacts)) {
  if (first_hand_dof < 0 || first_hand_dof > n || max_contacts < 0)
    throw std::invalid_argument("HeldContacts: first_hand_dof or max_contacts out of range");
  held_.reserve(static_cast<std::size_t>(max_contacts));
}

void HeldContacts::update(const Dynamics& dynamics, std::span<const core::Contact> contacts) {
  const int m = static_cast<int>(rows_.cols());
  const int k = std::min(static_cast<int>(contacts.size()), max_contacts_);
  held_.assign(contacts.size(), 0);
  for (int i = 0; i < k; ++i) {
    // A contact of no link (none the skin reports) is not judged, and moves nothing.
    if (contacts[i].link < 0) {
      rows_.row(i).setZero();
      continue;
    }
    dynamics.point_jacobian(contacts[i].link, contacts[i].position, J_);
    rows_.row(i).noalias() = contacts[i].normal.transpose() * J_.rightCols(m);
  }
  const Eigen::VectorXd& q = dynamics.q();
  for (int i = 0; i < k; ++i) {
    if (contacts[i].link < 0) continue;
    const double whole = rows_.row(i).norm();
    if (whole < kLeastLever_m) {
      held_[i] = 1;
      continue;
    }
    // The joints that can move this point out: not on the limit its row's
    // sign drives them onto.
    for (int c = 0; c < m; ++c) {
      const int d = first_hand_dof_ + c;
      const double room_rad = rows_(i, c) > 0.0 ? dynamics.q_upper()[d] - q[d] : q[d] - dynamics.q_lower()[d];
      movable_[c] = room_rad > kOnLimit_rad ? 1 : 0;
    }
    // Over those joints, the way out that drives no other contact in: the
    // row, less its part along the rows of the contacts it would press
    // (taken in one at a time, the most pressed first; those it moves out
    // too may go).
    for (int c = 0; c < m; ++c) free_row_[c] = movable_[c] ? rows_(i, c) : 0.0;
    int directions = 0;
    std::fill(pressed_.begin(), pressed_.end(), 0);
    while (directions < k - 1) {
      int most = -1;
      double most_in = 0.0;
      for (int other = 0; other < k; ++other) {
        if (other == i || pressed_[other]) continue;
        const double in = -rows_.row(other).dot(free_row_);
        if (in > kPressedInCosine * rows_.row(other).norm() * free_row_.norm() && in > most_in) {
          most = other;
          most_in = in;
        }
      }
      if (most < 0) break;
      pressed_[most] = 1;
      auto b = basis_.row(directions);
      for (int c = 0; c < m; ++c) b[c] = movable_[c] ? rows_(most, c) : 0.0;
      for (int e = 0; e < directions; ++e) b -= b.dot(basis_.row(e)) * basis_.row(e);
      const double length = b.norm();
      if (length < kDependentRow_m) continue;
      b /= length;
      free_row_ -= free_row_.dot(b) * b.transpose();
      ++directions;
    }
    held_[i] = free_row_.norm() < kFreeFraction * whole ? 1 : 0;
  }
}

}  // namespace palpate::control
