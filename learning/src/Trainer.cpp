#include "ompl_dqn/learning/Trainer.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "Hindsight.h"
#include "PolyakAverage.h"
#include "ompl_dqn/learning/Checkpoint.h"
#include "ompl_dqn/learning/EpisodeSource.h"
#include "ompl_dqn/learning/ExactCost.h"
#include "ompl_dqn/learning/GridSymmetry.h"
#include "ompl_dqn/learning/NStepReturns.h"
#include "ompl_dqn/learning/Screening.h"

namespace ompl_dqn::learning {

namespace {

using Clock = std::chrono::steady_clock;

std::string text(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// What one episode's updates did (local to the episode).
struct UpdateTally {
  double lossSum{0.0};
  long losses{0};
  std::size_t drawn{0}, dropped{0};
};

}  // namespace

struct Trainer::State {
  TrainerConfig config;
  ObservationEncoder encoder;
  maps::Rng rng;
  DqnAgent agent;
  std::unique_ptr<Replay> replay;
  TransitionStore store;
  OptimalMoveLabels labels;
  EpisodeSource source;
  std::vector<maps::RandomWorld> evalWorlds;  // paper map set
  std::vector<ValidationQuery> validation;    // general map set: drawn from the training mixture
  FamilyColumns families;                     // the validation's success per family, by episode
  RunProgress progress;
  Clock::time_point started{Clock::now()};
  std::vector<std::size_t> indices;

  State(const TrainerConfig& c, const std::atomic<bool>* stop)
      : config((c.validate(), c)),
        encoder(c.encoder),
        rng(c.seed),
        agent(encoder.size(), c.agent, rng, encoder.config().priorOffset()),
        replay(makeReplay(c.replay, c.screening)),
        store(c.bufferCapacity, encoder.size()),
        source(config, stop),
        evalWorlds(c.maps.general() ? std::vector<maps::RandomWorld>{}
                                    : evaluationWorlds(c.evalMaps, c.evalSeed, c.evalObstacles, stop)),
        validation(source.mixture() ? validationQueries(*source.mixture(), c.evalMaps, c.evalSeed, stop)
                                    : std::vector<ValidationQuery>{}) {
    if (source.mixture()) families.families = source.mixture()->families();
    if (stop && stop->load())
      throw TrainingStopped("stopped while the training and evaluation maps were made");
    progress.best = agent.online();
    progress.averaged = agent.online();
  }

