#include "ompl_dqn/learning/MapMixture.h"

#include <algorithm>

#include "ompl_dqn/maps/Errors.h"
#include "ompl_dqn/maps/MapFamilies.h"
#include "ompl_dqn/maps/MapFile.h"
#include "ompl_dqn/maps/OctoMapProjection.h"

namespace ompl_dqn::learning {

namespace {

constexpr int kMinCrop = 32, kMaxCrop = 96;
constexpr int kMaxCorridorWidth = 3;
constexpr double kMinDensity = 0.05, kMaxDensity = 0.35;

// A value drawn uniformly in [lo, hi].
int drawBetween(maps::Rng& rng, int lo, int hi) {
  return lo + static_cast<int>(maps::uniformBelow(rng, static_cast<std::uint64_t>(hi - lo + 1)));
}

// A user's map, checked: at least 2 cells a side and two connected free cells.
MixtureMap readUserMap(const std::string& file, const maps::OctoMapProjection& projection) {
  maps::LoadedMap loaded = maps::loadMap(file, projection);
  const std::string how = maps::describeProjection(projection, loaded.band ? &*loaded.band : nullptr);
  auto grid = std::make_shared<maps::OccupancyGrid>(std::move(loaded.grid));
  if (grid->width() < 2 || grid->height() < 2)
    throw maps::FormatError(file, std::to_string(grid->width()) + " x " + std::to_string(grid->height()) +
                                      " cells, fewer than 2 a side: too small to train on");
  if (!maps::hasTwoConnectedFreeCells(*grid))
    throw maps::FormatError(file, "no two connected free cells: no start-goal pair to train on");
  return {grid, "user", file, how};
}

// geb079 projected in its band (and \p how it was), or nothing when it is not installed.
std::shared_ptr<const maps::OccupancyGrid> readGeb079(std::string& how) {
  std::string file;
  try {
    file = maps::findGeb079();
  } catch (const maps::FileError&) {
    return nullptr;
  }
  maps::OctoMapProjection band;
  band.zmin = kGeb079Zmin;
  band.zmax = kGeb079Zmax;
  maps::ZBandUsed used;
  auto grid = std::make_shared<const maps::OccupancyGrid>(maps::readOctoMap(file, band, &used));
  if (!maps::hasTwoConnectedFreeCells(*grid)) return nullptr;
  how = file + ": " + maps::describeProjection(band, &used);
  return grid;
}

// A window of sides drawn in [32, 96] (the map's own side where it is smaller) at a random place.
maps::OccupancyGrid crop(const maps::OccupancyGrid& grid, maps::Rng& rng) {
  const auto side = [&rng](int full) {
    return full < kMinCrop ? full : drawBetween(rng, kMinCrop, std::min(kMaxCrop, full));
  };
  const int w = side(grid.width()), h = side(grid.height());
  const int x0 = drawBetween(rng, 0, grid.width() - w), y0 = drawBetween(rng, 0, grid.height() - h);
  maps::OccupancyGrid out(w, h, grid.resolution());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) out.set(x, y, grid.at(x0 + x, y0 + y));
  return out;
}

}  // namespace

MapMixture::MapMixture(const TrainingMaps& maps) : config_(maps) {
  for (const std::string& f : maps.userFiles) user_.push_back(readUserMap(f, maps.projection));
  geb079_ = readGeb079(geb079Projection_);
  refineMax_ = std::max(1, std::min(maps.maxRefine, maps.maxSide / maps::kMinFamilySide));
  if (geb079_)
    for (int k = 1; k <= refineMax_; ++k)
      geb079Refined_.push_back(
          k == 1 ? geb079_ : std::make_shared<const maps::OccupancyGrid>(maps::refineGrid(*geb079_, k)));
}

std::vector<std::string> MapMixture::families() const {
  std::vector<std::string> names;
  for (maps::MapFamily f : maps::allMapFamilies()) names.push_back(maps::mapFamilyName(f));
  if (geb079_) names.push_back("geb079");
  if (!user_.empty()) names.push_back("user");
  return names;
}

MixtureMap MapMixture::drawGenerated(maps::Rng& rng) const {
  const std::vector<maps::MapFamily>& generated = maps::allMapFamilies();
  const std::size_t k = maps::uniformBelow(rng, generated.size() + (geb079_ ? 1 : 0));
  // --refine-max: the cells a cell, each way (drawn only when asked for: the default draws stay as they
  // were).
  const int refine = refineMax_ > 1 ? drawBetween(rng, 1, refineMax_) : 1;
  if (k == generated.size()) {
    // A crop without a start-goal pair (a corner of the scan that is all wall) is drawn again; after 64
    // such crops, the whole scan.
    const maps::OccupancyGrid& scan = *geb079Refined_[static_cast<std::size_t>(refine - 1)];
    const int s = drawBetween(rng, 0, 7);
    for (int attempt = 0; attempt < 64; ++attempt) {
      maps::OccupancyGrid g = transformGrid(crop(scan, rng), s);
      if (maps::hasTwoConnectedFreeCells(g))
        return {std::make_shared<const maps::OccupancyGrid>(std::move(g)), "geb079", {}};
    }
    return {std::make_shared<const maps::OccupancyGrid>(transformGrid(scan, s)), "geb079", {}};
  }
  maps::MapFamilyOptions o;
  o.width = drawBetween(rng, maps::kMinFamilySide, config_.maxSide / refine);
  o.height = drawBetween(rng, maps::kMinFamilySide, config_.maxSide / refine);
  o.density = kMinDensity + (kMaxDensity - kMinDensity) * maps::uniform01(rng);
  o.corridorWidth = drawBetween(rng, 1, kMaxCorridorWidth);
  maps::OccupancyGrid g = maps::generateMapFamily(generated[k], o, rng);
  if (refine > 1) g = maps::refineGrid(g, refine);
  return {std::make_shared<const maps::OccupancyGrid>(std::move(g)), maps::mapFamilyName(generated[k]), {}};
}

MixtureMap MapMixture::draw(maps::Rng& rng) const {
  if (!user_.empty() && maps::uniform01(rng) < config_.userShare)
    return user_[maps::uniformBelow(rng, user_.size())];
  return drawGenerated(rng);
}

}  // namespace ompl_dqn::learning
