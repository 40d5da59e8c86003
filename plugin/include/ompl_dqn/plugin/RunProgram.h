#pragma once
/// \file RunProgram.h
/// \brief Running another program without a shell: an argument vector, its exit status and its stderr.

#include <stdexcept>
#include <string>
#include <vector>

namespace ompl_dqn::plugin {

/// \brief How a program ended.
struct ProgramResult {
  int exitCode{0};          ///< Its exit status, or -1 when a signal ended it.
  int signal{0};            ///< The signal that ended it (0: it exited).
  std::string errorOutput;  ///< What it wrote to stderr (at most the last 64 KiB).
  /// \brief True when it exited with status 0.
  bool succeeded() const { return signal == 0 && exitCode == 0; }
};

/// \brief The program could not be started at all (not on PATH, not executable).
class ProgramNotFound : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// \brief Runs \p program (looked up on PATH like execvp) with the arguments \p args, each passed as one
/// argument: no shell sees them, so quotes, spaces and semicolons are plain characters. Its stdin and stdout
/// are /dev/null; its stderr is captured. Waits for it. Throws ProgramNotFound when it cannot be started,
/// std::system_error on other failures of the system calls.
ProgramResult runProgram(const std::string& program, const std::vector<std::string>& args);

/// \brief \p text with control characters (newlines too) escaped as \xNN and cut to \p maxLength characters
/// ("..." marks a cut): fit for quoting in a one-line message.
std::string escapedLine(const std::string& text, std::size_t maxLength = 200);

/// \brief The last non-empty line of \p text, with control characters escaped and cut to \p maxLength
/// characters (escapedLine).
std::string lastLine(const std::string& text, std::size_t maxLength = 200);

}  // namespace ompl_dqn::plugin
