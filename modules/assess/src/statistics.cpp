#include <crass/assess/assessment.h>

#include <algorithm>

namespace crass {

Statistics
summarize(std::vector<double> values)
{
  Statistics s;
  s.count = values.size();
  if (values.empty())
    return s;
  std::sort(values.begin(), values.end());
  s.min = values.front();
  s.max = values.back();
  double sum = 0.0;
  for (double v : values)
    sum += v;
  s.mean = sum / double(values.size());
  const std::size_t h = values.size() / 2;
  s.median = values.size() % 2 ? values[h] : 0.5 * (values[h - 1] + values[h]);
  const double rank = 0.95 * double(values.size() - 1);
  const std::size_t low = static_cast<std::size_t>(rank);
  const std::size_t high = std::min(low + 1, values.size() - 1);
  const double t = rank - double(low);
  s.p95 = t > 0.0 ? values[low] + t * (values[high] - values[low]) : values[low];
  return s;
}

} // namespace crass
