#include <crass/pipeline/config.h>
#include <crass/pipeline/errors.h>
#include <crass/pipeline/stage_registry.h>

#include <fstream>
#include <sstream>

namespace crass {

const std::vector<std::string>&
configSections()
{
  static const std::vector<std::string> sections{"amd", "pipeline", "cavities", "outputs", "inputs"};
  return sections;
}

namespace {

std::string
joined(const std::vector<std::string>& items)
{
  std::string out;
  for (const std::string& s : items)
    out += (out.empty() ? "" : ", ") + s;
  return out;
}

const std::vector<KeySpec>&
amdKeys()
{
  static const std::vector<KeySpec> keys{
      {"sample_size", KeyType::Integer, "5000", "points sampled for the AMD (paper Sec. 4.2)"},
      {"seed", KeyType::Integer, "5489", "seed of the sample"},
      {"value", KeyType::Length, "0", "a fixed AMD in cloud units (0: estimate)"}};
  return keys;
}

const std::vector<KeySpec>&
outputKeys()
{
  static const std::vector<KeySpec> keys{
      {"cloud", KeyType::Text, "{stem}_filled.ply", "filled cloud; the format follows the extension"},
      {"report", KeyType::Text, "{stem}_report.json", "run report (JSON)"},
      {"maps", KeyType::Text, "", "per-point maps for the viewer (PLY); empty: none"}};
  return keys;
}

/// Parses a map section against `keys`; calls `store` for each given key.
template <typename Store>
void
parseSection(const YAML::Node& node, const std::string& name, const std::vector<KeySpec>& keys,
             const std::string& file, Store store)
{
  if (!node || node.IsNull())
    return;
  if (!node.IsMap())
    throw ConfigError(locationOf(file, node) + ": '" + name + "' must be a map");
  for (const auto& item : node) {
    const std::string key = item.first.as<std::string>();
    const std::string at = locationOf(file, item.first) + ": " + name;
    const KeySpec* spec = nullptr;
    for (const KeySpec& k : keys)
      if (k.name == key)
        spec = &k;
    if (!spec) {
      std::vector<std::string> names;
      for (const KeySpec& k : keys)
        names.push_back(k.name);
      throw ConfigError(at + ": unknown key '" + key + "' (allowed keys: " + joined(names) + ")");
    }
    if (spec->type == KeyType::Text && item.second.IsNull()) {
      Value empty;
      empty.type = KeyType::Text;
      store(key, empty);
      continue;
    }
    store(key, parseValue(item.second, *spec, at));
  }
}

/// Applies one "--set section.key=value" to the YAML tree.
void
applySet(YAML::Node& root, const std::string& set, const std::string& file)
{
  const std::size_t eq = set.find('=');
  const std::size_t dot = set.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq || dot == 0 || dot + 1 == eq)
    throw ConfigError("--set '" + set + "': expected stage.key=value");
  const std::string section = set.substr(0, dot);
  const std::string key = set.substr(dot + 1, eq - dot - 1);
  YAML::Node value;
  try {
    value = YAML::Load(set.substr(eq + 1));
  }
  catch (const YAML::Exception& e) {
    throw ConfigError("--set '" + set + "': the value is not valid YAML: " + e.msg);
  }
  if (section == "amd" || section == "outputs") {
    root[section][key] = value;
    return;
  }
  YAML::Node pipeline = root["pipeline"];
  if (pipeline && pipeline.IsSequence())
    for (std::size_t k = 0; k < pipeline.size(); ++k) {
      YAML::Node entry = pipeline[k];
      if (entry.IsMap() && entry["stage"] && entry["stage"].as<std::string>() == section) {
        entry[key] = value;
        return;
      }
    }
  if (!findStage(section))
    throw ConfigError("--set '" + set + "': unknown stage or section '" + section + "'");
  throw ConfigError("--set '" + set + "': the pipeline of " + file + " has no stage '" + section + "'");
}

} // namespace

