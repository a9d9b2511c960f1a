#include "solver/params.hpp"

#include "solver/parameter_table.hpp"

#include <atomic>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <unistd.h>

namespace rocksph {

Elastic::Elastic(const Material& m) {
  shear = m.youngs / (2.0 * (1.0 + m.poisson));
  lambda = m.youngs * m.poisson / ((1.0 + m.poisson) * (1.0 - 2.0 * m.poisson));
  p_wave = std::sqrt((lambda + 2.0 * shear) / m.density);
  bar_modulus = m.youngs / (1.0 - m.poisson * m.poisson);
}

namespace {
void require(bool ok, const char* field, const std::string& what) {
  if (!ok) throw InputError(field, what);
}

std::atomic<std::uint64_t> g_memory_limit{0};

std::string bytes_text(double b) {
  char buf[64];
  if (b >= 1e9) std::snprintf(buf, sizeof buf, "%.3g GB", b / 1e9);
  else if (b >= 1e6) std::snprintf(buf, sizeof buf, "%.3g MB", b / 1e6);
  else std::snprintf(buf, sizeof buf, "%.0f bytes", b);
  return buf;
}

// log of the two extreme cohesions (Pa) of the Weibull field, for u = 2^-32 and u = 1 - 2^-32.
void log_cohesion_range(const Heterogeneity& h, double m, double& lo, double& hi) {
  const double log_scale = std::log(h.weibull_x0) - (h.mean_matched ? std::lgamma(1.0 + 1.0 / m) : 0.0);
  const double u_min = std::ldexp(1.0, -32);
  lo = log_scale + std::log(-std::log1p(-u_min)) / m;  // -ln(1 - 2^-32) ~ 2^-32
  hi = log_scale + std::log(32.0 * std::log(2.0)) / m;  // -ln(2^-32)
}

bool weibull_shape_ok(const Heterogeneity& h, double m) {
  double lo = 0, hi = 0;
  log_cohesion_range(h, m, lo, hi);
  // One unit of log (a factor e) of margin on either side of the normal doubles.
  return std::isfinite(lo) && std::isfinite(hi) && lo > std::log(DBL_MIN) + 1.0 && hi < std::log(DBL_MAX) - 1.0;
}
}  // namespace

LatticeSize lattice_size(const Geometry& g) {
  return {static_cast<std::int64_t>(std::llround(g.width / g.dx)), static_cast<std::int64_t>(std::llround(g.height / g.dx))};
}

void set_memory_limit(std::uint64_t bytes) { g_memory_limit = bytes; }
bool memory_limit_is_set() { return g_memory_limit.load() != 0; }
std::uint64_t memory_limit() {
  if (const std::uint64_t set = g_memory_limit.load()) return set;
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return UINT64_MAX;
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page);
}

double min_weibull_shape(const Heterogeneity& h) {
  double bad = 1e-9, good = 100.0;
  if (!weibull_shape_ok(h, good)) return INFINITY;
  for (int i = 0; i < 200 && good - bad > 1e-12 * good; ++i) {
    const double mid = std::sqrt(bad * good);  // geometric bisection: the bound spans decades
    (weibull_shape_ok(h, mid) ? good : bad) = mid;
  }
  return good;
}

