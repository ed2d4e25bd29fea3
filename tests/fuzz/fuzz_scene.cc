// Scenes (hardware/sim/objects/scene.h): parsed and bounded, not simulated.
#include "core/common/error.h"
#include "fuzz_util.h"
#include "hardware/sim/objects/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    gengrasp::sim::parse_scene(gengrasp::fuzz::text_of(data, size), "scene.json", "/nonexistent");
  } catch (const gengrasp::InputError&) {
  }
  return 0;
}
