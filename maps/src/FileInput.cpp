#include "ompl_dqn/maps/FileInput.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "ompl_dqn/maps/Errors.h"

namespace ompl_dqn::maps {

namespace {

// Opens \p file for reading after checking that it is a regular file of at most \p maxBytes; returns its
// size. Every refusal names the true reason (a symlink loop is not "no such file").
std::string tooLarge(std::size_t maxBytes) {
  return maxBytes == kMaxInputBytes
             ? "is larger than 1 GiB"
             : "is larger than " + std::to_string(maxBytes) + " bytes, more than a map " +
                   "within the grid-size limit needs (see --max-cells)";
}

std::uintmax_t openInput(const std::string& file, std::ifstream& in, std::size_t maxBytes = kMaxInputBytes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (ec == std::errc::too_many_symbolic_link_levels)
    throw FileError(file, "cannot open for reading (a loop of symbolic links)");
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw FileError(file, "cannot open for reading (" + ec.message() + ")");
  if (!fs::exists(st)) throw FileError(file, "cannot open for reading (no such file)");
  if (fs::is_directory(st)) throw FileError(file, "is a directory, not a file");
  if (!fs::is_regular_file(st)) throw FileError(file, "is not a regular file");
  const auto size = fs::file_size(file, ec);
  if (ec) throw FileError(file, "cannot read its size (" + ec.message() + ")");
  if (size > maxBytes) throw FileError(file, tooLarge(maxBytes));
  in.open(file, std::ios::binary);
  if (!in) throw FileError(file, std::string("cannot open for reading (") + std::strerror(errno) + ")");
  return size;
}

std::string readUpTo(const std::string& file, std::ifstream& in, std::size_t n) {
  std::string bytes(n, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(n));
  if (in.bad()) throw FileError(file, "read error");
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  return bytes;
}

}  // namespace

std::string readFileBytes(const std::string& file, std::size_t maxBytes) {
  maxBytes = std::min(maxBytes, kMaxInputBytes);
  std::ifstream in;
  const auto size = openInput(file, in, maxBytes);
  std::string bytes = readUpTo(file, in, static_cast<std::size_t>(size));
  // The size was read before the file; a file that grew since is read to its end in small steps.
  for (std::string more; !(more = readUpTo(file, in, 1 << 16)).empty();) {
    bytes += more;
    if (bytes.size() > maxBytes) throw FileError(file, tooLarge(maxBytes));
  }
  return bytes;
}

std::string readFileHead(const std::string& file, std::size_t maxBytes) {
  std::ifstream in;
  const auto size = openInput(file, in);
  return readUpTo(file, in, static_cast<std::size_t>(std::min<std::uintmax_t>(size, maxBytes)));
}

std::string fileExtension(const std::string& file) {
  std::string ext = std::filesystem::path(file).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace ompl_dqn::maps
