#include <crass/core/length.h>

#include <cctype>
#include <cmath>
#include <cstdlib>

namespace crass {

namespace {

bool
isSpace(char c)
{
  return std::isspace(static_cast<unsigned char>(c)) != 0;
}

} // namespace

bool
splitQuantity(const std::string& text, double& number, std::string& unit)
{
  const char* begin = text.c_str();
  char* end = nullptr;
  number = std::strtod(begin, &end);
  if (end == begin || !std::isfinite(number))
    return false;
  std::size_t first = static_cast<std::size_t>(end - begin);
  while (first < text.size() && isSpace(text[first]))
    ++first;
  std::size_t last = text.size();
  while (last > first && isSpace(text[last - 1]))
    --last;
  unit = text.substr(first, last - first);
  for (char c : unit)
    if (isSpace(c))
      return false;
  return true;
}

std::optional<Length>
lengthFromUnit(double number, const std::string& unit)
{
  if (unit.empty())
    return Length::cloud(number);
  if (unit == "amd" || unit == "AMD")
    return Length::amd(number);
  return std::nullopt;
}

std::optional<Length>
parseLength(const std::string& text)
{
  double number = 0.0;
  std::string unit;
  if (!splitQuantity(text, number, unit))
    return std::nullopt;
  return lengthFromUnit(number, unit);
}

} // namespace crass
