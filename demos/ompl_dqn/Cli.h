#pragma once
// Shared pieces of the ompl_dqn subcommands: errors with exit codes, option parsing helpers.

#include <atomic>
#include <boost/program_options.hpp>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "ompl_dqn/maps/CellFrame.h"
#include "ompl_dqn/maps/MapFile.h"
#include "ompl_dqn/maps/OccupancyGrid.h"
#include "ompl_dqn/maps/OctoMapProjection.h"

namespace ompl_dqn::cli {

namespace po = boost::program_options;

/// A bad command line: printed with the usage, exit status 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses \p args against \p options (and positional \p positional); throws UsageError on any fault.
/// Returns false when --help was given (the help has then been printed). \p afterCommandLine, when given,
/// runs after the command line is stored and before the values are checked: it may store more values, which
/// then count only where the command line gave none (an experiment file's settings).
bool parse(const std::string& command, const std::string& synopsis, const po::options_description& options,
           const po::positional_options_description& positional, const std::vector<std::string>& args,
           po::variables_map& vm, const std::function<void(po::variables_map&)>& afterCommandLine = {});

/// Adds the numeric option --\p name whose values must lie in [\p lo, \p hi]: its help ends in the range, and
/// parse() refuses a value outside it (or NaN) with a UsageError naming the option and the range. T is
/// long long or double: counts are read as signed, so "-1" is refused rather than wrapped.
template <class T>
void addRanged(po::options_description& options, const std::string& name, T lo, T hi,
               std::optional<T> byDefault, const std::string& help);

/// Checks, before the work starts, that the output \p file (given as \p label, e.g. "--png") can be created:
/// its directory exists and takes new files, and \p file is not a directory or other non-regular file. Throws
/// maps::FileError naming the file.
void checkOutputFile(const std::string& label, const std::string& file);

/// "X,Y" -> cell; throws UsageError naming \p option.
maps::Cell parseCell(const std::string& option, const std::string& text);

/// \brief The query options of plan and benchmark: --start/--goal (cells in the map file's own numbering:
/// MovingAI and images count rows from the top) and --start-m/--goal-m (metres, in the map's frame).
po::options_description queryOptions();

/// \brief The query the options give, checked for form when read: cells (in the file's numbering) or metres.
struct QueryOption {
  bool cells{false}, metres{false};    ///< Which pair was given (neither: the map's or a drawn query).
  maps::Cell startCell{}, goalCell{};  ///< --start/--goal as typed.
  maps::WorldPoint startM{}, goalM{};  ///< --start-m/--goal-m.

  /// \brief The query on \p grid as grid cells (none when no option was given). A point in metres outside
  /// the map is a std::runtime_error naming the option and the map's extent (exit 1).
  std::optional<std::pair<maps::Cell, maps::Cell>> on(const maps::OccupancyGrid& grid,
                                                      const maps::CellFrame& frame) const;
};

/// \brief Reads the query options; throws UsageError when a pair is incomplete, cells and metres are mixed,
/// or a value is not X,Y.
QueryOption queryFrom(const po::variables_map& vm);

/// \brief A grid cell as the user reads it: "(x, y) [cells] = (x, y) m", the cell in \p frame's numbering and
/// its centre in metres.
std::string cellText(const maps::OccupancyGrid& grid, const maps::CellFrame& frame, const maps::Cell& cell);

/// "a,b,,c" -> {a, b, c}: the items of a comma-separated option value, empty ones dropped.
std::vector<std::string> splitCommaList(const std::string& text);

/// \brief Throws std::runtime_error (exit 1) naming \p where, the endpoint, its cell (in \p frame's
/// numbering), its centre in metres and its state when the start or the goal is outside \p grid or not free.
void checkEndpoints(const maps::OccupancyGrid& grid, const maps::CellFrame& frame, const maps::Cell& start,
                    const maps::Cell& goal, const std::string& where);

/// \brief Prints on stderr the z band an OctoMap \p map of \p file was projected with (and whether it came
/// from a detected floor), and a warning when less than 5 % of its observed cells are free; nothing for other
/// formats.
void reportProjection(const std::string& file, const maps::LoadedMap& map);

/// \brief The shortest decimal that reads back as \p v (0.05, not 0.050000000000000003).
std::string shortestDecimal(double v);
/// \brief A height in metres (a z band's ends, a floor's top) to 10 significant digits: heights are not on
/// the grid's lattice (a typed band, a floor plus --robot-height), so maps::metreText's decimals do not fit
/// them, and their sums' binary noise (0.1 + 1.234) is not worth printing.
std::string heightText(double v);

/// \brief \p text in its shortest round-trip decimal form when it is a number written with more digits
/// than needed ("0.050000000000000003" -> "0.05"); anything else unchanged.
std::string shortestNumberText(const std::string& text);

/// \brief \p s in lower case (ASCII).
std::string lowerCase(std::string s);

/// \brief The command line "ompl_dqn COMMAND ARGS..." as a "Made by" line shows it: every absolute path that
/// lies under the working directory (an argument, or the FILE of NAME=FILE and --option=FILE) relative to it,
/// and every argument that a POSIX shell would split or expand in single quotes, so that the line reruns from
/// the working directory.
std::string commandLine(const std::string& command, const std::vector<std::string>& args);

/// "i/n" with 0 <= i < n; throws UsageError.
std::pair<std::size_t, std::size_t> parseShard(const std::string& text);

/// The map-reading options of every command that reads maps: --max-cells (the readers' one grid-size limit),
/// and the OctoMap projection (--zmin, --zmax, --unknown-free, --inflate).
po::options_description projectionOptions();
/// Reads them back and sets the readers' grid-size limit; throws UsageError on an invalid band, radius or
/// limit.
maps::OctoMapProjection projectionFrom(const po::variables_map& vm);

/// The one stop request of the process: set by SIGINT/SIGTERM once installStopHandlers() ran; long work polls
/// it.
const std::atomic<bool>& stopRequested();
/// Installs the SIGINT/SIGTERM handlers that set stopRequested().
void installStopHandlers();

/// Routes OMPL's messages (warnings and errors at the tool's log level) to stderr as one line each,
/// "OMPL warning: TEXT", without the build path and line that OMPL's default handler adds.
void installOmplOutputHandler();

/// Subcommands.
int convertCommand(const std::vector<std::string>& args);
int benchmarkCommand(const std::vector<std::string>& args);
int trainCommand(const std::vector<std::string>& args);
int planCommand(const std::vector<std::string>& args);
int reproduceCommand(const std::vector<std::string>& args);
int inspectCommand(const std::vector<std::string>& args);
int infoCommand(const std::vector<std::string>& args);

}  // namespace ompl_dqn::cli
