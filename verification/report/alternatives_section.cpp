#include "verification/report/alternatives_section.hpp"

#include <fstream>
#include <sstream>
#include <string>

#include "verification/golden/golden.hpp"

namespace rocksph {

namespace {
bool read_text(const std::filesystem::path& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  out = s.str();
  return true;
}
}  // namespace

ReportSection alternatives_report_section(const std::filesystem::path& dir) {
  ReportSection sec;
  sec.title = "Alternative readings of the paper (committed study)";
  std::string study, findings;
  const bool have_study = read_text(dir / "study.md", study);
  const bool have_findings = read_text(dir / "findings.md", findings);
  std::string md =
      "The 8-seed ensemble (seeds 1-8, schemes 1-4) once per alternative reading of what the paper leaves "
      "open, each a `--config` file and none a default: `scripts/study_alternatives.sh`. It takes a quarter "
      "of an hour, so this section shows its committed result (`reference/alternatives/`), not a run of "
      "this report.\n\n";
  if (have_study) {
    // The study's own title line is this section's title.
    if (study.rfind("# ", 0) == 0) study = study.substr(study.find('\n') == std::string::npos ? study.size() : study.find('\n') + 1);
    while (!study.empty() && study.front() == '\n') study.erase(0, 1);
    md += study;
    if (!md.empty() && md.back() != '\n') md += '\n';
    md += '\n';
  } else {
    md += "No committed study result: " + (dir / "study.md").string() + " is missing.\n\n";
  }
  if (have_findings) md += findings;
  sec.markdown = md;
  return sec;
}

ReportSection alternatives_report_section() { return alternatives_report_section(reference_dir().path / "alternatives"); }

}  // namespace rocksph
