// The bridge protocol's lines (hardware/bridge/protocol.h): a controller's replies as the client
// checks them, and the client's requests as a controller checks them.
#include "core/common/error.h"
#include "core/common/json_input.h"
#include "fuzz_util.h"
#include "hardware/bridge/protocol.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const nlohmann::json j = gengrasp::parse_json_input(gengrasp::fuzz::text_of(data, size), "bridge reply");
    gengrasp::hardware::check_hello_reply(j);
    gengrasp::hardware::check_reply(j, "0123456789abcdef");
    gengrasp::hardware::check_hello_request(j);
    gengrasp::hardware::check_execute_request(j);
  } catch (const gengrasp::InputError&) {
  }
  return 0;
}
