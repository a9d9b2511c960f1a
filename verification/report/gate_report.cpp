#include "verification/report/gate_report.hpp"

#include <cmath>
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
std::string f(double v, const char* pattern) { return format_number(v, pattern, "—"); }
constexpr const char* kNotCalibrated = "not calibrated";

// "3.1% [1.4, 6.1] (5/160)".
std::string rate(const CalibratedRate& r) {
  return f(100 * r.rate, "%.1f") + "% [" + f(100 * r.lo, "%.1f") + ", " + f(100 * r.hi, "%.1f") + "] (" +
         std::to_string(r.count) + "/" + std::to_string(r.trials) + ")";
}

// The pool of runs and the chaos against heterogeneity table.
std::string pool_and_spread(const Calibration& c, const GateSettings& margins) {
  std::ostringstream md;
  md << "From the committed calibration `reference/gate_calibration.json` (`scripts/calibrate_gate.sh`): "
     << c.golden_seeds << " golden seeds per scheme, " << c.perturbed_seeds << " of them also run under "
     << (c.perturbed_runs / std::max<long>(1, c.perturbed_seeds * 4))
     << " harmless perturbations of Young's modulus (|ε| 5e-6 to 1e-5); " << f(100 * c.decorrelated_share, "%.0f")
     << "% of the perturbed runs end in another final state and another final AE than their golden: the failure "
        "history past its threshold is chaotic.\n\n";
  md << "**How far a single-field number can be trusted.** For each scheme, the spread of a metric from one "
        "cohesion field to the next (field SD over the golden seeds) and the spread of one field's runs from "
        "chaos alone (chaos SD within a seed over its harmless realisations), in % of the mean. A single-field "
        "number, like each of the paper's, carries both.\n\n";
  md << "| metric | scheme 1 field / chaos | scheme 2 | scheme 3 | scheme 4 |\n|---|---|---|---|---|\n";
  for (const auto& m : margins.margins) {
    md << "| " << m.metric;
    for (const char* s : {"scheme1", "scheme2", "scheme3", "scheme4"}) {
      const auto x = c.spread_of(s, m.metric);
      if (!x) {
        md << " | " << (c.spread.count(s) ? kNotCalibrated : "—");
        continue;
      }
      md << " | " << f(x->field_sd_percent, "%.1f") << "% / " << f(x->chaos_sd_percent, "%.2g") << "%";
    }
    md << " |\n";
  }
  return md.str();
}

// The null trials' error rates.
std::string false_alarm_table(const Calibration& c) {
  std::ostringstream md;
  md << "\n**False alarms** (harmless realisation against harmless realisation, the rate of a `changed` verdict, "
        "Clopper-Pearson 95% intervals; nominal alpha "
     << f(c.alpha, "%.2g") << "):\n\n";
  md << "| seeds | false alarm | equivalent | inconclusive |\n|---|---|---|---|\n";
  for (const auto& t : c.null)
    md << "| " << (t.size == "sequential" ? "sequential (" + f(t.mean_seeds_used, "%.1f") + " on average)" : t.size)
       << " | " << rate(t.changed) << " | " << rate(t.equivalent) << " | " << rate(t.inconclusive) << " |\n";
  return md.str();
}

double peak_effect(const CalibratedChange& ch, const char* scheme) {
  auto it = ch.peak_effect_percent.find(scheme);
  return it == ch.peak_effect_percent.end() ? NAN : it->second;
}