PipelineConfig
parseConfig(const std::string& yaml_text, const std::string& file, const std::vector<std::string>& sets)
{
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  }
  catch (const YAML::Exception& e) {
    throw ConfigError(file + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  if (root.IsNull())
    root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap())
    throw ConfigError(file + ": the configuration must be a map with " + joined(configSections()));
  for (const std::string& set : sets)
    applySet(root, set, file);

  PipelineConfig config;
  config.file = file;
  for (const auto& item : root) {
    const std::string key = item.first.as<std::string>();
    bool known = false;
    for (const std::string& s : configSections())
      known = known || s == key;
    if (!known)
      throw ConfigError(locationOf(file, item.first) + ": unknown section '" + key +
                        "' (allowed keys: " + joined(configSections()) + ")");
  }

  const YAML::Node& croot = root; // const lookups never insert keys
  parseSection(croot["amd"], "amd", amdKeys(), file, [&](const std::string& key, const Value& v) {
    if (key == "sample_size") {
      if (v.number < 1)
        throw ConfigError(file + ": amd: key 'sample_size': must be at least 1");
      config.amd.sample_size = static_cast<std::size_t>(v.number);
    }
    else if (key == "seed")
      config.amd.seed = static_cast<std::uint64_t>(v.number);
    else if (v.length.resolve(1.0) > 0.0) {
      if (v.length.isAmd())
        throw ConfigError(file + ": amd: key 'value': give the AMD in cloud units, not in amd");
      config.amd.value = v.length.value;
    }
  });
  parseSection(croot["outputs"], "outputs", outputKeys(), file, [&](const std::string& key, const Value& v) {
    (key == "cloud" ? config.outputs.cloud : key == "report" ? config.outputs.report : config.outputs.maps) = v.text;
  });

  if (const YAML::Node inputs = croot["inputs"]; inputs && !inputs.IsNull()) {
    if (inputs.IsScalar())
      config.inputs.push_back(inputs.Scalar());
    else if (inputs.IsSequence())
      for (const YAML::Node& n : inputs) {
        if (!n.IsScalar())
          throw ConfigError(locationOf(file, n) + ": inputs: expected a path or glob pattern");
        config.inputs.push_back(n.Scalar());
      }
    else
      throw ConfigError(locationOf(file, inputs) + ": inputs: expected a path, a pattern or a list of them");
  }

  const YAML::Node pipeline = croot["pipeline"];
  if (!pipeline || !pipeline.IsSequence() || pipeline.size() == 0)
    throw ConfigError((pipeline ? locationOf(file, pipeline) : file) +
                      ": 'pipeline' must be a non-empty list of stages");
  bool filled = false;
  for (const YAML::Node& entry : pipeline) {
    if (!entry.IsMap() || !entry["stage"] || !entry["stage"].IsScalar())
      throw ConfigError(locationOf(file, entry) + ": each pipeline entry needs 'stage: NAME'");
    const std::string name = entry["stage"].Scalar();
    const StageInfo* info = findStage(name);
    if (!info) {
      std::vector<std::string> names;
      for (const StageInfo& s : builtinStages())
        names.push_back(s.name);
      throw ConfigError(locationOf(file, entry["stage"]) + ": unknown stage '" + name +
                        "' (stages: " + joined(names) + ")");
    }
    if (name == "fill") {
      if (filled)
        throw ConfigError(locationOf(file, entry) + ": stage 'fill': only one fill stage per pipeline");
      filled = true;
    }
    if (name == "voxel_grid" && filled)
      throw ConfigError(locationOf(file, entry) +
                        ": stage 'voxel_grid': after fill it would merge measured and patch points");
    config.stages.push_back(parseStageConfig(*info, entry, file));
    info->make(config.stages.back()); // constructs once, so value checks fail here, not mid-batch
  }
  config.cavities = parseCavityOverrides(croot["cavities"], file);
  return config;
}

PipelineConfig
loadConfig(const std::string& path, const std::vector<std::string>& sets)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ConfigError(path + ": cannot read the configuration file");
  std::ostringstream text;
  text << in.rdbuf();
  return parseConfig(text.str(), path, sets);
}

} // namespace crass
