#pragma once
// The solution-verification study as a library call: what the user asks (StudyRequest), its plan
// (elastic series over dx for each h/dx, with and without the gradient correction; failure ensembles
// per dx on a cohesion field of fixed cells), each elastic level measured or read back from its file
// (resumable), the failure runs (resumable), the check of the fixed-grid runs against the golden
// ensemble, and the document (rocksph.convergence/1, verification/convergence/convergence.hpp). The
// command (verification/cli/cmd_converge.cpp) adds its options and writes the document and report.
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "solver/params.hpp"
#include "verification/convergence/convergence.hpp"
#include "verification/documents/progress.hpp"
#include "verification/ensemble/ensemble_plan.hpp"

namespace rocksph {

struct StudyRequest {
  std::string out = "out/convergence";
  std::string dx = "2,1,0.5,0.25";   // mm, coarse to fine, halving
  std::string h_over_dx = "1.2,1.5,2";  // the first over dx, the others over other_dx
  std::string other_dx = "2,1,0.5";  // mm: the spacings of the other h/dx
  // The fixed-h path (issue 22): the failure runs again at a fixed smoothing length fixed_h (mm;
  // "0": not run) over fixed_h_dx, h/dx growing as dx halves (1.2, 2.4, 4.8 at the defaults). Elastic
  // series are not repeated there.
  std::string fixed_h = "2.4";
  std::string fixed_h_dx = "2,1,0.5";
  std::string schemes = "1,4", config;
  long seeds = 3;
  double cell_mm = 1.0;
  bool elastic_only = false, failure_only = false, no_run = false;
  int jobs = 2, threads = 0;
};

// Progress lines (may be empty).

// "2" for 2e-3 m: the spacing in mm as the study's folders and lines name it.
std::string mm(double dx);

struct ElasticPlan {
  ElasticSeries s;
  std::vector<RunParams> params;
};
struct StudyPlan {
  RunParams base;
  std::filesystem::path out;
  std::vector<ElasticPlan> series;
  std::size_t schemes = 0;                                // of the failure study
  std::vector<std::pair<double, EnsemblePlan>> failure;  // dx, its runs
  double fixed_h = 0;                                     // m; 0: no fixed-h path
  std::vector<std::pair<double, EnsemblePlan>> failure_fixed_h;
};

// 1. The plan; InputError naming the option (a list that does not halve, --seeds outside 2..64, an
// --out that cannot take a file, ...).
StudyPlan plan_study(const StudyRequest& request);

// 2. Each elastic level measured, or read back from DIR/elastic/<series>/dx<mm>.json when that file
// holds the same parameters (--no-run: only read back; a missing level is an InputError).
void measure_elastic(StudyPlan& plan, const StudyRequest& request, const Say& say);

// 3. The failure ensembles run (or resumed) into DIR/failure/dx<mm>, each run's values per scheme and
// dx; none when the plan has no failure ensembles. run_failure_fixed_h: the fixed-h path's, into
// DIR/failure-h<mm>/dx<mm>.
std::vector<FailureScheme> run_failure(const StudyPlan& plan, const StudyRequest& request, const nlohmann::json& provenance,
                                       const Say& say);
std::vector<FailureScheme> run_failure_fixed_h(const StudyPlan& plan, const StudyRequest& request,
                                               const nlohmann::json& provenance, const Say& say);

// The fixed-grid runs at the golden ensemble's dx against its fingerprints: {compared, identical}.
nlohmann::ordered_json golden_fingerprint_check(const StudyPlan& plan, const Say& say);

// 4. The document: settings, the elastic and failure studies, the golden check, the headline lines
// ("summary"), the cost, the provenance.
// The fixed-h path's failure study is written under "failure_fixed_h" only when it was planned.
nlohmann::ordered_json study_document(const StudyPlan& plan, const std::vector<FailureScheme>& failure,
                                      const nlohmann::ordered_json& golden_check, const StudyRequest& request,
                                      const nlohmann::json& provenance, double invocation_seconds,
                                      const std::vector<FailureScheme>& failure_fixed_h = {});

// 1-4 in one call.
nlohmann::ordered_json run_convergence_study(const StudyRequest& request, const Say& say);

}  // namespace rocksph
