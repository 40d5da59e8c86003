#include "ompl_dqn/plugin/GridBenchmark.h"

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/config.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iomanip>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "ompl_dqn/maps/AtomicFile.h"
#include "ompl_dqn/maps/Errors.h"
#include "ompl_dqn/maps/GridSearch.h"
#include "ompl_dqn/plugin/GridSetup.h"
#include "ompl_dqn/plugin/PlannerFactory.h"
#include "ompl_dqn/plugin/SamplingSeed.h"
#include "ompl_dqn/plugin/SolveTimer.h"

namespace ompl_dqn::plugin {

namespace ob = ompl::base;
namespace ot = ompl::tools;

std::string GridBenchmarkConfig::modelOf(const std::string& planner) const {
  if (const auto it = models.find(planner); it != models.end()) return it->second;
  const std::string suffix = "_plain";
  if (planner.size() > suffix.size() &&
      planner.compare(planner.size() - suffix.size(), suffix.size(), suffix) == 0)
    if (const auto it = models.find(planner.substr(0, planner.size() - suffix.size())); it != models.end())
      return it->second;
  return {};
}

std::string experimentNameFor(const std::string& title) {
  std::string name;
  for (unsigned char c : title) {
    if (std::isalnum(c) || c == '.' || c == '_' || c == '+' || c == '-')
      name += static_cast<char>(c);
    else if (!name.empty() && name.back() != '_')
      name += '_';
  }
  while (!name.empty() && name.back() == '_') name.pop_back();
  return name.empty() ? "ompl_dqn" : name;
}

std::string omplVersion() {
  const std::string declared = OMPL_VERSION;
  if (!declared.empty()) return declared;
  return std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
         std::to_string(OMPL_PATCH_VERSION);
}

double BenchmarkProgress::eta() const {
  if (runsDone == 0 || runsDone >= runsTotal) return 0.0;
  return elapsed / static_cast<double>(runsDone) * static_cast<double>(runsTotal - runsDone);
}

std::string progressLine(const BenchmarkProgress& p) {
  const auto seconds = [](double s) { return std::to_string(std::lround(s)) + " s"; };
  std::string line = "benchmark: " + std::to_string(p.runsDone) + " of " + std::to_string(p.runsTotal) +
                     " runs, " + p.planner + " (planner " + std::to_string(p.plannerIndex + 1) + " of " +
                     std::to_string(p.planners) + ") at query " + std::to_string(p.queriesDone) + " of " +
                     std::to_string(p.queries) + ", " + seconds(p.elapsed) + " elapsed";
  if (p.runsDone < p.runsTotal) line += ", ETA " + seconds(p.eta());
  return line;
}

void GridBenchmarkConfig::validate() const {
  if (experimentName.empty() ||
      std::any_of(experimentName.begin(), experimentName.end(),
                  [](unsigned char c) { return std::isspace(c) || std::iscntrl(c) || c == '"'; }))
    throw std::invalid_argument("benchmark: the experiment name '" + experimentName +
                                "' would not survive ompl_benchmark_statistics (no spaces or double quotes; "
                                "experimentNameFor() makes one)");
  for (const auto& [key, value] : experimentProperties) {
    const auto space = key.find(' ');
    const bool snake = space != std::string::npos && space > 0 &&
                       std::all_of(key.begin(), key.begin() + static_cast<long>(space), [](unsigned char c) {
                         return std::islower(c) || std::isdigit(c) || c == '_';
                       });
    const std::string type = space == std::string::npos ? "" : key.substr(space + 1);
    if (!snake || (type != "INTEGER" && type != "REAL" && type != "BOOLEAN"))
      throw std::invalid_argument("benchmark: experiment property '" + key +
                                  "' is not 'snake_case_name INTEGER|REAL|BOOLEAN'");
    if (value.empty() || value.find_first_of("\n\r") != std::string::npos)
      throw std::invalid_argument("benchmark: experiment property '" + key + "' needs a one-line value");
  }
  if (queries.empty()) throw std::invalid_argument("benchmark: no queries");
  if (planners.empty()) throw std::invalid_argument("benchmark: no planners");
  if (runsPerQuery == 0) throw std::invalid_argument("benchmark: runs per query must be at least 1");
  if (!(timeLimit > 0.0)) throw std::invalid_argument("benchmark: time limit must be positive");
  if (!(memoryLimit > 0.0)) throw std::invalid_argument("benchmark: memory limit must be positive");
  const maps::OccupancyGrid& g0 = *queries.front().grid;
  for (const GridQuery& q : queries) {
    if (!q.grid) throw std::invalid_argument("benchmark: query without a grid");
    if (q.grid->width() != g0.width() || q.grid->height() != g0.height() ||
        q.grid->resolution() != g0.resolution() || q.grid->origin().x != g0.origin().x ||
        q.grid->origin().y != g0.origin().y)
      throw std::invalid_argument("benchmark: every map of one experiment must have the same extent");
    if (!q.grid->inBounds(q.start) || !q.grid->inBounds(q.goal))
      throw std::invalid_argument("benchmark: start or goal outside the map in query '" + q.label + "'");
  }
  const auto lower = [](std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
  };
  for (const auto& [model, file] : models)
    if (const auto planner = canonicalPlannerName(model))
      throw std::invalid_argument("benchmark: the model name '" + model + "' collides with the planner '" +
                                  *planner +
                                  "' (names are compared case-insensitively): give the model another name");
  for (std::size_t i = 0; i < planners.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (lower(planners[i]) == lower(planners[j]))
        throw std::invalid_argument("benchmark: the planner name '" + planners[i] +
                                    "' is given twice (names are compared case-insensitively)");
  for (const std::string& p : planners) {
    const auto t = types.find(p);
    const std::string& type = t == types.end() ? p : t->second;
    if (!canonicalPlannerName(type) && modelOf(p).empty())
      throw std::invalid_argument("benchmark: unknown planner '" + type + "' (known: " + knownPlannerList() +
                                  "; a learned planner is named by its model)");
  }
}

namespace {

bool flag(const ot::Benchmark::RunProperties& run, const std::string& key) {
  const auto it = run.find(key);
  return it != run.end() && (it->second == "1" || it->second == "true");
}

double real(const ot::Benchmark::RunProperties& run, const std::string& key, double fallback) {
  const auto it = run.find(key);
  if (it == run.end()) return fallback;
  try {
    return std::stod(it->second);
  } catch (const std::exception&) {
    return fallback;
  }
}

// The 95th percentile by nearest rank: the ceil(0.95 n)-th smallest value.
double percentile95(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t rank = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(v.size())));
  std::nth_element(v.begin(), v.begin() + (rank - 1), v.end());
  return v[rank - 1];
}

// A number with \p digits decimals, "–" when it is not finite.
std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "–";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

std::string percent(std::size_t part, std::size_t whole) {
  return whole ? fixed(100.0 * static_cast<double>(part) / static_cast<double>(whole), 1) + " %" : "–";
}

double mean(const std::vector<double>& v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t n = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + n, v.end());
  if (v.size() % 2 == 1) return v[n];
  const double hi = v[n];
  return (hi + *std::max_element(v.begin(), v.begin() + n)) / 2.0;
}

}  // namespace

