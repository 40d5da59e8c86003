#include "Cli.h"

#include <csignal>
#include <iostream>
#include <sstream>

#include "ompl_dqn/maps/Errors.h"
#include "ompl_dqn/maps/GridLimits.h"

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

bool parse(const std::string& command, const std::string& synopsis, const po::options_description& options,
           const po::positional_options_description& positional, const std::vector<std::string>& args,
           po::variables_map& vm) {
  po::options_description all(options);
  all.add_options()("help,h", "show this help");
  try {
    po::store(po::command_line_parser(args).options(all).positional(positional).run(), vm);
    if (vm.count("help")) {
      std::cout << "usage: ompl_dqn " << command << " " << synopsis << "\n\n" << all << "\n";
      return false;
    }
    po::notify(vm);
  } catch (const po::error& e) {
    std::ostringstream usage;
    usage << e.what() << "\nusage: ompl_dqn " << command << " " << synopsis << "\n(see ompl_dqn " << command
          << " --help)";
    throw UsageError(usage.str());
  }
  return true;
}

maps::Cell parseCell(const std::string& option, const std::string& text) {
  std::istringstream s(text);
  int x, y;
  char comma;
  if (!(s >> x >> comma >> y) || comma != ',' || !(s >> std::ws).eof())
    throw UsageError("--" + option + " expects X,Y (cell column and row), got '" + text + "'");
  return {x, y};
}

std::vector<std::string> splitCommaList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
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
       "they are read (default 2^24: 4096 x 4096)"))("zmin", po::value<double>(),
                                                     "lower end of the z band, metres (default: no limit)")(
      "zmax", po::value<double>(), "upper end of the z band, metres, exclusive (default: no limit)")(
      "unknown-free", po::bool_switch(), "treat never-observed cells as free (default: obstacles)")(
      "inflate", po::value<double>()->default_value(0.0), "inflate obstacles by this robot radius, metres");
  return o;
}

maps::OctoMapProjection projectionFrom(const po::variables_map& vm) {
  maps::OctoMapProjection p;
  if (vm.count("zmin")) p.zmin = vm["zmin"].as<double>();
  if (vm.count("zmax")) p.zmax = vm["zmax"].as<double>();
  p.unknownAsFree = vm["unknown-free"].as<bool>();
  p.inflateRadius = vm["inflate"].as<double>();
  try {
    p.validate();
  } catch (const maps::InvalidArgument& e) {
    throw UsageError(std::string("--zmin/--zmax/--inflate: ") + e.what());
  }
  const long long cells = vm["max-cells"].as<long long>();
  if (cells < 1 || cells > static_cast<long long>(maps::kMaxGridCellsCeiling))
    throw UsageError("--max-cells must be in [1, " + std::to_string(maps::kMaxGridCellsCeiling) + "], got " +
                     std::to_string(cells));
  maps::setMaxGridCells(static_cast<std::size_t>(cells));
  return p;
}

}  // namespace ompl_dqn::cli
