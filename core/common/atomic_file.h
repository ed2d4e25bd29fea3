// Atomic writes: write a temporary file beside the target, flush, rename.
// An interrupted save never leaves a half-written model or result.
#pragma once

#include <string>

namespace gengrasp {

// Writes `bytes` to `path` atomically. Throws InputError naming the path on failure.
void write_file_atomic(const std::string& path, const std::string& bytes);

// Reads a whole file; throws InputError naming the path when it cannot be read.
std::string read_file(const std::string& path);

// FNV-1a 64-bit hash of bytes, as 16 hex digits: content hashes in files.
std::string content_hash(const std::string& bytes);
std::string file_hash(const std::string& path);

}  // namespace gengrasp
