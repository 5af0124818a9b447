// airfoil/c81.cpp — C81 airfoil-table reader and writer (see c81.hpp).
#include "airfoil/c81.hpp"

#include <rotorlab/conventions.hpp>
#include <rotorlab/error.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

namespace rotorlab {

namespace {

struct Table {  // one of CL, CD, CM: values(alpha index, mach index)
  std::vector<double> mach, alpha;
  std::vector<std::vector<double>> v;
};

class Reader {
 public:
  Reader(const std::string& path, std::istream& in) : path_(path), in_(in) {}
  [[noreturn]] void fail(const std::string& msg, const std::string& hint = "") const {
    throw ConfigError(Diagnostic{SourceLocation{path_, std::max(line_, 1), 1}, "", msg, hint});  // line 1 if empty
  }
  bool next(std::string& s) {
    while (std::getline(in_, s)) {
      ++line_;
      if (!s.empty() && s.back() == '\r') s.pop_back();
      if (s.find_first_not_of(" \t") != std::string::npos) return true;
    }
    return false;
  }
  std::string need(const std::string& what) {
    std::string s;
    if (!next(s)) fail("C81 table ends early: expected " + what);
    return s;
  }
  /// n numbers from one line: fixed 7-column fields starting at column `skip`·7, or tokens.
  std::vector<double> numbers(const std::string& s, int n, int skip, const std::string& what) {
    std::vector<double> v;
    bool ok = true;
    for (int k = 0; k < n && ok; ++k) {
      const std::size_t at = static_cast<std::size_t>(7 * (k + skip));
      if (at >= s.size()) { ok = false; break; }
      ok = parse(s.substr(at, 7), v);
    }
    const std::size_t end = static_cast<std::size_t>(7 * (n + skip));
    if (ok && (end >= s.size() || s.find_first_not_of(" \t", end) == std::string::npos)) return v;
    // Whitespace-separated fallback.
    std::istringstream is(s);
    std::vector<std::string> tok;
    for (std::string t; is >> t;) tok.push_back(t);
    const int want = n + (skip && tok.size() == static_cast<std::size_t>(n + skip) ? skip : 0);
    if (tok.size() != static_cast<std::size_t>(want))
      fail("C81: expected " + std::to_string(n) + " value(s) (" + what + "), got '" + s + "'",
           "fields are 7 columns wide (F7.0), 9 per line after a 7-column label");
    v.clear();
    for (int k = want - n; k < want; ++k)
      if (!parse(tok[static_cast<std::size_t>(k)], v))
        fail("C81: '" + tok[static_cast<std::size_t>(k)] + "' is not a number (" + what + ")");
    return v;
  }
  /// A list of n values over continuation lines of 9 (first line has `skip` label fields).
  std::vector<double> list(int n, bool labelled, double* label, const std::string& what) {
    std::vector<double> out;
    std::string s = need(what);
    int per = std::min(n, 9);
    if (labelled) {
      std::vector<double> v = numbers(s, per + 1, 0, what);
      *label = v[0];
      out.assign(v.begin() + 1, v.end());
    } else {
      out = numbers(s, per, 1, what);
    }
    while (static_cast<int>(out.size()) < n) {
      s = need(what + " (continuation line)");
      const int m = std::min(n - static_cast<int>(out.size()), 9);
      const std::vector<double> v = numbers(s, m, 1, what);
      out.insert(out.end(), v.begin(), v.end());
    }
    return out;
  }
  Table table(int nm, int na, const std::string& name) {
    Table t;
    t.mach = list(nm, false, nullptr, name + " Mach numbers");
    for (std::size_t k = 1; k < t.mach.size(); ++k)
      if (!(t.mach[k] > t.mach[k - 1])) fail("C81 " + name + ": Mach numbers must increase");
    for (double m : t.mach)
      if (!(m >= 0.0 && m < 1.0)) fail("C81 " + name + ": Mach number " + std::to_string(m) + " must lie in [0, 1)");
    for (int i = 0; i < na; ++i) {
      double a = 0.0;
      t.v.push_back(list(nm, true, &a, name + " row " + std::to_string(i + 1) + " of " + std::to_string(na)));
      for (double x : t.v.back()) {
        if (name == "CD" && x < 0.0) fail("C81 CD: drag coefficient must not be negative, got " + std::to_string(x));
        if (!(std::abs(x) <= kMaxSectionCoefficient))
          fail("C81 " + name + ": " + std::to_string(x) + " lies outside [-10, 10], beyond any section coefficient");
      }
      if (!t.alpha.empty() && !(a > t.alpha.back())) fail("C81 " + name + ": angles must increase");
      t.alpha.push_back(a);
    }
    return t;
  }
  int line() const { return line_; }

