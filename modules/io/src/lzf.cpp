#include <crass/io/lzf.h>

#include <cstring>

namespace crass {

LzfResult
lzfDecompress(const char* in, std::size_t in_size, char* out, std::size_t capacity)
{
  const auto* input = reinterpret_cast<const unsigned char*>(in);
  std::size_t ip = 0;
  std::size_t op = 0;
  while (ip < in_size) {
    const unsigned control = input[ip++];
    if (control < 32) {
      const std::size_t length = control + 1;
      if (length > in_size - ip)
        return {op, "literal run past the end of the input"};
      if (length > capacity - op)
        return {op, "output larger than expected"};
      std::memcpy(out + op, in + ip, length);
      ip += length;
      op += length;
      continue;
    }
    std::size_t length = control >> 5;
    if (length == 7) {
      if (ip >= in_size)
        return {op, "back reference past the end of the input"};
      length += input[ip++];
    }
    length += 2;
    if (ip >= in_size)
      return {op, "back reference past the end of the input"};
    const std::size_t distance = ((static_cast<std::size_t>(control & 0x1f) << 8) | input[ip++]) + 1;
    if (distance > op)
      return {op, "back reference before the start of the output"};
    if (length > capacity - op)
      return {op, "output larger than expected"};
    // Byte by byte: a reference may overlap the bytes it produces (a run).
    const char* from = out + op - distance;
    for (std::size_t k = 0; k < length; ++k)
      out[op + k] = from[k];
    op += length;
  }
  return {op, nullptr};
}

} // namespace crass
