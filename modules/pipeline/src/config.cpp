#include "parameter_table.h"

#include <crass/core/printable.h>
#include <crass/pipeline/config.h>
#include <crass/pipeline/errors.h>
#include <crass/pipeline/stage_registry.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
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
      custom<A>(
          KeySpec{"value", KeyType::Number, "0", "a fixed AMD in cloud units instead of the estimate (0: estimate)"}.in(
              Range::closed(0, 1e12)),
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
      bindField<O>(KeySpec{"cloud", KeyType::Text, "{stem}_filled.ply",
                           "filled cloud; the format follows the extension"},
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
  Where label;
};

SetOverride
parseSet(const std::string& set)
{
  SetOverride o;
  o.label.text = "--set '" + printable(set) + "'";
  const std::size_t eq = set.find('=');
  const std::size_t dot = set.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq || dot == 0 || dot + 1 == eq)
    throw o.label.error("expected stage.key=value");
  o.section = set.substr(0, dot);
  o.key = set.substr(dot + 1, eq - dot - 1);
  try {
    o.value = YAML::Load(set.substr(eq + 1));
  }
  catch (const YAML::Exception& e) {
    throw o.label.within("", o.section).error("the value is not valid YAML: " + printable(e.msg), o.key);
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
  const auto store = [&](const std::string& key, const YAML::Node& value, const Where& at) {
    for (const Parameter<S>& row : table)
      if (row.spec.name == key) {
        row.store(out, parseValue(value, row.spec, at));
        return;
      }
    throw at.error("unknown key '" + printable(key) + "' (allowed keys: " + keyNames(keys) + ")", key);
  };
  if (node && !node.IsNull()) {
    if (!node.IsMap())
      throw locationOf(file, node).within("", name).error("'" + name + "' must be a map");
    forEachKey(node, file, name, name,
               [&](const std::string& key, const YAML::Node&, const YAML::Node& value, const Where& at) {
                 store(key, value, at);
               });
  }
  for (const SetOverride& set : sets)
    if (set.section == name)
      store(set.key, set.value, set.label.within(name, name));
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
      throw set.label.within("", set.section)
          .error("unknown stage or section '" + printable(set.section) +
                     "' (--set takes amd.KEY, outputs.KEY or STAGE.KEY)",
                 set.key);
    if (!target) {
      Where in_file = set.label.within("", set.section);
      in_file.place.file = file; // the message names it
      throw in_file.error("the pipeline of " + printable(file) + " has no stage '" + set.section + "'", set.key);
    }
    const Where at = set.label.within("stage '" + set.section + "'", set.section);
    const KeySpec* spec = findKey(info->keys, set.key);
    if (!spec)
      throw at.error("unknown key '" + printable(set.key) + "' (allowed keys: " + keyNames(info->keys) + ")", set.key);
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

/// The keys a patch-size bound depends on, in the order they are blamed.
using Blame = std::vector<std::pair<std::string, const Value*>>;

/// Refuses a patch sampling grid of more than kMaxPatchSamples.
void
refuseLargeGrid(double samples, const std::string& formula, const Blame& blame, const std::string& advice)
{
  if (samples <= kMaxPatchSamples)
    return;
  // The first key, in the order given, whose value is not its default: the one the
  // user changed (all are fill keys; an override's keys are too).
  const std::vector<KeySpec>& keys = findStage("fill")->keys;
  const auto* culprit = &blame.front();
  for (const auto& candidate : blame)
    if (writtenValue(*candidate.second) != writtenValue(defaultValue(*findKey(keys, candidate.first)))) {
      culprit = &candidate;
      break;
    }
  throw keyError(culprit->second->where, culprit->first,
                 writtenValue(*culprit->second) + " allows up to " + formatCount(samples) +
                     " patch samples per cavity (" + formula + "), more than " + formatCount(kMaxPatchSamples) + ": " +
                     advice);
}

/// Two lengths in one unit: in AMD when the AMD is known, else as given when they
/// share their unit (nothing to check yet otherwise).
bool
commonUnit(const Value& a, const Value& b, const std::optional<double>& amd, double& x, double& y)
{
  if (amd) {
    x = a.length.resolve(*amd) / *amd;
    y = b.length.resolve(*amd) / *amd;
    return true;
  }
  if (a.length.isAmd() != b.length.isAmd())
    return false;
  x = a.length.value;
  y = b.length.value;
  return true;
}

/// Paper fit: the grid spans the enlarged bounding rectangle of the rim, at most
/// max_cavity_diameter x (1 + uv_margin) a side, at sampling_step.
void
checkPaperGrid(const Value& diameter, const Value& margin, const Value& step, const std::optional<double>& amd)
{
  double d = 0.0, s = 0.0;
  if (!commonUnit(diameter, step, amd, d, s))
    return;
  const double side = std::ceil(d * (1.0 + margin.number) / s);
  refuseLargeGrid(side * side,
                  "(max_cavity_diameter " + writtenValue(diameter) + " x (1 + uv_margin " + writtenValue(margin) +
                      ") / sampling_step " + writtenValue(step) + ")^2" +
                      (amd ? " for this scan's AMD " + formatCount(*amd) : std::string()),
                  {{"sampling_step", &step}, {"uv_margin", &margin}, {"max_cavity_diameter", &diameter}},
                  "raise sampling_step or lower max_cavity_diameter");
}

/// Band fit: the grid spans the rim band, at most max_cavity_diameter + 2 rim_band
/// (at least 3 h) a side, at sampling_spacing h; h, the rim's local spacing, is taken
/// as the AMD here (the filter measures it per cavity).
void
checkBandGrid(const Value& diameter, const Value& band, const Value& spacing, const std::optional<double>& amd)
{
  const auto inAmd = [&](const Value& v, double& x) {
    if (v.length.isAmd())
      x = v.length.value;
    else if (amd)
      x = v.length.value / *amd;
    return v.length.isAmd() || amd.has_value();
  };
  double d = 0.0, b = 0.0;
  if (!inAmd(diameter, d) || !inAmd(band, b))
    return;
  const double side = std::ceil((d + 2.0 * std::max(b, 3.0)) / spacing.number);
  refuseLargeGrid(side * side,
                  "((max_cavity_diameter " + writtenValue(diameter) + " + 2 rim_band " + writtenValue(band) +
                      ") / (sampling_spacing " + writtenValue(spacing) + " x h))^2 with h = 1 amd" +
                      (amd ? " = " + formatCount(*amd) : std::string()),
                  {{"sampling_spacing", &spacing}, {"rim_band", &band}, {"max_cavity_diameter", &diameter}},
                  "raise sampling_spacing or lower max_cavity_diameter");
}

/// The patch samples per cavity of the fill stage, and of every `cavities:` entry over
/// it, for the fill's `fit`.
void
checkPatchSizes(const PipelineConfig& config, const std::optional<double>& amd)
{
  for (const StageConfig& stage : config.stages) {
    if (stage.stage() != "fill")
      continue;
    const bool band = stage.get("fit").text == "band";
    const Value& d = stage.get("max_cavity_diameter");
    const auto check = [&](const std::map<std::string, Value>& values) {
      const auto value = [&](const std::string& key) -> const Value& {
        const auto it = values.find(key);
        return it == values.end() ? stage.get(key) : it->second;
      };
      if (band)
        checkBandGrid(d, value("rim_band"), value("sampling_spacing"), amd);
      else
        checkPaperGrid(d, value("uv_margin"), value("sampling_step"), amd);
    };
    check({});
    for (const CavityOverride& o : config.cavities)
      check(o.values);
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
    const Where at{printable(file) + ":" + std::to_string(e.mark.line + 1), ConfigPlace{file, e.mark.line + 1, "", ""}};
    throw at.error("not valid YAML: " + printable(e.msg));
  }
  if (root.IsNull())
    root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap())
    throw locationOf(file, YAML::Mark::null_mark())
        .error("the configuration must be a map with " + joined(configSections()));
  std::vector<SetOverride> sets;
  for (const std::string& text : set_texts)
    sets.push_back(parseSet(text));

  PipelineConfig config;
  config.file = file;
  forEachKey(root, file, "", "", [&](const std::string& key, const YAML::Node&, const YAML::Node&, const Where& at) {
    bool known = false;
    for (const std::string& s : configSections())
      known = known || s == key;
    if (!known)
      throw at.error("unknown section '" + printable(key) + "' (allowed keys: " + joined(configSections()) + ")", key);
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
          throw locationOf(file, n).within("inputs", "inputs").error("expected a path or glob pattern");
        config.inputs.push_back(n.Scalar());
      }
    else
      throw locationOf(file, inputs).within("inputs", "inputs").error("expected a path, a pattern or a list of them");
  }

  const YAML::Node pipeline = croot["pipeline"];
  if (!pipeline || !pipeline.IsSequence() || pipeline.size() == 0)
    throw locationOf(file, pipeline ? pipeline.Mark() : YAML::Mark::null_mark())
        .error("'pipeline' must be a non-empty list of stages");
  bool filled = false;
  for (const YAML::Node& entry : pipeline) {
    if (!entry.IsMap() || !entry["stage"] || !entry["stage"].IsScalar())
      throw locationOf(file, entry).error("each pipeline entry needs 'stage: NAME'");
    const std::string name = entry["stage"].Scalar();
    const StageInfo* info = findStage(name);
    if (!info) {
      std::vector<std::string> names;
      for (const StageInfo& s : builtinStages())
        names.push_back(s.name);
      throw locationOf(file, entry["stage"])
          .within("", name)
          .error("unknown stage '" + printable(name) + "' (stages: " + joined(names) + ")");
    }
    if (name == "fill") {
      if (filled)
        throw locationOf(file, entry).within("stage 'fill'", "fill").error("only one fill stage per pipeline");
      filled = true;
    }
    if (name == "voxel_grid" && filled)
      throw locationOf(file, entry)
          .within("stage 'voxel_grid'", "voxel_grid")
          .error("after fill it would merge measured and patch points");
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
    throw locationOf(path, YAML::Mark::null_mark()).error("cannot read the configuration file");
  std::ostringstream text;
  text << in.rdbuf();
  return parseConfig(text.str(), path, sets);
}

} // namespace crass
