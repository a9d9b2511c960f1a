// rocksph converge [--out DIR] [--dx 2,1,0.5,0.25] [--h-over-dx 1.2,1.5,2] [--other-h-spacings 2,1,0.5]
//                  [--schemes 1,4] [--seeds 3] [--cell 1] [--elastic-only | --failure-only]
//                  [--fixed-h MM [--fixed-h-spacings 2,1,0.5]]
//                  [--jobs J] [--threads T] [--config FILE] [--no-run]
// The solution-verification study (verification/convergence/study.hpp): its options, the study in
// one call, then DIR/convergence.json, DIR/convergence.md and its figures, and its headline lines.
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "verification/cli/command.hpp"
#include "verification/cli/run_options.hpp"
#include "verification/convergence/study.hpp"
#include "verification/documents/atomic_file.hpp"
#include "verification/report/convergence_report.hpp"

namespace rocksph::cli {
namespace {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

struct ConvergeOpts {
  StudyRequest study;
  std::optional<std::string> old_h_dx;
};

const Say say_converge = progress_to_stderr("converge");

// convergence.json, convergence.md and the figures.
void write_study(const fs::path& out, const ojson& doc) {
  write_file_atomic(out / "convergence.json", doc.dump(1) + "\n");
  const ReportSection sec = convergence_section(nlohmann::json::parse(doc.dump()), out / "figures");
  std::string md = "# " + sec.title + "\n\n" + sec.markdown;
  for (const auto& fig : sec.figures) md += "![" + fig.filename().string() + "](figures/" + fig.filename().string() + ")\n\n";
  write_file_atomic(out / "convergence.md", md);
  say_converge("wrote " + (out / "convergence.json").string() + " and " + (out / "convergence.md").string());
  for (const auto& line : doc["summary"]) std::cout << line.get<std::string>() << "\n";
}

int converge_command(const ConvergeOpts& o) {
  if (o.old_h_dx) throw InputError("--h-dx", "renamed: give --other-h-spacings (the spacings of the other h/dx)");
  write_study(o.study.out, run_convergence_study(o.study, say_converge));
  return 0;
}

const bool registered_converge = register_command(
    "converge", "Refine the lattice: elastic and failure quantities against dx and h/dx (solution verification)",
    [](CLI::App& sub) {
      auto opts = std::make_shared<ConvergeOpts>();
      StudyRequest* o = &opts->study;
      add_out_option(sub, o->out, "Study folder, resumable (default out/convergence)");
      sub.add_option("--dx", o->dx, "Lattice spacings in mm, coarse to fine, halving (default 2,1,0.5,0.25)")->type_name("LIST");
      sub.add_option("--h-over-dx", o->h_over_dx, "h/dx of the elastic series; the first over --dx, the others over "
                     "--other-h-spacings (default 1.2,1.5,2)")->type_name("LIST");
      sub.add_option("--other-h-spacings", o->other_dx, "Spacings in mm for the other h/dx (default 2,1,0.5)")->type_name("LIST");
      sub.add_option("--h-dx", opts->old_h_dx, "")->group("");  // the old name, refused with a pointer
      sub.add_option("--fixed-h", o->fixed_h, "The fixed-h path: the failure runs again at this smoothing length in mm, "
                     "h/dx growing as dx halves (default 2.4; 0: not run)")->type_name("MM");
      sub.add_option("--fixed-h-spacings", o->fixed_h_dx, "Spacings in mm of the fixed-h path (default 2,1,0.5)")->type_name("LIST");
      sub.add_option("--schemes", o->schemes, "Schemes of the failure study (default 1,4)")->type_name("LIST");
      add_seeds_option(sub, o->seeds, "Seeds 1..N per scheme and dx (default 3)");
      sub.add_option("--cell", o->cell_mm, "Side of the cohesion field's cells in mm (default 1: the paper's lattice)");
      sub.add_flag("--elastic-only", o->elastic_only, "Only the elastic series");
      sub.add_flag("--failure-only", o->failure_only, "Only the failure runs");
      add_jobs_option(sub, o->jobs, "Failure runs at a time, each single-threaded (default 2)");
      add_threads_option(sub, o->threads, "OpenMP threads of the elastic measurements (default all)");
      add_config_file_option(sub, o->config, "Base parameters over the defaults (the paper's)");
      add_no_run_flag(sub, o->no_run, "Use what DIR holds, run nothing");
      return std::function<int()>([opts] { return converge_command(*opts); });
    });

}  // namespace
}  // namespace rocksph::cli
