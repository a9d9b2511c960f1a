#include "verification/report/ensemble_report.hpp"
#include "verification/report/gnuplot.hpp"
#include "verification/report/report_style.hpp"
#include "verification/report/ae_report.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/params.hpp"
#include "verification/documents/atomic_file.hpp"
#include "verification/ensemble/ensemble.hpp"
#include "verification/documents/config.hpp"
#include "verification/documents/format.hpp"
#include "verification/documents/result_io.hpp"
#include "verification/checks/paper.hpp"

namespace rocksph {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string short_name(const json& s) {
  return s.at("scheme").is_number_integer() ? std::to_string(s.at("scheme").get<int>())
                                            : "m" + fmt(num(s.at("weibull_m")), "%g");
}


std::string comparison_name(const json& c, const json& schemes) {
  auto short_of = [&](const std::string& label) {
    for (const auto& s : schemes)
      if (s.at("label") == label) return short_name(s);
    return label;
  };
  if (c.contains("scheme")) return short_of(c.at("scheme").get<std::string>());
  return short_of(c.at("from").get<std::string>()) + "→" + short_of(c.at("to").get<std::string>());
}

// The parts of an ensemble document every table and figure reads.
struct View {
  const json& e;
  const json& schemes;
  const json& seeds;
  std::size_t ns, nseeds;
  double width, height;  // of the specimen, m
  long particles;
  bool paper_specimen;  // the paper's 5000 particles, 9000 steps and 0.2 m/s: its counts compare
};

View view_of(const json& e) {
  if (!e.is_object() || e.value("schema", "") != ensemble_schema)
    throw InputError("ensemble", std::string("not an ensemble document (schema ") + ensemble_schema + ")");
  const json& schemes = e.at("schemes");
  const json& seeds = e.at("seeds");
  const std::size_t ns = schemes.size(), nseeds = seeds.size();
  if (ns == 0 || nseeds == 0) throw InputError("ensemble", "no schemes or no seeds");
  const RunParams base = ensemble_base_parameters(e);
  const LatticeSize lattice = lattice_size(base.geometry);
  return {e, schemes, seeds, ns, nseeds, base.geometry.width, base.geometry.height,
          static_cast<long>(lattice.nx * lattice.ny), is_paper_specimen(base)};
}

// The ensemble figures: data files and gnuplot scripts in the section's folder.
struct Plotter {
  fs::path dir;
  Gnuplot gp;
  void data(const std::string& name, const std::string& content) const { write_file_atomic(dir / name, content); }
  static std::string header(const std::string& name) {
    return "# " + name + ": the ensemble section of rocksph's report (verification/report/ensemble_report.cpp).\n# Re-run: gnuplot " + name + ".gp\n";
  }
};

// What the ensemble is: seeds, specimen, how intervals and verdicts are read.
std::string intro(const View& v) {
  const json& base = v.e.at("base_parameters");
  const json& seeds = v.seeds;
  const std::size_t nseeds = v.nseeds;
  const double w = v.width, h = v.height;
  const long particles = v.particles;
  const bool paper_specimen = v.paper_specimen;
  std::ostringstream md;
  std::string seed_list;
  for (std::size_t k = 0; k < nseeds; ++k) {
    if (k == 6 && nseeds > 8) {
      seed_list += ", ..., " + seeds.back().dump();
      break;
    }
    seed_list += (k ? ", " : "") + seeds[k].dump();
  }
  md << "The paper ran one random cohesion field per scheme; AE counts move by about ±30% between fields. Here each "
        "scheme is run on "
     << nseeds << " Weibull seeds (" << seed_list << "), the same seeds for every scheme, on a "
     << fmt(w * 1e3, "%g") << " × " << fmt(h * 1e3, "%g") << " mm specimen (" << particles << " particles), "
     << base.at("numerics").at("steps").get<int>() << " steps at a platen speed of "
     << fmt(num(base.at("loading").at("platen_velocity")), "%g") << " m/s"
     << (paper_specimen ? " (the paper's set-up)." : " (not the paper's set-up: compare trends, not counts).")
     << " Intervals are 95% t-intervals of the mean (t quantile from GSL); trends are judged by the paired "
        "difference of consecutive schemes over the same seeds. Verdicts: **robust** (the 95% interval of the paired "
        "mean difference excludes zero on the trend's side), **on average only** (the mean difference is on that "
        "side, the interval includes zero), **not reproduced** (the mean difference is not on that side). The "
        "sign-test p-value is one-sided (the chance of that many seeds or more following the trend if each were a "
        "coin toss).\n\n";
  return md.str();
}

std::string per_scheme_table(const View& v) {
  const json& e = v.e;
  std::ostringstream md;
  md << "### Per scheme: mean ± sd [95% interval of the mean]\n\n"
     << table_head({"scheme", "peak σ_c (MPa)", "ε_c (10^-3)", "AE before peak", "final AE", "final AE (%)",
                    "max AE rate", "max-rate strain − ε_c (10^-3)"});
  for (const auto& s : v.schemes) {
    const std::string label = s.at("label");
    md << "| " << scheme_name(s) << " | " << stat_cell(metric(e, label, "peak_stress_MPa"), "%.2f") << " | "
       << stat_cell(metric(e, label, "peak_strain"), "%.3f", 1e3) << " | "
       << stat_cell(metric(e, label, "ae_before_peak"), "%.0f") << " | "
       << stat_cell(metric(e, label, "ae_total"), "%.0f") << " | "
       << stat_cell(metric(e, label, "ae_percent"), "%.1f") << " | "
       << stat_cell(metric(e, label, "ae_rate_max"), "%.1f") << " | "
       << stat_cell(metric(e, label, "rate_max_after_peak_strain"), "%.3f", 1e3) << " |\n";
  }
  md << "\n";
  return md.str();
}

std::string paper_beside_ensemble(const View& v) {
  const json& e = v.e;
  const bool paper_specimen = v.paper_specimen;
  std::ostringstream md;
  const json& paper = e.at("paper");
  md << "### The paper's single field beside the ensemble\n\n"
     << table_head({"quantity", "scheme", "paper (one field)", "ensemble mean [95% interval]", "ensemble min – max",
                    "paper inside min – max"});
  bool any_paper = false;
  for (const char* q : {"ae_before_peak", "ae_total", "ae_percent"}) {
    for (const char* which : {"scheme1", "scheme4"}) {
      if (!paper.contains(q) || !paper.at(q).contains(which)) continue;
      if (!e.at("per_scheme").contains(which)) continue;
      any_paper = true;
      const json& m = metric(e, which, q);
      const double pv = num(paper.at(q).at(which));
      const char* f = std::string(q) == "ae_percent" ? "%.1f" : "%.0f";
      const bool inside = pv >= num(m.at("min")) && pv <= num(m.at("max"));
      md << "| " << (std::string(q) == "ae_before_peak" ? "AE before peak"
                     : std::string(q) == "ae_total"     ? "final AE"
                                                        : "final AE (% of particles)")
         << " | " << which[6] << " | " << fmt(pv, f) << " | " << fmt(num(m.at("mean")), f)
         << (m.at("ci95").is_array()
                 ? " [" + fmt(num(m.at("ci95")[0]), f) + ", " + fmt(num(m.at("ci95")[1]), f) + "]"
                 : std::string())
         << " | " << fmt(num(m.at("min")), f) << " – " << fmt(num(m.at("max")), f) << " | "
         << (inside ? "yes" : "no") << " |\n";
    }
  }
  if (!any_paper) md << "| – | – | – | – | – | – |\n\n(The ensemble has neither scheme 1 nor scheme 4.)\n";
  md << "\nThe paper's AE before the peak falls " << paper_ae_before_peak_change(" → ") << " and its final AE "
     << paper_ae_total_change(" → ") << " from scheme 1 to scheme 4 (SPEC.md §9)."
     << (paper_specimen ? "" : " AE counts scale with the specimen and the loading; this ensemble is not the paper's "
                               "set-up, so only the direction of the changes compares.")
     << "\n\n";

  return md.str();
}

std::string trend_tables(const View& v) {
  const json& schemes = v.schemes;
  std::ostringstream md;
  md << "### Trend verdicts\n\n"
     << table_head({"trend", "paper", "per pair (seeds following the trend, sign-test p)", "verdict"});
  for (const auto& t : v.e.at("trends")) {
    std::string pairs;
    for (const auto& c : t.at("comparisons"))
      pairs += (pairs.empty() ? "" : "; ") + comparison_name(c, schemes) + ": " + c.at("verdict").get<std::string>() +
               " (" + std::to_string(c.at("holds").get<int>()) + "/" + std::to_string(c.at("n").get<int>()) +
               ", p = " + fmt(num(c.at("sign_test_p")), "%.3g") + ")";
    md << "| " << t.at("statement").get<std::string>() << " | " << t.at("paper").get<std::string>() << " | "
       << (pairs.empty() ? "–" : pairs) << " | **"
       << (t.at("verdict").is_null() ? std::string("–") : t.at("verdict").get<std::string>()) << "** |\n";
  }
  md << "\n### Paired differences (later scheme − earlier, per seed)\n\n"
     << table_head({"trend", "pair", "holds", "mean difference", "95% interval", "sign-test p", "verdict"});
  for (const auto& t : v.e.at("trends")) {
    const Metric& metric = metric_table().at(metric_index(t.at("metric").get<std::string>()));
    const double scale = metric.display_scale;
    const char* f = metric.format;
    const std::string unit = metric.unit;
    std::vector<std::pair<const json*, bool>> rows;  // (comparison, first to last)
    for (const auto& c : t.at("comparisons")) rows.push_back({&c, false});
    if (t.contains("first_to_last")) rows.push_back({&t.at("first_to_last"), true});
    for (const auto& [c, end_to_end] : rows) {
      md << "| " << t.at("name").get<std::string>() << " | " << comparison_name(*c, schemes)
         << (end_to_end ? " (first to last)" : "") << " | " << c->at("holds").get<int>() << "/"
         << c->at("n").get<int>() << " | " << fmt(num(c->at("mean_difference")) * scale, f) << unit << " | "
         << (c->at("ci95").is_array()
                 ? "[" + fmt(num(c->at("ci95")[0]) * scale, f) + ", " + fmt(num(c->at("ci95")[1]) * scale, f) + "]"
                 : std::string("–"))
         << " | " << fmt(num(c->at("sign_test_p")), "%.3g") << " | " << c->at("verdict").get<std::string>() << " |\n";
    }
  }
  md << "\nThe numbers behind every table are in `ensemble.json` (schema `" << ensemble_schema
     << "`), which is identical for any job count, locally or under MPI.\n";
  return md.str();
}

// Figure 1: the mean curve of each scheme with its spread.
fs::path mean_curves_figure(const View& v, const Plotter& p) {
  const json& e = v.e;
  const json& schemes = v.schemes;
  const std::size_t ns = v.ns, nseeds = v.nseeds;
  std::string dat = "# per scheme (blocks separated by two blank lines): strain, mean, sd, min, max, mean-sd, "
                    "mean+sd; stress in MPa\n";
  std::string bands, lines;
  for (std::size_t k = 0; k < ns; ++k) {
    const json& c = e.at("per_scheme").at(schemes[k].at("label").get<std::string>()).at("curve");
    const auto& strain = c.at("strain");
    dat += "# " + scheme_name(schemes[k]) + "\n";
    for (std::size_t i = 0; i < strain.size(); ++i) {
      const double mean = num(c.at("stress_MPa_mean")[i]), sd = num(c.at("stress_MPa_sd")[i]);
      char line[256];
      std::snprintf(line, sizeof line, "%.9g %.9g %.9g %.9g %.9g %.9g %.9g\n", num(strain[i]), mean, sd,
                    num(c.at("stress_MPa_min")[i]), num(c.at("stress_MPa_max")[i]), mean - sd, mean + sd);
      dat += line;
    }
    dat += "\n\n";
    const std::string col = colour(schemes[k].at("scheme"), k);
    const std::string idx = std::to_string(k);
    // The bands of every scheme first, then the mean lines on top of them.
    bands += std::string(bands.empty() ? "plot " : ", \\\n     ") + "'ensemble_stress_strain.dat' index " + idx +
             " using (1e3*$1):4:5 with filledcurves fs transparent solid 0.10 noborder lc rgb '" + col +
             "' notitle, \\\n     '' index " + idx +
             " using (1e3*$1):6:7 with filledcurves fs transparent solid 0.22 noborder lc rgb '" + col + "' notitle";
    lines += ", \\\n     'ensemble_stress_strain.dat' index " + idx + " using (1e3*$1):2 with lines lw 2.5 lc rgb '" +
             col + "' title " + gp_str(scheme_name(schemes[k]));
  }
  const std::string plot = bands + lines;
  p.data("ensemble_stress_strain.dat", dat);
  const std::string body =
      "set title " +
      gp_str("Mean σ_a–ε_a of each scheme over " + std::to_string(nseeds) +
             " seeds (shaded: ±1 sd, darker; min–max, lighter)") +
      "\nset xlabel 'axial strain ε_a (10^{-3})'\nset ylabel 'axial stress σ_a (MPa)'\n"
      "set grid lc rgb '#dddddd'\nset key top left box opaque\nset xrange [0:*]\nset yrange [0:*]\n" +
      plot + "\n";
  return p.gp.render("ensemble_stress_strain", 1000, 650, Plotter::header("ensemble_stress_strain"), body);
}

// Figure 2: the distributions of peak stress and AE counts per scheme.
fs::path distributions_figure(const View& v, const Plotter& p) {
  const json& e = v.e;
  const json& schemes = v.schemes;
  const json& seeds = v.seeds;
  const std::size_t ns = v.ns, nseeds = v.nseeds;
  const bool paper_specimen = v.paper_specimen;
  std::string pts = "# x (scheme position + jitter), peak_stress_MPa, ae_before_peak, ae_total, seed\n";
  std::string means = "# x, then mean, ci_lo, ci_hi for peak_stress_MPa, ae_before_peak, ae_total\n";
  std::string paper_pts = "# x, ae_before_peak, ae_total (the paper's single field)\n";
  bool has_paper = false;
  const char* names[3] = {"peak_stress_MPa", "ae_before_peak", "ae_total"};
  for (std::size_t k = 0; k < ns; ++k) {
    const std::string label = schemes[k].at("label");
    for (std::size_t i = 0; i < nseeds; ++i) {
      const double jitter = nseeds > 1 ? -0.22 + 0.30 * static_cast<double>(i) / static_cast<double>(nseeds - 1) : 0;
      char line[256];
      std::snprintf(line, sizeof line, "%.6g %.9g %.9g %.9g %s\n", static_cast<double>(k + 1) + jitter,
                    num(metric(e, label, names[0]).at("values")[i]), num(metric(e, label, names[1]).at("values")[i]),
                    num(metric(e, label, names[2]).at("values")[i]), seeds[i].dump().c_str());
      pts += line;
    }
    std::string line = std::to_string(k + 1) + ".25";
    for (const char* n : names) {
      const json& m = metric(e, label, n);
      const double mean = num(m.at("mean"));
      const double lo = m.at("ci95").is_array() ? num(m.at("ci95")[0]) : mean;
      const double hi = m.at("ci95").is_array() ? num(m.at("ci95")[1]) : mean;
      line += " " + fmt(mean, "%.9g") + " " + fmt(lo, "%.9g") + " " + fmt(hi, "%.9g");
    }
    means += line + "\n";
    if (paper_specimen && e.at("paper").at("ae_total").contains(label)) {
      has_paper = true;
      paper_pts += std::to_string(k + 1) + ".42 " + e.at("paper").at("ae_before_peak").at(label).dump() + " " +
                   e.at("paper").at("ae_total").at(label).dump() + "\n";
    }
  }
  p.data("ensemble_points.dat", pts);
  p.data("ensemble_means.dat", means);
  p.data("ensemble_paper.dat", paper_pts);
  std::string xtics = "set xtics (";
  for (std::size_t k = 0; k < ns; ++k) {
    const std::string m = fmt(num(schemes[k].at("weibull_m")), "%g");
    const std::string label = schemes[k].at("scheme").is_number_integer()
                                  ? "scheme " + std::to_string(schemes[k].at("scheme").get<int>()) + "\\nm = " + m
                                  : "m = " + m;
    xtics += std::string(k ? ", " : "") + "\"" + label + "\" " + std::to_string(k + 1);
  }
  xtics += ") scale 0\n";
  std::string body = "set multiplot layout 1,3 title " +
                     gp_str("One dot per seed (" + std::to_string(nseeds) + " seeds), the mean with its 95% " +
                            "interval (black)" +
                            (has_paper ? std::string("; the paper's single field (red)")
                                       : std::string("; the paper's counts are not shown: not its specimen"))) +
                     "\nset xrange [0.5:" + std::to_string(ns) + ".65]\n" + xtics +
                     "set grid ytics lc rgb '#dddddd'\nset bars 2\nset bmargin 4.5\n"
                     // Head room for the key above the data.
                     "set offsets 0, 0, graph 0.28, graph 0.04\n";
  const char* ylabels[3] = {"peak σ_c (MPa)", "AE events before the peak", "final AE (events)"};
  const char* titles[3] = {"peak stress", "AE before the peak", "final AE"};
  for (int p = 0; p < 3; ++p) {
    body += "set title " + gp_str(titles[p]) + "\nset ylabel " + gp_str(ylabels[p]) + "\n";
    body += p == 0 ? "set key top left box opaque\n" : "set key top right box opaque\n";
    std::string plot = "plot 'ensemble_points.dat' using 1:" + std::to_string(p + 2) +
                       ":(1+int($0/" + std::to_string(nseeds) + ")) with points pt 7 ps 0.9 lc variable title 'seeds', \\\n"
                       "     'ensemble_means.dat' using 1:" + std::to_string(3 * p + 2) + ":" +
                       std::to_string(3 * p + 3) + ":" + std::to_string(3 * p + 4) +
                       " with yerrorbars pt 5 ps 1.1 lw 2 lc rgb 'black' title 'mean, 95% CI'";
    if (p > 0 && has_paper)
      plot += ", \\\n     'ensemble_paper.dat' using 1:" + std::to_string(p + 1) +
              " with points pt 9 ps 2.2 lc rgb '#d62728' title 'paper (one field)'";
    body += plot + "\n";
  }
  body += "unset multiplot\n";
  // Seed points in the scheme colours: lc variable picks line type 1 + scheme position.
  std::string palette;
  for (std::size_t k = 0; k < ns; ++k)
    palette += "set linetype " + std::to_string(k + 1) + " lc rgb '" + colour(schemes[k].at("scheme"), k) + "'\n";
  return p.gp.render("ensemble_distributions", 1500, 560, Plotter::header("ensemble_distributions"), palette + body);
}

}  // namespace

