// mesh_io.cpp — STL/OBJ readers with file:line diagnostics, VTK writer.
#include "mesh_io.hpp"

#include <rotorlab/error.hpp>
#include <rotorlab/output_file.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace rotorlab::panels {
namespace {

[[noreturn]] void fail(const std::string& file, int line, const std::string& msg,
                       const std::string& hint = "") {
  Diagnostic d;
  d.loc.file = file;
  d.loc.line = line;
  d.loc.column = line > 0 ? 1 : 0;
  d.message = msg;
  d.hint = hint;
  throw ConfigError(d);
}

std::string lower_ext(const std::string& path) {
  const auto dot = path.find_last_of('.');
  std::string e = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(e.begin(), e.end(), e.begin(), ::tolower);
  return e;
}

/// Merges coincident vertices and orients closed components outwards.
void finish(PanelMesh& m, const std::string& path) {
  if (m.size() == 0) fail(path, 0, "mesh has no panels");
  Vec3 lo = m.vertices[0], hi = lo;
  for (const auto& v : m.vertices) { lo = lo.cwiseMin(v); hi = hi.cwiseMax(v); }
  m.merge_vertices(1e-9 * (hi - lo).norm());
  if (m.size() == 0) fail(path, 0, "every panel of the mesh is degenerate (zero area)");
  for (int c = 0; c < m.component_count(); ++c)
    if (m.signed_volume(c) < 0) m.flip(c);
}

bool parse_doubles(std::istringstream& is, double* out, int n) {
  for (int k = 0; k < n; ++k)
    if (!(is >> out[k]) || !std::isfinite(out[k])) return false;
  return true;
}

// Strict ASCII STL: solid, then facets of exactly "facet normal ... / outer loop / vertex ×3 /
// endloop / endfacet", then endsolid. A file that stops anywhere else (a truncated file) is an
// error at the line where it stops, not a mesh with the facets read so far.
PanelMesh read_stl_ascii(const std::string& path, std::istream& in) {
  PanelMesh m;
  std::string line;
  int ln = 0, facet_line = 0;
  std::vector<int> loop;
  enum class At { kSolid, kFacets, kFacet, kLoop, kLoopEnd, kEnd } at = At::kSolid;
  while (std::getline(in, line)) {
    ++ln;
    std::istringstream is(line);
    std::string w;
    if (!(is >> w)) continue;
    auto expect = [&](bool ok, const char* what) {
      if (!ok) fail(path, ln, "unexpected '" + w + "' in ASCII STL: expected " + what);
    };
    if (w == "solid") {
      expect(at == At::kSolid, "the next facet keyword");
      at = At::kFacets;
    } else if (w == "facet") {
      expect(at == At::kFacets, at == At::kSolid ? "solid" : "endfacet before the next facet");
      facet_line = ln;
      loop.clear();
      at = At::kFacet;
    } else if (w == "outer") {
      expect(at == At::kFacet, "outer loop only after facet");
      at = At::kLoop;
    } else if (w == "vertex") {
      if (at != At::kLoop) fail(path, ln, "'vertex' outside an 'outer loop'");
      double x[3];
      if (!parse_doubles(is, x, 3)) fail(path, ln, "'vertex' needs three finite numbers");
      loop.push_back(m.add_vertex(Vec3(x[0], x[1], x[2])));
    } else if (w == "endloop") {
      expect(at == At::kLoop, "endloop only after an outer loop's vertices");
      if (loop.size() != 3)
        fail(path, facet_line, "facet has " + std::to_string(loop.size()) + " vertices; STL facets are triangles");
      m.add_panel(loop[0], loop[1], loop[2]);
      at = At::kLoopEnd;
    } else if (w == "endfacet") {
      expect(at == At::kLoopEnd, "endfacet only after endloop");
      at = At::kFacets;
    } else if (w == "endsolid") {
      expect(at == At::kFacets, "endsolid only between facets");
      at = At::kEnd;
    } else {
      fail(path, ln, "unexpected keyword '" + w + "' in ASCII STL",
           "expected solid, facet, outer loop, vertex, endloop, endfacet or endsolid");
    }
  }
  if (at != At::kEnd)
    fail(path, ln, at == At::kFacets || at == At::kSolid ? "file ends without endsolid (truncated?)"
                                                           : "file ends inside a facet (truncated?)");
  return m;
}

PanelMesh read_stl_binary(const std::string& path, const std::string& data) {
  if (data.size() < 84) fail(path, 0, "binary STL shorter than its 84-byte header");
  std::uint32_t n;
  std::memcpy(&n, data.data() + 80, 4);
  const std::size_t need = 84 + 50 * static_cast<std::size_t>(n);
  if (data.size() != need)
    fail(path, 0, "binary STL header announces " + std::to_string(n) + " triangles (" +
                      std::to_string(need) + " bytes) but the file has " +
                      std::to_string(data.size()) + " bytes");
  PanelMesh m;
  for (std::uint32_t t = 0; t < n; ++t) {
    const char* rec = data.data() + 84 + 50 * t + 12;  // skip the normal
    int id[3];
    for (int k = 0; k < 3; ++k) {
      float x[3];
      std::memcpy(x, rec + 12 * k, 12);
      if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
        fail(path, 0, "triangle " + std::to_string(t) + " has a non-finite coordinate");
      id[k] = m.add_vertex(Vec3(x[0], x[1], x[2]));
    }
    m.add_panel(id[0], id[1], id[2]);
  }
  return m;
}

}  // namespace

