#include "solver/neighbours.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "solver/errors.hpp"

namespace rocksph {

namespace {

struct Point {
  double x, y;
  std::int32_t entry;
};

// Phase 1. Every point that can be a partner: the real particles and the images of those within
// reach of a wall (combinations of one lateral and one horizontal wall give the corner images).
std::vector<Point> points_and_images(const Particles& p, const Walls& walls, const BoundaryConfig& b, double reach) {
  const auto n = static_cast<std::int32_t>(p.size());
  std::vector<Point> pts;
  pts.reserve(static_cast<std::size_t>(n) * 2);
  for (std::int32_t j = 0; j < n; ++j) {
    const double x = p.x[j], y = p.y[j];
    if (!std::isfinite(x) || !std::isfinite(y)) {
      std::ostringstream os;
      os << "numerical instability: particle " << j << " has a non-finite position (" << x << ", " << y << ")";
      throw NumericalInstability(os.str());
    }
    int xs[2] = {mx_none, -1}, ys[2] = {my_none, -1};
    if (b.lateral && x < reach) xs[1] = mx_left;
    if (b.lateral && walls.width - x < reach) xs[1] = mx_right;
    if (b.bottom && y < reach) ys[1] = my_bottom;
    if (b.top && walls.platen_y - y < reach) ys[1] = my_top;
    for (int xm : xs) {
      if (xm < 0) continue;
      for (int ym : ys) {
        if (ym < 0) continue;
        const int kind = image_kind(xm, ym);
        const Image g = mirror(kind, x, y, 0, 0, walls);
        pts.push_back({g.x, g.y, j + kind * n});
      }
    }
  }
  return pts;
}

// Phase 2. The points binned on a grid of cells of side `reach`: a point's candidates lie in the 3x3
// block around its cell. cell_pts lists the points cell by cell, cell c from cell_start[c].
struct CellGrid {
  double xmin = 0, ymin = 0, reach = 0;
  int cx = 0, cy = 0;
  std::vector<std::int32_t> cell_start, cell_pts;
  std::pair<int, int> cell_of(double x, double y) const {
    return {std::min(cx - 1, static_cast<int>((x - xmin) / reach)), std::min(cy - 1, static_cast<int>((y - ymin) / reach))};
  }
  std::size_t index(int i, int j) const { return static_cast<std::size_t>(j) * cx + i; }
};

CellGrid bin_points(const std::vector<Point>& pts, double reach) {
  CellGrid g;
  g.reach = reach;
  double xmax = pts[0].x, ymax = pts[0].y;
  g.xmin = xmax, g.ymin = ymax;
  for (const auto& q : pts) {
    g.xmin = std::min(g.xmin, q.x), xmax = std::max(xmax, q.x);
    g.ymin = std::min(g.ymin, q.y), ymax = std::max(ymax, q.y);
  }
  // The grid's memory is bounded too: a specimen spread over far more cells than it has points has
  // exploded (the lattice fills about n dx^2 / reach^2 < n cells).
  const double fx = (xmax - g.xmin) / reach + 1, fy = (ymax - g.ymin) / reach + 1;
  const double cell_bound = 16.0 * static_cast<double>(pts.size()) + 1024.0;
  if (!(fx * fy <= cell_bound)) {
    std::ostringstream os;
    os << "numerical instability: the particles spread over " << (xmax - g.xmin) << " x " << (ymax - g.ymin)
       << " m, more than " << cell_bound << " cells of the neighbour grid (a particle left the specimen)";
    throw NumericalInstability(os.str());
  }
  g.cx = static_cast<int>((xmax - g.xmin) / reach) + 1;
  g.cy = static_cast<int>((ymax - g.ymin) / reach) + 1;
  g.cell_start.assign(static_cast<std::size_t>(g.cx) * g.cy + 1, 0);
  g.cell_pts.resize(pts.size());
  for (const auto& q : pts) {
    auto [i, j] = g.cell_of(q.x, q.y);
    ++g.cell_start[g.index(i, j) + 1];
  }
  for (std::size_t c = 1; c < g.cell_start.size(); ++c) g.cell_start[c] += g.cell_start[c - 1];
  std::vector<std::int32_t> fill(g.cell_start.begin(), g.cell_start.end() - 1);
  for (std::size_t k = 0; k < pts.size(); ++k) {
    auto [i, j] = g.cell_of(pts[k].x, pts[k].y);
    g.cell_pts[fill[g.index(i, j)]++] = static_cast<std::int32_t>(k);
  }
  return g;
}

// Phase 3. Each real particle gathers the points of its 3x3 block within reach, sorted by entry: a
// fixed gather order, independent of the grid.
void gather_candidates(const Particles& p, const std::vector<Point>& pts, const CellGrid& g, int max_candidates,
                       NeighbourList& list) {
  const auto n = static_cast<std::int32_t>(p.size());
  const double r2max = g.reach * g.reach;
  list.offset.assign(static_cast<std::size_t>(n) + 1, 0);
  std::vector<std::int32_t> mine;
  for (std::int32_t i = 0; i < n; ++i) {
    mine.clear();
    auto [ci, cj] = g.cell_of(p.x[i], p.y[i]);
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        const int a = ci + di, c = cj + dj;
        if (a < 0 || c < 0 || a >= g.cx || c >= g.cy) continue;
        const std::size_t cell = g.index(a, c);
        for (std::int32_t k = g.cell_start[cell]; k < g.cell_start[cell + 1]; ++k) {
          const Point& q = pts[g.cell_pts[k]];
          if (q.entry == i) continue;
          const double dx = p.x[i] - q.x, dy = p.y[i] - q.y;
          if (dx * dx + dy * dy < r2max) mine.push_back(q.entry);
        }
        if (static_cast<std::int64_t>(mine.size()) > max_candidates) {
          std::ostringstream os;
          os << "numerical instability: particle " << i << " has more than " << max_candidates
             << " neighbour candidates within " << g.reach << " m (particles clumped)";
          throw NumericalInstability(os.str());
        }
      }
    }
    std::sort(mine.begin(), mine.end());
    list.entry.insert(list.entry.end(), mine.begin(), mine.end());
    list.offset[i + 1] = static_cast<std::int32_t>(list.entry.size());
  }
}

}  // namespace

