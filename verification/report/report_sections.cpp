#include "verification/report/report_sections.hpp"

#include <cmath>
#include <sstream>

#include "verification/documents/format.hpp"
#include "verification/golden/golden.hpp"
#include "verification/checks/paper.hpp"
#include "verification/checks/trends.hpp"

namespace rocksph {
namespace {

using nlohmann::json;

std::string check_table(const std::vector<Check>& checks) {
  std::ostringstream os;
  os << "| check | expected | measured | tolerance | unit | result | what is compared |\n"
     << "|---|---|---|---|---|---|---|\n";
  for (const Check& c : checks)
    os << "| `" << md_cell(c.name) << "` | " << format_number(c.expected, "%.6g") << " | " << format_number(c.measured, "%.6g") << " | "
       << format_number(c.tolerance, "%.3g") << " | " << md_cell(c.unit) << " | "
       << (c.pass ? "pass" : (is_paper_trend(c) ? "*not reproduced*" : "**FAIL**")) << " | " << md_cell(c.note) << " |\n";
  return os.str();
}

std::string golden_markdown(const GoldenComparison& c) {
  std::ostringstream os;
  os << "### Scheme " << c.scheme;
  if (c.weibull_m > 0) os << " (m = " << format_number(c.weibull_m, "%g") << ")";
  os << "\n\n";
  if (!c.label.empty()) os << md_cell(c.label) << "\n\n";
  os << (c.pass ? "**PASS**: every metric within tolerance" : "**FAIL**: moved beyond tolerance: ");
  if (!c.pass)
    for (std::size_t i = 0; i < c.moved.size(); ++i) os << (i ? ", " : "") << "`" << c.moved[i] << "`";
  os << ". Fingerprint: " << (c.fingerprints_match ? "bitwise identical" : "differs (informational)") << ".\n\n";
  os << "| metric | golden | actual | difference | tolerance | result | note |\n|---|---|---|---|---|---|---|\n";
  for (const auto& r : c.rows) {
    std::string diff = std::isnan(r.difference) ? "—" : format_number(r.difference, "%.3g");
    std::string verdict = r.pass ? "pass" : (r.informational ? "differs (informational)" : "**FAIL**");
    os << "| `" << r.metric << "` | " << md_cell(r.golden) << " | " << md_cell(r.actual) << " | " << diff << " | "
       << md_cell(r.tolerance) << " | " << verdict << " | " << md_cell(r.note) << " |\n";
  }
  if (c.worst.empty()) {
    os << "\nWorst curve points: none, σ_a agrees at all " << c.curve_samples << " compared samples.\n\n";
  } else {
    os << "\nWorst curve points:\n\n| step | ε_a (10^-3) | golden σ_a (MPa) | actual σ_a (MPa) | difference (MPa) |\n"
       << "|---|---|---|---|---|\n";
    for (const auto& p : c.worst)
      os << "| " << p.step << " | " << format_number(p.strain * 1e3, "%.4f") << " | " << format_number(p.golden, "%.8g") << " | "
         << format_number(p.actual, "%.8g") << " | " << format_number(p.difference, "%.4g") << " |\n";
    os << "\n";
  }
  return os.str();
}

std::string table1(const std::vector<ReportRun>& runs) {
  std::ostringstream os;
  os << "| scheme | m | σ_c (MPa) | paper | ε_c (10^-3) | paper | AE before peak | paper | final AE | paper | "
        "AE % of particles | paper | before-peak share of final AE | paper | max AE rate (events / 20 steps) | "
        "at ε_a (10^-3) |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ReportRun& r : runs) {
    const PaperTable1Row* p = nullptr;
    for (const auto& row : paper_table1())
      if (row.scheme == r.scheme) p = &row;
    double before = r.number("summary.ae_before_peak"), total = r.number("summary.ae_total");
    double particles = static_cast<double>(r.n());
    auto paper_int = [](int v) { return v > 0 ? std::to_string(v) : std::string("—"); };
    std::string paper_share = p && p->ae_before_peak > 0 && p->ae_final > 0
                                  ? format_number(100.0 * p->ae_before_peak / p->ae_final, "%.1f") + "%"
                                  : "—";
    os << "| " << r.scheme << " | " << format_number(r.m, "%g") << " | " << format_number(r.number("summary.peak_stress_MPa"), "%.2f")
       << " | — | " << format_number(r.number("summary.peak_strain") * 1e3, "%.3f") << " | — | " << format_number(before, "%g") << " | "
       << paper_int(p ? p->ae_before_peak : 0) << " | " << format_number(total, "%g") << " | " << paper_int(p ? p->ae_final : 0)
       << " | " << format_number(100.0 * total / particles, "%.1f") << "% | "
       << (p && p->ae_percent > 0 ? format_number(p->ae_percent, "%.1f") + "%" : "—") << " | "
       << (total > 0 ? format_number(100.0 * before / total, "%.1f") + "%" : "—") << " | " << paper_share << " | "
       << format_number(r.number("summary.ae_rate_max"), "%g") << " | " << format_number(r.number("summary.ae_rate_max_strain") * 1e3, "%.3f")
       << " |\n";
  }
  return os.str();
}

std::string provenance_value(const json& p, const std::string& key) {
  const json* v = lookup(p, key);
  if (!v) return "—";
  return v->is_string() ? v->get<std::string>() : v->dump();
}

}  // namespace

