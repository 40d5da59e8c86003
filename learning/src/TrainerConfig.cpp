#include "ompl_dqn/learning/TrainerConfig.h"

#include <algorithm>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace ompl_dqn::learning {

namespace {

std::string num(double v) {
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}

}  // namespace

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
  if (mdp.gamma != agent.gamma)
    throw std::invalid_argument("gamma: the progress term's discount (" + num(mdp.gamma) +
                                ") differs from the learner's (" + num(agent.gamma) +
                                "); set both with setGamma");
  maps.validate();
  if (evalEvery < 0 || evalMaps < 0) throw std::invalid_argument("evaluation options must be >= 0");
  if (evalEvery > 0 && evalMaps < 1) throw std::invalid_argument("evaluation needs at least one map");
  if (evalObstacles < 0 || evalObstacles > 398)
    throw std::invalid_argument("evaluation obstacles must be in [0, 398] (0: alternately 75 and 40)");
  if (checkpointEvery < 0) throw std::invalid_argument("checkpoint every must be >= 0");
  if (output.empty()) throw std::invalid_argument("output: the model file must be named");
}

void TrainerConfig::setGamma(double gamma) {
  agent.gamma = gamma;
  mdp.gamma = gamma;
}

double TrainerConfig::learningRate(int episode) const {
  const double progress01 = static_cast<double>(episode) / std::max(1, episodes - 1);
  return agent.adam.learningRate * (1.0 - (1.0 - learningRateEnd) * std::min(1.0, progress01));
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

}  // namespace ompl_dqn::learning
