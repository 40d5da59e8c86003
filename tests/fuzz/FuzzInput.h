#pragma once
// Shared by the fuzz targets: the readers take file names, so each input is written to a file of this
// process (in a private temporary directory) with the extension the reader expects.

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>

namespace ompl_dqn::fuzz {

/// The private directory, made once per process.
inline const std::string& fuzzDirectory() {
  static const std::string dir = [] {
    std::string pattern = "/tmp/ompl_dqn_fuzz_XXXXXX";
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("fuzz: cannot make a temporary directory");
    return pattern;
  }();
  return dir;
}

/// Writes \p size bytes at \p data to fuzzDirectory()/name and returns the path.
inline std::string writeInput(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::string path = fuzzDirectory() + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace ompl_dqn::fuzz
