#include "core/cloud/lzf.h"

#include <algorithm>
#include <cstring>
#include <vector>

namespace gengrasp {
namespace {

constexpr std::size_t kMaxLiteral = 32;             // bytes in one literal run
constexpr std::size_t kMaxOffset = 8192;            // 13 bits + 1
constexpr std::size_t kMaxMatch = 7 + 255 + 2;      // longest back reference
constexpr int kHashBits = 14;

std::uint32_t hash3(const std::uint8_t* p) {
  const std::uint32_t v = (std::uint32_t(p[0]) << 16) | (std::uint32_t(p[1]) << 8) | p[2];
  return (v * 2654435761u) >> (32 - kHashBits);
}

void flush_literals(std::string& out, const std::uint8_t* start, std::size_t count) {
  while (count > 0) {
    const std::size_t n = count < kMaxLiteral ? count : kMaxLiteral;
    out.push_back(static_cast<char>(n - 1));
    out.append(reinterpret_cast<const char*>(start), n);
    start += n;
    count -= n;
  }
}

}  // namespace

std::string lzf_decompress(const std::uint8_t* in, std::size_t in_size, std::uint8_t* out,
                           std::size_t out_size) {
  std::size_t ip = 0, op = 0;
  while (ip < in_size) {
    const unsigned ctrl = in[ip++];
    if (ctrl < 32) {
      const std::size_t len = ctrl + 1;
      if (len > in_size - ip) return "literal run past the end of the compressed data";
      if (len > out_size - op) return "literal run past the end of the output";
      std::memcpy(out + op, in + ip, len);
      ip += len;
      op += len;
      continue;
    }
    std::size_t len = ctrl >> 5;
    if (len == 7) {
      if (ip >= in_size) return "back reference cut short";
      len += in[ip++];
    }
    if (ip >= in_size) return "back reference cut short";
    const std::size_t back = ((std::size_t(ctrl & 31) << 8) | in[ip++]) + 1;
    len += 2;
    if (back > op) return "back reference before the start of the output";
    if (len > out_size - op) return "back reference past the end of the output";
    const std::uint8_t* ref = out + op - back;
    for (std::size_t k = 0; k < len; ++k) out[op + k] = ref[k];  // may overlap
    op += len;
  }
  if (op != out_size)
    return "decompressed to " + std::to_string(op) + " bytes, expected " +
           std::to_string(out_size);
  return {};
}

std::string lzf_compress(const std::uint8_t* in, std::size_t in_size) {
  std::string out;
  out.reserve(in_size + in_size / 32 + 16);
  std::vector<std::int64_t> table(std::size_t(1) << kHashBits, -1);
  std::size_t lit_start = 0, ip = 0;
  while (ip + 2 < in_size) {
    const std::uint32_t h = hash3(in + ip);
    const std::int64_t cand = table[h];
    table[h] = static_cast<std::int64_t>(ip);
    if (cand >= 0 && ip - static_cast<std::size_t>(cand) <= kMaxOffset &&
        std::memcmp(in + cand, in + ip, 3) == 0) {
      const std::size_t ref = static_cast<std::size_t>(cand);
      std::size_t len = 3;
      const std::size_t max_len = std::min(kMaxMatch, in_size - ip);
      while (len < max_len && in[ref + len] == in[ip + len]) ++len;
      flush_literals(out, in + lit_start, ip - lit_start);
      const std::size_t back = ip - ref - 1;
      const std::size_t l = len - 2;
      if (l < 7) {
        out.push_back(static_cast<char>((l << 5) | (back >> 8)));
      } else {
        out.push_back(static_cast<char>((7u << 5) | (back >> 8)));
        out.push_back(static_cast<char>(l - 7));
      }
      out.push_back(static_cast<char>(back & 0xff));
      // Index the positions inside the match so later data can refer to them.
      for (std::size_t k = ip + 1; k < ip + len && k + 2 < in_size; ++k)
        table[hash3(in + k)] = static_cast<std::int64_t>(k);
      ip += len;
      lit_start = ip;
    } else {
      ++ip;
    }
  }
  flush_literals(out, in + lit_start, in_size - lit_start);
  return out;
}

}  // namespace gengrasp