PanelMesh read_stl(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) fail(path, 0, "cannot open mesh file");
  std::string data((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  // "solid" at the start is not proof of ASCII (some binary headers start with it): also
  // require the binary size check to fail.
  bool binary = true;
  if (data.compare(0, 5, "solid") == 0 && data.size() >= 84) {
    std::uint32_t n;
    std::memcpy(&n, data.data() + 80, 4);
    binary = data.size() == 84 + 50 * static_cast<std::size_t>(n);
  } else if (data.compare(0, 5, "solid") == 0) {
    binary = false;
  }
  PanelMesh m;
  if (binary) {
    m = read_stl_binary(path, data);
  } else {
    std::istringstream in(data);
    m = read_stl_ascii(path, in);
  }
  finish(m, path);
  return m;
}

PanelMesh read_obj(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path, 0, "cannot open mesh file");
  PanelMesh m;
  std::string line;
  int ln = 0, comp = 0;
  bool any_face_in_comp = false;
  while (std::getline(in, line)) {
    ++ln;
    std::istringstream is(line);
    std::string w;
    if (!(is >> w) || w[0] == '#') continue;
    if (w == "v") {
      double x[3];
      if (!parse_doubles(is, x, 3)) fail(path, ln, "'v' needs three finite numbers");
      m.add_vertex(Vec3(x[0], x[1], x[2]));
    } else if (w == "f") {
      std::vector<int> ids;
      std::string tok;
      while (is >> tok) {
        const std::string head = tok.substr(0, tok.find('/'));
        long v = 0;
        try {
          std::size_t used = 0;
          v = std::stol(head, &used);
          if (used != head.size()) throw std::invalid_argument("trailing");
        } catch (const std::exception&) {
          fail(path, ln, "bad vertex reference '" + tok + "' in face");
        }
        const long nv = static_cast<long>(m.vertices.size());
        const long idx = v > 0 ? v - 1 : nv + v;
        if (v == 0 || idx < 0 || idx >= nv)
          fail(path, ln, "face refers to vertex " + std::to_string(v) + " but only " +
                             std::to_string(nv) + " vertices are defined so far");
        ids.push_back(static_cast<int>(idx));
      }
      if (ids.size() < 3) fail(path, ln, "face needs at least three vertices");
      if (ids.size() == 4) {
        m.add_panel(ids[0], ids[1], ids[2], ids[3], comp);
      } else {
        for (std::size_t k = 1; k + 1 < ids.size(); ++k) m.add_panel(ids[0], ids[k], ids[k + 1], -1, comp);
      }
      any_face_in_comp = true;
    } else if (w == "o" || w == "g") {
      if (any_face_in_comp) { ++comp; any_face_in_comp = false; }
    }  // vn, vt, s, usemtl, mtllib: ignored
  }
  finish(m, path);
  return m;
}

PanelMesh read_mesh(const std::string& path) {
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes > kMaxMeshFileBytes)
    fail(path, 0, "mesh file of " + std::to_string(bytes) + " bytes is larger than the limit of 64 MiB");
  const std::string e = lower_ext(path);
  if (e == "stl") return read_stl(path);
  if (e == "obj") return read_obj(path);
  fail(path, 0, "unknown mesh format '." + e + "'", "supported: .stl (ASCII or binary), .obj");
}

}  // namespace rotorlab::panels
