#include <crass/pipeline/errors.h>
#include <crass/pipeline/value.h>

#include <catch2/catch.hpp>

using crass::KeySpec;
using crass::KeyType;

namespace {
const crass::Where kAt{"t.yaml:1", crass::ConfigPlace{"t.yaml", 1, "", ""}};

crass::Value
parse(const std::string& yaml, KeyType type)
{
  const KeySpec spec{"k", type, "", ""};
  return crass::parseValue(YAML::Load(yaml), spec, kAt);
}
} // namespace

TEST_CASE("lengths are cloud units or amd multiples", "[value]")
{
  const auto cloud = parse("2.5", KeyType::Length);
  CHECK(!cloud.length.isAmd());
  CHECK(cloud.length.resolve(0.1) == Approx(2.5));
  const auto amd = parse("\"1.5 amd\"", KeyType::Length);
  CHECK(amd.length.isAmd());
  CHECK(amd.length.resolve(2.0) == Approx(3.0));
  CHECK_THROWS_WITH(parse("\"1.5 mm\"", KeyType::Length), Catch::Contains("bad unit 'mm'"));
  CHECK_THROWS_WITH(parse("-1", KeyType::Length), Catch::Contains("negative"));
  CHECK_THROWS_WITH(parse("[1, 2]", KeyType::Length), Catch::Contains("expected a length"));
  CHECK_THROWS_WITH(parse("abc", KeyType::Length), Catch::Contains("key 'k'"));
}

TEST_CASE("angles are radians, pi multiples or degrees", "[value]")
{
  CHECK(parse("1.5", KeyType::Angle).number == Approx(1.5));
  CHECK(parse("\"0.5 pi\"", KeyType::Angle).number == Approx(EIGEN_PI / 2));
  CHECK(parse("\"90 deg\"", KeyType::Angle).number == Approx(EIGEN_PI / 2));
  CHECK_THROWS_WITH(parse("\"2 grad\"", KeyType::Angle), Catch::Contains("bad unit 'grad'"));
}

TEST_CASE("degrees, integers, booleans and points", "[value]")
{
  CHECK(parse("3", KeyType::Degree).degree == std::array<int, 2>{{3, 3}});
  CHECK(parse("[2, 4]", KeyType::Degree).degree == std::array<int, 2>{{2, 4}});
  CHECK_THROWS(parse("7", KeyType::Degree));
  CHECK_THROWS(parse("[0, 2]", KeyType::Degree));
  CHECK_THROWS(parse("2.5", KeyType::Degree));
  CHECK(parse("12", KeyType::Integer).number == 12);
  CHECK_THROWS_WITH(parse("1.5", KeyType::Integer), Catch::Contains("whole number"));
  CHECK(parse("true", KeyType::Boolean).boolean);
  CHECK(!parse("no", KeyType::Boolean).boolean);
  CHECK_THROWS(parse("maybe", KeyType::Boolean));
  CHECK(parse("[1, 2, 3]", KeyType::Point).point == Eigen::Vector3d(1, 2, 3));
  CHECK_THROWS(parse("[1, 2]", KeyType::Point));
}

TEST_CASE("describeValue resolves lengths for a report", "[value]")
{
  CHECK(crass::describeValue(parse("\"2 amd\"", KeyType::Length), 0.5) == "1");
  CHECK(crass::describeValue(parse("[2, 3]", KeyType::Degree), 1.0) == "[2, 3]");
}

TEST_CASE("ranges are checked before any conversion; enums list their choices", "[value]")
{
  KeySpec count{"n", KeyType::Integer, "", ""};
  count.in(crass::Range::closed(1, 100));
  CHECK(crass::parseValue(YAML::Load("100"), count, kAt).number == 100);
  CHECK_THROWS_WITH(crass::parseValue(YAML::Load("1e300"), count, kAt),
                    "t.yaml:1: key 'n': '1e300' is out of range [1, 100]");
  CHECK_THROWS_WITH(crass::parseValue(YAML::Load("-1"), count, kAt), Catch::Contains("[1, 100]"));
  CHECK_THROWS_WITH(crass::parseValue(YAML::Load(".nan"), count, kAt), Catch::Contains("expected an"));

  KeySpec radius{"r", KeyType::Length, "", ""};
  radius.in(crass::Range::above(0, 20));
  CHECK_THROWS_WITH(crass::parseValue(YAML::Load("\"0 amd\""), radius, kAt),
                    Catch::Contains("'0 amd' is out of range (0, 20] amd"));
  CHECK_THROWS_WITH(crass::parseValue(YAML::Load("0"), radius, kAt), Catch::Contains("(0, 20] amd"));
  const crass::Value cloud = crass::parseValue(YAML::Load("50"), radius, kAt); // in cloud units
  CHECK_NOTHROW(crass::checkLength(cloud, radius, 10.0));                      // 5 amd
  CHECK_THROWS_WITH(crass::checkLength(cloud, radius, 1.0),
                    "t.yaml:1: key 'r': 50 (50 amd for this scan's AMD 1) is out of range (0, 20] amd");

  KeySpec method{"method", KeyType::Enum, "", ""};
  method.oneOf({"robust", "paper"});
  CHECK(crass::parseValue(YAML::Load("paper"), method, kAt).text == "paper");
  CHECK_THROWS_WITH(crass::parseValue(YAML::Load("papr"), method, kAt),
                    "t.yaml:1: key 'method': expected one of robust, paper, got 'papr'");
}

TEST_CASE("forEachKey refuses duplicate and non-scalar keys", "[value]")
{
  const auto visit = [](const std::string& yaml) {
    std::vector<std::string> keys;
    crass::forEachKey(YAML::Load(yaml), "t.yaml", "amd", "amd",
                      [&](const std::string& key, const YAML::Node&, const YAML::Node&, const crass::Where& at) {
                        CHECK((at.place.file == "t.yaml" && at.place.stage == "amd" && at.place.key.empty()));
                        keys.push_back(key + "@" + at.text + "@" + std::to_string(at.place.line));
                      });
    return keys;
  };
  CHECK(visit("a: 1\nb: 2\n") == std::vector<std::string>{"a@t.yaml:1: amd@1", "b@t.yaml:2: amd@2"});
  CHECK_THROWS_WITH(visit("a: 1\nb: 2\na: 3\n"), "t.yaml:3: amd: key 'a' given twice (first on line 1)");
  CHECK_THROWS_WITH(visit("[x]: 1\n"), "t.yaml:1: amd: a key must be a plain name, got a list");
}
