#include <gtest/gtest.h>

#include <map>

#include "ompl_dqn/learning/Replay.h"
#include "ompl_dqn/learning/Screening.h"

using namespace ompl_dqn;
using learning::screeningCode;

TEST(Screening, PaperFigure2GivesCode37) {
  // N = | 1 0 1 |   row 0 is y - 1, column 0 is x - 1
  //     | 0 0 0 |
  //     | 0 1 0 |
  maps::OccupancyGrid g(3, 3);
  g.set(0, 0, maps::CellState::Occupied);
  g.set(2, 0, maps::CellState::Occupied);
  g.set(1, 2, maps::CellState::Occupied);
  EXPECT_EQ(screeningCode(g, {1, 1}), 37);
}

TEST(Screening, OneHotNeighbourhoodsGiveThePowersOfTwoAtTheirPlaces) {
  const int expected[3][3] = {{1, 2, 4}, {128, 0, 8}, {64, 32, 16}};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      if (r == 1 && c == 1) continue;
      maps::OccupancyGrid g(3, 3);
      g.set(c, r, maps::CellState::Occupied);  // cell (x - 1 + c, y - 1 + r) around (1, 1)
      EXPECT_EQ(screeningCode(g, {1, 1}), expected[r][c]) << "row " << r << " column " << c;
    }
  maps::OccupancyGrid empty(3, 3);
  EXPECT_EQ(screeningCode(empty, {1, 1}), 0);
  // Out of bounds counts as obstacle: at the corner (0, 0), row y - 1 and column x - 1 are outside.
  EXPECT_EQ(screeningCode(empty, {0, 0}), 1 + 2 + 4 + 128 + 64);
  empty.set(2, 2, maps::CellState::Unknown);  // unknown counts as obstacle too
  EXPECT_EQ(screeningCode(empty, {1, 1}), 16);
}

namespace {
learning::TransitionStore storeWithCodes(const std::vector<int>& codes) {
  learning::TransitionStore s(codes.size(), 2);
  const float o[2] = {0, 0};
  for (std::size_t i = 0; i < codes.size(); ++i)
    s.push({o, o, static_cast<int>(i % 8), 0.0f, 0.0f, static_cast<std::uint8_t>(codes[i])});
  return s;
}
}  // namespace

TEST(Screening, ABatchNeverHoldsMoreThanTheCapPerKey) {
  std::vector<int> codes;
  for (int i = 0; i < 1000; ++i) codes.push_back(i % 10 == 0 ? 7 : (i % 3 == 0 ? 0 : 37));  // mostly 37 and 0
  const auto store = storeWithCodes(codes);
  std::mt19937_64 rng(1);
  std::vector<std::size_t> batch;
  for (int cap : {1, 2, 5}) {
    learning::ScreeningConfig c;
    c.maxPerKey = cap;
    learning::ScreenedReplay replay(c);
    for (int rep = 0; rep < 50; ++rep) {
      const learning::SampleStats st = replay.sample(store, 64, rng, batch);
      std::map<int, int> perCode;
      for (std::size_t i : batch) ++perCode[store.at(i).code];
      for (const auto& [code, n] : perCode) EXPECT_LE(n, cap) << "code " << code;
      EXPECT_EQ(batch.size(), static_cast<std::size_t>(3 * cap));  // three codes exist
      EXPECT_EQ(st.drawn, 256u);  // budget 4 x 64 spent: the batch cannot fill
      EXPECT_EQ(st.dropped, st.drawn - batch.size());
    }
  }
  learning::ScreeningConfig byAction;
  byAction.key = learning::ScreeningKey::CodeAndAction;
  learning::ScreenedReplay replay(byAction);
  replay.sample(store, 64, rng, batch);
  std::map<int, int> perKey;
  for (std::size_t i : batch) ++perKey[store.at(i).code * 8 + store.at(i).action];
  for (const auto& [key, n] : perKey) EXPECT_EQ(n, 1) << key;
  EXPECT_GT(batch.size(), 3u);
}

TEST(Replay, UniformSamplingHasTheRightFrequencies) {
  const auto store = storeWithCodes(std::vector<int>(10, 0));
  learning::UniformReplay replay;
  std::mt19937_64 rng(3);
  std::vector<int> hits(10, 0);
  std::vector<std::size_t> batch;
  for (int rep = 0; rep < 1000; ++rep) {
    replay.sample(store, 64, rng, batch);
    ASSERT_EQ(batch.size(), 64u);
    for (std::size_t i : batch) ++hits[i];
  }
  // 64000 draws, 6400 expected per index; 5 standard deviations is about 380.
  for (int h : hits) EXPECT_NEAR(h, 6400, 380);
  learning::TransitionStore empty(4, 2);
  EXPECT_THROW(replay.sample(empty, 8, rng, batch), std::logic_error);
}

TEST(Replay, StoreIsARingBuffer) {
  learning::TransitionStore s(3, 1);
  for (int i = 0; i < 5; ++i) {
    const float o = static_cast<float>(i);
    s.push({&o, &o, i % 8, float(i), 0.5f, 0});
  }
  EXPECT_EQ(s.size(), 3u);
  EXPECT_FLOAT_EQ(s.at(0).reward, 3.0f);  // slots 0 and 1 overwritten by transitions 3 and 4
  EXPECT_FLOAT_EQ(s.at(1).reward, 4.0f);
  EXPECT_FLOAT_EQ(s.at(2).reward, 2.0f);
  EXPECT_THROW(learning::ScreenedReplay(learning::ScreeningConfig{learning::ScreeningKey::Code, 0, 4.0}),
               std::invalid_argument);
}

#include "ompl_dqn/learning/NStepReturns.h"

TEST(NStepReturns, ReturnsAndDiscountsByHand) {
  // Rewards 1, 2, 4, 8 over a 4-step episode, gamma 0.5, n = 2; observation k is the value k.
  learning::TransitionStore store(10, 1);
  learning::NStepReturns n2(2, 0.5);
  const float o[5] = {0, 1, 2, 3, 4};
  const double r[4] = {1, 2, 4, 8};
  for (int k = 0; k < 4; ++k) n2.add(store, &o[k], k, r[k], 0, nullptr, &o[k + 1], false, k == 3);  // truncated
  ASSERT_EQ(store.size(), 4u);
  EXPECT_FLOAT_EQ(store.at(0).reward, 1 + 0.5f * 2);  // s0 -> s2
  EXPECT_FLOAT_EQ(store.at(0).discount, 0.25f);
  EXPECT_EQ(store.at(0).nextObservation[0], 2.0f);
  EXPECT_FLOAT_EQ(store.at(2).reward, 4 + 0.5f * 8);  // s2 -> s4
  EXPECT_FLOAT_EQ(store.at(3).reward, 8);             // s3 -> s4, one step left, still bootstraps
  EXPECT_FLOAT_EQ(store.at(3).discount, 0.5f);
  // The same episode ending in a terminal state: nothing bootstraps from s4.
  learning::TransitionStore t(10, 1);
  learning::NStepReturns again(2, 0.5);
  for (int k = 0; k < 4; ++k) again.add(t, &o[k], k, r[k], 0, 0, &o[k + 1], k == 3, k == 3);
  EXPECT_FLOAT_EQ(t.at(2).discount, 0.0f);
  EXPECT_FLOAT_EQ(t.at(3).discount, 0.0f);
  EXPECT_FLOAT_EQ(t.at(1).discount, 0.25f);  // s1 -> s3 is not terminal
  EXPECT_EQ(t.at(3).action, 3);
}
