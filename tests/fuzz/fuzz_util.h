// Shared by the libFuzzer targets (make fuzz): the input as a file the loaders read, and the
// rule every target follows: user input may only fail with InputError (exit 2, the file
// named). Any other exception escapes and libFuzzer reports it, as it reports crashes, hangs
// (-timeout) and allocations over -rss_limit_mb.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

namespace gengrasp::fuzz {

// Writes the input to a per-process file with the given name (the extension picks the reader).
inline std::string input_file(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const std::string path = "/tmp/gengrasp_fuzz_" + std::to_string(::getpid()) + "_" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace gengrasp::fuzz
