#include "ompl_dqn/learning/TrainingLog.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "ompl_dqn/maps/AtomicFile.h"

namespace ompl_dqn::learning {

namespace {

std::string csvRow(const EpisodeLog& r, const FamilyColumns& columns) {
  std::ostringstream s;
  s << r.episode << ',' << r.steps << ',' << r.episodeReturn << ',' << (r.success ? 1 : 0) << ',';
  if (std::isfinite(r.meanLoss)) s << r.meanLoss;
  s << ',' << r.epsilon << ',' << r.screened << ',' << std::fixed << std::setprecision(3) << r.wallTime
    << ',';
  if (r.evalSuccess >= 0) s << std::setprecision(4) << r.evalSuccess;
  s << ',';
  if (r.evalCollision >= 0) s << std::setprecision(4) << r.evalCollision;
  const auto scores = columns.byEpisode.find(r.episode);
  for (std::size_t f = 0; f < columns.families.size(); ++f) {
    s << ',';
    if (scores != columns.byEpisode.end() && f < scores->second.size() && std::isfinite(scores->second[f]))
      s << std::setprecision(4) << scores->second[f];
  }
  s << '\n';
  return s.str();
}

}  // namespace

std::string csvText(const std::vector<EpisodeLog>& rows, const FamilyColumns& columns) {
  std::string csv =
      "episode,steps,return,success,mean_loss,epsilon,screened_fraction,wall_time,eval_success,eval_"
      "collision";
  for (const std::string& f : columns.families) csv += ",eval_" + f;
  csv += '\n';
  for (const EpisodeLog& r : rows) csv += csvRow(r, columns);
  return csv;
}

void writeCsv(const std::string& file, const std::vector<EpisodeLog>& rows, const FamilyColumns& columns) {
  const std::string csv = csvText(rows, columns);
  maps::writeFileAtomically(file, [&](std::ostream& out) { out << csv; });
}

}  // namespace ompl_dqn::learning
