#include "ompl_dqn/learning/Trainer.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "BinaryIO.h"
#include "ompl_dqn/learning/NStepReturns.h"
#include "ompl_dqn/learning/Screening.h"
#include "ompl_dqn/maps/AtomicFile.h"
#include "ompl_dqn/maps/GridSearch.h"

namespace ompl_dqn::learning {

namespace fs = std::filesystem;

void TrainingMaps::validate() const {
  if (width < 3 || height < 3) throw std::invalid_argument("training world size must be at least 3 x 3");
  if (minObstacles < 0 || maxObstacles < minObstacles || maxObstacles > width * height - 2)
    throw std::invalid_argument("training obstacles: need 0 <= min <= max <= width * height - 2");
  if (pool < 0) throw std::invalid_argument("training pool must be >= 0");
  if (!(octomapShare >= 0.0 && octomapShare <= 1.0))
    throw std::invalid_argument("octomap share must be in [0, 1]");
  if (octomapShare > 0.0 && octomapFiles.empty())
    throw std::invalid_argument("octomap share > 0 needs at least one OctoMap training file");
  projection.validate();
}

void TrainerConfig::validate() const {
  if (episodes < 1) throw std::invalid_argument("episodes must be at least 1");
  if (replay != "uniform" && replay != "screened")
    throw std::invalid_argument("replay must be uniform or screened");
  screening.validate();
  if (bufferCapacity < 1) throw std::invalid_argument("buffer capacity must be at least 1");
  if (batchSize < 1) throw std::invalid_argument("batch size must be at least 1");
  if (batchSize > bufferCapacity)
    throw std::invalid_argument("batch size must not exceed the buffer capacity");
  if (updateEvery < 1) throw std::invalid_argument("update every must be at least 1 step");
  if (warmup > bufferCapacity) throw std::invalid_argument("warmup must not exceed the buffer capacity");
  if (nStep < 1 || nStep > 64) throw std::invalid_argument("n-step must be in [1, 64]");
  if (!(curriculumShare > 0.0 && curriculumShare <= 1.0))
    throw std::invalid_argument("curriculum share must be in (0, 1]");
  if (!(curriculumStart >= 1.0)) throw std::invalid_argument("curriculum start must be at least 1 cell");
  if (cornerOrientations != 1 && cornerOrientations != 4)
    throw std::invalid_argument("corner orientations must be 1 (the paper's) or 4");
  if (!(minPairDistance >= 0.0)) throw std::invalid_argument("min pair distance must be >= 0");
  if (!(weightAverage >= 0.0 && weightAverage < 1.0))
    throw std::invalid_argument("weight average tau must be in [0, 1)");
  if (!(learningRateEnd > 0.0 && learningRateEnd <= 1.0))
    throw std::invalid_argument("learning rate end fraction must be in (0, 1]");
  encoder.validate();
  agent.validate();
  epsilon.validate();
  mdp.validate();
  maps.validate();
  if (evalEvery < 0 || evalMaps < 0) throw std::invalid_argument("evaluation options must be >= 0");
  if (evalEvery > 0 && evalMaps < 1) throw std::invalid_argument("evaluation needs at least one map");
  if (evalObstacles < 0 || evalObstacles > 398)
    throw std::invalid_argument("evaluation obstacles must be in [0, 398] (0: alternately 75 and 40)");
  if (checkpointEvery < 0) throw std::invalid_argument("checkpoint every must be >= 0");
  if (output.empty()) throw std::invalid_argument("output: the model file must be named");
}

TrainerConfig TrainerConfig::paper() {
  TrainerConfig c;
  c.fixedCorners = true;
  c.cornerOrientations = 1;
  c.epsilon.safeShare = 0.0;
  c.learningRateEnd = 1.0;
  c.agent.advantageLearning = 0.0;
  c.weightAverage = 0.0;
  c.curriculum = false;
  c.mdp.progressTerm = false;
  c.agent.loss = TdLoss::Squared;
  c.agent.doubleDqn = false;
  c.hindsight = false;
  c.nStep = 1;
  return c;
}

namespace {

using Clock = std::chrono::steady_clock;
constexpr char kCheckpointMagic[9] = "OMPLDQNc";
constexpr std::uint32_t kCheckpointVersion = 2;

std::string num(double v) {
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}

}  // namespace

std::vector<std::pair<std::string, std::string>> describeConfig(const TrainerConfig& c) {
  std::string hidden, files;
  for (int h : c.agent.hidden) hidden += (hidden.empty() ? "" : ",") + std::to_string(h);
  for (const auto& f : c.maps.octomapFiles) files += (files.empty() ? "" : ",") + f;
  return {
      {"seed", std::to_string(c.seed)},
      {"replay", c.replay},
      {"screening_key", c.screening.key == ScreeningKey::Code ? "code" : "code+action"},
      {"screening_max_per_key", std::to_string(c.screening.maxPerKey)},
      {"screening_draw_budget", num(c.screening.drawBudget)},
      {"buffer", std::to_string(c.bufferCapacity)},
      {"batch", std::to_string(c.batchSize)},
      {"update_every", std::to_string(c.updateEvery)},
      {"warmup", std::to_string(c.warmup)},
      {"n_step", std::to_string(c.nStep)},
      {"hindsight", std::to_string(c.hindsight)},
      {"fixed_corners", std::to_string(c.fixedCorners)},
      {"corner_orientations", std::to_string(c.cornerOrientations)},
      {"curriculum", std::to_string(c.curriculum)},
      {"curriculum_share", num(c.curriculumShare)},
      {"curriculum_start", num(c.curriculumStart)},
      {"min_pair_distance", num(c.minPairDistance)},
      {"window_radius", std::to_string(c.encoder.radius)},
      {"visited_channel", std::to_string(c.encoder.visitedChannel)},
      {"distance_scale", num(c.encoder.distanceScale)},
      {"coarse_radius", std::to_string(c.encoder.coarseRadius)},
      {"coarse_block", std::to_string(c.encoder.coarseBlock)},
      {"hidden", hidden},
      {"learning_rate", num(c.agent.adam.learningRate)},
      {"learning_rate_end", num(c.learningRateEnd)},
      {"weight_average", num(c.weightAverage)},
      {"gamma", num(c.agent.gamma)},
      {"loss", c.agent.loss == TdLoss::Huber ? "huber" : "squared"},
      {"gradient_clip", num(c.agent.gradientClip)},
      {"target_sync", std::to_string(c.agent.targetSync)},
      {"double_dqn", std::to_string(c.agent.doubleDqn)},
      {"advantage_learning", num(c.agent.advantageLearning)},
      {"epsilon_start", num(c.epsilon.start)},
      {"epsilon_end", num(c.epsilon.end)},
      {"epsilon_decay_steps", std::to_string(c.epsilon.decaySteps)},
      {"epsilon_exponential", std::to_string(c.epsilon.exponential)},
      {"epsilon_safe_share", num(c.epsilon.safeShare)},
      {"max_steps", std::to_string(c.mdp.maxSteps)},
      {"progress_term", std::to_string(c.mdp.progressTerm)},
      {"progress_scale", num(c.mdp.progressScale)},
      {"geodesic_potential", std::to_string(c.mdp.geodesicPotential)},
      {"world", std::to_string(c.maps.width) + "x" + std::to_string(c.maps.height)},
      {"obstacles", std::to_string(c.maps.minObstacles) + "-" + std::to_string(c.maps.maxObstacles)},
      {"pool", std::to_string(c.maps.pool)},
      {"octomap_files", files},
      {"octomap_share", num(c.maps.octomapShare)},
      {"eval_every", std::to_string(c.evalEvery)},
      {"eval_maps", std::to_string(c.evalMaps)},
      {"eval_seed", std::to_string(c.evalSeed)},
      {"eval_obstacles", std::to_string(c.evalObstacles)},
  };
}

namespace {

std::string fingerprint(const TrainerConfig& c) {
  std::string f;
  for (const auto& [k, v] : describeConfig(c)) f += k + "=" + v + "\n";
  return f;
}

std::string csvHeader() {
  return "episode,steps,return,success,mean_loss,epsilon,screened_fraction,wall_time,eval_success,eval_"
         "collision\n";
}

std::string csvRow(const EpisodeLog& r) {
  std::ostringstream s;
  s << r.episode << ',' << r.steps << ',' << r.episodeReturn << ',' << (r.success ? 1 : 0) << ',';
  if (std::isfinite(r.meanLoss)) s << r.meanLoss;
  s << ',' << r.epsilon << ',' << r.screened << ',' << std::fixed << std::setprecision(3) << r.wallTime
    << ',';
  if (r.evalSuccess >= 0) s << std::setprecision(4) << r.evalSuccess;
  s << ',';
  if (r.evalCollision >= 0) s << std::setprecision(4) << r.evalCollision;
  s << '\n';
  return s.str();
}

}  // namespace

struct Trainer::State {
  TrainerConfig config;
  ObservationEncoder encoder;
  maps::Rng rng;
  DqnAgent agent;
  std::unique_ptr<Replay> replay;
  TransitionStore store;
  std::vector<maps::OccupancyGrid> pool, real;
  std::vector<maps::RandomWorld> evalWorlds;
  maps::GridSearch search;
  int episode{0};  // episodes done
  long envSteps{0};
  std::vector<EpisodeLog> log;
  double bestEval{-1.0};
  int bestEpisode{0};
  Mlp best;
  Mlp averaged;  // Polyak average of the online network (weightAverage > 0)
  double wallOffset{0.0};
  Clock::time_point started{Clock::now()};
  // per-episode accumulators
  double lossSum{0.0};
  long lossCount{0};
  std::size_t drawn{0}, dropped{0};
  std::vector<std::size_t> indices;

