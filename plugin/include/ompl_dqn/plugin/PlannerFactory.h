#pragma once
/// \file PlannerFactory.h
/// \brief Planners by name, for command lines and experiment files.

#include <ompl/base/Planner.h>

#include <optional>
#include <string>
#include <vector>

namespace ompl_dqn::plugin {

/// \brief The names makePlanner() accepts, in their canonical spelling (OMPL's class names): every OMPL 1.5
/// geometric planner that plans on a 2D real vector space from its SpaceInformation alone (RRT and its kin,
/// the PRM family, SPARS, EST, SBL, the KPIECE family, STRIDE, PDST, FMT, BFMT, the informed trees, RLRT,
/// CForest, the parallel pRRT and pSBL), then the grid planners GridDijkstra, GridAStar, GridGreedy and
/// GridWindow (default safeguards). Left out: the planners that need more than the space (QRRT's space
/// hierarchy, TSRRT's task space, VFRRT's vector field, XXL's decomposition, the experience planners) and
/// SST, whose random propagation never lands on the exact goal state a grid query has, and LazyLBTRRT,
/// which aborts the process on an assertion inside Debian's OMPL 1.5 (LPAstarOnGraph::removeEdge) on a plain
/// two-room query.
std::vector<std::string> plannerNames();

/// \brief The planners `benchmark` runs when none are named: RRT, RRTConnect, PRM, RRTstar, GridDijkstra,
/// GridAStar, GridGreedy, GridWindow.
std::vector<std::string> defaultBenchmarkPlanners();

/// \brief The canonical name of \p name, matched case-insensitively with '*' read as "star" and '#' as
/// "sharp" (so rrtconnect, PRM*, RRT#, BIT* and OMPL.app's kpiece/bkpiece/lbkpiece all match); nullopt when
/// it names no planner.
std::optional<std::string> canonicalPlannerName(const std::string& name);

/// \brief The known names, comma-separated, for error messages.
std::string knownPlannerList();

/// \brief A planner for \p si by name (canonicalPlannerName() spellings); throws ompl::Exception naming the
/// known planners when \p name is unknown. The planners that discretise a projection (the KPIECE family,
/// ProjEST, SBL, pSBL, STRIDE, PDST) are given the x/y projection of the space explicitly. The optimizing
/// planners need a path-length objective on the problem (makeGridSetup sets one).
ompl::base::PlannerPtr makePlanner(const std::string& name, const ompl::base::SpaceInformationPtr& si);

/// \brief A DQNPlanner named \p name with the model \p file: the default safeguards, or none when \p plain
/// (the paper's greedy policy). Throws ompl::Exception when the model cannot be loaded.
ompl::base::PlannerPtr makeDqnPlanner(const std::string& name, const std::string& file, bool plain,
                                      const ompl::base::SpaceInformationPtr& si);

}  // namespace ompl_dqn::plugin
