// ompl_dqn: the command-line tool. Each subcommand lives in its own file.

#include <ompl/util/Console.h>

#include <cstring>
#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "Cli.h"
#include "ompl_dqn/maps/Errors.h"

namespace {

const char* kUsage =
    "usage: ompl_dqn COMMAND [OPTIONS]\n"
    "\n"
    "Commands:\n"
    "  convert     convert a map (OctoMap .bt/.ot, ROS .yaml, MovingAI .map, OMPL .txt, .pgm/.ppm/.png)\n"
    "              to ROS map_server PGM+YAML or a PNG picture\n"
    "  train       train a DQN (uniform or similarity-screened replay) on random worlds and OctoMap maps;\n"
    "              writes the model, a CSV log, checkpoints and a loss/success figure\n"
    "  plan        one query on one map with one planner (the learned DQN by default); prints status,\n"
    "              length and time, draws the path (exit 3 when no exact solution)\n"
    "  benchmark   run an OMPL benchmark of RRT, RRTConnect, PRM, RRT*, GridDijkstra, GridAStar, "
    "GridGreedy,\n"
    "              GridWindow and trained models (--model NAME=FILE) on a map set; writes the OMPL log,\n"
    "              its SQLite database, a Markdown summary and figures\n"
    "  reproduce   the paper's comparison (uniform vs screened replay, complex and simple maps) with K "
    "seeds,\n"
    "              in the paper's setting and the project's defaults; writes RESULTS.md, tables and figures\n"
    "  inspect     what a model file holds: observation, network, training options, a CRC of its weights\n"
    "  info        what a map file holds: size, resolution, origin, cell counts, the z band of an OctoMap,\n"
    "              the largest free region and free cells in cells and metres\n"
    "\n"
    "Run 'ompl_dqn COMMAND --help' for the options of a command.\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    (argc < 2 ? std::cerr : std::cout) << kUsage;
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl_dqn::cli::installOmplOutputHandler();
  try {
    if (command == "convert") return ompl_dqn::cli::convertCommand(args);
    if (command == "benchmark") return ompl_dqn::cli::benchmarkCommand(args);
    if (command == "train") return ompl_dqn::cli::trainCommand(args);
    if (command == "plan") return ompl_dqn::cli::planCommand(args);
    if (command == "reproduce") return ompl_dqn::cli::reproduceCommand(args);
    if (command == "inspect") return ompl_dqn::cli::inspectCommand(args);
    if (command == "info") return ompl_dqn::cli::infoCommand(args);
    std::cerr << "ompl_dqn: unknown command '" << command << "'\n" << kUsage;
    return 2;
  } catch (const ompl_dqn::cli::UsageError& e) {
    std::cerr << "ompl_dqn " << command << ": " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    // Every size read from a file or option is bounded; this names what was being read when one still was
    // not.
    std::string what;
    for (const std::string& a : args) what += (what.empty() ? "" : " ") + a;
    std::cerr << "ompl_dqn " << command << ": out of memory while running it on "
              << ompl_dqn::maps::quoteExcerpt(what, 200) << " (maps larger than --max-cells are refused)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "ompl_dqn " << command << ": " << e.what() << "\n";
    return 1;
  }
}
