// GRASPS.json as the gate, the simulator and the pictures read it (core/inference/grasp_io.h):
// the file, a candidate, its motion for the bundled hand, every candidate with its reasons.
#include "core/common/error.h"
#include "fuzz_util.h"
#include "core/inference/grasp_io.h"
#include "hardware/gate/approval.h"
#include "hardware/motion/grasp.h"

#ifndef GENGRASP_FUZZ_HAND
#error "GENGRASP_FUZZ_HAND (the bundled hand's URDF) must be defined"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const gengrasp::HandModel hand = gengrasp::hardware::load_gate_hand(GENGRASP_FUZZ_HAND);
  const std::string path = gengrasp::fuzz::input_file(data, size, "GRASPS.json");
  try {
    const nlohmann::json g = gengrasp::read_grasps_file(path);
    for (int rank = 1; rank <= 2; ++rank) {
      const nlohmann::json content = gengrasp::motion::grasp_content(gengrasp::grasps_candidate(g, rank, path));
      gengrasp::motion::grasp_from_candidate(content, hand, path);
    }
    gengrasp::read_grasps(g, hand, path);
    gengrasp::table_plane_of(g, path);
  } catch (const gengrasp::InputError&) {
  }
  return 0;
}
