// libFuzzer target: the bytes are a result.json or a golden file. They go through every reader the
// command line has for them: read_result's checks (ensemble, gate, verify --trends, bless), make_golden
// (bless) and the comparison of the result with its own golden, and compare's: load_json_file's parse,
// then compare_to_golden, which validates the result or the golden and compares it with the fixed
// golden or result. Two documents separated by an ASCII record separator (0x1e) are a result and a
// golden compared with each other. Bad input must be an InputError naming its field; anything else
// escaping is a finding.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fixtures.hpp"
#include "verification/documents/config.hpp"
#include "verification/documents/result_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rocksph;
  const fuzz::Fixtures& fx = fuzz::fixtures();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::string path = "fuzz/result.json";
  if (const auto rs = text.find('\x1e'); rs != std::string_view::npos) {
    // A JSON text sequence (RFC 7464's record separator) of a result and a golden: compare with both
    // sides from the input, as compare does with two files nobody checked.
    try {
      const nlohmann::json r = parse_json(text.substr(0, rs), path, "in " + path, path + ": ");
      const nlohmann::json g = parse_json(text.substr(rs + 1), "fuzz/golden.json", "in fuzz/golden.json", "fuzz/golden.json: ");
      fuzz::render(compare_to_golden(r, g, fx.tolerances));
    } catch (const InputError&) {
    }
    return 0;
  }
  try {
    const nlohmann::json r = parse_result(text, path);
    // bless: the golden of the run, for the scheme its Weibull shape belongs to (the others refuse it);
    // then compare with both sides from the input, as compare does with a result and its golden.
    for (int scheme = 1; scheme <= 4; ++scheme) {
      try {
        fuzz::render(compare_to_golden(r, make_golden(r, scheme, "fuzz"), fx.tolerances));
      } catch (const InputError&) {
      }
    }
  } catch (const InputError&) {
  }
  nlohmann::json j;
  try {
    j = parse_json(text, path, "in " + path, path + ": ");  // as load_json_file(path)
  } catch (const InputError&) {
    return 0;
  }
  try {
    fuzz::render(compare_to_golden(j, fx.golden, fx.tolerances));
  } catch (const InputError&) {
  }
  try {
    fuzz::render(compare_to_golden(fx.result, j, fx.tolerances));
  } catch (const InputError&) {
  }
  return 0;
}
