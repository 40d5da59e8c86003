// ompl_dqn train: DQN with uniform or similarity-screened replay; CSV log, checkpoints, model file, figure.

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "Cli.h"
#include "Figures.h"
#include "OutputFiles.h"
#include "ompl_dqn/learning/Trainer.h"
#include "ompl_dqn/learning/TrainingOptions.h"

namespace ompl_dqn::cli {

namespace {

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

// The options of `train`: the training table (learning/TrainingOptions.h) in its sections, then the
// command's own (--paper, --resume) and the OctoMap projection.
po::options_description trainOptions() {
  const learning::TrainerConfig d;
  std::vector<std::string> groups;
  for (const learning::TrainingOption& o : learning::trainingOptions())
    if (std::find(groups.begin(), groups.end(), o.group) == groups.end()) groups.push_back(o.group);
  po::options_description all;
  for (const std::string& group : groups) {
    po::options_description section(group);
    for (const learning::TrainingOption& o : learning::trainingOptions()) {
      if (o.group != group) continue;
      const std::string help = o.paper ? o.help + " (--paper: " + *o.paper + ")" : o.help;
      if (o.isSwitch)
        section.add_options()(o.name.c_str(), po::bool_switch(), help.c_str());
      else if (o.repeatable)
        section.add_options()(o.name.c_str(), po::value<std::vector<std::string>>()->multitoken(),
                              help.c_str());
      else if (o.name == "output")
        section.add_options()(o.name.c_str(), po::value<std::string>()->required(), help.c_str());
      else
        section.add_options()(o.name.c_str(), po::value<std::string>()->default_value(o.show(d)),
                              help.c_str());
    }
    if (group == groups.front())
      section.add_options()("paper", po::bool_switch(),
                            "the paper's setting exactly as written: every option marked --paper takes the "
                            "paper's value (options given with it still apply)")(
          "resume", po::bool_switch(), "continue from OUTPUT.ckpt (same options; --episodes may grow)");
    all.add(section);
  }
  all.add(projectionOptions());
  return all;
}

// The configuration: the defaults or the paper's, then every option given, in the table's order.
learning::TrainerConfig trainConfig(const po::variables_map& vm) {
  learning::TrainerConfig c =
      vm["paper"].as<bool>() ? learning::TrainerConfig::paper() : learning::TrainerConfig{};
  try {
    for (const learning::TrainingOption& o : learning::trainingOptions()) {
      if (!vm.count(o.name) || vm[o.name].defaulted()) continue;
      if (o.isSwitch) {
        if (vm[o.name].as<bool>()) o.set(c, "on");
      } else if (o.repeatable) {
        for (const std::string& v : vm[o.name].as<std::vector<std::string>>()) o.set(c, v);
      } else {
        o.set(c, vm[o.name].as<std::string>());
      }
    }
    c.maps.projection = projectionFrom(vm);
    c.validate();
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  return c;
}

}  // namespace

int trainCommand(const std::vector<std::string>& args) {
  po::variables_map vm;
  if (!parse("train",
             "[--episodes N] [--seed S] [--replay uniform|screened] --output FILE [--checkpoint-every K] "
             "[--resume]",
             trainOptions(), {}, args, vm))
    return 0;
  const learning::TrainerConfig c = trainConfig(vm);

  // The outputs: one writer at a time, every file writable before the work starts, no temporaries of a
  // killed run; a fresh run removes the model and figure of an earlier one, so that a model never sits
  // beside another run's log and checkpoint.
  const bool resume = vm["resume"].as<bool>();
  const std::string outputs[] = {c.output, c.output + ".csv", c.output + ".ckpt", c.output + ".png"};
  for (const std::string& f : outputs) checkWritable(f);
  const OutputLock lock(c.output);
  for (const std::string& f : outputs) removeStaleTemporaries(f);
  if (!resume)
    for (const std::string& f : {c.output, c.output + ".png"}) std::filesystem::remove(f);

  // Ctrl-C and SIGTERM ask the trainer to write a checkpoint and stop at the next episode boundary.
  installStopHandlers();
  std::unique_ptr<learning::Trainer> made;
  try {
    made = std::make_unique<learning::Trainer>(c, &stopRequested());
  } catch (const learning::TrainingStopped&) {
    std::cerr << "interrupted while the training maps were made (before the first episode; no checkpoint)\n";
    return 130;
  }
  learning::Trainer& trainer = *made;
  if (resume) trainer.resume();
  std::cerr << trainer.mapsSummary() << "\n";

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
    std::cerr << "interrupted: the model so far written to " << c.output
              << " (the best evaluated network, or the current one before the first evaluation), the "
                 "checkpoint to "
              << c.output << ".ckpt; continue with --resume\n";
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
