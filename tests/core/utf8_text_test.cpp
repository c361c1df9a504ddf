// The UTF-8 check that guards the URDF reader: well-formed text passes, and
// each kind of ill-formed sequence is named with its line.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "palpate/core/input_error.hpp"
#include "palpate/core/utf8_text.hpp"

namespace palpate::core {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

std::string error_of(const std::string& text) {
  try {
    require_utf8_text(text, "robot.urdf");
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

TEST(Utf8Text, AcceptsAsciiAndEveryLengthOfSequence) {
  // ASCII, é (2 bytes), € (3), U+FEFF byte-order mark (3), 𝄞 (4), U+10FFFF.
  EXPECT_EQ(error_of("<robot name=\"caf\xC3\xA9 \xE2\x82\xAC\"/>\n\xEF\xBB\xBF\xF0\x9D\x84\x9E\xF4\x8F\xBF\xBF"), "");
  EXPECT_EQ(error_of(""), "");
}

TEST(Utf8Text, NamesTheLineOfATruncatedSequence) {
  EXPECT_THAT(error_of("<robot>\n<link/>\n<a b=\"\xE2\x82\"/>"),
              AllOf(HasSubstr("robot.urdf:3:"), HasSubstr("not valid UTF-8 at byte 22")));
  EXPECT_THAT(error_of("end\xF0\x9D\x84"), HasSubstr("not valid UTF-8 at byte 3"));  // cut at the end
}

TEST(Utf8Text, RefusesStrayOverlongSurrogateAndOutOfRangeSequences) {
  EXPECT_THAT(error_of("a\x80"), HasSubstr("not valid UTF-8"));              // continuation without a lead
  EXPECT_THAT(error_of("a\xFF" "b"), HasSubstr("not valid UTF-8"));          // never a lead byte
  EXPECT_THAT(error_of("\xC0\xAF"), HasSubstr("not valid UTF-8"));           // '/' in two bytes
  EXPECT_THAT(error_of("\xE0\x80\xAF"), HasSubstr("not valid UTF-8"));       // '/' in three bytes
  EXPECT_THAT(error_of("\xED\xA0\x80"), HasSubstr("not valid UTF-8"));       // U+D800
  EXPECT_THAT(error_of("\xF4\x90\x80\x80"), HasSubstr("not valid UTF-8"));   // U+110000
}

TEST(Utf8Text, RefusesANulByte) {
  EXPECT_THAT(error_of(std::string("<robot>\n\0</robot>", 18)), AllOf(HasSubstr("robot.urdf:2:"), HasSubstr("NUL byte")));
}

}  // namespace
}  // namespace palpate::core
