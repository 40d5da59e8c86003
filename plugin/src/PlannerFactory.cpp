#include "ompl_dqn/plugin/PlannerFactory.h"

#include <ompl/base/spaces/RealVectorStateProjections.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/cforest/CForest.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/geometric/planners/rlrt/BiRLRT.h>
#include <ompl/geometric/planners/rlrt/RLRT.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/rrt/pRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/sbl/pSBL.h>
#include <ompl/geometric/planners/stride/STRIDE.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cctype>
#include <functional>

#include "ompl_dqn/plugin/DQNPlanner.h"
#include "ompl_dqn/plugin/GridAStar.h"
#include "ompl_dqn/plugin/GridDijkstra.h"
#include "ompl_dqn/plugin/GridGreedy.h"
#include "ompl_dqn/plugin/GridWindow.h"

namespace ompl_dqn::plugin {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using Maker = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&)>;

template <typename P>
Maker make() {
  return [](const ob::SpaceInformationPtr& si) -> ob::PlannerPtr { return std::make_shared<P>(si); };
}

// The x/y projection of the space (the first two coordinates of a real vector space), with OMPL's default
// cell sizes (a twentieth of the bounds' extent).
ob::ProjectionEvaluatorPtr xyProjection(const ob::SpaceInformationPtr& si) {
  const ob::StateSpacePtr& space = si->getStateSpace();
  if (space->getType() != ob::STATE_SPACE_REAL_VECTOR || space->getDimension() < 2)
    throw ompl::Exception("makePlanner",
                          "the projection planners need a real vector state space of at least 2 "
                          "dimensions");
  return std::make_shared<ob::RealVectorOrthogonalProjectionEvaluator>(space,
                                                                       std::vector<unsigned int>{0, 1});
}

template <typename P>
Maker makeProjected() {
  return [](const ob::SpaceInformationPtr& si) -> ob::PlannerPtr {
    auto p = std::make_shared<P>(si);
    p->setProjectionEvaluator(xyProjection(si));
    return p;
  };
}

struct Entry {
  const char* name;
  Maker maker;
};

const std::vector<Entry>& registry() {
  static const std::vector<Entry> entries{{"RRT", make<og::RRT>()},
                                          {"RRTConnect", make<og::RRTConnect>()},
                                          {"RRTstar", make<og::RRTstar>()},
                                          {"RRTsharp", make<og::RRTsharp>()},
                                          {"RRTXstatic", make<og::RRTXstatic>()},
                                          {"InformedRRTstar", make<og::InformedRRTstar>()},
                                          {"SORRTstar", make<og::SORRTstar>()},
                                          {"LBTRRT", make<og::LBTRRT>()},
                                          {"LazyRRT", make<og::LazyRRT>()},
                                          {"TRRT", make<og::TRRT>()},
                                          {"BiTRRT", make<og::BiTRRT>()},
                                          {"pRRT", make<og::pRRT>()},
                                          {"PRM", make<og::PRM>()},
                                          {"PRMstar", make<og::PRMstar>()},
                                          {"LazyPRM", make<og::LazyPRM>()},
                                          {"LazyPRMstar", make<og::LazyPRMstar>()},
                                          {"SPARS", make<og::SPARS>()},
                                          {"SPARStwo", make<og::SPARStwo>()},
                                          {"EST", make<og::EST>()},
                                          {"BiEST", make<og::BiEST>()},
                                          {"ProjEST", makeProjected<og::ProjEST>()},
                                          {"SBL", makeProjected<og::SBL>()},
                                          {"pSBL", makeProjected<og::pSBL>()},
                                          {"KPIECE1", makeProjected<og::KPIECE1>()},
                                          {"BKPIECE1", makeProjected<og::BKPIECE1>()},
                                          {"LBKPIECE1", makeProjected<og::LBKPIECE1>()},
                                          {"STRIDE", makeProjected<og::STRIDE>()},
                                          {"PDST", makeProjected<og::PDST>()},
                                          {"FMT", make<og::FMT>()},
                                          {"BFMT", make<og::BFMT>()},
                                          {"BITstar", make<og::BITstar>()},
                                          {"ABITstar", make<og::ABITstar>()},
                                          {"AITstar", make<og::AITstar>()},
                                          {"RLRT", make<og::RLRT>()},
                                          {"BiRLRT", make<og::BiRLRT>()},
                                          {"CForest", make<og::CForest>()},
                                          {"GridDijkstra", make<GridDijkstra>()},
                                          {"GridAStar", make<GridAStar>()},
                                          {"GridGreedy", make<GridGreedy>()},
                                          {"GridWindow", make<GridWindow>()}};
  return entries;
}

// Lower case, '*' as "star", '#' as "sharp".
std::string folded(const std::string& name) {
  std::string out;
  for (unsigned char c : name) {
    if (c == '*')
      out += "star";
    else if (c == '#')
      out += "sharp";
    else
      out += static_cast<char>(std::tolower(c));
  }
  return out;
}

}  // namespace

std::vector<std::string> plannerNames() {
  std::vector<std::string> names;
  for (const Entry& e : registry()) names.emplace_back(e.name);
  return names;
}

std::vector<std::string> defaultBenchmarkPlanners() {
  return {"RRT", "RRTConnect", "PRM", "RRTstar", "GridDijkstra", "GridAStar", "GridGreedy", "GridWindow"};
}

std::optional<std::string> canonicalPlannerName(const std::string& name) {
  // OMPL.app's spellings of the KPIECE family and of FMT* and BFMT*.
  static const std::vector<std::pair<std::string, std::string>> aliases{{"kpiece", "KPIECE1"},
                                                                        {"bkpiece", "BKPIECE1"},
                                                                        {"lbkpiece", "LBKPIECE1"},
                                                                        {"fmtstar", "FMT"},
                                                                        {"bfmtstar", "BFMT"}};
  const std::string f = folded(name);
  for (const Entry& e : registry())
    if (folded(e.name) == f) return std::string(e.name);
  for (const auto& [alias, canonical] : aliases)
    if (alias == f) return canonical;
  return std::nullopt;
}

std::string knownPlannerList() {
  std::string known;
  for (const Entry& e : registry()) known += (known.empty() ? "" : ", ") + std::string(e.name);
  return known;
}

ob::PlannerPtr makePlanner(const std::string& name, const ob::SpaceInformationPtr& si) {
  if (const auto canonical = canonicalPlannerName(name))
    for (const Entry& e : registry())
      if (*canonical == e.name) return e.maker(si);
  throw ompl::Exception("makePlanner", "unknown planner '" + name + "' (known: " + knownPlannerList() + ")");
}

}  // namespace ompl_dqn::plugin

namespace ompl_dqn::plugin {

ompl::base::PlannerPtr makeDqnPlanner(const std::string& name, const std::string& file, bool plain,
                                      const ompl::base::SpaceInformationPtr& si) {
  auto p = std::make_shared<DQNPlanner>(si, name);
  p->setModel(file);
  if (plain) {
    p->setMaskInvalid(false);
    p->setAvoidRevisits(false);
  }
  return p;
}

}  // namespace ompl_dqn::plugin