 private:
  static bool parse(const std::string& f, std::vector<double>& v) {
    const auto b = f.find_first_not_of(" \t");
    if (b == std::string::npos) return false;
    const auto e = f.find_last_not_of(" \t");
    const std::string t = f.substr(b, e - b + 1);
    char* end = nullptr;
    const double x = std::strtod(t.c_str(), &end);
    if (end != t.c_str() + t.size() || !std::isfinite(x)) return false;
    v.push_back(x);
    return true;
  }
  std::string path_;
  std::istream& in_;
  int line_ = 0;
};

double wrap_deg(double a) {
  a = std::fmod(a + 180.0, 360.0);
  if (a < 0.0) a += 360.0;
  return a - 180.0;  // [−180, 180)
}

/// Linear interpolation in x (clamped) of y.
double lerp(const std::vector<double>& x, const std::vector<double>& y, double q) {
  if (x.size() == 1 || q <= x.front()) return y.front();
  if (q >= x.back()) return y.back();
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), q) - x.begin());
  const double w = (q - x[i - 1]) / (x[i] - x[i - 1]);
  return y[i - 1] + w * (y[i] - y[i - 1]);
}

/// Table value at (α [deg, wrapped], Mach): periodic linear in α, clamped linear in Mach.
double sample(const Table& t, const std::vector<double>& alpha_wrapped,
              const std::vector<std::size_t>& order, double a, double m) {
  std::vector<double> col(t.mach.size());
  for (std::size_t j = 0; j < t.mach.size(); ++j) {
    // periodic interpolation in α over the sorted, wrapped angles
    const std::size_t n = order.size();
    std::size_t hi = 0;
    while (hi < n && alpha_wrapped[order[hi]] < a) ++hi;
    double x0, x1, y0, y1;
    if (hi < n && alpha_wrapped[order[hi]] == a) { col[j] = t.v[order[hi]][j]; continue; }
    if (hi == 0 || hi == n) {
      x0 = alpha_wrapped[order[n - 1]] - (hi == 0 ? 360.0 : 0.0);
      x1 = alpha_wrapped[order[0]] + (hi == n ? 360.0 : 0.0);
      y0 = t.v[order[n - 1]][j];
      y1 = t.v[order[0]][j];
    } else {
      x0 = alpha_wrapped[order[hi - 1]]; x1 = alpha_wrapped[order[hi]];
      y0 = t.v[order[hi - 1]][j]; y1 = t.v[order[hi]][j];
    }
    col[j] = x1 > x0 ? y0 + (a - x0) / (x1 - x0) * (y1 - y0) : y0;
  }
  return lerp(t.mach, col, m);
}

}  // namespace

bool is_c81_file(const std::string& path) {
  if (path.size() > 4) {
    std::string ext = path.substr(path.size() - 4);
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    if (ext == ".c81") return true;
    if (ext == ".csv") return false;
  }
  std::ifstream in(path);
  std::string s;
  while (std::getline(in, s)) {
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) continue;
    return s[b] != '#' && s.find(',') == std::string::npos;
  }
  return false;
}

