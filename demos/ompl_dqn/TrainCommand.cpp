// ompl_dqn train: DQN with uniform or similarity-screened replay; CSV log, checkpoints, model file, figure.

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "Cli.h"
#include "Figures.h"
#include "ompl_dqn/learning/Trainer.h"

namespace ompl_dqn::cli {

namespace {

bool onOff(const po::variables_map& vm, const char* key) {
  const std::string v = vm[key].as<std::string>();
  if (v == "on" || v == "1" || v == "true") return true;
  if (v == "off" || v == "0" || v == "false") return false;
  throw UsageError(std::string("--") + key + " must be on or off, got '" + v + "'");
}

std::vector<int> parseSizes(const std::string& text) {
  std::vector<int> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      std::size_t used = 0;
      out.push_back(std::stoi(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw UsageError("--hidden expects sizes like 128,128, got '" + text + "'");
    }
  }
  return out;
}

std::string onOffText(bool b) { return b ? "on" : "off"; }

std::string sizesText(const std::vector<int>& sizes) {
  std::string s;
  for (int h : sizes) s += (s.empty() ? "" : ",") + std::to_string(h);
  return s;
}

std::string duration(double s) {
  std::ostringstream o;
  if (s >= 3600) o << static_cast<int>(s / 3600) << "h";
  if (s >= 60) o << static_cast<int>(std::fmod(s, 3600) / 60) << "m";
  o << static_cast<int>(std::fmod(s, 60)) << "s";
  return o.str();
}

void trainingFigure(const std::string& file, const std::vector<learning::EpisodeLog>& log,
                    const std::string& title) {
  std::vector<double> ep, loss, success, evalX, evalY;
  for (const auto& r : log) {
    ep.push_back(r.episode);
    loss.push_back(r.meanLoss);
    success.push_back(r.success ? 100.0 : 0.0);
    if (r.evalSuccess >= 0) evalX.push_back(r.episode), evalY.push_back(100.0 * r.evalSuccess);
  }
  const std::size_t w = std::max<std::size_t>(1, log.size() / 50);
  Panel lossPanel{"episode", "mean TD loss (log)", {}, true};
  lossPanel.series.push_back({"per episode", ep, loss, {0.75, 0.8, 0.9}});
  lossPanel.series.push_back({"moving average", ep, movingAverage(loss, w), seriesColour(0)});
  Panel successPanel{"episode", "success (%)", {}, false, 0.0, 100.0};
  successPanel.series.push_back({"training episodes", ep, movingAverage(success, w), seriesColour(1)});
  successPanel.series.push_back({"greedy, evaluation maps", evalX, evalY, seriesColour(2), true});
  writeLineChart(file, title, {lossPanel, successPanel});
}

}  // namespace

int trainCommand(const std::vector<std::string>& args) {
  const learning::TrainerConfig d;
  po::options_description run("Run");
  run.add_options()("output", po::value<std::string>()->required(),
                    "model file; OUTPUT.csv, OUTPUT.ckpt, OUTPUT.png beside it")(
      "episodes", po::value<int>()->default_value(d.episodes), "episodes to train")(
      "seed", po::value<std::uint64_t>()->default_value(d.seed), "the one seed of the run")(
      "replay", po::value<std::string>()->default_value(d.replay), "uniform (the paper's DQN) or screened")(
      "paper", po::bool_switch(),
      "the paper's setting exactly as written: top-left to bottom-right, reward (1) alone, squared loss, no "
      "Double DQN, plain epsilon-greedy, a constant learning rate (options given after it still apply)")(
      "checkpoint-every", po::value<int>()->default_value(d.checkpointEvery), "episodes between checkpoints")(
      "resume", po::bool_switch(), "continue from OUTPUT.ckpt (same options; --episodes may grow)")(
      "eval-every", po::value<int>()->default_value(d.evalEvery),
      "episodes between greedy evaluations (0: none)")("eval-maps",
                                                       po::value<int>()->default_value(d.evalMaps),
                                                       "unseen solvable paper maps of the evaluation")(
      "eval-seed", po::value<std::uint64_t>()->default_value(d.evalSeed), "seed of the evaluation maps")(
      "eval-obstacles", po::value<int>()->default_value(d.evalObstacles),
      "obstacles of the evaluation maps (0: alternately 75 and 40)");
  po::options_description learn("Learner");
  learn.add_options()("hidden", po::value<std::string>()->default_value(sizesText(d.agent.hidden)),
                      "hidden layer sizes")(
      "lr", po::value<double>()->default_value(d.agent.adam.learningRate), "Adam learning rate")(
      "lr-end", po::value<double>()->default_value(d.learningRateEnd),
      "learning rate at the last episode, as a fraction of --lr (linear decay; 1: constant)")(
      "weight-average", po::value<double>()->default_value(d.weightAverage),
      "Polyak averaging tau of the evaluated and saved network (0: off)")(
      "gamma", po::value<double>()->default_value(d.agent.gamma), "discount")(
      "loss",
      po::value<std::string>()->default_value(d.agent.loss == learning::TdLoss::Huber ? "huber" : "squared"),
      "huber or squared (the paper's step 5)")(
      "grad-clip", po::value<double>()->default_value(d.agent.gradientClip), "gradient-norm limit (0: none)")(
      "target-sync", po::value<int>()->default_value(d.agent.targetSync), "updates between target syncs (M)")(
      "double-dqn", po::value<std::string>()->default_value(onOffText(d.agent.doubleDqn)), "on or off")(
      "advantage-learning", po::value<double>()->default_value(d.agent.advantageLearning),
      "alpha of advantage learning, which widens action gaps (0: plain DQN)")(
      "batch", po::value<std::size_t>()->default_value(d.batchSize), "minibatch size")(
      "buffer", po::value<std::size_t>()->default_value(d.bufferCapacity), "replay capacity (N)")(
      "warmup", po::value<std::size_t>()->default_value(d.warmup), "transitions before the first update")(
      "update-every", po::value<int>()->default_value(d.updateEvery),
      "environment steps between updates (k)")("n-step", po::value<int>()->default_value(d.nStep),
                                               "n-step returns")(
      "hindsight", po::value<std::string>()->default_value(onOffText(d.hindsight)),
      "relabel failed episodes with their final cell")(
      "epsilon-start", po::value<double>()->default_value(d.epsilon.start), "initial exploration")(
      "epsilon-end", po::value<double>()->default_value(d.epsilon.end), "final exploration")(
      "epsilon-decay", po::value<long>()->default_value(d.epsilon.decaySteps),
      "environment steps of the decay")("epsilon-exponential", po::bool_switch(),
                                        "exponential instead of linear decay")(
      "safe-exploration", po::value<double>()->default_value(d.epsilon.safeShare),
      "probability that an exploratory move is drawn among the moves that do not collide")(
      "screen-key", po::value<std::string>()->default_value("code"), "screening key: code or code+action")(
      "max-per-code", po::value<int>()->default_value(d.screening.maxPerKey),
      "samples of one key in a batch")(
      "draw-budget", po::value<double>()->default_value(d.screening.drawBudget), "candidates per batch slot");
  po::options_description env("Environment and observation");
  env.add_options()("radius", po::value<int>()->default_value(d.encoder.radius), "observation window radius")(
      "visited", po::value<std::string>()->default_value(onOffText(d.encoder.visitedChannel)),
      "visited-cells channel: on or off")("coarse-radius",
                                          po::value<int>()->default_value(d.encoder.coarseRadius),
                                          "coarse view: (2K+1)^2 blocks around the agent (0: off)")(
      "coarse-block", po::value<int>()->default_value(d.encoder.coarseBlock),
      "cells a side of a coarse block")(
      "progress-term", po::value<std::string>()->default_value(onOffText(d.mdp.progressTerm)),
      "potential-based progress term: on or off")("progress-scale",
                                                  po::value<double>()->default_value(d.mdp.progressScale),
                                                  "k of the potential -k b / c")(
      "potential",
      po::value<std::string>()->default_value(d.mdp.geodesicPotential ? "geodesic" : "euclidean"),
      "b of the potential: euclidean (as the crow flies) or geodesic (along the grid, training only)")(
      "max-steps", po::value<int>()->default_value(d.mdp.maxSteps), "step limit (0: 4 * (W + H))")(
      "curriculum", po::value<std::string>()->default_value(onOffText(d.curriculum)),
      "start/goal distance curriculum: on or off")(
      "curriculum-start", po::value<double>()->default_value(d.curriculumStart),
      "largest start-goal distance (cells) at the first episode")(
      "curriculum-share", po::value<double>()->default_value(d.curriculumShare),
      "fraction of the episodes over which the curriculum widens")(
      "min-pair-distance", po::value<double>()->default_value(d.minPairDistance),
      "smallest start-goal distance (cells) of a training pair")(
      "pairs",
      po::value<std::string>()->default_value(
          d.fixedCorners ? (d.cornerOrientations == 4 ? "corners" : "paper") : "free"),
      "training start/goal pairs: paper (top-left to bottom-right), corners (one of the four diagonals "
      "each episode) or free (drawn over free space, see --curriculum)")(
      "size", po::value<int>()->default_value(d.maps.width), "training worlds are SIZE x SIZE")(
      "min-obstacles", po::value<int>()->default_value(d.maps.minObstacles), "obstacles drawn in [min, max]")(
      "max-obstacles", po::value<int>()->default_value(d.maps.maxObstacles), "")(
      "pool", po::value<int>()->default_value(d.maps.pool),
      "training worlds written as .bt (0: fresh each episode)")(
      "octomap", po::value<std::vector<std::string>>(), "real OctoMap training map (repeatable)")(
      "octomap-share", po::value<double>()->default_value(0.0), "fraction of episodes on the real maps");
  env.add(projectionOptions());
  run.add(learn).add(env);
  po::variables_map vm;
  if (!parse("train",
             "[--episodes N] [--seed S] [--replay uniform|screened] --output FILE [--checkpoint-every K] "
             "[--resume]",
             run, {}, args, vm))
    return 0;

  learning::TrainerConfig c =
      vm["paper"].as<bool>() ? learning::TrainerConfig::paper() : learning::TrainerConfig{};
  const auto given = [&](const char* k) { return !vm[k].defaulted(); };
  c.output = vm["output"].as<std::string>();
  c.episodes = vm["episodes"].as<int>();
  c.seed = vm["seed"].as<std::uint64_t>();
  c.replay = vm["replay"].as<std::string>();
  c.checkpointEvery = vm["checkpoint-every"].as<int>();
  c.evalEvery = vm["eval-every"].as<int>();
  c.evalMaps = vm["eval-maps"].as<int>();
  c.evalSeed = vm["eval-seed"].as<std::uint64_t>();
  c.evalObstacles = vm["eval-obstacles"].as<int>();
  if (given("safe-exploration") || !vm["paper"].as<bool>())
    c.epsilon.safeShare = vm["safe-exploration"].as<double>();
  c.curriculumStart = vm["curriculum-start"].as<double>();
  c.curriculumShare = vm["curriculum-share"].as<double>();
  c.minPairDistance = vm["min-pair-distance"].as<double>();
  c.agent.hidden = parseSizes(vm["hidden"].as<std::string>());
  c.agent.adam.learningRate = vm["lr"].as<double>();
  if (given("lr-end") || !vm["paper"].as<bool>()) c.learningRateEnd = vm["lr-end"].as<double>();
  c.weightAverage = vm["weight-average"].as<double>();
  c.setGamma(vm["gamma"].as<double>());
  if (given("loss") || !vm["paper"].as<bool>()) {
    const std::string loss = vm["loss"].as<std::string>();
    if (loss != "huber" && loss != "squared") throw UsageError("--loss must be huber or squared");
    c.agent.loss = loss == "huber" ? learning::TdLoss::Huber : learning::TdLoss::Squared;
  }
  c.agent.gradientClip = vm["grad-clip"].as<double>();
  c.agent.advantageLearning = vm["advantage-learning"].as<double>();
  c.agent.targetSync = vm["target-sync"].as<int>();
  if (given("double-dqn") || !vm["paper"].as<bool>()) c.agent.doubleDqn = onOff(vm, "double-dqn");
  c.batchSize = vm["batch"].as<std::size_t>();
  c.bufferCapacity = vm["buffer"].as<std::size_t>();
  c.warmup = vm["warmup"].as<std::size_t>();
  c.updateEvery = vm["update-every"].as<int>();
  c.nStep = vm["n-step"].as<int>();
  c.hindsight = onOff(vm, "hindsight");
  c.epsilon.start = vm["epsilon-start"].as<double>();
  c.epsilon.end = vm["epsilon-end"].as<double>();
  c.epsilon.decaySteps = vm["epsilon-decay"].as<long>();
  c.epsilon.exponential = vm["epsilon-exponential"].as<bool>();
  const std::string key = vm["screen-key"].as<std::string>();
  if (key != "code" && key != "code+action") throw UsageError("--screen-key must be code or code+action");
  c.screening.key = key == "code" ? learning::ScreeningKey::Code : learning::ScreeningKey::CodeAndAction;
  c.screening.maxPerKey = vm["max-per-code"].as<int>();
  c.screening.drawBudget = vm["draw-budget"].as<double>();
  c.encoder.radius = vm["radius"].as<int>();
  c.encoder.visitedChannel = onOff(vm, "visited");
  c.encoder.coarseRadius = vm["coarse-radius"].as<int>();
  c.encoder.coarseBlock = vm["coarse-block"].as<int>();
  if (given("progress-term") || !vm["paper"].as<bool>()) c.mdp.progressTerm = onOff(vm, "progress-term");
  c.mdp.maxSteps = vm["max-steps"].as<int>();
  c.mdp.progressScale = vm["progress-scale"].as<double>();
  const std::string potential = vm["potential"].as<std::string>();
  if (potential != "euclidean" && potential != "geodesic")
    throw UsageError("--potential must be euclidean or geodesic");
  c.mdp.geodesicPotential = potential == "geodesic";
  if (given("curriculum") || !vm["paper"].as<bool>()) c.curriculum = onOff(vm, "curriculum");
  if (given("pairs") || !vm["paper"].as<bool>()) {
    const std::string pairs = vm["pairs"].as<std::string>();
    if (pairs != "paper" && pairs != "corners" && pairs != "free")
      throw UsageError("--pairs must be paper, corners or free, got '" + pairs + "'");
    c.fixedCorners = pairs != "free";
    c.cornerOrientations = pairs == "corners" ? 4 : 1;
  }
  c.maps.width = c.maps.height = vm["size"].as<int>();
  c.maps.minObstacles = vm["min-obstacles"].as<int>();
  c.maps.maxObstacles = vm["max-obstacles"].as<int>();
  c.maps.pool = vm["pool"].as<int>();
  if (vm.count("octomap")) c.maps.octomapFiles = vm["octomap"].as<std::vector<std::string>>();
  c.maps.octomapShare = vm["octomap-share"].as<double>();
  if (!c.maps.octomapFiles.empty() && !given("octomap-share")) c.maps.octomapShare = 0.5;
  c.maps.projection = projectionFrom(vm);
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }

