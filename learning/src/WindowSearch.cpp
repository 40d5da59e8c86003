#include "ompl_dqn/learning/WindowSearch.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "ompl_dqn/maps/GridSearch.h"

namespace ompl_dqn::learning {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kBuckets = 32;  // unit-width buckets above the base; costs beyond wait in an overflow bucket
constexpr std::uint8_t kNoBucket = kBuckets + 1;
}  // namespace

WindowSearchScorer::WindowSearchScorer(int radius, double visitedPenalty)
    : radius_(radius), side_(2 * radius + 1), stride_(2 * radius + 3), penalty_(visitedPenalty) {
  if (radius < 1 || radius > 32) throw std::invalid_argument("radius must be in [1, 32]");
  // Bounded so that every cost stays far below 2^63 (its floor is cast to an integer): at most 65535 visits
  // a cell and (2 radius + 1)^2 cells a path.
  if (!(visitedPenalty >= 0.0 && visitedPenalty <= kMaxVisitedPenalty))
    throw std::invalid_argument("visited_penalty must be in [0, 1e6]");
  // Window-local arrays with a blocked one-cell frame, so that neighbours need no bounds checks.
  const std::size_t n = static_cast<std::size_t>(stride_) * stride_;
  words_ = static_cast<int>((n + 63) / 64);
  cost_.assign(n, kInf);
  entering_.assign(n, 0.0);
  free_.assign(n, 0);
  open_.assign(n, 0);
  keep_.assign(n, 0xFF);
  const int centre = (radius_ + 1) * (stride_ + 1);
  for (int a = 0; a < kActions; ++a)
    keep_[centre + maps::kMoveDx[a] + maps::kMoveDy[a] * stride_] = static_cast<std::uint8_t>(~(1u << a));
  bucket_.assign(n, kNoBucket);
  bits_.assign(static_cast<std::size_t>(kNoBucket + 1) * words_, 0);
  targets_.assign(4 * static_cast<std::size_t>(side_) + 1, 0);
}

