#include "cloud_writers.h"
#include "file_buffer.h"
#include "point_fields.h"
#include "read_error.h"
#include "text_scan.h"

#include <crass/io/atomic_file.h>
#include <crass/io/cloud_io.h>
#include <crass/io/xyz_io.h>

#include <string>
#include <string_view>

namespace crass {

namespace {

using detail::LineCursor;
using detail::Point;
using detail::Tokens;

using detail::failAt;

bool
isDigit(char c)
{
  return c >= '0' && c <= '9';
}

/// True when the line separates its columns with blanks and has a comma between two
/// digits: "0,5 0,25 0,5" is three numbers written with decimal commas, which the
/// comma separator would silently read as six other numbers.
bool
hasDecimalComma(std::string_view line)
{
  bool blank_between = false, comma_in_number = false;
  for (std::size_t k = 1; k + 1 < line.size(); ++k) {
    if (line[k] == ',' && isDigit(line[k - 1]) && isDigit(line[k + 1]))
      comma_in_number = true;
    if (detail::isBlank(line[k]) && !detail::isBlank(line[k - 1]) && line[k - 1] != ',') {
      std::size_t next = k;
      while (next < line.size() && detail::isBlank(line[next]))
        ++next;
      if (next < line.size() && line[next] != ',')
        blank_between = true;
    }
  }
  return blank_between && comma_in_number;
}

LoadedCloud
readXyz(const std::string& path)
{
  const detail::FileBuffer file(path);
  const std::string_view data = file.view();
  if (data.empty())
    throw IoError(path, "empty file");
  if (data.find('\0') != std::string_view::npos)
    throw IoError(path, "binary data (a NUL byte), not a text file of points");

  LoadedCloud out;
  out.cloud.reset(new pcl::PointCloud<Point>);
  auto& points = out.cloud->points;
  const Point start = detail::defaultPoint();
  std::size_t columns = 0;
  std::size_t first_line = 0;
  LineCursor lines(data);
  std::string_view line, token;
  std::string_view values[8];
  while (lines.next(line)) {
    const std::size_t comment = line.find('#');
    if (comment != std::string_view::npos)
      line = line.substr(0, comment);
    Tokens tokens(line, true);
    std::size_t count = 0;
    while (count < 8 && tokens.next(token))
      values[count++] = token;
    if (count == 0)
      continue;
    const std::size_t number = lines.lineNumber();
    if (hasDecimalComma(line))
      failAt(path, number,
             "a comma inside a number between blank-separated columns: decimal commas "
             "are not read (write 0.5, not 0,5)");
    if (count == 8)
      count += tokens.remaining();
    if (columns == 0) {
      if (count != 3 && count != 6 && count != 7)
        failAt(path, number,
               std::to_string(count) + " columns; expected 3 (x y z), 6 (x y z nx ny nz) or 7 "
                                       "(x y z nx ny nz cavity)");
      columns = count;
      first_line = number;
    }
    else if (count != columns) {
      failAt(path, number,
             std::to_string(count) + " columns, but the first data line (line " + std::to_string(first_line) +
                 ") has " + std::to_string(columns));
    }
    Point p = start;
    float* const targets[6] = {&p.x, &p.y, &p.z, &p.normal_x, &p.normal_y, &p.normal_z};
    for (std::size_t c = 0; c < count && c < 6; ++c)
      if (!detail::parseNumber(values[c], *targets[c]))
        failAt(path, number, "column " + std::to_string(c + 1) + ": bad number " + detail::quoted(values[c]));
    if (count == 7) {
      long long label = 0;
      if (!detail::parseNumber(values[6], label) || !detail::fitsInt(label))
        failAt(path, number, "column 7: the cavity label " + detail::quoted(values[6]) + " is not an integer");
      out.cavity.push_back(static_cast<int>(label));
    }
    points.push_back(p);
  }
  if (columns == 0)
    columns = 3;
  out.has_normals = columns >= 6;
  out.format = "xyz " + std::to_string(columns) + " columns";
  detail::finishCloud(*out.cloud, static_cast<std::uint32_t>(points.size()), 1);
  return out;
}

void
writeXyzFile(const std::string& path, const pcl::PointCloud<pcl::PointXYZRGBNormal>& cloud, const SaveOptions& options)
{
  const std::vector<int>* cavity = options.cavity; // checked by saveCloud
  const bool normals = options.normals || cavity;
  writeFileAtomically(path, [&](std::ostream& out) {
    std::string text = normals ? (cavity ? "# x y z nx ny nz cavity\n" : "# x y z nx ny nz\n") : "# x y z\n";
    constexpr std::size_t block = 65536;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const auto& p = cloud[i];
      detail::appendNumber(text, p.x);
      text += ' ';
      detail::appendNumber(text, p.y);
      text += ' ';
      detail::appendNumber(text, p.z);
      if (normals)
        for (float v : {p.normal_x, p.normal_y, p.normal_z}) {
          text += ' ';
          detail::appendNumber(text, v);
        }
      if (cavity) {
        text += ' ';
        detail::appendNumber(text, static_cast<long long>((*cavity)[i]));
      }
      text += '\n';
      if (i % block == block - 1) {
        out.write(text.data(), static_cast<std::streamsize>(text.size()));
        text.clear();
      }
    }
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
  });
}

} // namespace

LoadedCloud
loadXyz(const std::string& path)
{
  return detail::guarded(path, [&] { return readXyz(path); });
}

void
detail::writeXyzCloud(const std::string& path,
                      const pcl::PointCloud<pcl::PointXYZRGBNormal>& cloud,
                      const SaveOptions& options)
{
  writeXyzFile(path, cloud, options);
}

void
saveXyz(const std::string& path, const pcl::PointCloud<pcl::PointXYZRGBNormal>& cloud, const SaveOptions& options)
{
  saveCloud(path, cloud, options, CloudFormat::Xyz);
}

} // namespace crass
