#include "Cli.h"

#include <fcntl.h>
#include <ompl/util/Console.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <system_error>
#include <type_traits>

#include "ompl_dqn/maps/Errors.h"
#include "ompl_dqn/maps/GridLimits.h"
#include "ompl_dqn/plugin/RunProgram.h"

namespace ompl_dqn::cli {

namespace {
std::atomic<bool> gStop{false};
extern "C" void onStopSignal(int) { gStop.store(true); }
}  // namespace

const std::atomic<bool>& stopRequested() { return gStop; }

void installStopHandlers() {
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
}

namespace {
class OneLineOmplOutput : public ompl::msg::OutputHandler {
 public:
  void log(const std::string& text, ompl::msg::LogLevel level, const char*, int) override {
    const char* kind = level >= ompl::msg::LOG_ERROR  ? "error"
                       : level == ompl::msg::LOG_WARN ? "warning"
                                                      : "info";
    std::cerr << "OMPL " << kind << ": " << plugin::escapedLine(text, 300) << "\n";
  }
};
}  // namespace

void installOmplOutputHandler() {
  static OneLineOmplOutput handler;
  ompl::msg::useOutputHandler(&handler);
}

bool parse(const std::string& command, const std::string& synopsis, const po::options_description& options,
           const po::positional_options_description& positional, const std::vector<std::string>& args,
           po::variables_map& vm, const std::function<void(po::variables_map&)>& afterCommandLine) {
  po::options_description all(options);
  all.add_options()("help,h", "show this help");
  try {
    po::store(po::command_line_parser(args).options(all).positional(positional).run(), vm);
    if (vm.count("help")) {
      std::cout << "usage: ompl_dqn " << command << " " << synopsis << "\n\n" << all << "\n";
      return false;
    }
    if (afterCommandLine) afterCommandLine(vm);
    po::notify(vm);
  } catch (const po::error& e) {
    std::ostringstream usage;
    usage << e.what() << "\nusage: ompl_dqn " << command << " " << synopsis << "\n(see ompl_dqn " << command
          << " --help)";
    throw UsageError(usage.str());
  }
  return true;
}

namespace {
template <class T>
std::string rangeText(T lo, T hi) {
  std::ostringstream s;
  s << std::setprecision(12) << "[" << lo << ", " << hi << "]";
  return s.str();
}
}  // namespace

template <class T>
void addRanged(po::options_description& options, const std::string& name, T lo, T hi,
               std::optional<T> byDefault, const std::string& help) {
  auto* value = po::value<T>();
  if (byDefault) {
    if constexpr (std::is_floating_point_v<T>)
      value->default_value(*byDefault, shortestDecimal(static_cast<double>(*byDefault)));
    else
      value->default_value(*byDefault);
  }
  value->notifier([name, lo, hi](const T& v) {
    if (!(lo <= v && v <= hi)) {
      std::ostringstream got;
      got << std::setprecision(12) << v;
      throw UsageError("--" + name + " must be in " + rangeText(lo, hi) + ", got " + got.str());
    }
  });
  options.add_options()(name.c_str(), value, (help + " " + rangeText(lo, hi)).c_str());
}

template void addRanged<long long>(po::options_description&, const std::string&, long long, long long,
                                   std::optional<long long>, const std::string&);
template void addRanged<double>(po::options_description&, const std::string&, double, double,
                                std::optional<double>, const std::string&);

void checkOutputFile(const std::string& label, const std::string& file) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    throw maps::FileError(file, label + ": exists and is not a regular file");
  // A probe beside the output: the directory takes new files (outputs are renamed into place).
  const std::string probe = file + ".probe." + std::to_string(::getpid());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
  if (fd < 0) throw maps::FileError(file, label + ": cannot create it: " + std::strerror(errno));
  ::close(fd);
  std::remove(probe.c_str());
}

maps::Cell parseCell(const std::string& option, const std::string& text) {
  std::istringstream s(text);
  int x, y;
  char comma;
  if (!(s >> x >> comma >> y) || comma != ',' || !(s >> std::ws).eof())
    throw UsageError("--" + option + " expects X,Y (cell column and row), got '" + text + "'");
  return {x, y};
}

std::string heightText(double v) {
  std::ostringstream out;
  out << std::setprecision(10) << v;
  return out.str();
}

std::string shortestDecimal(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string shortestNumberText(const std::string& text) {
  if (text.empty() || text.size() > 40) return text;
  double v = 0.0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v)) return text;
  const std::string shortest = shortestDecimal(v);
  return shortest.size() < text.size() ? shortest : text;
}

namespace {
maps::WorldPoint parsePoint(const std::string& option, const std::string& text) {
  std::istringstream s(text);
  double x, y;
  char comma;
  if (!(s >> x >> comma >> y) || comma != ',' || !(s >> std::ws).eof() || !std::isfinite(x) ||
      !std::isfinite(y))
    throw UsageError("--" + option + " expects X,Y (metres in the map's frame), got '" + text + "'");
  return {x, y};
}

std::string centreText(const maps::OccupancyGrid& grid, const maps::Cell& c) {
  return maps::metreText(grid, grid.cellCenter(c));
}
}  // namespace

