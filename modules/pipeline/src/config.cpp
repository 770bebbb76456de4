#include "parameter_table.h"

#include <crass/core/printable.h>
#include <crass/pipeline/config.h>
#include <crass/pipeline/errors.h>
#include <crass/pipeline/stage_registry.h>

#include <cmath>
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

const ParameterTable<AmdSettings>&
amdTable()
{
  using A = AmdSettings;
  static const ParameterTable<A> rows{
      bindField<A>(KeySpec{"sample_size", KeyType::Integer, "5000", "points sampled for the AMD (all when fewer)"}
                       .in(Range::closed(1, 1e8))
                       .ref("paper Sec. 4.2: 5000"),
                   "AmdParameters::sample_size", &AmdParameters::sample_size),
      bindField<A>(KeySpec{"seed", KeyType::Integer, "5489", "seed of that sample (the same seed, the same AMD)"}.in(
                       Range::closed(0, 4294967295.0)),
                   "AmdParameters::seed", &AmdParameters::seed),
      custom<A>(KeySpec{"value", KeyType::Number, "0", "a fixed AMD in cloud units instead of the estimate (0: estimate)"}
                    .in(Range::closed(0, 1e12)),
                "", [](A& a, const Value& v) { a.value = v.number > 0.0 ? std::optional<double>(v.number) : std::nullopt; },
                [](const A& a) {
                  Value v;
                  v.number = a.value.value_or(0.0);
                  return v;
                })};
  return rows;
}

const ParameterTable<OutputSettings>&
outputTable()
{
  using O = OutputSettings;
  static const ParameterTable<O> rows{
      bindField<O>(KeySpec{"cloud", KeyType::Text, "{stem}_filled.ply", "filled cloud; the format follows the extension"},
                   "", &O::cloud),
      bindField<O>(KeySpec{"report", KeyType::Text, "{stem}_report.json", "run report (JSON)"}, "", &O::report),
      bindField<O>(KeySpec{"maps", KeyType::Text, "", "per-point maps for the viewer (PLY); empty: none"}, "",
                   &O::maps)};
  return rows;
}

/// One "--set section.key=value".
struct SetOverride {
  std::string section, key;
  YAML::Node value;
  /// "--set 'fill.degree=3'", as its errors begin.
  std::string label;
};

SetOverride
parseSet(const std::string& set)
{
  SetOverride o;
  o.label = "--set '" + printable(set) + "'";
  const std::size_t eq = set.find('=');
  const std::size_t dot = set.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq || dot == 0 || dot + 1 == eq)
    throw ConfigError(o.label + ": expected stage.key=value");
  o.section = set.substr(0, dot);
  o.key = set.substr(dot + 1, eq - dot - 1);
  try {
    o.value = YAML::Load(set.substr(eq + 1));
  }
  catch (const YAML::Exception& e) {
    throw ConfigError(o.label + ": the value is not valid YAML: " + printable(e.msg));
  }
  return o;
}

/// Parses a map section (and the --set overrides of it) into `out`.
template <typename S>
void
parseSection(const YAML::Node& node,
             const std::string& name,
             const ParameterTable<S>& table,
             const std::vector<SetOverride>& sets,
             const std::string& file,
             S& out)
{
  const std::vector<KeySpec> keys = specsOf(table);
  const auto store = [&](const std::string& key, const YAML::Node& value, const std::string& at) {
    for (const Parameter<S>& row : table)
      if (row.spec.name == key) {
        row.store(out, parseValue(value, row.spec, at));
        return;
      }
    throw ConfigError(at + ": unknown key '" + printable(key) + "' (allowed keys: " + keyNames(keys) + ")");
  };
  if (node && !node.IsNull()) {
    if (!node.IsMap())
      throw ConfigError(locationOf(file, node) + ": '" + name + "' must be a map");
    forEachKey(node, file, name, [&](const std::string& key, const YAML::Node&, const YAML::Node& value,
                                     const std::string& at) { store(key, value, at); });
  }
  for (const SetOverride& set : sets)
    if (set.section == name)
      store(set.key, set.value, set.label + ": " + name);
}

/// Applies the --set overrides of stages to the first stage of each name.
void
applyStageSets(PipelineConfig& config, const std::vector<SetOverride>& sets, const std::string& file)
{
  for (const SetOverride& set : sets) {
    if (set.section == "amd" || set.section == "outputs")
      continue;
    StageConfig* target = nullptr;
    for (StageConfig& stage : config.stages)
      if (!target && stage.stage() == set.section)
        target = &stage;
    const StageInfo* info = findStage(set.section);
    if (!info)
      throw ConfigError(set.label + ": unknown stage or section '" + printable(set.section) +
                        "' (--set takes amd.KEY, outputs.KEY or STAGE.KEY)");
    if (!target)
      throw ConfigError(set.label + ": the pipeline of " + printable(file) + " has no stage '" + set.section + "'");
    const std::string at = set.label + ": stage '" + set.section + "'";
    const KeySpec* spec = findKey(info->keys, set.key);
    if (!spec)
      throw ConfigError(at + ": unknown key '" + printable(set.key) + "' (allowed keys: " + keyNames(info->keys) + ")");
    target->set(set.key, parseValue(set.value, *spec, at));
  }
}

std::string
formatCount(double x)
{
  std::ostringstream out;
  out.precision(3);
  out << x;
  return out.str();
}

