#include "ompl_dqn/learning/EpisodeSource.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "ompl_dqn/maps/OctoMapProjection.h"

namespace ompl_dqn::learning {

namespace {

// A random world of the training size with an obstacle count drawn from [min, max].
maps::RandomWorld trainingWorld(const TrainingMaps& m, maps::Rng& rng) {
  maps::RandomWorldOptions o;
  o.width = m.width;
  o.height = m.height;
  o.obstacles =
      m.minObstacles + static_cast<int>(maps::uniformBelow(rng, m.maxObstacles - m.minObstacles + 1));
  return maps::generateRandomWorld(o, rng);
}

// The band the pool's maps are read back with: it meets the voxel columns writeOctoMap writes.
maps::OctoMapProjection poolBand() {
  maps::OctoMapProjection band;
  band.zmin = 0.0;
  band.zmax = 1.0;
  return band;
}

// \p grid written as DIR/NAME_IIIII.bt and read back through the OctoMap projection.
maps::OccupancyGrid writtenAndReadBack(const maps::OccupancyGrid& grid, const std::string& dir,
                                       const std::string& name, int i) {
  std::ostringstream file;
  file << name << '_' << std::setw(5) << std::setfill('0') << i << ".bt";
  const std::string path = (std::filesystem::path(dir) / file.str()).string();
  maps::writeOctoMap(grid, path);
  return maps::readOctoMap(path, poolBand());
}

}  // namespace

maps::Rng poolEngine(std::uint64_t seed) { return maps::Rng(seed * 0x9E3779B97F4A7C15ull + 17); }

EpisodeSource::EpisodeSource(const TrainerConfig& config, const std::atomic<bool>* stop) : config_(config) {
  const TrainingMaps& m = config.maps;
  for (const std::string& f : m.octomapFiles) {
    maps::ZBandUsed used;
    real_.push_back(maps::readOctoMap(f, m.projection, &used));
    realProjections_.push_back(maps::describeProjection(m.projection, &used));
  }
  if (m.general()) mixture_ = std::make_unique<MapMixture>(m);
  const std::string dir = config.output + ".maps";
  if (mixture_) {
    makeGeneralPool(dir, stop);
  } else if (m.pool > 0) {
    std::filesystem::create_directories(dir);
    maps::Rng poolRng = poolEngine(config.seed);
    for (int i = 0; i < m.pool && !(stop && stop->load()); ++i)
      pool_.push_back(writtenAndReadBack(trainingWorld(m, poolRng).grid, dir, "world", i));
  }
}

void EpisodeSource::makeGeneralPool(const std::string& dir, const std::atomic<bool>* stop) {
  std::filesystem::create_directories(dir);
  maps::Rng poolRng = poolEngine(config_.seed);
  for (int i = 0; i < config_.maps.familyPool && !(stop && stop->load()); ++i) {
    const MixtureMap drawn = mixture_->drawGenerated(poolRng);
    pool_.push_back(writtenAndReadBack(*drawn.grid, dir, drawn.family, i));
    poolFamilies_.push_back(drawn.family);
  }
}

std::string EpisodeSource::summary() const {
  std::ostringstream s;
  const TrainingMaps& m = config_.maps;
  if (mixture_) {
    s << "training maps: general set, " << pool_.size() << " generated maps of sides 16.." << m.maxSide
      << (m.maxRefine > 1 ? " (at 1.." + std::to_string(m.maxRefine) + " cells a cell each way)" : "")
      << " written as .bt under " << config_.output << ".maps and read back (";
    const std::vector<std::string> families = mixture_->families();
    bool first = true;
    for (const std::string& f : families) {
      if (f == "user") continue;
      s << (first ? "" : ", ") << f << ' ' << std::count(poolFamilies_.begin(), poolFamilies_.end(), f);
      first = false;
    }
    s << (mixture_->hasGeb079() ? ")" : "; geb079 not installed)");
    for (const MixtureMap& u : mixture_->userMaps())
      s << "; user file " << u.file << ": " << u.grid->width() << " x " << u.grid->height() << " cells, "
        << u.grid->count(maps::CellState::Free) << " free";
    if (!mixture_->userMaps().empty()) s << " (share " << m.userShare << ")";
  } else {
    s << "training maps: paper random worlds " << m.width << " x " << m.height << ", " << m.minObstacles
      << ".." << m.maxObstacles << " obstacles, ";
    if (pool_.empty())
      s << "a fresh one each episode";
    else
      s << pool_.size() << " written as .bt under " << config_.output << ".maps and read back";
  }
  for (std::size_t i = 0; i < real_.size(); ++i)
    s << "; OctoMap file " << m.octomapFiles[i] << ": " << real_[i].width() << " x " << real_[i].height()
      << " cells (share " << m.octomapShare << ")";
  return s.str();
}

std::vector<std::pair<std::string, std::string>> EpisodeSource::projections() const {
  std::vector<std::pair<std::string, std::string>> out;
  if (!pool_.empty()) {
    maps::ZBandUsed band;
    band.zmin = poolBand().zmin;
    band.zmax = poolBand().zmax;
    out.emplace_back(mixture_ ? "generated maps" : "paper worlds",
                     "written as .bt, read back in " + maps::describeProjection(poolBand(), &band));
  }
  if (mixture_ && mixture_->hasGeb079()) out.emplace_back("geb079", mixture_->geb079Projection());
  if (mixture_)
    for (const MixtureMap& u : mixture_->userMaps()) out.emplace_back("user file " + u.file, u.projection);
  for (std::size_t i = 0; i < real_.size(); ++i)
    out.emplace_back("OctoMap file " + config_.maps.octomapFiles[i], realProjections_[i]);
  return out;
}

std::optional<EpisodeSetting> EpisodeSource::next(int episode, maps::Rng& rng) {
  EpisodeSetting s;
  s.grid = &drawMap(rng);
  if (!drawPair(*s.grid, episode, rng, s.start, s.goal)) return std::nullopt;
  return s;
}

const maps::OccupancyGrid& EpisodeSource::drawMap(maps::Rng& rng) {
  if (!real_.empty() && maps::uniform01(rng) < config_.maps.octomapShare)
    return real_[maps::uniformBelow(rng, real_.size())];
  if (mixture_ && !mixture_->userMaps().empty() && maps::uniform01(rng) < config_.maps.userShare)
    return *mixture_->userMaps()[maps::uniformBelow(rng, mixture_->userMaps().size())].grid;
  if (!pool_.empty()) return pool_[maps::uniformBelow(rng, pool_.size())];
  fresh_ = trainingWorld(config_.maps, rng);
  return fresh_.grid;
}

// The paper's corners (top-left to bottom-right), one of the four diagonals, or a reachable pair over free
// space within the curriculum's distance.
bool EpisodeSource::drawPair(const maps::OccupancyGrid& grid, int episode, maps::Rng& rng, maps::Cell& start,
                             maps::Cell& goal) {
  const TrainerConfig& c = config_;
  start = {0, grid.height() - 1};
  goal = {grid.width() - 1, 0};
  if (c.fixedCorners && c.cornerOrientations == 4) {
    const int w = grid.width() - 1, h = grid.height() - 1;
    const maps::Cell corners[4] = {{0, h}, {w, 0}, {w, h}, {0, 0}};  // TL->BR, BR->TL, TR->BL, BL->TR
    int k = static_cast<int>(maps::uniformBelow(rng, 4));
    // Random worlds keep only the paper's two corners free; another blocked pair falls back to them.
    if (!grid.isFree(corners[k]) || !grid.isFree(corners[k ^ 1])) k &= 1;
    start = corners[k];
    goal = corners[k ^ 1];
  }
  if (c.fixedCorners && grid.isFree(start) && grid.isFree(goal)) return true;
  const double diag = std::hypot(grid.width(), grid.height());
  const double progress01 = std::min(1.0, episode / (c.curriculumShare * c.episodes));
  const double maxD = c.curriculum ? c.curriculumStart + (diag - c.curriculumStart) * progress01 : diag;
  const double minD = std::min(c.minPairDistance, maxD);
  std::vector<std::size_t> free;
  for (std::size_t i = 0; i < grid.size(); ++i)
    if (grid.cells()[i] == maps::CellState::Free) free.push_back(i);
  for (int attempt = 0; attempt < 50 && free.size() >= 2; ++attempt) {
    start = grid.cellOf(free[maps::uniformBelow(rng, free.size())]);
    const std::vector<double> d = search_.distancesFrom(grid, start);
    std::vector<std::size_t> goals;
    for (std::size_t i : free) {
      const maps::Cell g = grid.cellOf(i);
      const double e = std::hypot(double(g.x - start.x), double(g.y - start.y));
      if (std::isfinite(d[i]) && g != start && e <= maxD && e >= minD) goals.push_back(i);
    }
    if (goals.empty()) continue;
    goal = grid.cellOf(goals[maps::uniformBelow(rng, goals.size())]);
    return true;
  }
  return false;
}

}  // namespace ompl_dqn::learning
