#include "palpate/experiment/touch_yield.hpp"

#include <algorithm>
#include <stdexcept>

namespace palpate::experiment {

void TouchYield::begin(int kind, double expected, double felt_voxels) {
  if (kind < 0 || kind >= kKinds) throw std::invalid_argument("TouchYield: kind out of range");
  if (open_kind_ >= 0) {
    Account& account = accounts_[static_cast<std::size_t>(open_kind_)];
    account.expected += open_expected_;
    // Voxels felt before may be swept free again: a touch reveals no less than nothing.
    account.revealed += std::max(0.0, felt_voxels - open_felt_voxels_);
    ++account.touches;
  }
  open_kind_ = kind;
  open_expected_ = expected;
  open_felt_voxels_ = felt_voxels;
}

double TouchYield::factor(int kind) const {
  if (kind < 0 || kind >= kKinds) throw std::invalid_argument("TouchYield: kind out of range");
  double expected = 0.0, revealed = 0.0;
  int touches = 0;
  for (const Account& account : accounts_) {
    expected += account.expected;
    revealed += account.revealed;
    touches += account.touches;
  }
  // Nothing expected or revealed yet: no ratio to weigh by.
  if (touches == 0 || expected <= 0.0 || revealed <= 0.0) return 1.0;
  const double overall = revealed / expected;
  const double one_touch = expected / touches;
  const Account& account = accounts_[static_cast<std::size_t>(kind)];
  // Relative to all kinds', so that the factors only rank the kinds.
  return (account.revealed + overall * one_touch) / (account.expected + one_touch) / overall;
}

}  // namespace palpate::experiment
