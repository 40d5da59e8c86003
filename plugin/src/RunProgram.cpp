#include "ompl_dqn/plugin/RunProgram.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

extern char** environ;

namespace ompl_dqn::plugin {

namespace {

constexpr std::size_t kKeptErrorOutput = 64 * 1024;

[[noreturn]] void fail(int err, const std::string& what) {
  throw std::system_error(err, std::generic_category(), what);
}

// Closes a descriptor when the scope ends.
struct Fd {
  int fd{-1};
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

// The spawn's file actions: stdin and stdout from /dev/null, stderr into the pipe's write end.
struct FileActions {
  posix_spawn_file_actions_t actions;
  FileActions(int pipeRead, int pipeWrite) {
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, pipeWrite, STDERR_FILENO);
    posix_spawn_file_actions_addclose(&actions, pipeRead);
    posix_spawn_file_actions_addclose(&actions, pipeWrite);
  }
  ~FileActions() { posix_spawn_file_actions_destroy(&actions); }
};

std::string readAll(int fd) {
  std::string out;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(errno, "reading a program's stderr");
    }
    out.append(buffer, static_cast<std::size_t>(n));
    if (out.size() > 2 * kKeptErrorOutput) out.erase(0, out.size() - kKeptErrorOutput);
  }
  if (out.size() > kKeptErrorOutput) out.erase(0, out.size() - kKeptErrorOutput);
  return out;
}

}  // namespace

ProgramResult runProgram(const std::string& program, const std::vector<std::string>& args) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) fail(errno, "pipe");
  Fd readEnd{fds[0]}, writeEnd{fds[1]};
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  int rc = 0;
  {
    FileActions actions(readEnd.fd, writeEnd.fd);
    rc = ::posix_spawnp(&pid, program.c_str(), &actions.actions, nullptr, argv.data(), environ);
  }
  if (rc == ENOENT || rc == EACCES || rc == ENOEXEC)
    throw ProgramNotFound(program + ": " + std::strerror(rc));
  if (rc != 0) fail(rc, "starting " + program);
  ::close(writeEnd.fd);
  writeEnd.fd = -1;
  ProgramResult result;
  result.errorOutput = readAll(readEnd.fd);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) fail(errno, "waiting for " + program);
  if (WIFSIGNALED(status)) {
    result.exitCode = -1;
    result.signal = WTERMSIG(status);
  } else {
    result.exitCode = WEXITSTATUS(status);
  }
  return result;
}

std::string lastLine(const std::string& text, std::size_t maxLength) {
  std::size_t end = text.size();
  while (end > 0 && (text[end - 1] == '\n' || text[end - 1] == '\r' || text[end - 1] == ' ')) --end;
  std::size_t begin = end;
  while (begin > 0 && text[begin - 1] != '\n') --begin;
  return escapedLine(text.substr(begin, end - begin), maxLength);
}

std::string escapedLine(const std::string& text, std::size_t maxLength) {
  std::string out;
  for (const unsigned char c : text) {
    if (out.size() >= maxLength) {
      out += "...";
      break;
    }
    if (c < 0x20 || c == 0x7f) {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

}  // namespace ompl_dqn::plugin
