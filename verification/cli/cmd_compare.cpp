// rocksph compare RESULT.json GOLDEN.json [--tolerances FILE]: a run against its blessed golden.
// Exit 0: every metric within tolerance; 1: moved beyond tolerance; 2: bad input (one line naming
// the file and the field).
#include <iostream>
#include <string>

#include "verification/cli/command.hpp"
#include "verification/golden/golden.hpp"

namespace rocksph::cli {
namespace {

const bool registered_compare = register_command(
    "compare", "Compare a result.json with a golden under the reviewed tolerances (exit 0 pass, 1 moved, 2 bad input)",
    [](CLI::App& sub) -> std::function<int()> {
      auto result = std::make_shared<std::string>();
      add_reference_option(sub);
      auto golden = std::make_shared<std::string>();
      auto tolerances = std::make_shared<std::string>();
      sub.add_option("result", *result, "result.json of a run (schema rocksph.result/1)")->required();
      sub.add_option("golden", *golden, "golden file (schema rocksph.golden/1), e.g. reference/golden/scheme1.json")
          ->required();
      sub.add_option("--tolerances", *tolerances,
                     "tolerance rules (default: tolerances.json of the reference folder, see --reference)");
      return [=]() {
        std::string tol_path = tolerances->empty() ? default_tolerances_path().string() : *tolerances;
        nlohmann::json r = load_checked_json(*result, validate_result_json);
        nlohmann::json g = load_checked_json(*golden, validate_golden_json);
        nlohmann::json t = load_checked_json(tol_path, validate_tolerances_json);
        GoldenComparison c = compare_to_golden(r, g, t);
        c.label = *result + " vs " + *golden;
        std::cout << format_comparison(c) << std::flush;
        return c.pass ? 0 : 1;
      };
    });

}  // namespace
}  // namespace rocksph::cli
