#include "ompl_dqn/learning/Experiment.h"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "ompl_dqn/learning/GridSymmetry.h"
#include "ompl_dqn/learning/Policy.h"
#include "ompl_dqn/learning/WindowSearch.h"
#include "ompl_dqn/maps/GridSearch.h"

namespace ompl_dqn::learning {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

Interval meanInterval(const std::vector<double>& samples, double confidence) {
  if (!(confidence > 0.0 && confidence < 1.0)) throw std::invalid_argument("confidence must be in (0, 1)");
  std::vector<double> v;
  for (double x : samples)
    if (!std::isnan(x)) v.push_back(x);
  Interval r;
  r.n = static_cast<int>(v.size());
  if (v.empty()) return {kNaN, kNaN, kNaN, 0};
  double sum = 0.0;
  for (double x : v) sum += x;
  r.mean = sum / r.n;
  r.low = r.high = r.mean;
  if (r.n < 2) return r;
  double ss = 0.0;
  for (double x : v) ss += (x - r.mean) * (x - r.mean);
  const double sd = std::sqrt(ss / (r.n - 1));
  const boost::math::students_t t(r.n - 1);
  const double half = boost::math::quantile(boost::math::complement(t, (1.0 - confidence) / 2.0)) * sd /
                      std::sqrt(static_cast<double>(r.n));
  r.low = r.mean - half;
  r.high = r.mean + half;
  return r;
}

double PolicyOutcome::successRate() const { return maps ? static_cast<double>(successes) / maps : 0.0; }

double PolicyOutcome::medianLengthRatio() const {
  if (lengthRatios.empty()) return kNaN;
  std::vector<double> v = lengthRatios;
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
  if (v.size() % 2 == 1) return v[mid];
  const double upper = v[mid];
  return 0.5 * (upper + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid)));
}

std::vector<maps::RandomWorld> protocolMaps(int obstacles, int count, std::uint64_t seed) {
  if (count < 0) throw std::invalid_argument("protocol maps: count must be >= 0");
  maps::RandomWorldOptions o = maps::complexWorld();
  o.obstacles = obstacles;
  o.solvableOnly = true;
  maps::Rng rng(seed);
  std::vector<maps::RandomWorld> worlds;
  worlds.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) worlds.push_back(maps::generateRandomWorld(o, rng));
  return worlds;
}

RolloutOptions plainGreedy() {
  RolloutOptions o;
  o.maskInvalid = false;
  o.avoidRevisits = false;
  o.fallback = false;
  return o;
}

RolloutOptions plannerSafeguards() { return RolloutOptions{}; }

ActionScorer networkScorer(const DqnAgent& agent, const ObservationEncoder& encoder, Precision precision) {
  auto policy = std::make_shared<const Policy>(agent.online(), encoder.config(), precision);
  return [policy](const maps::OccupancyGrid& grid, maps::Cell cell, maps::Cell goal,
                  const std::vector<std::uint16_t>& visits,
                  float scores[kActions]) { policy->scores(grid, cell, goal, visits, scores); };
}

RolloutOptions TestedPolicy::with(RolloutOptions options) const {
  options.tieFrame = frame;
  return options;
}

TestedPolicy modelPolicy(const std::string& name, const DqnAgent& agent, const ObservationEncoder& encoder,
                         Precision precision) {
  TestedPolicy p{name, networkScorer(agent, encoder, precision), {}};
  if (encoder.config().canonicalFrame)
    p.frame = [&encoder](const maps::OccupancyGrid& g, maps::Cell a, maps::Cell t,
                         const std::vector<std::uint16_t>& v) { return encoder.frame(g, a, t, v); };
  return p;
}

std::vector<TestedPolicy> controlPolicies(int windowRadius) {
  return {{"GridGreedy", greedyDistanceScores, {}},
          {"GridWindow", WindowSearchScorer(windowRadius, 0.0), {}},
          {"GridWindow penalty 0.5", WindowSearchScorer(windowRadius, 0.5), {}}};
}

