#pragma once
// Verlet neighbour list with a skin: every real particle's candidates (real particles and ghost
// images) within 2h + skin, in a fixed order, so that each particle's sums are gathered in the same
// order on any thread count. Built once and rebuilt only when particles have moved more than the
// skin allows.
#include <cstdint>
#include <vector>

#include "solver/boundary.hpp"
#include "solver/particles.hpp"

namespace rocksph {

struct NeighbourList {
  // Candidates of particle i: entries [offset[i], offset[i+1]); entry = partner + kind * n.
  std::vector<std::int32_t> offset;
  std::vector<std::int32_t> entry;
  // Positions and platen line at the build, to decide when to rebuild.
  std::vector<double> x_built, y_built;
  double platen_built = 0;
  double radius = 0;  // 2h + skin
  double skin = 0;

  std::size_t pairs() const { return entry.size(); }
};

struct BoundaryConfig {
  bool bottom = true, top = true, lateral = false;
};

// The most candidates (real and ghost) a particle may have: beyond it the list throws
// NumericalInstability instead of growing (a clump of particles from an unstable run would
// otherwise make the list quadratic in memory). For a lattice of spacing dx at most twice as dense
// as the initial one (the solver's density bound), a disc of radius R holds about 2 pi (R/dx)^2
// points, real and ghost together; the bound is twice that with a margin, 4 pi (R/dx + 1)^2
// (182 at the default R = 2.8 dx, against 20 to 26 in a run).
int candidate_bound(double radius, double dx);
constexpr int default_candidate_bound = 1024;

// Throws NumericalInstability when a particle position is not finite, when the particles spread
// over a bounding box of more than 16 n + 1024 cells of side 2h + skin (an exploded specimen), or
// when a particle has more than max_candidates candidates.
NeighbourList build_neighbours(const Particles& p, const Walls& walls, const BoundaryConfig& b,
                               double support, double skin, int max_candidates = default_candidate_bound);

// True when some pair may have come closer than the list radius allows: twice the largest
// displacement of any real or ghost point since the build exceeds the skin. d2max is the largest
// squared displacement of a real particle since the build (the solver finds it in its kick pass).
bool exceeds_skin(const NeighbourList& list, const Walls& walls, double d2max);
// The same test with d2max computed here (serially).
bool needs_rebuild(const NeighbourList& list, const Particles& p, const Walls& walls);

}  // namespace rocksph