GridBenchmarkResult runGridBenchmark(const GridBenchmarkConfig& config, const PathCallback& onPath) {
  config.validate();
  // Before the first OMPL object of the benchmark: the setup's simplifier and every sampler and planner take
  // their generators' seeds from the sequence this restarts.
  if (config.samplingSeed && !seedSampling(*config.samplingSeed))
    OMPL_WARN(
        "benchmark: OMPL's random numbers were in use before the sampling seed %u was set: the samplers "
        "and planners of this benchmark follow it, but the log's seed line keeps OMPL's first seed %lu "
        "(the seed is recorded as sampling_seed)",
        *config.samplingSeed, static_cast<unsigned long>(ompl::RNG::getSeed()));
  const GridQuery& first = config.queries.front();
  ompl::geometric::SimpleSetupPtr ss = makeGridSetup(first.grid, first.start, first.goal);
  const ob::SpaceInformationPtr si = ss->getSpaceInformation();
  auto checker = std::dynamic_pointer_cast<GridStateValidityChecker>(si->getStateValidityChecker());
  if (!config.exactMotions) si->setMotionValidator(std::make_shared<ob::DiscreteMotionValidator>(si));
  if (config.firstSolution) {
    // Every finite cost beats an infinite threshold: the first solution satisfies the objective.
    auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
    ss->setOptimizationObjective(objective);
  }

  // Grid-optimal lengths, the reference for every planner.
  std::vector<double> optimal;
  maps::GridSearch search;
  for (const GridQuery& q : config.queries) {
    const maps::SearchResult r = search.dijkstra(*q.grid, q.start, q.goal);
    optimal.push_back(r.solved() ? r.length * q.grid->resolution() : std::numeric_limits<double>::infinity());
  }

  ot::Benchmark b(*ss, config.experimentName);
  b.addExperimentParameter("queries", "INTEGER", std::to_string(config.queries.size()));
  b.addExperimentParameter("runs_per_query", "INTEGER", std::to_string(config.runsPerQuery));
  b.addExperimentParameter("first_solution", "BOOLEAN", config.firstSolution ? "1" : "0");
  if (config.samplingSeed)
    b.addExperimentParameter("sampling_seed", "INTEGER", std::to_string(*config.samplingSeed));
  for (const auto& [key, value] : config.experimentProperties) {
    const auto space = key.find(' ');
    b.addExperimentParameter(key.substr(0, space), key.substr(space + 1), value);
  }
  std::map<const ob::Planner*, std::size_t> plannerIndex;  // position in config.planners
  for (const std::string& name : config.planners) {
    const std::string model = config.modelOf(name);
    const auto type = config.types.find(name);
    ob::PlannerPtr p = !model.empty() ? makeDqnPlanner(name, model, config.models.count(name) == 0, si)
                                      : makePlanner(type == config.types.end() ? name : type->second, si);
    p->setName(name);
    if (const auto params = config.parameters.find(name); params != config.parameters.end())
      for (const auto& [key, value] : params->second)
        if (!p->params().setParam(key, value))
          throw std::invalid_argument("benchmark: planner '" + name + "' has no parameter '" + key +
                                      "' that takes '" + value + "'");
    auto timed = std::make_shared<SolveTimer>(p);
    const std::size_t index = plannerIndex.size();
    plannerIndex[timed.get()] = index;
    b.addPlanner(timed);
  }

  // Run i of every planner solves query i / runsPerQuery.
  std::map<const ob::Planner*, std::size_t> runIndex;
  std::map<const ob::Planner*, std::size_t> currentQuery;
  b.setPreRunEvent([&](const ob::PlannerPtr& planner) {
    if (config.stop && config.stop()) throw BenchmarkStopped();
    const std::size_t q = runIndex[planner.get()]++ / config.runsPerQuery;
    currentQuery[planner.get()] = q;
    const GridQuery& query = config.queries[q];
    checker->setGrid(query.grid);
    setGridStartAndGoal(*ss, query.start, query.goal);
    planner->setProblemDefinition(ss->getProblemDefinition());
    planner->clear();
  });
  const std::size_t runsTotal = config.planners.size() * config.queries.size() * config.runsPerQuery;
  std::size_t runsDone = 0;
  const auto started = std::chrono::steady_clock::now();
  b.setPostRunEvent([&](const ob::PlannerPtr& planner, ot::Benchmark::RunProperties& run) {
    const std::size_t q = currentQuery[planner.get()];
    run["query INTEGER"] = std::to_string(config.queries[q].id.value_or(q));
    run["solve time REAL"] = std::to_string(static_cast<const SolveTimer&>(*planner).lastSolveSeconds());
    run["optimal length REAL"] = std::isfinite(optimal[q]) ? std::to_string(optimal[q]) : "inf";
    const bool exact = flag(run, "solved BOOLEAN") && !flag(run, "approximate solution BOOLEAN");
    const double len = real(run, "solution length REAL", std::numeric_limits<double>::quiet_NaN());
    if (exact && std::isfinite(optimal[q]) && optimal[q] > 0.0)
      run["length ratio REAL"] = std::to_string(len / optimal[q]);
    if (onPath) {
      std::vector<maps::WorldPoint> points;
      const ob::ProblemDefinitionPtr& pdef = planner->getProblemDefinition();
      if (exact && pdef->hasSolution())
        if (auto* path = dynamic_cast<ompl::geometric::PathGeometric*>(pdef->getSolutionPath().get()))
          for (std::size_t i = 0; i < path->getStateCount(); ++i)
            points.push_back(toWorld(path->getState(i)));
      onPath(planner->getName(), q, points);
    }
    ++runsDone;
    if (config.onRun) {
      BenchmarkProgress p;
      p.runsDone = runsDone;
      p.runsTotal = runsTotal;
      p.planner = planner->getName();
      p.plannerIndex = plannerIndex.at(planner.get());
      p.planners = config.planners.size();
      p.queriesDone = runIndex[planner.get()] / config.runsPerQuery;
      p.queries = config.queries.size();
      p.elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      config.onRun(p);
    }
  });

  ot::Benchmark::Request req(config.timeLimit, config.memoryLimit,
                             static_cast<unsigned>(config.queries.size() * config.runsPerQuery), 0.05, false,
                             false, false);
  try {
    b.benchmark(req);
  } catch (const BenchmarkStopped&) {
    ompl::msg::restorePreviousOutputHandler();  // the benchmark silenced OMPL's output while it ran
    throw;
  }
  // The log goes to a temporary file renamed into place, so an interrupted run never leaves a partial one.
  // Its first line names the OMPL version; Debian's OMPL 1.5 writes an empty OMPL_VERSION there, which
  // ompl_benchmark_statistics would record as the version "OMPL version".
  if (!config.logFile.empty()) {
    std::ostringstream log;
    if (!b.saveResultsToStream(log))
      throw std::runtime_error(config.logFile + ": cannot write the benchmark log");
    std::string text = log.str();
    const std::string written = std::string("OMPL version ") + OMPL_VERSION + "\n";
    if (text.compare(0, written.size(), written) == 0)
      text.replace(0, written.size(), "OMPL version " + omplVersion() + "\n");
    maps::writeFileAtomically(config.logFile, [&](std::ostream& out) { out << text; });
  }

  GridBenchmarkResult result;
  const ot::Benchmark::CompleteExperiment& exp = b.getRecordedExperimentData();
  for (std::size_t p = 0; p < exp.planners.size(); ++p)
    for (std::size_t i = 0; i < exp.planners[p].runs.size(); ++i) {
      const ot::Benchmark::RunProperties& run = exp.planners[p].runs[i];
      RunRecord r;
      r.planner = config.planners[p];
      r.query = i / config.runsPerQuery;
      r.solved = flag(run, "solved BOOLEAN");
      const bool exact = r.solved && !flag(run, "approximate solution BOOLEAN");
      r.strictlyCorrect = flag(run, "correct solution strict BOOLEAN");
      r.time = real(run, "time REAL", config.timeLimit);
      r.solveTime = real(run, "solve time REAL", r.time);
      r.length = real(run, "solution length REAL", std::numeric_limits<double>::quiet_NaN());
      r.optimal = optimal[std::min(r.query, optimal.size() - 1)];
      r.success = exact && r.strictlyCorrect && std::isfinite(r.optimal);
      r.expansions = real(run, "expansions INTEGER", std::numeric_limits<double>::quiet_NaN());
      r.scoredExpansions = real(run, "scored expansions INTEGER", std::numeric_limits<double>::quiet_NaN());
      r.fallbackUsed = flag(run, "fallback used BOOLEAN");
      result.runs.push_back(r);
    }
  result.summaries = summarize(result.runs, config.planners);
  return result;
}

