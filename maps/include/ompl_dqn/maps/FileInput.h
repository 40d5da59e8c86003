#pragma once
/// \file FileInput.h
/// \brief Reading a whole input file, with one clear error for every way it can fail.

#include <string>

namespace ompl_dqn::maps {

/// \brief Maps larger than this are refused before they are read (1 GiB).
inline constexpr std::size_t kMaxInputBytes = std::size_t{1} << 30;

/// \brief The bytes of \p file. Throws FileError naming it when it is missing, is not a regular file (a
/// directory, say), is larger than kMaxInputBytes, or cannot be read.
std::string readFileBytes(const std::string& file);

}  // namespace ompl_dqn::maps