AirfoilTable read_c81_airfoil(const std::string& path, std::istream& in) {
  Reader r(path, in);
  std::string head;
  if (!r.next(head)) r.fail("C81 table is empty");
  std::string name = head.substr(0, std::min<std::size_t>(30, head.size()));
  name.erase(name.find_last_not_of(" \t") + 1);
  std::vector<int> n;
  {
    std::istringstream is(head.size() > 30 ? head.substr(30) : std::string());
    bool joined = false;  // a token longer than 2 digits: strict 6I2 with run-together counts
    for (std::string tok; is >> tok;) {
      joined = joined || tok.size() > 2;
      char* end = nullptr;
      const long v = std::strtol(tok.c_str(), &end, 10);
      if (*end != '\0') r.fail("C81 header: count '" + tok + "' is not a number");
      n.push_back(static_cast<int>(v));
    }
    if (n.size() != 6 && joined && head.size() >= 42) {
      n.clear();
      for (int k = 0; k < 6; ++k) {
        const std::string f = head.substr(30 + 2 * k, 2);
        char* end = nullptr;
        const long v = std::strtol(f.c_str(), &end, 10);
        if (end == f.c_str()) r.fail("C81 header: count " + std::to_string(k + 1) + " is not a number");
        n.push_back(static_cast<int>(v));
      }
    }
  }
  if (n.size() != 6)
    r.fail("C81 header must give a 30-character name and 6 counts (NML NAL NMD NAD NMM NAM)",
           "got '" + head + "'");
  for (int k = 0; k < 6; ++k)
    if (n[k] < 1 || (k % 2 == 1 && n[k] < 2))
      r.fail("C81 header: counts must be >= 1 (Mach) and >= 2 (angles), got '" + head + "'");
  const Table cl = r.table(n[0], n[1], "CL"), cd = r.table(n[2], n[3], "CD"), cm = r.table(n[4], n[5], "CM");
  // Wrapped, sorted angles of each table; union of angles and Mach numbers.
  auto prep = [&](const Table& t, std::vector<double>& w, std::vector<std::size_t>& order) {
    w.clear();
    for (double a : t.alpha) w.push_back(wrap_deg(a));
    order.resize(w.size());
    for (std::size_t i = 0; i < w.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return w[a] < w[b]; });
    for (std::size_t i = 1; i < order.size(); ++i)
      if (w[order[i]] == w[order[i - 1]] &&
          std::abs(t.alpha[order[i]] - t.alpha[order[i - 1]]) < 1e-9)
        r.fail("C81: repeated angle");
    const double span = t.alpha.back() - t.alpha.front();
    if (span < 300.0)
      r.fail("C81 table must cover the full -180..180 deg range (blades see reverse flow); it "
             "spans " + std::to_string(span) + " deg",
             "extend it, e.g. with tools/make_airfoil_tables.py (Viterna-Corrigan)");
  };
  std::vector<double> wl, wd, wm;
  std::vector<std::size_t> ol, od, om;
  prep(cl, wl, ol);
  prep(cd, wd, od);
  prep(cm, wm, om);
  std::vector<double> machs = cl.mach;
  machs.insert(machs.end(), cd.mach.begin(), cd.mach.end());
  machs.insert(machs.end(), cm.mach.begin(), cm.mach.end());
  std::sort(machs.begin(), machs.end());
  machs.erase(std::unique(machs.begin(), machs.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }), machs.end());
  std::vector<double> alphas;
  for (const auto* w : {&wl, &wd, &wm}) alphas.insert(alphas.end(), w->begin(), w->end());
  std::sort(alphas.begin(), alphas.end());
  alphas.erase(std::unique(alphas.begin(), alphas.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }), alphas.end());
  std::vector<AirfoilTable::Polar> polars;
  for (double m : machs) {
    AirfoilTable::Polar p;
    p.mach = m;
    for (double a : alphas) {
      p.alpha.push_back(deg2rad(a));
      p.cl.push_back(sample(cl, wl, ol, a, m));
      p.cd.push_back(sample(cd, wd, od, a, m));
      p.cm.push_back(sample(cm, wm, om, a, m));
    }
    polars.push_back(std::move(p));
  }
  std::string file = path;
  if (const auto slash = file.find_last_of('/'); slash != std::string::npos) file = file.substr(slash + 1);
  return AirfoilTable(name.empty() ? file : name, std::move(polars), machs.size() == 1);
}

namespace {
std::string f7(double x) {
  char b[32];
  for (int prec = 4; prec >= 0; --prec) {
    std::snprintf(b, sizeof b, "%7.*f", prec, x);
    if (std::string(b).size() <= 7) return b;
  }
  throw Error("C81 writer: value " + std::to_string(x) + " does not fit 7 columns");
}
void row(std::ostream& out, const std::string& label, const std::vector<double>& v) {
  out << label;
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (k > 0 && k % 9 == 0) out << "\n       ";
    out << f7(v[k]);
  }
  out << "\n";
}
}  // namespace

void write_c81_airfoil(const AirfoilTable& t, std::ostream& out) {
  const auto& ps = t.polars();
  if (ps.empty()) throw Error("C81 writer: empty table");
  const std::vector<double>& a = ps.front().alpha;
  for (const auto& p : ps)
    if (p.alpha != a) throw Error("C81 writer: all Mach numbers need the same angles");
  const int nm = static_cast<int>(ps.size()), na = static_cast<int>(a.size());
  if (nm > 99 || na > 99) throw Error("C81 writer: more than 99 Mach numbers or angles (6I2 header)");
  std::string name = t.name().substr(0, 30);
  name.resize(30, ' ');
  char counts[80];
  std::snprintf(counts, sizeof counts, "%2d%2d%2d%2d%2d%2d", nm, na, nm, na, nm, na);
  out << name << counts << "\n";
  std::vector<double> machs;
  for (const auto& p : ps) machs.push_back(p.mach);
  for (int c = 0; c < 3; ++c) {
    row(out, "       ", machs);
    for (int i = 0; i < na; ++i) {
      std::vector<double> v;
      for (const auto& p : ps) v.push_back(c == 0 ? p.cl[i] : c == 1 ? p.cd[i] : p.cm[i]);
      row(out, f7(rad2deg(a[static_cast<std::size_t>(i)])), v);
    }
  }
}

}  // namespace rotorlab