// The detection rate of each real change; `dat` gets the operating characteristic's data.
std::string power_table(const Calibration& c, std::string& dat) {
  std::ostringstream md;
  md << "\n**Power** (a real change against harmless realisations, the rate of `changed`):\n\n";
  md << "| change | peak σ_c effect, scheme 1 / 4 | seeds | detected |\n|---|---|---|---|\n";
  dat = "# relative parameter change (%), rejection rate, CI lo, CI hi; one block per change and size\n";
  for (const auto& ch : c.power)
    for (const auto& [n, r] : ch.detected) {
      md << "| " << ch.parameter << " = " << f(ch.value, "%g") << " | " << f(peak_effect(ch, "scheme1"), "%+.2f")
         << "% / " << f(peak_effect(ch, "scheme4"), "%+.2f") << "% | " << n << " | " << rate(r) << " |\n";
      if (n != "sequential")
        dat += "# " + ch.name + " n=" + n + "\n" + f(100 * ch.relative_change, "%.6g") + " " + f(r.rate, "%.6g") + " " +
               f(r.lo, "%.6g") + " " + f(r.hi, "%.6g") + "\n\n\n";
    }
  return md.str();
}

std::string detectable_effect_table(const Calibration& c, const GateSettings& margins) {
  std::ostringstream md;
  md << "\n**Minimal detectable effect** (80% power, Bonferroni level over the family), largest over the schemes, "
        "in % of the golden mean, beside the margin:\n\n| metric | margin |";
  for (const auto& [n, cells] : c.detectable) md << " " << n << " seeds |";
  md << "\n|---|---|";
  for (std::size_t i = 0; i < c.detectable.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& m : margins.margins) {
    md << "| " << m.metric << " | " << (m.relative ? f(100 * m.value, "%.3g") + "%" : f(m.value, "%g")) << " |";
    for (std::size_t i = 0; i < c.detectable.size(); ++i) {
      const auto worst = c.worst_detectable(i, m.metric);
      md << " " << (worst ? f(*worst, "%.2g") + "%" : std::string(kNotCalibrated)) << " |";
    }
    md << "\n";
  }
  return md.str();
}

std::string cost_line(const Calibration& c) {
  std::ostringstream md;
  if (c.gate_seconds)
    md << "\n**Cost**: a default gate (16 seeds x 4 schemes, 64 fresh runs) took " << f(*c.gate_seconds / 60, "%.1f")
       << " min on " << c.gate_jobs << " jobs on this machine (measured by scripts/calibrate_gate.sh).\n";
  return md.str();
}

// The operating characteristic: the rate of "changed" against the size of each change.
std::filesystem::path operating_characteristic(const Calibration& c, const std::string& dat,
                                               const std::filesystem::path& out_dir) {
  write_file_atomic(out_dir / "gate_oc.dat", dat);
  const Gnuplot gp(out_dir, "the gate's operating characteristic");
  std::string plot = "plot ";
  std::size_t block = 0;
  bool first = true;
  for (const auto& ch : c.power)
    for (const auto& [n, r] : ch.detected) {
      if (n == "sequential") continue;
      plot += std::string(first ? "" : ", \\\n     ") + "'gate_oc.dat' index " + std::to_string(block++) +
              " using 1:2:3:4 with yerrorbars pt " + (n == "8" ? "6" : "7") + " ps 1.5 title " +
              gp_str(ch.parameter + " = " + f(ch.value, "%g") + ", " + n + " seeds");
      first = false;
    }
  const std::string body =
      "set title 'Operating characteristic of rocksph gate: rate of \"changed\" against the size of the change'\n"
      "set xlabel 'relative change of the parameter (%)'\nset ylabel 'rate of \"changed\"'\n"
      "set termoption noenhanced\nset yrange [-0.05:1.05]\nset logscale x\nset grid lc rgb '#dddddd'\n"
      "set key bottom right box opaque\n" +
      plot + "\n";
  return gp.render("gate_operating_characteristic", 1000, 600,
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
  std::string dat;
  sec.markdown = pool_and_spread(c, margins);
  sec.markdown += false_alarm_table(c);
  sec.markdown += power_table(c, dat);
  sec.markdown += detectable_effect_table(c, margins);
  sec.markdown += cost_line(c);
  sec.figures.push_back(operating_characteristic(c, dat, out_dir));
  return sec;
}

}  // namespace rocksph
