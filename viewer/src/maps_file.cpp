#include <crass/viewer/maps_file.h>

#include <crass/io/atomic_file.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

namespace crass {

namespace {

enum class Encoding { Ascii, Little, Big };

struct Property {
  std::string name;
  char kind = 'f'; // 'i' signed, 'u' unsigned, 'f' floating
  int bytes = 4;
  bool list = false;
};

struct Element {
  std::string name;
  std::size_t count = 0;
  std::vector<Property> properties;
};

bool
scalarType(const std::string& type, Property& p)
{
  static const std::map<std::string, std::pair<char, int>> types = {
      {"char", {'i', 1}},   {"int8", {'i', 1}},    {"uchar", {'u', 1}},
      {"uint8", {'u', 1}},  {"short", {'i', 2}},   {"int16", {'i', 2}},
      {"ushort", {'u', 2}}, {"uint16", {'u', 2}},  {"int", {'i', 4}},
      {"int32", {'i', 4}},  {"uint", {'u', 4}},    {"uint32", {'u', 4}},
      {"float", {'f', 4}},  {"float32", {'f', 4}}, {"double", {'f', 8}},
      {"float64", {'f', 8}}};
  const auto it = types.find(type);
  if (it == types.end())
    return false;
  p.kind = it->second.first;
  p.bytes = it->second.second;
  return true;
}

/// Decodes one binary scalar.
double
decode(const char* data, const Property& p, bool swap)
{
  unsigned char raw[8];
  std::memcpy(raw, data, static_cast<std::size_t>(p.bytes));
  if (swap)
    for (int a = 0, b = p.bytes - 1; a < b; ++a, --b)
      std::swap(raw[a], raw[b]);
  switch (p.kind) {
  case 'f':
    if (p.bytes == 4) {
      float v;
      std::memcpy(&v, raw, 4);
      return v;
    }
    else {
      double v;
      std::memcpy(&v, raw, 8);
      return v;
    }
  case 'u': {
    std::uint64_t v = 0;
    for (int k = 0; k < p.bytes; ++k)
      v |= std::uint64_t(raw[k]) << (8 * k);
    return double(v);
  }
  default: {
    std::uint64_t v = 0;
    for (int k = 0; k < p.bytes; ++k)
      v |= std::uint64_t(raw[k]) << (8 * k);
    const int bits = 8 * p.bytes;
    std::int64_t s = static_cast<std::int64_t>(v);
    if (bits < 64 && (v >> (bits - 1)) & 1u)
      s -= std::int64_t(1) << bits;
    return double(s);
  }
  }
}

bool
hostIsLittle()
{
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

} // namespace

PointMaps
loadMaps(const std::string& path)
{
  const auto fail = [&](const std::string& what) -> IoError {
    return IoError(path + ": " + what);
  };
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw fail(std::string("cannot open the maps file (") + std::strerror(errno) + ")");
  const std::string data((std::istreambuf_iterator<char>(in)),
                         std::istreambuf_iterator<char>());
  if (data.empty())
    throw fail("empty file, not a maps PLY");
  if (data.compare(0, 3, "ply") != 0)
    throw fail("not a PLY file (a maps file is the PLY `crass fill --set "
               "outputs.maps=...` writes)");

  // Header.
  std::size_t pos = 0;
  Encoding encoding = Encoding::Ascii;
  bool have_format = false;
  std::vector<Element> elements;
  for (int line_no = 1;; ++line_no) {
    const std::size_t end = data.find('\n', pos);
    if (end == std::string::npos)
      throw fail("unterminated PLY header (no end_header)");
    std::string line = data.substr(pos, end - pos);
    pos = end + 1;
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    std::istringstream words(line);
    std::string word;
    words >> word;
    const std::string where = "header line " + std::to_string(line_no) + ": ";
    if (line_no == 1) {
      if (word != "ply")
        throw fail("not a PLY file");
      continue;
    }
    if (word.empty() || word == "comment" || word == "obj_info")
      continue;
    if (word == "end_header")
      break;
    if (word == "format") {
      std::string name;
      words >> name;
      if (name == "ascii")
        encoding = Encoding::Ascii;
      else if (name == "binary_little_endian")
        encoding = Encoding::Little;
      else if (name == "binary_big_endian")
        encoding = Encoding::Big;
      else
        throw fail(where + "unknown format '" + name + "'");
      have_format = true;
    }
    else if (word == "element") {
      Element e;
      long long count = -1;
      words >> e.name >> count;
      if (e.name.empty() || count < 0 || words.fail())
        throw fail(where + "bad element line");
      e.count = static_cast<std::size_t>(count);
      elements.push_back(e);
    }
    else if (word == "property") {
      if (elements.empty())
        throw fail(where + "property before any element");
      Property p;
      std::string type;
      words >> type;
      if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type >> p.name;
        p.list = true;
      }
      else {
        words >> p.name;
        if (!scalarType(type, p))
          throw fail(where + "unknown property type '" + type + "'");
      }
      if (p.name.empty())
        throw fail(where + "property without a name");
      elements.back().properties.push_back(p);
    }
    else
      throw fail(where + "unexpected '" + word + "'");
  }
  if (!have_format)
    throw fail("PLY header without a format line");

