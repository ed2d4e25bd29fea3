// Depth images: 16-bit PNG, PFM and NumPy .npy, by their magic bytes.
#include "core/cloud/depth_image.h"
#include "core/common/error.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    if (size >= 1 && data[0] == 0x89) {
      gengrasp::read_depth_png(gengrasp::fuzz::input_file(data, size, "in.png"));
    } else if (size >= 1 && data[0] == 'P') {
      gengrasp::read_depth_pfm(gengrasp::fuzz::input_file(data, size, "in.pfm"));
    } else {
      gengrasp::read_depth_npy(gengrasp::fuzz::input_file(data, size, "in.npy"));
    }
  } catch (const gengrasp::InputError&) {
  }
  return 0;
}
