#pragma once
// The fixed documents the result and tolerance targets compare against: a small run's result.json, the
// golden made from it (tests/fuzz/corpus/result/) and the reviewed tolerance rules (reference/).
#include <cstdio>
#include <cstdlib>
#include <string>

#include <nlohmann/json.hpp>

#include "solver/params.hpp"
#include "verification/golden/golden.hpp"

namespace rocksph::fuzz {

struct Fixtures {
  nlohmann::json result, golden, tolerances;
};

inline const Fixtures& fixtures() {
  static const Fixtures f = [] {
    Fixtures x;
    try {
      x.result = load_json_file(std::string(ROCKSPH_FUZZ_DIR) + "/corpus/result/small_result.json");
      x.golden = load_json_file(std::string(ROCKSPH_FUZZ_DIR) + "/corpus/result/small_golden.json");
      x.tolerances = load_json_file(std::string(ROCKSPH_SOURCE_DIR) + "/reference/tolerances.json");
      // They must compare cleanly, or the targets would stop at the first error and fuzz nothing.
      if (!compare_to_golden(x.result, x.golden, x.tolerances).pass) throw InputError("fixtures", "do not pass");
    } catch (const InputError& e) {
      std::fprintf(stderr, "fuzz fixtures: %s\n", e.what());
      std::abort();
    }
    return x;
  }();
  return f;
}

// Everything a comparison is turned into: the table, the JSON form and its text.
inline void render(const GoldenComparison& c) {
  volatile std::size_t n = format_comparison(c).size();
  n = n + comparison_to_json(c).dump().size();
  (void)n;
}

}  // namespace rocksph::fuzz
