#include "verification/report/ae_report.hpp"

#include <cmath>
#include <sstream>

#include "solver/errors.hpp"
#include "verification/documents/atomic_file.hpp"
#include "verification/ensemble/ensemble_document.hpp"
#include "verification/report/gnuplot.hpp"
#include "verification/report/report_style.hpp"

namespace rocksph {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// x of a stage in the b-against-stress figure: the middle of its σ_a/σ_c interval, post-peak at 1.15.
constexpr double kStageX[] = {0.25, 0.65, 0.9, 1.15};

// A figure with nothing to draw still renders (gnuplot refuses a plot whose every point is undefined):
// the message in the middle, a line below the range.
std::string nothing_to_plot(const std::string& why) {
  return "set label 1 " + gp_str(why) + " at graph 0.5, graph 0.5 center\nset yrange [0:1]\nplot -1 notitle";
}

const json& pooled(const json& e, const json& scheme) {
  const json& s = e.at("per_scheme").at(scheme.at("label").get<std::string>());
  if (!s.contains("ae_catalogue"))
    throw InputError("ensemble", "no ae_catalogue in per_scheme." + scheme.at("label").get<std::string>() +
                                     " (an ensemble written before the AE catalogue: re-run it)");
  return s.at("ae_catalogue");
}

// "1.23 ± 0.08 (412)" or "insufficient (37)": the number above completeness in brackets.
std::string b_cell(const json& b) {
  const std::string n = " (" + std::to_string(b.at("events").get<long>()) + ")";
  if (!b.at("b").is_number()) return "insufficient" + n;
  return fmt(num(b.at("b")), "%.2f") + " ± " + fmt(num(b.at("sigma")), "%.2f") + n;
}

std::string energy_table(const std::vector<SchemeResult>& runs) {
  std::ostringstream md;
  md << "### Energy balance of one run per scheme (J per metre of thickness, at the last step)\n\n"
     << "What the walls did to the specimen went into the kinetic and elastic energy, the drops of the failure rule "
        "(with the leap-frog's share of them, `drop lag`: the dropped stress acts over half of the kick that "
        "straddles the drop) and the artificial viscosity; the residual is what the bookkeeping leaves, as a "
        "fraction of the wall work (docs/energy.md).\n\n"
     << table_head({"scheme", "wall work", "elastic", "kinetic", "drops", "drop lag", "viscous", "residual / wall work",
                    "AE events' energy"});
  for (const SchemeResult& r : runs) {
    const json& e = r.result.at("energy");
    auto last = [&](const char* k) { return num(e.at(k).back()); };
    const double w = last("wall_work_J_per_m");
    md << "| " << r.scheme << " | " << fmt(w, "%.2f") << " | " << fmt(last("elastic_J_per_m"), "%.2f") << " | "
       << fmt(last("kinetic_J_per_m"), "%.3f") << " | " << fmt(last("drops_J_per_m"), "%.2f") << " | "
       << fmt(last("drop_lag_J_per_m"), "%.2f") << " | " << fmt(last("viscous_J_per_m"), "%.2f") << " | "
       << fmt(w > 0 ? last("residual_J_per_m") / w : std::nan(""), "%.1e") << " | "
       << fmt(num(r.result.at("summary").at("ae_energy_J_per_m")), "%.2f") << " |\n";
  }
  return md.str() + "\n";
}

std::string counts_table(const json& e) {
  std::ostringstream md;
  md << "### AE energy and clustered events: mean ± sd [95% interval of the mean] over "
     << e.at("seeds").size() << " seeds\n\n"
     << table_head({"scheme", "AE energy (J/m)", "clustered AE events", "failed particles (the paper's AE)"});
  for (const auto& s : e.at("schemes")) {
    const std::string label = s.at("label");
    md << "| " << scheme_name(s) << " | " << stat_cell(metric(e, label, "ae_energy_J_per_m"), "%.2f") << " | "
       << stat_cell(metric(e, label, "ae_clusters"), "%.0f") << " | " << stat_cell(metric(e, label, "ae_total"), "%.0f")
       << " |\n";
  }
  return md.str() + "\n";
}

std::string b_table(const json& e) {
  std::ostringstream md;
  md << "### b-values of the catalogue pooled over the seeds: b ± σ(b) (events above completeness)\n\n"
     << table_head({"scheme", "events", "Mc", "whole run", "before the peak", "σ_a/σ_c < 0.5", "[0.5, 0.8)",
                    "[0.8, 1]", "after the peak", "within the loading", "before → after the peak"});
  for (const auto& s : e.at("schemes")) {
    const json& b = pooled(e, s).at("b_value");
    md << "| " << scheme_name(s) << " | " << pooled(e, s).at("events").get<long>() << " | "
       << fmt(num(b.at("completeness")), "%.1f") << " | " << b_cell(b.at("whole")) << " | " << b_cell(b.at("pre_peak"));
    for (const auto& st : b.at("stages")) md << " | " << b_cell(st);
    md << " | " << b_trend_before_peak(b) << " | " << b_change_through_peak(b) << " |\n";
  }
  return md.str() + "\n";
}

fs::path gutenberg_richter_figure(const json& e, const Gnuplot& gp) {
  std::string dat = "# per scheme (blocks separated by two blank lines): M, log10 N(>= M), fitted log10 N\n";
  std::string plot;
  std::size_t k = 0;
  bool any = false;
  for (const auto& s : e.at("schemes")) {
    const json& c = pooled(e, s);
    const json& gr = c.at("gutenberg_richter");
    const json& whole = c.at("b_value").at("whole");
    const double mc = num(c.at("b_value").at("completeness")), b = num(whole.at("b"));
    // The fitted line through N(>= Mc), only where Aki-Utsu gave a b.
    double n_mc = std::nan("");
    for (std::size_t i = 0; i < gr.at("magnitude").size(); ++i)
      if (std::abs(num(gr.at("magnitude")[i]) - mc) < 1e-9) n_mc = num(gr.at("at_least")[i]);
    dat += "# " + scheme_name(s) + "\n";
    for (std::size_t i = 0; i < gr.at("magnitude").size(); ++i) {
      const double m = num(gr.at("magnitude")[i]), n = num(gr.at("at_least")[i]);
      const double fit = (std::isfinite(b) && n_mc > 0 && m >= mc - 1e-9) ? std::log10(n_mc) - b * (m - mc) : std::nan("");
      dat += fmt(m, "%.2f") + " " + fmt(std::log10(n), "%.6g") + " " + (std::isfinite(fit) ? fmt(fit, "%.6g") : "NaN") + "\n";
      any = true;
    }
    if (gr.at("magnitude").empty()) dat += "NaN NaN NaN\n";  // gnuplot needs a line in every block
    dat += "\n\n";
    const std::string col = colour(s.at("scheme"), k), idx = std::to_string(k);
    const std::string title = scheme_name(s) + (std::isfinite(b) ? ", b = " + fmt(b, "%.2f") : ", b: insufficient");
    plot += std::string(plot.empty() ? "plot " : ", \\\n     ") + "'ae_gutenberg_richter.dat' index " + idx +
            " using 1:2 with points pt 7 ps 0.8 lc rgb '" + col + "' title " + gp_str(title) + ", \\\n     '' index " +
            idx + " using 1:3 with lines lw 2 lc rgb '" + col + "' notitle";
    ++k;
  }
  write_file_atomic(gp.dir() / "ae_gutenberg_richter.dat", dat);
  if (!any) plot = nothing_to_plot("no AE event has a magnitude");
  const std::string body = "set title " +
                           gp_str("Gutenberg-Richter: clustered AE events of " + std::to_string(e.at("seeds").size()) +
                                  " seeds per scheme (lines: Aki-Utsu fit above Mc)") +
                           "\nset xlabel 'magnitude M = (2/3) log_{10}E − 3.2 (E in J per metre of thickness)'\n"
                           "set ylabel 'log_{10} N(≥ M)'\nset grid lc rgb '#dddddd'\nset key top right box opaque\n" +
                           plot + "\n";
  return gp.render("ae_gutenberg_richter", 1000, 650,
                   "# ae_gutenberg_richter: rocksph's report (verification/report/ae_report.cpp).\n", body);
}

fs::path b_stages_figure(const json& e, const Gnuplot& gp) {
  std::string dat = "# per scheme (blocks separated by two blank lines): stage x, b, sigma (estimated stages only)\n";
  std::string plot;
  std::size_t k = 0;
  bool any_scheme = false;
  for (const auto& s : e.at("schemes")) {
    const json& stages = pooled(e, s).at("b_value").at("stages");
    dat += "# " + scheme_name(s) + "\n";
    bool any = false;
    for (std::size_t i = 0; i < stages.size() && i < std::size(kStageX); ++i)
      if (stages[i].at("b").is_number()) {
        // Offset per scheme so that the error bars do not hide each other.
        dat += fmt(kStageX[i] + 0.012 * (static_cast<double>(k) - 1.5), "%.4f") + " " +
               fmt(num(stages[i].at("b")), "%.6g") + " " + fmt(num(stages[i].at("sigma")), "%.6g") + "\n";
        any = true;
      }
    if (!any) dat += "NaN NaN NaN\n";  // gnuplot needs a point in every block
    any_scheme = any_scheme || any;
    dat += "\n\n";
    plot += std::string(plot.empty() ? "plot " : ", \\\n     ") + "'ae_b_stages.dat' index " + std::to_string(k) +
            " using 1:2:3 with yerrorlines pt 7 lw 2 lc rgb '" + colour(s.at("scheme"), k) + "' title " +
            gp_str(scheme_name(s));
    ++k;
  }
  write_file_atomic(gp.dir() / "ae_b_stages.dat", dat);
  if (!any_scheme) plot = nothing_to_plot("no stage of any scheme has 100 events above Mc");
  const std::string body =
      "set title 'b-value by stress stage (pooled seeds; ± Shi-Bolt; a stage with < 100 events above Mc is left out)'\n"
      "set xlabel 'σ_a/σ_c of the event (stages before the peak; right: after the peak)'\nset ylabel 'b'\n"
      "set xrange [0:1.3]\nset xtics ('< 0.5' 0.25, '[0.5, 0.8)' 0.65, '[0.8, 1]' 0.9, 'post-peak' 1.15)\n"
      "set arrow from 1.02, graph 0 to 1.02, graph 1 nohead dt 2 lc rgb '#888888'\n"
      "set grid lc rgb '#dddddd'\nset key top right box opaque\n" + plot + "\n";
  return gp.render("ae_b_stages", 1000, 650, "# ae_b_stages: rocksph's report (verification/report/ae_report.cpp).\n",
                   body);
}

// The verdict on b going from `a` to `b` (two b-value documents, both estimated): beyond twice the
// combined Shi-Bolt error, or not.
std::string b_change(const json& a, const json& b, const char* where) {
  const double d = num(b.at("b")) - num(a.at("b"));
  const double s = std::hypot(num(b.at("sigma")), num(a.at("sigma")));
  const std::string change = " (" + fmt(num(a.at("b")), "%.2f") + " → " + fmt(num(b.at("b")), "%.2f") + ")";
  if (d < -2 * s) return std::string("falls ") + where + change;
  if (d > 2 * s) return std::string("rises ") + where + change;
  return std::string("no resolvable change ") + where + change;
}

}  // namespace

