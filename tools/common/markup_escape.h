// EscapeMarkup: text made safe inside HTML and XML elements and quoted
// attributes (& < > " '), for the self-contained reports and JUnit files.
#pragma once

#include <string>
#include <string_view>

namespace lagr {

inline std::string EscapeMarkup(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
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

}  // namespace lagr
