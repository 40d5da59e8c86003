#include "ompl_dqn/learning/TrainingLog.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <limits>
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

// The comma-separated fields of a CSV line (no quoting: the log's fields are numbers).
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out(1);
  for (char ch : line) {
    if (ch == ',')
      out.emplace_back();
    else
      out.back() += ch;
  }
  return out;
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

void readFamilyColumns(const std::string& file, int lastEpisode, FamilyColumns& columns) {
  std::ifstream in(file);
  std::string line;
  if (columns.families.empty() || !std::getline(in, line)) return;
  const std::vector<std::string> header = fields(line);
  std::vector<std::size_t> at;
  for (const std::string& f : columns.families)
    at.push_back(std::find(header.begin(), header.end(), "eval_" + f) - header.begin());
  while (std::getline(in, line)) {
    const std::vector<std::string> row = fields(line);
    if (row.size() != header.size()) return;
    const int episode = std::atoi(row[0].c_str());
    if (episode < 1 || episode > lastEpisode) continue;
    std::vector<double> values(at.size(), std::numeric_limits<double>::quiet_NaN());
    bool any = false;
    for (std::size_t k = 0; k < at.size(); ++k)
      if (at[k] < row.size() && !row[at[k]].empty())
        values[k] = std::strtod(row[at[k]].c_str(), nullptr), any = true;
    if (any) columns.byEpisode[episode] = values;
  }
}

void writeCsv(const std::string& file, const std::vector<EpisodeLog>& rows, const FamilyColumns& columns) {
  const std::string csv = csvText(rows, columns);
  maps::writeFileAtomically(file, [&](std::ostream& out) { out << csv; });
}

}  // namespace ompl_dqn::learning
