// mesh_io.hpp — reading panel meshes (STL ASCII/binary, Wavefront OBJ).
//
// Readers. STL gives unindexed triangles: vertices are merged by position (tolerance 1e-9 of the
// bounding-box diagonal) so that panels share edges. OBJ `f` records may be triangles or quads
// (polygons with more vertices are fanned into triangles); negative (relative) indices are
// accepted; `o`/`g` records start a new surface component. Malformed input throws
// rotorlab::ConfigError whose diagnostic points at file:line (STL binary: the byte offset, given
// as line 0). Normals in the file are ignored; panel orientation is taken from the vertex order
// and each closed component is re-oriented outwards by its signed volume.
#pragma once
#include "panel_mesh.hpp"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace rotorlab::panels {

/// Largest mesh file read_mesh accepts (a binary STL of 64 MiB holds 1.3 million triangles, far
/// beyond what a dense panel solve can take; see vortex_panels' max_panels).
inline constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t(64) << 20;

/// Reads `path` (.stl or .obj, by extension; case-insensitive); ConfigError with file:line when it
/// is malformed or larger than kMaxMeshFileBytes.
PanelMesh read_mesh(const std::string& path);
PanelMesh read_stl(const std::string& path);
PanelMesh read_obj(const std::string& path);

}  // namespace rotorlab::panels
