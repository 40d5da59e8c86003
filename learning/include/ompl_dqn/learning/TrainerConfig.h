#pragma once
/// \file TrainerConfig.h
/// \brief Every option of a training run and its validation. The command-line names, defaults and ranges
/// of these options are declared once, in TrainingOptions.h.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "ompl_dqn/learning/DqnAgent.h"
#include "ompl_dqn/learning/GridMdp.h"
#include "ompl_dqn/learning/ObservationEncoder.h"
#include "ompl_dqn/learning/Replay.h"
#include "ompl_dqn/maps/OctoMapProjection.h"

namespace ompl_dqn::learning {

/// \brief Where training episodes come from.
struct TrainingMaps {
  int width{20};         ///< Random world width.
  int height{20};        ///< Random world height.
  int minObstacles{0};   ///< Obstacles of a random world are drawn uniformly in [min, max]
  int maxObstacles{75};  ///< (the paper's two kinds: 40 simple, 75 complex).
  int pool{0};  ///< Random worlds generated once, written as .bt and read back (0: a fresh world in memory
                ///< every episode, so that no training map is seen twice).
  std::vector<std::string> octomapFiles;  ///< Real .bt/.ot maps (e.g. geb079.bt), random start/goal pairs.
  maps::OctoMapProjection projection;     ///< How the real maps are projected.
  double octomapShare{0.0};               ///< Fraction of episodes on the real maps (when given).
  /// \brief "paper": the random worlds above; "general": the mixture of MapMixture.h (generated families,
  /// geb079's crops and the user's files), pairs over free space.
  std::string mapSet{"general"};
  /// \brief general: sides of generated maps are drawn in [16, maxSide]. 128 (with 15000 episodes) rather
  /// than 64 (with 6000) was chosen on evaluation maps (ompl_dqn_targets --seed 77, 400 maps a set, three
  /// training seeds; README, "Training").
  int maxSide{128};
  /// \brief general: each generated map and geb079 crop is drawn at k x k cells a cell (maps::refineGrid), k
  /// uniform in [1, maxRefine] (and at most maxSide / 16): the same places at finer resolutions, as users'
  /// maps come at 0.05 m as well as 0.1 m. A family map is generated at sides in [16, maxSide / k] first, so
  /// sides stay within maxSide; a crop is taken from the scan refined by k. 1: every map at its own cells.
  int maxRefine{1};
  /// \brief general: generated maps (families and geb079 crops) written as .bt. 1000 rather than 300 was
  /// chosen on evaluation maps (ompl_dqn_targets --seed 77, 400 maps a set, three training seeds): mazes
  /// 64 x 64 rose from 18.4 to 20.4 %, the other families level.
  int familyPool{1000};
  std::vector<std::string> userFiles;  ///< general: the user's maps (any format maps::loadMap reads).
  double userShare{0.0};               ///< general: fraction of episodes on the user's maps (when given).
  /// \brief True for the general map set.
  bool general() const { return mapSet == "general"; }
  /// \brief Throws std::invalid_argument naming the option.
  void validate() const;
};

/// \brief The general planner's observation: the canonical frame, the window prior and a visited channel
/// that counts up to 4 visits. The count was chosen on evaluation maps (ompl_dqn_targets --seed 77, 200 maps
/// a set): against the binary channel it raised mazes from 33.5 to 49.0 % (32 x 32) and 7.0 to 20.5 %
/// (64 x 64) and corridors from 88.0 to 98.0 % and 80.5 to 99.0 %, where the binary channel left the policy
/// caught in loops it could not see; a cap of 8 did no better (mazes 49.5 / 16.0 %).
inline EncoderConfig generalEncoder() {
  EncoderConfig e;
  e.canonicalFrame = true;
  e.windowPrior = true;
  e.visitCap = 4;
  return e;
}

/// \brief The cells the general planner's exact-cost labels charge a move per visit of its target cell:
/// three times the window prior's 0.5. Chosen on evaluation maps (ompl_dqn_targets --seed 77, 400 maps a
/// set, mean of three training seeds): against 0.5 it raised mazes from 46.3 / 15.5 to 52.3 / 18.4 %
/// (32 / 64) and corridors from 97.3 / 94.7 to 98.9 / 98.3 %, with no family lower.
inline constexpr double kLabelVisitPenalty = 1.5;

/// \brief The general planner's learner: DQN with the regret loss towards the grid's exact move costs
/// (weight 10), whose labels charge visited cells (kLabelVisitPenalty a visit). Both chosen on evaluation
/// maps (ompl_dqn_targets --seed 77): the regret loss beat the large-margin loss at weight 10 on every map
/// set; labels that charge the visits raised validation from 0.75 to 0.87 and beat the labels without them
/// on 9 of 13 sets. results/general/TARGETS.md lists each ablated.
inline AgentConfig generalAgent() {
  AgentConfig a;
  a.regretWeight = 10.0;
  a.labelVisitPenalty = kLabelVisitPenalty;
  return a;
}

/// \brief The training episodes of the paper comparison (paperWorlds(), paper() and --paper): its worlds are
/// 20 x 20.
inline constexpr int kPaperWorldsEpisodes = 6000;
/// \brief Its model selection: kPaperWorldsEvalMaps unseen paper maps every kPaperWorldsEvalEvery episodes.
inline constexpr int kPaperWorldsEvalMaps = 100;
inline constexpr int kPaperWorldsEvalEvery = 100;
/// \brief The most training episodes a run (train --episodes, reproduce --episodes) may ask for.
inline constexpr int kMaxEpisodes = 100000000;

/// \brief Every option of a training run. Each component validates its own part. The defaults train the
/// general planner (the map mixture, pairs over free space, the canonical frame, the window prior and the
/// regret loss); paperWorlds() is the DQN of the paper comparison, paper() the paper as written.
struct TrainerConfig {
  /// \brief Episodes to run: the general planner's 15000 (about 11 minutes on one core); the paper-world
  /// settings' kPaperWorldsEpisodes.
  int episodes{15000};
  std::uint64_t seed{1};           ///< The one seed of the run.
  std::string replay{"screened"};  ///< "uniform" (the paper's DQN) or "screened".
  /// \brief Screening rule. The general planner screens on the code and the action (chosen on evaluation seed
  /// 77: the code alone drops maze and corridor samples, whose 3 x 3 codes repeat); paperWorlds() and paper()
  /// keep the paper's code alone.
  ScreeningConfig screening{ScreeningKey::CodeAndAction};
  std::size_t bufferCapacity{50000};  ///< Replay buffer size (the paper's N).
  std::size_t batchSize{64};          ///< Minibatch size.
  int updateEvery{1};                 ///< Environment steps between updates (k).
  std::size_t warmup{1000};           ///< Transitions stored before the first update.
  int nStep{1};                       ///< n-step returns (1: one-step TD).
  bool hindsight{false};              ///< Also store each episode relabelled with its final cell as goal.
  /// \brief Train on corner-to-corner pairs, as the paper tests (start top-left, goal bottom-right), instead
  /// of pairs drawn over free space. With reward (1) the start-goal distance c scales every penalty, and only
  /// long pairs keep detours cheap; safe exploration (epsilon.safeShare) is what lets such episodes reach
  /// the goal at all.
  bool fixedCorners{false};
  /// \brief With fixedCorners: 1 uses only the paper's orientation; 4 draws one of the map's four diagonals
  /// and directions each episode (goals in every direction, the same distance structure).
  int cornerOrientations{1};
  bool curriculum{false};       ///< Start/goal distance grows over the first curriculumShare of episodes.
  double curriculumShare{0.5};  ///< Fraction of the episodes over which the curriculum widens.
  double curriculumStart{3.0};  ///< Largest start-goal distance (cells) at episode 0.
  /// \brief Smallest start-goal distance (cells, as the crow flies) of a drawn pair, capped by the
  /// curriculum's largest. Reward (1) scales deviations by that distance c, so very near pairs make every
  /// detour cost the full -1 a step.
  double minPairDistance{0.0};
  EncoderConfig encoder{generalEncoder()};  ///< Observation.
  AgentConfig agent{generalAgent()};        ///< Learner.
  /// \brief The learning rate falls linearly from agent.adam.learningRate at the first episode to this
  /// fraction of it at the last (1: constant). Late small steps keep the greedy policy from flipping between
  /// evaluations: its action gaps are a few hundredths far from the goal.
  double learningRateEnd{0.05};
  /// \brief Polyak averaging: after every update the averaged network moves a fraction tau towards the online
  /// one; evaluations, the best network and the model use the average (0: off, the online network is used).
  double weightAverage{0.0};
  EpsilonSchedule epsilon;  ///< Exploration.
  /// \brief Reward and step limit. Its gamma (the progress term's discount) must equal agent.gamma, the
  /// one discount of the run: validate() refuses a mismatch, setGamma() sets both.
  MdpConfig mdp;
  TrainingMaps maps;  ///< Training set.
  /// \brief Episodes between greedy evaluations (0: never). With evalMaps, how well the kept network is
  /// chosen: the best of many evaluations on few queries is mostly the luckiest. 400 queries every 300
  /// episodes (20 evaluations in 6000 episodes) rather than 100 every 100 was chosen on evaluation maps
  /// (ompl_dqn_targets --seed 77, 400 maps a set, three training seeds): rooms 87.3 -> 89.3 / 67.8 -> 70.4 %
  /// (32 / 64), offices 84.7 -> 85.9 / 63.5 -> 64.6, mazes 51.7 -> 53.5 / 20.4 -> 18.7.
  int evalEvery{300};
  /// \brief Evaluation queries: unseen solvable paper maps (half complex, half simple), or with the general
  /// map set queries drawn from the training mixture.
  int evalMaps{400};
  /// \brief The evaluations roll the policy out with the planner's safeguards, the success that the general
  /// planner's targets measure, so that the kept network is the one best at it (false: plain greedy, as the
  /// paper evaluates).
  bool evalSafeguards{false};
  std::uint64_t evalSeed{1000003};  ///< Seed of the evaluation maps (never used for training maps).
  int evalObstacles{0};      ///< Obstacles of the evaluation maps (0: alternately complex 75 and simple 40).
  int checkpointEvery{500};  ///< Episodes between checkpoints (0: only at the end and on interrupt).
  std::string output;        ///< Model file; the log is OUTPUT.csv, the checkpoint OUTPUT.ckpt.
  /// \brief Throws std::invalid_argument naming the option (batch larger than the buffer, ...).
  void validate() const;
  /// \brief Sets the discount of the learner and of the progress term (they are one value).
  void setGamma(double gamma);
  /// \brief The learning rate of episode \p episode (0-based): falls linearly from agent.adam.learningRate
  /// to learningRateEnd times it at the last episode.
  double learningRate(int episode) const;
  /// \brief The paper's setting exactly as written: fixed corners, reward (1) alone, squared loss, no Double
  /// DQN, no curriculum, no hindsight, one-step targets.
  static TrainerConfig paper();
  /// \brief The DQN of the paper comparison (reproduce's curriculum and defaults settings, the project's
  /// defaults before the general planner): the paper's 20 x 20 random worlds, corner pairs, the world frame,
  /// no window prior, no exact-cost loss (regret or margin); the rest as the defaults.
  static TrainerConfig paperWorlds();
};

/// \brief Every option of \p config that shapes a run, as (name, value) text: the model's metadata and the
/// checkpoint's fingerprint.
std::vector<std::pair<std::string, std::string>> describeConfig(const TrainerConfig& config);

}  // namespace ompl_dqn::learning
