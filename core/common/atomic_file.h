// Atomic writes: write a temporary file beside the target, flush, rename.
// An interrupted save never leaves a half-written model or result.
#pragma once

#include <functional>
#include <string>

namespace gengrasp {

// Writes `bytes` to `path` atomically. Throws InputError naming the path on failure.
// Temporary files of earlier saves of `path` whose process is gone (killed mid-save) are removed.
void write_file_atomic(const std::string& path, const std::string& bytes);
// The same, calling `before_visible` once the bytes are on disk and before `path` shows them
// (the approval's audit line: an approval is never visible without it). If it throws, nothing
// is written.
void write_file_atomic(const std::string& path, const std::string& bytes, const std::function<void()>& before_visible);

// Reads a whole file; throws InputError naming the path when it cannot be read.
std::string read_file(const std::string& path);

// FNV-1a 64-bit hash of bytes, as 16 hex digits: content hashes in files.
std::string content_hash(const std::string& bytes);
std::string file_hash(const std::string& path);

}  // namespace gengrasp
