#include <crass/core/printable.h>

#include <cstdio>

namespace crass {

namespace {

/// Length of the valid UTF-8 sequence starting at `text[k]` (0: not valid), without
/// overlong forms, surrogates or code points above U+10FFFF.
std::size_t
utf8Length(std::string_view text, std::size_t k)
{
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(k);
  std::size_t n = 0;
  unsigned min = 0;
  unsigned code = 0;
  if (lead >= 0xC2 && lead <= 0xDF) {
    n = 2;
    min = 0x80;
    code = lead & 0x1Fu;
  }
  else if (lead >= 0xE0 && lead <= 0xEF) {
    n = 3;
    min = 0x800;
    code = lead & 0x0Fu;
  }
  else if (lead >= 0xF0 && lead <= 0xF4) {
    n = 4;
    min = 0x10000;
    code = lead & 0x07u;
  }
  else
    return 0;
  if (k + n > text.size())
    return 0;
  for (std::size_t i = 1; i < n; ++i) {
    if ((byte(k + i) & 0xC0u) != 0x80u)
      return 0;
    code = (code << 6) | (byte(k + i) & 0x3Fu);
  }
  if (code < min || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF))
    return 0;
  if (code >= 0x80 && code <= 0x9F) // C1 controls (CSI and friends)
    return 0;
  return n;
}

void
appendEscaped(std::string& out, unsigned char byte)
{
  char hex[5];
  std::snprintf(hex, sizeof hex, "\\x%02X", byte);
  out += hex;
}

} // namespace

std::string
printable(std::string_view text)
{
  std::string out;
  out.reserve(text.size());
  for (std::size_t k = 0; k < text.size();) {
    const auto byte = static_cast<unsigned char>(text[k]);
    if (byte >= 0x20 && byte < 0x7F) {
      out += text[k++];
      continue;
    }
    const std::size_t n = byte >= 0x80 ? utf8Length(text, k) : 0;
    if (n == 0) {
      appendEscaped(out, byte);
      ++k;
      continue;
    }
    out.append(text.substr(k, n));
    k += n;
  }
  return out;
}

} // namespace crass