std::vector<maps::RandomWorld> familyTestQueries(maps::MapFamily family, int side, int count,
                                                 std::uint64_t seed) {
  if (count < 0) throw std::invalid_argument("family test queries: count must be >= 0");
  maps::Rng rng(seed + static_cast<std::uint64_t>(side) * 131 + static_cast<std::uint64_t>(family));
  maps::MapFamilyOptions o;
  o.width = o.height = side;
  std::vector<maps::RandomWorld> worlds;
  worlds.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    maps::RandomWorld w;
    w.grid = maps::generateMapFamily(family, o, rng);
    const maps::Query q = maps::drawQuery(w.grid, rng, side / 4.0);
    w.start = q.start;
    w.goal = q.goal;
    worlds.push_back(std::move(w));
  }
  return worlds;
}

double pathLength(const std::vector<maps::Cell>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const int dx = std::abs(path[i].x - path[i - 1].x), dy = std::abs(path[i].y - path[i - 1].y);
    length += dx && dy ? std::sqrt(2.0) : static_cast<double>(dx + dy);
  }
  return length;
}

PolicyOutcome evaluatePolicy(const std::vector<maps::RandomWorld>& worlds, const ActionScorer& policy,
                             const RolloutOptions& options, std::vector<std::vector<maps::Cell>>* paths) {
  PolicyOutcome out;
  maps::GridSearch search;
  if (paths) paths->clear();
  for (const maps::RandomWorld& w : worlds) {
    ++out.maps;
    RolloutResult r = rollout(w.grid, w.start, w.goal, policy, options);
    if (r.reached) {
      ++out.successes;
      const maps::SearchResult best = search.astar(w.grid, w.start, w.goal);
      if (best.solved() && best.length > 0.0) out.lengthRatios.push_back(pathLength(r.path) / best.length);
    }
    if (paths) paths->push_back(std::move(r.path));
  }
  return out;
}

int lossConvergenceEpisode(const std::vector<EpisodeLog>& log, int window, double tolerance) {
  if (window < 1 || !(tolerance > 0.0))
    throw std::invalid_argument("loss convergence: bad window or tolerance");
  // Moving average over the episodes that had updates.
  std::vector<int> episode;
  std::vector<double> loss;
  for (const EpisodeLog& r : log)
    if (std::isfinite(r.meanLoss)) episode.push_back(r.episode), loss.push_back(r.meanLoss);
  if (loss.empty()) return 0;
  const std::size_t n = loss.size(), tail = std::max<std::size_t>(1, n / 10);
  double final = 0.0;
  for (std::size_t i = n - tail; i < n; ++i) final += loss[i];
  final /= static_cast<double>(tail);
  std::vector<double> avg(n);
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sum += loss[i];
    if (i >= static_cast<std::size_t>(window)) sum -= loss[i - window];
    avg[i] = sum / static_cast<double>(std::min<std::size_t>(i + 1, window));
  }
  // Walk back from the end while the average stays inside the band.
  std::size_t first = n;
  while (first > 0 && std::abs(avg[first - 1] - final) <= tolerance * std::abs(final)) --first;
  return first < n ? episode[first] : episode.back();
}

int firstEvaluationAtLeast(const std::vector<EpisodeLog>& log, double threshold) {
  for (const EpisodeLog& r : log)
    if (r.evalSuccess >= 0.0 && r.evalSuccess >= threshold) return r.episode;
  return 0;
}

int evaluationStaysAtLeast(const std::vector<EpisodeLog>& log, double threshold) {
  int since = 0;
  for (const EpisodeLog& r : log) {
    if (r.evalSuccess < 0.0) continue;
    if (r.evalSuccess >= threshold) {
      if (since == 0) since = r.episode;
    } else {
      since = 0;
    }
  }
  return since;
}

}  // namespace ompl_dqn::learning
