#pragma once
// Line-oriented tokenizer shared by the text-format readers (not installed).

#include <sstream>
#include <string>
#include <vector>

#include "ompl_dqn/maps/Errors.h"
#include "ompl_dqn/maps/FileInput.h"

namespace ompl_dqn::maps::detail {

/// Reads a whole text file into lines; throws FileError when it cannot be read.
inline std::vector<std::string> readLines(const std::string& file) {
  std::istringstream in(readFileBytes(file));
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

/// Splits on blanks and tabs.
inline std::vector<std::string> splitWords(const std::string& line) {
  std::istringstream s(line);
  std::vector<std::string> words;
  std::string w;
  while (s >> w) words.push_back(w);
  return words;
}

/// Checks, on the first 4 KiB of \p file only, that its first non-blank line starts with one of \p keys:
/// a file of another format is refused before it is read whole. Throws FormatError naming \p format.
inline void checkFirstWord(const std::string& file, const std::vector<std::string>& keys,
                           const std::string& format) {
  const std::string head = readFileHead(file, 4096);
  std::istringstream in(head);
  std::string line;
  std::size_t lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    const auto words = splitWords(line);
    if (words.empty()) continue;
    for (const auto& k : keys)
      if (words[0] == k) return;
    throw FormatError(file, lineNo, true, "not " + format + ": starts with " + quoteExcerpt(line));
  }
  if (head.size() == 4096) throw FormatError(file, "not " + format + ": no line in its first 4 KiB");
  throw FormatError(file, "not " + format + ": the file is empty");
}

/// Parses a whole token as an int; throws FormatError naming \p what at \p line.
inline int parseInt(const std::string& file, std::size_t line, const std::string& token,
                    const std::string& what) {
  std::size_t used = 0;
  long v = 0;
  try {
    v = std::stol(token, &used, 10);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != token.size() || v < -2147483647L || v > 2147483647L)
    throw FormatError(file, line, true, "expected an integer for " + what + ", got " + quoteExcerpt(token));
  return static_cast<int>(v);
}

/// Parses a whole token as a finite double; throws FormatError naming \p what at \p line.
inline double parseDouble(const std::string& file, std::size_t line, const std::string& token,
                          const std::string& what) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(token, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != token.size() || !(v == v) || v == 1.0 / 0.0 || v == -1.0 / 0.0)
    throw FormatError(file, line, true, "expected a number for " + what + ", got " + quoteExcerpt(token));
  return v;
}

}  // namespace ompl_dqn::maps::detail