std::vector<PlannerSummary> summarize(const std::vector<RunRecord>& runs,
                                      const std::vector<std::string>& planners) {
  std::vector<PlannerSummary> out;
  for (const std::string& name : planners) {
    PlannerSummary s;
    s.planner = name;
    std::vector<double> times, solveTimes, lengths, ratios, expansions, scored;
    for (const RunRecord& r : runs) {
      if (r.planner != name) continue;
      ++s.runs;
      times.push_back(r.time);
      solveTimes.push_back(r.solveTime);
      if (std::isfinite(r.expansions)) expansions.push_back(r.expansions);
      if (std::isfinite(r.scoredExpansions)) scored.push_back(r.scoredExpansions);
      s.fallbackRuns += r.fallbackUsed;
      const bool exact = r.solved && std::isfinite(r.length);
      if (exact && !r.strictlyCorrect) ++s.incorrectPaths;
      if (exact && !std::isfinite(r.optimal)) ++s.falseSolutions;
      if (!r.success) continue;
      ++s.successes;
      lengths.push_back(r.length);
      if (std::isfinite(r.optimal) && r.optimal > 0.0) ratios.push_back(r.length / r.optimal);
    }
    s.medianTime = median(times);
    s.medianSolveTime = median(solveTimes);
    s.medianLength = median(lengths);
    s.medianRatio = median(ratios);
    s.p95Ratio = percentile95(ratios);
    s.meanExpansions = mean(expansions);
    s.meanScoredExpansions = mean(scored);
    out.push_back(s);
  }
  return out;
}

