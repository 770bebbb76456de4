// The parameter tables are the one source of every key's default, range and doc: the
// library structs, config/default.yaml and docs/parameters.md are checked against them.

#include <crass/pipeline/cavity_override.h>
#include <crass/pipeline/config.h>
#include <crass/pipeline/parameter_docs.h>
#include <crass/pipeline/stage_registry.h>

#include <catch2/catch.hpp>

#include <fstream>
#include <iterator>

using crass::KeySpec;
using crass::KeyType;
using crass::Value;

namespace {

struct Section {
  std::string name;
  std::vector<KeySpec> keys;
};

std::vector<Section>
everySection()
{
  std::vector<Section> out{{"amd", crass::amdKeys()},
                           {"outputs", crass::outputKeys()},
                           {"cavities (overrides)", crass::cavityOverrideKeys()},
                           {"cavities (selectors)", crass::cavitySelectorKeys()}};
  for (const crass::StageInfo& s : crass::builtinStages())
    out.push_back({s.name, s.keys});
  return out;
}

bool
close(double a, double b)
{
  return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b));
}

bool
sameValue(const Value& a, const Value& b)
{
  if (a.type != b.type)
    return false;
  switch (a.type) {
  case KeyType::Length: return a.length.isAmd() == b.length.isAmd() && close(a.length.value, b.length.value);
  case KeyType::Angle:
  case KeyType::Number:
  case KeyType::Integer: return close(a.number, b.number);
  case KeyType::Boolean: return a.boolean == b.boolean;
  case KeyType::Degree: return a.degree == b.degree;
  case KeyType::Text:
  case KeyType::Enum: return a.text == b.text;
  case KeyType::Point: return a.point == b.point;
  }
  return false;
}

bool
numeric(KeyType type)
{
  return type == KeyType::Length || type == KeyType::Angle || type == KeyType::Integer || type == KeyType::Number ||
         type == KeyType::Point;
}

} // namespace

TEST_CASE("every key has a doc, every numeric key a range, every default is valid", "[parameter_table]")
{
  std::size_t keys = 0;
  for (const Section& section : everySection())
    for (const KeySpec& k : section.keys) {
      INFO(section.name << "." << k.name);
      ++keys;
      CHECK(!k.doc.empty());
      CHECK(k.doc.find('\n') == std::string::npos);
      CHECK(numeric(k.type) == k.range.has_value());
      CHECK((k.type == KeyType::Enum) == !k.choices.empty());
      if (k.range)
        CHECK(k.range->min < k.range->max);
      CHECK_NOTHROW(crass::defaultValue(k)); // parses, range included
    }
  CHECK(keys > 60);
}

TEST_CASE("the library structs' defaults are the table's", "[parameter_table]")
{
  // Closes issue 13 item 2: one source for parameter defaults. A struct default that
  // drifts from its key's default fails here, naming the key and the field.
  std::size_t compared = 0;
  for (const Section& section : everySection())
    for (const KeySpec& k : section.keys) {
      if (!k.struct_default)
        continue;
      INFO(section.name << "." << k.name << " (" << k.field << "): table " << k.default_value << ", struct "
                        << crass::writtenValue(k.struct_default()));
      CHECK(sameValue(k.struct_default(), crass::defaultValue(k)));
      ++compared;
    }
  CHECK(compared > 45);
}

TEST_CASE("config/default.yaml gives every key of its stages at the table's default", "[parameter_table]")
{
  const crass::PipelineConfig c = crass::parseConfig(crass::defaultConfigText(), "default.yaml");
  for (const crass::StageConfig& stage : c.stages) {
    const crass::StageInfo* info = crass::findStage(stage.stage());
    for (const KeySpec& k : info->keys) {
      INFO(stage.stage() << "." << k.name);
      const Value& v = stage.get(k.name);
      if (stage.stage() != "normals") // the normals entry gives only what it explains
        CHECK(v.where.text.rfind("default.yaml:", 0) == 0);
      CHECK(sameValue(v, crass::defaultValue(k)));
    }
  }
  CHECK(c.amd.sample_size == crass::AmdParameters{}.sample_size);
  CHECK(c.amd.seed == crass::AmdParameters{}.seed);
  CHECK(!c.amd.value);
}

TEST_CASE("docs/parameters.md is the output of crass stages --markdown", "[parameter_table]")
{
  std::ifstream in(CRASS_SOURCE_DIR "/docs/parameters.md", std::ios::binary);
  REQUIRE(in);
  const std::string committed((std::istreambuf_iterator<char>(in)), {});
  // Regenerate with: build/tools/crass stages --markdown > docs/parameters.md
  CHECK(committed == crass::parameterMarkdown());
  const std::string listing = crass::parameterListing();
  for (const Section& section : everySection())
    for (const KeySpec& k : section.keys) {
      CHECK(committed.find("| `" + k.name + "` |") != std::string::npos);
      CHECK(listing.find("    " + k.name + " ") != std::string::npos);
    }
}
