#include "ompl_dqn/learning/TrainerConfig.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "ompl_dqn/learning/TrainingOptions.h"

namespace ompl_dqn::learning {

namespace {

std::string num(double v) {
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}

std::string gib(double bytes) {
  std::ostringstream s;
  s << std::setprecision(3) << bytes / (1ull << 30);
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
  if (mapSet != "paper" && mapSet != "general")
    throw std::invalid_argument("--map-set must be paper or general");
  if (!(userShare >= 0.0 && userShare <= 1.0)) throw std::invalid_argument("--maps-share must be in [0, 1]");
  if (userShare > 0.0 && userFiles.empty())
    throw std::invalid_argument("--maps-share > 0 needs at least one --maps file");
  if (!userFiles.empty() && !general()) throw std::invalid_argument("--maps needs --map-set general");
  if (maxRefine > 1 && !general()) throw std::invalid_argument("--refine-max needs --map-set general");
  projection.validate();
}

void TrainerConfig::validate() const {
  checkOptionRanges(*this);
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
  if (agent.correctionShrinkage > 0.0 && !encoder.windowPrior)
    throw std::invalid_argument("correction shrinkage needs the window prior (--window-prior on)");
  epsilon.validate();
  mdp.validate();
  if (mdp.gamma != agent.gamma)
    throw std::invalid_argument("gamma: the progress term's discount (" + num(mdp.gamma) +
                                ") differs from the learner's (" + num(agent.gamma) +
                                "); set both with setGamma");
  maps.validate();
  if (maps.general() && fixedCorners)
    throw std::invalid_argument("--map-set general draws pairs over free space: --pairs must be free");
  if (!maps.general() && maps.octomapFiles.empty() &&
      minPairDistance > std::hypot(maps.width - 1, maps.height - 1))
    throw std::invalid_argument(
        "--min-pair-distance " + num(minPairDistance) + " exceeds the training worlds' diagonal " +
        num(std::hypot(maps.width - 1, maps.height - 1)) + ": no pair would be drawn");
  const double replayBytes = static_cast<double>(bufferCapacity) * (8.0 * encoder.size() + 10.0);
  if (replayBytes > kMaxReplayBytes)
    throw std::invalid_argument("--buffer " + std::to_string(bufferCapacity) + ": transitions of " +
                                std::to_string(encoder.size()) + " floats need " + gib(replayBytes) +
                                " GiB, more than the " + gib(kMaxReplayBytes) + " GiB limit");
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

}  // namespace ompl_dqn::learning
