#include "ompl_dqn/maps/FileInput.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <system_error>

#include "ompl_dqn/maps/Errors.h"

namespace ompl_dqn::maps {

std::string readFileBytes(const std::string& file) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (ec || !fs::exists(st)) throw FileError(file, "cannot open for reading (no such file)");
  if (fs::is_directory(st)) throw FileError(file, "is a directory, not a file");
  if (!fs::is_regular_file(st)) throw FileError(file, "is not a regular file");
  const auto size = fs::file_size(file, ec);
  if (!ec && size > kMaxInputBytes) throw FileError(file, "is larger than 1 GiB");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw FileError(file, "cannot open for reading");
  std::string bytes;
  try {
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  } catch (const std::ios_base::failure& e) {
    throw FileError(file, std::string("read error: ") + e.what());
  }
  if (in.bad()) throw FileError(file, "read error");
  return bytes;
}

}  // namespace ompl_dqn::maps
