// GRASPS.json as the pictures and `view candidates` read it (render/builders/candidates_builder.h):
// the candidates for the bundled hand, with their reasons (the breakdown) and table.
#include <nlohmann/json.hpp>

#include "core/common/error.h"
#include "core/common/json_input.h"
#include "core/hand/hand_model.h"
#include "fuzz_util.h"
#include "render/builders/candidates_builder.h"

#ifndef GENGRASP_FUZZ_HAND
#error "GENGRASP_FUZZ_HAND (the bundled hand's URDF) must be defined"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const gengrasp::HandModel hand = gengrasp::load_hand(GENGRASP_FUZZ_HAND);
  try {
    const nlohmann::json j = gengrasp::parse_json_input(gengrasp::fuzz::text_of(data, size), "GRASPS.json");
    gengrasp::render::parse_candidates(j, hand, "GRASPS.json");
  } catch (const gengrasp::InputError&) {
  }
  return 0;
}
