#pragma once
/// \file MapFamilies.h
/// \brief Generated families of the maps users plan on (random obstacles, rooms, mazes, corridors,
/// offices), and start/goal queries drawn over their free space.
///
/// Every generator takes an explicit Rng: the same seed gives the same map, bit for bit. Every map has at
/// least two connected free cells. Walls and obstacles are Occupied; nothing is Unknown, so a map written
/// with writeOctoMap() projects back unchanged.

#include <string>
#include <vector>

#include "ompl_dqn/maps/OccupancyGrid.h"
#include "ompl_dqn/maps/Random.h"

namespace ompl_dqn::maps {

/// \brief The smallest side of a generated map, cells.
inline constexpr int kMinFamilySide = 16;
/// \brief The largest side of a generated map, cells.
inline constexpr int kMaxFamilySide = 1024;

/// \brief The generated map families.
enum class MapFamily {
  Random,     ///< Obstacle cells drawn uniformly at a density.
  Rooms,      ///< A grid of rooms, walls one cell thick, joined by doors.
  Mazes,      ///< A perfect maze (one path between any two cells) of corridors of a width.
  Corridors,  ///< A maze with some of its walls opened, so corridors form loops.
  Offices,    ///< Rooms with doors and furniture blocks inside.
};

/// \brief Every family, in the order of MapFamily.
const std::vector<MapFamily>& allMapFamilies();
/// \brief The family's name: random, rooms, mazes, corridors, offices.
std::string mapFamilyName(MapFamily family);
/// \brief The family named \p name (as mapFamilyName() spells it); throws InvalidArgument naming the
/// option and listing the names otherwise.
MapFamily parseMapFamily(const std::string& name);

/// \brief The options of every family; each family reads the ones it names.
struct MapFamilyOptions {
  int width{64};           ///< Cells a row, in [kMinFamilySide, kMaxFamilySide].
  int height{64};          ///< Rows, in [kMinFamilySide, kMaxFamilySide].
  double resolution{1.0};  ///< Cell side in metres, in [kMinResolution, kMaxResolution].
  double density{0.2};     ///< random: fraction of cells that are obstacles, in [0.05, 0.35].
  int roomSize{12};        ///< rooms, offices: room pitch in cells (interior plus one wall), in [6, 64].
  int doorWidth{2};        ///< rooms, offices: door width in cells, in [1, roomSize - 3].
  int corridorWidth{1};    ///< mazes, corridors: corridor width in cells, in [1, 4].
  /// \brief corridors, rooms, offices: probability that a wall between two neighbouring lattice cells
  /// (rooms) is opened beyond the spanning tree that connects them, in [0, 1]. Mazes always use 0.
  double loops{0.25};
  double clutter{0.2};  ///< offices: fraction of each room's inner area covered by furniture, in [0, 0.5].
  /// \brief Throws InvalidArgument naming the first option whose value is out of range.
  void validate() const;
};

/// \brief A map of \p family. Validates \p options first.
OccupancyGrid generateMapFamily(MapFamily family, const MapFamilyOptions& options, Rng& rng);
/// \brief generateMapFamily(parseMapFamily(name), options, rng).
OccupancyGrid generateMapFamily(const std::string& name, const MapFamilyOptions& options, Rng& rng);

/// \brief A start and a goal.
struct Query {
  Cell start;  ///< Free.
  Cell goal;   ///< Free, connected to start.
};

/// \brief The 4-connected component of every cell, row-major: -1 for cells that are not free, else a
/// label 0, 1, ... in row-major order of each component's first cell. On the 8-connected grid without
/// corner cutting, two free cells are connected exactly when they share a label.
std::vector<int> freeComponents(const OccupancyGrid& grid);

/// \brief True when \p grid has two free cells connected to each other (a start-goal pair exists).
bool hasTwoConnectedFreeCells(const OccupancyGrid& grid);

/// \brief Draws a start uniformly over the free cells and a goal uniformly over the free cells of its
/// component whose octile distance from it is at least \p minDistance (so any direction, and from short
/// to across the map as \p minDistance allows). Tries 64 starts; throws InvalidArgument when \p minDistance
/// is negative or not finite, or when none of them had such a goal.
Query drawQuery(const OccupancyGrid& grid, Rng& rng, double minDistance);

}  // namespace ompl_dqn::maps
