#pragma once
/// \file FileInput.h
/// \brief Reading a whole input file, with one clear error for every way it can fail.

#include <cstddef>
#include <string>

namespace ompl_dqn::maps {

/// \brief Maps larger than this are refused before they are read (1 GiB).
inline constexpr std::size_t kMaxInputBytes = std::size_t{1} << 30;

/// \brief The bytes of \p file. Throws FileError naming it when it is missing, is not a regular file (a
/// directory, say), is larger than \p maxBytes (at most kMaxInputBytes), or cannot be read.
std::string readFileBytes(const std::string& file, std::size_t maxBytes = kMaxInputBytes);

/// \brief The extension of \p file with its dot, in lower case (ASCII): ".bt" for "upper.BT". Readers choose
/// a format by it, so that every reader takes a name in any case.
std::string fileExtension(const std::string& file);

/// \brief The first \p maxBytes bytes of \p file (all of it when shorter), with readFileBytes()'s checks:
/// readers check a format's magic on these before they read the whole file.
std::string readFileHead(const std::string& file, std::size_t maxBytes);

}  // namespace ompl_dqn::maps