std::string summaryMarkdown(const std::string& title, const std::vector<PlannerSummary>& summaries) {
  std::ostringstream md;
  md << "### " << title << "\n\n"
     << "| planner | runs | success | median time (ms) | median solve time (ms) | median length (m) | "
        "length / optimal | 95th pct | incorrect paths | solutions of unsolvable queries |\n"
     << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const PlannerSummary& s : summaries)
    md << "| " << s.planner << " | " << s.runs << " | " << percent(s.successes, s.runs) << " | "
       << fixed(1e3 * s.medianTime, 3) << " | " << fixed(1e3 * s.medianSolveTime, 3) << " | "
       << fixed(s.medianLength, 2) << " | " << fixed(s.medianRatio, 3) << " | " << fixed(s.p95Ratio, 3)
       << " | " << s.incorrectPaths << " | " << s.falseSolutions << " |\n";
  md << "\nTime: OMPL's `time REAL`, the benchmark harness's clock around the run (it includes starting and "
        "joining the termination-condition thread); solve time: the planner's own solve() (`solve time "
        "REAL`). "
        "Success: an exact solution, accepted by OMPL's `correct solution strict` check, of a query the "
        "grid proves solvable. Length / optimal: median over successes of the solution length over the "
        "grid-optimal (8-connected, no corner cutting) length; 95th pct: its 95th percentile (nearest rank). "
        "Incorrect paths: exact solutions OMPL's strict check rejects. Solutions of unsolvable queries: "
        "paths "
        "reported where the grid proves none exists (slips through pinches).\n";
  return md.str();
}