  double wallTime() const {
    return progress.wallTime + std::chrono::duration<double>(Clock::now() - started).count();
  }
  std::string csvPath() const { return config.output + ".csv"; }
  std::string checkpointPath() const { return config.output + ".ckpt"; }
};

Trainer::Trainer(const TrainerConfig& config, const std::atomic<bool>* stop)
    : s_(std::make_unique<State>(config, stop)) {}

Trainer::~Trainer() = default;

const std::vector<EpisodeLog>& Trainer::log() const { return s_->progress.log; }
const DqnAgent& Trainer::agent() const { return s_->agent; }
std::string Trainer::mapsSummary() const { return s_->source.summary(); }
long Trainer::environmentSteps() const { return s_->progress.environmentSteps; }

Evaluation Trainer::evaluate(const DqnAgent& agent, const ObservationEncoder& encoder,
                             const std::vector<maps::RandomWorld>& worlds, const MdpConfig& mdp) {
  return evaluateGreedy(agent, encoder, worlds, mdp);
}

void Trainer::run(const std::atomic<bool>* stop, const ProgressFn& progress) {
  State& s = *s_;
  const TrainerConfig& c = s.config;
  RunProgress& p = s.progress;
  if (p.episode == 0) writeCsv(s.csvPath(), p.log, s.families);
  while (p.episode < c.episodes) {
    if (stop && stop->load()) {
      writeCheckpoint();
      return writeModel(true);
    }
    // Step 2: a map, a start and a goal.
    const std::optional<EpisodeSetting> setting = s.source.next(p.episode, s.rng);
    if (!setting) {  // a map without two connected free cells: an empty episode
      ++p.episode;
      continue;
    }
    s.agent.optimiser().setLearningRate(c.learningRate(p.episode));
    // Steps 3-5: epsilon-greedy moves stored in the buffer, a (screened) batch, a TD update per k steps.
    EpisodeLog row = runEpisode(*setting);
    ++p.episode;
    // Step 6: the greedy network on unseen maps; the best one is kept.
    if (c.evalEvery > 0 && (p.episode % c.evalEvery == 0 || p.episode == c.episodes)) evaluate(row);
    row.wallTime = s.wallTime();
    p.log.push_back(row);
    if (progress) progress(row, c);
    if (c.checkpointEvery > 0 && p.episode % c.checkpointEvery == 0) writeCheckpoint();
  }
  writeCheckpoint();
  writeModel(false);
}

void Trainer::writeModel(bool interrupted) {
  State& s = *s_;
  const TrainerConfig& c = s.config;
  const RunProgress& p = s.progress;
  const Mlp& final = c.evalEvery > 0 && p.bestEvaluation >= 0.0 ? p.best
                     : c.weightAverage > 0.0                    ? p.averaged
                                                                : s.agent.online();
  Model m = makeModel(DqnAgent(final, c.agent), c, p.log);
  for (const auto& [source, how] : s.source.projections()) m.metadata["projection: " + source] = how;
  if (interrupted)
    m.metadata["interrupted"] = "at episode " + std::to_string(p.episode) + " of " +
                                std::to_string(c.episodes) + "; train --resume continues";
  saveModel(m, c.output);
}

EpisodeLog Trainer::runEpisode(const EpisodeSetting& setting) {
  State& s = *s_;
  const TrainerConfig& c = s.config;
  const maps::OccupancyGrid& grid = *setting.grid;
  GridMdp mdp(grid, setting.start, setting.goal, c.mdp);
  NStepReturns nstep(c.nStep, c.agent.gamma);
  OptimalMoveLabels* labels = c.agent.marginWeight > 0.0 || c.agent.regretWeight > 0.0 ? &s.labels : nullptr;
  if (labels) {
    labels->setHorizon(c.agent.labelHorizon);
    labels->reset(grid, setting.goal);
  }
  std::vector<float> obs(static_cast<std::size_t>(s.encoder.size())), next(obs.size());
  std::vector<int> actions;  // world actions, for hindsight
  UpdateTally tally;
  EpisodeLog row;
  row.episode = s.progress.episode + 1;
  // The state is encoded, acted on and stored in its frame (the identity without the canonical frame).
  int frame = s.encoder.encode(mdp, obs.data());
  while (!mdp.done()) {
    bool allowed[kActions];
    for (int m = 0; m < kActions; ++m) allowed[applySymmetryToAction(frame, m)] = !mdp.collides(m);
    const int a = s.agent.act(obs.data(), c.epsilon.value(s.progress.environmentSteps), c.epsilon.safeShare,
                              allowed, s.rng);
    const std::uint8_t code = screeningCode(grid, mdp.agent(), frame);
    const MoveLabel label =
        labels ? labels->at(mdp.agent(), frame, mdp.visits(), c.agent.labelVisitPenalty) : MoveLabel{};
    const StepResult r = mdp.step(worldAction(frame, a));
    actions.push_back(worldAction(frame, a));
    const int nextFrame = s.encoder.encode(mdp, next.data());
    nstep.add(s.store, obs.data(), a, r.reward, code, labels ? &label : nullptr, next.data(), r.terminal,
              mdp.done());
    row.episodeReturn += r.reward;
    row.success = row.success || r.reachedGoal;
    ++s.progress.environmentSteps;
    std::swap(obs, next);
    frame = nextFrame;
    if (s.store.size() < std::max(c.warmup, c.batchSize) || s.progress.environmentSteps % c.updateEvery != 0)
      continue;
    const SampleStats st = s.replay->sample(s.store, c.batchSize, s.rng, s.indices);
    tally.drawn += st.drawn;
    tally.dropped += st.dropped;
    const UpdateStats u = s.agent.update(s.store, s.indices);
    if (!std::isfinite(u.loss) || !std::isfinite(u.marginLoss))
      throw std::runtime_error("training diverged: the loss became " + text(u.loss + u.marginLoss) +
                               " in episode " + std::to_string(row.episode) + " (update " +
                               std::to_string(s.agent.updates()) + "); the last checkpoint " +
                               s.checkpointPath() + " is intact");
    tally.lossSum += u.loss + u.marginLoss;
    ++tally.losses;
    if (c.weightAverage > 0.0)
      polyakStep(s.progress.averaged, s.agent.online(), static_cast<float>(c.weightAverage));
  }
  if (c.hindsight && !row.success && mdp.agent() != setting.start)
    storeHindsight(grid, setting.start, mdp.agent(), actions, c.mdp, c.nStep, s.encoder, s.store, labels,
                   c.agent.labelVisitPenalty);
  row.steps = mdp.steps();
  row.meanLoss = tally.losses ? tally.lossSum / tally.losses : std::numeric_limits<double>::quiet_NaN();
  row.epsilon = c.epsilon.value(s.progress.environmentSteps);
  row.screened = tally.drawn ? static_cast<double>(tally.dropped) / static_cast<double>(tally.drawn) : 0.0;
  return row;
}

void Trainer::evaluate(EpisodeLog& row) {
  State& s = *s_;
  const TrainerConfig& c = s.config;
  RunProgress& p = s.progress;
  const DqnAgent averagedAgent(c.weightAverage > 0.0 ? p.averaged : s.agent.online(), c.agent);
  const DqnAgent& judged = c.weightAverage > 0.0 ? averagedAgent : s.agent;
  const Evaluation e =
      c.maps.general()
          ? evaluateGreedy(judged, s.encoder, s.validation, s.families.families, c.mdp, c.evalSafeguards)
          : evaluateGreedy(judged, s.encoder, s.evalWorlds, c.mdp, c.evalSafeguards);
  if (!e.familySuccess.empty()) s.families.byEpisode[p.episode] = e.familySuccess;
  row.evalSuccess = e.success;
  row.evalCollision = e.collision;
  if (row.evalSuccess > p.bestEvaluation) {
    p.bestEvaluation = row.evalSuccess;
    p.bestEpisode = p.episode;
    p.best = judged.online();
  }
}

void Trainer::writeCheckpoint() {
  State& s = *s_;
  RunProgress& p = s.progress;
  const double wallOffset = p.wallTime;
  p.wallTime = s.wallTime();
  saveCheckpoint(s.checkpointPath(), checkpointFingerprint(s.config), s.agent, s.rng, s.store, p);
  p.wallTime = wallOffset;
  writeCsv(s.csvPath(), p.log, s.families);
}

void Trainer::resume() {
  State& s = *s_;
  loadCheckpoint(s.checkpointPath(), checkpointFingerprint(s.config), s.agent, s.rng, s.store, s.progress);
  readFamilyColumns(s.csvPath(), s.progress.episode, s.families);
  s.started = Clock::now();
  writeCsv(s.csvPath(), s.progress.log, s.families);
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
    m.metadata["eval_success"] = text(best);
    m.metadata["eval_best_episode"] = std::to_string(bestEpisode);
  }
  if (!log.empty()) m.metadata["wall_time"] = text(log.back().wallTime);
  m.metadata["format"] = "ompl_dqn model v" + std::to_string(kModelVersion);
  return m;
}

}  // namespace ompl_dqn::learning