po::options_description queryOptions() {
  po::options_description o("Query (cells or metres)");
  o.add_options()(
      "start", po::value<std::string>(),
      "start cell X,Y in the map file's own numbering (MovingAI .map/.scen and images: x = column, "
      "y = row from the top; other maps: y up from the bottom row); with --goal")(
      "goal", po::value<std::string>(), "goal cell X,Y, numbered as --start")(
      "start-m", po::value<std::string>(),
      "instead of --start: the start point X,Y in metres, the map's frame")(
      "goal-m", po::value<std::string>(), "instead of --goal: the goal point X,Y in metres");
  return o;
}

QueryOption queryFrom(const po::variables_map& vm) {
  QueryOption q;
  q.cells = vm.count("start") || vm.count("goal");
  q.metres = vm.count("start-m") || vm.count("goal-m");
  if (q.cells && q.metres)
    throw UsageError("give the query in cells (--start/--goal) or in metres (--start-m/--goal-m), not both");
  if (q.cells) {
    if (vm.count("start") != vm.count("goal")) throw UsageError("--start and --goal go together");
    q.startCell = parseCell("start", vm["start"].as<std::string>());
    q.goalCell = parseCell("goal", vm["goal"].as<std::string>());
  } else if (q.metres) {
    if (vm.count("start-m") != vm.count("goal-m")) throw UsageError("--start-m and --goal-m go together");
    q.startM = parsePoint("start-m", vm["start-m"].as<std::string>());
    q.goalM = parsePoint("goal-m", vm["goal-m"].as<std::string>());
  }
  return q;
}

std::optional<std::pair<maps::Cell, maps::Cell>> QueryOption::on(const maps::OccupancyGrid& grid,
                                                                 const maps::CellFrame& frame) const {
  if (cells) return std::make_pair(frame.toGrid(startCell), frame.toGrid(goalCell));
  if (!metres) return std::nullopt;
  const auto cellAt = [&](const char* option, const maps::WorldPoint& p) {
    const double x0 = grid.origin().x, y0 = grid.origin().y, r = grid.resolution();
    if (!(x0 <= p.x && p.x < x0 + grid.width() * r && y0 <= p.y && p.y < y0 + grid.height() * r)) {
      const maps::WorldPoint hi = grid.upperCorner();
      throw std::runtime_error("--" + std::string(option) + ": (" + shortestDecimal(p.x) + ", " +
                               shortestDecimal(p.y) + ") m is outside the map, which spans x [" +
                               maps::metreText(grid, x0) + ", " + maps::metreText(grid, hi.x) + ") m, y [" +
                               maps::metreText(grid, y0) + ", " + maps::metreText(grid, hi.y) + ") m");
    }
    return grid.worldToCell(p);
  };
  const maps::Cell start = cellAt("start-m", startM);  // the start is checked first
  return std::make_pair(start, cellAt("goal-m", goalM));
}

std::string cellText(const maps::OccupancyGrid& grid, const maps::CellFrame& frame, const maps::Cell& cell) {
  const maps::Cell f = frame.toFile(cell);
  return "(" + std::to_string(f.x) + ", " + std::to_string(f.y) + ") [cells] = " + centreText(grid, cell);
}

void checkEndpoints(const maps::OccupancyGrid& grid, const maps::CellFrame& frame, const maps::Cell& start,
                    const maps::Cell& goal, const std::string& where) {
  for (const auto& [name, c] : {std::pair<const char*, maps::Cell>{"start", start}, {"goal", goal}}) {
    const maps::Cell f = frame.toFile(c);
    std::ostringstream m;
    m << where << ": the " << name << " cell (" << f.x << ", " << f.y << ")";
    if (!grid.inBounds(c)) {
      m << " is outside the map (" << grid.width() << " x " << grid.height() << " cells, x and y from 0)";
      throw std::runtime_error(m.str());
    }
    const maps::CellState state = grid.at(c);
    if (state == maps::CellState::Free) continue;
    m << ", at " << centreText(grid, c) << ", is "
      << (state == maps::CellState::Occupied ? "occupied"
                                             : "unknown (never observed; --unknown-free treats it as free)");
    throw std::runtime_error(m.str());
  }
}