std::string report_header(const ReportInputs& in, bool pass) {
  std::ostringstream md;
  md << "# " << in.title << "\n\n";
  md << "Reproduction of SHU Qin, WANG Xue-bin, ZHAO Yang-feng, BAI Xue-yuan, \"Numerical simulation of failure "
        "processes of heterogeneous rock specimens under assumption of invariant spherical stress during stress drop\", "
        "Rock and Soil Mechanics 41(10):3465-3472, 2020 (doi 10.16285/j.rsm.2020.0077): Figs. 2-6 and Table 1, "
        "from the runs of this build, with the verification checks, the trend checks against the paper and the "
        "golden comparisons.\n\n";
  md << "- build: rocksph " << provenance_value(in.provenance, "version") << ", commit `"
     << provenance_value(in.provenance, "git_commit") << "` (dirty: " << provenance_value(in.provenance, "git_dirty")
     << "), " << provenance_value(in.provenance, "compiler") << ", `" << provenance_value(in.provenance, "cxx_flags")
     << "`\n";
  md << "- made: " << provenance_value(in.provenance, "date_utc") << " on " << provenance_value(in.provenance, "cpu")
     << "\n";
  if (const auto r = in.provenance.find("reference"); r != in.provenance.end() && r->is_object() && r->contains("path"))
    md << "- reference data: `" << provenance_value(*r, "path") << "` (" << provenance_value(*r, "chosen_by")
       << "; SHA-256 of its " << provenance_value(*r, "files") << " files `" << provenance_value(*r, "sha256") << "`)\n";
  md << "- overall: " << (pass ? "**PASS**" : "**FAIL**") << " (details in the summary at the end)\n\n";
  return md.str();
}

std::string table1_section(const std::vector<ReportRun>& runs) {
  std::ostringstream md;
  md << "## Table 1: statistics of the schemes\n\n";
  if (runs.empty()) {
    md << "No result was given: no table and no figures.\n\n";
  } else {
    md << table1(runs) << "\n";
    md << "Measured beside the paper's numbers where its text gives them (SPEC.md §9): AE before the peak "
       << paper_ae_before_peak_change(" → ") << " and final AE " << paper_ae_total_change(" → ") << " ("
       << paper_ae_percent_change(" → ") << " of the 5000 particles) for m = " << format_number(scheme_shape(1), "%g") << " → "
       << format_number(scheme_shape(kPaperSchemes), "%g")
       << "; its intermediate values "
          "and its σ_c, ε_c are not in the text (—). The paper: σ_c, ε_c and the maximum AE rate rise with m, the "
          "maximum AE rate comes after the peak, and the before-peak share of the final AE is largest for scheme 2, "
          "then 1 and 3, smallest for scheme 4. σ_c is the maximum of σ_a over every step, ε_c its strain; the AE "
          "rate counts the failure events in bins of 20 steps.\n\n";
  }
  return md.str();
}

