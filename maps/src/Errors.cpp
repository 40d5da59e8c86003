#include "ompl_dqn/maps/Errors.h"

#include <algorithm>

namespace ompl_dqn::maps {

FileError::FileError(const std::string& file, const std::string& reason) : MapError(file + ": " + reason) {}

FormatError::FormatError(const std::string& file, const std::string& what) : MapError(file + ": " + what) {}

FormatError::FormatError(const std::string& file, std::size_t position, bool isLine, const std::string& what)
    : MapError(isLine ? file + ":" + std::to_string(position) + ": " + what
                      : file + ": byte " + std::to_string(position) + ": " + what) {}

namespace {

std::string escaped(const std::string& text, std::size_t maxChars, bool quoted) {
  static const char* kHex = "0123456789abcdef";
  std::string out;
  const std::size_t n = std::min(text.size(), maxChars);
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\\' || (quoted && c == '\'')) {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c >= 0x7f) {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  return quoted ? "'" + out + "'" + (text.size() > n ? "..." : "") : out + (text.size() > n ? "..." : "");
}

}  // namespace

std::string quoteExcerpt(const std::string& text, std::size_t maxChars) {
  return escaped(text, maxChars, true);
}

std::string escapeExcerpt(const std::string& text, std::size_t maxChars) {
  return escaped(text, maxChars, false);
}

}  // namespace ompl_dqn::maps
