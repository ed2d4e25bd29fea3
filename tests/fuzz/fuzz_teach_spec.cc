// Teaching specs (hardware/teach/teach.h): the spec as `teach` and `teach --interactive` read
// it, and its postures for the bundled hand.
#include "core/common/error.h"
#include "core/hand/hand_model.h"
#include "fuzz_util.h"
#include "hardware/teach/teach.h"

#ifndef GENGRASP_FUZZ_HAND
#error "GENGRASP_FUZZ_HAND (the bundled hand's URDF) must be defined"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const gengrasp::HandModel hand = gengrasp::load_hand(GENGRASP_FUZZ_HAND);
  const std::string path = gengrasp::fuzz::input_file(data, size, "spec.json");
  try {
    const gengrasp::hardware::TeachSpec spec = gengrasp::hardware::read_teach_spec(path);
    Eigen::VectorXd q_open, q_closed;
    gengrasp::hardware::teach_postures(spec, hand, q_open, q_closed);
  } catch (const gengrasp::InputError&) {
  }
  return 0;
}
