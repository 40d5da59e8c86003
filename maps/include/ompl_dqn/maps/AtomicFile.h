#pragma once
/// \file AtomicFile.h
/// \brief Writing files so that a reader never sees a half-written one.

#include <functional>
#include <ostream>
#include <string>

namespace ompl_dqn::maps {

/// \brief Calls \p write with a binary stream, writes what it wrote to a temporary file beside \p file
/// (`FILE.tmp.PID`), syncs it, then renames it over \p file. On any failure (including an exception from
/// \p write) the temporary file is removed, \p file is left as it was, and FileError (naming \p file with
/// the system's reason: "No space left on device", "File too large", ...) or the exception propagates.
void writeFileAtomically(const std::string& file, const std::function<void(std::ostream&)>& write);

}  // namespace ompl_dqn::maps