void WindowSearchScorer::operator()(const maps::OccupancyGrid& grid, maps::Cell agent, maps::Cell goal,
                                    const std::vector<std::uint16_t>& visits, float scores[kActions]) {
  // One multi-source Dijkstra backwards from the targets (each starting at its octile distance to the goal)
  // gives every window cell's least cost-to-target; a move scores its step, its target cell's penalty and
  // that cell's cost-to-target. The best move is then the first move of the best in-window path.
  //
  // Every step costs at least 1, so open cells whose costs share their integer part cannot lower each
  // other's: such a bucket is closed in any order (Dial's buckets, of the least step's width), no heap, and
  // a cell closed before another can never be lowered by it. A cell's cost is the same sum of the same
  // doubles whatever that order: the least, over its neighbours closed before it, of their cost plus the
  // step. The search stops once the centre's neighbours that a move reaches are closed.
  //
  // A bucket is a bit set of the window's cells, and each open cell with a cost is in exactly one: a
  // relaxation that lowers a cell moves its bit to its new bucket, so a bucket holds no stale entries and
  // is closed in the order of its bits.
  const int r = radius_, side = side_, ps = stride_, width = grid.width(), height = grid.height();
  const int words = words_;
  const maps::CellState* const cells = grid.cells().data();
  const std::uint16_t* const visited = visits.data();
  double* const cost = cost_.data();
  double* const entering = entering_.data();
  std::uint8_t* const isFree = free_.data();
  std::uint8_t* const open = open_.data();        // free and not closed yet
  const std::uint8_t* const keep = keep_.data();  // clears the centre's neighbour's move from `wanted`
  std::uint8_t* const bucketOfCell = bucket_.data();
  // Bucket b's bits at bits + b words: the costs in [base + b, base + b + 1); kBuckets: the costs beyond;
  // kNoBucket: the cells without a cost yet (never read: nothing moves out of it but a lowered cell).
  std::uint64_t* const bits = bits_.data();
  std::fill(bits, bits + static_cast<std::size_t>(kNoBucket + 1) * words, std::uint64_t{0});
  std::int64_t base = 0;
  const auto bucketOf = [&](double c) {
    const std::int64_t key = static_cast<std::int64_t>(c) - base;  // floor: costs are >= 0
    return key < kBuckets ? static_cast<int>(key) : kBuckets;
  };
  const auto place = [&](int k, int b) {
    bits[b * words + (k >> 6)] |= std::uint64_t{1} << (k & 63);
    bucketOfCell[k] = static_cast<std::uint8_t>(b);
  };

  // The window's cells on the grid, row by row: free flags, the penalty of entering, costs unset. The
  // cells off the grid and the frame stay blocked.
  const int x0 = agent.x - r, y0 = agent.y - r;
  const std::size_t framed = static_cast<std::size_t>(ps) * ps;
  std::fill(isFree, isFree + framed, std::uint8_t{0});
  const int uBegin = std::max(0, -x0), uEnd = std::min(side, width - x0);
  for (int v = std::max(0, -y0), vEnd = std::min(side, height - y0); v < vEnd; ++v) {
    const std::size_t row = static_cast<std::size_t>(y0 + v) * width + x0;
    const int k0 = 1 + (v + 1) * ps;
    for (int u = uBegin; u < uEnd; ++u) {
      isFree[k0 + u] = cells[row + u] == maps::CellState::Free;
      entering[k0 + u] = penalty_ * visited[row + u];
      cost[k0 + u] = kInf;
      bucketOfCell[k0 + u] = kNoBucket;
    }
  }
  std::copy(isFree, isFree + framed, open);
  // The targets: the free border cells at their octile distance to the goal, and the goal when it is
  // inside. The buckets start at the least of their costs.
  int* const targets = targets_.data();
  int targetCount = 0;
  std::int64_t least = std::numeric_limits<std::int64_t>::max();
  const auto target = [&](int u, int v) {
    const int k = (u + 1) + (v + 1) * ps;
    if (!isFree[k]) return;
    const maps::Cell c{x0 + u, y0 + v};
    cost[k] = c == goal ? 0.0 : maps::octileDistance(c, goal);
    least = std::min(least, static_cast<std::int64_t>(cost[k]));
    targets[targetCount++] = k;
  };
  for (int u = 0; u < side; ++u) target(u, 0), target(u, side - 1);
  for (int v = 1; v < side - 1; ++v) target(0, v), target(side - 1, v);
  if (const int u = goal.x - x0, v = goal.y - y0; u > 0 && u < side - 1 && v > 0 && v < side - 1)
    target(u, v);
  if (targetCount > 0) base = least;
  for (int t = 0; t < targetCount; ++t) place(targets[t], bucketOf(cost[targets[t]]));

  int offset[kActions];
  // Bit a set when cell k's neighbour by move a has its flag set.
  const auto around = [ps](const std::uint8_t* flag, int k) {
    return static_cast<unsigned>(flag[k + ps] | flag[k + ps + 1] << 1 | flag[k + 1] << 2 |
                                 flag[k - ps + 1] << 3 | flag[k - ps] << 4 | flag[k - ps - 1] << 5 |
                                 flag[k - 1] << 6 | flag[k + ps - 1] << 7);
  };
  // The moves from window cell k that stay inside the window on free cells (bit a for move a): straight
  // ones (even bits, cost 1), and diagonal ones (cost sqrt 2) when both straight moves beside them are free:
  // no corner cutting.
  const auto moves = [&](int k) {
    const unsigned f = around(isFree, k), straight = f & 0x55u;
    return f & (straight | ((straight << 1) & ((straight >> 1) | (straight << 7)) & 0xAAu));
  };
  for (int a = 0; a < kActions; ++a) offset[a] = maps::kMoveDx[a] + maps::kMoveDy[a] * ps;
  const int centre = (r + 1) * (ps + 1);
  const unsigned centreMoves = moves(centre);
  unsigned wanted = centreMoves;  // the moves whose target cell is still open
  const auto close = [&](int k) {
    wanted &= keep[k];
    open[k] = 0;
    const double through = cost[k] + entering[k];  // a path that moves into this cell pays its penalty
    for (unsigned m = moves(k) & around(open, k); m; m &= m - 1) {
      // Into a later bucket when lower: c >= cost[k] + 1.
      const int a = __builtin_ctz(m), n = k + offset[a];
      const double c = through + ((a & 1) ? maps::kSqrt2 : 1.0);
      if (!(c < cost[n])) continue;
      const std::uint64_t bit = std::uint64_t{1} << (n & 63);
      bits[bucketOfCell[n] * words + (n >> 6)] &= ~bit;
      cost[n] = c;
      place(n, bucketOf(c));
    }
  };
  std::uint64_t* const overflow = bits + kBuckets * words;
  while (wanted) {
    for (int b = 0; b < kBuckets && wanted; ++b) {
      std::uint64_t* const set = bits + b * words;  // nothing enters it while it is closed
      for (int w = 0; w < words && wanted; ++w)
        while (set[w] && wanted) {
          const int k = (w << 6) | __builtin_ctzll(set[w]);
          set[w] &= set[w] - 1;
          close(k);
        }
    }
    if (!wanted) break;
    // Rebase on the least cost beyond the buckets (all empty by now) and move what now fits into them.
    least = std::numeric_limits<std::int64_t>::max();
    for (int w = 0; w < words; ++w)
      for (std::uint64_t s = overflow[w]; s; s &= s - 1)
        least = std::min(least, static_cast<std::int64_t>(cost[(w << 6) | __builtin_ctzll(s)]));
    if (least == std::numeric_limits<std::int64_t>::max()) break;
    base = least;
    for (int w = 0; w < words; ++w) {
      const std::uint64_t s0 = overflow[w];
      overflow[w] = 0;
      for (std::uint64_t s = s0; s; s &= s - 1) {
        const int k = (w << 6) | __builtin_ctzll(s);
        place(k, bucketOf(cost[k]));
      }
    }
  }
  for (int a = 0; a < kActions; ++a) {
    const int n = centre + offset[a];
    scores[a] = !((centreMoves >> a) & 1)
                    ? -std::numeric_limits<float>::infinity()
                    : static_cast<float>(-(((a & 1) ? maps::kSqrt2 : 1.0) + entering[n] + cost[n]));
  }
}

}  // namespace ompl_dqn::learning
