#pragma once
/// \file Errors.h
/// \brief The exceptions that map readers, writers and generators throw.

#include <stdexcept>
#include <string>

namespace ompl_dqn::maps {

/// \brief Base of every error raised by ompl_dqn::maps.
class MapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// \brief A file could not be opened, read or written. The message names the file and the reason.
class FileError : public MapError {
 public:
  /// \brief Error on \p file: \p reason.
  FileError(const std::string& file, const std::string& reason);
};

/// \brief A file was read but its contents are malformed.
///
/// The message has the form `FILE:LINE: what` (or `FILE: byte OFFSET: what`, or `FILE: what`
/// when no position is known).
class FormatError : public MapError {
 public:
  /// \brief No position known.
  FormatError(const std::string& file, const std::string& what);
  /// \brief Position given as a line number (1-based) when \p isLine, else as a byte offset.
  FormatError(const std::string& file, std::size_t position, bool isLine, const std::string& what);
};

/// \brief A request was made that no map can satisfy (bad option values, no solvable world found).
class InvalidArgument : public MapError {
 public:
  using MapError::MapError;
};

/// \brief \p text as a short quoted excerpt for an error message: at most \p maxChars characters of it in
/// single quotes, control and non-ASCII bytes escaped as \\xHH (and \\ and ' escaped), "..." appended when
/// cut. Every reader quotes file content through this, so no message echoes a long line, a terminal escape
/// sequence or a NUL byte.
std::string quoteExcerpt(const std::string& text, std::size_t maxChars = 40);

/// \brief quoteExcerpt() without the quotes (and with ' kept as it is), for printing stored text such as a
/// model's metadata.
std::string escapeExcerpt(const std::string& text, std::size_t maxChars);

}  // namespace ompl_dqn::maps
