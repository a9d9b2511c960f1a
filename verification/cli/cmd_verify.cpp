// rocksph verify: run the verification checks, print a table, optionally write them as JSON.
// Exit 0 when every check passes, 1 otherwise. What runs is verification_suite
// (verification/checks/check_suite.hpp); a new suite adds its option here and its block there.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "verification/checks/check_suite.hpp"
#include "verification/cli/command.hpp"
#include "verification/cli/run_options.hpp"
#include "verification/documents/atomic_file.hpp"
#include "verification/documents/result_io.hpp"
#include "verification/report/check_report.hpp"

namespace {

struct VerifyOpts {
  std::string json_path;  // empty: no JSON file
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool analytic_only = false;
  std::vector<std::string> trends;  // result.json files (or folders holding one) of the schemes
};

// A result given as its file or as the run folder that holds it.
nlohmann::json load_result(const std::string& path) {
  std::filesystem::path p(path);
  if (std::filesystem::is_directory(p)) p /= "result.json";
  return rocksph::read_result(p);
}

int run_verify(const VerifyOpts& o) {
  if (o.threads < 1) throw rocksph::InputError("threads", "must be >= 1");
  std::vector<nlohmann::json> results;
  for (const auto& path : o.trends) results.push_back(load_result(path));
  const std::vector<rocksph::Check> checks = rocksph::verification_suite(results, o.analytic_only, o.threads);
  std::cout << rocksph::format_check_table(checks);
  if (!o.trends.empty()) {  // the trend and sanity checks carry the measured numbers beside the paper's
    std::cout << "\nnotes:\n";
    for (const auto& c : checks)
      if (c.name.rfind("trend.", 0) == 0 || c.name.rfind("m", 0) == 0) std::cout << "  " << c.name << ": " << c.note << "\n";
  }
  std::cout << std::flush;
  if (!o.json_path.empty())
    rocksph::write_file_atomic(o.json_path, rocksph::checks_to_json(checks).dump(2) + "\n");
  return rocksph::all_pass(checks) ? 0 : 1;
}

const bool registered_verify = rocksph::cli::register_command(
    "verify", "Run the verification checks (analytic stress-drop cases, elastic wave and modulus checks)",
    [](CLI::App& sub) {
      auto opts = std::make_shared<VerifyOpts>();
      rocksph::cli::add_reference_option(sub);
      sub.add_option("--json", opts->json_path, "Also write the checks as JSON to FILE (atomically)")
          ->type_name("FILE");
      rocksph::add_threads_option(sub, opts->threads, "Threads for the SPH runs of the elastic checks")
          ->capture_default_str();
      sub.add_flag("--analytic-only", opts->analytic_only, "Run only the analytic (hand-derived) checks");
      sub.add_option("--trends", opts->trends,
                     "Check the paper's trends (and each run's sanity) on these scheme results: result.json "
                     "files or run folders; the elastic checks are then skipped")
          ->type_name("RESULT...")
          ->expected(1, -1);
      return std::function<int()>([opts] { return run_verify(*opts); });
    });

}  // namespace