  explicit State(const TrainerConfig& c)
      : config((c.validate(), c)),
        encoder(c.encoder),
        rng(c.seed),
        agent(encoder.size(), c.agent, rng),
        replay(makeReplay(c.replay, c.screening)),
        store(c.bufferCapacity, encoder.size()) {}

  MdpConfig mdpConfig() const {
    MdpConfig m = config.mdp;
    m.gamma = config.agent.gamma;
    return m;
  }
  double wallTime() const {
    return wallOffset + std::chrono::duration<double>(Clock::now() - started).count();
  }
  std::string csvPath() const { return config.output + ".csv"; }
  std::string checkpointPath() const { return config.output + ".ckpt"; }
};

Trainer::Trainer(const TrainerConfig& config) : s_(std::make_unique<State>(config)) {
  State& s = *s_;
  const TrainerConfig& c = s.config;
  // Training pool: generated from its own engine, written as OctoMap .bt files and read back through the
  // same projection path that real maps take.
  if (c.maps.pool > 0) {
    const fs::path dir = c.output + ".maps";
    fs::create_directories(dir);
    maps::Rng poolRng(c.seed * 0x9E3779B97F4A7C15ull + 17);
    maps::OctoMapProjection band;
    band.zmin = 0.0;
    band.zmax = 1.0;
    for (int i = 0; i < c.maps.pool; ++i) {
      maps::RandomWorldOptions o;
      o.width = c.maps.width;
      o.height = c.maps.height;
      o.obstacles = c.maps.minObstacles + static_cast<int>(maps::uniformBelow(
                                              poolRng, c.maps.maxObstacles - c.maps.minObstacles + 1));
      const maps::RandomWorld w = maps::generateRandomWorld(o, poolRng);
      std::ostringstream name;
      name << "world_" << std::setw(5) << std::setfill('0') << i << ".bt";
      const std::string file = (dir / name.str()).string();
      maps::writeOctoMap(w.grid, file);
      s.pool.push_back(maps::readOctoMap(file, band));
    }
  }
  for (const std::string& f : c.maps.octomapFiles) s.real.push_back(maps::readOctoMap(f, c.maps.projection));
  // Evaluation: unseen solvable paper maps, half complex, half simple, from their own seed.
  maps::Rng evalRng(c.evalSeed);
  for (int i = 0; i < c.evalMaps; ++i) {
    maps::RandomWorldOptions o = i % 2 == 0 ? maps::complexWorld() : maps::simpleWorld();
    if (c.evalObstacles > 0) o.obstacles = c.evalObstacles;
    o.solvableOnly = true;
    s.evalWorlds.push_back(maps::generateRandomWorld(o, evalRng));
  }
  s.best = s.agent.online();
  s.averaged = s.agent.online();
}

Trainer::~Trainer() = default;

const std::vector<EpisodeLog>& Trainer::log() const { return s_->log; }
const DqnAgent& Trainer::agent() const { return s_->agent; }
long Trainer::environmentSteps() const { return s_->envSteps; }

Evaluation Trainer::evaluate(const DqnAgent& agent, const ObservationEncoder& encoder,
                             const std::vector<maps::RandomWorld>& worlds, const MdpConfig& mdp) {
  Evaluation e;
  if (worlds.empty()) return e;
  std::vector<float> obs(static_cast<std::size_t>(encoder.size()));
  for (const maps::RandomWorld& w : worlds) {
    GridMdp m(w.grid, w.start, w.goal, mdp);
    StepResult r;
    while (!m.done()) {
      encoder.encode(m, obs.data());
      r = m.step(agent.greedyAction(obs.data()));
    }
    e.success += r.reachedGoal;
    e.collision += r.collided;
    e.truncated += r.truncated;
  }
  const double n = static_cast<double>(worlds.size());
  e.success /= n;
  e.collision /= n;
  e.truncated /= n;
  return e;
}

void Trainer::run(const std::atomic<bool>* stop, const ProgressFn& progress) {
  State& s = *s_;
  const TrainerConfig& c = s.config;
  const MdpConfig mdpc = s.mdpConfig();
  const double gamma = c.agent.gamma;
  std::vector<float> obs(static_cast<std::size_t>(s.encoder.size())), next(obs.size());

  const auto writeCheckpoint = [&] {
    detail::Writer w;
    w.str(fingerprint(c));
    w.pod(static_cast<std::int32_t>(s.episode));
    w.pod(static_cast<std::int64_t>(s.envSteps));
    w.pod(static_cast<std::int64_t>(s.agent.updates()));
    w.pod(static_cast<std::int64_t>(s.agent.optimiser().steps()));
    w.network(s.agent.online());
    w.network(s.agent.target());
    w.gradients(s.agent.optimiser().firstMoments());
    w.gradients(s.agent.optimiser().secondMoments());
    std::ostringstream rngState;
    rngState << s.rng;
    w.str(rngState.str());
    w.stream([&](std::ostream& out) { s.store.write(out); });
    w.pod(static_cast<std::uint32_t>(s.log.size()));
    for (const EpisodeLog& r : s.log) w.pod(r);
    w.pod(s.bestEval);
    w.pod(static_cast<std::int32_t>(s.bestEpisode));
    w.network(s.best);
    w.network(s.averaged);
    w.pod(s.wallTime());
    const std::string& bytes = w.finish(kCheckpointMagic, kCheckpointVersion);
    maps::writeFileAtomically(s.checkpointPath(), [&](std::ostream& out) {
      out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    });
    std::string csv = csvHeader();
    for (const EpisodeLog& r : s.log) csv += csvRow(r);
    maps::writeFileAtomically(s.csvPath(), [&](std::ostream& out) { out << csv; });
  };

  if (s.episode == 0) maps::writeFileAtomically(s.csvPath(), [&](std::ostream& out) { out << csvHeader(); });
  std::ofstream csv(s.csvPath(), std::ios::app);

  while (s.episode < c.episodes) {
    if (stop && stop->load()) {
      writeCheckpoint();
      return;
    }
    // The map.
    const maps::OccupancyGrid* grid;
    maps::RandomWorld fresh;
    if (!s.real.empty() && maps::uniform01(s.rng) < c.maps.octomapShare) {
      grid = &s.real[maps::uniformBelow(s.rng, s.real.size())];
    } else if (!s.pool.empty()) {
      grid = &s.pool[maps::uniformBelow(s.rng, s.pool.size())];
    } else {
      maps::RandomWorldOptions o;
      o.width = c.maps.width;
      o.height = c.maps.height;
      o.obstacles = c.maps.minObstacles + static_cast<int>(maps::uniformBelow(
                                              s.rng, c.maps.maxObstacles - c.maps.minObstacles + 1));
      fresh = maps::generateRandomWorld(o, s.rng);
      grid = &fresh.grid;
    }
    // Start and goal: the paper's corners, or a reachable pair within the curriculum's distance.
    maps::Cell start{0, grid->height() - 1}, goal{grid->width() - 1, 0};
    if (c.fixedCorners && c.cornerOrientations == 4) {
      const int w = grid->width() - 1, h = grid->height() - 1;
      const maps::Cell corners[4] = {{0, h}, {w, 0}, {w, h}, {0, 0}};  // TL->BR, BR->TL, TR->BL, BL->TR
      int k = static_cast<int>(maps::uniformBelow(s.rng, 4));
      // Random worlds keep only the paper's two corners free; another blocked pair falls back to them.
      if (!grid->isFree(corners[k]) || !grid->isFree(corners[k ^ 1])) k &= 1;
      start = corners[k];
      goal = corners[k ^ 1];
    }
    bool ok = c.fixedCorners && grid->isFree(start) && grid->isFree(goal);
    if (!ok) {
      const double diag = std::hypot(grid->width(), grid->height());
      const double progress01 = std::min(1.0, s.episode / (c.curriculumShare * c.episodes));
      const double maxD = c.curriculum ? c.curriculumStart + (diag - c.curriculumStart) * progress01 : diag;
      const double minD = std::min(c.minPairDistance, maxD);
      std::vector<std::size_t> free;
      for (std::size_t i = 0; i < grid->size(); ++i)
        if (grid->cells()[i] == maps::CellState::Free) free.push_back(i);
      for (int attempt = 0; attempt < 50 && !ok && free.size() >= 2; ++attempt) {
        start = grid->cellOf(free[maps::uniformBelow(s.rng, free.size())]);
        const std::vector<double> d = s.search.distancesFrom(*grid, start);
        std::vector<std::size_t> goals;
        for (std::size_t i : free) {
          const maps::Cell g = grid->cellOf(i);
          const double e = std::hypot(double(g.x - start.x), double(g.y - start.y));
          if (std::isfinite(d[i]) && g != start && e <= maxD && e >= minD) goals.push_back(i);
        }
        if (goals.empty()) continue;
        goal = grid->cellOf(goals[maps::uniformBelow(s.rng, goals.size())]);
        ok = true;
      }
    }
    if (!ok) {  // a map without two connected free cells: count it as an empty episode
      ++s.episode;
      continue;
    }

    const double progress01 = static_cast<double>(s.episode) / std::max(1, c.episodes - 1);
    s.agent.optimiser().setLearningRate(c.agent.adam.learningRate *
                                        (1.0 - (1.0 - c.learningRateEnd) * std::min(1.0, progress01)));
    GridMdp mdp(*grid, start, goal, mdpc);
    NStepReturns nstep(c.nStep, gamma);
    std::vector<int> actions;
    EpisodeLog row;
    row.episode = s.episode + 1;
    s.lossSum = 0.0;
    s.lossCount = 0;
    s.drawn = s.dropped = 0;
    s.encoder.encode(mdp, obs.data());
    while (!mdp.done()) {
      const double eps = c.epsilon.value(s.envSteps);
      bool allowed[kActions];
      for (int m = 0; m < kActions; ++m) allowed[m] = !mdp.collides(m);
      const int a = s.agent.act(obs.data(), eps, c.epsilon.safeShare, allowed, s.rng);
      const std::uint8_t code = screeningCode(*grid, mdp.agent());
      const StepResult r = mdp.step(a);
      actions.push_back(a);
      s.encoder.encode(mdp, next.data());
      nstep.add(s.store, obs.data(), a, r.reward, code, next.data(), r.terminal, mdp.done());
      row.episodeReturn += r.reward;
      row.success = row.success || r.reachedGoal;
      ++s.envSteps;
      std::swap(obs, next);
      if (s.store.size() >= std::max(c.warmup, c.batchSize) && s.envSteps % c.updateEvery == 0) {
        const SampleStats st = s.replay->sample(s.store, c.batchSize, s.rng, s.indices);
        s.drawn += st.drawn;
        s.dropped += st.dropped;
        const UpdateStats u = s.agent.update(s.store, s.indices);
        if (!std::isfinite(u.loss))
          throw std::runtime_error("training diverged: the TD loss became " + num(u.loss) + " in episode " +
                                   std::to_string(row.episode) + " (update " +
                                   std::to_string(s.agent.updates()) + "); the last checkpoint " +
                                   s.checkpointPath() + " is intact");
        s.lossSum += u.loss;
        ++s.lossCount;
        if (c.weightAverage > 0.0) {
          const float tau = static_cast<float>(c.weightAverage);
          auto& avg = s.averaged.layers();
          const auto& cur = s.agent.online().layers();
          for (std::size_t k = 0; k < avg.size(); ++k) {
            avg[k].w += tau * (cur[k].w - avg[k].w);
            avg[k].b += tau * (cur[k].b - avg[k].b);
          }
        }
      }
    }
    // Hindsight: the same actions, replayed with the final cell as the goal.
    if (c.hindsight && !row.success && mdp.agent() != start) {
      GridMdp h(*grid, start, mdp.agent(), mdpc);
      NStepReturns hs(c.nStep, gamma);
      s.encoder.encode(h, obs.data());
      for (std::size_t k = 0; k < actions.size() && !h.done(); ++k) {
        const std::uint8_t code = screeningCode(*grid, h.agent());
        const StepResult r = h.step(actions[k]);
        s.encoder.encode(h, next.data());
        hs.add(s.store, obs.data(), actions[k], r.reward, code, next.data(), r.terminal,
               h.done() || k + 1 == actions.size());
        std::swap(obs, next);
      }
    }
    row.steps = mdp.steps();
    row.meanLoss = s.lossCount ? s.lossSum / s.lossCount : std::numeric_limits<double>::quiet_NaN();
    row.epsilon = c.epsilon.value(s.envSteps);
    row.screened = s.drawn ? static_cast<double>(s.dropped) / static_cast<double>(s.drawn) : 0.0;
    ++s.episode;
    if (c.evalEvery > 0 && (s.episode % c.evalEvery == 0 || s.episode == c.episodes)) {
      const DqnAgent averagedAgent(c.weightAverage > 0.0 ? s.averaged : s.agent.online(), c.agent);
      const DqnAgent& judged = c.weightAverage > 0.0 ? averagedAgent : s.agent;
      const Evaluation e = evaluate(judged, s.encoder, s.evalWorlds, mdpc);
      row.evalSuccess = e.success;
      row.evalCollision = e.collision;
      if (row.evalSuccess > s.bestEval) {
        s.bestEval = row.evalSuccess;
        s.bestEpisode = s.episode;
        s.best = judged.online();
      }
    }
    row.wallTime = s.wallTime();
    s.log.push_back(row);
    csv << csvRow(row) << std::flush;
    if (progress) progress(row, c);
    if (c.checkpointEvery > 0 && s.episode % c.checkpointEvery == 0) writeCheckpoint();
  }
  writeCheckpoint();
  const Mlp& final = c.evalEvery > 0 ? s.best : c.weightAverage > 0.0 ? s.averaged : s.agent.online();
  saveModel(makeModel(DqnAgent(final, c.agent), c, s.log), c.output);
}

void Trainer::resume() {
  State& s = *s_;
  const std::string file = s.checkpointPath();
  const std::string bytes = detail::readWholeFile(file);
  detail::Reader r = detail::unframe(file, bytes, kCheckpointMagic, kCheckpointVersion, "checkpoint");
  if (r.str("fingerprint") != fingerprint(s.config))
    r.fail(
        "was written by a run with other options; resume with the same options (only --episodes may change)");
  s.episode = r.pod<std::int32_t>("episode");
  s.envSteps = r.pod<std::int64_t>("steps");
  const auto updates = r.pod<std::int64_t>("updates");
  const auto adamSteps = r.pod<std::int64_t>("optimiser steps");
  Mlp online = r.network(), target = r.network();
  if (online.sizes() != s.agent.online().sizes() || target.sizes() != online.sizes())
    r.fail("network shape differs");
  s.agent.onlineMutable() = std::move(online);
  s.agent.targetMutable() = std::move(target);
  s.agent.setUpdates(updates);
  s.agent.optimiser().setSteps(adamSteps);
  r.gradients(s.agent.optimiser().firstMoments());
  r.gradients(s.agent.optimiser().secondMoments());
  std::istringstream rngState(r.str("random engine"));
  if (!(rngState >> s.rng)) r.fail("bad random engine state");
  try {
    r.stream([&](std::istream& in) { s.store.read(in); });
  } catch (const std::runtime_error& e) {
    r.fail(e.what());
  }
  const auto rows = r.pod<std::uint32_t>("log");
  s.log.resize(rows);
  for (auto& row : s.log) row = r.pod<EpisodeLog>("log");
  s.bestEval = r.pod<double>("best evaluation");
  s.bestEpisode = r.pod<std::int32_t>("best episode");
  s.best = r.network();
  s.averaged = r.network();
  if (s.averaged.sizes() != s.agent.online().sizes()) r.fail("network shape differs");
  s.wallOffset = r.pod<double>("wall time");
  s.started = Clock::now();
  std::string csv = csvHeader();
  for (const EpisodeLog& row : s.log) csv += csvRow(row);
  maps::writeFileAtomically(s.csvPath(), [&](std::ostream& out) { out << csv; });
}

Model makeModel(const DqnAgent& agent, const TrainerConfig& config, const std::vector<EpisodeLog>& log) {
  Model m;
  m.encoder = config.encoder;
  m.network = agent.online();
  for (const auto& [k, v] : describeConfig(config)) m.metadata[k] = v;
  m.metadata["episodes"] = std::to_string(log.size());
  double best = -1.0;
  int bestEpisode = 0;
  for (const EpisodeLog& r : log)
    if (r.evalSuccess > best) best = r.evalSuccess, bestEpisode = r.episode;
  if (best >= 0) {
    m.metadata["eval_success"] = num(best);
    m.metadata["eval_best_episode"] = std::to_string(bestEpisode);
  }
  if (!log.empty()) m.metadata["wall_time"] = num(log.back().wallTime);
  m.metadata["format"] = "ompl_dqn model v" + std::to_string(kModelVersion);
  return m;
}

}  // namespace ompl_dqn::learning
