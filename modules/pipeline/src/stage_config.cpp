#include <crass/core/printable.h>
#include <crass/pipeline/errors.h>
#include <crass/pipeline/stage.h>

namespace crass {

const Value&
StageConfig::get(const std::string& key) const
{
  const auto it = values_.find(key);
  if (it == values_.end())
    throw std::logic_error("stage '" + stage_ + "' has no key '" + key + "'");
  return it->second;
}

void
StageConfig::set(const std::string& key, Value value)
{
  get(key); // throws for a key the stage does not have
  values_[key] = std::move(value);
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
    case KeyType::Text:
    case KeyType::Enum: out.set(key, Json::string(value.text)); break;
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

StageConfig
parseStageConfig(const StageInfo& info, const YAML::Node& entry, const std::string& file)
{
  const std::string context = "stage '" + info.name + "'";
  const Where where = locationOf(file, entry).within(context, info.name);
  std::map<std::string, Value> values;
  for (const KeySpec& spec : info.keys)
    values[spec.name] = defaultValue(spec);
  forEachKey(entry, file, context, info.name,
             [&](const std::string& key, const YAML::Node&, const YAML::Node& value, const Where& at) {
               if (key == "stage")
                 return;
               const KeySpec* spec = findKey(info.keys, key);
               if (!spec)
                 throw at.error("unknown key '" + printable(key) + "' (allowed keys: " + keyNames(info.keys) + ")",
                                key);
               values[key] = parseValue(value, *spec, at);
             });
  return StageConfig(info.name, where.text, std::move(values));
}

} // namespace crass
