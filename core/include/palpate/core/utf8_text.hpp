#pragma once
// Text that claims to be UTF-8 (a URDF) checked before a parser trusts it:
// TinyXML, under both urdfdom and palpate's own URDF reading, steps by a lead
// byte's length and reads past the end of the text on a truncated sequence.

#include <filesystem>
#include <string_view>

namespace palpate::core {

/// Throws core::InputError naming `source` and the line when `text` holds a
/// NUL byte or is not well-formed UTF-8 (RFC 3629: no truncated or overlong
/// sequences, no surrogates, nothing above U+10FFFF).
void require_utf8_text(std::string_view text, const std::filesystem::path& source);

}  // namespace palpate::core
