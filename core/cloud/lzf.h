// LZF compression, the codec of PCD's DATA binary_compressed.
//
// Format (Lehmann's LZF, as used by PCL): a sequence of runs, each starting
// with a control byte c.
//   c < 32:  a literal run of c + 1 bytes follows.
//   c >= 32: a back reference. len = c >> 5; when len == 7 one more byte is
//            added to len. The next byte is the low byte of the offset, whose
//            high 5 bits are c & 31. Copy len + 2 bytes starting
//            offset + 1 bytes before the current output position (the copy
//            may overlap its own output).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace gengrasp {

// Decompresses `in` into exactly `out_size` bytes at `out`. Returns an empty
// string on success, otherwise what is wrong (the input is corrupt or does not
// fill the output exactly). Never reads or writes out of bounds.
std::string lzf_decompress(const std::uint8_t* in, std::size_t in_size, std::uint8_t* out,
                           std::size_t out_size);

// Compresses `in`; the result decompresses with lzf_decompress to `in`.
// Incompressible input grows by at most 1 byte in 32 (+1).
std::string lzf_compress(const std::uint8_t* in, std::size_t in_size);

}  // namespace gengrasp
