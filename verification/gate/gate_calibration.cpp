#include "verification/gate/gate_calibration.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <algorithm>
#include <array>
#include <iterator>
#include <memory>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "verification/ensemble/metrics.hpp"

namespace rocksph {

namespace {

using ojson = nlohmann::ordered_json;

// An outcome counted over independent realisations, with its exact 95% interval.
ojson rate_json(std::size_t k, std::size_t n) {
  const Interval iv = clopper_pearson(k, n);
  return {{"count", k}, {"of", n}, {"rate", n ? static_cast<double>(k) / static_cast<double>(n) : 0.0},
          {"ci95", {iv.lo, iv.hi}}};
}

double mean_of(const std::vector<double>& x) { return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size()); }

double sd_of(const std::vector<double>& x) {
  if (x.size() < 2) return NAN;
  const double m = mean_of(x);
  double s = 0;
  for (double v : x) s += (v - m) * (v - m);
  return std::sqrt(s / static_cast<double>(x.size() - 1));
}

std::string scheme_key(int scheme) { return "scheme" + std::to_string(scheme); }

// The gate's samples: per scheme, the golden's runs of seeds [from, to) against the realisation's.
std::vector<SchemeSample> samples_of(const CalibrationPool& pool, const Realisation& r, std::size_t from, std::size_t to) {
  const GoldenEnsemble& g = *pool.golden;
  std::vector<SchemeSample> out;
  for (std::size_t s = 0; s < g.schemes.size(); ++s) {
    SchemeSample x;
    x.scheme = g.schemes[s];
    for (std::size_t i = from; i < to; ++i) {
      x.reference.push_back(&g.members[s][i]);
      x.candidate.push_back(&r.runs[s][i]);
    }
    for (std::size_t m = 0; m < metric_table().size(); ++m) x.scale.push_back(golden_mean(g, s, m));
    out.push_back(std::move(x));
  }
  return out;
}

// One realisation judged as the gate judges: at cs.seeds in one look, on each half of them, and
// sequentially (looks of cs.batch seeds at O'Brien-Fleming's levels, going on while the look is
// inconclusive: gate_look_alpha's and gate_goes_on's rules).
struct Judged {
  GateLook fixed, sequential;
  std::vector<GateLook> halves;
  std::size_t sequential_seeds = 0;
};

Judged judge_realisation(const CalibrationPool& pool, const Realisation& r, const GateSettings& settings,
                         const CalibrationSettings& cs) {
  Judged j;
  const std::size_t n = r.runs.front().size();  // the null seeds, or a change's
  j.fixed = judge_gate(samples_of(pool, r, 0, n), settings, settings.alpha);
  const std::size_t half = n / 2;
  j.halves.push_back(judge_gate(samples_of(pool, r, 0, half), settings, settings.alpha));
  j.halves.push_back(judge_gate(samples_of(pool, r, half, 2 * half), settings, settings.alpha));
  std::vector<std::size_t> looks;
  for (std::size_t k = cs.batch; k < n; k += cs.batch) looks.push_back(k);
  looks.push_back(n);
  std::vector<double> fractions;
  for (std::size_t k : looks) fractions.push_back(static_cast<double>(k) / static_cast<double>(n));
  const std::vector<double> levels = obrien_fleming_levels(settings.alpha, fractions);
  for (std::size_t i = 0; i < looks.size(); ++i) {
    j.sequential = judge_gate(samples_of(pool, r, 0, looks[i]), settings, levels[i]);
    j.sequential_seeds = looks[i];
    if (j.sequential.overall != CellVerdict::inconclusive) break;
  }
  return j;
}

// Outcomes of one kind of gate over independent realisations: the overall verdicts, per cell the
// verdicts, and the cells' unadjusted p-values (uniform under a true null).
constexpr CellVerdict verdicts[] = {CellVerdict::identical, CellVerdict::equivalent, CellVerdict::shifted_within_margin,
                                    CellVerdict::beyond_margin, CellVerdict::changed, CellVerdict::inconclusive};

struct Outcomes {
  std::size_t n = 0;
  std::size_t overall[std::size(verdicts)] = {};
  double seeds_used = 0;
  std::vector<std::array<std::size_t, std::size(verdicts)>> cells;
  std::vector<double> p_values;
  void add(const GateLook& l, std::size_t used) {
    ++n;
    seeds_used += static_cast<double>(used);
    if (cells.empty()) cells.assign(l.cells.size(), {});
    ++overall[static_cast<int>(l.overall)];
    for (std::size_t i = 0; i < l.cells.size(); ++i) {
      ++cells[i][static_cast<int>(l.cells[i].verdict)];
      p_values.push_back(l.cells[i].test.p_difference);
    }
  }
  ojson json(const CalibrationPool& pool, const GateSettings& settings) const {
    ojson j;
    j["independent_realisations"] = n;
    for (CellVerdict v : verdicts) j[cell_verdict_name(v)] = rate_json(overall[static_cast<int>(v)], n);
    j["mean_seeds_used"] = n ? seeds_used / static_cast<double>(n) : 0.0;
    ojson per = ojson::object();
    std::size_t i = 0;
    for (int scheme : pool.golden->schemes)
      for (const auto& m : settings.margins) {
        ojson c = ojson::object();
        for (CellVerdict v : verdicts)
          if (i < cells.size() && cells[i][static_cast<int>(v)]) c[cell_verdict_name(v)] = cells[i][static_cast<int>(v)];
        per[scheme_key(scheme) + "." + m.metric] = c;
        ++i;
      }
    j["cells"] = per;
    return j;
  }
};

// The cells' p-values against the uniform law they follow under a true null: the share below 0.05
// and the Kolmogorov-Smirnov distance (the cells of one gate are correlated, so its critical value
// is only a guide).
ojson p_value_check(std::vector<double> p) {
  std::sort(p.begin(), p.end());
  double d = 0;
  std::size_t below = 0;
  const double n = static_cast<double>(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    d = std::max({d, std::abs(static_cast<double>(i + 1) / n - p[i]), std::abs(p[i] - static_cast<double>(i) / n)});
    if (p[i] < 0.05) ++below;
  }
  return {{"what", "every cell's unadjusted two-sided p of the 16-seed null gates; uniform under a true null"},
          {"cells", p.size()},
          {"below_0.05", below},
          {"share_below_0.05", n > 0 ? static_cast<double>(below) / n : 0.0},
          {"ks_distance", d},
          {"ks_critical_0.05_if_independent", n > 0 ? 1.358 / std::sqrt(n) : 0.0}};
}

// Runs whose final-state fingerprint and final AE both differ from the golden run of their seed:
// the histories the perturbation decorrelated.
struct Decorrelation {
  std::size_t runs = 0, decorrelated = 0;
  double elastic = 0;
  void add(const CalibrationPool& pool, const Realisation& r) {
    const std::size_t ae = metric_index("ae_total");
    for (std::size_t s = 0; s < r.runs.size(); ++s)
      for (std::size_t i = 0; i < r.runs[s].size(); ++i) {
        const EnsembleMember& g = pool.golden->members[s][i];
        ++runs;
        if (r.runs[s][i].fingerprint != g.fingerprint && r.runs[s][i].metrics[ae] != g.metrics[ae]) ++decorrelated;
        elastic = std::max(elastic, elastic_difference(g, r.runs[s][i]).max_of_peak);
      }
  }
  ojson json() const {
    return {{"runs", runs},
            {"decorrelated", decorrelated},
            {"share", runs ? static_cast<double>(decorrelated) / static_cast<double>(runs) : 0.0},
            {"elastic_max_difference_of_peak", elastic}};
  }
};

// Per scheme and metric over the null gates' seeds: the spread over the golden fields, the chaos
// (pooled SD within a seed over its null realisations), and the golden's rank among them.
struct Spread {
  double mean = 0, field_sd = 0, chaos_sd = 0, golden_rank = 0, golden_rank_z = 0;
};
std::vector<std::vector<Spread>> chaos_spread(const CalibrationPool& pool, std::size_t seeds) {
  const GoldenEnsemble& g = *pool.golden;
  std::vector<std::vector<Spread>> out(g.schemes.size(), std::vector<Spread>(metric_table().size()));
  for (std::size_t s = 0; s < g.schemes.size(); ++s)
    for (std::size_t m = 0; m < metric_table().size(); ++m) {
      Spread& x = out[s][m];
      std::vector<double> field;
      double within = 0, rank = 0;
      std::size_t dof = 0;
      for (std::size_t i = 0; i < seeds; ++i) {
        const double gv = g.members[s][i].metrics[m];
        field.push_back(gv);
        std::vector<double> v;
        for (const auto& r : pool.nulls) v.push_back(r.runs[s][i].metrics[m]);
        const double mu = mean_of(v);
        for (double y : v) within += (y - mu) * (y - mu);
        dof += v.size() - 1;
        // The golden's mid-rank among its seed's realisations, in [0, 1]: uniform when exchangeable
        // (NaN for a metric the golden was blessed without).
        double below = 0;
        for (double y : v) below += y < gv ? 1.0 : y == gv ? 0.5 : 0.0;
        rank += std::isfinite(gv) ? below / static_cast<double>(v.size()) : NAN;
      }
      x.mean = mean_of(field);
      x.field_sd = sd_of(field);
      x.chaos_sd = dof ? std::sqrt(within / static_cast<double>(dof)) : NAN;
      x.golden_rank = rank / static_cast<double>(seeds);
      x.golden_rank_z = (x.golden_rank - 0.5) / std::sqrt(1.0 / 12.0 / static_cast<double>(seeds));
    }
  return out;
}

// Seeds for 80% power of the difference test at Holm's worst level against a shift `effect` with
// paired SD `sd`; 0 when more than 1000 would be needed (or the effect is 0).
std::size_t seeds_needed(double effect, double sd, double alpha, std::size_t family) {
  if (!(std::abs(effect) > 0) || !(sd >= 0)) return 0;
  for (std::size_t n = 2; n <= 1000; ++n) {
    const double nu = static_cast<double>(n - 1);
    const double z = gsl_cdf_tdist_Pinv(1 - alpha / static_cast<double>(family) / 2, nu) + gsl_cdf_tdist_Pinv(0.8, nu);
    if (z * sd / std::sqrt(static_cast<double>(n)) <= std::abs(effect)) return n;
  }
  return 0;
}

struct Tallies {
  Outcomes fixed, halves, sequential;
  std::size_t seeds = 0;
  void add(const Judged& j) {
    seeds = j.fixed.seeds;
    fixed.add(j.fixed, j.fixed.seeds);
    for (const auto& h : j.halves) halves.add(h, h.seeds);
    sequential.add(j.sequential, j.sequential_seeds);
  }
  ojson json(const CalibrationPool& pool, const GateSettings& settings) const {
    return {{std::to_string(seeds), fixed.json(pool, settings)},
            {std::to_string(seeds / 2), halves.json(pool, settings)},
            {"sequential", sequential.json(pool, settings)}};
  }
};

ojson null_section(const CalibrationPool& pool, const GateSettings& settings, const CalibrationSettings& cs) {
  Tallies all;
  std::vector<Tallies> per_family(pool.families.size());
  std::vector<Decorrelation> dec(pool.families.size());
  for (const auto& r : pool.nulls) {
    const Judged j = judge_realisation(pool, r, settings, cs);
    all.add(j);
    per_family[r.index].add(j);
    dec[r.index].add(pool, r);
  }
  ojson families = ojson::array();
  for (std::size_t f = 0; f < pool.families.size(); ++f) {
    const auto& fam = pool.families[f];
    ojson eps = ojson::array();
    for (const auto& r : pool.nulls)
      if (r.index == f) eps.push_back(r.eps);
    families.push_back({{"name", fam.name},
                        {"parameter", fam.parameter->field()},
                        {"size", fam.size},
                        {"gates", per_family[f].fixed.n},
                        {"eps", eps},
                        {"decorrelated", dec[f].json()},
                        {"per_size", per_family[f].json(pool, settings)}});
  }
  return {{"what", "independent null gates: each a fresh harmless realisation on seeds 1.." + std::to_string(cs.seeds) +
                       " of every scheme, judged against the golden by the gate's own judge_gate; a 'changed' is a "
                       "false alarm. Every rate is counted over independent realisations (the halves of a gate are "
                       "two independent " + std::to_string(cs.seeds / 2) + "-seed gates); all share the golden, so "
                       "they are the rates of the gate against this golden"},
          {"sequential", "looks of " + std::to_string(cs.batch) + " seeds up to " + std::to_string(cs.seeds) +
                             " at alpha / looks, going on while a cell is inconclusive"},
          {"independent_gates", pool.nulls.size()},
          {"families", families},
          {"per_size", all.json(pool, settings)},
          {"p_values", p_value_check(all.fixed.p_values)}};
}

ojson scan_section(const CalibrationPool& pool) {
  ojson out = ojson::array();
  for (const auto& r : pool.scan) {
    Decorrelation d;
    d.add(pool, r);
    out.push_back({{"family", pool.families[r.index].name}, {"eps", r.eps}, {"seeds", r.runs.front().size()},
                   {"decorrelated", d.json()}});
  }
  return {{"what", "each family at fractions of its size on the first seeds: where its failure histories begin to "
                   "decorrelate from the golden's (at the size itself: the null gates' decorrelated share)"},
          {"points", out}};
}

ojson spread_section(const CalibrationPool& pool, const std::vector<std::vector<Spread>>& spread, std::size_t seeds) {
  const GoldenEnsemble& g = *pool.golden;
  ojson per_scheme = ojson::object();
  for (std::size_t s = 0; s < g.schemes.size(); ++s) {
    ojson per = ojson::object();
    for (std::size_t m = 0; m < metric_table().size(); ++m) {
      const Spread& x = spread[s][m];
      per[metric_table()[m].name] = {{"mean", x.mean},
                                     {"field_sd", x.field_sd},
                                     {"chaos_sd", x.chaos_sd},
                                     {"chaos_over_field", x.field_sd > 0 ? x.chaos_sd / x.field_sd : NAN},
                                     {"field_sd_percent", x.mean != 0 ? 100 * x.field_sd / std::abs(x.mean) : NAN},
                                     {"chaos_sd_percent", x.mean != 0 ? 100 * x.chaos_sd / std::abs(x.mean) : NAN},
                                     {"golden_rank", x.golden_rank},
                                     {"golden_rank_z", x.golden_rank_z}};
    }
    per_scheme[scheme_key(g.schemes[s])] = per;
  }
  return {{"what", "over the golden's seeds 1.." + std::to_string(seeds) + ": field_sd, the SD over the golden fields; "
                   "chaos_sd, the pooled SD within a seed over its " + std::to_string(pool.nulls.size()) +
                   " null realisations (the spread a single-field number carries from the chaotic history alone); "
                   "golden_rank, the golden's mean mid-rank among its seed's realisations (0.5 when it is exchangeable "
                   "with them), and its z against the uniform law"},
          {"per_scheme", per_scheme}};
}

ojson detectable_section(const CalibrationPool& pool, const GateSettings& settings, const CalibrationSettings& cs,
                         const std::vector<std::vector<Spread>>& spread) {
  const GoldenEnsemble& g = *pool.golden;
  const std::size_t family = g.schemes.size() * settings.margins.size();
  ojson out = ojson::object();
  for (std::size_t n : {cs.seeds / 2, cs.seeds}) {
    const double nu = static_cast<double>(n - 1);
    const double z = gsl_cdf_tdist_Pinv(1 - settings.alpha / static_cast<double>(family) / 2, nu) + gsl_cdf_tdist_Pinv(0.8, nu);
    ojson per = ojson::object();
    for (std::size_t s = 0; s < g.schemes.size(); ++s) {
      ojson cells = ojson::object();
      for (const auto& mg : settings.margins) {
        const Spread& x = spread[s][mg.index];
        const double d = z * std::sqrt(2.0) * x.chaos_sd / std::sqrt(static_cast<double>(n));
        const double margin = mg.in_unit(golden_mean(g, s, mg.index));
        cells[mg.metric] = {{"effect", d}, {"percent", x.mean != 0 ? 100 * d / std::abs(x.mean) : NAN},
                            {"over_margin", d / margin}};
      }
      per[scheme_key(g.schemes[s])] = cells;
    }
    out[std::to_string(n)] = per;
  }
  return {{"what", "the paired mean shift detected with 80% power by the difference test at the Bonferroni level "
                   "alpha / (schemes x metrics), the worst case of Holm, with the null's paired SD sqrt(2) chaos_sd: "
                   "(t(1 - alpha/(2 m), n-1) + t(0.8, n-1)) sqrt(2) chaos_sd / sqrt(n); over_margin: in units of the "
                   "cell's margin"},
          {"per_size", out}};
}

// The normal model of one cell: its paired differences N(shift, sd^2) over n seeds, the difference
// test at Bonferroni's level over `family` cells (Holm's worst case): the share of `reps` simulated
// gates ending in each verdict, indexed as CellVerdict.
using VerdictShares = std::array<double, std::size(verdicts)>;
VerdictShares simulate_cell(double shift, double sd, double margin, std::size_t n, std::size_t family, double alpha,
                            int reps, gsl_rng* rng) {
  std::array<std::size_t, std::size(verdicts)> tally{};
  std::vector<double> d(n);
  for (int r = 0; r < reps; ++r) {
    for (auto& v : d) v = shift + (sd > 0 ? gsl_ran_gaussian(rng, sd) : 0.0);
    const PairedTest t = paired_test(d, margin, alpha);
    ++tally[static_cast<int>(cell_verdict(t, std::min(1.0, static_cast<double>(family) * t.p_difference), alpha))];
  }
  VerdictShares out{};
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = static_cast<double>(tally[k]) / reps;
  return out;
}
double share_of(const VerdictShares& v, std::initializer_list<CellVerdict> which) {
  double s = 0;
  for (CellVerdict w : which) s += v[static_cast<int>(w)];
  return s;
}

using Generator = std::unique_ptr<gsl_rng, void (*)(gsl_rng*)>;
Generator generator(unsigned long seed) {
  Generator g(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
  gsl_rng_set(g.get(), seed);
  return g;
}

// One real change over its realisations: the outcome rates, and per cell the effect (mean paired
// difference against the golden), the change's paired SD against the null's, and the seeds it needs.
ojson change_section(const CalibrationPool& pool, std::size_t c, const GateSettings& settings, const CalibrationSettings& cs,
                     const std::vector<std::vector<Spread>>& spread) {
  const GoldenEnsemble& g = *pool.golden;
  const CalibrationChange& ch = pool.changes[c];
  Tallies t;
  Decorrelation dec;
  std::vector<const Realisation*> rs;
  for (const auto& r : pool.ladder)
    if (r.index == c) rs.push_back(&r);
  ojson realisations = ojson::array();
  for (const Realisation* r : rs) {
    const Judged j = judge_realisation(pool, *r, settings, cs);
    t.add(j);
    dec.add(pool, *r);
    realisations.push_back({{"name", r->name}, {"youngs_eps", r->eps},
                            {"seeds", j.fixed.seeds},
                            {"verdict", cell_verdict_name(j.fixed.overall)},
                            {"verdict_sequential", cell_verdict_name(j.sequential.overall)},
                            {"sequential_seeds", j.sequential_seeds}});
  }
  const std::size_t family = g.schemes.size() * settings.margins.size();
  ojson effect = ojson::object();
  std::size_t best = 0;
  std::string best_cell;
  // The normal model checked against the ladder: P(the gate fails at cs.seeds) predicted from each
  // cell's measured effect, with the null's paired SD and with the change's own, the cells taken as
  // independent: 1 - prod(1 - P(cell fails)).
  const Generator rng = generator(20201225 + c);
  double pass_null = 1, pass_own = 1;
  for (std::size_t s = 0; s < g.schemes.size(); ++s) {
    ojson cells = ojson::object();
    for (const auto& mg : settings.margins) {
      std::vector<double> all;
      double within = 0;
      std::size_t dof = 0;
      for (const Realisation* r : rs) {
        std::vector<double> d;
        for (std::size_t i = 0; i < r->runs[s].size(); ++i)
          d.push_back(r->runs[s][i].metrics[mg.index] - g.members[s][i].metrics[mg.index]);
        const double mu = mean_of(d);
        for (double v : d) within += (v - mu) * (v - mu), all.push_back(v);
        dof += d.size() - 1;
      }
      const double scale = golden_mean(g, s, mg.index), margin = mg.in_unit(scale);
      const double mean = mean_of(all), sd = dof ? std::sqrt(within / static_cast<double>(dof)) : NAN;
      const double null_sd = std::sqrt(2.0) * spread[s][mg.index].chaos_sd;
      const std::size_t need = seeds_needed(mean, sd, settings.alpha, family);
      const std::initializer_list<CellVerdict> fails = {CellVerdict::changed, CellVerdict::beyond_margin};
      pass_null *= 1 - share_of(simulate_cell(mean, null_sd, margin, cs.seeds, family, settings.alpha, 1000, rng.get()), fails);
      if (std::isfinite(sd))
        pass_own *= 1 - share_of(simulate_cell(mean, sd, margin, cs.seeds, family, settings.alpha, 1000, rng.get()), fails);
      if (need && (!best || need < best)) best = need, best_cell = scheme_key(g.schemes[s]) + "." + mg.metric;
      cells[mg.metric] = {{"mean_difference", mean},
                          {"percent", scale != 0 ? 100 * mean / std::abs(scale) : NAN},
                          {"over_margin", mean / margin},
                          {"paired_sd", sd},
                          {"paired_sd_over_null", null_sd > 0 ? sd / null_sd : NAN},
                          {"seeds_for_80_percent_power", need}};
    }
    effect[scheme_key(g.schemes[s])] = cells;
  }
  return {{"name", ch.name},
          {"parameter", ch.parameter->field()},
          {"value", ch.value},
          {"reference", ch.reference},
          {"relative_change", ch.relative_change()},
          {"realisations", realisations},
          {"decorrelated", dec.json()},
          {"per_size", t.json(pool, settings)},
          {"effect", effect},
          {"fewest_seeds_for_80_percent_power", {{"seeds", best}, {"cell", best_cell}}},
          {"predicted_fail",
           {{"seeds", cs.seeds},
            {"with_null_sd", 1 - pass_null},
            {"with_own_sd", 1 - pass_own},
            {"observed", t.fixed.overall[static_cast<int>(CellVerdict::changed)] +
                             t.fixed.overall[static_cast<int>(CellVerdict::beyond_margin)]},
            {"of", t.fixed.n}}},
          {"blind_at_" + std::to_string(cs.seeds) + "_seeds", !best || best > cs.seeds}};
}

// The operating characteristic per cell: P(each outcome) against the true shift in units of the
// cell's margin, u = 0, 0.1, .., 2, at the calibrated sizes, from the normal model with the null's
// paired SD sqrt(2) chaos_sd and the difference test at Bonferroni's level over the family (Holm's
// worst case): 2000 simulated gates per point, from a seeded generator.
ojson operating_characteristic(const CalibrationPool& pool, const GateSettings& settings, const CalibrationSettings& cs,
                               const std::vector<std::vector<Spread>>& spread) {
  const GoldenEnsemble& g = *pool.golden;
  const std::size_t family = g.schemes.size() * settings.margins.size();
  const Generator rng = generator(20201223);
  std::vector<double> u;
  for (int k = 0; k <= 20; ++k) u.push_back(0.1 * k);
  ojson out = ojson::object();
  for (std::size_t n : {cs.seeds / 2, cs.seeds}) {
    ojson per = ojson::object();
    for (std::size_t s = 0; s < g.schemes.size(); ++s)
      for (const auto& mg : settings.margins) {
        const double margin = mg.in_unit(golden_mean(g, s, mg.index));
        const double sd = std::sqrt(2.0) * spread[s][mg.index].chaos_sd;
        ojson curves = {{"detected_failing", ojson::array()}, {"shifted_within_margin", ojson::array()},
                        {"equivalent", ojson::array()}, {"inconclusive", ojson::array()}};
        for (double x : u) {
          const VerdictShares v = simulate_cell(x * margin, sd, margin, n, family, settings.alpha, 2000, rng.get());
          curves["detected_failing"].push_back(share_of(v, {CellVerdict::changed, CellVerdict::beyond_margin}));
          curves["shifted_within_margin"].push_back(share_of(v, {CellVerdict::shifted_within_margin}));
          curves["equivalent"].push_back(share_of(v, {CellVerdict::equivalent, CellVerdict::identical}));
          curves["inconclusive"].push_back(share_of(v, {CellVerdict::inconclusive}));
        }
        per[scheme_key(g.schemes[s]) + "." + mg.metric] = curves;
      }
    out[std::to_string(n)] = per;
  }
  return {{"what", "per cell, P(outcome) against the true shift in units of the cell's margin (shift_over_margin), "
                   "from the normal model with the null's paired SD and the difference test at alpha / (schemes x "
                   "metrics); detected_failing: changed or beyond_margin; 2000 simulated gates per point"},
          {"shift_over_margin", u},
          {"per_size", out}};
}

// Issue 23's question of more reference realisations per seed: with the candidate compared with the
// mean of R reference runs of its seed, the paired SD is chaos_sd sqrt(1 + 1/R) instead of
// chaos_sd sqrt(2). Per R, from the same normal model as the operating characteristic: the predicted
// P(a harmless change passes every cell) at the calibrated size, the product over the cells of each
// cell's P (cells of one scheme are positively correlated, so the product is a lower estimate), and
// the smallest P(detected and failing) over the cells at a shift of one margin.
ojson reference_spread(const CalibrationPool& pool, const GateSettings& settings, const CalibrationSettings& cs,
                       const std::vector<std::vector<Spread>>& spread) {
  const GoldenEnsemble& g = *pool.golden;
  const std::size_t family = g.schemes.size() * settings.margins.size(), n = cs.seeds;
  const Generator rng = generator(20201224);
  ojson out = ojson::array();
  for (int R : {1, 2, 4}) {
    double pass_all = 1, worst_power = 1;
    for (std::size_t s = 0; s < g.schemes.size(); ++s)
      for (const auto& mg : settings.margins) {
        const double margin = mg.in_unit(golden_mean(g, s, mg.index));
        const double sd = spread[s][mg.index].chaos_sd * std::sqrt(1.0 + 1.0 / R);
        pass_all *= share_of(simulate_cell(0.0, sd, margin, n, family, settings.alpha, 2000, rng.get()),
                             {CellVerdict::identical, CellVerdict::equivalent, CellVerdict::shifted_within_margin});
        worst_power = std::min(worst_power, share_of(simulate_cell(margin, sd, margin, n, family, settings.alpha, 2000, rng.get()),
                                                     {CellVerdict::changed, CellVerdict::beyond_margin}));
      }
    out.push_back({{"reference_runs_per_seed", R},
                   {"p_harmless_passes", pass_all},
                   {"min_p_detected_failing_at_one_margin", worst_power}});
  }
  return {{"what", "predicted at " + std::to_string(n) + " seeds from the normal model with the measured chaos SDs, "
                   "for R reference runs per seed (today's gate: R = 1, the golden): P(a harmless change passes every "
                   "cell) as the product over the cells, and the smallest P(changed or beyond_margin) over the cells "
                   "at a true shift of one margin"},
          {"per_R", out}};
}

}  // namespace

ojson calibrate_gate(const CalibrationPool& pool, const GateSettings& settings, const CalibrationSettings& cs) {
  if (pool.nulls.empty()) throw std::invalid_argument("calibrate_gate: the pool holds no null gate");
  ojson j;
  j["schema"] = gate_calibration_schema;
  const auto spread = chaos_spread(pool, cs.seeds);
  j["null"] = null_section(pool, settings, cs);
  j["scan"] = scan_section(pool);
  j["chaos_vs_heterogeneity"] = spread_section(pool, spread, cs.seeds);
  j["minimal_detectable_effect"] = detectable_section(pool, settings, cs, spread);
  j["operating_characteristic"] = operating_characteristic(pool, settings, cs, spread);
  j["reference_spread"] = reference_spread(pool, settings, cs, spread);
  ojson power = ojson::array();
  for (std::size_t c = 0; c < pool.changes.size(); ++c) {
    bool any = false;
    for (const auto& r : pool.ladder) any = any || r.index == c;
    if (any) power.push_back(change_section(pool, c, settings, cs, spread));
  }
  j["power"] = {{"what", "the dose ladder: each real change in independent realisations (the change plus a harmless eps "
                         "of E), each judged as a null gate is; rates over its realisations"},
                {"changes", power}};
  j["settings"] = {{"alpha", settings.alpha}, {"seeds", cs.seeds}, {"batch", cs.batch}};
  return j;
}

}  // namespace rocksph
