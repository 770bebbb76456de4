#include <crass/pipeline/output_plan.h>
#include <crass/pipeline/runner.h>

#include <filesystem>
#include <system_error>

#include <sys/stat.h>
#include <unistd.h>

namespace crass {

namespace {

namespace fs = std::filesystem;

/// What makes two paths the same file: the resolved absolute path and, when the file
/// exists, its device and inode.
struct FileIdentity {
  fs::path resolved;
  bool exists = false;
  dev_t device = 0;
  ino_t inode = 0;
};

FileIdentity
identify(const std::string& path)
{
  FileIdentity id;
  std::error_code error;
  id.resolved = fs::weakly_canonical(fs::absolute(path, error), error);
  if (error)
    id.resolved = fs::absolute(path, error).lexically_normal();
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0) {
    id.exists = true;
    id.device = info.st_dev;
    id.inode = info.st_ino;
  }
  return id;
}

bool
same(const FileIdentity& a, const FileIdentity& b)
{
  return a.resolved == b.resolved || (a.exists && b.exists && a.device == b.device && a.inode == b.inode);
}

/// The deepest directory holding every input's directory.
fs::path
commonRoot(const std::vector<fs::path>& directories)
{
  if (directories.empty())
    return {};
  fs::path root = directories.front();
  for (const fs::path& d : directories) {
    fs::path shared;
    auto a = root.begin(), b = d.begin();
    for (; a != root.end() && b != d.end() && *a == *b; ++a, ++b)
      shared /= *a;
    root = shared;
  }
  return root;
}

struct Output {
  std::size_t scan;
  const char* role;
  std::string path;
  FileIdentity id;
};

std::string
describe(const Output& o, const std::vector<PlannedScan>& plan)
{
  return "the " + std::string(o.role) + " " + o.path + " of " + plan[o.scan].input;
}

/// The directory a new file `path` goes into must exist and be writable.
void
checkDirectory(const std::string& path, const std::string& owner)
{
  const fs::path parent = fs::path(path).parent_path();
  const std::string dir = parent.empty() ? "." : parent.string();
  struct stat info {};
  if (::stat(dir.c_str(), &info) != 0)
    throw OutputError(owner + ": the output directory " + dir + " does not exist");
  if (!S_ISDIR(info.st_mode))
    throw OutputError(owner + ": " + dir + " (the output directory) is not a directory");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw OutputError(owner + ": the output directory " + dir + " is not writable");
}

} // namespace

