#include "verification/convergence/convergence.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "verification/ensemble/ensemble.hpp"
#include "verification/checks/trends.hpp"

namespace rocksph {

namespace {

using ojson = nlohmann::ordered_json;

// dphi/dq of SPEC.md §4's kernel, written out again on purpose (see lattice_factor).
double spec_dphi(double q) {
  if (q < 1.0) return 3.0 * q * q - 6.0;
  if (q < 2.0) return -3.0 * (2.0 - q) * (2.0 - q);
  return 0.0;
}

double rel(double value, double reference) { return value / reference - 1.0; }

// null for NaN (JSON has no NaN).
ojson number(double v) { return std::isfinite(v) ? ojson(v) : ojson(nullptr); }

std::string pct(double v, int digits = 2) {
  if (!std::isfinite(v)) return "n/a";
  char b[64];
  std::snprintf(b, sizeof b, "%+.*f%%", digits, 100 * v);
  return b;
}
std::string num(double v, int digits = 3) {
  if (!std::isfinite(v)) return "n/a";
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

}  // namespace

double lattice_factor(double h_over_dx) {
  // Unit spacing, h = h_over_dx: sum over the lattice of V (x_j - x_i) dW/dx_i with V = 1,
  // dW/dx_i = alpha/h phi'(q) (x_i - x_j)/r, alpha = 1/(3 pi h^2).
  const double h = h_over_dx, alpha = 1.0 / (3.0 * std::numbers::pi * h * h);
  const int reach = static_cast<int>(std::ceil(2.0 * h));
  double sum = 0;
  for (int i = -reach; i <= reach; ++i)
    for (int j = -reach; j <= reach; ++j) {
      const double r = std::hypot(i, j);
      if (r == 0 || r >= 2.0 * h) continue;
      const double xj_minus_xi = i, xi_minus_xj = -i;
      sum += xj_minus_xi * alpha / h * spec_dphi(r / h) * xi_minus_xj / r;
    }
  return sum;
}

double speed_limit_factor(double h_over_dx, bool corrected) {
  const double f = lattice_factor(h_over_dx);
  return corrected ? std::sqrt(f) : f;
}
double modulus_limit_factor(double h_over_dx, bool corrected) { return corrected ? 1.0 : lattice_factor(h_over_dx); }

RunParams at_resolution(const RunParams& base, double dx) {
  RunParams p = base;
  const double ratio = base.geometry.dx / dx;  // > 1 when refining
  auto whole = [&](int count, const char* what) {
    const double v = count * ratio;
    if (!(std::abs(v - std::round(v)) < 1e-9 * std::max(1.0, v)) || std::round(v) < 1)
      throw InputError("--dx", num(dx * 1e3, 6) + " mm does not scale " + what + " (" + std::to_string(count) +
                                   " at " + num(base.geometry.dx * 1e3, 6) + " mm) to a whole number");
    return static_cast<int>(std::round(v));
  };
  p.geometry.dx = dx;
  p.numerics.dt = base.numerics.dt / ratio;
  p.numerics.steps = whole(base.numerics.steps, "numerics.steps");
  p.numerics.curve_every = whole(base.numerics.curve_every, "numerics.curve_every");
  p.numerics.ae_bin = whole(base.numerics.ae_bin, "numerics.ae_bin");
  validate(p);
  return p;
}

RunParams at_fixed_h(const RunParams& base, double dx, double h) {
  RunParams p = base;
  const double base_h = base.geometry.h_over_dx * base.geometry.dx, ratio = h / base_h;  // dt grows with h
  auto whole = [&](int count, const char* what) {
    const double v = count / ratio;
    if (!(std::abs(v - std::round(v)) < 1e-9 * std::max(1.0, v)) || std::round(v) < 1)
      throw InputError("--fixed-h", num(h * 1e3, 6) + " mm does not scale " + what + " (" + std::to_string(count) +
                                        " at h = " + num(base_h * 1e3, 6) + " mm) to a whole number");
    return static_cast<int>(std::round(v));
  };
  p.geometry.dx = dx;
  p.geometry.h_over_dx = h / dx;
  p.numerics.dt = base.numerics.dt * ratio;
  p.numerics.steps = whole(base.numerics.steps, "numerics.steps");
  p.numerics.curve_every = whole(base.numerics.curve_every, "numerics.curve_every");
  p.numerics.ae_bin = whole(base.numerics.ae_bin, "numerics.ae_bin");
  try {
    validate(p);
  } catch (const InputError& e) {
    throw InputError("--fixed-h", num(h * 1e3, 6) + " mm at dx = " + num(dx * 1e3, 6) + " mm: " + e.field + ": " + e.reason);
  }
  return p;
}

Richardson richardson(double fine, double medium, double coarse, double ratio) {
  Richardson r;
  // A level without a value (a b-value with too few events) leaves no sequence to judge.
  if (!std::isfinite(fine) || !std::isfinite(medium) || !std::isfinite(coarse)) {
    r.behaviour = "incomplete";
    return r;
  }
  const double e21 = medium - fine, e32 = coarse - medium;
  const double scale = std::max({std::abs(fine), std::abs(medium), std::abs(coarse), 1e-300});
  if (std::abs(e21) <= 1e-12 * scale && std::abs(e32) <= 1e-12 * scale) {
    r.behaviour = "constant";
    r.extrapolated = fine;
    r.gci_fine = 0;
    return r;
  }
  r.ratio_R = e32 != 0 ? e21 / e32 : std::copysign(HUGE_VAL, e21);
  if (r.ratio_R < 0) {
    r.behaviour = "oscillatory";
  } else if (r.ratio_R >= 1) {
    r.behaviour = "diverging";
  } else {
    r.behaviour = "monotone";
    r.order = std::log(1.0 / r.ratio_R) / std::log(ratio);
    const double denom = std::pow(ratio, r.order) - 1.0;
    r.extrapolated = fine + (fine - medium) / denom;
    r.gci_fine = fine != 0 ? 1.25 * std::abs((fine - medium) / fine) / denom : HUGE_VAL;
  }
  return r;
}

double observed_order(double error_coarse, double error_fine, double ratio) {
  if (!(error_coarse != 0 && error_fine != 0)) return std::numeric_limits<double>::quiet_NaN();
  return std::log(std::abs(error_coarse / error_fine)) / std::log(ratio);
}

// ------------------------------------------------------------------------------------ elastic

namespace {

struct ElasticQuantity {
  const char* name;
  const char* unit;
  double ElasticLevel::*member;
  double continuum;
  double limit_factor;
  const char* why;
};

ojson elastic_quantity_json(const ElasticSeries& s, const ElasticQuantity& q) {
  ojson levels = ojson::array();
  std::vector<double> dxs, vs;
  for (const auto& l : s.levels) {
    const double v = l.*q.member;
    if (!(v > 0)) continue;
    dxs.push_back(l.dx), vs.push_back(v);
  }
  const double limit = q.limit_factor * q.continuum;
  std::vector<double> orders;
  for (std::size_t k = 0; k < vs.size(); ++k) {
    ojson l = {{"dx_mm", dxs[k] * 1e3}, {"value", vs[k]}, {"error_vs_continuum", rel(vs[k], q.continuum)},
               {"error_vs_limit", rel(vs[k], limit)}};
    if (k > 0) {
      orders.push_back(observed_order(rel(vs[k - 1], limit), rel(vs[k], limit), dxs[k - 1] / dxs[k]));
      l["observed_order_vs_limit"] = number(orders.back());
    }
    levels.push_back(l);
  }
  // What the sequence does: the error against the continuum settles at the limit's (1 - factor)
  // whatever dx; the error against the limit either falls (an order) or is already at the pick's noise.
  std::string statement;
  if (!vs.empty()) {
    const double e_first = rel(vs.front(), limit), e_last = rel(vs.back(), limit);
    bool monotone = vs.size() >= 2;
    for (std::size_t k = 1; k < vs.size(); ++k)
      monotone = monotone && std::abs(rel(vs[k], limit)) < std::abs(rel(vs[k - 1], limit));
    statement = std::string("tends to ") + num(q.limit_factor, 4) + " x the continuum (" + q.why +
                "), not to the continuum: at dx = " + num(dxs.back() * 1e3, 3) + " mm it is " +
                pct(rel(vs.back(), q.continuum)) + " from the continuum and " + pct(e_last) + " from the limit";
    if (monotone)
      statement += "; the error against the limit falls monotonically (" + pct(e_first) + " -> " + pct(e_last) +
                   "), observed order " + num(orders.back(), 2) + " over the last refinement";
    else
      statement += "; the error against the limit does not fall monotonically: it is within the measurement's "
                   "resolution at every dx";
  }
  return {{"quantity", q.name},      {"unit", q.unit},  {"continuum", q.continuum}, {"limit_factor", q.limit_factor},
          {"limit", limit},          {"levels", levels}, {"statement", statement}};
}

}  // namespace

nlohmann::ordered_json elastic_study_json(const RunParams& base, const std::vector<ElasticSeries>& series) {
  const Elastic e(base.material);
  const double rho = base.material.density;
  ojson out = ojson::array();
  for (const auto& s : series) {
    const double fs = speed_limit_factor(s.h_over_dx, s.corrected), fm = modulus_limit_factor(s.h_over_dx, s.corrected);
    const char* why_speed = s.corrected ? "sqrt of the lattice factor: the stress divergence keeps it"
                                        : "the lattice factor, once in the strain rate and once in the divergence";
    const char* why_modulus = s.corrected ? "the corrected strain rate is exact for a linear field"
                                          : "the lattice factor of the strain rate";
    const std::vector<ElasticQuantity> qs = {
        {"p_wave_speed", "m/s", &ElasticLevel::p_wave, e.p_wave, fs, why_speed},  // Elastic::p_wave is the speed
        {"bar_wave_speed", "m/s", &ElasticLevel::bar_wave, std::sqrt(e.bar_modulus / rho), fs, why_speed},
        {"modulus", "Pa", &ElasticLevel::modulus, e.bar_modulus, fm, why_modulus}};
    ojson quantities = ojson::array();
    for (const auto& q : qs) quantities.push_back(elastic_quantity_json(s, q));
    double seconds = 0;
    for (const auto& l : s.levels) seconds += l.seconds;
    out.push_back({{"h_over_dx", s.h_over_dx},
                   {"gradient_correction", s.corrected},
                   {"lattice_factor", lattice_factor(s.h_over_dx)},
                   {"quantities", quantities},
                   {"seconds", seconds}});
  }
  return out;
}

// ------------------------------------------------------------------------------------ failure

namespace {
// The secant of the sigma-eps curve from its peak to the first later sample at or below 80% of the
// peak, in GPa (negative: softening); NaN when the curve never falls that far.
double post_peak_slope_GPa(const nlohmann::json& curve) {
  const auto& strain = curve.at("strain");
  const auto& stress = curve.at("stress_MPa");
  std::size_t peak = 0;
  for (std::size_t i = 0; i < stress.size(); ++i)
    if (stress[i].get<double>() > stress[peak].get<double>()) peak = i;
  const double top = stress.empty() ? 0.0 : stress[peak].get<double>();
  for (std::size_t i = peak + 1; i < stress.size(); ++i)
    if (stress[i].get<double>() <= 0.8 * top) {
      const double de = strain[i].get<double>() - strain[peak].get<double>();
      return de > 0 ? (stress[i].get<double>() - top) / de * 1e-3 : std::nan("");
    }
  return std::nan("");
}
}  // namespace

FailureValues failure_values(const nlohmann::json& r) {
  FailureValues v;
  const auto& s = r.at("summary");
  const auto& g = r.at("parameters").at("geometry");
  const double dx = g.at("dx").get<double>();
  const double area_cm2 = g.at("width").get<double>() * g.at("height").get<double>() * 1e4;
  v.peak_MPa = s.at("peak_stress_MPa").get<double>();
  v.peak_strain = s.at("peak_strain").get<double>();
  v.ae_before_peak_per_cm2 = s.at("ae_before_peak").get<double>() / area_cm2;
  v.ae_total_per_cm2 = s.at("ae_total").get<double>() / area_cm2;
  v.failed_area_share = s.at("ae_total").get<double>() * dx * dx * 1e4 / area_cm2;
  const double nan = std::nan("");
  v.ae_energy_per_cm2 = s.value("ae_energy_J_per_m", nan) / area_cm2;
  v.drop_energy_per_cm2 = s.value("drop_energy_J_per_m", nan) / area_cm2;
  v.ae_clusters_per_cm2 = s.value("ae_clusters", nan) / area_cm2;
  const ShearBand band = main_shear_band(r);
  v.band_angle_deg = std::abs(band.angle_deg);
  v.band_width_over_dx = band.width_spacings;
  v.band_width_mm = band.width_spacings * dx * 1e3;
  v.band_width_over_h = band.width_spacings / g.at("h_over_dx").get<double>();
  const auto b = s.find("b_value");
  v.b_value = b != s.end() && b->is_number() ? b->get<double>() : nan;
  v.post_peak_slope_GPa = post_peak_slope_GPa(r.at("curve"));
  const auto& curve_stress = r.at("curve").at("stress_MPa");
  v.peak_reached = !curve_stress.empty() && curve_stress.back().get<double>() <= 0.95 * v.peak_MPa;
  const auto& perf = r.at("performance");
  v.seconds = perf.value("wall_seconds", 0.0);
  v.particle_steps = static_cast<double>(r.at("cohesion_MPa").size()) * r.at("parameters").at("numerics").at("steps").get<double>();
  return v;
}

const std::vector<FailureQuantity>& failure_quantities() {
  static const std::vector<FailureQuantity> q = {
      {"peak_stress", "MPa", "peak stress sigma_c", &FailureValues::peak_MPa},
      {"peak_strain", "1", "strain at the peak eps_c", &FailureValues::peak_strain},
      {"ae_before_peak_per_cm2", "1/cm^2", "AE events before the peak per cm^2", &FailureValues::ae_before_peak_per_cm2},
      {"ae_total_per_cm2", "1/cm^2", "AE events in total per cm^2", &FailureValues::ae_total_per_cm2},
      {"failed_area_share", "1", "share of the specimen's area failed (AE total x dx^2 / area)", &FailureValues::failed_area_share},
      {"band_angle", "deg", "main band's axis from the horizontal (absolute)", &FailureValues::band_angle_deg},
      {"band_width", "mm", "main band's width (sqrt(12 var + 1) spacings)", &FailureValues::band_width_mm},
      {"band_width_over_dx", "spacings", "main band's width in lattice spacings", &FailureValues::band_width_over_dx},
      {"ae_energy_per_cm2", "J/m per cm^2", "energy released by the AE events per cm^2 (J per metre of thickness)", &FailureValues::ae_energy_per_cm2},
      {"drop_energy_per_cm2", "J/m per cm^2", "energy released by every drop per cm^2 (J per metre of thickness)", &FailureValues::drop_energy_per_cm2},
      {"ae_clusters_per_cm2", "1/cm^2", "clustered AE events per cm^2", &FailureValues::ae_clusters_per_cm2},
      {"post_peak_slope", "GPa", "secant from the peak to the first sample at 80% of it (softening: negative)", &FailureValues::post_peak_slope_GPa},
      {"b_value", "1", "Aki-Utsu b-value of the run's clustered AE events", &FailureValues::b_value},
      {"band_width_over_h", "h", "main band's width in smoothing lengths h", &FailureValues::band_width_over_h},
  };
  return q;
}

namespace {

std::vector<double> values_of(const FailureLevel& l, double FailureValues::*member) {
  std::vector<double> v;
  for (const auto& r : l.runs) v.push_back(r.*member);
  return v;
}

ojson stats_json(const SampleStats& s) {
  return {{"n", s.n}, {"mean", number(s.mean)}, {"sd", number(s.sd)}, {"min", number(s.min)}, {"max", number(s.max)}};
}

ojson richardson_json(const Richardson& r, const std::vector<double>& dx_mm) {
  return {{"levels_dx_mm", dx_mm},         {"behaviour", r.behaviour}, {"R", number(r.ratio_R)},
          {"observed_order", number(r.order)}, {"extrapolated", number(r.extrapolated)}, {"gci_fine", number(r.gci_fine)}};
}

ojson failure_quantity_json(const FailureScheme& s, const FailureQuantity& q, bool paper_levels) {
  const auto& levels = s.levels;
  const std::size_t n = levels.size();
  if (n == 0) {  // a scheme without levels (a study read back without them): nothing to judge, no finest level
    ojson out = {{"quantity", q.name}, {"unit", q.unit}, {"what", q.what}, {"levels", ojson::array()}, {"statement", "no levels"}};
    const ObjectivityVerdict v = objectivity_verdict(out);
    out["objectivity"] = {{"objective", v.objective}, {"why", v.why}};
    return out;
  }
  ojson per_level = ojson::array();
  std::vector<double> means;
  for (const auto& l : levels) {
    const SampleStats st = sample_stats(values_of(l, q.member));
    means.push_back(st.mean);
    ojson j = {{"dx_mm", l.dx * 1e3}, {"values", values_of(l, q.member)}};
    j.update(stats_json(st));
    long unreached = 0;
    for (const auto& r : l.runs) unreached += !r.peak_reached;
    if (unreached > 0) j["peak_not_reached"] = unreached;
    per_level.push_back(j);
  }
  // Paired by seed: the change from each level to the finest, with its 95% interval, against the
  // spread from seed to seed at the finest level (the cohesion field is the larger uncertainty).
  const std::vector<double> finest = values_of(levels.back(), q.member);
  const SampleStats spread = sample_stats(finest);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    std::vector<double> d;
    const auto v = values_of(levels[k], q.member);
    for (std::size_t i = 0; i < v.size() && i < finest.size(); ++i) d.push_back(v[i] - finest[i]);
    const SampleStats ds = sample_stats(d);
    per_level[k]["change_to_finest"] = {{"mean", number(ds.mean)}, {"ci_lo", number(ds.ci_lo)}, {"ci_hi", number(ds.ci_hi)},
                                        {"resolved", std::isfinite(ds.ci_lo) && (ds.ci_lo > 0 || ds.ci_hi < 0)}};
  }
  ojson out = {{"quantity", q.name}, {"unit", q.unit}, {"what", q.what}, {"levels", per_level}};
  std::string statement;
  const double fine_dx = levels.back().dx * 1e3;
  // The paper's 1 mm level, when studied.
  std::size_t paper = n;
  for (std::size_t k = 0; k < n && paper_levels; ++k)
    if (std::abs(levels[k].dx - 1e-3) < 1e-12) paper = k;
  if (n >= 3) {
    std::vector<double> dx3 = {levels[n - 1].dx * 1e3, levels[n - 2].dx * 1e3, levels[n - 3].dx * 1e3};
    const Richardson fine3 = richardson(means[n - 1], means[n - 2], means[n - 3], levels[n - 2].dx / levels[n - 1].dx);
    out["richardson_finest"] = richardson_json(fine3, dx3);
    if (n >= 4) {
      std::vector<double> dxc = {levels[n - 2].dx * 1e3, levels[n - 3].dx * 1e3, levels[n - 4].dx * 1e3};
      out["richardson_coarsest"] =
          richardson_json(richardson(means[n - 2], means[n - 3], means[n - 4], levels[n - 3].dx / levels[n - 2].dx), dxc);
    }
    const double target = fine3.behaviour == "monotone" ? fine3.extrapolated : means[n - 1];
    const char* target_name = fine3.behaviour == "monotone" ? "the extrapolated value" : "the finest level";
    out["reference_value"] = number(target);
    out["reference_is"] = target_name;
    if (paper < n) out["paper_resolution_error"] = number(rel(means[paper], target));
    statement = fine3.behaviour == "monotone"
                    ? "converges monotonically over " + num(dx3[2], 3) + " -> " + num(dx3[0], 3) + " mm at observed order " +
                          num(fine3.order, 2) + ", extrapolated " + num(fine3.extrapolated, 4) + " " + q.unit +
                          " (GCI of the finest " + pct(fine3.gci_fine, 1) + ")"
                    : "is " + fine3.behaviour + " over " + num(dx3[2], 3) + " -> " + num(dx3[0], 3) +
                          " mm (R = " + num(fine3.ratio_R, 2) + "): no order or extrapolation";
    if (paper < n)
      statement += "; dx = 1 mm is " + pct(rel(means[paper], target), 1) + " from " + target_name;
  }
  // Changes below the seed spread are not a resolved trend.
  if (paper < n && paper + 1 < n) {
    const auto& c = per_level[paper]["change_to_finest"];
    const bool resolved = c["resolved"].get<bool>();
    statement += std::string("; the paired change from 1 mm to ") + num(fine_dx, 3) + " mm is " +
                 (resolved ? "resolved" : "not resolved") + " over " + std::to_string(finest.size()) +
                 " seeds (seed-to-seed sd " + num(spread.sd, 3) + " " + q.unit + ")";
  }
  out["statement"] = statement;
  const ObjectivityVerdict v = objectivity_verdict(out);
  out["objectivity"] = {{"objective", v.objective}, {"why", v.why}};
  return out;
}

}  // namespace

FailureScheme failure_scheme_from_json(const nlohmann::ordered_json& scheme, const std::vector<double>& dx_mm) {
  FailureScheme s;
  s.scheme = scheme.at("scheme").get<int>();
  s.m = scheme.at("m").get<double>();
  const auto seeds = scheme.at("seeds").get<std::vector<std::uint64_t>>();
  const auto& quantities = scheme.at("quantities");
  if (quantities.empty()) return s;
  const auto value = [](const nlohmann::ordered_json& j) { return j.is_number() ? j.get<double>() : std::nan(""); };
  const auto& first = quantities.at(0).at("levels");
  for (std::size_t k = 0; k < first.size(); ++k) {
    const double dx = value(first[k].at("dx_mm"));
    bool wanted = dx_mm.empty();
    for (double d : dx_mm) wanted = wanted || std::abs(d - dx) < 1e-9;
    if (!wanted) continue;
    FailureLevel l;
    l.dx = dx * 1e-3;
    l.seeds = seeds;
    l.runs.resize(seeds.size());
    for (const auto& q : quantities) {
      const FailureQuantity* known = nullptr;
      for (const auto& fq : failure_quantities())
        if (q.at("quantity") == fq.name) known = &fq;
      if (!known) continue;
      const auto& values = q.at("levels").at(k).at("values");
      for (std::size_t i = 0; i < l.runs.size() && i < values.size(); ++i) l.runs[i].*(known->member) = value(values[i]);
      const long unreached = q.at("levels").at(k).value("peak_not_reached", 0L);
      for (long i = 0; i < unreached && i < static_cast<long>(l.runs.size()); ++i) l.runs[static_cast<std::size_t>(i)].peak_reached = false;
    }
    s.levels.push_back(std::move(l));
  }
  return s;
}

ObjectivityVerdict objectivity_verdict(const nlohmann::ordered_json& q, double gci_limit, double change_limit) {
  ObjectivityVerdict v;
  const auto& levels = q.at("levels");
  if (levels.size() < 3 || !q.contains("richardson_finest")) {
    v.why = "fewer than three levels: no Richardson sequence";
    return v;
  }
  const auto value = [](const nlohmann::ordered_json& j) { return j.is_number() ? j.get<double>() : std::nan(""); };
  const auto& r = q.at("richardson_finest");
  const std::string behaviour = r.at("behaviour").get<std::string>();
  const double gci = value(r.at("gci_fine"));
  const double finest = value(levels.back().at("mean"));
  const auto& change = levels[levels.size() - 2].at("change_to_finest");
  // The last refinement's change, finest minus the level before it (change_to_finest is the
  // reverse), relative to the finest mean.
  const double scale = std::abs(finest);
  const double lo = -value(change.at("ci_hi")) / scale, hi = -value(change.at("ci_lo")) / scale;
  const double mean = -value(change.at("mean")) / scale;
  const bool monotone = behaviour == "monotone" || behaviour == "constant";
  const bool gci_ok = monotone && std::isfinite(gci) && gci < gci_limit;
  const bool change_beyond = std::isfinite(lo) && std::isfinite(hi) && (lo > change_limit || hi < -change_limit);
  const bool change_known = std::isfinite(lo) && std::isfinite(hi);
  // A run that never passed its peak gives a lower bound, not a value: no verdict of convergence on
  // the quantities of the peak and after it.
  const std::string name = q.value("quantity", "");
  const bool peak_bound = name == "peak_stress" || name == "peak_strain" || name == "post_peak_slope";
  std::string unreached;
  for (const auto& l : levels)
    if (peak_bound && l.contains("peak_not_reached"))
      unreached += (unreached.empty() ? "" : ", ") + num(value(l.at("dx_mm")), 3) + " mm (" +
                   std::to_string(l.at("peak_not_reached").get<long>()) + " runs)";
  v.objective = gci_ok && change_known && !change_beyond && unreached.empty();
  std::string why = behaviour + (monotone ? ", GCI of the finest " + pct(gci, 1) : std::string(" (no GCI)"));
  why += "; the last refinement changes it by " + pct(mean, 1) + " [" + pct(lo, 1) + ", " + pct(hi, 1) + "] of the finest";
  if (!change_known) why += " (no interval: a value is missing)";
  else if (change_beyond) why += ", resolved beyond " + pct(change_limit, 0).substr(1);
  else if (lo < -change_limit || hi > change_limit)
    why += " (the interval reaches beyond " + pct(change_limit, 0).substr(1) + ": the seeds do not show the change small, only not large)";
  if (monotone && !gci_ok) why += "; GCI not below " + pct(gci_limit, 0).substr(1);
  if (!unreached.empty()) why += "; the peak is not reached at dx = " + unreached + ": only a lower bound there";
  v.why = why;
  return v;
}

nlohmann::ordered_json failure_study_json(const std::vector<FailureScheme>& schemes, bool paper_levels) {
  ojson out = ojson::array();
  for (const auto& s : schemes) {
    ojson qs = ojson::array();
    for (const auto& q : failure_quantities()) qs.push_back(failure_quantity_json(s, q, paper_levels));
    ojson cost = ojson::array();
    for (const auto& l : s.levels) {
      double sec = 0, ps = 0;
      for (const auto& r : l.runs) sec += r.seconds, ps += r.particle_steps;
      cost.push_back({{"dx_mm", l.dx * 1e3},
                      {"runs", l.runs.size()},
                      {"seconds_per_run", l.runs.empty() ? 0.0 : sec / l.runs.size()},
                      {"particle_steps_per_second_per_thread", sec > 0 ? ps / sec : 0.0}});
    }
    // A band whose width in spacings stays put while its width in mm halves with dx is set by the
    // lattice, not by the material (a strain-softening model without a length scale).
    const auto& q = failure_quantities();
    std::size_t iw = 0, is = 0;
    for (std::size_t k = 0; k < q.size(); ++k) {
      if (std::string(q[k].name) == "band_width") iw = k;
      if (std::string(q[k].name) == "band_width_over_dx") is = k;
    }
    const auto& sp = qs[is]["levels"];
    double lo = HUGE_VAL, hi = 0;
    for (const auto& l : sp) lo = std::min(lo, l["mean"].get<double>()), hi = std::max(hi, l["mean"].get<double>());
    if (sp.size() >= 2 && lo > 0 && hi / lo < 1.5) {
      qs[iw]["tracks_dx"] = true;
      qs[iw]["statement"] = qs[iw]["statement"].get<std::string>() + "; the width tracks dx: " + num(lo, 2) + " to " +
                            num(hi, 2) + " spacings at every level, so it is set by the lattice (no length scale in the "
                            "softening rule), not a property of the material";
    } else if (sp.size() >= 2) {
      qs[iw]["tracks_dx"] = false;
    }
    out.push_back({{"scheme", s.scheme},
                   {"m", s.m},
                   {"seeds", s.levels.empty() ? std::vector<std::uint64_t>{} : s.levels.front().seeds},
                   {"quantities", qs},
                   {"cost", cost}});
  }
  return out;
}

}  // namespace rocksph
