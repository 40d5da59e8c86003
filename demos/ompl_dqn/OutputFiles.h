#pragma once
// The output files of a command: checked before work starts, locked against a second writer, and cleared of
// the temporary files a killed run left.

#include <string>
#include <vector>

namespace ompl_dqn::cli {

/// An exclusive flock on FILE.lock, held until destruction. Throws std::runtime_error (one line, exit 1)
/// when another process holds it.
class OutputLock {
 public:
  explicit OutputLock(const std::string& file);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_{-1};
};

/// Throws std::runtime_error naming \p file when it cannot be written atomically: its directory is missing,
/// not a directory or not writable, or the file is a directory or cannot be replaced (read-only, immutable).
void checkWritable(const std::string& file);

/// Removes FILE.tmp.PID files (maps::writeFileAtomically's) whose process PID is no longer alive.
void removeStaleTemporaries(const std::string& file);

}  // namespace ompl_dqn::cli
