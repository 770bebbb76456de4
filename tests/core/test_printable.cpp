#include <crass/core/printable.h>

#include <catch2/catch.hpp>

TEST_CASE("printable escapes control bytes and invalid UTF-8, keeps the rest", "[printable]")
{
  CHECK(crass::printable("plain text: a/b.yaml") == "plain text: a/b.yaml");
  CHECK(crass::printable("deg\x1b[31mree") == "deg\\x1B[31mree");
  CHECK(crass::printable(std::string("a\0b\nc\r\t\x7f", 8)) == "a\\x00b\\x0Ac\\x0D\\x09\\x7F");
  CHECK(crass::printable("caf\xc3\xa9 \xe2\x82\xac") == "caf\xc3\xa9 \xe2\x82\xac"); // é €
  CHECK(crass::printable("\xc2\x9b"
                         "2J") == "\\xC2\\x9B2J");              // C1 CSI
  CHECK(crass::printable("\xff\xc3") == "\\xFF\\xC3");          // invalid, truncated
  CHECK(crass::printable("\xc0\xaf") == "\\xC0\\xAF");          // overlong '/'
  CHECK(crass::printable("\xed\xa0\x80") == "\\xED\\xA0\\x80"); // surrogate
  const std::string once = crass::printable("x\x1b y\\z");
  CHECK(crass::printable(once) == once);
}
