#include <rotorlab/airfoil.hpp>
#include "airfoil/c81.hpp"
#include "config/text_file.hpp"
#include <rotorlab/conventions.hpp>
#include <rotorlab/error.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace rotorlab {

AirfoilTable::AirfoilTable(std::string name, std::vector<Polar> polars, bool prandtl_glauert)
    : name_(std::move(name)), polars_(std::move(polars)), prandtl_glauert_(prandtl_glauert) {
  std::sort(polars_.begin(), polars_.end(),
            [](const Polar& a, const Polar& b) { return a.mach < b.mach; });
}

namespace {

double wrap(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a < 0) a += 2.0 * kPi;
  return a - kPi;
}

AirfoilCoefficients interp(const AirfoilTable::Polar& p, double a) {
  const auto& x = p.alpha;
  const std::size_t n = x.size();
  // periodic: between the last point and the first one + 2π
  std::size_t i0, i1;
  double x0, x1;
  if (a < x.front() || a >= x.back()) {
    i0 = n - 1;
    i1 = 0;
    x0 = x.back();
    x1 = x.front() + 2.0 * kPi;
    if (a < x.front()) a += 2.0 * kPi;
  } else {
    i1 = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), a) - x.begin());
    i0 = i1 - 1;
    x0 = x[i0];
    x1 = x[i1];
  }
  const double w = x1 > x0 ? (a - x0) / (x1 - x0) : 0.0;
  AirfoilCoefficients c;
  c.cl = p.cl[i0] + w * (p.cl[i1] - p.cl[i0]);
  c.cd = p.cd[i0] + w * (p.cd[i1] - p.cd[i0]);
  c.cm = p.cm[i0] + w * (p.cm[i1] - p.cm[i0]);
  return c;
}

}  // namespace

AirfoilCoefficients AirfoilTable::at(double alpha, double mach) const {
  const double a = wrap(alpha);
  if (polars_.size() == 1) {
    AirfoilCoefficients c = interp(polars_.front(), a);
    if (prandtl_glauert_ && std::abs(a) <= deg2rad(20.0)) {
      const double m = std::min(std::abs(mach), 0.95), mt = std::min(polars_.front().mach, 0.95);
      c.cl *= std::sqrt(1.0 - mt * mt) / std::sqrt(1.0 - m * m);
    }
    return c;
  }
  if (mach <= polars_.front().mach) return interp(polars_.front(), a);
  if (mach >= polars_.back().mach) return interp(polars_.back(), a);
  std::size_t j = 1;
  while (polars_[j].mach < mach) ++j;
  const Polar &lo = polars_[j - 1], &hi = polars_[j];
  const double w = (mach - lo.mach) / (hi.mach - lo.mach);
  const AirfoilCoefficients c0 = interp(lo, a), c1 = interp(hi, a);
  return {c0.cl + w * (c1.cl - c0.cl), c0.cd + w * (c1.cd - c0.cd), c0.cm + w * (c1.cm - c0.cm)};
}

double AirfoilTable::lift_slope(double alpha0, double mach) const {
  const double h = deg2rad(1.0);
  return (at(alpha0 + h, mach).cl - at(alpha0 - h, mach).cl) / (2.0 * h);
}

namespace {

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : line) {
    if (ch == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (ch != ' ' && ch != '\t' && ch != '\r') {
      cur += ch;
    }
  }
  out.push_back(cur);
  return out;
}

}  // namespace

