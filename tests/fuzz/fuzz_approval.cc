// Approval records as the gate reads them (with a key of its own): GateRefusal is an InputError.
#include <unistd.h>

#include "core/common/error.h"
#include "fuzz_util.h"
#include "hardware/gate/approval.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string key = "/tmp/gengrasp_fuzz_" + std::to_string(::getpid()) + "_approval.key";
  static const bool made = (gengrasp::hardware::load_approval_key(key, true), true);
  (void)made;
  const std::string path = gengrasp::fuzz::input_file(data, size, "approval.json");
  try {
    gengrasp::hardware::read_approval(path, key);
  } catch (const gengrasp::InputError&) {
  }
  return 0;
}
