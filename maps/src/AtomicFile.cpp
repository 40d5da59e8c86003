#include "ompl_dqn/maps/AtomicFile.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "ompl_dqn/maps/Errors.h"

namespace ompl_dqn::maps {

void writeFileAtomically(const std::string& file, const std::function<void(std::ostream&)>& write) {
  const std::string tmp = file + ".tmp." + std::to_string(::getpid());
  try {
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw FileError(file, std::string("cannot create temporary file: ") + std::strerror(errno));
      write(out);
      out.flush();
      if (!out) throw FileError(file, "write failed (disk full?)");
    }
    if (std::rename(tmp.c_str(), file.c_str()) != 0)
      throw FileError(file, std::string("cannot rename temporary file: ") + std::strerror(errno));
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
}

}  // namespace ompl_dqn::maps
