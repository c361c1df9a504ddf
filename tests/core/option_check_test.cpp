// The option checks name the field and its range; OptionNames renames an
// error to what the user wrote, and leaves the fields it does not know.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "palpate/core/option_check.hpp"

namespace palpate::core {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(OptionCheck, EachCheckNamesTheFieldAndTheRange) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(message_of([] { require_positive(0.0, "A::x_m"); }), "A::x_m: must be > 0, got 0");
  EXPECT_EQ(message_of([&] { require_positive(inf, "A::x_m"); }), "A::x_m: must be > 0, got inf");
  EXPECT_EQ(message_of([&] { require_non_negative(nan, "A::y"); }), "A::y: must be >= 0, got nan");
  EXPECT_EQ(message_of([] { require_non_negative(-0.5, "A::y"); }), "A::y: must be >= 0, got -0.5");
  EXPECT_EQ(message_of([] { require_in_range(2.0, 0.0, 1.0, "A::z"); }), "A::z: must be in [0, 1], got 2");
  EXPECT_EQ(message_of([&] { require_in_range(nan, 0.0, 1.0, "A::z"); }), "A::z: must be in [0, 1], got nan");
  EXPECT_EQ(message_of([] { require_at_least(2, 3, "A::n"); }), "A::n: must be >= 3, got 2");
  EXPECT_EQ(message_of([&] { require_finite(-inf, "A::w"); }), "A::w: must be finite, got -inf");
  // Values in range pass, the ends included.
  EXPECT_EQ(message_of([] {
              require_positive(1e-300, "a");
              require_non_negative(0.0, "b");
              require_in_range(1.0, 0.0, 1.0, "c");
              require_at_least(3, 3, "d");
            }),
            "");
}

TEST(OptionNames, RenamesToAFlagOrAKeyWithItsLine) {
  OptionNames names;
  names.add("A::x_m", "--x");
  names.add("A::y", "sensor.y", "scene.yaml", 12);
  names.add("A::z", "z", "scene.yaml", 0);
  EXPECT_EQ(message_of([&] { names.translate([] { require_positive(-1.0, "A::x_m"); }); }),
            "--x: must be > 0, got -1");
  EXPECT_EQ(message_of([&] { names.translate([] { require_non_negative(-1.0, "A::y"); }); }),
            "scene.yaml:12: key 'sensor.y': must be >= 0, got -1");
  EXPECT_EQ(message_of([&] { names.translate([] { require_non_negative(-1.0, "A::z"); }); }),
            "scene.yaml: key 'z': must be >= 0, got -1");
  // Unknown fields pass through unchanged, still an OptionError for an outer table.
  EXPECT_THAT([&] { names.translate([] { require_positive(0.0, "B::other"); }); },
              ThrowsMessage<OptionError>(HasSubstr("B::other: must be > 0")));
  // A flag keeps the error an OptionError, so that a caller further out can rename it again.
  OptionNames outer;
  outer.add("--x", "--outer-x");
  EXPECT_EQ(message_of([&] { outer.translate([&] { names.translate([] { require_positive(0.0, "A::x_m"); }); }); }),
            "--outer-x: must be > 0, got 0");
  // translate returns what the function returns.
  EXPECT_EQ(names.translate([] { return 7; }), 7);
}

}  // namespace
}  // namespace palpate::core
