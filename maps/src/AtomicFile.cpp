#include "ompl_dqn/maps/AtomicFile.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "ompl_dqn/maps/Errors.h"

namespace ompl_dqn::maps {

namespace {

/// Writes \p bytes to a new \p tmp with POSIX calls, so that every failure has its errno (a full disk says
/// "No space left on device", a size limit "File too large"), and syncs it before it is renamed.
void writeAndSync(const std::string& file, const std::string& tmp, const std::string& bytes) {
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw FileError(file, std::string("cannot create temporary file: ") + std::strerror(errno));
  const auto fail = [&](const char* what) {
    const int error = errno;
    ::close(fd);
    throw FileError(file, std::string(what) + ": " + std::strerror(error));
  };
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("write failed");
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 && errno != EINVAL) fail("write failed");
  if (::close(fd) != 0) throw FileError(file, std::string("write failed: ") + std::strerror(errno));
}

}  // namespace

void writeFileAtomically(const std::string& file, const std::function<void(std::ostream&)>& write) {
  const std::string tmp = file + ".tmp." + std::to_string(::getpid());
  std::ostringstream buffer(std::ios::binary);
  write(buffer);
  if (!buffer) throw FileError(file, "the content could not be formatted");
  try {
    writeAndSync(file, tmp, buffer.str());
    if (std::rename(tmp.c_str(), file.c_str()) != 0)
      throw FileError(file, std::string("cannot rename temporary file: ") + std::strerror(errno));
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
}

}  // namespace ompl_dqn::maps
