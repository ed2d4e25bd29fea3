// Model files (.ggm, core/learning/model_io.h). The checksum guards the body, so most mutations
// stop there; seeds from a real model reach the metadata and the densities' checks.
#include "core/common/error.h"
#include "core/learning/model_io.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = gengrasp::fuzz::input_file(data, size, "model.ggm");
  try {
    gengrasp::load_grasp_model(path);
  } catch (const gengrasp::InputError&) {
  }
  return 0;
}