std::string figures_section(const ReportRun& seq, const std::vector<Fig4Stage>& stages) {
  std::ostringstream md;
  md << "## Figures\n\n";
  md << "![Fig. 2: cohesion maps](figures/fig2_cohesion.png)\n\n";
  md << "**Fig. 2.** Cohesion c (MPa) of each particle, at the particle centres of the lattice, for each scheme (the "
        "paper's Figs. 2(b)-(e)). The same uniform draw at every position in every scheme, so the maps are "
        "rank-identical; a smaller m spreads c further. Common colour scale; axes in mm, to scale.\n\n";
  md << "![Fig. 3: stress-strain curves](figures/fig3_stress_strain.png)\n\n";
  md << "**Fig. 3.** σ_a (MPa, compression-positive, signed: the mean σ_yy of the top two layers) against ε_a "
        "(10^-3); filled circles: the peaks (ε_c, σ_c); open circles a_1-f_1: the stages of Fig. 4 on the "
     << seq.label() << " curve.\n\n";
  md << "![Fig. 4: failure sequence](figures/fig4_failure_sequence.png)\n\n";
  md << "**Fig. 4.** Failure sequence of " << seq.label()
     << ": the particles failed by each stage (step ≤ the stage's step, from final_state.fail_step), coloured by "
        "the mode of their AE event (blue tensile, red shear, grey intact), drawn as 1-dx squares at their "
        "initial positions (x_mm - ux_mm), to scale. Stages: ";
  for (std::size_t k = 0; k < stages.size(); ++k)
    md << (k ? "; " : "") << "(" << panel_letter(k) << ") " << stages[k].what << " at step " << stages[k].step
       << ", ε_a = " << format_number(stages[k].strain * 1e3, "%.3f") << "×10^-3";
  md << ". The two pre-peak stages are where a third and two thirds of the pre-peak failures have happened, the "
        "first post-peak stage where half of the post-peak failures have.\n\n";
  md << "![Fig. 5: final failure maps](figures/fig5_failure_maps.png)\n\n";
  md << "**Fig. 5.** Final failure maps (end of the run) of each scheme: the final state of each particle (red "
        "shear-failed, including tensile-failed particles that later failed in shear; blue tensile-failed; grey "
        "intact) at its initial position, to scale.\n\n";
  md << "![Fig. 6: acoustic emission](figures/fig6_acoustic_emission.png)\n\n";
  md << "**Fig. 6.** AE rate (events per 20 steps, impulses, left axis) and cumulative AE (line, right axis) "
        "against ε_a (10^-3), per scheme; the dashed line and the open circle on the cumulative curve mark the "
        "peak strain ε_c.\n\n";
  return md.str();
}

std::string check_sections(const ReportInputs& in) {
  std::ostringstream md;
  md << "## Verification checks\n\n";
  if (in.verify.empty())
    md << "No verification checks were given.\n\n";
  else
    md << check_table(in.verify) << "\n";

  md << "## Trend checks against the paper\n\n";
  if (in.trends.empty())
    md << "No trend checks were given.\n\n";
  else
    md << "Per run: the sanity of its bookkeeping and curve (these must pass). Then the paper's trends over the four "
          "schemes (SPEC.md §9), each measured as the share of consecutive scheme pairs that follow it. One cohesion "
          "field decides a trend only where the difference between schemes exceeds the field-to-field noise (AE counts "
          "move by about ±30%); a trend this field does not show is reported as *not reproduced*, a finding about the "
          "paper's single-field result rather than a failure, and the ensemble section judges it over many fields.\n\n"
       << check_table(in.trends) << "\n";

  md << "## Golden comparison\n\n";
  if (in.golden.empty())
    md << "No golden comparison was given.\n\n";
  else
    for (const auto& g : in.golden) md << golden_markdown(g);
  return md.str();
}

