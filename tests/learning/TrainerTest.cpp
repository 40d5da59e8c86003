#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>

#include "../maps/TempDir.h"
#include "ompl_dqn/learning/Experiment.h"
#include "ompl_dqn/learning/Trainer.h"
#include "ompl_dqn/learning/TrainingOptions.h"
#include "ompl_dqn/maps/GridSearch.h"

using namespace ompl_dqn;
using namespace ompl_dqn::learning;

namespace {

TrainerConfig small(const TempDir& dir, const std::string& name) {
  TrainerConfig c = TrainerConfig::paperWorlds();
  c.episodes = 60;
  c.maps.pool = 20;
  c.bufferCapacity = 2000;
  c.batchSize = 16;
  c.warmup = 100;
  c.agent.hidden = {32, 32};
  c.agent.targetSync = 50;
  c.epsilon.decaySteps = 500;
  c.evalEvery = 30;
  c.evalMaps = 10;
  c.checkpointEvery = 20;
  c.output = dir.file(name);
  return c;
}

bool sameWeights(const Mlp& a, const Mlp& b) {
  if (a.sizes() != b.sizes()) return false;
  for (std::size_t k = 0; k < a.layers().size(); ++k)
    if (!(a.layers()[k].w.array() == b.layers()[k].w.array()).all() ||
        !(a.layers()[k].b.array() == b.layers()[k].b.array()).all())
      return false;
  return true;
}

}  // namespace

TEST(Trainer, SameSeedSameModelDifferentSeedDifferentModel) {
  TempDir dir;
  Trainer a(small(dir, "a.model")), b(small(dir, "b.model"));
  a.run();
  b.run();
  EXPECT_TRUE(sameWeights(a.agent().online(), b.agent().online()));
  EXPECT_EQ(a.environmentSteps(), b.environmentSteps());
  TrainerConfig other = small(dir, "c.model");
  other.seed = 2;
  Trainer c(other);
  c.run();
  EXPECT_FALSE(sameWeights(a.agent().online(), c.agent().online()));
  for (const char* f : {"a.model", "a.model.csv", "a.model.ckpt"})
    EXPECT_TRUE(std::filesystem::exists(dir.file(f))) << f;
  const Model m = loadModel(dir.file("a.model"));
  EXPECT_EQ(m.metadata.at("replay"), "screened");
  EXPECT_EQ(m.metadata.at("episodes"), "60");
}

TEST(Trainer, ResumeFromACheckpointGivesTheUninterruptedModel) {
  TempDir dir;
  Trainer whole(small(dir, "whole.model"));
  whole.run();

  const TrainerConfig c = small(dir, "parts.model");
  {
    Trainer first(c);
    std::atomic<bool> stop{false};
    first.run(&stop, [&](const EpisodeLog& row, const TrainerConfig&) {
      if (row.episode == 37) stop = true;  // interrupted between checkpoints
    });
    EXPECT_EQ(first.log().size(), 37u);
  }
  Trainer second(c);
  second.resume();
  EXPECT_EQ(second.log().size(), 37u);
  second.run();
  EXPECT_TRUE(sameWeights(whole.agent().online(), second.agent().online()));
  EXPECT_TRUE(sameWeights(whole.agent().target(), second.agent().target()));
  ASSERT_EQ(whole.log().size(), second.log().size());
  for (std::size_t i = 0; i < whole.log().size(); ++i) {
    EXPECT_EQ(whole.log()[i].steps, second.log()[i].steps);
    EXPECT_EQ(whole.log()[i].episodeReturn, second.log()[i].episodeReturn);
  }
}

TEST(Trainer, ADuelingRunResumesAsItselfAndSavesItsHead) {
  TempDir dir;
  TrainerConfig c = small(dir, "d.model");
  c.episodes = 30;
  c.agent.dueling = true;
  Trainer whole(c);
  whole.run();
  c.output = dir.file("parts.model");
  {
    Trainer first(c);
    std::atomic<bool> stop{false};
    first.run(&stop, [&](const EpisodeLog& row, const TrainerConfig&) {
      if (row.episode == 25) stop = true;
    });
  }
  Trainer second(c);
  second.resume();
  EXPECT_TRUE(second.agent().online().dueling());
  EXPECT_TRUE(second.agent().target().dueling());
  second.run();
  EXPECT_TRUE(sameWeights(whole.agent().online(), second.agent().online()));
  const Model m = loadModel(dir.file("d.model"));
  EXPECT_TRUE(m.network.dueling());
  EXPECT_EQ(m.metadata.at("dueling"), "1");
  // A plain run does not resume from the dueling run's checkpoint.
  TrainerConfig plain = c;
  plain.agent.dueling = false;
  EXPECT_THROW(Trainer(plain).resume(), ModelFileError);
}

