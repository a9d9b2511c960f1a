// libFuzzer target: the bytes are the stdin of `rocksph drop --batch`. They are split into lines as the
// command splits them, and every non-blank line goes through drop_batch_answer, the function the
// command answers each line with, and is written out as the command writes it. Bad input must come
// back as an error line: any exception escaping here is a finding (the command would stop answering).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include <nlohmann/json.hpp>

#include "verification/checks/drop_batch.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const char* p = reinterpret_cast<const char*>(data);
  const char* end = p + size;
  const rocksph::DropRecord defaults;
  long number = 0;
  bool any_bad = false;
  while (p < end) {
    const char* nl = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
    const std::string line(p, nl ? nl : end);
    p = nl ? nl + 1 : end;
    ++number;
    if (rocksph::drop_blank_line(line)) continue;
    const nlohmann::ordered_json out = rocksph::drop_batch_answer(line, defaults, number, any_bad);
    const std::string text = out.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    // Every answer is one line of JSON: an error line, or the map's nine keys.
    if (text.find('\n') != std::string::npos || (!out.contains("error") && out.size() != 9)) __builtin_trap();
  }
  return 0;
}
