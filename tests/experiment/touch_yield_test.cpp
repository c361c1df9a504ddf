// next-best-touch's weights of its touch kinds: each kind's expected gain is
// weighed by what its touches revealed against what they were expected to,
// relative to all kinds', and shrunk toward all kinds' by one touch.

#include <gtest/gtest.h>

#include <stdexcept>

#include "palpate/experiment/touch_yield.hpp"

namespace {

using palpate::experiment::TouchYield;

constexpr int kTouch = 0, kPlunge = 1;

TEST(TouchYield, WeighsNothingUntilATouchHasEnded) {
  TouchYield yield;
  EXPECT_EQ(yield.factor(kTouch), 1.0);
  EXPECT_EQ(yield.factor(kPlunge), 1.0);
  yield.begin(kPlunge, 100.0, 0.0);  // begun, not ended
  EXPECT_EQ(yield.factor(kPlunge), 1.0);
  // Ended without revealing anything: still no ratio to weigh by.
  yield.begin(kTouch, 50.0, 0.0);
  EXPECT_EQ(yield.factor(kTouch), 1.0);
  EXPECT_EQ(yield.factor(kPlunge), 1.0);
}

TEST(TouchYield, AKindThatRevealsLessThanExpectedWeighsLess) {
  TouchYield yield;
  // Plunges expected 100 voxels each and felt 10, touches expected 50 and felt 50.
  double felt = 0.0;
  for (int round = 0; round < 4; ++round) {
    yield.begin(kPlunge, 100.0, felt);
    felt += 10.0;
    yield.begin(kTouch, 50.0, felt);
    felt += 50.0;
  }
  yield.begin(kTouch, 50.0, felt);  // ends the last touch
  const double plunge = yield.factor(kPlunge), touch = yield.factor(kTouch);
  EXPECT_GT(touch, 1.0);
  EXPECT_LT(plunge, 1.0);
  // Their ratio comes near the kinds' own (1 against 0.1), not all the way.
  EXPECT_GT(touch / plunge, 3.0);
  EXPECT_LT(touch / plunge, 10.0);
}

TEST(TouchYield, AKindTriedOnceIsNeitherDroppedNorTrusted) {
  TouchYield yield;
  yield.begin(kPlunge, 100.0, 0.0);
  yield.begin(kTouch, 50.0, 0.0);  // the plunge felt nothing
  yield.begin(kTouch, 50.0, 40.0);
  EXPECT_GT(yield.factor(kPlunge), 0.2);
  EXPECT_LT(yield.factor(kPlunge), 1.0);
  EXPECT_GT(yield.factor(kTouch), 1.0);
}

TEST(TouchYield, VoxelsSweptFreeAgainRevealNoLessThanNothing) {
  TouchYield yield;
  yield.begin(kTouch, 50.0, 100.0);
  yield.begin(kPlunge, 50.0, 200.0);  // the touch felt 100
  yield.begin(kTouch, 50.0, 150.0);   // the plunge swept 50 felt voxels free
  EXPECT_GT(yield.factor(kTouch), 1.0);
  EXPECT_GT(yield.factor(kPlunge), 0.0);
  EXPECT_LT(yield.factor(kPlunge), 1.0);
}

TEST(TouchYield, RejectsAnUnknownKind) {
  TouchYield yield;
  EXPECT_THROW(yield.begin(TouchYield::kKinds, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW((void)yield.factor(-1), std::invalid_argument);
}

}  // namespace
