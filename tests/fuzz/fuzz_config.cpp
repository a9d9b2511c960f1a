// libFuzzer target: the bytes are a --config file. They are parsed as read_json_file parses a file
// (parse_json under the depth, duplicate-key and NUL limits) and read by params_from_json, which
// validate()s the parameters: exactly what `rocksph run --config` does before it computes. Bad input
// must be an InputError naming its field; anything else escaping is a finding. A config that is
// accepted must survive the round trip every result.json relies on: params_to_json, its text,
// parsed and read again, gives the same parameters.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "solver/params.hpp"
#include "verification/documents/config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  rocksph::RunParams p;
  try {
    p = rocksph::params_from_json(rocksph::parse_json(text, "config", "in fuzz.json"));
  } catch (const rocksph::InputError&) {
    return 0;
  }
  const std::string again = rocksph::params_to_json(p).dump();
  if (!rocksph::params_equal(p, rocksph::params_from_json(rocksph::parse_json(again, "config")))) __builtin_trap();
  return 0;
}
