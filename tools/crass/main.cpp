// crass: fill cavities in point-cloud scans with Bezier patches.

#include "cli.h"
#include "commands.h"

#include <crass/core/printable.h>
#include <crass/io/atomic_file.h>
#include <crass/pipeline/errors.h>
#include <crass/pipeline/output_plan.h>

#include <pcl/console/print.h>

#include <cstdio>
#include <string>
#include <vector>

namespace {

void
printHelp()
{
  std::printf("usage: crass COMMAND [OPTIONS]\n\n"
              "commands:\n"
              "  fill IN -o OUT [-c CONFIG] [--set stage.key=value ...] [--threads N]   fill one scan\n"
              "  run CONFIG [INPUTS ...] [--jobs N] [--threads N] [--set ...]          fill a batch\n"
              "  stages                                                               list the stages and keys\n"
              "  amd IN [-c CONFIG]                                                   AMD and resolved parameters\n"
              "  synth sphere|body|plane -o OUT [--points N] [--noise SIGMA] [--seed S] a synthetic scan\n"
              "  cut IN -o CUT --truth T.ply --cavities C.json (--at ... | --random K)  cut artificial cavities\n"
              "  assess --cut CUT --truth T.ply --filled OUT [--json R] [--plots DIR]   measure a fill\n"
              "  --version                                                            print the version\n\n"
              "`crass COMMAND --help` shows the options of a command. Formats: .ply (ascii, binary),\n"
              ".pcd, .obj (v, vn), .xyz / .txt (3, 6 or 7 columns); the output format follows the\n"
              "output file's extension.\n");
}

} // namespace

int
main(int argc, char** argv)
{
  using namespace crass::cli;
  const std::vector<std::string> all(argv + 1, argv + argc);
  if (all.empty() || all[0] == "--help" || all[0] == "-h" || all[0] == "help") {
    printHelp();
    return all.empty() ? kUsage : kOk;
  }
  if (all[0] == "--version") {
    std::printf("crass %s\n", CRASS_VERSION_STRING);
    return kOk;
  }
  // The library's own messages (PCL_WARN about ignored points etc.) are in the report.
  pcl::console::setVerbosityLevel(pcl::console::L_ERROR);
  const std::vector<std::string> rest(all.begin() + 1, all.end());
  const std::string command = crass::printable(all[0]);
  try {
    if (all[0] == "fill")
      return fillCommand(rest);
    if (all[0] == "run")
      return runCommand(rest);
    if (all[0] == "stages")
      return stagesCommand(rest);
    if (all[0] == "amd")
      return amdCommand(rest);
    if (all[0] == "synth")
      return synthCommand(rest);
    if (all[0] == "cut")
      return cutCommand(rest);
    if (all[0] == "assess")
      return assessCommand(rest);
    std::fprintf(stderr, "crass: unknown command '%s' (try crass --help)\n", command.c_str());
    return kUsage;
  }
  catch (const UsageError& e) {
    std::fprintf(stderr, "crass %s: %s (try crass %s --help)\n", command.c_str(), crass::printable(e.what()).c_str(),
                 command.c_str());
    return kUsage;
  }
  catch (const crass::OutputError& e) {
    std::fprintf(stderr, "crass %s: %s\n", all[0].c_str(), e.what());
    return kUsage;
  }
  catch (const std::bad_alloc&) {
    std::fprintf(stderr, "crass %s: out of memory\n", all[0].c_str());
    return kFailed;
  }
  catch (const crass::ConfigError& e) {
    std::fprintf(stderr, "crass %s: %s\n", command.c_str(), crass::printable(e.what()).c_str());
    return kUsage;
  }
  catch (const std::exception& e) { // IoError and the rest
    std::fprintf(stderr, "crass %s: %s\n", command.c_str(), crass::printable(e.what()).c_str());
    return kFailed;
  }
}