namespace {

// The lattice: each side a whole number (>= 3) of spacings, the counts within the ints, the specimen
// within memory_limit().
void check_lattice(const Geometry& g) {
  auto fits = [&](double len) {
    double n = len / g.dx;
    return std::abs(n - std::round(n)) < 1e-9 * n && std::round(n) >= 3;
  };
  // The counts, in doubles first: nothing below may wrap an int.
  for (auto [len, field] : {std::pair{g.width, "geometry.width"}, {g.height, "geometry.height"}}) {
    const double n = std::round(len / g.dx);
    if (!(n <= static_cast<double>(kMaxLatticeSide))) {
      std::ostringstream os;
      os << "is " << n << " spacings dx, more than the lattice limit of " << kMaxLatticeSide;
      throw InputError(field, os.str());
    }
  }
  require(fits(g.width), "geometry.width", "must be a whole number (>= 3) of spacings dx");
  require(fits(g.height), "geometry.height", "must be a whole number (>= 3) of spacings dx");
  const LatticeSize lat = lattice_size(g);
  const double particles = static_cast<double>(lat.nx) * static_cast<double>(lat.ny);
  std::ostringstream os;
  os << "the specimen " << g.width << " x " << g.height << " m at dx = " << g.dx << " m is " << lat.nx << " x "
     << lat.ny << " = " << static_cast<std::uint64_t>(lat.nx) * static_cast<std::uint64_t>(lat.ny) << " particles";
  if (particles > static_cast<double>(kMaxParticles)) {
    os << ", more than the limit of " << kMaxParticles;
    throw InputError("geometry", os.str());
  }
  const double bytes = particles * static_cast<double>(kBytesPerParticle);
  const std::uint64_t limit = memory_limit();
  if (bytes > static_cast<double>(limit)) {
    os << ", about " << bytes_text(bytes) << " (" << kBytesPerParticle << " bytes each), more than "
       << (memory_limit_is_set() ? "the --max-memory limit of " : "this machine's memory, ") << bytes_text(static_cast<double>(limit));
    throw InputError("geometry", os.str());
  }
}

void check_weibull_shape(const Heterogeneity& h) {
  if (h.uniform_cohesion == 0 && !weibull_shape_ok(h, h.weibull_m)) {
    std::ostringstream os;
    os << "must be at least " << min_weibull_shape(h) << " for weibull_x0 = " << h.weibull_x0 << " Pa"
       << (h.mean_matched ? " (mean_matched)" : "")
       << ": below it x0 (-ln(1 - u))^(1/m) leaves the finite positive doubles for u in the generator's "
          "range [2^-32, 1 - 2^-32]";
    throw InputError("heterogeneity.weibull_m", os.str());
  }
}

void check_cell_count(const Geometry& g, const Heterogeneity& h) {
  if (h.cell > 0) {
    const double cells = std::ceil(g.width / h.cell) * std::ceil(g.height / h.cell);
    require(cells <= static_cast<double>(kMaxParticles) && cells * sizeof(double) * 2 <= static_cast<double>(memory_limit()),
            "heterogeneity.cell", "gives " + std::to_string(cells) + " cells: too many for the field (at most " +
                                      std::to_string(kMaxParticles) + " and within memory)");
  }
}

// Courant limit: dt * c_p / h <= 1 (the paper runs at 0.44); beyond it the leap-frog blows up.
void check_courant(const RunParams& p) {
  const double h_len = p.geometry.h_over_dx * p.geometry.dx;
  const double limit = h_len / Elastic(p.material).p_wave;
  if (p.numerics.dt > limit) {
    std::ostringstream os;
    os << "time step " << p.numerics.dt << " s exceeds the stability limit h/c_p = " << limit << " s";
    throw InputError("numerics.dt", os.str());
  }
}

}  // namespace

// The table's ranges in table order, each cross-field check after the fields it reads, so the first
// bad field of a run is the one reported.
void validate(const RunParams& p) {
  check_range(*find_parameter("geometry.dx"), p);  // first: the other lengths are counted in dx
  std::size_t next = check_ranges(p, 0, "geometry.dx");
  check_lattice(p.geometry);
  next = check_ranges(p, next, "material.phi1_deg");
  require(p.material.phi1_deg <= p.material.phi0_deg, "material.phi1_deg", "must not exceed phi0_deg");
  next = check_ranges(p, next, "heterogeneity.weibull_x0");
  check_weibull_shape(p.heterogeneity);
  next = check_ranges(p, next, "heterogeneity.cell");
  check_cell_count(p.geometry, p.heterogeneity);
  check_ranges(p, next);
  check_courant(p);
}

}  // namespace rocksph
