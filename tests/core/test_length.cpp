#include <crass/core/length.h>

#include <catch2/catch.hpp>

#include <string>

using crass::Length;
using crass::parseLength;

TEST_CASE("parseLength: cloud units and AMD multiples, with or without a space", "[length]")
{
  const auto amd = [](const std::string& text) {
    const auto l = parseLength(text);
    REQUIRE(l);
    CHECK(l->isAmd());
    return l->value;
  };
  const auto cloud = [](const std::string& text) {
    const auto l = parseLength(text);
    REQUIRE(l);
    CHECK_FALSE(l->isAmd());
    return l->value;
  };
  CHECK(amd("1.5 amd") == 1.5);
  CHECK(amd("1.5amd") == 1.5);
  CHECK(amd("3 AMD") == 3.0);
  CHECK(amd("2e1amd") == 20.0);
  CHECK(amd(" 4  amd ") == 4.0);
  CHECK(amd("-2amd") == -2.0); // the sign is the caller's to check
  CHECK(cloud("0.25") == 0.25);
  CHECK(cloud("7 ") == 7.0);
  CHECK(parseLength("12amd")->resolve(0.5) == 6.0);
}

TEST_CASE("parseLength refuses what is no length", "[length]")
{
  for (const char* text : {"", "amd", " amd", "x", "1.5 cm", "1.5 amd extra", "1.5 a md", "nan", "inf amd", "1,5"})
    CHECK_FALSE(parseLength(text));
}

TEST_CASE("splitQuantity: the number and the one word after it", "[length]")
{
  double x = 0.0;
  std::string unit;
  REQUIRE(crass::splitQuantity("0.5 pi", x, unit));
  CHECK(x == 0.5);
  CHECK(unit == "pi");
  REQUIRE(crass::splitQuantity("90deg", x, unit));
  CHECK(x == 90.0);
  CHECK(unit == "deg");
  REQUIRE(crass::splitQuantity("2", x, unit));
  CHECK(unit.empty());
  CHECK_FALSE(crass::splitQuantity("2 a b", x, unit));
  CHECK_FALSE(crass::splitQuantity("deg", x, unit));
}
