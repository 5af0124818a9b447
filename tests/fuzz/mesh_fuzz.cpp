// mesh_fuzz — libFuzzer target for the panel-mesh readers of the vortex_panels plugin
// (plugins/body_vortex_panels/mesh_io.cpp): the input is read as `mesh.stl` (binary or ASCII STL)
// and as `mesh.obj`, through read_mesh as a body's `mesh:` file is read, vertex merging and
// outward orientation included.
#include "fuzz_support.hpp"
#include "mesh_io.hpp"

using namespace rotorlab;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::read_as({"mesh.stl", "mesh.obj"}, data, size, [](const std::string& path) {
    volatile int panels = panels::read_mesh(path).size();
    (void)panels;
  });
  return 0;
}
