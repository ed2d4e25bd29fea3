// Model files (.ggm, core/learning/model_io.h). The input is the payload: the target wraps it in
// the header and the checksum a real file has, so mutations reach the metadata, the contact
// models and the densities' own checks instead of stopping at the checksum. Seeds: the start of
// a trained model's payload (run_fuzz.sh).
#include <string>

#include "core/common/error.h"
#include "core/learning/model_io.h"
#include "fuzz_util.h"

namespace {

void put(std::string& s, std::uint64_t v, int bytes) {
  for (int k = 0; k < bytes; ++k) s.push_back(static_cast<char>((v >> (8 * k)) & 0xff));  // little-endian
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string file("GGMODEL\0", 8);
  put(file, gengrasp::kModelFormatVersion, 4);
  put(file, size, 8);
  file.append(reinterpret_cast<const char*>(data), size);
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a 64 of the payload, as model_io writes it
  for (std::size_t i = 0; i < size; ++i) h = (h ^ data[i]) * 0x100000001b3ULL;
  put(file, h, 8);
  const std::string path = gengrasp::fuzz::input_file(reinterpret_cast<const std::uint8_t*>(file.data()), file.size(),
                                                      "model.ggm");
  try {
    gengrasp::load_grasp_model(path);
  } catch (const gengrasp::InputError&) {
  }
  return 0;
}
