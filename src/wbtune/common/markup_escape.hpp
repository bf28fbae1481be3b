#pragma once
// Text made safe inside HTML or XML, as element content or as a quoted attribute value: the
// five characters with a meaning there (& < > " ') become entities, everything else stays.
#include <string>
#include <string_view>

namespace wbtune {

inline std::string markup_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace wbtune
