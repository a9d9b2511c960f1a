#pragma once
// The report's section on the alternative readings of what the paper leaves open (the README's
// "Why the final AE does not fall" study, issues 4 and 12). The study takes about a quarter of an
// hour, too long for `reproduce`; its committed result is read instead:
//   DIR/study.md     the table written by scripts/study_alternatives.sh (its first "# " line dropped)
//   DIR/findings.md  what the study shows, with its numbers (written by hand from study.md)
// DIR is alternatives/ of the reference folder by default. A missing file gives a section that says so.
#include <filesystem>

#include "verification/report/report.hpp"

namespace rocksph {

ReportSection alternatives_report_section(const std::filesystem::path& dir);
ReportSection alternatives_report_section();  // alternatives/ of the reference folder

}  // namespace rocksph
