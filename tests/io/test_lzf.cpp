#include "fixtures.h"

#include <crass/io/lzf.h>

using namespace test_io;

namespace {

std::string
decompress(const std::string& in, std::size_t capacity, std::string* error = nullptr)
{
  std::string out(capacity, '\0');
  const crass::LzfResult result = crass::lzfDecompress(in.data(), in.size(), out.data(), out.size());
  if (error)
    *error = result.error ? result.error : "";
  else
    REQUIRE(result.error == nullptr);
  out.resize(result.size);
  return out;
}

} // namespace

TEST_CASE("LZF literal runs", "[lzf]")
{
  CHECK(decompress(std::string("\x02"
                               "abc",
                               4),
                   3) == "abc");
  CHECK(decompress(std::string(), 0).empty());
  // The longest literal run is 32 bytes.
  const std::string run(32, 'q');
  CHECK(decompress(std::string(1, '\x1f') + run, 32) == run);
}

TEST_CASE("LZF back references, overlapping and extended", "[lzf]")
{
  // "ab", then a reference of length 3 + 2 = 5, distance 2: "ababa" overlaps itself.
  CHECK(decompress(std::string("\x01"
                               "ab"
                               "\x60\x01",
                               5),
                   7) == "abababa");
  // Length 7 + 10 + 2 = 19 at distance 1: a run of one byte.
  CHECK(decompress(std::string("\x00"
                               "z"
                               "\xe0\x0a\x00",
                               5),
                   20) == std::string(20, 'z'));
  // A distance that needs the high bits of the control byte (300 = 0x12c).
  std::string text(300, '.');
  for (std::size_t i = 0; i < text.size(); ++i)
    text[i] = char('a' + i % 23 + (i / 23) % 3);
  std::string in;
  for (std::size_t k = 0; k < 300; k += 30)
    in += char(29) + text.substr(k, 30);
  const std::size_t offset = 300 - 1;
  in += char((1 << 5) | (offset >> 8));
  in += char(offset & 0xff);
  CHECK(decompress(in, 303) == text + text.substr(0, 3));
}

TEST_CASE("LZF round-trips the test compressor", "[lzf]")
{
  std::string data;
  for (int i = 0; i < 5000; ++i)
    data += char((i * i) % 7 + (i % 100 < 50 ? 'a' : 'A'));
  const std::string packed = lzfCompress(data);
  CHECK(packed.size() < data.size() / 2);
  CHECK(decompress(packed, data.size()) == data);
}

TEST_CASE("LZF rejects bad input without reading or writing out of bounds", "[lzf]")
{
  std::string error;
  decompress(std::string("\x05"
                         "ab",
                         3),
             10, &error);
  CHECK_THAT(error, Catch::Contains("literal run"));
  decompress(std::string("\x01"
                         "ab"
                         "\x60",
                         4),
             10, &error);
  CHECK_THAT(error, Catch::Contains("end of the input"));
  decompress(std::string("\x01"
                         "ab"
                         "\xe0",
                         4),
             10, &error);
  CHECK_THAT(error, Catch::Contains("end of the input"));
  decompress(std::string("\x01"
                         "ab"
                         "\x20\x05",
                         5),
             10, &error);
  CHECK_THAT(error, Catch::Contains("before the start"));
  decompress(std::string("\x01"
                         "ab"
                         "\x60\x01",
                         5),
             4, &error);
  CHECK_THAT(error, Catch::Contains("larger than expected"));
  decompress(std::string("\x02"
                         "abc",
                         4),
             2, &error);
  CHECK_THAT(error, Catch::Contains("larger than expected"));
}
