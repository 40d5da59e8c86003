#include "ompl_dqn/learning/TrainingOptions.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "ompl_dqn/learning/ModelFile.h"
#include "ompl_dqn/maps/MapFamilies.h"
#include "ompl_dqn/maps/MapFile.h"

namespace ompl_dqn::learning {

static_assert(kMaxHiddenLayers + 1 <= static_cast<int>(kMaxLayers),
              "the model loader must read every network");
static_assert(kMaxHiddenWidth <= static_cast<int>(kMaxLayerWidth), "the model loader must read every layer");

namespace {

// A field of TrainerConfig, for const and mutable configs alike.
#define FIELD(member) \
  [](auto& c) -> auto& { return c.member; }

using Pairs = std::vector<std::pair<std::string, std::string>>;

constexpr const char* kRun = "Run";
constexpr const char* kLearner = "Learner";
constexpr const char* kEnvironment = "Environment and observation";

// Shortest text that reads back as the same double.
std::string shortest(double v) {
  for (int precision = 6; precision <= 17; ++precision) {
    std::ostringstream s;
    s.precision(precision);
    s << v;
    if (std::strtod(s.str().c_str(), nullptr) == v || precision == 17) return s.str();
  }
  return {};
}

// The metadata's number text (full precision, as model files have always recorded it).
std::string full(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

std::string bound(long double v) {
  if (v == static_cast<long double>(std::numeric_limits<std::uint64_t>::max())) return "2^64-1";
  if (v == std::floor(v) && std::fabs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  return shortest(static_cast<double>(v));
}

[[noreturn]] void refuse(const std::string& name, const std::string& what, const std::string& text) {
  throw std::invalid_argument("--" + name + " must be " + what + ", got '" + text + "'");
}

// Integers: digits with an optional sign (a '-' for an unsigned field is out of its range, never wrapped).
long double parseInteger(const std::string& name, const std::string& text, long double lo, long double hi) {
  const std::string what = "an integer in [" + bound(lo) + ", " + bound(hi) + "]";
  if (text.empty()) refuse(name, what, text);
  const std::size_t i = text[0] == '-' || text[0] == '+' ? 1 : 0;
  if (i == text.size()) refuse(name, what, text);
  for (std::size_t k = i; k < text.size(); ++k)
    if (text[k] < '0' || text[k] > '9') refuse(name, what, text);
  errno = 0;
  const unsigned long long magnitude = std::strtoull(text.c_str() + i, nullptr, 10);
  if (errno == ERANGE) refuse(name, what, text);
  const long double v = text[0] == '-' ? -static_cast<long double>(magnitude) : magnitude;
  if (v < lo || v > hi) refuse(name, what, text);
  return v;
}

// Reals: finite, in [lo, hi] or with open ends.
double parseReal(const std::string& name, const std::string& text, double lo, double hi, bool loOpen,
                 bool hiOpen) {
  const std::string what = std::string("a number in ") + (loOpen ? "(" : "[") + shortest(lo) + ", " +
                           shortest(hi) + (hiOpen ? ")" : "]");
  char* end = nullptr;
  errno = 0;
  const double v = text.empty() ? 0.0 : std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v) || errno == ERANGE)
    refuse(name, what, text);
  if (v < lo || v > hi || (loOpen && v == lo) || (hiOpen && v == hi)) refuse(name, what, text);
  return v;
}

bool parseOnOff(const std::string& name, const std::string& text) {
  if (text == "on" || text == "1" || text == "true") return true;
  if (text == "off" || text == "0" || text == "false") return false;
  refuse(name, "on or off", text);
}

std::string onOff(bool b) { return b ? "on" : "off"; }

template <typename T>
std::string integerText(T v) {
  return std::to_string(v);
}

// An option whose parsing and metadata are written out by the caller.
TrainingOption custom(const char* name, const char* group, const std::string& help) {
  TrainingOption o;
  o.name = name;
  o.group = group;
  o.help = help;
  return o;
}

// An integer field in [lo, hi].
template <typename Field>
TrainingOption integer(const char* name, const char* key, Field field, long double lo, long double hi,
                       const char* group, const std::string& help) {
  TrainingOption o;
  o.name = name;
  o.group = group;
  o.help = help + " [" + bound(lo) + ", " + bound(hi) + "]";
  o.show = [field](const TrainerConfig& c) { return integerText(field(c)); };
  o.set = [=](TrainerConfig& c, const std::string& t) {
    using T = std::remove_reference_t<decltype(field(c))>;
    field(c) = static_cast<T>(parseInteger(name, t, lo, hi));
  };
  if (*key) o.describe = [=](const TrainerConfig& c) { return Pairs{{key, integerText(field(c))}}; };
  return o;
}

// A real field in [lo, hi] (or with open ends).
template <typename Field>
TrainingOption real(const char* name, const char* key, Field field, double lo, double hi, bool loOpen,
                    bool hiOpen, const char* group, const std::string& help) {
  TrainingOption o;
  o.name = name;
  o.group = group;
  o.help = help + " " + (loOpen ? "(" : "[") + shortest(lo) + ", " + shortest(hi) + (hiOpen ? ")" : "]");
  o.show = [field](const TrainerConfig& c) { return shortest(field(c)); };
  o.set = [=](TrainerConfig& c, const std::string& t) {
    field(c) = parseReal(name, t, lo, hi, loOpen, hiOpen);
  };
  if (*key) o.describe = [=](const TrainerConfig& c) { return Pairs{{key, full(field(c))}}; };
  return o;
}

// An on/off field.
template <typename Field>
TrainingOption flag(const char* name, const char* key, Field field, const char* group,
                    const std::string& help) {
  TrainingOption o;
  o.name = name;
  o.group = group;
  o.help = help + ": on or off";
  o.show = [field](const TrainerConfig& c) { return onOff(field(c)); };
  o.set = [=](TrainerConfig& c, const std::string& t) { field(c) = parseOnOff(name, t); };
  o.describe = [=](const TrainerConfig& c) { return Pairs{{key, std::to_string(field(c))}}; };
  return o;
}

// One of a few words, with the field's value as \p get gives it and set by \p put; its metadata is
// (key, word) unless \p describe says otherwise.
TrainingOption choice(const char* name, const char* key, const char* group, const std::string& help,
                      const std::vector<std::string>& words,
                      std::function<std::string(const TrainerConfig&)> get,
                      std::function<void(TrainerConfig&, const std::string&)> put,
                      std::function<Pairs(const TrainerConfig&)> describe = {}) {
  std::string list;
  for (std::size_t i = 0; i < words.size(); ++i)
    list += (i == 0 ? "" : i + 1 == words.size() ? " or " : ", ") + words[i];
  TrainingOption o;
  o.name = name;
  o.group = group;
  o.help = help + ": " + list;
  o.show = get;
  o.set = [=](TrainerConfig& c, const std::string& t) {
    for (const std::string& w : words)
      if (t == w) return put(c, t);
    refuse(name, list, t);
  };
  o.describe = describe ? std::move(describe) : [=](const TrainerConfig& c) { return Pairs{{key, get(c)}}; };
  return o;
}

// A repeatable file option: each value is appended to the list \p files gives; the first one sets the share
// \p share gives to 0.5 when it is still 0. Its metadata is (key, the files joined by commas).
template <typename Files, typename Share>
TrainingOption fileList(const char* name, const char* key, Files files, Share share,
                        const std::string& help) {
  TrainingOption o = custom(name, kEnvironment, help);
  o.repeatable = true;
  o.show = [](const TrainerConfig&) { return std::string(); };
  o.set = [=](TrainerConfig& c, const std::string& v) {
    if (v.empty()) refuse(name, "a file name", v);
    if (files(c).empty() && share(c) == 0.0) share(c) = 0.5;
    files(c).push_back(v);
  };
  o.describe = [=](const TrainerConfig& c) {
    std::string joined;
    for (const auto& f : files(c)) joined += (joined.empty() ? "" : ",") + f;
    return Pairs{{key, joined}};
  };
  return o;
}

std::string pairsWord(const TrainerConfig& c) {
  return c.fixedCorners ? (c.cornerOrientations == 4 ? "corners" : "paper") : "free";
}

std::vector<int> parseHidden(const std::string& text) {
  const std::string what = "1 to " + std::to_string(kMaxHiddenLayers) + " layer sizes in [1, " +
                           std::to_string(kMaxHiddenWidth) + "] like 128,128";
  std::vector<int> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (out.size() == static_cast<std::size_t>(kMaxHiddenLayers)) refuse("hidden", what, text);
    try {
      out.push_back(static_cast<int>(parseInteger("hidden", item, 1, kMaxHiddenWidth)));
    } catch (const std::invalid_argument&) {
      refuse("hidden", what, text);
    }
  }
  if (out.empty() || (!text.empty() && text.back() == ',')) refuse("hidden", what, text);
  return out;
}

std::string hiddenText(const std::vector<int>& sizes) {
  std::string s;
  for (int h : sizes) s += (s.empty() ? "" : ",") + std::to_string(h);
  return s;
}

std::vector<TrainingOption> makeTable() {
  constexpr long double kEpisodes = kMaxEpisodes, kSteps = 1e12,
                        kU64 = std::numeric_limits<std::uint64_t>::max();
  constexpr double kBig = 1e6;
  std::vector<TrainingOption> t;
  // Run.
  {
    TrainingOption o =
        custom("output", kRun,
               "model file; OUTPUT.csv, OUTPUT.ckpt, OUTPUT.png (and OUTPUT.maps/ with --pool) beside it");
    o.show = [](const TrainerConfig& c) { return c.output; };
    o.set = [](TrainerConfig& c, const std::string& v) {
      if (v.empty() || v.back() == '/') refuse("output", "a file name", v);
      c.output = v;
    };
    t.push_back(o);
  }
  t.push_back(integer("episodes", "", FIELD(episodes), 1, kEpisodes, kRun, "episodes to train"));
  t.back().paper = std::to_string(kPaperWorldsEpisodes);
  t.push_back(integer("seed", "seed", FIELD(seed), 0, kU64, kRun, "the one seed of the run"));
  t.push_back(choice(
      "replay", "replay", kRun, "uniform (the paper's DQN) or screened replay", {"uniform", "screened"},
      [](const TrainerConfig& c) { return c.replay; },
      [](TrainerConfig& c, const std::string& v) { c.replay = v; }));
  t.push_back(choice(
      "screen-key", "screening_key", kLearner, "screening key", {"code", "code+action"},
      [](const TrainerConfig& c) { return c.screening.key == ScreeningKey::Code ? "code" : "code+action"; },
      [](TrainerConfig& c, const std::string& v) {
        c.screening.key = v == "code" ? ScreeningKey::Code : ScreeningKey::CodeAndAction;
      }));
  t.back().paper = "code";
  t.push_back(integer("max-per-code", "screening_max_per_key", FIELD(screening.maxPerKey), 1, 4096, kLearner,
                      "samples of one key in a batch"));
  t.push_back(real("draw-budget", "screening_draw_budget", FIELD(screening.drawBudget), 1, 1000, false, false,
                   kLearner, "candidates drawn per batch slot at most"));
  t.push_back(integer("buffer", "buffer", FIELD(bufferCapacity), 1, 10000000, kLearner,
                      "replay capacity (N; at most 4 GiB of transitions)"));
  t.push_back(integer("batch", "batch", FIELD(batchSize), 1, 4096, kLearner, "minibatch size"));
  t.push_back(integer("update-every", "update_every", FIELD(updateEvery), 1, 1000000, kLearner,
                      "environment steps between updates (k)"));
  t.push_back(integer("warmup", "warmup", FIELD(warmup), 0, 10000000, kLearner,
                      "transitions before the first update (at most --buffer)"));
  t.push_back(integer("n-step", "n_step", FIELD(nStep), 1, 64, kLearner, "n-step returns"));
  t.back().paper = "1";
  t.push_back(flag("hindsight", "hindsight", FIELD(hindsight), kLearner,
                   "relabel failed episodes with their final cell"));
  t.back().paper = "off";
  t.push_back(choice(
      "map-set", "", kEnvironment,
      "training maps: paper (random worlds, see --size) or general (generated families at sides up to "
      "--max-size and geb079's crops, written as .bt and read back, with the --maps files; pairs over free "
      "space, validation drawn from the same mixture)",
      {"paper", "general"}, [](const TrainerConfig& c) { return c.maps.mapSet; },
      [](TrainerConfig& c, const std::string& v) {
        c.maps.mapSet = v;
        if (c.maps.general()) c.fixedCorners = false;
      },
      [](const TrainerConfig& c) {
        if (!c.maps.general()) return Pairs{};
        Pairs p{{"map_set", c.maps.mapSet},
                {"max_side", std::to_string(c.maps.maxSide)},
                {"family_pool", std::to_string(c.maps.familyPool)}};
        // Only when asked for, so that the runs before --refine-max keep their fingerprints.
        if (c.maps.maxRefine > 1) p.emplace_back("refine_max", std::to_string(c.maps.maxRefine));
        return p;
      }));
  t.back().paper = "paper";
  t.push_back(choice(
      "pairs", "", kEnvironment,
      "training start/goal pairs: paper (top-left to bottom-right), corners (one of the four diagonals each "
      "episode) or free (drawn over free space, see --curriculum)",
      {"paper", "corners", "free"}, pairsWord,
      [](TrainerConfig& c, const std::string& v) {
        c.fixedCorners = v != "free";
        c.cornerOrientations = v == "corners" ? 4 : 1;
      },
      [](const TrainerConfig& c) {
        return Pairs{{"fixed_corners", std::to_string(c.fixedCorners)},
                     {"corner_orientations", std::to_string(c.cornerOrientations)}};
      }));
  t.back().paper = "paper";
  t.push_back(
      flag("curriculum", "curriculum", FIELD(curriculum), kEnvironment, "start/goal distance curriculum"));
  t.back().paper = "off";
  t.push_back(real("curriculum-share", "curriculum_share", FIELD(curriculumShare), 0, 1, true, false,
                   kEnvironment, "fraction of the episodes over which the curriculum widens"));
  t.push_back(real("curriculum-start", "curriculum_start", FIELD(curriculumStart), 1, 1e4, false, false,
                   kEnvironment, "largest start-goal distance (cells) at the first episode"));
  t.push_back(real("min-pair-distance", "min_pair_distance", FIELD(minPairDistance), 0, 1e4, false, false,
                   kEnvironment,
                   "smallest start-goal distance (cells) of a training pair (below the world's diagonal)"));
  t.push_back(integer("radius", "window_radius", FIELD(encoder.radius), 1, 32, kEnvironment,
                      "observation window radius"));
  t.push_back(flag("visited", "visited_channel", FIELD(encoder.visitedChannel), kEnvironment,
                   "visited-cells channel"));
  t.push_back(integer("visit-cap", "visit_cap", FIELD(encoder.visitCap), 1, kMaxVisitCap, kEnvironment,
                      "visits at which the visited channel saturates: it reads min(visits, N) / N (1: 1 "
                      "where visited)"));
  t.back().paper = "1";
  t.push_back(real("distance-scale", "distance_scale", FIELD(encoder.distanceScale), 0, kBig, true, false,
                   kEnvironment, "distance (cells) at which the goal-distance feature saturates"));
  t.push_back(integer("coarse-radius", "coarse_radius", FIELD(encoder.coarseRadius), 0, 16, kEnvironment,
                      "coarse view: (2K+1)^2 blocks around the agent (0: off)"));
  t.push_back(integer("coarse-block", "coarse_block", FIELD(encoder.coarseBlock), 1, 64, kEnvironment,
                      "cells a side of a coarse block"));
  t.push_back(flag("coarse-visited", "coarse_visited", FIELD(encoder.coarseVisited), kEnvironment,
                   "with the coarse view: a second coarse channel, each block's mean visited-channel value "
                   "(with --visit-cap 1 the fraction of its cells already visited: the rollout's memory "
                   "beyond the window)"));
  t.push_back(flag("canonical-frame", "canonical_frame", FIELD(encoder.canonicalFrame), kEnvironment,
                   "encode every state rotated/reflected so that the goal lies in one octant (one policy, "
                   "exactly equivariant under the grid's 8 symmetries)"));
  t.back().paper = "off";
  t.push_back(
      flag("window-prior", "window_prior", FIELD(encoder.windowPrior), kEnvironment,
           "the window control's move scores (Dijkstra inside the window, octile distance on) as 8 more "
           "inputs that the network adds to its outputs: it learns a correction of the window search"));
  t.back().paper = "off";
  t.push_back(integer("prior-radius", "prior_radius", FIELD(encoder.priorRadius), 0, 32, kEnvironment,
                      "radius of the window prior's search, at most --radius (0: the window's): a smaller "
                      "search is a cheaper step (1: the moves' own octile distances and visited penalties)"));
  // Recorded only when set, so that the runs before --prior-radius keep their fingerprints (and resume).
  t.back().describe = [](const TrainerConfig& c) {
    return c.encoder.priorRadius > 0 ? Pairs{{"prior_radius", std::to_string(c.encoder.priorRadius)}}
                                     : Pairs{};
  };
  {
    TrainingOption o = custom("hidden", kLearner,
                              "hidden layer sizes: 1 to " + std::to_string(kMaxHiddenLayers) +
                                  " sizes in [1, " + std::to_string(kMaxHiddenWidth) + "]");
    o.show = [](const TrainerConfig& c) { return hiddenText(c.agent.hidden); };
    o.set = [](TrainerConfig& c, const std::string& v) { c.agent.hidden = parseHidden(v); };
    o.describe = [](const TrainerConfig& c) { return Pairs{{"hidden", hiddenText(c.agent.hidden)}}; };
    t.push_back(o);
  }
  t.push_back(real("lr", "learning_rate", FIELD(agent.adam.learningRate), 0, kBig, true, false, kLearner,
                   "Adam learning rate"));
  t.push_back(real("lr-end", "learning_rate_end", FIELD(learningRateEnd), 0, 1, true, false, kLearner,
                   "learning rate at the last episode, as a fraction of --lr (linear decay; 1: constant)"));
  t.back().paper = "1";
  t.push_back(real("weight-average", "weight_average", FIELD(weightAverage), 0, 1, false, true, kLearner,
                   "Polyak averaging tau of the evaluated and saved network (0: off)"));
  t.back().paper = "0";
  {
    TrainingOption o = real("gamma", "gamma", FIELD(agent.gamma), 0, 1, true, false, kLearner,
                            "discount (of the learner and of the progress term)");
    o.set = [](TrainerConfig& c, const std::string& v) {
      c.setGamma(parseReal("gamma", v, 0, 1, true, false));
    };
    t.push_back(o);
  }
  t.push_back(choice(
      "loss", "loss", kLearner, "TD loss (the paper's step 5)", {"huber", "squared"},
      [](const TrainerConfig& c) { return c.agent.loss == TdLoss::Huber ? "huber" : "squared"; },
      [](TrainerConfig& c, const std::string& v) {
        c.agent.loss = v == "huber" ? TdLoss::Huber : TdLoss::Squared;
      }));
  t.back().paper = "squared";
  t.push_back(real("grad-clip", "gradient_clip", FIELD(agent.gradientClip), 0, kBig, false, false, kLearner,
                   "gradient-norm limit (0: none)"));
  t.push_back(integer("target-sync", "target_sync", FIELD(agent.targetSync), 1, kEpisodes, kLearner,
                      "updates between target syncs (M)"));
  t.push_back(flag("double-dqn", "double_dqn", FIELD(agent.doubleDqn), kLearner, "Double DQN targets"));
  t.back().paper = "off";
  t.push_back(flag("dueling", "dueling", FIELD(agent.dueling), kLearner,
                   "dueling head (Wang et al., 2016): the last hidden layer feeds a value and 8 advantages, "
                   "Q = V + A - mean(A)"));
  t.back().paper = "off";
  t.push_back(real("advantage-learning", "advantage_learning", FIELD(agent.advantageLearning), 0, 1, false,
                   true, kLearner, "alpha of advantage learning, which widens action gaps (0: plain DQN)"));
  t.back().paper = "0";
  t.push_back(real("margin-weight", "margin_weight", FIELD(agent.marginWeight), 0, 1000, false, false,
                   kLearner,
                   "lambda of the large-margin loss towards the grid's optimal moves (DQfD; every visited "
                   "state labelled by a reverse Dijkstra from the goal, training only; 0: plain DQN)"));
  t.back().paper = "0";
  t.push_back(real("margin", "margin", FIELD(agent.margin), 0, 1000, true, false, kLearner,
                   "how far an optimal move must score above every other (the margin loss's l)"));
  t.push_back(real("regret-weight", "regret_weight", FIELD(agent.regretWeight), 0, 1000, false, false,
                   kLearner,
                   "weight of the regret loss: every move's score below the best optimal move's by its "
                   "exact cost regret in cells (same labels as the margin loss; 0: off)"));
  t.back().paper = "0";
  t.push_back(real("label-visit-penalty", "label_visit_penalty", FIELD(agent.labelVisitPenalty), 0, 8, false,
                   false, kLearner,
                   "cells the exact-cost labels add per visit of a move's target cell, as the window prior's "
                   "search does with 0.5 (0: labels ignore the visited cells)"));
  t.back().paper = "0";
  t.push_back(real("correction-shrinkage", "correction_shrinkage", FIELD(agent.correctionShrinkage), 0, 1000,
                   false, false, kLearner,
                   "weight of a loss that pulls the network's correction of the window prior towards no "
                   "preference between moves (0: off)"));
  t.push_back(integer("label-horizon", "label_horizon", FIELD(agent.labelHorizon), 0, 32, kLearner,
                      "cells around the labelled cell that the exact-cost labels see, free space assumed "
                      "beyond (the window control's search at that radius; 0: the whole map)"));
  t.push_back(real("epsilon-start", "epsilon_start", FIELD(epsilon.start), 0, 1, false, false, kLearner,
                   "initial exploration"));
  t.push_back(real("epsilon-end", "epsilon_end", FIELD(epsilon.end), 0, 1, false, false, kLearner,
                   "final exploration"));
  t.push_back(integer("epsilon-decay", "epsilon_decay_steps", FIELD(epsilon.decaySteps), 1, kSteps, kLearner,
                      "environment steps of the decay"));
  {
    TrainingOption o = flag("epsilon-exponential", "epsilon_exponential", FIELD(epsilon.exponential),
                            kLearner, "exponential instead of linear decay");
    o.isSwitch = true;
    o.help = "exponential instead of linear decay";
    t.push_back(o);
  }
  t.push_back(real("safe-exploration", "epsilon_safe_share", FIELD(epsilon.safeShare), 0, 1, false, false,
                   kLearner,
                   "probability that an exploratory move is drawn among the moves that do not collide"));
  t.back().paper = "0";
  t.push_back(integer("max-steps", "max_steps", FIELD(mdp.maxSteps), 0, 100000, kEnvironment,
                      "step limit (0: 4 * (W + H))"));
  t.push_back(flag("progress-term", "progress_term", FIELD(mdp.progressTerm), kEnvironment,
                   "potential-based progress term"));
  t.back().paper = "off";
  t.push_back(real("progress-scale", "progress_scale", FIELD(mdp.progressScale), 0, kBig, false, false,
                   kEnvironment, "k of the potential -k b / c"));
  t.push_back(real("step-cost", "step_cost", FIELD(mdp.stepCost), 0, 1, false, false, kEnvironment,
                   "reward paid per cell of path length by every move that does not collide (0: none)"));
  t.back().paper = "0";
  t.push_back(choice(
      "potential", "", kEnvironment,
      "b of the potential: euclidean (as the crow flies) or geodesic (along the grid, training only)",
      {"euclidean", "geodesic"},
      [](const TrainerConfig& c) { return c.mdp.geodesicPotential ? "geodesic" : "euclidean"; },
      [](TrainerConfig& c, const std::string& v) { c.mdp.geodesicPotential = v == "geodesic"; },
      [](const TrainerConfig& c) {
        return Pairs{{"geodesic_potential", std::to_string(c.mdp.geodesicPotential)}};
      }));
  {
    TrainingOption o = integer("size", "", FIELD(maps.width), 3, kMaxTrainingWorldSide, kEnvironment,
                               "training worlds are SIZE x SIZE");
    o.set = [](TrainerConfig& c, const std::string& v) {
      c.maps.width = c.maps.height = static_cast<int>(parseInteger("size", v, 3, kMaxTrainingWorldSide));
    };
    o.describe = [](const TrainerConfig& c) {
      return Pairs{{"world", std::to_string(c.maps.width) + "x" + std::to_string(c.maps.height)}};
    };
    t.push_back(o);
  }
  {
    constexpr long double kCells = static_cast<long double>(kMaxTrainingWorldSide) * kMaxTrainingWorldSide;
    TrainingOption o = integer("min-obstacles", "", FIELD(maps.minObstacles), 0, kCells, kEnvironment,
                               "obstacles of a training world are drawn in [min, max]");
    o.describe = [](const TrainerConfig& c) {
      return Pairs{
          {"obstacles", std::to_string(c.maps.minObstacles) + "-" + std::to_string(c.maps.maxObstacles)}};
    };
    t.push_back(o);
    t.push_back(integer("max-obstacles", "", FIELD(maps.maxObstacles), 0, kCells, kEnvironment,
                        "(at most SIZE * SIZE - 2)"));
  }
  t.push_back(integer("pool", "pool", FIELD(maps.pool), 0, 100000, kEnvironment,
                      "training worlds written as .bt (0: fresh each episode)"));
  t.push_back(fileList("octomap", "octomap_files", FIELD(maps.octomapFiles), FIELD(maps.octomapShare),
                       "real OctoMap training map (repeatable; the share defaults to 0.5 then)"));
  t.push_back(real("octomap-share", "octomap_share", FIELD(maps.octomapShare), 0, 1, false, false,
                   kEnvironment, "fraction of episodes on the real maps"));
  t.push_back(integer("max-size", "", FIELD(maps.maxSide), maps::kMinFamilySide, kMaxGeneralSide,
                      kEnvironment, "--map-set general: generated map sides are drawn in [16, max-size]"));
  t.back().describedAs = "max_side";
  t.push_back(integer("family-pool", "", FIELD(maps.familyPool), 1, kMaxFamilyPool, kEnvironment,
                      "--map-set general: generated training maps written as .bt"));
  t.back().describedAs = "family_pool";
  t.push_back(
      integer("refine-max", "", FIELD(maps.maxRefine), 1, kMaxTrainingRefine, kEnvironment,
              "--map-set general: each generated map and geb079 crop at k x k cells a cell, k drawn in "
              "[1, refine-max] (finer resolutions of the same places)"));
  t.back().describedAs = "refine_max";
  {
    TrainingOption o = fileList("maps", "user_maps", FIELD(maps.userFiles), FIELD(maps.userShare),
                                std::string("--map-set general: the user's training maps (repeatable; ") +
                                    maps::supportedMapExtensions() + "; the share defaults to 0.5 then)");
    const auto files = o.describe;
    o.describe = [files](const TrainerConfig& c) {
      if (c.maps.userFiles.empty()) return Pairs{};
      Pairs out = files(c);
      out.emplace_back("user_share", full(c.maps.userShare));
      return out;
    };
    t.push_back(o);
  }
  t.push_back(real("maps-share", "", FIELD(maps.userShare), 0, 1, false, false, kEnvironment,
                   "fraction of episodes on the --maps files"));
  t.push_back(integer("eval-every", "eval_every", FIELD(evalEvery), 0, kEpisodes, kRun,
                      "episodes between greedy evaluations (0: none)"));
  t.push_back(integer(
      "eval-maps", "eval_maps", FIELD(evalMaps), 0, 10000, kRun,
      "evaluation queries: unseen solvable paper maps, or with --map-set general queries drawn from the "
      "training mixture"));
  t.push_back(flag("eval-safeguards", "eval_safeguards", FIELD(evalSafeguards), kRun,
                   "evaluate (and keep the best network) with the planner's safeguards, as the general "
                   "planner's targets measure (off: plain greedy, as the paper does)"));
  t.back().paper = "off";
  t.push_back(
      integer("eval-seed", "eval_seed", FIELD(evalSeed), 0, kU64, kRun, "seed of the evaluation maps"));
  t.push_back(integer("eval-obstacles", "eval_obstacles", FIELD(evalObstacles), 0, 398, kRun,
                      "obstacles of the evaluation maps (0: alternately 75 and 40)"));
  t.push_back(integer("checkpoint-every", "", FIELD(checkpointEvery), 0, kEpisodes, kRun,
                      "episodes between checkpoints (0: only at the end and on interrupt)"));
  return t;
}

#undef FIELD

}  // namespace

