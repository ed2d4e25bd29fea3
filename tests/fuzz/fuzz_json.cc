// The bounded JSON reader every file and peer goes through (core/common/json_input.h).
#include "core/common/error.h"
#include "core/common/json_input.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const nlohmann::json j = gengrasp::parse_json_input(gengrasp::fuzz::text_of(data, size), "fuzz");
    (void)j.dump();  // copies and dumps recurse: bounded nesting keeps them on the stack
  } catch (const gengrasp::InputError&) {
  }
  return 0;
}
