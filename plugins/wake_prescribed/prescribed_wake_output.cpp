// Output of the prescribed wake: one legacy-VTK polyline file per rotor (ParaView: open
// wake/<rotor>_filaments.vtk, colour by gamma or age_deg) and one plot-ready CSV of all paths.
#include "prescribed_wake.hpp"

#include <rotorlab/conventions.hpp>
#include <rotorlab/error.hpp>
#include <rotorlab/output_file.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

using namespace rotorlab;


void PrescribedWake::write_output(const std::string& dir, const Scene& scene) const {
  std::filesystem::create_directories(dir);
  // CSV: every node of every filament, with rotor-frame coordinates for x–y / r–z plots.
  std::ostringstream csv;
  csv << "# prescribed_wake filament nodes at t = " << scene.time << " s; r_over_R: distance from the "
      << "shaft axis / R; z_below_over_R: distance below the disk along -e3 / R (as in Caradonna & "
      << "Tung fig. 9); gamma: circulation of the segment starting at this node (0 at the last node)\n";
  csv << "rotor,blade,filament,age_deg,x,y,z,r_over_R,z_below_over_R,gamma,core\n"
      << std::setprecision(10);
  for (std::size_t i = 0; i < rotors_.size(); ++i) {
    const RotorSetup& su = *scene.rotors[i].setup;
    std::ostringstream pts, lines, gam, core, age;
    long np = 0, nl = 0, nconn = 0;
    for (const auto& f : filaments_) {
      if (f.rotor != static_cast<int>(i)) continue;
      const Eigen::Index m = f.points.cols();
      lines << m;
      for (Eigen::Index k = 0; k < m; ++k) {
        const Vec3 x = f.points.col(k);
        const Vec3 d = x - su.hub;
        const double ax = d.dot(su.e3);
        const double rr = (d - ax * su.e3).norm();
        const double g = k < f.gamma.size() ? f.gamma(k) : 0.0;
        const double c = k < f.core.size() ? f.core(k) : f.core(f.core.size() - 1);
        pts << x.x() << " " << x.y() << " " << x.z() << "\n";
        gam << g << "\n";
        core << c << "\n";
        age << rad2deg(f.age(k)) << "\n";
        lines << " " << np + k;
        csv << su.name << "," << f.blade << "," << (f.root ? "root" : "tip") << "," << rad2deg(f.age(k))
            << "," << x.x() << "," << x.y() << "," << x.z() << "," << rr / su.radius << ","
            << -ax / su.radius << "," << g << "," << c << "\n";
      }
      lines << "\n";
      np += m;
      ++nl;
      nconn += m + 1;
    }
    std::ostringstream vtk;
    vtk << "# vtk DataFile Version 3.0\nrotorlab prescribed_wake rotor " << su.name << " t = " << scene.time
        << "\nASCII\nDATASET POLYDATA\nPOINTS " << np << " double\n"
        << pts.str() << "LINES " << nl << " " << nconn << "\n" << lines.str()
        << "POINT_DATA " << np << "\nSCALARS gamma double 1\nLOOKUP_TABLE default\n" << gam.str()
        << "SCALARS core double 1\nLOOKUP_TABLE default\n" << core.str()
        << "SCALARS age_deg double 1\nLOOKUP_TABLE default\n" << age.str();
    write_file_atomic((std::filesystem::path(dir) / (su.name + "_filaments.vtk")).string(), vtk.str());
  }
  write_file_atomic((std::filesystem::path(dir) / "tip_vortex_paths.csv").string(), csv.str());
}
