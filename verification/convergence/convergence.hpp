#pragma once
// Solution verification: what the reported quantities do when the lattice is refined with the
// material held fixed (heterogeneity.cell), in the sense of ASME V&V 10 (code verification asks
// for an order of accuracy, solution verification for the discretisation error of what is
// reported). Elastic: the wave speeds and the modulus against the continuum and against the limit
// the discretisation tends to at fixed h/dx. Failure: sigma_c, eps_c, AE per unit area and the
// band, per scheme over seeds, with Richardson extrapolation and Roache's grid convergence index
// where the sequence is monotone. All pure functions of measurements: the runs are the caller's.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "solver/params.hpp"

namespace rocksph {

inline constexpr const char* convergence_schema = "rocksph.convergence/1";

// SPEC.md §4's lattice moment sum_j V_j (x_j - x_i) dW_ij/dx_i of an interior particle of the
// square lattice at h = h_over_dx dx (0.9452 at 1.2). Summed from the kernel's formula written out
// here, not from the solver's kernel class, so that a broken solver kernel shows against it.
double lattice_factor(double h_over_dx);

// The limits the discrete elastic quantities tend to as dx -> 0 at fixed h/dx (SPEC.md §4): the
// strain rate and the stress divergence each carry the factor f, so wave speeds tend to f c, or
// sqrt(f) c with the velocity gradient corrected; the quasi-static modulus to f E', or E'.
double speed_limit_factor(double h_over_dx, bool corrected);
double modulus_limit_factor(double h_over_dx, bool corrected);

// `base` on the lattice of spacing dx (m): dt scaled with dx (the same Courant number at the same
// h/dx), steps with 1/dx (the same final strain), curve_every and ae_bin with 1/dx (the same
// sampling in strain and the same AE-rate bin in time: 20 steps = 3 us at 1 mm). Throws InputError
// ("--dx") when dx does not divide the paper's steps and bins into whole numbers.
RunParams at_resolution(const RunParams& base, double dx);

// `base` on the lattice of spacing dx (m) at a fixed smoothing length h (m): h/dx = h / dx, the time
// step set by the Courant limit of h (base.dt scaled by h over base's h: the base's Courant number),
// steps, curve_every and ae_bin scaled by the time step so that the final strain, the sampling in
// strain and the AE bin in time are the base's. The SPH analogue of refining at a fixed horizon
// (issue 22): the band follows h, not dx. InputError ("--fixed-h") when h/dx leaves the parameter
// table's range or a count is not whole.
RunParams at_fixed_h(const RunParams& base, double dx, double h);

// Richardson extrapolation over three levels refined by a constant ratio r > 1 (fine, medium,
// coarse values), following Roache: R = (medium - fine) / (coarse - medium). 0 < R < 1: monotone
// convergence at the observed order p = ln(1/R) / ln r, extrapolated value fine + (fine - medium)
// / (r^p - 1) and GCI_fine = 1.25 |(fine - medium) / fine| / (r^p - 1). R < 0: oscillatory;
// R >= 1: not converging; both without an order or extrapolation.
struct Richardson {
  std::string behaviour;  // "monotone", "oscillatory", "diverging", "constant"; "incomplete": a value missing
  double ratio_R = std::numeric_limits<double>::quiet_NaN();
  double order = std::numeric_limits<double>::quiet_NaN();
  double extrapolated = std::numeric_limits<double>::quiet_NaN();
  double gci_fine = std::numeric_limits<double>::quiet_NaN();  // relative
};
Richardson richardson(double fine, double medium, double coarse, double ratio);

// The observed order of an error that falls from e_coarse to e_fine over one refinement by ratio.
double observed_order(double error_coarse, double error_fine, double ratio);

// ------------------------------------------------------------------------------------ elastic
struct ElasticLevel {
  double dx = 0;  // m
  double p_wave = 0, bar_wave = 0, modulus = 0;  // m/s, m/s, Pa (0: not measured)
  double seconds = 0;
};
struct ElasticSeries {
  double h_over_dx = 1.2;
  bool corrected = false;
  std::vector<ElasticLevel> levels;  // coarse to fine, each dx half the previous
};
// Per series and quantity: the values, their errors against the continuum and against the limit,
// the observed order of each error between consecutive levels, and a statement of what converges.
nlohmann::ordered_json elastic_study_json(const RunParams& base, const std::vector<ElasticSeries>& series);

// ------------------------------------------------------------------------------------ failure
// What one failure run reports for the study, from its result.json.
struct FailureValues {
  double peak_MPa = 0, peak_strain = 0;
  double ae_before_peak_per_cm2 = 0, ae_total_per_cm2 = 0;  // counts / specimen area
  double failed_area_share = 0;   // ae_total dx^2 / area: the share of the specimen that failed
  double band_angle_deg = 0;      // |principal axis| of the main band from the horizontal
  double band_width_mm = 0;       // sqrt(12 var_perp) of the band's particles: a uniform band's width
  double band_width_over_dx = 0;
  // The AE catalogue's candidates for converging where the counts do not (issue 21), per cm^2 of the
  // specimen; NaN for a result written before them.
  double ae_energy_per_cm2 = 0;    // J/m released by the AE events
  double drop_energy_per_cm2 = 0;  // J/m released by every drop
  double ae_clusters_per_cm2 = 0;  // clustered AE events
  // Issue 22's quantities named in advance: the softening after the peak, the b-value of the run's
  // clustered events (NaN when it has too few), the band in units of the smoothing length.
  double post_peak_slope_GPa = 0;  // secant from the peak to the first sample at 80% of it; NaN if none
  double b_value = 0;
  double band_width_over_h = 0;
  // Whether the run passed its peak: the last sample of the curve 5% or more below it. Otherwise
  // sigma_c and eps_c are only lower bounds (a rule that strengthens with refinement can need a
  // longer loading than the paper's).
  bool peak_reached = true;
  double seconds = 0;             // wall time of the run
  double particle_steps = 0;
};
FailureValues failure_values(const nlohmann::json& result);

struct FailureQuantity {
  const char* name;
  const char* unit;
  const char* what;
  double FailureValues::*member;
};
const std::vector<FailureQuantity>& failure_quantities();

struct FailureLevel {
  double dx = 0;
  std::vector<std::uint64_t> seeds;
  std::vector<FailureValues> runs;  // per seed, the same seeds at every level (paired)
};
struct FailureScheme {
  int scheme = 0;
  double m = 0;
  std::vector<FailureLevel> levels;  // coarse to fine, each dx half the previous
};
// Per scheme and quantity: per level the seed mean, sd and range; Richardson over the three finest
// levels of the seed means (and over the three coarsest when there are four); the paired change
// from each level to the finest with its 95% t-interval; how far the paper's dx = 1 mm is from the
// extrapolated (or the finest) value; a statement.
// With paper_levels false (a path whose 1 mm level is not the paper's lattice, e.g. fixed h), no
// level is called the paper's resolution.
nlohmann::ordered_json failure_study_json(const std::vector<FailureScheme>& schemes, bool paper_levels = true);

// One scheme of a failure study document (failure_study_json) read back: per level its seeds and
// every quantity's per-seed values, the levels restricted to dx_mm (all when empty). So a study can
// be judged again on the levels another study has too. peak_reached is read back from the levels'
// peak_not_reached counts (the first that many seeds of the level marked).
FailureScheme failure_scheme_from_json(const nlohmann::ordered_json& scheme, const std::vector<double>& dx_mm = {});

// The mesh-objectivity verdict of one quantity (issue 22), from its document in failure_study_json:
// objective when the Richardson sequence of the three finest levels is monotone (or constant) with
// a GCI of the finest below `gci_limit`, and the paired change over the last refinement is not
// resolved beyond `change_limit` of the finest mean (its 95% interval over the seeds does not lie
// wholly beyond ±change_limit); not objective otherwise, with the reason in numbers.
struct ObjectivityVerdict {
  bool objective = false;
  std::string why;
};
ObjectivityVerdict objectivity_verdict(const nlohmann::ordered_json& quantity, double gci_limit = 0.10,
                                       double change_limit = 0.10);

}  // namespace rocksph
