#include <crass/pipeline/errors.h>
#include <crass/pipeline/stage.h>

#include <set>

namespace crass {

const Value&
StageConfig::get(const std::string& key) const
{
  const auto it = values_.find(key);
  if (it == values_.end())
    throw std::logic_error("stage '" + stage_ + "' has no key '" + key + "'");
  return it->second;
}

Json
StageConfig::resolved(double amd) const
{
  Json out = Json::object();
  for (const auto& [key, value] : values_) {
    switch (value.type) {
    case KeyType::Length: out.set(key, Json::number(value.length.resolve(amd))); break;
    case KeyType::Angle:
    case KeyType::Number:
    case KeyType::Integer: out.set(key, Json::number(value.number)); break;
    case KeyType::Boolean: out.set(key, Json::boolean(value.boolean)); break;
    case KeyType::Degree: {
      if (value.degree[0] == 0) {
        out.set(key, Json::string("auto"));
        break;
      }
      Json d = Json::array();
      d.push(Json::number(value.degree[0]));
      d.push(Json::number(value.degree[1]));
      out.set(key, d);
      break;
    }
    case KeyType::Text: out.set(key, Json::string(value.text)); break;
    case KeyType::Point: {
      Json p = Json::array();
      for (int k = 0; k < 3; ++k)
        p.push(Json::number(value.point(k)));
      out.set(key, p);
      break;
    }
    }
  }
  return out;
}

namespace {
std::string
allowedKeys(const std::vector<KeySpec>& keys)
{
  std::string list;
  for (const KeySpec& k : keys)
    list += (list.empty() ? "" : ", ") + k.name;
  return list.empty() ? "(none)" : list;
}
} // namespace

StageConfig
parseStageConfig(const StageInfo& info, const YAML::Node& entry, const std::string& file)
{
  const std::string where = locationOf(file, entry) + ": stage '" + info.name + "'";
  std::map<std::string, Value> values;
  for (const KeySpec& spec : info.keys)
    values[spec.name] = defaultValue(spec);
  for (const auto& item : entry) {
    const std::string key = item.first.as<std::string>();
    if (key == "stage")
      continue;
    const KeySpec* spec = nullptr;
    for (const KeySpec& k : info.keys)
      if (k.name == key)
        spec = &k;
    const std::string at = locationOf(file, item.first) + ": stage '" + info.name + "'";
    if (!spec)
      throw ConfigError(at + ": unknown key '" + key + "' (allowed keys: " + allowedKeys(info.keys) + ")");
    values[key] = parseValue(item.second, *spec, at);
  }
  return StageConfig(info.name, where, std::move(values));
}

} // namespace crass
