#include "ompl_dqn/maps/RosMap.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "ompl_dqn/maps/AtomicFile.h"
#include "ompl_dqn/maps/Errors.h"
#include "ompl_dqn/maps/FileInput.h"
#include "ompl_dqn/maps/GridLimits.h"
#include "ompl_dqn/maps/Image.h"

namespace ompl_dqn::maps {

namespace fs = std::filesystem;

namespace {

template <typename T>
T scalar(const std::string& file, const YAML::Node& root, const char* key, const char* type) {
  const YAML::Node n = root[key];
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    throw FormatError(file, static_cast<std::size_t>(n.Mark().line + 1), true,
                      std::string("'") + key + "' must be " + type);
  }
}

template <typename T>
T optionalScalar(const std::string& file, const YAML::Node& root, const char* key, const char* type,
                 T fallback) {
  return root[key] ? scalar<T>(file, root, key, type) : fallback;
}

// 'negate' as map_server writes it (0 or 1) or as Nav2's map_io also reads it, a YAML boolean (true, false);
// false when absent.
bool negateOf(const std::string& file, const YAML::Node& root) {
  const YAML::Node n = root["negate"];
  if (!n) return false;
  int number = -1;
  bool flag = false;
  if (YAML::convert<int>::decode(n, number) && (number == 0 || number == 1)) return number == 1;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, flag))
    throw FormatError(file, static_cast<std::size_t>(n.Mark().line + 1), true,
                      "'negate' must be 0, 1, true or false");
  return flag;
}

std::string shortest(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace

OccupancyGrid readRosMap(const std::string& yamlFile) {
  YAML::Node root;
  // A map_server YAML file is a few lines of metadata: anything larger than 1 MiB is not one.
  constexpr std::size_t kMaxYamlBytes = std::size_t{1} << 20;
  const std::string text = readFileHead(yamlFile, kMaxYamlBytes + 1);
  if (text.size() > kMaxYamlBytes)
    throw FormatError(yamlFile, "is larger than 1 MiB: not a map_server YAML file");
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw FormatError(yamlFile, static_cast<std::size_t>(e.mark.line + 1), true,
                      "YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) throw FormatError(yamlFile, "not a map_server YAML file (expected key: value pairs)");
  for (const char* key : {"image", "resolution", "origin"})
    if (!root[key]) throw FormatError(yamlFile, std::string("missing required key '") + key + "'");

  const auto image = scalar<std::string>(yamlFile, root, "image", "a file name");
  const auto resolution = scalar<double>(yamlFile, root, "resolution", "a number");
  checkPhysicalRange(yamlFile, resolution, {0.0, 0.0});
  const YAML::Node origin = root["origin"];
  if (!origin.IsSequence() || origin.size() != 3)
    throw FormatError(yamlFile, static_cast<std::size_t>(origin.Mark().line + 1), true,
                      "'origin' must be [x, y, yaw]");
  double o[3];
  for (std::size_t i = 0; i < 3; ++i) {
    try {
      o[i] = origin[i].as<double>();
    } catch (const YAML::Exception&) {
      throw FormatError(yamlFile, static_cast<std::size_t>(origin.Mark().line + 1), true,
                        "'origin' must hold three numbers");
    }
    if (!std::isfinite(o[i])) throw FormatError(yamlFile, "'origin' must be finite");
  }
  checkPhysicalRange(yamlFile, resolution, {o[0], o[1]});
  if (std::abs(o[2]) > 1e-12)
    throw FormatError(yamlFile, "'origin' yaw must be 0 (rotated maps are not supported)");
  const bool negate = negateOf(yamlFile, root);
  const double occTh = optionalScalar<double>(yamlFile, root, "occupied_thresh", "a number", 0.65);
  const double freeTh = optionalScalar<double>(yamlFile, root, "free_thresh", "a number", 0.196);
  const std::string mode = optionalScalar<std::string>(yamlFile, root, "mode", "a string", "trinary");
  if (!(freeTh >= 0.0 && freeTh <= occTh && occTh <= 1.0))
    throw FormatError(yamlFile, "thresholds must satisfy 0 <= free_thresh <= occupied_thresh <= 1");
  if (mode != "trinary" && mode != "scale" && mode != "raw")
    throw FormatError(yamlFile, "'mode' must be trinary, scale or raw, got " + quoteExcerpt(mode));

  fs::path imagePath(image);
  if (imagePath.is_relative()) imagePath = fs::path(yamlFile).parent_path() / imagePath;
  if (!fs::exists(imagePath))
    throw FileError(yamlFile, "names image " + quoteExcerpt(image, 200) + ", which does not exist");
  const Image img = readImage(imagePath.string());
  checkPhysicalRange(yamlFile, resolution, {o[0], o[1]}, img.width, img.height);

  OccupancyGrid grid(img.width, img.height, resolution, {o[0], o[1]});
  for (int r = 0; r < img.height; ++r)
    for (int c = 0; c < img.width; ++c) {
      const std::uint8_t* px = &img.pixels[(static_cast<std::size_t>(r) * img.width + c) * img.channels];
      double avg = 0.0;
      for (int k = 0; k < img.channels; ++k) avg += px[k];
      avg /= img.channels;
      if (negate) avg = 255.0 - avg;
      CellState s;
      if (mode == "raw") {
        s = avg > 100.0             ? CellState::Unknown
            : avg >= occTh * 100.0  ? CellState::Occupied
            : avg <= freeTh * 100.0 ? CellState::Free
                                    : CellState::Unknown;
      } else {
        // trinary, and scale whose in-between values (graded occupancy) this tri-state grid keeps as unknown
        const double occ = (255.0 - avg) / 255.0;
        s = occ > occTh ? CellState::Occupied : occ < freeTh ? CellState::Free : CellState::Unknown;
      }
      grid.set(c, img.height - 1 - r, s);
    }
  return grid;
}

void writeRosMap(const OccupancyGrid& grid, const std::string& yamlFile) {
  const fs::path yamlPath(yamlFile);
  if (yamlPath.extension() != ".yaml" && yamlPath.extension() != ".yml")
    throw InvalidArgument(yamlFile + ": a ROS map is written as BASE.yaml (with BASE.pgm beside it)");
  fs::path pgmPath = yamlPath;
  pgmPath.replace_extension(".pgm");
  writeFileAtomically(pgmPath.string(), [&](std::ostream& out) {
    out << "P5\n# written by ompl_dqn\n" << grid.width() << ' ' << grid.height() << "\n255\n";
    std::string row(static_cast<std::size_t>(grid.width()), '\0');
    for (int y = grid.height() - 1; y >= 0; --y) {
      for (int x = 0; x < grid.width(); ++x) {
        const CellState s = grid.cells()[grid.index(x, y)];
        row[x] = static_cast<char>(s == CellState::Free ? 254 : s == CellState::Occupied ? 0 : 205);
      }
      out.write(row.data(), static_cast<std::streamsize>(row.size()));
    }
  });
  writeFileAtomically(yamlFile, [&](std::ostream& out) {
    out << "image: " << pgmPath.filename().string() << "\n"
        << "resolution: " << shortest(grid.resolution()) << "\n"
        << "origin: [" << shortest(grid.origin().x) << ", " << shortest(grid.origin().y) << ", 0.0]\n"
        << "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  });
}

}  // namespace ompl_dqn::maps