TEST(Trainer, ResumeRejectsOtherOptionsAndCorruptCheckpoints) {
  TempDir dir;
  TrainerConfig c = small(dir, "r.model");
  c.episodes = 20;
  Trainer(c).run();
  TrainerConfig other = c;
  other.agent.adam.learningRate = 1e-2;
  EXPECT_THROW(Trainer(other).resume(), ModelFileError);
  std::filesystem::resize_file(dir.file("r.model.ckpt"), 100);
  EXPECT_THROW(Trainer(c).resume(), ModelFileError);
  TrainerConfig missing = small(dir, "none.model");
  EXPECT_THROW(Trainer(missing).resume(), ModelFileError);
}

TEST(Trainer, DivergenceStopsWithAClearMessage) {
  TempDir dir;
  TrainerConfig c = small(dir, "nan.model");
  c.agent.adam.learningRate = 1e6;  // the largest --lr accepts
  c.agent.loss = TdLoss::Squared;
  c.agent.gradientClip = 0.0;
  try {
    Trainer(c).run();
    ADD_FAILURE() << "no divergence";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("diverged"), std::string::npos) << e.what();
  }
}

TEST(TrainerConfig, EveryBadValueIsNamed) {
  const auto rejects = [](const std::function<void(TrainerConfig&)>& edit, const std::string& word) {
    TrainerConfig c;
    c.output = "x.model";
    edit(c);
    try {
      c.validate();
      ADD_FAILURE() << "accepted a bad " << word;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  };
  rejects([](TrainerConfig& c) { c.agent.adam.learningRate = -1; }, "--lr must be a number in (0, 1e+06]");
  rejects([](TrainerConfig& c) { c.encoder.radius = 0; }, "radius");
  rejects([](TrainerConfig& c) { c.batchSize = c.bufferCapacity + 1; }, "batch");
  rejects([](TrainerConfig& c) { c.maps.octomapShare = 0.5; }, "OctoMap training file");
  rejects([](TrainerConfig& c) { c.replay = "prioritised"; }, "replay");
  rejects([](TrainerConfig& c) { c.agent.gamma = 0; }, "gamma");
  rejects([](TrainerConfig& c) { c.episodes = 0; }, "episodes");
  rejects([](TrainerConfig& c) { c.output.clear(); }, "output");
  rejects([](TrainerConfig& c) { c.epsilon.end = 2; }, "epsilon");
  rejects([](TrainerConfig& c) { c.screening.drawBudget = 1e15; },
          "--draw-budget must be a number in [1, 1000]");
  rejects([](TrainerConfig& c) { c.agent.hidden.assign(64, 8); }, "--hidden must be 1 to 16 layer sizes");
  rejects([](TrainerConfig& c) { c.curriculumStart = std::numeric_limits<double>::infinity(); },
          "--curriculum-start");
  rejects([](TrainerConfig& c) { c.minPairDistance = 1e9; }, "--min-pair-distance");
  rejects([](TrainerConfig& c) { c.bufferCapacity = 100000000; }, "--buffer");
  rejects([](TrainerConfig& c) { c.maps.width = 100000; }, "--size");
  rejects(
      [](TrainerConfig& c) {
        c.agent.correctionShrinkage = 1.0;
        c.encoder.windowPrior = false;
      },
      "correction shrinkage needs the window prior");
  rejects([](TrainerConfig& c) { c.agent.labelHorizon = 40; }, "--label-horizon");
}

TEST(TrainerConfig, GammaHasOneSourceMismatchIsRefused) {
  TrainerConfig c;
  c.output = "x.model";
  c.agent.gamma = 0.9;  // without the progress term's
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c.setGamma(0.9);
  EXPECT_NO_THROW(c.validate());
  EXPECT_EQ(c.mdp.gamma, 0.9);
}

TEST(TrainingOptions, PaperSetsEveryPaperValueExplicitly) {
  // Defaults flipped away from the paper's must not leak into --paper.
  const TrainerConfig p = TrainerConfig::paper();
  EXPECT_TRUE(p.fixedCorners);
  EXPECT_EQ(p.cornerOrientations, 1);
  EXPECT_EQ(p.epsilon.safeShare, 0.0);
  EXPECT_EQ(p.learningRateEnd, 1.0);
  EXPECT_EQ(p.agent.advantageLearning, 0.0);
  EXPECT_EQ(p.weightAverage, 0.0);
  EXPECT_FALSE(p.curriculum);
  EXPECT_FALSE(p.mdp.progressTerm);
  EXPECT_EQ(p.agent.loss, TdLoss::Squared);
  EXPECT_FALSE(p.agent.doubleDqn);
  EXPECT_FALSE(p.agent.dueling);
  EXPECT_FALSE(p.hindsight);
  EXPECT_EQ(p.nStep, 1);
  EXPECT_EQ(p.agent.marginWeight, 0.0);
  EXPECT_EQ(p.agent.regretWeight, 0.0);
  EXPECT_EQ(p.agent.labelVisitPenalty, 0.0);
  EXPECT_FALSE(p.evalSafeguards);
  EXPECT_FALSE(TrainerConfig::paperWorlds().evalSafeguards);
  EXPECT_FALSE(p.encoder.canonicalFrame);
  EXPECT_FALSE(p.encoder.windowPrior);
  EXPECT_EQ(p.encoder.visitCap, 1);
  EXPECT_EQ(TrainerConfig{}.encoder.visitCap, 4);
  // The general planner screens on the code and the action, the paper's DQN on the code alone.
  EXPECT_EQ(TrainerConfig{}.screening.key, ScreeningKey::CodeAndAction);
  EXPECT_EQ(p.screening.key, ScreeningKey::Code);
  EXPECT_EQ(TrainerConfig::paperWorlds().screening.key, ScreeningKey::Code);
  EXPECT_EQ(p.mdp.stepCost, 0.0);
  EXPECT_EQ(p.maps.mapSet, "paper");
  // The paper comparison keeps its 6000 episodes; the general planner trains 15000 on sides up to 128.
  EXPECT_EQ(p.episodes, kPaperWorldsEpisodes);
  EXPECT_EQ(TrainerConfig::paperWorlds().episodes, kPaperWorldsEpisodes);
  EXPECT_EQ(TrainerConfig{}.episodes, 15000);
  EXPECT_EQ(TrainerConfig{}.maps.maxSide, 128);
  int paperOptions = 0;
  for (const TrainingOption& o : trainingOptions()) paperOptions += o.paper.has_value();
  EXPECT_EQ(paperOptions, 23);
}

TEST(TrainingOptions, DescribeConfigIsDerivedFromTheTableWithTheModelsKeys) {
  TrainerConfig c = TrainerConfig::paperWorlds();
  c.setGamma(0.9);
  c.maps.width = c.maps.height = 12;
  const auto d = describeConfig(c);
  std::map<std::string, std::string> m(d.begin(), d.end());
  EXPECT_EQ(d.size(), m.size());  // no key twice
  EXPECT_EQ(m.at("gamma"), "0.90000000000000002");
  EXPECT_EQ(m.at("world"), "12x12");
  EXPECT_EQ(m.at("obstacles"), "0-75");
  EXPECT_EQ(m.at("fixed_corners"), "1");
  EXPECT_EQ(m.at("distance_scale"), "32");
  EXPECT_EQ(m.at("visit_cap"), "1");
  EXPECT_EQ(d.front().first, "seed");
  EXPECT_EQ(d.back().first, "eval_obstacles");
  EXPECT_EQ(d.size(), 63u);
  EXPECT_EQ(m.count("prior_radius"), 0u);  // recorded only when set
}

TEST(TrainingOptions, NegativeValuesForUnsignedOptionsAreRefusedNotWrapped) {
  for (const char* name : {"buffer", "batch", "warmup", "seed", "eval-seed", "episodes"}) {
    const auto& table = trainingOptions();
    const auto o =
        std::find_if(table.begin(), table.end(), [&](const TrainingOption& t) { return t.name == name; });
    ASSERT_NE(o, table.end()) << name;
    TrainerConfig c;
    try {
      o->set(c, "-1");
      ADD_FAILURE() << name << " accepted -1";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("--") + name + " must be an integer in ["),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(Trainer, AShortRunBeatsTheUntrainedNetworkOnUnseenMaps) {
  // The paper comparison's DQN trains for the paper's protocol; 1,500 episodes (about 15 s) already lift the
  // plain greedy policy on unseen simple maps (seed 555, never a training seed) far above the untrained
  // network.
  TempDir dir;
  TrainerConfig c = TrainerConfig::paperWorlds();
  c.episodes = 1500;
  c.maps.maxObstacles = 40;
  c.evalEvery = 0;
  c.output = dir.file("short.model");
  Trainer t(c);
  t.run();
  const ObservationEncoder enc(c.encoder);
  std::mt19937_64 rng(c.seed);
  const DqnAgent untrained(enc.size(), c.agent, rng);
  const auto maps = protocolMaps(40, 200, 555);
  const double before = evaluatePolicy(maps, networkScorer(untrained, enc), plainGreedy()).successRate();
  const double after = evaluatePolicy(maps, networkScorer(t.agent(), enc), plainGreedy()).successRate();
  RecordProperty("untrained", std::to_string(before));
  RecordProperty("trained", std::to_string(after));
  std::cout << "plain greedy success on 200 unseen simple maps: untrained " << before << ", trained " << after
            << "\n";
  EXPECT_GE(after - before, 0.25);
}