std::vector<GroupSummary> summarizeGroups(const std::vector<RunRecord>& runs,
                                          const std::vector<GridQuery>& queries,
                                          const std::vector<std::string>& planners) {
  std::vector<GroupSummary> groups;
  for (const GridQuery& q : queries) {
    if (q.group.empty()) continue;
    const auto it =
        std::find_if(groups.begin(), groups.end(), [&](const GroupSummary& g) { return g.group == q.group; });
    if (it == groups.end())
      groups.push_back({q.group, 1, {}});
    else
      ++it->queries;
  }
  for (GroupSummary& g : groups) {
    std::vector<RunRecord> mine;
    for (const RunRecord& r : runs)
      if (r.query < queries.size() && queries[r.query].group == g.group) mine.push_back(r);
    g.summaries = summarize(mine, planners);
  }
  return groups;
}

std::string groupMarkdown(const std::string& title, const std::vector<GroupSummary>& groups,
                          const std::string& reference) {
  std::ostringstream md;
  md << "### " << title << "\n\n"
     << "| set | queries | planner | success | length / optimal | 95th pct | fallback runs | mean expansions "
        "| mean scored expansions | "
     << reference << " expansions |\n"
     << "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const GroupSummary& g : groups) {
    const auto ref = std::find_if(g.summaries.begin(), g.summaries.end(),
                                  [&](const PlannerSummary& s) { return s.planner == reference; });
    const double refExpansions = ref == g.summaries.end() ? std::nan("") : ref->meanExpansions;
    for (const PlannerSummary& s : g.summaries)
      md << "| " << g.group << " | " << g.queries << " | " << s.planner << " | "
         << percent(s.successes, s.runs) << " | " << fixed(s.medianRatio, 3) << " | " << fixed(s.p95Ratio, 3)
         << " | " << s.fallbackRuns << " | " << fixed(s.meanExpansions, 1) << " | "
         << fixed(s.meanScoredExpansions, 1) << " | " << fixed(refExpansions, 1) << " |\n";
  }
  md << "\nPer set of queries (map family): success, median and 95th-percentile (nearest rank) length over "
        "the "
        "grid optimum over successes; fallback runs: runs whose search fallback ran; mean expansions: cells "
        "expanded per run (the fallback's search for rollout planners, 0 when it did not run; the search for "
        "GridAStar and GridDijkstra); mean scored expansions: of those, the cells whose scores the fallback "
        "asked for (to order entries of equal f), beside "
     << reference << "'s on the same queries; – where a planner records none.\n";
  return md.str();
}

