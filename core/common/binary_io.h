// Portable binary encoding: little-endian, fixed sizes, bounds-checked reads.
// Used by the model file (core/learning/model_io.h).
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "core/common/error.h"

namespace gengrasp {

class BinaryWriter {
 public:
  void u8(std::uint8_t v) { bytes_.push_back(static_cast<char>(v)); }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void f64(double v) {
    std::uint64_t b;
    std::memcpy(&b, &v, 8);
    u64(b);
  }
  void f32(float v) {
    std::uint32_t b;
    std::memcpy(&b, &v, 4);
    u32(b);
  }
  void str(const std::string& s) {
    u64(s.size());
    bytes_.append(s);
  }
  void raw(const std::string& s) { bytes_.append(s); }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

// Reads what BinaryWriter wrote; every read past the end throws InputError
// naming `source`, so a truncated or corrupted file never crashes.
class BinaryReader {
 public:
  BinaryReader(const std::string& bytes, std::string source, std::size_t begin = 0,
               std::size_t end = std::string::npos)
      : bytes_(bytes), source_(std::move(source)), pos_(begin),
        end_(end == std::string::npos ? bytes.size() : end) {}

  std::uint8_t u8() {
    need(1);
    return static_cast<std::uint8_t>(bytes_[pos_++]);
  }
  std::uint32_t u32() {
    need(4);
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= std::uint32_t(static_cast<std::uint8_t>(bytes_[pos_++])) << (8 * i);
    return v;
  }
  std::uint64_t u64() {
    need(8);
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= std::uint64_t(static_cast<std::uint8_t>(bytes_[pos_++])) << (8 * i);
    return v;
  }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  double f64() {
    const std::uint64_t b = u64();
    double v;
    std::memcpy(&v, &b, 8);
    return v;
  }
  float f32() {
    const std::uint32_t b = u32();
    float v;
    std::memcpy(&v, &b, 4);
    return v;
  }
  std::string str() {
    const std::uint64_t n = u64();
    need(n);
    std::string s = bytes_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  // A count of items of at least `min_item_bytes` each, checked against what is left.
  std::uint64_t count(std::size_t min_item_bytes, const char* what) {
    const std::uint64_t n = u64();
    if (min_item_bytes > 0 && n > (end_ - pos_) / min_item_bytes)
      throw InputError(source_, std::string("corrupt: ") + what + " count " + std::to_string(n) +
                                    " exceeds the file");
    return n;
  }
  std::size_t position() const { return pos_; }
  bool at_end() const { return pos_ == end_; }
  const std::string& source() const { return source_; }

 private:
  void need(std::uint64_t n) const {
    if (n > end_ - pos_) throw InputError(source_, "truncated or corrupt file (read past the end)");
  }
  const std::string& bytes_;
  std::string source_;
  std::size_t pos_, end_;
};

}  // namespace gengrasp
