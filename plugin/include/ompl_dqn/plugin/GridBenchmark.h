#pragma once
/// \file GridBenchmark.h
/// \brief One ompl::tools::Benchmark experiment over a set of grid queries, with a summary against the
/// grid optimum.

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "ompl_dqn/maps/OccupancyGrid.h"
#include "ompl_dqn/plugin/RunProgram.h"

namespace ompl_dqn::plugin {

/// \brief One planning query: a map, a start and a goal cell.
struct GridQuery {
  std::shared_ptr<const maps::OccupancyGrid>
      grid;           ///< The map (every query of an experiment has the same extent).
  maps::Cell start;   ///< Start cell.
  maps::Cell goal;    ///< Goal cell.
  std::string label;  ///< Shown in logs, e.g. "world 3" or "scen line 12".
  std::string
      group{};  ///< The set the query belongs to, e.g. its map family, for per-group tables ("": none).
  /// \brief The query's number in its whole map set, logged as the run property "query INTEGER", so that the
  /// logs of a map set's shards merge into one database with every query told apart (unset: its position in
  /// GridBenchmarkConfig::queries).
  std::optional<std::size_t> id{};
};

/// \brief The work of a running benchmark, after one run (GridBenchmarkConfig::onRun).
struct BenchmarkProgress {
  std::size_t runsDone{0};   ///< Runs finished, of every planner.
  std::size_t runsTotal{0};  ///< Planners x queries x runs per query.
  std::string planner;       ///< The planner of the run just finished.
  std::size_t plannerIndex{
      0};                   ///< Its position among the planners, from 0 (OMPL runs them one after another).
  std::size_t planners{0};  ///< Planners.
  std::size_t queriesDone{0};  ///< Queries this planner has finished (all their runs).
  std::size_t queries{0};      ///< Queries.
  double elapsed{0.0};         ///< Seconds since the benchmark started.
  /// \brief Seconds left at the mean pace so far (elapsed / runsDone per run left); 0 when nothing is left or
  /// done.
  double eta() const;
};

/// \brief One line, e.g. "benchmark: 250 of 1000 runs, RRTConnect (planner 1 of 4) at query 50 of 250, 10 s
/// elapsed, ETA 30 s".
std::string progressLine(const BenchmarkProgress& progress);

/// \brief A name for \p title that ompl_benchmark_statistics reads back whole: every run of characters other
/// than letters, digits and ._+- becomes one '_', none at either end ("" becomes "ompl_dqn"). The parser
/// keeps only the last word of the log's "Experiment" line, and Planner Arena quotes names in double quotes.
std::string experimentNameFor(const std::string& title);

/// \brief The version of the OMPL this was built with, "1.5.2": OMPL_VERSION of <ompl/config.h>, or, when
/// that is empty (Debian's OMPL 1.5 packages), its OMPL_MAJOR/MINOR/PATCH_VERSION.
std::string omplVersion();

/// \brief What to run.
struct GridBenchmarkConfig {
  /// \brief The experiment's name in the log and in the database: Planner Arena's "problem". It must survive
  /// ompl_benchmark_statistics (no whitespace, no double quote): experimentNameFor() makes one from a title.
  std::string experimentName{"ompl_dqn"};
  /// \brief More experiment properties, written into the log ("name TYPE" -> value, e.g. "shard INTEGER" ->
  /// "0"); they become columns of the database's experiments table. Names are snake_case: the parser joins a
  /// name's words without a separator.
  std::map<std::string, std::string> experimentProperties;
  std::vector<GridQuery> queries;     ///< The map set.
  std::vector<std::string> planners;  ///< Planner names (PlannerFactory.h), or model names below.
  /// \brief Learned planners: name -> model file. A planner named NAME is a DQNPlanner with the default
  /// safeguards, NAME_plain the same model without any (the paper's plain greedy policy).
  std::map<std::string, std::string> models;
  /// \brief Planners under another name: name -> planner type of PlannerFactory (e.g. "fast" ->
  /// "RRTConnect").
  std::map<std::string, std::string> types;
  /// \brief Parameters set on a planner after it is made: name -> (parameter -> value), as declareParam names
  /// them.
  std::map<std::string, std::map<std::string, std::string>> parameters;
  unsigned runsPerQuery{1};    ///< Runs of each planner on each query.
  double timeLimit{1.0};       ///< Seconds a run.
  double memoryLimit{4096.0};  ///< MB a run.
  std::string logFile;         ///< OMPL benchmark log to write ("" for none).
  /// \brief Seeds OMPL's random numbers (seedSampling, SamplingSeed.h) before the setup and the planners are
  /// made, so that the sampling planners repeat their runs; unset: OMPL's own (time-based) seed. Recorded as
  /// the experiment property "sampling_seed INTEGER". Planners that stop on the clock (RRT* and PRM without
  /// firstSolution) still vary with it.
  std::optional<std::uint32_t> samplingSeed;
  /// \brief Give the problem a path-length objective whose cost threshold is infinite, so that optimizing
  /// planners (RRT*, PRM, PRM*, BIT*, ...) stop at their first solution: OMPL 1.5 stops them once the best
  /// cost satisfies the objective, and the default threshold 0 never is, so otherwise every run takes the
  /// whole time limit. Recorded as the experiment property "first_solution BOOLEAN".
  bool firstSolution{false};
  /// \brief Called after every run with the work done so far (the caller decides how often to show it).
  std::function<void(const BenchmarkProgress&)> onRun;
  /// \brief Check motions exactly on the grid (GridMotionValidator). false: OMPL's default
  /// DiscreteMotionValidator, which samples segments and can slip through pinches; for comparison only.
  bool exactMotions{true};
  /// \brief Polled before every run; when it returns true the benchmark ends with BenchmarkStopped (no log).
  std::function<bool()> stop;
  /// \brief Validates; throws std::invalid_argument naming the fault.
  void validate() const;
  /// \brief The model file of a learned planner name (NAME or NAME_plain), or "" for a classical planner.
  std::string modelOf(const std::string& planner) const;
};

/// \brief Thrown by runGridBenchmark when GridBenchmarkConfig::stop asked it to end. Not a
/// std::runtime_error, which ompl::tools::Benchmark catches around its events.
class BenchmarkStopped : public std::exception {
 public:
  /// \brief What happened.
  const char* what() const noexcept override { return "benchmark: stopped on request"; }
};

/// \brief One run as this project reads it back from the benchmark.
struct RunRecord {
  std::string planner;          ///< Planner name.
  std::size_t query{0};         ///< Index into GridBenchmarkConfig::queries (not GridQuery::id).
  bool success{false};          ///< Exact, strictly correct solution of a solvable query.
  bool solved{false};           ///< OMPL's "solved" (may be approximate).
  bool strictlyCorrect{false};  ///< OMPL's "correct solution strict".
  double time{0.0};             ///< Seconds, OMPL's "time REAL": the harness's clock around the run.
  /// \brief Seconds inside the planner's own solve() ("solve time REAL", SolveTimer): without the
  /// termination-condition thread the harness starts and joins around every run.
  double solveTime{0.0};
  double length{0.0};   ///< Solution length in metres (when solved).
  double optimal{0.0};  ///< Grid-optimal length in metres (infinity when unsolvable).
  /// \brief Cells the planner expanded ("expansions INTEGER" of its PlannerData: GridAStar's search, a
  /// rollout planner's fallback search); NaN when it records none.
  double expansions{0.0};
  /// \brief Of those, the cells whose scores a rollout planner's fallback asked for ("scored expansions
  /// INTEGER"); NaN when it records none.
  double scoredExpansions{0.0};
  bool fallbackUsed{false};  ///< A rollout planner's fallback search ran ("fallback used BOOLEAN").
};

/// \brief Per-planner summary.
struct PlannerSummary {
  std::string planner;               ///< Planner name.
  std::size_t runs{0};               ///< Runs.
  std::size_t successes{0};          ///< Successful runs (RunRecord::success).
  std::size_t incorrectPaths{0};     ///< Exact solutions that OMPL did not find strictly correct.
  std::size_t falseSolutions{0};     ///< Exact solutions of queries the grid proves unsolvable.
  double medianTime{0.0};            ///< Median time over all runs, seconds (OMPL's clock).
  double medianSolveTime{0.0};       ///< Median solve time over all runs, seconds (the planner's own).
  double medianLength{0.0};          ///< Median length over successes, metres (NaN when none).
  double medianRatio{0.0};           ///< Median length / optimum over successes (NaN when none).
  double p95Ratio{0.0};              ///< 95th percentile (nearest rank) of length / optimum over successes.
  double meanExpansions{0.0};        ///< Mean RunRecord::expansions over all runs (NaN when none recorded).
  double meanScoredExpansions{0.0};  ///< Mean RunRecord::scoredExpansions over all runs (NaN when none).
  std::size_t fallbackRuns{0};       ///< Runs whose fallback search ran.
};

/// \brief Called after each run with the planner's solution path (world points; empty when unsolved).
using PathCallback = std::function<void(const std::string& planner, std::size_t query,
                                        const std::vector<maps::WorldPoint>& path)>;

/// \brief What a benchmark produced.
struct GridBenchmarkResult {
  std::vector<RunRecord> runs;            ///< Every run, in the order run.
  std::vector<PlannerSummary> summaries;  ///< One per planner, in config order.
};

/// \brief Runs the experiment: one OMPL Benchmark whose runs walk through the queries (the pre-run event
/// installs query i / runsPerQuery for run i), so that one log holds the whole map set as one experiment,
/// each run a query. Every planner runs inside a SolveTimer. Each run also records "query INTEGER"
/// (GridQuery::id), "optimal length REAL" (metres), "length ratio REAL" and "solve time REAL" (seconds inside
/// the planner's solve(), beside OMPL's "time REAL") in the log; the experiment records "queries INTEGER",
/// "runs_per_query INTEGER", "first_solution BOOLEAN", "sampling_seed INTEGER" (when seeded) and
/// experimentProperties. The log's first line carries omplVersion().
GridBenchmarkResult runGridBenchmark(const GridBenchmarkConfig& config, const PathCallback& onPath = {});

/// \brief Summaries of \p runs for \p planners (in that order).
std::vector<PlannerSummary> summarize(const std::vector<RunRecord>& runs,
                                      const std::vector<std::string>& planners);

/// \brief A Markdown table of \p summaries with a heading line \p title.
std::string summaryMarkdown(const std::string& title, const std::vector<PlannerSummary>& summaries);

/// \brief The summaries of one group of queries (GridQuery::group).
struct GroupSummary {
  std::string group;                      ///< The group's name.
  std::size_t queries{0};                 ///< Its queries.
  std::vector<PlannerSummary> summaries;  ///< One per planner, in the order given.
};

/// \brief Summaries of \p runs per group of \p queries (the queries the runs index), groups in the order of
/// their first query; queries without a group are left out.
std::vector<GroupSummary> summarizeGroups(const std::vector<RunRecord>& runs,
                                          const std::vector<GridQuery>& queries,
                                          const std::vector<std::string>& planners);

/// \brief A Markdown table, a row per group and planner: success, median and 95th-percentile length ratio to
/// the optimum, fallback runs, mean expansions and mean scored expansions, and beside them \p reference's
/// mean expansions on the same group (when \p reference is one of the planners).
std::string groupMarkdown(const std::string& title, const std::vector<GroupSummary>& groups,
                          const std::string& reference = "GridAStar");

/// \brief The 8 compass octants, counter-clockwise from east in the map's world frame (+x east, +y north):
/// E, NE, N, NW, W, SW, S, SE.
const std::array<std::string, 8>& octantNames();

/// \brief The octant of the direction \p goal - \p start: the 45-degree sector centred on one of the compass
/// directions of octantNames() (integer offsets never lie on a sector border); -1 when start == goal.
int directionOctant(const maps::Cell& start, const maps::Cell& goal);

/// \brief One planner's success per octant of the goal direction (T4 of issue 11).
struct DirectionBalance {
  std::string planner;                   ///< Planner name.
  std::array<std::size_t, 8> runs{};     ///< Runs per octant.
  std::array<std::size_t, 8> success{};  ///< Successful runs per octant.
  /// \brief Success rate (%) of each octant with runs (NaN for octants without).
  std::array<double, 8> rate() const;
  /// \brief max - min of rate() over the octants with runs, percentage points.
  double spread() const;
  /// \brief max |rate - mean| over the octants with runs, where mean is the unweighted mean of their rates.
  double maxDeviation() const;
};

/// \brief The direction balance of every planner over \p runs of \p queries.
std::vector<DirectionBalance> directionBalance(const std::vector<RunRecord>& runs,
                                               const std::vector<GridQuery>& queries,
                                               const std::vector<std::string>& planners);

/// \brief A Markdown table, a row per planner: success per octant, spread and largest deviation from the
/// mean.
std::string directionMarkdown(const std::string& title, const std::vector<DirectionBalance>& balances);

/// \brief Turns the benchmark log \p log into the SQLite database \p db with OMPL's ompl_benchmark_statistics
/// (Debian's ompl-demos), run without a shell; the database goes to a temporary file renamed into place.
/// Throws maps::FileError naming \p db and the reason: the program is not installed, the disk is full, or
/// its exit status and the last line of its stderr.
void writeBenchmarkDatabase(const std::string& log, const std::string& db);

/// \brief Throws the maps::FileError of writeBenchmarkDatabase (naming \p db) when ompl_benchmark_statistics
/// cannot be run: checked before a benchmark starts.
void requireBenchmarkStatistics(const std::string& db);

/// \brief Why a finished ompl_benchmark_statistics run failed, in one line (the reason
/// writeBenchmarkDatabase reports); "" when it succeeded.
std::string statisticsFailure(const ProgramResult& result);

}  // namespace ompl_dqn::plugin