std::vector<PlannedScan>
planOutputs(const PipelineConfig& config, const std::vector<std::string>& inputs, const OutputPlanOptions& options)
{
  const bool explicit_paths = !options.cloud_path.empty() || !options.report_path.empty();
  if (explicit_paths && inputs.size() != 1)
    throw OutputError("explicit output paths need exactly one input");

  // Each input's output directory: next to it, or its mirror under output_dir.
  std::vector<fs::path> input_dirs;
  for (const std::string& input : inputs) {
    std::error_code error;
    const fs::path parent = fs::path(input).parent_path();
    input_dirs.push_back(fs::weakly_canonical(fs::absolute(parent.empty() ? "." : parent, error), error));
  }
  const fs::path root = commonRoot(input_dirs);
  std::vector<std::string> out_dirs;
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    const fs::path parent = fs::path(inputs[k]).parent_path();
    if (options.output_dir.empty())
      out_dirs.push_back(parent.empty() ? "." : parent.string());
    else
      out_dirs.push_back(
          (fs::path(options.output_dir) / input_dirs[k].lexically_relative(root)).lexically_normal().string());
  }
  const auto place = [&](const std::string& pattern, std::size_t k) -> std::string {
    if (pattern.empty())
      return {};
    // {dir} names the output directory; a relative result lies in it.
    if (pattern.find("{dir}") != std::string::npos) {
      std::string with_dir = pattern;
      for (std::size_t at = 0; (at = with_dir.find("{dir}", at)) != std::string::npos; at += out_dirs[k].size())
        with_dir.replace(at, 5, out_dirs[k]);
      return expandOutputPattern(with_dir, inputs[k]);
    }
    const std::string expanded = expandOutputPattern(pattern, inputs[k]);
    if (fs::path(expanded).is_absolute())
      return expanded;
    return (fs::path(out_dirs[k]) / expanded).lexically_normal().string();
  };

  std::vector<PlannedScan> plan(inputs.size());
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    PlannedScan& s = plan[k];
    s.input = inputs[k];
    s.cloud = explicit_paths ? options.cloud_path : place(config.outputs.cloud, k);
    if (!options.no_report) {
      if (explicit_paths && !options.report_path.empty())
        s.report = options.report_path;
      else if (explicit_paths) {
        const fs::path out(s.cloud);
        s.report = (out.parent_path() / (out.stem().string() + "_report.json")).string();
      }
      else
        s.report = place(config.outputs.report, k);
    }
    if (!config.outputs.maps.empty()) {
      if (explicit_paths) { // next to the cloud
        const std::string maps = expandOutputPattern(config.outputs.maps, inputs[k]);
        s.maps = fs::path(maps).is_absolute() || s.cloud == "-" ? maps
                                                                : (fs::path(s.cloud).parent_path() / maps).string();
      }
      else
        s.maps = place(config.outputs.maps, k);
    }
    if (s.cloud.empty())
      throw OutputError(s.input + ": the output path is empty");
    if (s.report == "-" || s.maps == "-")
      throw OutputError(s.input + ": only the cloud can go to standard output (-)");
  }

  // Every output against every input and every other output.
  std::vector<FileIdentity> input_ids;
  for (const std::string& input : inputs)
    input_ids.push_back(identify(input));
  std::vector<Output> outputs;
  for (std::size_t k = 0; k < plan.size(); ++k)
    for (const auto& [role, path] : {std::pair<const char*, const std::string*>{"cloud", &plan[k].cloud},
                                     {"report", &plan[k].report},
                                     {"maps", &plan[k].maps}})
      if (!path->empty() && *path != "-")
        outputs.push_back(Output{k, role, *path, identify(*path)});
  for (std::size_t a = 0; a < outputs.size(); ++a) {
    for (std::size_t i = 0; i < inputs.size(); ++i)
      if (same(outputs[a].id, input_ids[i]))
        throw OutputError(describe(outputs[a], plan) + " is the input " + inputs[i] +
                          ": refusing to overwrite an input");
    for (std::size_t b = a + 1; b < outputs.size(); ++b)
      if (same(outputs[a].id, outputs[b].id))
        throw OutputError(describe(outputs[a], plan) + " and " + describe(outputs[b], plan) + " name the same file");
  }

  for (const Output& o : outputs) {
    struct stat info {};
    if (::stat(o.path.c_str(), &info) == 0 && S_ISDIR(info.st_mode))
      throw OutputError(describe(o, plan) + " is a directory");
  }
  // Existing outputs: kept unless overwrite; a finished scan is skipped on request.
  for (PlannedScan& s : plan) {
    const auto exists = [](const std::string& p) { return !p.empty() && p != "-" && fs::exists(p); };
    if (options.skip_existing && exists(s.cloud) && (s.report.empty() || exists(s.report)) &&
        (s.maps.empty() || exists(s.maps))) {
      s.skip = true;
      continue;
    }
    if (options.overwrite || options.skip_existing)
      continue;
    for (const std::string* p : {&s.cloud, &s.report, &s.maps})
      if (exists(*p))
        throw OutputError(s.input + ": the output " + *p +
                          " exists (give --overwrite to replace it, or --skip-existing to resume a batch)");
  }

  // Directories: the mirrors under output_dir are created; every other must exist.
  if (!options.output_dir.empty()) {
    std::error_code error;
    for (const Output& o : outputs) {
      const fs::path parent = fs::path(o.path).parent_path();
      if (!parent.empty() && !fs::is_directory(parent))
        fs::create_directories(parent, error);
      if (error)
        throw OutputError(describe(o, plan) + ": cannot create the directory " + parent.string() + ": " +
                          error.message());
    }
  }
  for (const Output& o : outputs)
    if (!plan[o.scan].skip)
      checkDirectory(o.path, describe(o, plan));
  return plan;
}

} // namespace crass
