// VTK XML writer (rotorlab/vtk_xml.hpp): PolyData (.vtp), UnstructuredGrid (.vtu) and .pvd
// collections, arrays inline as base64 with a UInt64 byte-count header.
#include <rotorlab/vtk_xml.hpp>

#include <rotorlab/error.hpp>
#include <rotorlab/output_file.hpp>

#include <cstdint>
#include <cstring>
#include <iomanip>
#include <sstream>

namespace rotorlab {

namespace {

const char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

// XML attribute text: the five predefined entities.
std::string escaped(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&apos;"; break;
      default: o += c;
    }
  }
  return o;
}

// One binary DataArray: base64 of (UInt64 byte count, the values' little-endian bytes).
template <class T>
void data_array(std::ostringstream& os, const char* type, const std::string& name, int components,
                const std::vector<T>& values) {
  static_assert(sizeof(std::uint64_t) == 8, "UInt64 header");
  std::string bytes(8 + values.size() * sizeof(T), '\0');
  const std::uint64_t n = values.size() * sizeof(T);
  std::memcpy(&bytes[0], &n, 8);  // x86-64 and aarch64 Linux are little-endian, as declared
  if (!values.empty()) std::memcpy(&bytes[8], values.data(), values.size() * sizeof(T));
  os << "        <DataArray type=\"" << type << "\" Name=\"" << escaped(name) << "\"";
  if (components != 1) os << " NumberOfComponents=\"" << components << "\"";
  os << " format=\"binary\">\n          " << base64_encode(bytes.data(), bytes.size()) << "\n        </DataArray>\n";
}

// Real values as Float64, or rounded to Float32.
void reals(std::ostringstream& os, bool single, const std::string& name, int components, const std::vector<double>& v) {
  if (single)
    data_array(os, "Float32", name, components, std::vector<float>(v.begin(), v.end()));
  else
    data_array(os, "Float64", name, components, v);
}

void arrays(std::ostringstream& os, bool single, const char* tag, const std::vector<VtkArray>& list) {
  os << "      <" << tag << ">\n";
  for (const VtkArray& a : list) reals(os, single, a.name, a.components, a.values);
  os << "      </" << tag << ">\n";
}

// Indices as Int32 when they fit (every dataset rotorlab writes), else Int64.
void indices(std::ostringstream& os, bool narrow, const char* name, const std::vector<std::int64_t>& v) {
  if (narrow)
    data_array(os, "Int32", name, 1, std::vector<std::int32_t>(v.begin(), v.end()));
  else
    data_array(os, "Int64", name, 1, v);
}

bool polygon(VtkCellType t) {
  return t == VtkCellType::kTriangle || t == VtkCellType::kQuad || t == VtkCellType::kPolygon;
}

}  // namespace

