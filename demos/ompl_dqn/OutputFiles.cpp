#include "OutputFiles.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace ompl_dqn::cli {

namespace fs = std::filesystem;

namespace {

std::string directoryOf(const std::string& file) {
  const fs::path parent = fs::path(file).parent_path();
  return parent.empty() ? "." : parent.string();
}

[[noreturn]] void cannot(const std::string& file, const std::string& why) {
  throw std::runtime_error("cannot write " + file + ": " + why);
}

}  // namespace

OutputLock::OutputLock(const std::string& file) {
  const std::string lock = file + ".lock";
  fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) cannot(lock, std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int e = errno;
    ::close(fd_);
    if (e == EWOULDBLOCK)
      throw std::runtime_error(file + " is being written by another run (" + lock +
                               " is locked); wait for it or choose another --output");
    cannot(lock, std::strerror(e));
  }
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);
}

void checkWritable(const std::string& file) {
  const std::string dir = directoryOf(file);
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0) cannot(file, "directory " + dir + ": " + std::strerror(errno));
  if (!S_ISDIR(st.st_mode)) cannot(file, dir + " is not a directory");
  // The file is replaced by a rename from a temporary beside it: the directory must take a new file.
  if (::access(dir.c_str(), W_OK | X_OK) != 0) cannot(file, "directory " + dir + ": " + std::strerror(errno));
  if (::stat(file.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) cannot(file, "it is a directory");
    if (::access(file.c_str(), W_OK) != 0) cannot(file, std::strerror(errno));
  }
}

void removeStaleTemporaries(const std::string& file) {
  const std::string prefix = fs::path(file).filename().string() + ".tmp.";
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(directoryOf(file), ec)) {
    const std::string name = entry.path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0 || name.size() == prefix.size()) continue;
    const std::string pid = name.substr(prefix.size());
    if (pid.find_first_not_of("0123456789") != std::string::npos || pid.size() > 9) continue;
    if (::kill(static_cast<pid_t>(std::stol(pid)), 0) == 0 || errno != ESRCH)
      continue;  // alive (or not ours)
    fs::remove(entry.path(), ec);
  }
}

}  // namespace ompl_dqn::cli
