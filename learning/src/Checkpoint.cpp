#include "ompl_dqn/learning/Checkpoint.h"

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <map>
#include <sstream>

#include "BinaryIO.h"
#include "ompl_dqn/learning/TrainingOptions.h"
#include "ompl_dqn/maps/AtomicFile.h"
#include "ompl_dqn/maps/Errors.h"

namespace ompl_dqn::learning {

namespace {

constexpr char kMagic[9] = "OMPLDQNc";

bool finite(const Mlp& net) {
  for (const auto& l : net.layers())
    if (!l.w.allFinite() || !l.b.allFinite()) return false;
  return true;
}

bool finite(const Gradients& g) {
  for (const auto& l : g)
    if (!l.w.allFinite() || !l.b.allFinite()) return false;
  return true;
}

bool nonNegative(const Gradients& g) {
  for (const auto& l : g)
    if ((l.w.array() < 0.0f).any() || (l.b.array() < 0.0f).any()) return false;
  return true;
}

bool fraction(double v) { return v >= 0.0 && v <= 1.0; }
bool fractionOrUnset(double v) { return v == -1.0 || fraction(v); }

// One row as written (the struct's bytes); the bool is checked before it is copied into a bool.
EpisodeLog readRow(detail::Reader& r, int previousEpisode, int episodes) {
  unsigned char raw[sizeof(EpisodeLog)];
  r.raw(raw, sizeof raw, "log");
  const unsigned char success = raw[offsetof(EpisodeLog, success)];
  if (success > 1) r.fail("log row after episode " + std::to_string(previousEpisode) + ": bad success flag");
  EpisodeLog row;
  std::memcpy(static_cast<void*>(&row), raw, sizeof row);
  const std::string where = "log row after episode " + std::to_string(previousEpisode) + ": ";
  if (row.episode <= previousEpisode || row.episode > episodes)
    r.fail(where + "episode " + std::to_string(row.episode) + " out of order or beyond the episodes done");
  if (row.steps < 0) r.fail(where + "negative step count");
  if (!std::isfinite(row.episodeReturn)) r.fail(where + "non-finite return");
  if (!(std::isnan(row.meanLoss) || (std::isfinite(row.meanLoss) && row.meanLoss >= 0.0)))
    r.fail(where + "bad mean loss");
  if (!fraction(row.epsilon) || !fraction(row.screened))
    r.fail(where + "epsilon or screened share not in [0, 1]");
  if (!(std::isfinite(row.wallTime) && row.wallTime >= 0.0)) r.fail(where + "bad wall time");
  if (!fractionOrUnset(row.evalSuccess) || !fractionOrUnset(row.evalCollision))
    r.fail(where + "evaluation share not in [0, 1] nor -1");
  return row;
}

// The "key=value" lines of a fingerprint, in order.
std::vector<std::pair<std::string, std::string>> fingerprintLines(const std::string& fingerprint) {
  std::vector<std::pair<std::string, std::string>> out;
  std::istringstream in(fingerprint);
  for (std::string line; std::getline(in, line);) {
    const auto eq = line.find('=');
    if (eq != std::string::npos) out.emplace_back(line.substr(0, eq), line.substr(eq + 1));
  }
  return out;
}

// The command-line option a fingerprint key comes from ("learning_rate" -> "--lr").
std::string optionOf(const std::string& key) {
  static const std::map<std::string, std::string> names = [] {
    std::map<std::string, std::string> m;
    for (const TrainingOption& o : trainingOptions())
      if (!o.describedAs.empty()) m.emplace(o.describedAs, "--" + o.name);
    for (const TrainerConfig& c : {TrainerConfig{}, TrainerConfig::paper()})
      for (const TrainingOption& o : trainingOptions())
        if (o.describe)
          for (const auto& kv : o.describe(c)) m.emplace(kv.first, "--" + o.name);
    return m;
  }();
  if (const auto it = names.find(key); it != names.end()) return it->second;
  if (key.rfind("projection.", 0) == 0) return "--" + key.substr(11);
  return key;
}

// "--lr 0.001 in the checkpoint, 0.0005 now; ..." for the options whose values differ (at most 8 named).
std::string fingerprintDifferences(const std::string& saved, const std::string& now) {
  const auto a = fingerprintLines(saved), b = fingerprintLines(now);
  const std::map<std::string, std::string> was(a.begin(), a.end()), is(b.begin(), b.end());
  std::vector<std::string> keys;
  for (const auto& [k, v] : b) keys.push_back(k);
  for (const auto& [k, v] : a)
    if (!is.count(k)) keys.push_back(k);
  std::string out;
  std::size_t named = 0, differing = 0;
  for (const std::string& k : keys) {
    const auto w = was.find(k), n = is.find(k);
    if (w != was.end() && n != is.end() && w->second == n->second) continue;
    if (++differing > 8) continue;
    out += (out.empty() ? "" : "; ") + maps::escapeExcerpt(optionOf(k), 60) + " " +
           (w == was.end() ? std::string("unset") : maps::escapeExcerpt(w->second, 60)) +
           " in the checkpoint, " + (n == is.end() ? std::string("unset") : n->second) + " now";
    ++named;
  }
  if (differing > named) out += "; and " + std::to_string(differing - named) + " more";
  return out;
}

}  // namespace

std::string checkpointFingerprint(const TrainerConfig& config) {
  std::string f;
  for (const auto& [k, v] : describeConfig(config)) f += k + "=" + v + "\n";
  // The projection of the real maps (the command line's --zmin ... --inflate, outside the option table).
  const maps::OctoMapProjection& p = config.maps.projection;
  const auto shortest = [](double v) {  // the shortest text that reads back as v
    char buf[64];
    return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
  };
  return f + "projection.zmin=" + shortest(p.zmin) + "\nprojection.zmax=" + shortest(p.zmax) +
         "\nprojection.robot-height=" + shortest(p.robotHeight) +
         "\nprojection.unknown-free=" + (p.unknownAsFree ? "on" : "off") +
         "\nprojection.inflate=" + shortest(p.inflateRadius) + "\n";
}

void saveCheckpoint(const std::string& file, const std::string& fingerprint, const DqnAgent& agent,
                    const maps::Rng& rng, const TransitionStore& store, const RunProgress& p) {
  detail::Writer w;
  w.str(fingerprint);
  w.pod(static_cast<std::int32_t>(p.episode));
  w.pod(static_cast<std::int64_t>(p.environmentSteps));
  w.pod(static_cast<std::int64_t>(agent.updates()));
  w.pod(static_cast<std::int64_t>(agent.optimiser().steps()));
  w.network(agent.online());
  w.network(agent.target());
  w.gradients(agent.optimiser().firstMoments());
  w.gradients(agent.optimiser().secondMoments());
  std::ostringstream rngState;
  rngState << rng;
  w.str(rngState.str());
  w.stream([&](std::ostream& out) { store.write(out); });
  w.pod(static_cast<std::uint32_t>(p.log.size()));
  for (const EpisodeLog& r : p.log) w.pod(r);
  w.pod(p.bestEvaluation);
  w.pod(static_cast<std::int32_t>(p.bestEpisode));
  w.network(p.best);
  w.network(p.averaged);
  w.pod(p.wallTime);
  const std::string& bytes = w.finish(kMagic, kCheckpointVersion);
  maps::writeFileAtomically(
      file, [&](std::ostream& out) { out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
}

void loadCheckpoint(const std::string& file, const std::string& fingerprint, DqnAgent& agent, maps::Rng& rng,
                    TransitionStore& store, RunProgress& progress) {
  const std::string bytes = detail::readWholeFile(file);
  detail::Reader r = detail::unframe(file, bytes, kMagic, kCheckpointVersion, "checkpoint");
  if (const std::string saved = r.str("fingerprint"); saved != fingerprint)
    r.fail("was written by a run with other options: " + fingerprintDifferences(saved, fingerprint) +
           "; resume with the checkpoint's options (only --episodes may change)");
  RunProgress p;
  p.episode = r.pod<std::int32_t>("episode");
  if (p.episode < 0) r.fail("negative episode count " + std::to_string(p.episode));
  p.environmentSteps = r.pod<std::int64_t>("steps");
  const auto updates = r.pod<std::int64_t>("updates");
  const auto adamSteps = r.pod<std::int64_t>("optimiser steps");
  if (p.environmentSteps < 0 || updates < 0 || updates > p.environmentSteps || adamSteps < 0 ||
      adamSteps > updates)
    r.fail("step counts out of range (steps " + std::to_string(p.environmentSteps) + ", updates " +
           std::to_string(updates) + ", optimiser steps " + std::to_string(adamSteps) + ")");
  const auto shape = agent.online().sizes();
  Mlp online = r.network(), target = r.network();
  if (online.sizes() != shape || target.sizes() != shape) r.fail("network shape differs");
  if (!finite(online) || !finite(target)) r.fail("non-finite network weights");
  Gradients first = agent.optimiser().firstMoments(), second = agent.optimiser().secondMoments();
  r.gradients(first);
  r.gradients(second);
  if (!finite(first) || !finite(second) || !nonNegative(second)) r.fail("bad optimiser state");
  maps::Rng engine;
  std::istringstream rngState(r.str("random engine"));
  if (!(rngState >> engine)) r.fail("bad random engine state");
  try {
    r.stream([&](std::istream& in) { store.read(in); });
  } catch (const std::runtime_error& e) {
    r.fail(e.what());
  }
  const auto rows = r.pod<std::uint32_t>("log");
  if (rows > static_cast<std::uint32_t>(p.episode))
    r.fail("log holds " + std::to_string(rows) + " rows, more than the " + std::to_string(p.episode) +
           " episodes done");
  long steps = 0;
  for (std::uint32_t i = 0; i < rows; ++i) {
    p.log.push_back(readRow(r, p.log.empty() ? 0 : p.log.back().episode, p.episode));
    steps += p.log.back().steps;
  }
  if (steps != p.environmentSteps)
    r.fail("the log's steps (" + std::to_string(steps) + ") differ from the step count (" +
           std::to_string(p.environmentSteps) + ")");
  p.bestEvaluation = r.pod<double>("best evaluation");
  p.bestEpisode = r.pod<std::int32_t>("best episode");
  if (!fractionOrUnset(p.bestEvaluation) || p.bestEpisode < 0 || p.bestEpisode > p.episode)
    r.fail("best evaluation or its episode out of range");
  p.best = r.network();
  p.averaged = r.network();
  if (p.best.sizes() != shape || p.averaged.sizes() != shape) r.fail("network shape differs");
  if (!finite(p.best) || !finite(p.averaged)) r.fail("non-finite network weights");
  p.wallTime = r.pod<double>("wall time");
  if (!(std::isfinite(p.wallTime) && p.wallTime >= 0.0)) r.fail("bad wall time");
  if (r.pos() != bytes.size() - 4) r.fail("trailing data after the checkpoint");

  // The head and the residual input are the options', not the file's (the fingerprint holds them): every
  // network keeps the agent's.
  const bool dueling = agent.online().dueling();
  const int skip = agent.online().inputSkip();
  for (Mlp* net : {&online, &target, &p.best, &p.averaged}) {
    net->setDueling(dueling);
    net->setInputSkip(skip);
  }
  agent.onlineMutable() = std::move(online);
  agent.targetMutable() = std::move(target);
  agent.setUpdates(updates);
  agent.optimiser().setSteps(adamSteps);
  agent.optimiser().firstMoments() = std::move(first);
  agent.optimiser().secondMoments() = std::move(second);
  rng = engine;
  progress = std::move(p);
}

}  // namespace ompl_dqn::learning
