#pragma once
// The acoustic-emission catalogue of a run: particle failures (the paper's AE count is one event per
// failed particle, Section 5) grouped into AE events the way bonded-particle models do it (Hazzard &
// Young 2000, Int. J. Rock Mech. Min. Sci. 37:867-872; the same space-time clustering as Yade's and
// PFC's AE scripts): failures close in space and time are one crack event, whose magnitude comes from
// the summed released energy (SPEC.md §11). The b-value of the magnitudes is solver/b_value.hpp's.
// Pure functions: no I/O, no exceptions; the inputs come from the solver and are valid, and nothing
// here divides by zero or turns finite inputs into NaN or infinity except where documented.
#include <vector>

namespace rocksph {

// One particle failure (the paper's AE event: one per failed particle), as the clustering reads it.
struct Failure {
  int step;        // time step of the failure
  double time;     // s
  double x, y;     // m, the particle's position at failure
  double energy;   // J/m: elastic energy released by the drop, per metre of thickness (>= 0)
};

// Hazzard & Young (2000) / Yade practice: failures close in space and time form one AE event.
struct ClusterWindow {
  double radius;    // m
  double duration;  // s
};

struct AeCluster {
  int step;          // the first failure's step
  double time;       // the first failure's time, s
  double x, y;       // energy-weighted centroid, m (plain mean of the positions when the energy sums to 0)
  double energy;     // J/m, the summed energy of its failures
  int failures;      // how many failures joined it
  double magnitude;  // ae_magnitude(energy); NaN when energy <= 0 (no magnitude: excluded from b-values)
  int first;         // index into the input of its first failure
};

// M = (2/3) log10(E) - 3.2 (Hazzard & Young 2000; SPEC.md §11) with E in J (here J per metre of
// thickness: the b-value does not depend on that convention, the absolute M does). NaN for E <= 0
// (and for a non-finite E, which the solver does not produce): an event without a magnitude.
double ae_magnitude(double energy);

// Clusters failures given in nondecreasing time order (ties in input order). Rule (single linkage in
// space-time): failure f joins the cluster of an earlier failure g when |x_f - x_g| <= radius
// (Euclidean) and t_f - t_g <= duration. If f links to failures of several clusters, those clusters
// merge into one (union-find). Single linkage lets a chain of failures, each within the window of
// the one before, grow one event past `duration` and past `radius`: a propagating crack is one event.
// Output clusters are ordered by their first failure's index. Deterministic. Cost O(n * failures in
// the window): a sliding time window of recent failures (only failures with t_f - t_g <= duration can
// link). The time order is a precondition (the solver's failures come step by step); input out of
// order is not detected and loses links. radius <= 0 or duration < 0 (or NaN): each failure its own
// cluster. duration = 0 links only simultaneous failures (same time).
std::vector<AeCluster> cluster_failures(const std::vector<Failure>& failures, const ClusterWindow& window);

}  // namespace rocksph
