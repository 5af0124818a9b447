// rotorlab/airfoil.hpp — two-dimensional airfoil coefficient tables C_l, C_d, C_m (α, M).
//
// A table gives section lift, drag and quarter-chord moment coefficients over the full angle-of-
// attack range −180°…180° (blades see reverse flow) at one or more Mach numbers. Lookup is linear
// in α (periodic, 360°) and linear in Mach between tabulated Mach numbers (clamped outside).
//
// Compressibility: a table measured at a single Mach number M_t is corrected to the local Mach
// number M with the Prandtl–Glauert rule, C_l(α, M) = C_l(α, M_t) · β_t / β, β = sqrt(1 − M²)
// (Glauert 1928; reference study §2.7), applied only in the attached-flow range |α| ≤ 20° and
// with M clamped at 0.95. Multi-Mach tables (C81) are interpolated and not corrected.
//
// File formats (docs/airfoils.md):
//  * CSV: `#` comment lines, then a header naming columns alpha_deg, cl, cd and optionally cm and
//    mach; one row per (mach, alpha). Rows of one Mach number must have increasing alpha.
//  * C81 (CAMRAD/RCAS/DUST format) — see the C81 reader.
// Malformed files raise ConfigError with file:line, and so do coefficients of magnitude above
// kMaxSectionCoefficient (no section, flapped or stalled, reaches |C_l| = 10; a flat plate normal
// to the flow has C_d ≈ 2), which would otherwise overflow the blade loads without a NaN.
#pragma once
#include <rotorlab/export.hpp>

#include <string>
#include <vector>

namespace rotorlab {

/// Largest |C_l|, |C_d|, |C_m| a table may hold.
inline constexpr double kMaxSectionCoefficient = 10.0;

/// Section coefficients at one (α, M).
struct AirfoilCoefficients {
  double cl = 0.0;
  double cd = 0.0;
  double cm = 0.0;
};

class ROTORLAB_API AirfoilTable {
 public:
  /// One Mach number's polar: angles [rad], strictly increasing, spanning ≈ −π…π.
  struct Polar {
    double mach = 0.0;
    std::vector<double> alpha, cl, cd, cm;
  };

  AirfoilTable() = default;
  AirfoilTable(std::string name, std::vector<Polar> polars, bool prandtl_glauert = true);

  /// Reads a CSV or C81 table (chosen by content); throws ConfigError with file:line, also when
  /// the path is not a regular file or is larger than 16 MiB.
  static AirfoilTable read(const std::string& path);

  /// Coefficients at angle of attack α [rad] (any value; wrapped to −π…π) and Mach number M.
  AirfoilCoefficients at(double alpha, double mach) const;

  const std::string& name() const { return name_; }
  const std::vector<Polar>& polars() const { return polars_; }
  bool prandtl_glauert() const { return prandtl_glauert_; }
  void set_prandtl_glauert(bool on) { prandtl_glauert_ = on; }
  /// Lift-curve slope dC_l/dα [1/rad] at α = α0, M, by central difference over ±1°.
  double lift_slope(double alpha0, double mach) const;

 private:
  std::string name_;
  std::vector<Polar> polars_;
  bool prandtl_glauert_ = true;
};

}  // namespace rotorlab