/// The patch-size check of one set of patch values (the fill stage's, or an override
/// over them); `amd` unknown: only when the diameter and the step share their unit.
void
checkPatchGrid(const Value& diameter,
               const Value& margin,
               const Value& step,
               const std::optional<double>& amd,
               const std::vector<std::pair<std::string, const Value*>>& blame)
{
  double d = 0.0, s = 0.0;
  if (amd) {
    d = diameter.length.resolve(*amd);
    s = step.length.resolve(*amd);
  }
  else if (diameter.length.isAmd() == step.length.isAmd()) {
    d = diameter.length.value;
    s = step.length.value;
  }
  else
    return;
  const double side = std::ceil(d * (1.0 + margin.number) / s);
  const double samples = side * side;
  if (samples <= kMaxPatchSamples)
    return;
  // Blame the first key, in the order given, that the user set.
  const auto* culprit = &blame.front();
  for (const auto& candidate : blame)
    if (candidate.second->where != "built-in default") {
      culprit = &candidate;
      break;
    }
  throw keyError(culprit->second->where, culprit->first,
                 writtenValue(*culprit->second) + " allows up to " + formatCount(samples) +
                     " patch samples per cavity ((max_cavity_diameter " + writtenValue(diameter) +
                     " x (1 + uv_margin " + writtenValue(margin) + ") / sampling_step " + writtenValue(step) +
                     ")^2" + (amd ? " for this scan's AMD " + formatCount(*amd) : std::string()) +
                     "), more than " + formatCount(kMaxPatchSamples) +
                     ": raise sampling_step or lower max_cavity_diameter");
}

void
checkPatchSizes(const PipelineConfig& config, const std::optional<double>& amd)
{
  for (const StageConfig& stage : config.stages) {
    if (stage.stage() != "fill")
      continue;
    const Value& d = stage.get("max_cavity_diameter");
    const Value& m = stage.get("uv_margin");
    const Value& s = stage.get("sampling_step");
    checkPatchGrid(d, m, s, amd, {{"sampling_step", &s}, {"uv_margin", &m}, {"max_cavity_diameter", &d}});
    for (const CavityOverride& o : config.cavities) {
      const auto given = [&](const std::string& key, const Value& fallback) {
        const auto it = o.values.find(key);
        return it == o.values.end() ? &fallback : &it->second;
      };
      const Value* om = given("uv_margin", m);
      const Value* os = given("sampling_step", s);
      if (om != &m || os != &s)
        checkPatchGrid(d, *om, *os, amd, {{"sampling_step", os}, {"uv_margin", om}, {"max_cavity_diameter", &d}});
    }
  }
}

} // namespace

const std::vector<KeySpec>&
amdKeys()
{
  static const std::vector<KeySpec> keys = specsOf(amdTable());
  return keys;
}

const std::vector<KeySpec>&
outputKeys()
{
  static const std::vector<KeySpec> keys = specsOf(outputTable());
  return keys;
}

void
checkForAmd(const PipelineConfig& config, double amd)
{
  for (const StageConfig& stage : config.stages) {
    const StageInfo* info = findStage(stage.stage());
    for (const auto& [key, value] : stage.values())
      checkLength(value, *findKey(info->keys, key), amd);
  }
  for (const CavityOverride& o : config.cavities)
    for (const auto& [key, value] : o.values)
      checkLength(value, *findKey(cavityOverrideKeys(), key), amd);
  checkPatchSizes(config, amd);
}

PipelineConfig
parseConfig(const std::string& yaml_text, const std::string& file, const std::vector<std::string>& set_texts)
{
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  }
  catch (const YAML::Exception& e) {
    throw ConfigError(printable(file) + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " +
                      printable(e.msg));
  }
  if (root.IsNull())
    root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap())
    throw ConfigError(printable(file) + ": the configuration must be a map with " + joined(configSections()));
  std::vector<SetOverride> sets;
  for (const std::string& text : set_texts)
    sets.push_back(parseSet(text));

  PipelineConfig config;
  config.file = file;
  forEachKey(root, file, "", [&](const std::string& key, const YAML::Node&, const YAML::Node&, const std::string& at) {
    bool known = false;
    for (const std::string& s : configSections())
      known = known || s == key;
    if (!known)
      throw ConfigError(at + ": unknown section '" + printable(key) + "' (allowed keys: " + joined(configSections()) +
                        ")");
  });

  const YAML::Node& croot = root; // const lookups never insert keys
  parseSection(croot["amd"], "amd", amdTable(), sets, file, config.amd);
  parseSection(croot["outputs"], "outputs", outputTable(), sets, file, config.outputs);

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
    throw ConfigError((pipeline ? locationOf(file, pipeline) : printable(file)) +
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
      throw ConfigError(locationOf(file, entry["stage"]) + ": unknown stage '" + printable(name) +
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
  }
  applyStageSets(config, sets, file);
  for (const StageConfig& stage : config.stages)
    findStage(stage.stage())->make(stage); // constructs once, so value checks fail here, not mid-batch
  config.cavities = parseCavityOverrides(croot["cavities"], file);
  checkPatchSizes(config, std::nullopt);
  if (config.amd.value)
    checkForAmd(config, *config.amd.value);
  return config;
}

PipelineConfig
loadConfig(const std::string& path, const std::vector<std::string>& sets)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ConfigError(printable(path) + ": cannot read the configuration file");
  std::ostringstream text;
  text << in.rdbuf();
  return parseConfig(text.str(), path, sets);
}

} // namespace crass
