#include "verification/gate/gate_calibration.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_rng.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <numeric>
#include <stdexcept>

#include "verification/ensemble/ensemble.hpp"

namespace rocksph {

namespace {

using ojson = nlohmann::ordered_json;

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : r_(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free) {
    gsl_rng_set(r_.get(), static_cast<unsigned long>(seed));
  }
  double uniform() { return gsl_rng_uniform(r_.get()); }
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(gsl_rng_uniform_int(r_.get(), n)); }
  // n distinct indices of 0..N-1 in random order (partial Fisher-Yates).
  std::vector<std::size_t> draw(std::size_t N, std::size_t n) {
    std::vector<std::size_t> all(N);
    std::iota(all.begin(), all.end(), 0);
    for (std::size_t i = 0; i < n; ++i) std::swap(all[i], all[i + below(N - i)]);
    all.resize(n);
    return all;
  }

 private:
  std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> r_;
};

ojson rate_json(std::size_t k, std::size_t n) {
  const Interval iv = clopper_pearson(k, n);
  return {{"count", k}, {"trials", n}, {"rate", n ? static_cast<double>(k) / static_cast<double>(n) : 0.0},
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

// One trial's paired samples: per scheme, the given (reference, candidate) members of the seeds.
using Pick = std::vector<std::vector<std::pair<const EnsembleMember*, const EnsembleMember*>>>;  // [scheme][seed]

std::vector<SchemeSample> samples_of(const CalibrationPool& pool, const Pick& pick, std::size_t n) {
  const GoldenEnsemble& g = *pool.golden;
  std::vector<SchemeSample> out;
  for (std::size_t s = 0; s < g.schemes.size(); ++s) {
    SchemeSample x;
    x.scheme = g.schemes[s];
    for (std::size_t i = 0; i < n; ++i) {
      x.reference.push_back(pick[s][i].first);
      x.candidate.push_back(pick[s][i].second);
    }
    for (std::size_t m = 0; m < metric_table().size(); ++m) x.scale.push_back(golden_mean(g, s, m));
    out.push_back(std::move(x));
  }
  return out;
}

// Null: per scheme and drawn seed, an ordered pair of distinct realisations.
Pick null_pick(const CalibrationPool& pool, const std::vector<std::size_t>& seeds, Rng& rng) {
  Pick pick(pool.realisations.size());
  for (std::size_t s = 0; s < pool.realisations.size(); ++s)
    for (std::size_t k : seeds) {
      const auto& r = pool.realisations[s][k];
      const std::size_t a = rng.below(r.size());
      std::size_t b = rng.below(r.size() - 1);
      if (b >= a) ++b;
      pick[s].push_back({&r[a], &r[b]});
    }
  return pick;
}

// Power: per scheme and drawn seed, a realisation as the reference and the change's run.
Pick change_pick(const CalibrationPool& pool, std::size_t c, const std::vector<std::size_t>& seeds, Rng& rng) {
  Pick pick(pool.realisations.size());
  for (std::size_t s = 0; s < pool.realisations.size(); ++s)
    for (std::size_t k : seeds) {
      const auto& r = pool.realisations[s][k];
      pick[s].push_back({&r[rng.below(r.size())], &pool.changes[c][s][k]});
    }
  return pick;
}

// The gate on one trial: fixed (one look at alpha) or sequential (looks of `batch` seeds at
// alpha / looks, stopping when nothing is inconclusive). Returns the final look.
GateLook run_trial(const CalibrationPool& pool, const Pick& pick, std::size_t n, std::size_t batch,
                   const GateSettings& settings, bool sequential, std::size_t* seeds_used) {
  std::vector<std::size_t> looks;
  if (sequential) {
    for (std::size_t k = batch; k < n; k += batch) looks.push_back(k);
  }
  looks.push_back(n);
  const double alpha = settings.alpha / static_cast<double>(looks.size());
  GateLook look;
  for (std::size_t k : looks) {
    look = judge_gate(samples_of(pool, pick, k), settings, alpha);
    *seeds_used = k;
    if (look.count(CellVerdict::inconclusive) == 0 || look.fingerprints_identical) break;
  }
  return look;
}

struct Tally {
  std::size_t trials = 0, changed = 0, equivalent = 0, inconclusive = 0, identical = 0;
  double seeds_used = 0;
  std::vector<std::size_t> cell_changed;  // per cell of the look (scheme-major, margins order)
  void add(const GateLook& l, std::size_t used) {
    ++trials;
    seeds_used += static_cast<double>(used);
    if (cell_changed.empty()) cell_changed.assign(l.cells.size(), 0);
    switch (l.overall) {
      case CellVerdict::changed: ++changed; break;
      case CellVerdict::equivalent: ++equivalent; break;
      case CellVerdict::inconclusive: ++inconclusive; break;
      case CellVerdict::identical: ++identical; break;
    }
    for (std::size_t i = 0; i < l.cells.size(); ++i)
      if (l.cells[i].verdict == CellVerdict::changed) ++cell_changed[i];
  }
  ojson json(const CalibrationPool& pool, const GateSettings& settings) const {
    ojson j;
    j["trials"] = trials;
    j["changed"] = rate_json(changed, trials);
    j["equivalent"] = rate_json(equivalent, trials);
    j["inconclusive"] = rate_json(inconclusive, trials);
    j["identical"] = rate_json(identical, trials);
    j["mean_seeds_used"] = trials ? seeds_used / static_cast<double>(trials) : 0.0;
    ojson cells = ojson::object();
    std::size_t i = 0;
    for (int scheme : pool.golden->schemes)
      for (const auto& m : settings.margins) {
        cells["scheme" + std::to_string(scheme) + "." + m.metric] =
            trials ? static_cast<double>(cell_changed.at(i)) / static_cast<double>(trials) : 0.0;
        ++i;
      }
    j["cell_changed_rate"] = cells;
    return j;
  }
};

}  // namespace

std::vector<double> harmless_perturbations(std::size_t k, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<double> eps;
  for (std::size_t i = 0; i < k; ++i) {
    const double u = rng.uniform();
    const double sign = rng.uniform() < 0.5 ? -1.0 : 1.0;
    eps.push_back(sign * (5e-6 + 5e-6 * u));
  }
  return eps;
}

namespace {

CalibrationChange change_of(const char* name, const char* field, double value, std::size_t seeds) {
  const Parameter* p = find_parameter(field);
  if (!p || p->kind() != ParamKind::number) throw std::logic_error(std::string("default_changes: no number ") + field);
  return {name, p, value, std::get<double>(p->default_value()), seeds};
}

}  // namespace

std::vector<CalibrationChange> default_changes() {
  return {change_of("phi1_6", "material.phi1_deg", 6.0, 16), change_of("phi1_5.5", "material.phi1_deg", 5.5, 8),
          change_of("k2_0.6", "material.k2", 0.6, 8), change_of("k2_0.55", "material.k2", 0.55, 8),
          change_of("x0_33.3", "heterogeneity.weibull_x0", 33.3e6, 8)};
}

nlohmann::json change_config(const CalibrationChange& c) {
  return {{std::string(c.parameter->group), {{std::string(c.parameter->key), c.value}}}};
}

std::vector<std::size_t> perturbed_seeds(const CalibrationPool& pool) {
  std::vector<std::size_t> eligible;
  for (std::size_t k = 0; k < pool.golden->seeds.size(); ++k) {
    bool ok = true;
    for (const auto& per_scheme : pool.realisations) ok = ok && per_scheme[k].size() >= 2;
    if (ok) eligible.push_back(k);
  }
  return eligible;
}

namespace {

ojson pool_json(const CalibrationPool& pool, std::size_t eligible) {
  const GoldenEnsemble& g = *pool.golden;
  const std::size_t nseeds = g.seeds.size();
  const std::size_t ae_total = metric_index("ae_total");
  std::size_t realisations = 0, decorrelated = 0, perturbed = 0;
  double elastic = 0;
  for (std::size_t s = 0; s < g.schemes.size(); ++s)
    for (std::size_t k = 0; k < nseeds; ++k) {
      const auto& r = pool.realisations[s][k];
      realisations += r.size();
      for (std::size_t i = 1; i < r.size(); ++i) {
        ++perturbed;
        if (r[i].fingerprint != r[0].fingerprint && r[i].metrics[ae_total] != r[0].metrics[ae_total]) ++decorrelated;
        elastic = std::max(elastic, elastic_difference(r[0], r[i]).max_of_peak);
      }
    }
  return {{"golden_seeds", nseeds},
          {"perturbed_seeds", eligible},
          {"schemes", g.schemes},
          {"runs", realisations},
          {"perturbed_runs", perturbed},
          {"decorrelated",
           {{"what", "perturbed runs whose final-state fingerprint and final AE both differ from the golden run of "
                     "their seed"},
            {"count", decorrelated},
            {"share", perturbed ? static_cast<double>(decorrelated) / static_cast<double>(perturbed) : 0.0}}},
          {"elastic_max_difference_of_peak", elastic}};
}

// Per scheme and metric: the spread over the golden fields against the pooled spread within a field.
ojson chaos_spread(const CalibrationPool& pool, const std::vector<std::size_t>& eligible) {
  const GoldenEnsemble& g = *pool.golden;
  const auto& metrics = metric_table();
  ojson spread = ojson::object();
  for (std::size_t s = 0; s < g.schemes.size(); ++s) {
    ojson per = ojson::object();
    for (std::size_t m = 0; m < metrics.size(); ++m) {
      std::vector<double> field;
      double within = 0;
      std::size_t dof = 0;
      for (std::size_t k = 0; k < g.seeds.size(); ++k) field.push_back(pool.realisations[s][k][0].metrics[m]);
      for (std::size_t k : eligible) {
        const auto& r = pool.realisations[s][k];
        std::vector<double> x;
        for (const auto& e : r) x.push_back(e.metrics[m]);
        const double mu = mean_of(x);
        for (double v : x) within += (v - mu) * (v - mu);
        dof += x.size() - 1;
      }
      const double chaos = dof ? std::sqrt(within / static_cast<double>(dof)) : NAN;
      const double fsd = sd_of(field), mean = mean_of(field);
      per[metrics[m].name] = {{"mean", mean},
                              {"field_sd", fsd},
                              {"chaos_sd", chaos},
                              {"chaos_over_field", fsd > 0 ? chaos / fsd : NAN},
                              {"field_sd_percent", mean != 0 ? 100 * fsd / std::abs(mean) : NAN},
                              {"chaos_sd_percent", mean != 0 ? 100 * chaos / std::abs(mean) : NAN}};
    }
    spread["scheme" + std::to_string(g.schemes[s])] = per;
  }
  return spread;
}

ojson minimal_detectable_effects(const GoldenEnsemble& g, const GateSettings& settings, const CalibrationSettings& cs,
                                 const ojson& spread) {
  const std::size_t family = g.schemes.size() * settings.margins.size();
  ojson mde = ojson::object();
  for (std::size_t n : cs.sizes) {
    const double nu = static_cast<double>(n - 1);
    const double z = gsl_cdf_tdist_Pinv(1 - settings.alpha / static_cast<double>(family) / 2, nu) +
                     gsl_cdf_tdist_Pinv(0.8, nu);
    ojson per = ojson::object();
    for (std::size_t s = 0; s < g.schemes.size(); ++s) {
      const std::string key = "scheme" + std::to_string(g.schemes[s]);
      ojson cells = ojson::object();
      for (const auto& mg : settings.margins) {
        const double chaos = spread[key][mg.metric]["chaos_sd"].get<double>();
        const double mean = spread[key][mg.metric]["mean"].get<double>();
        const double d = z * std::sqrt(2.0) * chaos / std::sqrt(static_cast<double>(n));
        cells[mg.metric] = {{"effect", d}, {"percent", mean != 0 ? 100 * d / std::abs(mean) : NAN}};
      }
      per[key] = cells;
    }
    mde[std::to_string(n)] = per;
  }
  return mde;
}

// cs.trials gate trials of n seeds, each on the pairs `draw` picks (fixed: one look; sequential: looks
// of cs.sequential_batch seeds): the tally's document.
struct Trials {
  const CalibrationPool& pool;
  const GateSettings& settings;
  const CalibrationSettings& cs;
  ojson operator()(std::size_t n, bool sequential, const std::function<Pick()>& draw) const {
    Tally t;
    for (std::size_t i = 0; i < cs.trials; ++i) {
      std::size_t used = 0;
      const GateLook look = run_trial(pool, draw(), n, cs.sequential_batch, settings, sequential, &used);
      t.add(look, used);
    }
    return t.json(pool, settings);
  }
};

// One real change: its paired effect against the golden runs, how far it moved the elastic part, and
// the detection rate per ensemble size.
ojson change_power(const Trials& trials, std::size_t c, std::size_t largest, Rng& rng) {
  const CalibrationPool& pool = trials.pool;
  const GoldenEnsemble& g = *pool.golden;
  const auto& ch = pool.change_list[c];
  const std::size_t have = pool.changes[c].front().size();
  ojson pj;
  pj["name"] = ch.name;
  pj["parameter"] = ch.parameter->field();
  pj["value"] = ch.value;
  pj["reference"] = ch.reference;
  pj["relative_change"] = ch.relative_change();
  pj["seeds"] = have;
  ojson effect = ojson::object();
  for (std::size_t s = 0; s < g.schemes.size(); ++s) {
    ojson cells = ojson::object();
    for (const auto& mg : trials.settings.margins) {
      std::vector<double> d;
      for (std::size_t k = 0; k < have; ++k)
        d.push_back(pool.changes[c][s][k].metrics[mg.index] - pool.realisations[s][k][0].metrics[mg.index]);
      const double scale = golden_mean(g, s, mg.index);
      cells[mg.metric] = {{"mean_difference", mean_of(d)},
                          {"percent", scale != 0 ? 100 * mean_of(d) / std::abs(scale) : NAN}};
    }
    effect["scheme" + std::to_string(g.schemes[s])] = cells;
  }
  pj["effect"] = effect;
  double moved = 0;
  for (std::size_t s = 0; s < g.schemes.size(); ++s)
    for (std::size_t k = 0; k < have; ++k)
      moved = std::max(moved, elastic_difference(pool.realisations[s][k][0], pool.changes[c][s][k]).max_of_peak);
  pj["elastic_max_difference_of_peak"] = moved;
  ojson rates = ojson::object();
  for (std::size_t n : trials.cs.sizes)
    if (n <= have) rates[std::to_string(n)] = trials(n, false, [&] { return change_pick(pool, c, rng.draw(have, n), rng); });
  if (largest <= have)
    rates["sequential"] = trials(largest, true, [&] { return change_pick(pool, c, rng.draw(have, largest), rng); });
  pj["per_size"] = rates;
  return pj;
}

}  // namespace

ojson calibrate_gate(const CalibrationPool& pool, const GateSettings& settings, const CalibrationSettings& cs) {
  const std::vector<std::size_t> eligible = perturbed_seeds(pool);
  if (eligible.size() < 2) throw std::invalid_argument("calibrate_gate: fewer than two seeds with harmless realisations");
  // A size beyond the pool's seeds was left out without a word (--sizes 2,3,4 gave 2 and 3, exit 0).
  for (std::size_t n : cs.sizes)
    if (n > eligible.size())
      throw InputError("--sizes", "size " + std::to_string(n) + " exceeds the " + std::to_string(eligible.size()) +
                                      " seeds of the pool with harmless realisations (--null-seeds)");
  ojson j;
  j["schema"] = gate_calibration_schema;
  j["pool"] = pool_json(pool, eligible.size());
  const ojson spread = chaos_spread(pool, eligible);
  j["chaos_vs_heterogeneity"] = {
      {"what", "field_sd: sample SD over the golden seeds (one run per cohesion field); chaos_sd: pooled SD within a "
               "seed over its harmless realisations (golden + perturbed runs of one field), i.e. the spread a "
               "single-field number carries from the chaotic failure history alone"},
      {"per_scheme", spread}};
  j["minimal_detectable_effect"] = {
      {"what", "the paired mean shift detected with 80% power by the difference test at the Bonferroni level alpha / "
               "(schemes x metrics), the worst case of Holm: (t(1 - alpha/(2 m), n-1) + t(0.8, n-1)) sqrt(2) chaos_sd / "
               "sqrt(n)"},
      {"per_size", minimal_detectable_effects(*pool.golden, settings, cs, spread)}};

  // One generator for every trial, null trials first, then each change in order: the document is a
  // function of cs.trial_seed.
  Rng rng(cs.trial_seed);
  const Trials trials{pool, settings, cs};
  auto draw_eligible = [&](std::size_t n) {
    std::vector<std::size_t> out;
    for (std::size_t i : rng.draw(eligible.size(), n)) out.push_back(eligible[i]);
    return out;
  };
  ojson null = ojson::object();
  const std::size_t largest = *std::max_element(cs.sizes.begin(), cs.sizes.end());
  for (std::size_t n : cs.sizes)
    if (n <= eligible.size()) null[std::to_string(n)] = trials(n, false, [&] { return null_pick(pool, draw_eligible(n), rng); });
  if (largest <= eligible.size())
    null["sequential"] = trials(largest, true, [&] { return null_pick(pool, draw_eligible(largest), rng); });
  j["null"] = {{"what", "gate trials on harmless realisations: per trial n seeds drawn without replacement from the "
                        "perturbed seeds, and per scheme and seed an ordered pair of distinct realisations (reference, "
                        "candidate); 'changed' is a false alarm"},
               {"sequential", "looks of " + std::to_string(cs.sequential_batch) + " seeds up to " +
                                  std::to_string(largest) + " at alpha / looks, stopping when nothing is inconclusive"},
               {"per_size", null}};

  ojson power = ojson::array();
  for (std::size_t c = 0; c < pool.change_list.size(); ++c) power.push_back(change_power(trials, c, largest, rng));
  j["power"] = {{"what", "gate trials of a real change: per trial n of the change's seeds drawn without replacement, "
                         "per scheme and seed a harmless realisation as the reference and the change's run as the "
                         "candidate; 'changed' is a detection"},
                {"changes", power}};
  j["settings"] = {{"alpha", settings.alpha},
                   {"sizes", cs.sizes},
                   {"trials", cs.trials},
                   {"trial_seed", cs.trial_seed},
                   {"sequential_batch", cs.sequential_batch}};
  return j;
}

}  // namespace rocksph
