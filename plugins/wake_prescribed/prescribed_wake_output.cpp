// Output of the prescribed wake: the filaments as a VTK snapshot (the kernel writes the series
// DIR/vtk/wake.pvd; ParaView: colour by gamma or age_deg) and one plot-ready CSV of all paths.
#include "prescribed_wake.hpp"

#include <rotorlab/conventions.hpp>
#include <rotorlab/error.hpp>
#include <rotorlab/output_file.hpp>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

using namespace rotorlab;

namespace {
// Circulation of the segment that starts at node k (0 at the last node) and its core radius.
double node_gamma(const PrescribedWake::Filament& f, Eigen::Index k) { return k < f.gamma.size() ? f.gamma(k) : 0.0; }
double node_core(const PrescribedWake::Filament& f, Eigen::Index k) {
  return k < f.core.size() ? f.core(k) : f.core(f.core.size() - 1);
}
}  // namespace

bool PrescribedWake::snapshot(const Scene&, VtkDataset& out) const {
  out = VtkDataset(VtkDataset::Kind::kPolyData);
  std::vector<double> node[3], line[3];  // gamma, core, age_deg per node; rotor, blade, tip per filament
  for (const auto& f : filaments_) {
    std::vector<std::int64_t> ids;
    for (Eigen::Index k = 0; k < f.points.cols(); ++k) {
      ids.push_back(out.add_point(f.points.col(k)));
      node[0].push_back(node_gamma(f, k));
      node[1].push_back(node_core(f, k));
      node[2].push_back(rad2deg(f.age(k)));
    }
    out.add_cell(VtkCellType::kPolyLine, ids);
    line[0].push_back(f.rotor);
    line[1].push_back(f.blade);
    line[2].push_back(f.root ? 0.0 : 1.0);
  }
  const char* node_names[3] = {"gamma", "core", "age_deg"};
  const char* line_names[3] = {"rotor", "blade", "tip"};
  for (int q = 0; q < 3; ++q) {
    out.add_point_array(node_names[q], 1, std::move(node[q]));
    out.add_cell_array(line_names[q], 1, std::move(line[q]));
  }
  return true;
}

void PrescribedWake::write_output(const std::string& dir, const Scene& scene) const {
  std::filesystem::create_directories(dir);
  // CSV: every node of every filament, with rotor-frame coordinates for x–y / r–z plots.
  std::ostringstream csv;
  csv << "rotor,blade,filament,age_deg,x,y,z,r_over_R,z_below_over_R,gamma,core\n" << std::setprecision(10);
  for (const auto& f : filaments_) {
    const RotorSetup& su = *scene.rotors[static_cast<std::size_t>(f.rotor)].setup;
    for (Eigen::Index k = 0; k < f.points.cols(); ++k) {
      const Vec3 x = f.points.col(k);
      const Vec3 d = x - su.hub;
      const double ax = d.dot(su.e3);
      const double rr = (d - ax * su.e3).norm();
      csv << su.name << "," << f.blade << "," << (f.root ? "root" : "tip") << "," << rad2deg(f.age(k)) << ","
          << x.x() << "," << x.y() << "," << x.z() << "," << rr / su.radius << "," << -ax / su.radius << ","
          << node_gamma(f, k) << "," << node_core(f, k) << "\n";
    }
  }
  write_file_atomic((std::filesystem::path(dir) / "tip_vortex_paths.csv").string(), csv.str());
}
