// The shipped models (models/default.model, scripts/make_default_model.sh; models/fast.model,
// scripts/make_fast_model.sh): they load, their recorded training options agree with what the loaded encoder
// and network are, and DQNPlanner plans with them.
#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>

#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "ompl_dqn/learning/ModelFile.h"
#include "ompl_dqn/learning/ObservationEncoder.h"
#include "ompl_dqn/maps/GridSearch.h"
#include "ompl_dqn/maps/RandomWorld.h"
#include "ompl_dqn/plugin/DQNPlanner.h"
#include "ompl_dqn/plugin/GridSetup.h"

using namespace ompl_dqn;

namespace {

const std::string kShipped = OMPL_DQN_SOURCE_MODEL;
const std::string kShippedFast = OMPL_DQN_SOURCE_FAST_MODEL;

std::string recorded(const learning::Model& m, const std::string& key) {
  const auto it = m.metadata.find(key);
  return it == m.metadata.end() ? std::string("(not recorded)") : it->second;
}

// A SimpleSetup on world \p w whose planner is a DQNPlanner of the shipped model \p file with the search
// fallback.
std::pair<ompl::geometric::SimpleSetupPtr, std::shared_ptr<plugin::DQNPlanner>> shippedPlanner(
    const maps::RandomWorld& w, const std::string& file = kShipped) {
  auto ss = plugin::makeGridSetup(std::make_shared<maps::OccupancyGrid>(w.grid), w.start, w.goal);
  auto planner = std::make_shared<plugin::DQNPlanner>(ss->getSpaceInformation());
  planner->setModel(file);
  planner->setFallback("search");
  ss->setPlanner(planner);
  return {ss, planner};
}

void expectRecordedOptionsMatch(const std::string& file) {
  SCOPED_TRACE(file);
  const learning::Model m = learning::loadModel(file);
  const learning::EncoderConfig& e = m.encoder;
  EXPECT_EQ(recorded(m, "window_radius"), std::to_string(e.radius));
  EXPECT_EQ(recorded(m, "visited_channel"), e.visitedChannel ? "1" : "0");
  EXPECT_EQ(recorded(m, "visit_cap"), std::to_string(e.visitCap));
  // The format it was written in is one this build reads.
  const std::string format = recorded(m, "format");
  ASSERT_EQ(format.rfind("ompl_dqn model v", 0), 0u) << format;
  const int version = std::stoi(format.substr(16));
  EXPECT_GE(version, static_cast<int>(learning::kOldestModelVersion));
  EXPECT_LE(version, static_cast<int>(learning::kModelVersion));
  std::ifstream in(file, std::ios::binary);
  char header[12] = {};
  ASSERT_TRUE(in.read(header, sizeof header));
  std::uint32_t written = 0;  // the header's version, after the 8-byte magic
  std::memcpy(&written, header + 8, 4);
  EXPECT_EQ(static_cast<int>(written), version);
  EXPECT_EQ(recorded(m, "coarse_radius"), std::to_string(e.coarseRadius));
  EXPECT_EQ(recorded(m, "coarse_block"), std::to_string(e.coarseBlock));
  EXPECT_DOUBLE_EQ(std::stod(recorded(m, "distance_scale")), e.distanceScale);
  // Older trainers did not record the canonical frame as an option; where it is recorded it must agree.
  if (m.metadata.count("canonical_frame")) {
    EXPECT_EQ(recorded(m, "canonical_frame"), e.canonicalFrame ? "1" : "0");
  }
  if (m.metadata.count("prior_radius")) {
    EXPECT_EQ(recorded(m, "prior_radius"), std::to_string(e.priorRadius));
  }
  if (m.metadata.count("coarse_visited")) {
    EXPECT_EQ(recorded(m, "coarse_visited"), e.coarseVisited ? "1" : "0");
  }
  // The network: the encoder's inputs, the recorded hidden layers, the 8 moves.
  const std::vector<int> sizes = m.network.sizes();
  ASSERT_GE(sizes.size(), 2u);
  EXPECT_EQ(sizes.front(), learning::ObservationEncoder(e).size());
  EXPECT_EQ(sizes.back(), 8);
  std::string hidden;
  for (std::size_t i = 1; i + 1 < sizes.size(); ++i)
    hidden += (hidden.empty() ? "" : ",") + std::to_string(sizes[i]);
  EXPECT_EQ(recorded(m, "hidden"), hidden);
  EXPECT_EQ(recorded(m, "window_prior"), e.windowPrior ? "1" : "0");
}

}  // namespace

TEST(ShippedModel, LoadsAndItsRecordedOptionsMatchTheEncoderAndNetwork) {
  expectRecordedOptionsMatch(kShipped);
}

