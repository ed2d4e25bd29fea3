// Test sets (hardware/experiment/testset.h).
#include "core/common/error.h"
#include "fuzz_util.h"
#include "hardware/experiment/testset.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = gengrasp::fuzz::input_file(data, size, "testset.json");
  try {
    gengrasp::sim::load_testset(path);
  } catch (const gengrasp::InputError&) {
  }
  return 0;
}
