// The grasp-model file: portable, versioned, checksummed, written atomically.
//
// Layout (all integers little-endian, fixed sizes; floats IEEE-754):
//   8 bytes  magic "GGMODEL\0"
//   u32      format version (kModelFormatVersion)
//   u64      payload size N
//   N bytes  payload (below)
//   u64      FNV-1a 64 checksum of the payload
// Payload: metadata JSON (str: variant, parameters, hand path and hash,
// demonstrations and their hashes, program version), then the link and dof
// names, contact models, prototypes, hand-configuration models and grasp-view
// pairs, each as a count followed by its items.
#pragma once

#include <string>

#include "core/learning/grasp_model.h"

namespace gengrasp {

constexpr std::uint32_t kModelFormatVersion = 1;

// Writes the model to `path` through a temporary file and a rename, so an
// interrupted save never leaves a broken model. Throws InputError.
void save_grasp_model(const std::string& path, const GraspModel& model);

// Reads and checks a model file: magic, version, size, checksum and every
// count and index. Throws InputError naming the file and what is wrong.
GraspModel load_grasp_model(const std::string& path);

// The metadata JSON of a model (what `gengrasp model info` prints).
nlohmann::json model_metadata(const GraspModel& model);

}  // namespace gengrasp
