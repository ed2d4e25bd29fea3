// Point clouds: PCD (ascii, binary, binary_compressed) and PLY, by the first byte.
#include "core/cloud/cloud_io.h"
#include "core/common/error.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bool ply = size >= 3 && data[0] == 'p' && data[1] == 'l' && data[2] == 'y';
  const std::string path = gengrasp::fuzz::input_file(data, size, ply ? "in.ply" : "in.pcd");
  try {
    gengrasp::load_cloud(path);
  } catch (const gengrasp::InputError&) {
  }
  return 0;
}
