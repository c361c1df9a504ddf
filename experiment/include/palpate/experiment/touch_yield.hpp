#pragma once
// What each kind of touch has revealed against what next-best-touch expected
// of it. A touch's and a plunge's expected gains are counted in different
// ways (rays down from the pressed links; rays down and, at every level of
// the rise, rays out to where the opened hand reaches) and the object decides
// which kind pays: beside a block a plunge's open hand meets one face with
// two or three links, in a cup it is the only way to the inside. So the
// planner weighs each kind's expected gain by what that kind has revealed
// in this run so far (the voxels its touches felt anew, over what they were
// expected to reveal), shrunk toward all kinds' ratio by one touch's weight
// so that a kind tried once is neither dropped nor trusted.

#include <array>

namespace palpate::experiment {

class TouchYield {
 public:
  static constexpr int kKinds = 3;

  /// A touch of `kind` (in [0, kKinds)) expected to reveal `expected` voxels
  /// begins with `felt_voxels` felt so far; the touch before it, if any, ends
  /// there and is accounted.
  void begin(int kind, double expected, double felt_voxels);
  /// The factor on `kind`'s expected gain: 1 until some touch has ended.
  [[nodiscard]] double factor(int kind) const;

 private:
  struct Account {
    double expected = 0.0;
    double revealed = 0.0;
    int touches = 0;
  };
  std::array<Account, kKinds> accounts_{};
  int open_kind_ = -1;
  double open_expected_ = 0.0;
  double open_felt_voxels_ = 0.0;
};

}  // namespace palpate::experiment
