#include "palpate/core/utf8_text.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

#include "palpate/core/input_error.hpp"

namespace palpate::core {
namespace {

bool is_continuation(unsigned char byte) { return (byte & 0xC0U) == 0x80U; }

/// The length of the well-formed sequence starting at `at`, 0 when there is none.
std::size_t sequence_length(std::string_view text, std::size_t at) {
  const auto lead = static_cast<unsigned char>(text[at]);
  if (lead < 0x80U) return 1;
  std::size_t length = 0;
  std::uint32_t code = 0;
  if ((lead & 0xE0U) == 0xC0U) {
    length = 2;
    code = lead & 0x1FU;
  } else if ((lead & 0xF0U) == 0xE0U) {
    length = 3;
    code = lead & 0x0FU;
  } else if ((lead & 0xF8U) == 0xF0U) {
    length = 4;
    code = lead & 0x07U;
  } else {
    return 0;
  }
  if (text.size() - at < length) return 0;
  for (std::size_t i = 1; i < length; ++i) {
    const auto byte = static_cast<unsigned char>(text[at + i]);
    if (!is_continuation(byte)) return 0;
    code = (code << 6U) | (byte & 0x3FU);
  }
  constexpr std::uint32_t kSmallestOfLength[] = {0, 0, 0x80, 0x800, 0x10000};
  if (code < kSmallestOfLength[length]) return 0;  // overlong
  if (code >= 0xD800U && code <= 0xDFFFU) return 0;  // a UTF-16 surrogate
  if (code > 0x10FFFFU) return 0;
  return length;
}

}  // namespace

void require_utf8_text(std::string_view text, const std::filesystem::path& source) {
  int line = 1;
  for (std::size_t at = 0; at < text.size();) {
    if (text[at] == '\0') throw InputError(source, line, "holds a NUL byte (at byte " + std::to_string(at) + "); not a text file");
    const std::size_t length = sequence_length(text, at);
    if (length == 0) throw InputError(source, line, "not valid UTF-8 at byte " + std::to_string(at));
    if (text[at] == '\n') ++line;
    at += length;
  }
}

}  // namespace palpate::core