std::string base64_encode(const void* data, std::size_t size) {
  const auto* p = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < size; i += 3) {
    const std::uint32_t v = (std::uint32_t(p[i]) << 16) | (std::uint32_t(p[i + 1]) << 8) | p[i + 2];
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i < size) {
    const bool two = i + 1 < size;
    const std::uint32_t v = (std::uint32_t(p[i]) << 16) | (two ? std::uint32_t(p[i + 1]) << 8 : 0u);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += two ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string base64_decode(const std::string& text) {
  if (text.size() % 4 != 0)
    throw Error("base64: length " + std::to_string(text.size()) + " is not a multiple of 4");
  auto value = [&](char c, std::size_t at) -> std::uint32_t {
    const char* q = std::strchr(kAlphabet, c);
    if (c == '\0' || q == nullptr)
      throw Error("base64: character '" + std::string(1, c) + "' at " + std::to_string(at) + " is not in the alphabet");
    return static_cast<std::uint32_t>(q - kAlphabet);
  };
  std::string out;
  for (std::size_t i = 0; i < text.size(); i += 4) {
    const bool last = i + 4 == text.size();
    const int pad = last ? (text[i + 3] == '=') + (text[i + 2] == '=' && text[i + 3] == '=') : 0;
    std::uint32_t v = value(text[i], i) << 18 | value(text[i + 1], i + 1) << 12;
    if (pad < 2) v |= value(text[i + 2], i + 2) << 6;
    if (pad < 1) v |= value(text[i + 3], i + 3);
    out += static_cast<char>((v >> 16) & 255);
    if (pad < 2) out += static_cast<char>((v >> 8) & 255);
    if (pad < 1) out += static_cast<char>(v & 255);
  }
  return out;
}

std::int64_t VtkDataset::add_point(const Vec3& x) {
  coordinates_.insert(coordinates_.end(), {x.x(), x.y(), x.z()});
  return static_cast<std::int64_t>(points()) - 1;
}

std::int64_t VtkDataset::add_cell(VtkCellType type, const std::vector<std::int64_t>& ids) {
  if (kind_ == Kind::kPolyData && type != VtkCellType::kPolyLine && !polygon(type))
    throw Error("VTK PolyData holds polylines and polygons only, not cell type " + std::to_string(int(type)));
  if (kind_ == Kind::kPolyData && type == VtkCellType::kPolyLine && !types_.empty() &&
      polygon(static_cast<VtkCellType>(types_.back())))
    throw Error("VTK PolyData: a polyline after a polygon (add the lines first)");
  for (std::int64_t id : ids)
    if (id < 0 || id >= static_cast<std::int64_t>(points()))
      throw Error("VTK cell refers to point " + std::to_string(id) + " of " + std::to_string(points()));
  connectivity_.insert(connectivity_.end(), ids.begin(), ids.end());
  offsets_.push_back(static_cast<std::int64_t>(connectivity_.size()));
  types_.push_back(static_cast<std::uint8_t>(type));
  return static_cast<std::int64_t>(cells()) - 1;
}

void VtkDataset::check_array(const std::vector<VtkArray>& list, const std::string& name, int components,
                             std::size_t values, std::size_t count, const char* what) const {
  for (const VtkArray& a : list)
    if (a.name == name) throw Error(std::string("VTK ") + what + " array '" + name + "' added twice");
  if (components < 1 || values != static_cast<std::size_t>(components) * count)
    throw Error(std::string("VTK ") + what + " array '" + name + "' has " + std::to_string(values) +
                " values for " + std::to_string(count) + " " + what + "s of " + std::to_string(components) +
                " component(s)");
}

void VtkDataset::add_point_array(const std::string& name, int components, std::vector<double> values) {
  check_array(point_data_, name, components, values.size(), points(), "point");
  point_data_.push_back({name, components, std::move(values)});
}

void VtkDataset::add_cell_array(const std::string& name, int components, std::vector<double> values) {
  check_array(cell_data_, name, components, values.size(), cells(), "cell");
  cell_data_.push_back({name, components, std::move(values)});
}

std::string VtkDataset::xml() const {
  std::ostringstream os;
  const bool poly = kind_ == Kind::kPolyData;
  const char* type = poly ? "PolyData" : "UnstructuredGrid";
  os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"" << type
     << "\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <" << type << ">\n";
  std::size_t lines = 0;
  while (lines < types_.size() && static_cast<VtkCellType>(types_[lines]) == VtkCellType::kPolyLine) ++lines;
  os << "    <Piece NumberOfPoints=\"" << points() << "\"";
  if (poly)
    os << " NumberOfVerts=\"0\" NumberOfLines=\"" << lines << "\" NumberOfStrips=\"0\" NumberOfPolys=\""
       << cells() - lines << "\"";
  else
    os << " NumberOfCells=\"" << cells() << "\"";
  os << ">\n";
  const bool single = precision_ == Precision::kFloat32;
  const bool narrow = connectivity_.size() <= static_cast<std::size_t>(INT32_MAX) &&
                      points() <= static_cast<std::size_t>(INT32_MAX);
  arrays(os, single, "PointData", point_data_);
  arrays(os, single, "CellData", cell_data_);
  os << "      <Points>\n";
  reals(os, single, "Points", 3, coordinates_);
  os << "      </Points>\n";
  auto cell_block = [&](const char* tag, std::size_t a, std::size_t b, bool with_types) {
    const std::int64_t base = a > 0 ? offsets_[a - 1] : 0;
    std::vector<std::int64_t> conn(connectivity_.begin() + base,
                                   connectivity_.begin() + (b > 0 ? offsets_[b - 1] : 0));
    std::vector<std::int64_t> off;
    for (std::size_t i = a; i < b; ++i) off.push_back(offsets_[i] - base);
    os << "      <" << tag << ">\n";
    indices(os, narrow, "connectivity", conn);
    indices(os, narrow, "offsets", off);
    if (with_types) data_array(os, "UInt8", "types", 1, std::vector<std::uint8_t>(types_.begin() + a, types_.begin() + b));
    os << "      </" << tag << ">\n";
  };
  if (poly) {
    cell_block("Lines", 0, lines, false);
    cell_block("Polys", lines, cells(), false);
  } else {
    cell_block("Cells", 0, cells(), true);
  }
  os << "    </Piece>\n  </" << type << ">\n</VTKFile>\n";
  return os.str();
}

void VtkSeries::add(double time, const std::string& file) { entries_.emplace_back(time, file); }

std::string VtkSeries::xml() const {
  std::ostringstream os;
  os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
     << "  <Collection>\n" << std::setprecision(12);
  for (const auto& [t, f] : entries_)
    os << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << escaped(f) << "\"/>\n";
  os << "  </Collection>\n</VTKFile>\n";
  return os.str();
}

void write_vtk_xml(const std::string& path, const VtkDataset& dataset) { write_file_atomic(path, dataset.xml()); }

}  // namespace rotorlab
