// Hand models from URDF (collision geometry only: meshes named by the input are not read).
#include "core/common/error.h"
#include "core/hand/hand_model.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = gengrasp::fuzz::input_file(data, size, "hand.urdf");
  try {
    gengrasp::HandLoadOptions o;
    o.load_visual_meshes = false;
    gengrasp::load_hand(path, o);
  } catch (const gengrasp::InputError&) {
  }
  return 0;
}