void reportProjection(const std::string& file, const maps::LoadedMap& map) {
  if (!map.band) return;
  const maps::ZBandUsed& b = *map.band;
  const auto z = [](double v) { return heightText(v); };
  std::ostringstream m;
  if (b.floorDetected)
    m << file << ": floor found at z = " << z(b.floorTop) << " m; z band [" << z(b.zmin) << ", " << z(b.zmax)
      << ") m (--zmin/--zmax to choose another)";
  else if (std::isinf(b.zmin) && std::isinf(b.zmax))
    m << file << ": no floor found; projected over the whole height (--zmin/--zmax to choose a band)";
  else
    m << file << ": z band [" << z(b.zmin) << ", " << z(b.zmax) << ") m";
  std::cerr << m.str() << "\n";
  if (b.known > 0 && static_cast<double>(b.free) < 0.05 * static_cast<double>(b.known))
    std::cerr << file << ": warning: only " << b.free << " of the " << b.known
              << " observed cells are free in this band: the floor or the ceiling may fill it (try "
                 "--zmin/--zmax)\n";
  else if (b.known == 0)
    std::cerr << file << ": warning: no observed cell in this band\n";
}

std::string lowerCase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::vector<std::string> splitCommaList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

namespace {
// \p path relative to \p base when it is absolute and lies under it; otherwise unchanged.
std::string relativeUnder(const std::string& path, const std::filesystem::path& base) {
  const std::filesystem::path p(path);
  if (!p.is_absolute() || base.empty()) return path;
  const std::filesystem::path rel = p.lexically_normal().lexically_relative(base);
  if (rel.empty() || *rel.begin() == "..") return path;
  return rel.string();
}

std::string shellQuoted(const std::string& word) {
  const bool plain = !word.empty() && std::all_of(word.begin(), word.end(), [](unsigned char c) {
    return std::isalnum(c) || std::strchr("_-+=/.,:@%", c) != nullptr;
  });
  if (plain) return word;
  std::string q = "'";
  for (char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

std::string commandLine(const std::string& command, const std::vector<std::string>& args) {
  std::error_code ec;
  const std::filesystem::path cwd = std::filesystem::current_path(ec).lexically_normal();
  std::string line = "ompl_dqn " + command;
  for (const std::string& a : args) {
    // NAME=FILE and --option=FILE: the part after the first '=' may be a path.
    const auto eq = a.find('=');
    const std::string shown = eq == std::string::npos || a.compare(0, 1, "/") == 0
                                  ? relativeUnder(a, cwd)
                                  : a.substr(0, eq + 1) + relativeUnder(a.substr(eq + 1), cwd);
    line += " " + shellQuoted(shown);
  }
  return line;
}

std::pair<std::size_t, std::size_t> parseShard(const std::string& text) {
  std::istringstream s(text);
  long i, n;
  char slash;
  if (!(s >> i >> slash >> n) || slash != '/' || !(s >> std::ws).eof() || n < 1 || i < 0 || i >= n)
    throw UsageError("--shard expects i/n with 0 <= i < n, got '" + text + "'");
  return {static_cast<std::size_t>(i), static_cast<std::size_t>(n)};
}

po::options_description projectionOptions() {
  po::options_description o("Map reading (--zmin/--zmax for .bt/.ot maps)");
  o.add_options()(
      "max-cells", po::value<long long>()->default_value(static_cast<long long>(maps::kDefaultMaxGridCells)),
      ("largest grid any map reader allocates, cells, in [1, 2^31]; larger maps are refused before "
       "they are read (default 2^24: 4096 x 4096)"))(
      "zmin", po::value<double>(),
      "lower end of the z band, metres (default: the top of the floor found in the map, or no limit when it "
      "has none)")("zmax", po::value<double>(),
                   "upper end of the z band, metres, exclusive (default: the floor's top + --robot-height)")(
      "robot-height", po::value<double>()->default_value(1.0),
      "without --zmin/--zmax: the band reaches this far above the detected floor, metres")(
      "unknown-free", po::bool_switch(), "treat never-observed cells as free (default: obstacles)")(
      "inflate", po::value<double>()->default_value(0.0), "inflate obstacles by this robot radius, metres");
  return o;
}

maps::OctoMapProjection projectionFrom(const po::variables_map& vm) {
  maps::OctoMapProjection p;
  if (vm.count("zmin")) p.zmin = vm["zmin"].as<double>();
  if (vm.count("zmax")) p.zmax = vm["zmax"].as<double>();
  p.detectFloor = !vm.count("zmin") && !vm.count("zmax");
  p.robotHeight = vm["robot-height"].as<double>();
  p.unknownAsFree = vm["unknown-free"].as<bool>();
  p.inflateRadius = vm["inflate"].as<double>();
  try {
    p.validate();
  } catch (const maps::InvalidArgument& e) {
    throw UsageError(std::string("--zmin/--zmax/--robot-height/--inflate: ") + e.what());
  }
  const long long cells = vm["max-cells"].as<long long>();
  if (cells < 1 || cells > static_cast<long long>(maps::kMaxGridCellsCeiling))
    throw UsageError("--max-cells must be in [1, " + std::to_string(maps::kMaxGridCellsCeiling) + "], got " +
                     std::to_string(cells));
  maps::setMaxGridCells(static_cast<std::size_t>(cells));
  return p;
}

}  // namespace ompl_dqn::cli