  // Ctrl-C and SIGTERM ask the trainer to write a checkpoint and stop at the next episode boundary.
  installStopHandlers();
  learning::Trainer trainer(c);
  if (vm["resume"].as<bool>()) trainer.resume();

  const bool tty = ::isatty(STDERR_FILENO) != 0;
  const int every = tty ? 1 : std::max(1, c.episodes / 20);
  std::vector<double> recent;
  double lastEval = -1, lastCollision = 0;
  const auto progress = [&](const learning::EpisodeLog& r, const learning::TrainerConfig& cfg) {
    recent.push_back(r.success);
    if (recent.size() > 100) recent.erase(recent.begin());
    if (r.evalSuccess >= 0) lastEval = r.evalSuccess, lastCollision = r.evalCollision;
    if (r.episode % every != 0 && r.episode != cfg.episodes) return;
    double rate = 0;
    for (double v : recent) rate += v;
    rate /= static_cast<double>(recent.size());
    const double done = static_cast<double>(r.episode) / cfg.episodes;
    const int bar = static_cast<int>(done * 30);
    std::ostringstream line;
    line << "[" << std::string(bar, '#') << std::string(30 - bar, '.') << "] episode " << r.episode << "/"
         << cfg.episodes << "  success(last 100) " << std::fixed << std::setprecision(0) << 100 * rate
         << "%  loss " << std::setprecision(4) << (std::isfinite(r.meanLoss) ? r.meanLoss : 0.0) << "  eps "
         << std::setprecision(2) << r.epsilon;
    if (lastEval >= 0)
      line << "  eval " << std::setprecision(0) << 100 * lastEval << "% (collided " << 100 * lastCollision
           << "%)";
    line << "  ETA " << duration(r.wallTime / done * (1 - done));
    std::cerr << (tty ? "\r" : "") << line.str() << (tty ? "   " : "\n") << std::flush;
  };
  trainer.run(&stopRequested(), progress);
  if (tty) std::cerr << "\n";
  if (stopRequested().load()) {
    std::cerr << "interrupted: checkpoint written to " << c.output << ".ckpt; continue with --resume\n";
    return 130;
  }
  trainingFigure(c.output + ".png", trainer.log(),
                 "training: " + c.replay + " replay, seed " + std::to_string(c.seed));
  const auto& log = trainer.log();
  const double secs = log.empty() ? 0 : log.back().wallTime;
  std::cout << "trained " << log.size() << " episodes, " << trainer.environmentSteps()
            << " environment steps, " << trainer.agent().updates() << " updates in " << duration(secs) << " ("
            << static_cast<long>(trainer.environmentSteps() / std::max(secs, 1e-9)) << " steps/s, "
            << static_cast<long>(trainer.agent().updates() / std::max(secs, 1e-9)) << " updates/s)\n"
            << "wrote " << c.output << ", " << c.output << ".csv, " << c.output << ".ckpt, " << c.output
            << ".png\n";
  return 0;
}

}  // namespace ompl_dqn::cli
