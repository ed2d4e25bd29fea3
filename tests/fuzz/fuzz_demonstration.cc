// demonstration.json (core/learning/demonstration.h).
#include "core/common/error.h"
#include "core/learning/demonstration.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = gengrasp::fuzz::input_file(data, size, "demonstration.json");
  try {
    gengrasp::load_demonstration(path);
  } catch (const gengrasp::InputError&) {
  }
  return 0;
}