ReportSection ensemble_report_section(const json& e, const fs::path& out_dir) {
  const View v = view_of(e);
  ReportSection sec;
  sec.title = "Weibull-seed ensemble";
  // One after the other: a missing part is reported in the order of the document.
  sec.markdown = intro(v);
  sec.markdown += per_scheme_table(v);
  sec.markdown += paper_beside_ensemble(v);
  sec.markdown += trend_tables(v);
  const Plotter p{out_dir, Gnuplot(out_dir, "the ensemble figures")};
  sec.figures.push_back(mean_curves_figure(v, p));
  sec.figures.push_back(distributions_figure(v, p));
  return sec;
}

void write_ensemble_report(const EnsemblePlan& p, const std::filesystem::path& out, const nlohmann::json& doc,
                           const nlohmann::json& prov) {
  ReportInputs in;
  in.title = "rocksph: Weibull-seed ensemble of SHU et al. (2020)";
  in.provenance = prov;
  bool paper_schemes = p.schemes.size() <= 4;
  for (const auto& s : p.schemes) paper_schemes = paper_schemes && s.scheme > 0;
  if (paper_schemes) {
    for (std::size_t k = 0; k < p.schemes.size(); ++k) {
      const std::filesystem::path file = out / p.runs[k * p.seeds.size()].dir / "result.json";
      in.results.push_back({p.schemes[k].scheme, read_result(file), file});
    }
  }
  in.extra.push_back(ensemble_report_section(doc, out / "report" / "ensemble"));
  if (!in.results.empty()) in.extra.back().title += " (Figs. 2-6 above: seed " + std::to_string(p.seeds.front()) + ")";
  in.extra.push_back(ae_catalogue_section(doc, in.results, out / "report" / "ae"));
  in.input_files.push_back(out / "ensemble.json");
  write_report(in, out / "report");
}

}  // namespace rocksph
