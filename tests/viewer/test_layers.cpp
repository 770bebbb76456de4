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
    const std::string line = std::string(visible.has(info.layer) ? "[x] " : "[ ] ") +
                             info.key + "  " + info.doc;
    CHECK(help.find(line) != std::string::npos);
  }
  CHECK(names.size() == crass::kLayerCount);
  // The keys of the views are not layer keys.
  for (char key : {'v', 'r', 'q', 'e', '[', ']', '+', '-'})
    CHECK(!crass::layerFromKey(key));
  CHECK(crass::layerFromName("wedge") == crass::Layer::Alpha);
  CHECK(!crass::layerFromName("nope"));
}

TEST_CASE("the cloud, alpha and offset layers exclude each other", "[layers]")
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
}
