#include "verification/report/report.hpp"

#include <sstream>

#include "verification/documents/atomic_file.hpp"
#include "verification/report/markdown_html.hpp"
#include "verification/documents/provenance.hpp"
#include "verification/report/report_figures.hpp"
#include "verification/report/report_runs.hpp"
#include "verification/report/report_sections.hpp"

namespace rocksph {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The extra sections (the ensemble's, the gate's, ...): each figure copied into figures/ and hashed.
std::string extra_sections(const ReportInputs& in, const fs::path& out_dir, std::vector<HashedOutput>& outputs) {
  std::ostringstream md;
  for (std::size_t s = 0; s < in.extra.size(); ++s) {
    const ReportSection& sec = in.extra[s];
    md << "## " << sec.title << "\n\n" << sec.markdown << "\n\n";
    for (std::size_t k = 0; k < sec.figures.size(); ++k) {
      const fs::path& src = sec.figures[k];
      std::string name = "extra" + std::to_string(s + 1) + "_" + src.filename().string();
      fs::path dst = out_dir / "figures" / name;
      std::error_code ec;
      if (!(fs::exists(dst) && fs::equivalent(src, dst, ec))) write_file_atomic(dst, read_file(src, "figure"));
      outputs.push_back({"figures/" + name, sha256_file(dst)});
      md << "![" << sec.title << " " << k + 1 << "](figures/" << name << ")\n\n";
    }
  }
  return md.str();
}

// provenance.json: the run's provenance, every input and output with its SHA-256, the verdict.
json report_provenance(const ReportInputs& in, const std::vector<ReportRun>& runs, const std::vector<HashedOutput>& outputs,
                       const ReportVerdict& verdict) {
  json prov;
  prov["schema"] = "rocksph.report-provenance/1";
  prov["provenance"] = in.provenance;
  prov["inputs"] = json::array();
  for (const ReportRun& r : runs) {
    json e = {{"role", "result, " + r.label()}};
    if (!r.file.empty()) {
      e["path"] = r.file.string();
      e["sha256"] = sha256_file(r.file);
    } else {
      e["path"] = nullptr;
      e["sha256"] = sha256_hex(r.j->dump());
      e["note"] = "held in memory: SHA-256 of its compact JSON dump";
    }
    prov["inputs"].push_back(e);
  }
  for (const auto& p : in.input_files)
    prov["inputs"].push_back({{"role", "input"}, {"path", p.string()}, {"sha256", sha256_file(p)}});
  prov["outputs"] = json::array();
  for (const auto& o : outputs) prov["outputs"].push_back({{"path", o.path}, {"sha256", o.sha256}});
  prov["not_hashed"] = {
      {"provenance.json", "this file: it cannot hold its own hash"},
      {"report.html", "written after this file; the same content as report.md with the hashed PNGs embedded"}};
  prov["verdict"] = {{"pass", verdict.pass},
                     {"failures", verdict.failure_lines()},
                     {"verify_checks", in.verify.size()},
                     {"trend_checks", in.trends.size()},
                     {"golden_comparisons", in.golden.size()}};
  prov["golden"] = json::array();
  for (const auto& g : in.golden) prov["golden"].push_back(comparison_to_json(g));
  return prov;
}

}  // namespace

bool report_passes(const ReportInputs& in) { return report_verdict(in).pass; }

void write_report(const ReportInputs& in, const fs::path& out_dir) {
  const std::vector<ReportRun> runs = collect_runs(in);
  fs::create_directories(out_dir);
  const ReportVerdict verdict = report_verdict(in);

  // Scheme 4 when present (the paper's Fig. 4), else the highest scheme given.
  const ReportRun* sequence = runs.empty() ? nullptr : &runs.back();
  std::vector<Fig4Stage> stages;
  std::vector<HashedOutput> outputs;
  if (sequence) {
    stages = fig4_stages(*sequence);
    outputs = draw_report_figures(out_dir, runs, *sequence, stages);
  }

  std::string md = report_header(in, verdict.pass);
  md += table1_section(runs);
  if (sequence) md += figures_section(*sequence, stages);
  md += check_sections(in);
  md += extra_sections(in, out_dir, outputs);
  md += provenance_section(in.provenance);
  md += summary_section(in, verdict);

  write_file_atomic(out_dir / "report.md", md);
  outputs.push_back({"report.md", sha256_hex(md)});
  write_file_atomic(out_dir / "provenance.json", report_provenance(in, runs, outputs, verdict).dump(2) + "\n");
  write_file_atomic(out_dir / "report.html", html_page(in.title, md, out_dir));
}

}  // namespace rocksph
