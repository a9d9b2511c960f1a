#pragma once
// Every parameter of a run, with the paper's values (SPEC.md §2) as defaults. SI units throughout.
#include <cstdint>
#include <string>

#include "solver/errors.hpp"  // InputError for validate()

namespace rocksph {

enum class Platen { frictionless, bonded };

// How a mirror wall holds the specimen (SPEC.md §3 Boundaries). bilateral (default): the ghosts act
// whatever their sign, so the wall can pull. unilateral: the wall pushes and never pulls, as a real
// loading platen or base plate; see SphSolver::kick_and_drift for the rule.
enum class Contact { bilateral, unilateral };

struct Geometry {
  double width = 0.05;    // m
  double height = 0.10;   // m
  double dx = 1.0e-3;     // lattice spacing, m
  double h_over_dx = 1.2; // smoothing length h = h_over_dx * dx
  // Neighbour-list skin. The candidates lie within 2h + skin; the list is rebuilt before any
  // pair can close by more than the skin. 0.4 dx is the smallest skin that keeps the 2 sqrt(2) dx
  // ring out: 20 candidates per particle, all inside the support. 0.5 dx keeps 24, 1 dx
  // (SPEC.md §3) 36 and never rebuilds. The results are the same bits for any skin: the list is
  // sorted by partner, and a pair beyond the support adds exact zeros to every sum.
  double skin_over_dx = 0.4;
  bool lateral_roller = false; // mirror walls on the lateral faces (the confined p_wave_speed column)
};

// The failure rule of material.rule, as its index in the registry (solver/failure_rule.hpp): the
// names live in the registry, so a new rule adds no enumerator here. 0: the paper's.
enum class FailureRuleIndex : int {};

struct Material {
  double density = 2700.0; // kg/m^3
  double youngs = 25.0e9;  // Pa
  double poisson = 0.3;
  double phi0_deg = 30.0;  // initial friction angle
  double phi1_deg = 5.0;   // residual friction angle
  double k1 = 1.0 / 1.8;   // actual / theoretical tensile strength
  double k2 = 0.5;         // residual / actual tensile strength
  bool failure = true;     // off: purely elastic (the elastic_modulus check)
  FailureRuleIndex rule{};  // what a failed particle's stress does; 0: the paper's (SPEC.md §5)
  double band_h = 1.2e-3;   // m; crack_band rule: the h at which the drawn cohesion is the strength
  double onset_length = 3e-3;  // m; nonlocal_onset rule: the radius of the average of the effective stress its onset reads
};

struct Heterogeneity {
  double weibull_m = 3.0;       // shape (homogeneity degree); the paper's schemes: verification/checks/paper.hpp
  double weibull_x0 = 33.0e6;   // Pa; the scale of Eq. 12 (SPEC.md §6)
  bool mean_matched = false;    // option: x0 / Gamma(1 + 1/m) so that the mean is 33 MPa
  std::uint64_t seed = 2020;    // the one uniform field shared by every scheme
  double uniform_cohesion = 0;  // > 0: every particle gets this c (Pa) instead of a Weibull draw
  // 0 (default): one draw per particle. > 0: the field is drawn on square cells of this side (m),
  // row by row from the bottom left as the particles are, and each particle takes the cohesion of
  // the cell its centre lies in (a centre on a cell edge belongs to the cell above / to the right).
  // The material then stays the same when dx is refined (SPEC.md §6); cell = dx gives the same
  // draws, particle for particle, as the default.
  double cell = 0;
};

struct Loading {
  double platen_velocity = 0.2; // m/s, downward
  Platen platen = Platen::frictionless;
  Contact contact = Contact::bilateral;         // the top platen
  Contact bottom_contact = Contact::bilateral;  // the bottom roller
};

struct Numerics {
  double dt = 1.5e-7;            // s
  int steps = 9000;
  double av_alpha = 1.0;         // Monaghan artificial viscosity
  double av_beta = 1.0;
  double av_eta = 0.1;
  bool gradient_correction = false;
  bool jaumann = false;
  int curve_every = 20;          // σ_a-ε_a sample interval, steps
  int ae_bin = 20;               // AE rate bin, steps (the paper: 20)
};

// How failures are grouped into AE events (solver/ae_catalogue.hpp): failures within cluster_radius
// of each other and within cluster_duration form one event. Physical units, so that an event means
// the same under refinement (a window of "5 particle radii", Yade's, would shrink with dx). The
// defaults freeze Hazzard & Young's (2000) and Yade's (Caulk 2018) window at the paper's 1 mm
// lattice: 5 particle radii = 2.5 mm, and 1.5 µs, about the time a P wave (3530 m/s) needs to cross
// the window's 5 mm diameter (Yade: λ D / v_p) and 10 of the paper's time steps.
struct AeClustering {
  double cluster_radius = 2.5e-3;    // m
  double cluster_duration = 1.5e-6;  // s
};

struct RunParams {
  Geometry geometry;
  Material material;
  Heterogeneity heterogeneity;
  Loading loading;
  Numerics numerics;
  AeClustering ae;
};

// Derived elastic constants (plane strain).
struct Elastic {
  double lambda, shear, p_wave, bar_modulus;
  explicit Elastic(const Material& m);
};

// Limits on what the input may ask for. The lattice sides and particle indices are ints.
constexpr std::uint64_t kMaxLatticeSide = 2147483647;  // INT_MAX
constexpr std::uint64_t kMaxParticles = 2147483647;
// Memory a run holds per particle (fields, neighbour list, solver scratch): measured 0.91-0.92 kB
// by the bench target (README, Speed), rounded up.
constexpr std::uint64_t kBytesPerParticle = 1024;

// The lattice geometry.width / dx by geometry.height / dx (call after validate()).
struct LatticeSize {
  std::int64_t nx = 0, ny = 0;
};
LatticeSize lattice_size(const Geometry& g);

// The memory a run may use: set_memory_limit(bytes) (the --max-memory option; 0: none set), else
// the machine's physical memory (sysconf). validate() refuses a specimen whose estimate
// (particles * kBytesPerParticle) exceeds it, before anything is allocated.
void set_memory_limit(std::uint64_t bytes);
std::uint64_t memory_limit();
bool memory_limit_is_set();

// The generator's uniforms u lie in [2^-32, 1 - 2^-32] (GSL mt19937, 32 bits, open interval): the
// cohesions x0 (-ln(1 - u))^(1/m) of a shape m then lie between the two extremes below, which must
// be finite, normal, positive doubles. The smallest m for which they are, for this x0 (and
// mean_matched); validate() refuses a smaller one.
double min_weibull_shape(const Heterogeneity& h);

// Throws InputError naming the first bad field (dotted path as in the config file, e.g.
// "geometry.dx"). Also refuses a time step beyond the stability limit, giving the limit, every count
// beyond the limits above (no integer wrap), a specimen beyond memory_limit(), and a Weibull shape
// below min_weibull_shape().
void validate(const RunParams& p);

}  // namespace rocksph
