#include <crass/viewer/layers.h>

#include <catch2/catch.hpp>

#include <set>

TEST_CASE("every layer has a unique name and key, and the help lists them", "[layers]")
{
  std::set<std::string> names;
  std::set<char> keys;
  crass::LayerSet visible;
  visible.set(crass::Layer::Alpha, true);
  const std::string help = crass::helpText(visible);
  for (const crass::LayerInfo& info : crass::layerTable()) {
    CHECK(names.insert(info.name).second);
    CHECK(keys.insert(info.key).second);
    CHECK(crass::layerFromName(info.name) == info.layer);
    CHECK(crass::layerFromKey(info.key) == info.layer);
    CHECK(&crass::layerInfo(info.layer) == &info);
    const std::string line = std::string(visible.has(info.layer) ? "[x] " : "[ ] ") + info.key + "  " + info.doc;
    CHECK(help.find(line) != std::string::npos);
  }
  CHECK(names.size() == crass::kLayerCount);
  // The keys of the views are not layer keys.
  for (char key : {'v', 'r', 'q', 'e', '[', ']', '+', '-', 'l'})
    CHECK(!crass::layerFromKey(key));
  CHECK(crass::layerFromName("wedge") == crass::Layer::Alpha);
  // The robust test's maps, by their layer names and by their field names.
  CHECK(crass::layerFromName("circle") == crass::Layer::Circle);
  CHECK(crass::layerFromName("empty_circle") == crass::Layer::Circle);
  CHECK(crass::layerFromName("spacing") == crass::Layer::Spacing);
  CHECK(crass::layerFromName("local_spacing") == crass::Layer::Spacing);
  CHECK(crass::layerFromName("strength") == crass::Layer::Strength);
  CHECK(crass::layerFromKey('i') == crass::Layer::Circle);
  CHECK(crass::layerFromKey('d') == crass::Layer::Spacing);
  CHECK(crass::layerFromKey('g') == crass::Layer::Strength);
  CHECK(help.find("l  labels: filled") != std::string::npos);
  CHECK(crass::helpText(visible, crass::LabelMode::All).find("l  labels: all") != std::string::npos);
  CHECK(!crass::layerFromName("nope"));
}

TEST_CASE("the colouring layers exclude each other", "[layers]")
{
  crass::LayerSet s;
  s.set(crass::Layer::Alpha, true);
  s.set(crass::Layer::Cavities, true);
  CHECK(s.describe() == "alpha,cavities");
  s.set(crass::Layer::Offset, true);
  CHECK(!s.has(crass::Layer::Alpha));
  CHECK(s.has(crass::Layer::Offset));
  CHECK(s.has(crass::Layer::Cavities));
  s.toggle(crass::Layer::Cloud);
  CHECK(s.describe() == "cloud,cavities");
  s.toggle(crass::Layer::Cloud);
  CHECK(s.describe() == "cavities");
  for (crass::Layer layer : {crass::Layer::Circle, crass::Layer::Spacing, crass::Layer::Strength}) {
    CHECK(crass::isColouringLayer(layer));
    s.set(crass::Layer::Alpha, true);
    s.set(layer, true);
    CHECK(!s.has(crass::Layer::Alpha));
    CHECK(s.describe() == std::string(crass::layerInfo(layer).name) + ",cavities");
  }
  s.set(crass::Layer::Offset, true);
  CHECK(s.describe() == "offset,cavities");
  CHECK(!crass::isColouringLayer(crass::Layer::Boundary));
}

TEST_CASE("label modes parse and cycle", "[layers]")
{
  for (crass::LabelMode mode : {crass::LabelMode::Filled, crass::LabelMode::All, crass::LabelMode::None})
    CHECK(crass::labelModeFromName(crass::toString(mode)) == mode);
  CHECK(!crass::labelModeFromName("some"));
  CHECK(crass::nextLabelMode(crass::LabelMode::Filled) == crass::LabelMode::All);
  CHECK(crass::nextLabelMode(crass::LabelMode::All) == crass::LabelMode::None);
  CHECK(crass::nextLabelMode(crass::LabelMode::None) == crass::LabelMode::Filled);
}