const std::array<std::string, 8>& octantNames() {
  static const std::array<std::string, 8> names{"E", "NE", "N", "NW", "W", "SW", "S", "SE"};
  return names;
}

int directionOctant(const maps::Cell& start, const maps::Cell& goal) {
  if (start == goal) return -1;
  const double angle =
      std::atan2(static_cast<double>(goal.y - start.y), static_cast<double>(goal.x - start.x));
  const long k = std::lround(angle / (M_PI / 4.0));
  return static_cast<int>(((k % 8) + 8) % 8);
}

std::array<double, 8> DirectionBalance::rate() const {
  std::array<double, 8> r{};
  for (std::size_t o = 0; o < 8; ++o)
    r[o] = runs[o] ? 100.0 * static_cast<double>(success[o]) / static_cast<double>(runs[o]) : std::nan("");
  return r;
}

namespace {
// The rates of the octants with runs.
std::vector<double> finiteRates(const DirectionBalance& b) {
  std::vector<double> r;
  for (double v : b.rate())
    if (std::isfinite(v)) r.push_back(v);
  return r;
}
}  // namespace

double DirectionBalance::spread() const {
  const std::vector<double> r = finiteRates(*this);
  return r.empty() ? std::nan("")
                   : *std::max_element(r.begin(), r.end()) - *std::min_element(r.begin(), r.end());
}

double DirectionBalance::maxDeviation() const {
  const std::vector<double> r = finiteRates(*this);
  if (r.empty()) return std::nan("");
  const double mean = std::accumulate(r.begin(), r.end(), 0.0) / static_cast<double>(r.size());
  double worst = 0.0;
  for (double v : r) worst = std::max(worst, std::abs(v - mean));
  return worst;
}

