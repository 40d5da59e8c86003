#include "ompl_dqn/learning/TrainingLog.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "ompl_dqn/maps/AtomicFile.h"

namespace ompl_dqn::learning {

namespace {

std::string csvRow(const EpisodeLog& r) {
  std::ostringstream s;
  s << r.episode << ',' << r.steps << ',' << r.episodeReturn << ',' << (r.success ? 1 : 0) << ',';
  if (std::isfinite(r.meanLoss)) s << r.meanLoss;
  s << ',' << r.epsilon << ',' << r.screened << ',' << std::fixed << std::setprecision(3) << r.wallTime
    << ',';
  if (r.evalSuccess >= 0) s << std::setprecision(4) << r.evalSuccess;
  s << ',';
  if (r.evalCollision >= 0) s << std::setprecision(4) << r.evalCollision;
  s << '\n';
  return s.str();
}

}  // namespace

std::string csvText(const std::vector<EpisodeLog>& rows) {
  std::string csv =
      "episode,steps,return,success,mean_loss,epsilon,screened_fraction,wall_time,eval_success,eval_"
      "collision\n";
  for (const EpisodeLog& r : rows) csv += csvRow(r);
  return csv;
}

void writeCsv(const std::string& file, const std::vector<EpisodeLog>& rows) {
  const std::string csv = csvText(rows);
  maps::writeFileAtomically(file, [&](std::ostream& out) { out << csv; });
}

}  // namespace ompl_dqn::learning
