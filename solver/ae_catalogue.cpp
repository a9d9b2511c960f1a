#include "solver/ae_catalogue.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>

namespace rocksph {

namespace {

// Union-find whose root is always the lowest index of its set: the root of a cluster is its first
// failure, so the output order and AeCluster::first need no second pass. Path halving keeps finds
// short; a cluster's root never changes except by merging into a lower one.
class FirstFailureSets {
 public:
  explicit FirstFailureSets(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), std::size_t{0}); }

  std::size_t find(std::size_t i) {
    while (parent_[i] != i) {
      parent_[i] = parent_[parent_[i]];
      i = parent_[i];
    }
    return i;
  }

  void join(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<std::size_t> parent_;
};

// |p_f - p_g| <= radius. The box test rejects most pairs cheaply; hypot is exact along an axis, so a
// pair exactly `radius` apart on a lattice row links as the rule says.
bool within(const Failure& f, const Failure& g, double radius) {
  const double dx = f.x - g.x, dy = f.y - g.y;
  if (std::abs(dx) > radius || std::abs(dy) > radius) return false;
  return std::hypot(dx, dy) <= radius;
}

// The running sums of one cluster, in input order (deterministic).
struct ClusterSums {
  double energy = 0, ex = 0, ey = 0, x = 0, y = 0;
};

AeCluster finish(const Failure& first, std::size_t first_index, int count, const ClusterSums& s) {
  AeCluster c{};
  c.step = first.step;
  c.time = first.time;
  c.energy = s.energy;
  c.failures = count;
  c.first = static_cast<int>(first_index);
  // Energy-weighted where there is energy to weigh by; otherwise (all zero) the plain mean, so the
  // centroid is never 0/0. count >= 1 always.
  if (s.energy > 0) {
    c.x = s.ex / s.energy;
    c.y = s.ey / s.energy;
  } else {
    c.x = s.x / count;
    c.y = s.y / count;
  }
  c.magnitude = ae_magnitude(s.energy);
  return c;
}

}  // namespace

double ae_magnitude(double energy) {
  if (!(energy > 0) || !std::isfinite(energy)) return std::numeric_limits<double>::quiet_NaN();
  return 2.0 / 3.0 * std::log10(energy) - 3.2;
}

std::vector<AeCluster> cluster_failures(const std::vector<Failure>& failures, const ClusterWindow& window) {
  const std::size_t n = failures.size();
  FirstFailureSets sets(n);
  // The negated tests also send NaN to "no links".
  const bool links_any = window.radius > 0 && window.duration >= 0;
  if (links_any) {
    std::size_t oldest = 0;  // the first failure still within `duration` of failure f
    for (std::size_t f = 0; f < n; ++f) {
      // Times are nondecreasing, so a failure that left the window stays out; t_f - t_f = 0 keeps
      // oldest <= f.
      while (oldest < f && failures[f].time - failures[oldest].time > window.duration) ++oldest;
      for (std::size_t g = oldest; g < f; ++g)
        if (within(failures[f], failures[g], window.radius)) sets.join(f, g);
    }
  }

  // Roots are the lowest index of their set, so each cluster is met first at its root, in order.
  std::vector<std::size_t> slot(n);  // the cluster of each root
  std::vector<std::size_t> roots;
  std::vector<ClusterSums> sums;
  std::vector<int> counts;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t r = sets.find(i);
    if (r == i) {
      slot[i] = roots.size();
      roots.push_back(i);
      sums.emplace_back();
      counts.push_back(0);
    }
    const std::size_t k = slot[r];
    const Failure& f = failures[i];
    ClusterSums& s = sums[k];
    s.energy += f.energy;
    s.ex += f.energy * f.x;
    s.ey += f.energy * f.y;
    s.x += f.x;
    s.y += f.y;
    ++counts[k];
  }

  std::vector<AeCluster> clusters;
  clusters.reserve(roots.size());
  for (std::size_t k = 0; k < roots.size(); ++k)
    clusters.push_back(finish(failures[roots[k]], roots[k], counts[k], sums[k]));
  return clusters;
}

}  // namespace rocksph
