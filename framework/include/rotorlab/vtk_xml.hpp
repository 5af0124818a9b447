// rotorlab/vtk_xml.hpp — datasets for ParaView: VTK XML files and .pvd time series (docs/output.md).
//
// Concept. A VtkDataset is a mesh (points and cells) with named arrays on its points and cells,
// the geometry a component describes for a snapshot (blade panels, wake filaments, body panels,
// VTM cells). The kernel writes it as a VTK XML file (the "VTK File Formats" specification,
// https://docs.vtk.org/en/latest/design_documents/VTKFileFormats.html, §XML File Formats):
//   * Kind::kPolyData → .vtp (<PolyData>): cells are polylines (<Lines>) and polygons (<Polys>);
//     the lines must come before the polygons, as VTK numbers a PolyData's cells that way;
//   * Kind::kUnstructuredGrid → .vtu (<UnstructuredGrid>): any VTK cell type (hexahedra, quads …).
// Every array is written, points and arrays as Float64 (or Float32 for a dataset made with
// Precision::kFloat32), connectivity and offsets as Int32 (Int64 beyond 2^31 − 1), cell types as
// UInt8, each as an inline base64 <DataArray format="binary"> with a UInt64 byte-count header
// (header_type="UInt64", byte_order="LittleEndian", no compression): 4/3 of the raw size. A vector
// array has 3 components (NumberOfComponents="3").
// A VtkSeries is a ParaView collection (.pvd): one <DataSet timestep="t" file="…"/> per
// snapshot, with t the simulation time [s] and file names relative to the .pvd file.
#pragma once
#include <rotorlab/export.hpp>
#include <rotorlab/types.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace rotorlab {

/// VTK cell type numbers (vtkCellType.h) used by rotorlab.
enum class VtkCellType : std::uint8_t {
  kPolyLine = 4,
  kTriangle = 5,
  kPolygon = 7,
  kQuad = 9,
  kHexahedron = 12,  ///< points: the bottom face counter-clockwise, then the top face above it
};

/// One named array: `components` values per point or per cell, tuple-major.
struct VtkArray {
  std::string name;
  int components = 1;
  std::vector<double> values;  ///< size = components × (points or cells)
};

class ROTORLAB_API VtkDataset {
 public:
  enum class Kind { kPolyData, kUnstructuredGrid };
  /// How points and arrays are stored in the file (values are held as double either way).
  enum class Precision { kFloat64, kFloat32 };
  explicit VtkDataset(Kind kind = Kind::kPolyData, Precision precision = Precision::kFloat64)
      : kind_(kind), precision_(precision) {}
  Kind kind() const { return kind_; }
  /// ".vtp" or ".vtu".
  const char* extension() const { return kind_ == Kind::kPolyData ? ".vtp" : ".vtu"; }

  /// Appends a point [m]; returns its index.
  std::int64_t add_point(const Vec3& x);
  /// Appends a cell through the given point indices; returns its index. PolyData takes kPolyLine
  /// and polygons (kTriangle, kQuad, kPolygon); an unstructured grid any type.
  std::int64_t add_cell(VtkCellType type, const std::vector<std::int64_t>& point_ids);
  /// Adds an array of one value per point (per cell) with `components` values each; throws
  /// Error when the size does not match the points (cells) or the name is used twice.
  void add_point_array(const std::string& name, int components, std::vector<double> values);
  void add_cell_array(const std::string& name, int components, std::vector<double> values);

  std::size_t points() const { return coordinates_.size() / 3; }
  std::size_t cells() const { return types_.size(); }
  const std::vector<VtkArray>& point_arrays() const { return point_data_; }
  const std::vector<VtkArray>& cell_arrays() const { return cell_data_; }

  /// The dataset as the text of a VTK XML file (see the header comment); throws Error when a
  /// PolyData has a polyline after a polygon or a cell type it cannot hold.
  std::string xml() const;

 private:
  void check_array(const std::vector<VtkArray>& list, const std::string& name, int components,
                   std::size_t values, std::size_t count, const char* what) const;
  Kind kind_;
  Precision precision_;
  std::vector<double> coordinates_;
  std::vector<std::int64_t> connectivity_, offsets_;
  std::vector<std::uint8_t> types_;
  std::vector<VtkArray> point_data_, cell_data_;
};

/// A .pvd collection: the snapshots of one component in time.
class ROTORLAB_API VtkSeries {
 public:
  /// Adds a snapshot at simulation time `time` [s]; `file` is relative to the .pvd file.
  void add(double time, const std::string& file);
  std::size_t size() const { return entries_.size(); }
  /// The snapshots so far: (time [s], file).
  const std::vector<std::pair<double, std::string>>& entries() const { return entries_; }
  /// The text of the .pvd file.
  std::string xml() const;

 private:
  std::vector<std::pair<double, std::string>> entries_;
};

/// Base64 (RFC 4648 §4, with '=' padding) of `size` bytes.
ROTORLAB_API std::string base64_encode(const void* data, std::size_t size);
/// The bytes of a base64 text (RFC 4648 §4); throws Error on a character outside the alphabet or
/// a length that is not a multiple of 4.
ROTORLAB_API std::string base64_decode(const std::string& text);

/// Writes `dataset.xml()` to `path` atomically (write_file_atomic).
ROTORLAB_API void write_vtk_xml(const std::string& path, const VtkDataset& dataset);

}  // namespace rotorlab
