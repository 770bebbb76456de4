#pragma once

#include <crass/pipeline/run_state.h>
#include <crass/pipeline/value.h>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace crass {

/// The validated keys of one stage entry: every key of the stage's spec, given or
/// defaulted.
class StageConfig {
public:
  StageConfig() = default;
  StageConfig(std::string stage, std::string where, std::map<std::string, Value> values)
  : stage_(std::move(stage)), where_(std::move(where)), values_(std::move(values))
  {}

  const Value&
  get(const std::string& key) const;

  Length
  length(const std::string& key) const
  {
    return get(key).length;
  }

  double
  number(const std::string& key) const
  {
    return get(key).number;
  }

  bool
  boolean(const std::string& key) const
  {
    return get(key).boolean;
  }

  const std::string&
  stage() const
  {
    return stage_;
  }

  /// "FILE:LINE" of the stage entry.
  const std::string&
  where() const
  {
    return where_;
  }

  /// Every key as resolved for the report (lengths in cloud units).
  Json
  resolved(double amd) const;

  const std::map<std::string, Value>&
  values() const
  {
    return values_;
  }

  /// Replaces a key's value (a `--set` override); the key must exist.
  void
  set(const std::string& key, Value value);

private:
  std::string stage_;
  std::string where_;
  std::map<std::string, Value> values_;
};

/// One step of a pipeline. `run` transforms the shared state; it throws RunError
/// when it cannot run on this scan.
class Stage {
public:
  virtual ~Stage() = default;
  virtual void
  run(RunState& state) const = 0;
};

/// A built-in stage: its name, a one-line doc, its keys, and how to make it.
struct StageInfo {
  std::string name;
  std::string doc;
  std::vector<KeySpec> keys;
  std::function<std::unique_ptr<Stage>(const StageConfig&)> make;
};

/// Validates a stage entry (a YAML map with `stage: NAME` and the stage's keys)
/// against `info`. Unknown keys are errors listing the allowed keys; so are keys
/// given twice and keys that are not plain names.
StageConfig
parseStageConfig(const StageInfo& info, const YAML::Node& entry, const std::string& file);

} // namespace crass
