#pragma once
// Text made safe for HTML element content and attribute values, shared by
// the report page and the run view.

#include <string>

namespace palpate::experiment {

inline std::string html_text(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    switch (c) {
      case '<': escaped += "&lt;"; break;
      case '>': escaped += "&gt;"; break;
      case '&': escaped += "&amp;"; break;
      case '"': escaped += "&quot;"; break;
      default: escaped += c;
    }
  }
  return escaped;
}

}  // namespace palpate::experiment
