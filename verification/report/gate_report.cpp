#include "verification/report/gate_report.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <cstdio>
#include <sstream>
#include <string>

#include "solver/errors.hpp"
#include "verification/documents/atomic_file.hpp"
#include "verification/documents/format.hpp"
#include "verification/gate/calibration_reader.hpp"
#include "verification/gate/gate.hpp"
#include "verification/report/gnuplot.hpp"

namespace rocksph {

namespace {

// A number not measured is "—" in the calibration's section; a margin without data, "not calibrated".
std::string shown_or_dash(double v, const char* pattern) { return format_number(v, pattern, "—"); }
constexpr const char* kNotCalibrated = "not calibrated";

// "3.1% [1.4, 6.1] (5/160)".
std::string rate(const CalibratedRate& r) {
  return shown_or_dash(100 * r.rate, "%.1f") + "% [" + shown_or_dash(100 * r.lo, "%.1f") + ", " + shown_or_dash(100 * r.hi, "%.1f") + "] (" +
         std::to_string(r.count) + "/" + std::to_string(r.of) + ")";
}

// The pool: the families, their decorrelation and the scan; the chaos against heterogeneity table.
std::string pool_and_spread(const Calibration& c, const GateSettings& margins) {
  std::ostringstream md;
  md << "From the committed calibration `reference/gate_calibration.json` (`scripts/calibrate_gate.sh`): **"
     << c.independent_gates << " independent null gates**, each a fresh harmless realisation on the golden's seeds 1-"
     << c.seeds << " of every scheme, judged against the golden as `rocksph gate` judges a change. They come from "
     << c.families.size() << " families held out from the margins (which were set with two realisations of Young's "
        "modulus that no gate here uses):\n\n";
  md << "| family | parameter | relative change | gates | runs decorrelated | elastic layer moved (of the peak) |\n"
        "|---|---|---|---|---|---|\n";
  for (const auto& fam : c.families)
    md << "| " << fam.name << " | `" << fam.parameter << "` | ±" << shown_or_dash(fam.size, "%.0e") << " to ±" << shown_or_dash(2 * fam.size, "%.0e")
       << " | " << fam.gates << " | " << (fam.gates ? shown_or_dash(100 * fam.decorrelated_share, "%.0f") + "%" : "—") << " | "
       << (fam.gates ? "≤ " + shown_or_dash(fam.elastic_max, "%.1e") : "—") << " |\n";
  md << "\nA run is decorrelated when its final state and its final AE both differ from its golden's. ";
  if (c.scan.empty()) {
    md << "The bifurcation scan (each family at 1/100 and 1/10 of its size) has not run yet.\n\n";
  } else {
    md << "The bifurcation scan ran each family at fractions of its size on the first seeds (share of runs "
          "decorrelated):";
    for (std::size_t i = 0; i < c.scan.size(); ++i)
      md << (i ? ";" : "") << " " << c.scan[i].family << " at ±" << shown_or_dash(c.scan[i].eps, "%.0e") << " " << shown_or_dash(100 * c.scan[i].decorrelated_share, "%.0f")
         << "% on " << c.scan[i].seeds << " seeds";
    md << ".\n\n";
  }
  md << "**How far a single-field number can be trusted.** For each scheme, the spread of a metric from one "
        "cohesion field to the next (field SD over the golden seeds) and the spread of one field's runs from "
        "chaos alone (chaos SD within a seed over its " << c.independent_gates << " null realisations), in % of the "
        "mean. A single-field number, like each of the paper's, carries both.\n\n";
  md << "| metric | scheme 1 field / chaos | scheme 2 | scheme 3 | scheme 4 |\n|---|---|---|---|---|\n";
  double worst_rank = 0;
  for (const auto& m : margins.margins) {
    md << "| " << m.metric;
    for (const char* s : {"scheme1", "scheme2", "scheme3", "scheme4"}) {
      const auto x = c.spread_of(s, m.metric);
      if (!x) {
        md << " | " << (c.spread.count(s) ? kNotCalibrated : "—");
        continue;
      }
      if (std::isfinite(x->golden_rank_z)) worst_rank = std::max(worst_rank, std::abs(x->golden_rank_z));
      md << " | " << shown_or_dash(x->field_sd_percent, "%.1f") << "% / " << shown_or_dash(x->chaos_sd_percent, "%.2g") << "%";
    }
    md << " |\n";
  }
  md << "\nThe golden is one more draw of the same chaos if its mean rank among its seed's realisations is 0.5: the "
        "largest |z| of that rank over the gated cells is " << shown_or_dash(worst_rank, "%.1f") << " (about 2.9 is the largest of "
        "28 independent normals in 9 of 10 cases).\n";
  return md.str();
}

// The null gates' outcome rates, over independent gates.
std::string false_alarm_table(const Calibration& c) {
  std::ostringstream md;
  md << "\n**False alarms**, over independent harmless gates (exact Clopper-Pearson 95% intervals; the halves of a "
        "gate are two independent gates of half its seeds). A harmless gate *fails* with `changed` or "
        "`beyond_margin`; `shifted_within_margin` is a false detection that passes. Nominal alpha "
     << shown_or_dash(c.alpha, "%.2g") << ":\n\n";
  md << "| gate | independent gates | fails | shifted within margin | equivalent | inconclusive |\n|---|---|---|---|---|---|\n";
  for (const auto& t : c.null) {
    // Either failing outcome: counted together, with its own exact interval.
    CalibratedRate fails{t.changed.count + t.beyond_margin.count, t.realisations, 0, 0, 0};
    const Interval iv = clopper_pearson(static_cast<std::size_t>(fails.count), static_cast<std::size_t>(fails.of));
    fails.rate = fails.of ? static_cast<double>(fails.count) / static_cast<double>(fails.of) : 0.0;
    fails.lo = iv.lo, fails.hi = iv.hi;
    md << "| " << (t.size == "sequential" ? "sequential (" + shown_or_dash(t.mean_seeds_used, "%.1f") + " seeds on average)" : t.size + " seeds")
       << " | " << t.realisations << " | "
       << rate(fails)
       << " | " << rate(t.shifted_within_margin) << " | " << rate(t.equivalent) << " | " << rate(t.inconclusive) << " |\n";
  }
  md << "\nUnder a true null every cell's unadjusted p is uniform: " << c.p_below_005 << " of the " << c.p_values
     << " cells of the " << c.seeds << "-seed gates (" << shown_or_dash(c.p_values ? 100.0 * c.p_below_005 / c.p_values : NAN, "%.1f")
     << "%) lie below 0.05.\n";
  return md.str();
}

double peak_effect(const CalibratedChange& ch, const char* scheme) {
  auto it = ch.peak_effect_percent.find(scheme);
  return it == ch.peak_effect_percent.end() ? NAN : it->second;
}

// "2 changed, 0 beyond" style outcome counts of one size.
std::string outcome_counts(const CalibratedOutcomes& o) {
  std::string out;
  auto add = [&](const CalibratedRate& r, const char* name) {
    if (r.count) out += (out.empty() ? "" : ", ") + std::to_string(r.count) + " " + name;
  };
  add(o.beyond_margin, "beyond_margin");
  add(o.changed, "changed");
  add(o.shifted_within_margin, "shifted_within_margin");
  add(o.inconclusive, "inconclusive");
  add(o.equivalent, "equivalent");
  add(o.identical, "identical");
  return out + " of " + std::to_string(o.realisations);
}

// The dose ladder: every outcome of each real change, over its realisations.
std::string power_table(const Calibration& c) {
  std::ostringstream md;
  md << "\n**Power** (the dose ladder: each real change in independent realisations, judged as a null gate is; "
        "every outcome counted):\n\n";
  if (c.power.empty()) {
    md << "No realisation of a change is complete yet: the pool runs the dose ladder after its null gates.\n";
    return md.str();
  }
  md << "| change | peak σ_c effect, scheme 1 / 4 | " << c.seeds << " seeds | sequential | P(fail) predicted, null SD / own SD "
        "| seeds for 80% power (cell) |\n|---|---|---|---|---|---|\n";
  for (const auto& ch : c.power) {
    md << "| " << ch.parameter << " = " << shown_or_dash(ch.value, "%g") << " | " << shown_or_dash(peak_effect(ch, "scheme1"), "%+.2f") << "% / "
       << shown_or_dash(peak_effect(ch, "scheme4"), "%+.2f") << "% |";
    for (const char* size : {"16", "sequential"}) {
      std::string cell = " —";
      for (const auto& o : ch.outcomes)
        if (o.size == (std::string(size) == "16" ? std::to_string(c.seeds) : std::string(size))) cell = " " + outcome_counts(o);
      md << cell << " |";
    }
    md << " " << shown_or_dash(ch.predicted_fail_null, "%.2f") << " / " << shown_or_dash(ch.predicted_fail_own, "%.2f") << " (observed "
       << ch.observed_fail << " of " << ch.realisations << ") |";
    md << " " << (ch.fewest_seeds ? std::to_string(ch.fewest_seeds) + " (" + ch.fewest_cell + ")" : "> 1000")
       << (ch.blind ? ": **blind at " + std::to_string(c.seeds) + " seeds**" : "") << " |\n";
  }
  md << "\nP(fail) is the normal model's prediction of a `changed` or `beyond_margin` verdict at " << c.seeds
     << " seeds from each cell's measured effect, with the null's paired SD and with the change's own (the cells taken "
        "as independent), beside what the realisations did. The seeds for 80% power are those of the change's most "
        "sensitive cell, from its measured effect and its own paired SD, at Holm's worst level; a change is *blind* at "
     << c.seeds << " seeds when no cell reaches that power there.\n";
  return md.str();
}

std::string detectable_effect_table(const Calibration& c, const GateSettings& margins) {
  std::ostringstream md;
  md << "\n**Minimal detectable effect** (80% power, Bonferroni level over the family), largest over the schemes, "
        "in % of the golden mean, beside the margin:\n\n| metric | margin |";
  // The sizes ascending (the document's object holds them in text order, "16" before "8").
  std::vector<std::size_t> order(c.detectable.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::stol(c.detectable[a].first) < std::stol(c.detectable[b].first);
  });
  for (std::size_t i : order) md << " " << c.detectable[i].first << " seeds |";
  md << "\n|---|---|";
  for (std::size_t i = 0; i < c.detectable.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& m : margins.margins) {
    md << "| " << m.metric << " | " << (m.relative ? shown_or_dash(100 * m.value, "%.3g") + "%" : shown_or_dash(m.value, "%g")) << " |";
    for (std::size_t i : order) {
      const auto worst = c.worst_detectable(i, m.metric);
      md << " " << (worst ? shown_or_dash(*worst, "%.2g") + "%" : std::string(kNotCalibrated)) << " |";
    }
    md << "\n";
  }
  return md.str();
}

// Issue 23's question: would more reference runs per seed pay? The normal model's prediction.
std::string reference_spread_line(const Calibration& c) {
  std::ostringstream md;
  md << "\n**More reference runs per seed** (predicted from the measured chaos, not adopted; R = 1 is today's gate, "
        "the golden alone):";
  for (const auto& r : c.reference_spread)
    md << " R = " << r.reference_runs << ": P(a harmless change passes) " << shown_or_dash(r.p_harmless_passes, "%.3f")
       << ", smallest P(fails) at one margin " << shown_or_dash(r.min_power_at_margin, "%.2f") << ";";
  md << " each added reference run costs 64 runs of blessing.\n";
  return md.str();
}

std::string cost_line(const Calibration& c) {
  std::ostringstream md;
  if (c.gate_seconds)
    md << "\n**Cost**: a default gate (16 seeds x 4 schemes, 64 fresh runs) took " << shown_or_dash(*c.gate_seconds / 60, "%.1f")
       << " min on " << c.gate_jobs << " jobs on this machine (measured by scripts/calibrate_gate.sh).\n";
  return md.str();
}

// The operating characteristic at the calibrated size: per cell (thin) P(detected and failing) and
// P(equivalent) against the shift in margins, from the normal model with the null's SD.
std::filesystem::path operating_characteristic(const Calibration& c, const std::filesystem::path& out_dir) {
  const auto size = std::find_if(c.oc.begin(), c.oc.end(), [&](const auto& x) { return x.first == std::to_string(c.seeds); });
  if (size == c.oc.end()) throw InputError("gate_calibration.operating_characteristic.per_size", "lacks the calibrated size");
  std::string dat = "# shift/margin, P(detected: changed or beyond_margin), P(shifted_within_margin), P(equivalent), "
                    "P(inconclusive); one block per cell\n";
  for (const auto& [cell, curve] : size->second) {
    dat += "# " + cell + "\n";
    for (std::size_t i = 0; i < c.oc_shift.size(); ++i)
      dat += shown_or_dash(c.oc_shift[i], "%.4g") + " " + shown_or_dash(curve.detected_failing[i], "%.4g") + " " +
             shown_or_dash(curve.shifted_within_margin[i], "%.4g") + " " + shown_or_dash(curve.equivalent[i], "%.4g") + " " +
             shown_or_dash(curve.inconclusive[i], "%.4g") + "\n";
    dat += "\n\n";
  }
  write_file_atomic(out_dir / "gate_oc.dat", dat);
  const Gnuplot gp(out_dir, "the gate's operating characteristic");
  const std::string n = std::to_string(size->second.size());
  const std::string body =
      "set title 'rocksph gate at " + std::to_string(c.seeds) + " seeds: P(outcome) per cell against the true shift'\n"
      "set xlabel 'true shift / the cell''s margin'\nset ylabel 'probability'\n"
      "set termoption noenhanced\nset yrange [-0.02:1.02]\nset xrange [0:2]\nset grid lc rgb '#dddddd'\n"
      "set key below box\n"
      "plot for [i=0:" + std::to_string(size->second.size() - 1) + "] 'gate_oc.dat' index i using 1:2 with lines lc rgb "
      "'#c0392b' lw 1 title (i == 0 ? 'detected, failing (changed or beyond_margin): each of the " + n + " cells' : ''), \\\n"
      "     for [i=0:" + std::to_string(size->second.size() - 1) + "] 'gate_oc.dat' index i using 1:4 with lines lc rgb "
      "'#2471a3' lw 1 title (i == 0 ? 'equivalent: each cell' : ''), \\\n"
      "     for [i=0:" + std::to_string(size->second.size() - 1) + "] 'gate_oc.dat' index i using 1:3 with lines lc rgb "
      "'#7d8c8d' dt 2 lw 1 title (i == 0 ? 'shifted_within_margin: each cell' : '')\n";
  return gp.render("gate_operating_characteristic", 1000, 700,
                   "# gate_operating_characteristic: the gate section of rocksph's report "
                   "(verification/report/gate_report.cpp).\n# Re-run: gnuplot gate_operating_characteristic.gp\n",
                   body);
}

}  // namespace

ReportSection gate_calibration_section(const nlohmann::json& calibration, const nlohmann::json& margins_doc,
                                       const std::filesystem::path& out_dir) {
  const Calibration c = calibration_from_json(calibration);
  GateSettings margins;
  try {
    margins = gate_settings_from_json(margins_doc);
  } catch (const InputError& e) {
    throw e.refiled("margins." + e.field);
  }
  ReportSection sec;
  sec.title = "The statistical gate: chaos against heterogeneity, and measured error rates";
  sec.markdown = pool_and_spread(c, margins);
  sec.markdown += false_alarm_table(c);
  sec.markdown += power_table(c);
  sec.markdown += detectable_effect_table(c, margins);
  sec.markdown += "\n**Operating characteristic** (the figure): per cell at " + std::to_string(c.seeds) +
                  " seeds, the probability of each outcome against the true shift in units of the cell's margin, "
                  "from the normal model with the null's measured SD (`operating_characteristic` in the document "
                  "holds every curve, also at " + std::to_string(c.seeds / 2) + " seeds).\n";
  sec.markdown += reference_spread_line(c);
  sec.markdown += cost_line(c);
  sec.figures.push_back(operating_characteristic(c, out_dir));
  return sec;
}

}  // namespace rocksph
