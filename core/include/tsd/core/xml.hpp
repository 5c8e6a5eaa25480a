#pragma once
// Text inside SVG/XML elements and attributes.

#include <string>
#include <string_view>

namespace tsd {

/// `text` with &, <, >, " and ' escaped: safe in an XML text node or attribute value.
inline std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace tsd
