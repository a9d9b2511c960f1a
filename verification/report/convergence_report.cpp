#include "verification/report/convergence_report.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "solver/params.hpp"
#include "verification/documents/atomic_file.hpp"
#include "verification/report/gnuplot.hpp"

namespace rocksph {

namespace {

using json = nlohmann::json;

const json& study_member(const json& j, const char* key, const std::string& path) {
  if (!j.is_object() || !j.contains(key)) throw InputError("convergence." + path + key, "missing");
  return j.at(key);
}
double study_number(const json& v) { return v.is_number() ? v.get<double>() : std::nan(""); }
std::string shown(double v, const char* pattern) {
  if (!std::isfinite(v)) return "n/a";
  char b[64];
  std::snprintf(b, sizeof b, pattern, v);
  return b;
}
std::string pct(double v) { return std::isfinite(v) ? shown(100 * v, "%+.2f") + "%" : "n/a"; }
std::string series_name(const json& s) {
  return "h/dx " + shown(study_number(s.at("h_over_dx")), "%g") + (s.at("gradient_correction").get<bool>() ? ", corrected" : ", plain");
}

// Every dx of a list of levels, coarse to fine.
std::vector<double> dx_columns(const json& levels_of_all) {
  std::set<double, std::greater<>> dxs;
  for (const auto& levels : levels_of_all)
    for (const auto& l : levels) dxs.insert(study_number(l.at("dx_mm")));
  return {dxs.begin(), dxs.end()};
}

// The level lists of every quantity of every series of a part ("elastic" or "failure").
json levels_of(const json& part, const std::string& name) {
  json all = json::array();
  for (const auto& s : part)
    for (const auto& q : study_member(s, "quantities", name + "[].")) all.push_back(study_member(q, "levels", name + "[].quantities[]."));
  return all;
}

void elastic_part(const json& elastic, std::ostringstream& md, std::string& dat, std::string& plot) {
  const auto dxs = dx_columns(levels_of(elastic, "elastic"));
  md << "### Elastic: against the continuum and against the discretisation's limit\n\n"
        "Each cell: the error against the continuum (SPEC.md §8), and in brackets against the limit the "
        "discretisation tends to at fixed h/dx (SPEC.md §4: the lattice factor f(h/dx), computed here from the "
        "kernel's formula).\n\n| series | quantity | limit (x continuum) |";
  for (double d : dxs) md << " dx = " << shown(d, "%g") << " mm |";
  md << "\n|---|---|---|";
  for (std::size_t k = 0; k < dxs.size(); ++k) md << "---|";
  md << "\n";
  std::vector<std::string> statements;
  std::size_t block = 0;
  std::map<std::string, std::string> panels;  // quantity -> plot clauses
  for (const auto& s : elastic) {
    for (const auto& q : s.at("quantities")) {
      const std::string name = q.at("quantity");
      md << "| " << series_name(s) << " | " << name << " | " << shown(study_number(q.at("limit_factor")), "%.4f") << " |";
      for (double d : dxs) {
        std::string cell = "—";
        for (const auto& l : q.at("levels"))
          if (study_number(l.at("dx_mm")) == d)
            cell = pct(study_number(l.at("error_vs_continuum"))) + " (" + pct(study_number(l.at("error_vs_limit"))) + ")";
        md << " " << cell << " |";
      }
      md << "\n";
      statements.push_back(series_name(s) + ", " + name + ": " + q.at("statement").get<std::string>());
      dat += "# " + series_name(s) + " " + name + ": dx_mm value/continuum\n";
      for (const auto& l : q.at("levels"))
        dat += shown(study_number(l.at("dx_mm")), "%.6g") + " " + shown(1.0 + study_number(l.at("error_vs_continuum")), "%.8g") + "\n";
      dat += "\n\n";
      std::string& p = panels[name];
      p += std::string(p.empty() ? "" : ", \\\n     ") + "'convergence_elastic.dat' index " + std::to_string(block++) +
           " using 1:2 with linespoints lw 2 title " + gp_str(series_name(s));
    }
  }
  md << "\n";
  for (const auto& st : statements) md << "- " << st << "\n";
  md << "\n";
  plot = "set multiplot layout 1,3\nset logscale x 2\nset xlabel 'dx (mm)'\nset ylabel 'measured / continuum'\n"
         "set grid lc rgb '#dddddd'\nset termoption noenhanced\nset key bottom right font ',9'\n";
  for (const auto& [name, clauses] : panels) plot += "set title " + gp_str(name) + "\nplot " + clauses + ", 1 with lines dt 2 lc rgb 'black' title 'continuum'\n";
  plot += "unset multiplot\n";
}

// One path's failure study: its table per scheme with each quantity's mesh-objectivity verdict, and
// its figure's data (dat_name) and panels. A quantity without a finite value at any level (the
// b-value of runs too small for one) keeps its row and gets no panel: gnuplot refuses an empty plot.
void failure_part(const json& failure, const std::string& dat_name, std::ostringstream& md, std::string& dat, std::string& plot) {
  const auto dxs = dx_columns(levels_of(failure, "failure"));
  std::set<std::string> plotted;
  for (const auto& s : failure)
    for (const auto& q : s.at("quantities"))
      for (const auto& l : q.at("levels"))
        if (std::isfinite(study_number(l.at("mean")))) plotted.insert(q.at("quantity").get<std::string>());
  md << "The cohesion field is drawn on 1 mm cells (`heterogeneity.cell`), so every dx sees the same material; "
        "each cell: the mean over the seeds ± their sd. Richardson over the three finest levels of the means "
        "(R = (f_medium - f_fine) / (f_coarse - f_medium); monotone when 0 < R < 1, then the observed order p, "
        "the extrapolated value and Roache's GCI with the factor 1.25). *1 mm error*: the paper's resolution "
        "against the extrapolated value (or, when the sequence is not monotone, against the finest level). "
        "*objective*: the finest GCI below 10% and the last refinement's paired change not resolved beyond 10% "
        "(verification/convergence/convergence.hpp, objectivity_verdict).\n\n";
  std::map<std::string, std::string> panels;
  std::map<std::string, std::string> units;
  std::vector<std::string> order;
  std::size_t block = 0;
  for (const auto& s : failure) {
    const int scheme = s.at("scheme").get<int>();
    md << "**Scheme " << scheme << "** (m = " << shown(study_number(s.at("m")), "%g") << ", seeds " << s.at("seeds").dump()
       << ")\n\n| quantity |";
    for (double d : dxs) md << " " << shown(d, "%g") << " mm |";
    md << " finest three | order | extrapolated | 1 mm error | objective |\n|---|";
    for (std::size_t k = 0; k < dxs.size(); ++k) md << "---|";
    md << "---|---|---|---|---|\n";
    std::vector<std::string> statements;
    for (const auto& q : s.at("quantities")) {
      const std::string name = q.at("quantity");
      md << "| " << name << " (" << q.at("unit").get<std::string>() << ") |";
      for (double d : dxs) {
        std::string cell = "—";
        for (const auto& l : q.at("levels"))
          if (study_number(l.at("dx_mm")) == d) cell = shown(study_number(l.at("mean")), "%.4g") + " ± " + shown(study_number(l.at("sd")), "%.2g");
        md << " " << cell << " |";
      }
      if (q.contains("richardson_finest")) {
        const json& r = q.at("richardson_finest");
        md << " " << r.at("behaviour").get<std::string>() << " | " << shown(study_number(r.at("observed_order")), "%.2f") << " | "
           << shown(study_number(r.at("extrapolated")), "%.4g") << " | "
           << (q.contains("paper_resolution_error") ? pct(study_number(q.at("paper_resolution_error"))) : "—") << " |";
      } else {
        md << " — | — | — | — |";
      }
      const bool objective = q.contains("objectivity") && q.at("objectivity").value("objective", false);
      md << " " << (q.contains("objectivity") ? (objective ? "yes" : "no") : "—") << " |\n";
      statements.push_back(name + ": " + q.at("statement").get<std::string>() +
                           (q.contains("objectivity") ? "; " + std::string(objective ? "objective" : "not objective") + ": " +
                                                            q.at("objectivity").value("why", std::string())
                                                      : std::string()));
      dat += "# scheme " + std::to_string(scheme) + " " + name + ": dx_mm mean min max\n";
      for (const auto& l : q.at("levels"))
        dat += shown(study_number(l.at("dx_mm")), "%.6g") + " " + shown(study_number(l.at("mean")), "%.8g") + " " +
               shown(study_number(l.at("min")), "%.8g") + " " + shown(study_number(l.at("max")), "%.8g") + "\n";
      dat += "\n\n";
      if (!plotted.count(name)) {
        ++block;
        continue;
      }
      if (!panels.count(name)) order.push_back(name);
      units[name] = q.at("unit");
      std::string& p = panels[name];
      p += std::string(p.empty() ? "" : ", \\\n     ") + "'" + dat_name + "' index " + std::to_string(block++) +
           " using 1:2:3:4 with yerrorlines lw 2 title " + gp_str("scheme " + std::to_string(scheme));
    }
    md << "\n";
    for (const auto& st : statements) md << "- " << st << "\n";
    md << "\n";
  }
  plot = "set multiplot layout " + std::to_string((order.size() + 4) / 5) + ",5" +
         "\nset logscale x 2\nset xlabel 'dx (mm)'\nset grid lc rgb '#dddddd'\nset termoption noenhanced\n"
         "set key top left font ',8'\n";
  for (const auto& name : order)
    plot += "set title " + gp_str(name + " (" + units[name] + "): seed mean, bars min-max") + " font ',10'\nplot " + panels[name] + "\n";
  plot += "unset multiplot\n";
}

}  // namespace

ReportSection convergence_section(const json& study, const std::filesystem::path& out_dir) {
  if (!study.is_object() || study.value("schema", "") != "rocksph.convergence/1")
    throw InputError("convergence.schema", "must be rocksph.convergence/1");
  ReportSection sec;
  sec.title = "Solution verification: refinement of the lattice";
  std::ostringstream md;
  md << "The committed study `convergence/convergence.json` of the reference folder (written by `rocksph converge`, re-run with "
        "`scripts/converge.sh`; not re-run by `reproduce`). dt scales with dx (the same Courant number at the same "
        "h/dx), the steps, the curve sampling and the AE-rate bin with 1/dx (the same final strain and the same "
        "bin in time).\n\n";
  if (study.contains("summary"))
    for (const auto& line : study.at("summary")) md << "- " << line.get<std::string>() << "\n";
  md << "\n";
  std::string elastic_dat, elastic_plot, failure_dat, failure_plot, fixed_dat, fixed_plot;
  const bool has_elastic = study.contains("elastic") && !study.at("elastic").empty();
  const bool has_failure = study.contains("failure") && !study.at("failure").empty();
  const bool has_fixed_h = study.contains("failure_fixed_h") && !study_member(study.at("failure_fixed_h"), "schemes", "failure_fixed_h.").empty();
  if (has_elastic) elastic_part(study.at("elastic"), md, elastic_dat, elastic_plot);
  if (has_failure) {
    md << "### Failure at fixed h/dx: per scheme over seeds, the material held fixed\n\n";
    failure_part(study.at("failure"), "convergence_failure.dat", md, failure_dat, failure_plot);
  }
  if (has_fixed_h) {
    const json& fh = study.at("failure_fixed_h");
    md << "### Failure at fixed h = " << shown(study_number(study_member(fh, "h_mm", "failure_fixed_h.")), "%g")
       << " mm: h/dx grows as dx halves\n\nThe time step is set by the Courant limit of h, so it is the same at every dx; "
          "the band follows h in SPH, so this is the path on which a rule can be mesh-objective. ";
    failure_part(fh.at("schemes"), "convergence_fixed_h.dat", md, fixed_dat, fixed_plot);
  }
  if (study.contains("failure_golden_check") && study["failure_golden_check"].value("compared", 0) > 0) {
    const json& g = study["failure_golden_check"];
    md << "The fixed 1 mm grid at dx = 1 mm is the ordinary per-particle field: " << g.value("identical", 0) << " of "
       << g.value("compared", 0) << " of the study's 1 mm runs have the golden ensemble's fingerprints "
       << "(`golden/ensemble.json`), bit for bit.\n\n";
  }
  if (study.contains("cost")) {
    const json& c = study.at("cost");
    md << "**Cost**: " << shown(study_number(c.value("total_seconds", json(nullptr))) / 60, "%.1f") << " min on this machine ("
       << c.value("note", std::string()) << ").\n\n";
  }
  sec.markdown = md.str();
  const Gnuplot gp(out_dir, "the convergence figures");
  const std::string header = "# the solution-verification section of rocksph's report (verification/report/convergence_report.cpp).\n";
  if (has_elastic) {
    write_file_atomic(out_dir / "convergence_elastic.dat", elastic_dat);
    sec.figures.push_back(gp.render("convergence_elastic", 1500, 500, header + "# Re-run: gnuplot convergence_elastic.gp\n", elastic_plot));
  }
  if (has_failure) {
    write_file_atomic(out_dir / "convergence_failure.dat", failure_dat);
    sec.figures.push_back(gp.render("convergence_failure", 1800, 1200, header + "# Re-run: gnuplot convergence_failure.gp\n", failure_plot));
  }
  if (has_fixed_h) {
    write_file_atomic(out_dir / "convergence_fixed_h.dat", fixed_dat);
    sec.figures.push_back(gp.render("convergence_fixed_h", 1800, 1200, header + "# Re-run: gnuplot convergence_fixed_h.gp\n", fixed_plot));
  }
  return sec;
}

}  // namespace rocksph
