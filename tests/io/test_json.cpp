#include <crass/io/json.h>

#include <Eigen/Core>

#include <yaml-cpp/yaml.h>

#include <catch2/catch.hpp>

#include <limits>

TEST_CASE("json documents serialise in order and parse back", "[json]")
{
  crass::Json doc = crass::Json::object();
  doc.set("name", crass::Json::string("a \"quoted\"\nline\\"));
  doc.set("count", crass::Json::number(3));
  doc.set("nan", crass::Json::number(std::numeric_limits<double>::quiet_NaN()));
  crass::Json list = crass::Json::array();
  list.push(crass::Json::number(1.5));
  list.push(crass::Json::boolean(true));
  doc.set("list", list);
  doc.set("count", crass::Json::number(4)); // replaces, keeps the position
  const std::string text = doc.dump();
  CHECK(text.find("\"name\"") < text.find("\"count\""));
  const YAML::Node back = YAML::Load(text);
  CHECK(back["name"].as<std::string>() == "a \"quoted\"\nline\\");
  CHECK(back["count"].as<int>() == 4);
  CHECK(back["nan"].IsNull());
  CHECK(back["list"][0].as<double>() == 1.5);
  CHECK(back["list"][1].as<bool>());
  CHECK(doc.at("missing").kind() == crass::Json::Kind::Null);
}

TEST_CASE("Json::numbers makes an array of any vector of numbers", "[json]")
{
  CHECK(crass::Json::numbers(std::vector<double>{1.5, -2.0}).dump() == "[1.5, -2]\n");
  CHECK(crass::Json::numbers(Eigen::Vector3d(0.25, 0.0, 3.0)).dump() == "[0.25, 0, 3]\n");
  CHECK(crass::Json::numbers(std::vector<double>{}).items().empty());
}
