// libFuzzer target: the bytes are a document the gate reads back: the margins (gate.json,
// "rocksph.gate/1") or a golden ensemble ("rocksph.golden_ensemble/1", also the form of each part of
// the calibration pool's archive). They are parsed as read_json_file parses a file, then read as gate
// and gate-calibrate read them: the margins checked against the fixed golden ensemble
// (reference/golden/ensemble.json), a golden ensemble against the fixed margins (reference/gate.json)
// and written back. Bad input must be an InputError naming its field. A nlohmann::json exception is a
// finding too: the readers check every field they take, and read_document's message (the file, not the
// field) is only the backstop.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "verification/documents/json.hpp"
#include "verification/ensemble/golden_ensemble.hpp"
#include "verification/gate/gate.hpp"

namespace {

struct GateFixtures {
  rocksph::GateSettings margins;
  rocksph::GoldenEnsemble golden;
};

const GateFixtures& gate_fixtures() {
  static const GateFixtures f = [] {
    GateFixtures x;
    try {
      const std::string reference = std::string(ROCKSPH_SOURCE_DIR) + "/reference/";
      x.margins = rocksph::gate_settings_from_json(rocksph::read_json_file(reference + "gate.json", "margins"));
      x.golden = rocksph::golden_ensemble_from_json(rocksph::read_json_file(reference + "golden/ensemble.json", "golden"));
      rocksph::check_margins_against_golden(x.margins, x.golden);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "fuzz fixtures: %s\n", e.what());
      std::abort();
    }
    return x;
  }();
  return f;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rocksph;
  const GateFixtures& fx = gate_fixtures();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::string path = "fuzz/gate_document.json";
  try {
    const nlohmann::json j = parse_json(text, path, "in " + path, path + ": ");  // as read_json_file(path)
    if (j.is_object() && j.contains("schema") && j["schema"] == gate_settings_schema) {
      check_margins_against_golden(gate_settings_from_json(j), fx.golden);
    } else {
      const GoldenEnsemble g = golden_ensemble_from_json(j);
      check_margins_against_golden(fx.margins, g);
      volatile std::size_t n = golden_ensemble_json(g).dump().size();
      (void)n;
    }
  } catch (const InputError&) {
  }
  return 0;
}