std::vector<DirectionBalance> directionBalance(const std::vector<RunRecord>& runs,
                                               const std::vector<GridQuery>& queries,
                                               const std::vector<std::string>& planners) {
  std::vector<DirectionBalance> out;
  for (const std::string& name : planners) {
    DirectionBalance b;
    b.planner = name;
    for (const RunRecord& r : runs) {
      if (r.planner != name || r.query >= queries.size()) continue;
      const int o = directionOctant(queries[r.query].start, queries[r.query].goal);
      if (o < 0) continue;
      ++b.runs[static_cast<std::size_t>(o)];
      b.success[static_cast<std::size_t>(o)] += r.success;
    }
    out.push_back(b);
  }
  return out;
}

std::string directionMarkdown(const std::string& title, const std::vector<DirectionBalance>& balances) {
  std::ostringstream md;
  md << "### " << title << "\n\n| planner |";
  for (const std::string& n : octantNames()) md << " " << n << " |";
  md << " spread (max - min) | max \\|octant - mean\\| |\n|---|";
  for (std::size_t o = 0; o < 8; ++o) md << "---:|";
  md << "---:|---:|\n";
  if (!balances.empty()) {
    md << "| runs |";
    for (std::size_t n : balances.front().runs) md << " " << n << " |";
    md << " | |\n";
  }
  for (const DirectionBalance& b : balances) {
    md << "| " << b.planner << " |";
    for (std::size_t o = 0; o < 8; ++o) md << " " << percent(b.success[o], b.runs[o]) << " |";
    md << " " << fixed(b.spread(), 1) << " | " << fixed(b.maxDeviation(), 1) << " |\n";
  }
  md << "\nSuccess per octant of the goal direction (goal - start; 45-degree sectors centred on the compass "
        "directions, +x east, +y north in the map's frame); spread and deviation in percentage points over "
        "the octants with runs, the mean being the unweighted mean of their rates.\n";
  return md.str();
}

std::string statisticsFailure(const ProgramResult& result) {
  if (result.succeeded()) return {};
  const std::string said = lastLine(result.errorOutput);
  const bool full = result.errorOutput.find("disk is full") != std::string::npos ||
                    result.errorOutput.find(std::strerror(ENOSPC)) != std::string::npos;
  if (full) return "disk full (ompl_benchmark_statistics: " + said + ")";
  const std::string how = result.signal != 0 ? "killed by signal " + std::to_string(result.signal)
                                             : "exit " + std::to_string(result.exitCode);
  return "ompl_benchmark_statistics failed (" + how + ")" + (said.empty() ? "" : ": " + said);
}

namespace {
ProgramResult runStatistics(const std::vector<std::string>& args, const std::string& db) {
  try {
    return runProgram("ompl_benchmark_statistics", args);
  } catch (const ProgramNotFound&) {
    throw maps::FileError(db,
                          "ompl_benchmark_statistics is not installed (it comes with Debian's ompl-demos; "
                          "scripts/install_deps.sh)");
  }
}
}  // namespace

void requireBenchmarkStatistics(const std::string& db) {
  const ProgramResult result = runStatistics({"--help"}, db);
  if (!result.succeeded()) throw maps::FileError(db, statisticsFailure(result));
}

void writeBenchmarkDatabase(const std::string& log, const std::string& db) {
  const std::string tmp = db + ".tmp." + std::to_string(::getpid());
  std::remove(tmp.c_str());
  // "--database=" and "--" keep names that start with '-' from being read as options.
  const ProgramResult result = runStatistics({"--database=" + tmp, "--", log}, db);
  if (const std::string why = statisticsFailure(result); !why.empty()) {
    std::remove(tmp.c_str());
    throw maps::FileError(db, why);
  }
  if (std::rename(tmp.c_str(), db.c_str()) != 0) {
    const int err = errno;
    std::remove(tmp.c_str());
    throw maps::FileError(db, std::string("cannot rename the database into place: ") + std::strerror(err));
  }
}

}  // namespace ompl_dqn::plugin
