#pragma once
/// \file GridSymmetry.h
/// \brief The 8 symmetries of the grid (4 rotations x reflection) acting on cell offsets and on the 8 moves:
/// the canonical frame's transforms.
///
/// A symmetry is a number 0..7 read as bits: bit 0 negates x, bit 1 negates y, then bit 2 swaps x and y.
/// 0 is the identity. The canonical octant is dx >= dy >= 0: canonicalSymmetries() lists the symmetries that
/// take a goal offset there (one off the octant borders, two on a border dx = 0, dy = 0 or |dx| = |dy|, all 8
/// at the agent's own cell).

#include <cstdint>

#include "ompl_dqn/learning/GridMdp.h"
#include "ompl_dqn/maps/GridSearch.h"
#include "ompl_dqn/maps/OccupancyGrid.h"

namespace ompl_dqn::learning {

/// \brief Number of grid symmetries.
inline constexpr int kSymmetries = 8;

/// \brief A cell offset.
struct Offset {
  int x, y;  ///< Columns, rows.
};

/// \brief Symmetry \p s applied to the offset (x, y).
constexpr Offset applySymmetry(int s, int x, int y) {
  const int a = (s & 1) ? -x : x, b = (s & 2) ? -y : y;
  return (s & 4) ? Offset{b, a} : Offset{a, b};
}

/// \brief The inverse of symmetry \p s applied to the offset (x, y): applySymmetry(s, result) == (x, y).
constexpr Offset invertSymmetry(int s, int x, int y) {
  const int a = (s & 4) ? y : x, b = (s & 4) ? x : y;
  return {(s & 1) ? -a : a, (s & 2) ? -b : b};
}

/// \brief The action of move offset (dx, dy) (each in -1..1, not both 0).
constexpr int actionOf(int dx, int dy) {
  for (int a = 0; a < kActions; ++a)
    if (maps::kMoveDx[a] == dx && maps::kMoveDy[a] == dy) return a;
  return -1;
}

namespace detail {
struct ActionTable {
  int to[kSymmetries][kActions];
  int from[kSymmetries][kActions];
};
constexpr ActionTable actionTable() {
  ActionTable t{};
  for (int s = 0; s < kSymmetries; ++s)
    for (int a = 0; a < kActions; ++a) {
      const Offset o = applySymmetry(s, maps::kMoveDx[a], maps::kMoveDy[a]);
      t.to[s][a] = actionOf(o.x, o.y);
      t.from[s][t.to[s][a]] = a;
    }
  return t;
}
inline constexpr ActionTable kActionTable = actionTable();
}  // namespace detail

/// \brief The action that symmetry \p s makes of action \p a.
constexpr int applySymmetryToAction(int s, int a) { return detail::kActionTable.to[s][a]; }

/// \brief The world action that symmetry \p s makes the canonical action \p a of: the inverse of
/// applySymmetryToAction(s, .).
constexpr int worldAction(int s, int a) { return detail::kActionTable.from[s][a]; }

/// \brief A set of actions (bit a for action a) as symmetry \p s makes it: bit applySymmetryToAction(s, a)
/// for each bit a of \p set.
constexpr std::uint8_t applySymmetryToActions(int s, std::uint8_t set) {
  std::uint8_t out = 0;
  for (int a = 0; a < kActions; ++a)
    if ((set >> a) & 1u) out = static_cast<std::uint8_t>(out | (1u << applySymmetryToAction(s, a)));
  return out;
}

/// \brief The symmetries that take the offset (dx, dy) into the canonical octant dx >= dy >= 0, as a bit set
/// (bit s for symmetry s).
constexpr std::uint8_t canonicalSymmetries(int dx, int dy) {
  std::uint8_t set = 0;
  for (int s = 0; s < kSymmetries; ++s) {
    const Offset o = applySymmetry(s, dx, dy);
    if (o.x >= o.y && o.y >= 0) set = static_cast<std::uint8_t>(set | (1u << s));
  }
  return set;
}

/// \brief Scores of the canonical frame's actions mapped back to the world's: world action a gets the score
/// of the canonical action that symmetry \p s makes of it.
inline void scoresToWorld(int s, const float canonical[kActions], float world[kActions]) {
  for (int a = 0; a < kActions; ++a) world[a] = canonical[applySymmetryToAction(s, a)];
}

/// \brief Symmetry \p s applied to cell \p c of a \p width x \p height grid, about the grid's centre: the
/// cell of the transformed grid (transformGrid) that holds what \p c holds. Differences of cells transform
/// as offsets do (applySymmetry).
constexpr maps::Cell transformCell(int s, maps::Cell c, int width, int height) {
  const Offset o = applySymmetry(s, 2 * c.x - (width - 1), 2 * c.y - (height - 1));
  const int w = (s & 4) ? height : width, h = (s & 4) ? width : height;
  return {(o.x + w - 1) / 2, (o.y + h - 1) / 2};
}

/// \brief The grid transformed by symmetry \p s about its centre (width and height swap when s swaps x and
/// y); same resolution and origin.
maps::OccupancyGrid transformGrid(const maps::OccupancyGrid& grid, int s);

}  // namespace ompl_dqn::learning