std::string b_change_through_peak(const json& b_value) {
  const json& before = b_value.at("pre_peak");
  const json* after = nullptr;
  for (const auto& st : b_value.at("stages"))
    if (st.at("stage") == "post-peak") after = &st;
  if (!before.at("b").is_number() || !after || !after->at("b").is_number())
    return "cannot be told: fewer than 100 events above Mc before or after the peak";
  return b_change(before, *after, "through the peak");
}

std::string b_trend_before_peak(const json& b_value) {
  const json* first = nullptr;
  const json* last = nullptr;
  for (const auto& st : b_value.at("stages")) {
    if (st.at("stage").get<std::string>().rfind("pre-peak", 0) != 0 || !st.at("b").is_number()) continue;
    if (!first) first = &st;
    last = &st;
  }
  if (!first || first == last) return "cannot be told: fewer than two stages before the peak have 100 events above Mc";
  return b_change(*first, *last, "towards the peak");
}

ReportSection ae_catalogue_section(const json& e, const std::vector<SchemeResult>& runs, const fs::path& out_dir) {
  ReportSection sec;
  sec.title = "AE as physical events: energy, magnitudes and the b-value";
  for (const auto& s : e.at("schemes")) pooled(e, s);  // refuses an ensemble without a catalogue, first
  const AeClustering window = ensemble_base_parameters(e).ae;
  std::ostringstream md;
  md << "The paper counts one AE event per failed particle, and that count is a count of the lattice (about 3x per "
        "halving of dx, the solution-verification section). Rock mechanics compares simulated AE with the "
        "laboratory as Hazzard & Young (2000) and Yade do: failures close in space and time form one event, whose "
        "magnitude comes from the elastic energy it released, M = (2/3) log10(E) − 3.2; the statistic is the "
        "Gutenberg-Richter b-value by Aki-Utsu maximum likelihood with the Shi & Bolt (1982) error, above a "
        "completeness magnitude Mc (maximum curvature + 0.2) and only with at least 100 events above it. Each failure "
        "releases (w(σ before) − w(σ after)) m/ρ (SPEC.md §11), in J per metre of thickness: the absolute M depends on "
        "that convention, b does not. Failures join one event within "
     << fmt(window.cluster_radius * 1e3, "%g") << " mm and " << fmt(window.cluster_duration * 1e6, "%g")
     << " µs of a failure of the event (`ae.cluster_radius`, `ae.cluster_duration`; docs/energy.md says why). "
        "The laboratory: b falls from about 1.5 to about 0.5 as the peak approaches in hard rock, from about 1.1 to "
        "0.8 in soft rock (Lei & Satoh 2007).\n\n";
  if (!runs.empty()) md << energy_table(runs);
  md << counts_table(e) << b_table(e);
  sec.markdown = md.str();
  const Gnuplot gp(out_dir, "the AE catalogue figures");
  sec.figures.push_back(gutenberg_richter_figure(e, gp));
  sec.figures.push_back(b_stages_figure(e, gp));
  return sec;
}

}  // namespace rocksph