std::string provenance_section(const json& provenance) {
  std::ostringstream md;
  md << "## Provenance\n\n| key | value |\n|---|---|\n";
  for (const char* key : {"version", "git_commit", "git_dirty", "compiler", "cxx_flags", "fp_flags", "build_type",
                          "os", "cpu", "threads", "date_utc", "command"})
    md << "| " << key << " | " << md_cell(provenance_value(provenance, key)) << " |\n";
  md << "\nThe full provenance and the SHA-256 of every input and output file are in `provenance.json` (not "
        "hashed there: `provenance.json` itself, and `report.html`, which is written after it and embeds the hashed "
        "figures).\n\n";
  return md.str();
}

ReportVerdict report_verdict(const ReportInputs& in) {
  ReportVerdict v;
  for (const auto& c : in.verify)
    if (!c.pass) v.failed_verify.push_back(&c);
  for (const auto& c : in.trends)
    if (!c.pass) (is_paper_trend(c) ? v.findings : v.failed_sanity).push_back(&c);
  for (const auto& g : in.golden)
    if (!g.pass) v.failed_golden.push_back(&g);
  v.pass = v.failed_verify.empty() && v.failed_sanity.empty() && v.failed_golden.empty();
  return v;
}

std::vector<std::string> ReportVerdict::failure_lines() const {
  std::vector<std::string> failures;
  for (const Check* c : failed_verify)
    failures.push_back("verify `" + c->name + "`: measured " + format_number(c->measured, "%.6g") + " " + c->unit +
                       ", expected " + format_number(c->expected, "%.6g") + " ± " + format_number(c->tolerance, "%.3g"));
  for (const Check* c : failed_sanity)
    failures.push_back("sanity `" + c->name + "`: measured " + format_number(c->measured, "%.6g") + " " + c->unit +
                       ", expected " + format_number(c->expected, "%.6g") + " ± " + format_number(c->tolerance, "%.3g") +
                       (c->note.empty() ? "" : " (" + c->note + ")"));
  for (const GoldenComparison* g : failed_golden) {
    std::string m;
    for (const auto& x : g->moved) m += (m.empty() ? "`" : ", `") + x + "`";
    failures.push_back("golden scheme " + std::to_string(g->scheme) + (g->label.empty() ? "" : " (" + g->label + ")") +
                       ": moved beyond tolerance: " + m);
  }
  return failures;
}

std::vector<std::string> ReportVerdict::finding_lines() const {
  std::vector<std::string> out;
  for (const Check* c : findings) out.push_back("`" + c->name + "`: " + c->note);
  return out;
}

std::string summary_section(const ReportInputs& in, const ReportVerdict& verdict) {
  const std::vector<std::string> failures = verdict.failure_lines();
  const std::vector<std::string> findings = verdict.finding_lines();
  std::ostringstream md;
  md << "## Summary of failures\n\n";
  if (failures.empty()) {
    md << "No failures: " << in.verify.size() << " verification checks, the per-run sanity checks and "
       << in.golden.size() << " golden comparisons pass.\n";
  } else {
    md << failures.size() << " failure" << (failures.size() == 1 ? "" : "s") << ":\n\n";
    for (const auto& f : failures) md << "- " << md_cell(f) << "\n";
  }
  if (!findings.empty()) {
    md << "\nPaper trends not reproduced by this cohesion field (findings, not failures):\n\n";
    for (const auto& f : findings) md << "- " << md_cell(f) << "\n";
  }
  return md.str();
}

}  // namespace rocksph