TEST(ShippedModel, TheFastModelLoadsWithoutTheWindowPriorAndItsRecordedOptionsMatch) {
  expectRecordedOptionsMatch(kShippedFast);
  const learning::Model m = learning::loadModel(kShippedFast);
  EXPECT_FALSE(m.encoder.windowPrior);
  EXPECT_EQ(m.network.sizes(), (std::vector<int>{m.network.sizes().front(), 64, 64, 8}));
}

TEST(ShippedModel, BothPlanEverySolvablePaperWorldWithTheSearchFallback) {
  for (const std::string& file : {kShipped, kShippedFast}) {
    maps::Rng rng(7);
    for (int i = 0; i < 20; ++i) {
      maps::RandomWorldOptions o = maps::complexWorld();
      o.solvableOnly = true;
      const auto [ss, planner] = shippedPlanner(maps::generateRandomWorld(o, rng), file);
      ASSERT_EQ(ss->solve(1.0), ompl::base::PlannerStatus::EXACT_SOLUTION) << file << " world " << i;
      EXPECT_TRUE(ss->getSolutionPath().check()) << file << " world " << i;
    }
  }
}

TEST(ShippedModel, ThePrecisionParameterSwitchesTheForwardPassAndRefusesOtherNames) {
  // float32 by default; int8 on request through OMPL's parameters, on the same solvable worlds the fallback
  // plans; a name other than the two leaves the value unchanged and setParam returns false.
  maps::Rng rng(8);
  for (int i = 0; i < 10; ++i) {
    maps::RandomWorldOptions o = maps::complexWorld();
    o.solvableOnly = true;
    const auto [ss, planner] = shippedPlanner(maps::generateRandomWorld(o, rng));
    EXPECT_EQ(planner->params().getParam("precision")->getValue(), "float32");
    EXPECT_TRUE(planner->params().setParam("precision", "int8"));
    EXPECT_FALSE(planner->params().setParam("precision", "fp16"));
    EXPECT_EQ(planner->getPrecision(), "int8");
    ASSERT_EQ(ss->solve(1.0), ompl::base::PlannerStatus::EXACT_SOLUTION) << "world " << i;
    EXPECT_TRUE(ss->getSolutionPath().check()) << "world " << i;
  }
}

TEST(ShippedModel, TheCorrectionScaleChangesTheRolloutsAndIsKeptAcrossModels) {
  // Without the fallback, scale 0 (the window prior alone) and 1 (the model) take other paths on some of 20
  // complex worlds; a scale set before the model applies to it, and to the next model loaded.
  maps::Rng rng(10);
  int differ = 0;
  for (int i = 0; i < 20; ++i) {
    maps::RandomWorldOptions o = maps::complexWorld();
    o.solvableOnly = true;
    const maps::RandomWorld w = maps::generateRandomWorld(o, rng);
    std::vector<std::size_t> steps;
    for (const double scale : {1.0, 0.0}) {
      auto ss = plugin::makeGridSetup(std::make_shared<maps::OccupancyGrid>(w.grid), w.start, w.goal);
      auto planner = std::make_shared<plugin::DQNPlanner>(ss->getSpaceInformation());
      planner->setCorrectionScale(scale);
      planner->setModel(kShipped);
      planner->setModel(kShipped);  // loaded once: kept, with its scale
      ss->setPlanner(planner);
      ss->solve(1.0);
      ompl::base::PlannerData data(ss->getSpaceInformation());
      planner->getPlannerData(data);
      steps.push_back(std::stoul(data.properties.at("steps INTEGER")) * 1000 +
                      std::stoul(data.properties.at("revisits INTEGER")));
    }
    differ += steps[0] != steps[1];
  }
  EXPECT_GT(differ, 0);
}

TEST(ShippedModel, TheCorrectionScaleParameterTakesZeroToFourAndPlans) {
  // 1 by default; 0 (the window prior alone) and 0.5 through OMPL's parameters, each planning the solvable
  // worlds with the fallback; out of range or not a number: setParam returns false and the value stays.
  maps::Rng rng(9);
  for (const char* scale : {"0", "0.5"}) {
    for (int i = 0; i < 5; ++i) {
      maps::RandomWorldOptions o = maps::complexWorld();
      o.solvableOnly = true;
      const auto [ss, planner] = shippedPlanner(maps::generateRandomWorld(o, rng));
      EXPECT_EQ(planner->getCorrectionScale(), 1.0);
      EXPECT_TRUE(planner->params().setParam("correction_scale", scale));
      EXPECT_FALSE(planner->params().setParam("correction_scale", "4.5"));
      EXPECT_FALSE(planner->params().setParam("correction_scale", "much"));
      EXPECT_EQ(planner->getCorrectionScale(), std::stod(scale));
      ASSERT_EQ(ss->solve(1.0), ompl::base::PlannerStatus::EXACT_SOLUTION) << scale << " world " << i;
      EXPECT_TRUE(ss->getSolutionPath().check());
    }
  }
}
