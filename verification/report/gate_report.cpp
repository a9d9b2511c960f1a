#include "verification/report/gate_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "solver/params.hpp"
#include "verification/documents/atomic_file.hpp"
#include "verification/documents/format.hpp"
#include "verification/report/gnuplot.hpp"

namespace rocksph {

namespace {

using json = nlohmann::json;

// A number not measured is "—" in the calibration's section.
std::string f(double v, const char* pattern) { return format_number(v, pattern, "—"); }

double number(const json& j) { return j.is_number() ? j.get<double>() : NAN; }

const json& at(const json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) throw InputError("gate_calibration." + where + key, "missing");
  return j.at(key);
}

// "3.1% [1.4, 6.1]" of a rate block {count, trials, rate, ci95}.
std::string rate(const json& r) {
  return f(100 * number(r.at("rate")), "%.1f") + "% [" + f(100 * number(r.at("ci95")[0]), "%.1f") + ", " +
         f(100 * number(r.at("ci95")[1]), "%.1f") + "] (" + std::to_string(r.at("count").get<long>()) + "/" +
         std::to_string(r.at("trials").get<long>()) + ")";
}

// The pool of runs and the chaos against heterogeneity table.
std::string pool_and_spread(const json& c, const json& margins) {
  std::ostringstream md;
  const json& pool = at(c, "pool", "");
  const json& spread = at(at(c, "chaos_vs_heterogeneity", ""), "per_scheme", "chaos_vs_heterogeneity.");
  md << "From the committed calibration `reference/gate_calibration.json` (`scripts/calibrate_gate.sh`): "
     << pool.at("golden_seeds").get<long>() << " golden seeds per scheme, " << pool.at("perturbed_seeds").get<long>()
     << " of them also run under " << (pool.at("perturbed_runs").get<long>() / std::max<long>(1, pool.at("perturbed_seeds").get<long>() * 4))
     << " harmless perturbations of Young's modulus (|ε| 5e-6 to 1e-5); "
     << f(100 * number(pool.at("decorrelated").at("share")), "%.0f")
     << "% of the perturbed runs end in another final state and another final AE than their golden: the failure "
        "history past its threshold is chaotic.\n\n";
  md << "**How far a single-field number can be trusted.** For each scheme, the spread of a metric from one "
        "cohesion field to the next (field SD over the golden seeds) and the spread of one field's runs from "
        "chaos alone (chaos SD within a seed over its harmless realisations), in % of the mean. A single-field "
        "number, like each of the paper's, carries both.\n\n";
  md << "| metric | scheme 1 field / chaos | scheme 2 | scheme 3 | scheme 4 |\n|---|---|---|---|---|\n";
  for (const auto& m : margins.at("margins")) {
    const std::string name = m.at("metric");
    md << "| " << name;
    for (const char* s : {"scheme1", "scheme2", "scheme3", "scheme4"}) {
      if (!spread.contains(s)) {
        md << " | —";
        continue;
      }
      const json& x = spread.at(s).at(name);
      md << " | " << f(number(x.at("field_sd_percent")), "%.1f") << "% / " << f(number(x.at("chaos_sd_percent")), "%.2g")
         << "%";
    }
    md << " |\n";
  }
  return md.str();
}

// The null trials' error rates.
std::string false_alarm_table(const json& c) {
  std::ostringstream md;
  md << "\n**False alarms** (harmless realisation against harmless realisation, the rate of a `changed` verdict, "
        "Clopper-Pearson 95% intervals; nominal alpha "
     << f(number(c.at("settings").at("alpha")), "%.2g") << "):\n\n";
  md << "| seeds | false alarm | equivalent | inconclusive |\n|---|---|---|---|\n";
  for (const auto& [n, t] : at(at(c, "null", ""), "per_size", "null.").items())
    md << "| " << (n == "sequential" ? "sequential (" + f(number(t.at("mean_seeds_used")), "%.1f") + " on average)" : n)
       << " | " << rate(t.at("changed")) << " | " << rate(t.at("equivalent")) << " | " << rate(t.at("inconclusive"))
       << " |\n";
  return md.str();
}

// The detection rate of each real change; `dat` gets the operating characteristic's data.
std::string power_table(const json& c, std::string& dat) {
  std::ostringstream md;
  md << "\n**Power** (a real change against harmless realisations, the rate of `changed`):\n\n";
  md << "| change | peak σ_c effect, scheme 1 / 4 | seeds | detected |\n|---|---|---|---|\n";
  dat = "# relative parameter change (%), rejection rate, CI lo, CI hi; one block per change and size\n";
  for (const auto& ch : at(at(c, "power", ""), "changes", "power.")) {
    const json& eff = ch.at("effect");
    for (const auto& [n, t] : ch.at("per_size").items()) {
      md << "| " << ch.at("parameter").get<std::string>() << " = " << f(number(ch.at("value")), "%g") << " | "
         << f(number(eff.at("scheme1").at("peak_stress_MPa").at("percent")), "%+.2f") << "% / "
         << f(number(eff.at("scheme4").at("peak_stress_MPa").at("percent")), "%+.2f") << "% | " << n << " | "
         << rate(t.at("changed")) << " |\n";
      if (n != "sequential")
        dat += "# " + ch.at("name").get<std::string>() + " n=" + n + "\n" +
               f(100 * number(ch.at("relative_change")), "%.6g") + " " + f(number(t.at("changed").at("rate")), "%.6g") +
               " " + f(number(t.at("changed").at("ci95")[0]), "%.6g") + " " +
               f(number(t.at("changed").at("ci95")[1]), "%.6g") + "\n\n\n";
    }
  }
  return md.str();
}

std::string detectable_effect_table(const json& c, const json& margins) {
  std::ostringstream md;
  md << "\n**Minimal detectable effect** (80% power, Bonferroni level over the family), largest over the schemes, "
        "in % of the golden mean, beside the margin:\n\n| metric | margin |";
  const json& mde = at(at(c, "minimal_detectable_effect", ""), "per_size", "minimal_detectable_effect.");
  for (const auto& [n, v] : mde.items()) md << " " << n << " seeds |";
  md << "\n|---|---|";
  for (std::size_t i = 0; i < mde.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& m : margins.at("margins")) {
    const std::string name = m.at("metric");
    md << "| " << name << " | " << (m.at("kind") == "relative" ? f(100 * number(m.at("value")), "%.3g") + "%" : f(number(m.at("value")), "%g"))
       << " |";
    for (const auto& [n, v] : mde.items()) {
      double worst = 0;
      for (const auto& [s, cells] : v.items()) worst = std::max(worst, number(cells.at(name).at("percent")));
      md << " " << f(worst, "%.2g") << "% |";
    }
    md << "\n";
  }
  return md.str();
}

std::string cost_line(const json& c) {
  std::ostringstream md;
  if (c.contains("cost") && c["cost"].contains("measured_gate_16_seeds")) {
    const json& m = c["cost"]["measured_gate_16_seeds"];
    md << "\n**Cost**: a default gate (16 seeds x 4 schemes, 64 fresh runs) took "
       << f(number(m.at("wall_seconds")) / 60, "%.1f") << " min on " << m.value("jobs", 0)
       << " jobs on this machine (measured by scripts/calibrate_gate.sh).\n";
  }
  return md.str();
}

// The operating characteristic: the rate of "changed" against the size of each change.
std::filesystem::path operating_characteristic(const json& c, const std::string& dat, const std::filesystem::path& out_dir) {
  write_file_atomic(out_dir / "gate_oc.dat", dat);
  const Gnuplot gp(out_dir, "the gate's operating characteristic");
  std::string plot = "plot ";
  std::size_t block = 0;
  bool first = true;
  for (const auto& ch : c.at("power").at("changes"))
    for (const auto& [n, t] : ch.at("per_size").items()) {
      if (n == "sequential") continue;
      plot += std::string(first ? "" : ", \\\n     ") + "'gate_oc.dat' index " + std::to_string(block++) +
              " using 1:2:3:4 with yerrorbars pt " + (n == "8" ? "6" : "7") + " ps 1.5 title " +
              gp_str(ch.at("parameter").get<std::string>() + " = " + f(number(ch.at("value")), "%g") + ", " + n + " seeds");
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

ReportSection gate_calibration_section(const json& c, const json& margins, const std::filesystem::path& out_dir) {
  ReportSection sec;
  sec.title = "The statistical gate: chaos against heterogeneity, and measured error rates";
  std::string dat;
  // One after the other: a missing part is reported in the order of the document.
  sec.markdown = pool_and_spread(c, margins);
  sec.markdown += false_alarm_table(c);
  sec.markdown += power_table(c, dat);
  sec.markdown += detectable_effect_table(c, margins);
  sec.markdown += cost_line(c);
  sec.figures.push_back(operating_characteristic(c, dat, out_dir));
  return sec;
}

}  // namespace rocksph
