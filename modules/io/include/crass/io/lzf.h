#pragma once

#include <cstddef>

namespace crass {

/// The outcome of lzfDecompress: the number of bytes written, or why the input is
/// not valid LZF (`error` is then a static string, else null).
struct LzfResult {
  std::size_t size = 0;
  const char* error = nullptr;
};

/// Decompresses an LZF stream (the format of liblzf, used by PCD binary_compressed)
/// into `out`, which has room for `capacity` bytes.
///
/// The stream is a sequence of chunks, each starting with a control byte c:
/// c < 32 is a literal run of c + 1 bytes that follow; otherwise it is a back
/// reference of length (c >> 5) + 2, where a length field of 7 is extended by the
/// next byte, followed by one byte that, with the low 5 bits of c, gives the
/// distance back minus one (up to 8192). References may overlap their output.
/// Never reads or writes out of bounds: truncated input, references before the start
/// and output beyond `capacity` are reported as errors.
LzfResult
lzfDecompress(const char* in, std::size_t in_size, char* out, std::size_t capacity);

} // namespace crass