int candidate_bound(double radius, double dx) {
  const double q = radius / dx + 1.0;
  return static_cast<int>(std::ceil(4.0 * std::numbers::pi * q * q));
}

NeighbourList build_neighbours(const Particles& p, const Walls& walls, const BoundaryConfig& b,
                               double support, double skin, int max_candidates) {
  NeighbourList list;
  list.radius = support + skin;
  list.skin = skin;
  list.x_built = p.x;
  list.y_built = p.y;
  list.platen_built = walls.platen_y;
  const std::vector<Point> pts = points_and_images(p, walls, b, list.radius);
  const CellGrid grid = bin_points(pts, list.radius);
  gather_candidates(p, pts, grid, max_candidates, list);
  return list;
}

bool needs_rebuild(const NeighbourList& list, const Particles& p, const Walls& walls) {
  double d2max = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double dx = p.x[i] - list.x_built[i], dy = p.y[i] - list.y_built[i];
    d2max = std::max(d2max, dx * dx + dy * dy);
  }
  return exceeds_skin(list, walls, d2max);
}

bool exceeds_skin(const NeighbourList& list, const Walls& walls, double d2max) {
  // A top image moves by 2 dy_w - dy_j: bounded by the real displacement plus twice the platen's.
  const double dmax = std::sqrt(d2max) + 2.0 * std::abs(walls.platen_y - list.platen_built);
  return 2.0 * dmax > list.skin;
}

}  // namespace rocksph