  std::size_t vertex_element = elements.size();
  for (std::size_t k = 0; k < elements.size(); ++k)
    if (elements[k].name == "vertex") {
      vertex_element = k;
      break;
    }
  if (vertex_element == elements.size())
    throw fail("no vertex element");
  for (std::size_t k = 0; k < vertex_element; ++k)
    if (elements[k].count > 0)
      throw fail(
          "element '" + elements[k].name +
          "' before the vertices: not a maps file (crass writes the vertices only)");
  const Element& vertex = elements[vertex_element];
  std::map<std::string, std::size_t> column;
  for (std::size_t k = 0; k < vertex.properties.size(); ++k) {
    if (vertex.properties[k].list)
      throw fail("list property '" + vertex.properties[k].name +
                 "' in the vertex element");
    column.emplace(vertex.properties[k].name, k);
  }
  const char* required[] = {"x",        "y",     "z", "alpha_max", "centroid_offset",
                            "boundary", "cavity"};
  std::string missing;
  for (const char* name : required)
    if (!column.count(name))
      missing += std::string(missing.empty() ? "" : ", ") + name;
  if (!missing.empty())
    throw fail("not a maps file: no vertex field " + missing +
               " (maps come from `crass fill --set outputs.maps=FILE`)");
  const bool has_normals =
      column.count("nx") && column.count("ny") && column.count("nz");

  PointMaps maps;
  maps.has_normals = has_normals;
  const std::size_t n = vertex.count;
  maps.points.resize(n);
  maps.alpha_max.resize(n);
  maps.centroid_offset.resize(n);
  maps.boundary.resize(n);
  maps.cavity.resize(n);
  const auto optional = [&](const char* name) -> std::optional<std::size_t> {
    const auto it = column.find(name);
    return it == column.end() ? std::nullopt : std::optional<std::size_t>(it->second);
  };
  const auto iempty = optional("empty_circle"), ispacing = optional("local_spacing"),
             istrength = optional("strength");
  maps.empty_circle.resize(iempty ? n : 0);
  maps.local_spacing.resize(ispacing ? n : 0);
  maps.strength.resize(istrength ? n : 0);
  const std::size_t columns = vertex.properties.size();
  std::vector<double> row(columns);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // Column of each field (normals: x's column when absent, never read then).
  std::map<std::string, std::size_t> at;
  for (const char* name : {"x", "y", "z", "nx", "ny", "nz", "alpha_max",
                           "centroid_offset", "boundary", "cavity"})
    at[name] = column.count(name) ? column.at(name) : column.at("x");
  const std::size_t ix = at["x"], iy = at["y"], iz = at["z"], inx = at["nx"],
                    iny = at["ny"], inz = at["nz"];
  const std::size_t ialpha = at["alpha_max"], ioffset = at["centroid_offset"],
                    iboundary = at["boundary"], icavity = at["cavity"];
  const auto store = [&](std::size_t i) {
    pcl::PointNormal& p = maps.points[i];
    p.x = float(row[ix]);
    p.y = float(row[iy]);
    p.z = float(row[iz]);
    p.normal_x = has_normals ? float(row[inx]) : nan;
    p.normal_y = has_normals ? float(row[iny]) : nan;
    p.normal_z = has_normals ? float(row[inz]) : nan;
    p.curvature = 0.0f;
    maps.alpha_max[i] = float(row[ialpha]);
    maps.centroid_offset[i] = float(row[ioffset]);
    maps.boundary[i] = row[iboundary] != 0.0 ? 1 : 0;
    const double cavity = row[icavity];
    maps.cavity[i] =
        std::isfinite(cavity) && cavity >= 0.0 ? static_cast<int>(cavity) : -1;
    if (iempty)
      maps.empty_circle[i] = float(row[*iempty]);
    if (ispacing)
      maps.local_spacing[i] = float(row[*ispacing]);
    if (istrength) {
      const double strength = row[*istrength];
      maps.strength[i] = strength >= 0.0 && strength <= 255.0
                             ? static_cast<std::uint8_t>(strength)
                             : std::uint8_t(255);
    }
  };

  if (encoding == Encoding::Ascii) {
    std::istringstream body(data.substr(pos));
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t c = 0; c < columns; ++c) {
        std::string token;
        if (!(body >> token))
          throw fail("vertex " + std::to_string(i) + " of " + std::to_string(n) +
                     ": the file ends early");
        char* endp = nullptr;
        row[c] = std::strtod(token.c_str(), &endp);
        if (endp == token.c_str() || *endp != '\0')
          throw fail("vertex " + std::to_string(i) + ": '" + token +
                     "' is not a number");
      }
      store(i);
    }
  }
  else {
    std::size_t stride = 0;
    std::vector<std::size_t> offset(columns);
    for (std::size_t c = 0; c < columns; ++c) {
      offset[c] = stride;
      stride += static_cast<std::size_t>(vertex.properties[c].bytes);
    }
    if (n > 0 && (data.size() - pos) / stride < n)
      throw fail("truncated: the header declares " + std::to_string(n) +
                 " vertices of " + std::to_string(stride) + " bytes, the file holds " +
                 std::to_string((data.size() - pos) / stride));
    const bool swap = (encoding == Encoding::Little) != hostIsLittle();
    for (std::size_t i = 0; i < n; ++i) {
      const char* record = data.data() + pos + i * stride;
      for (std::size_t c = 0; c < columns; ++c)
        row[c] = decode(record + offset[c], vertex.properties[c], swap);
      store(i);
    }
  }
  maps.points.width = static_cast<std::uint32_t>(n);
  maps.points.height = 1;
  maps.points.is_dense = false;
  return maps;
}

} // namespace crass
