// libFuzzer target: the bytes are a tolerances.json. They are parsed as load_json_file parses the
// file, checked by validate_tolerances_json (what bless and compare check) and, when valid, applied
// by compare_to_golden to the fixed result and golden (what compare and reproduce do). Bad input must
// be an InputError naming its field; anything else escaping is a finding.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fixtures.hpp"
#include "verification/documents/config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rocksph;
  const fuzz::Fixtures& fx = fuzz::fixtures();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::string path = "fuzz/tolerances.json";
  nlohmann::json t;
  try {
    t = parse_json(text, path, "in " + path, path + ": ");  // as load_json_file(path)
    validate_tolerances_json(t);
  } catch (const InputError&) {
    return 0;
  }
  try {
    fuzz::render(compare_to_golden(fx.result, fx.golden, t));
  } catch (const InputError&) {
  }
  return 0;
}
