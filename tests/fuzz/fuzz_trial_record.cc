// TRIAL.json records (core/common/trial_record.h).
#include "core/common/error.h"
#include "core/common/trial_record.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    gengrasp::parse_trial_record(gengrasp::fuzz::text_of(data, size), "TRIAL.json", "/nonexistent");
  } catch (const gengrasp::InputError&) {
  }
  return 0;
}
