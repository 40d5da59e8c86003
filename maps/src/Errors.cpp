#include "ompl_dqn/maps/Errors.h"

namespace ompl_dqn::maps {

FileError::FileError(const std::string& file, const std::string& reason) : MapError(file + ": " + reason) {}

FormatError::FormatError(const std::string& file, const std::string& what) : MapError(file + ": " + what) {}

FormatError::FormatError(const std::string& file, std::size_t position, bool isLine, const std::string& what)
    : MapError(isLine ? file + ":" + std::to_string(position) + ": " + what
                      : file + ": byte " + std::to_string(position) + ": " + what) {}

}  // namespace ompl_dqn::maps