AirfoilTable read_csv_airfoil(const std::string& path, std::istream& in) {
  auto fail = [&](int line, const std::string& msg, const std::string& hint = "") -> void {
    throw ConfigError(Diagnostic{SourceLocation{path, line, 1}, "", msg, hint});
  };
  std::string line;
  int ln = 0;
  std::vector<std::string> header;
  std::map<double, AirfoilTable::Polar> polars;
  int ia = -1, il = -1, id = -1, im = -1, iM = -1;
  int rows = 0, header_ln = 0;
  while (std::getline(in, line)) {
    ++ln;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    auto cols = split_csv(line);
    if (header.empty()) {
      header = cols;
      header_ln = ln;
      for (std::size_t i = 0; i < cols.size(); ++i) {
        const std::string& h = cols[i];
        if (h == "alpha_deg") ia = static_cast<int>(i);
        else if (h == "cl") il = static_cast<int>(i);
        else if (h == "cd") id = static_cast<int>(i);
        else if (h == "cm") im = static_cast<int>(i);
        else if (h == "mach") iM = static_cast<int>(i);
      }
      if (ia < 0 || il < 0 || id < 0)
        fail(ln, "airfoil table header must name columns alpha_deg, cl and cd",
             "optional columns: cm, mach; got: " + line);
      continue;
    }
    if (cols.size() != header.size())
      fail(ln, "expected " + std::to_string(header.size()) + " values, got " + std::to_string(cols.size()));
    std::vector<double> v(cols.size());
    for (std::size_t i = 0; i < cols.size(); ++i) {
      try {
        std::size_t pos = 0;
        v[i] = std::stod(cols[i], &pos);
        if (pos != cols[i].size() || !std::isfinite(v[i])) throw std::invalid_argument("x");
      } catch (...) {
        fail(ln, "'" + cols[i] + "' is not a number (column " + header[i] + ")");
      }
    }
    if (v[static_cast<std::size_t>(id)] < 0.0)
      fail(ln, "cd must not be negative, got " + cols[static_cast<std::size_t>(id)]);
    for (int ic : {il, id, im})
      if (ic >= 0 && !(std::abs(v[static_cast<std::size_t>(ic)]) <= kMaxSectionCoefficient))
        fail(ln, header[static_cast<std::size_t>(ic)] + " = " + cols[static_cast<std::size_t>(ic)] +
                     " lies outside [-10, 10], beyond any section coefficient");
    const double mach = iM >= 0 ? v[static_cast<std::size_t>(iM)] : 0.0;
    if (!(mach >= 0.0 && mach < 1.0)) fail(ln, "mach = " + cols[static_cast<std::size_t>(iM)] + " must lie in [0, 1)");
    auto& p = polars[mach];
    p.mach = mach;
    const double a = deg2rad(v[static_cast<std::size_t>(ia)]);
    if (v[static_cast<std::size_t>(ia)] < -180.0 || v[static_cast<std::size_t>(ia)] > 180.0)
      fail(ln, "alpha_deg must lie in [-180, 180]");
    if (!p.alpha.empty() && a <= p.alpha.back())
      fail(ln, "alpha_deg must increase within one Mach number");
    p.alpha.push_back(a);
    p.cl.push_back(v[static_cast<std::size_t>(il)]);
    p.cd.push_back(v[static_cast<std::size_t>(id)]);
    p.cm.push_back(im >= 0 ? v[static_cast<std::size_t>(im)] : 0.0);
    ++rows;
  }
  if (header.empty() || rows == 0)  // at the header, or at line 1 of a file without one
    fail(header.empty() ? 1 : header_ln, "airfoil table has no data rows");
  std::vector<AirfoilTable::Polar> list;
  for (auto& [m, p] : polars) {
    if (p.alpha.size() < 2) fail(ln, "each Mach number needs at least two rows");
    // If the table stops at ±180 exactly, drop the duplicate endpoint of the periodic range.
    if (std::abs(p.alpha.back() - kPi) < 1e-9 && std::abs(p.alpha.front() + kPi) < 1e-9) {
      p.alpha.pop_back();
      p.cl.pop_back();
      p.cd.pop_back();
      p.cm.pop_back();
    }
    if (p.alpha.back() - p.alpha.front() < deg2rad(300.0))
      fail(ln, "airfoil table must cover the full -180..180 deg range (blades see reverse flow)",
           "extend it, e.g. with tools/make_airfoil_tables.py (Viterna-Corrigan)");
    list.push_back(std::move(p));
  }
  std::string name = path;
  const auto slash = name.find_last_of('/');
  if (slash != std::string::npos) name = name.substr(slash + 1);
  return AirfoilTable(name, std::move(list), true);
}

AirfoilTable AirfoilTable::read(const std::string& path) {
  std::istringstream in(read_text_file(path, kMaxAirfoilBytes, "airfoil table"));
  if (is_c81_file(path)) return read_c81_airfoil(path, in);  // airfoil/c81.cpp
  return read_csv_airfoil(path, in);
}

}  // namespace rotorlab