const std::vector<TrainingOption>& trainingOptions() {
  static const std::vector<TrainingOption> table = makeTable();
  return table;
}

void checkOptionRanges(const TrainerConfig& config) {
  for (const TrainingOption& o : trainingOptions()) {
    if (o.repeatable || o.isSwitch) continue;
    TrainerConfig scratch = config;
    o.set(scratch, o.show(config));
  }
}

std::vector<std::pair<std::string, std::string>> describeConfig(const TrainerConfig& config) {
  Pairs out;
  for (const TrainingOption& o : trainingOptions())
    if (o.describe)
      for (auto& kv : o.describe(config)) out.push_back(std::move(kv));
  return out;
}

TrainerConfig TrainerConfig::paperWorlds() {
  TrainerConfig c;
  c.episodes = kPaperWorldsEpisodes;
  c.evalMaps = kPaperWorldsEvalMaps;
  c.evalEvery = kPaperWorldsEvalEvery;
  c.maps.mapSet = "paper";
  c.fixedCorners = true;
  c.encoder = EncoderConfig{};
  c.agent = AgentConfig{};
  c.screening = ScreeningConfig{};  // the paper's screening: the 3 x 3 code alone
  c.evalSafeguards = false;         // the paper's plain greedy success picks the kept network
  return c;
}

TrainerConfig TrainerConfig::paper() {
  TrainerConfig c;
  for (const TrainingOption& o : trainingOptions())
    if (o.paper) o.set(c, *o.paper);
  return c;
}

}  // namespace ompl_dqn::learning
