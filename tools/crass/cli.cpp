#include "cli.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace crass::cli {

Arguments::Arguments(const std::vector<std::string>& args,
                     const std::vector<std::string>& valued,
                     const std::vector<std::string>& flags)
{
  const auto in = [](const std::vector<std::string>& list, const std::string& s) {
    return std::find(list.begin(), list.end(), s) != list.end();
  };
  for (std::size_t k = 0; k < args.size(); ++k) {
    std::string arg = args[k];
    std::string inline_value;
    bool has_inline = false;
    if (arg.rfind("--", 0) == 0 && arg.find('=') != std::string::npos && in(valued, arg.substr(0, arg.find('=')))) {
      inline_value = arg.substr(arg.find('=') + 1);
      arg = arg.substr(0, arg.find('='));
      has_inline = true;
    }
    if (in(valued, arg)) {
      // A known option where the value should be means the value was left out.
      if (!has_inline && (k + 1 >= args.size() || in(valued, args[k + 1]) || in(flags, args[k + 1])))
        throw UsageError("option " + arg + " needs a value");
      options_.emplace_back(arg, has_inline ? inline_value : args[++k]);
    }
    else if (in(flags, arg))
      options_.emplace_back(arg, "");
    else if (arg.size() > 1 && arg[0] == '-')
      throw UsageError("unknown option " + arg);
    else
      positional_.push_back(arg);
  }
}

bool
Arguments::has(const std::string& option) const
{
  for (const auto& [name, v] : options_)
    if (name == option)
      return true;
  return false;
}

std::string
Arguments::value(const std::string& option, const std::string& fallback) const
{
  std::string out = fallback;
  for (const auto& [name, v] : options_)
    if (name == option)
      out = v;
  return out;
}

std::vector<std::string>
Arguments::values(const std::string& option) const
{
  std::vector<std::string> out;
  for (const auto& [name, v] : options_)
    if (name == option)
      out.push_back(v);
  return out;
}

unsigned
Arguments::count(const std::string& option, unsigned fallback) const
{
  if (!has(option))
    return fallback;
  const std::string v = value(option);
  char* end = nullptr;
  const unsigned long n = std::strtoul(v.c_str(), &end, 10);
  if (v.empty() || !end || *end != '\0' || v[0] == '-' || n > 4096)
    throw UsageError("option " + option + " needs a whole number from 0 to 4096, got '" + v + "'");
  return static_cast<unsigned>(n);
}

} // namespace crass::cli
