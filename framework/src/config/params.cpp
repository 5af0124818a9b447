#include <rotorlab/params.hpp>

#include "config/diagnostics.hpp"
#include "config/validate.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <sstream>

namespace rotorlab {

const char* to_string(ParamType t) {
  switch (t) {
    case ParamType::Bool: return "bool";
    case ParamType::Int: return "int";
    case ParamType::Double: return "double";
    case ParamType::String: return "string";
    case ParamType::Path: return "path";
    case ParamType::Vec3: return "vec3";
    case ParamType::DoubleList: return "list of double";
    case ParamType::DoubleTable: return "table (list of rows)";
    case ParamType::StringList: return "list of string";
  }
  return "?";
}

ParamBuilder ParamSchema::add(ParamSpec s) {
  for (auto& x : specs_)
    if (x.name == s.name) {
      x = std::move(s);
      return ParamBuilder(x);
    }
  specs_.push_back(std::move(s));
  return ParamBuilder(specs_.back());
}

const ParamSpec* ParamSchema::find(const std::string& name) const {
  for (const auto& s : specs_)
    if (s.name == name) return &s;
  return nullptr;
}

const std::vector<std::string>& ParamSchema::reserved_keys() {
  static const std::vector<std::string> k{"type"};
  return k;
}

SourceLocation Params::location(const std::string& key) const {
  auto it = locs_.find(key);
  return it == locs_.end() ? block_loc_ : it->second;
}

void Params::fail(const std::string& key, const std::string& message, const std::string& hint) const {
  const std::string path = component_.empty() ? key : component_ + "." + key;
  throw ConfigError(Diagnostic{location(key), path, message, hint});
}

void Params::set(const std::string& key, ParamValue v, SourceLocation loc) {
  values_[key] = std::move(v);
  locs_[key] = std::move(loc);
}

bool parse_double(const std::string& s, double& out) {
  if (s.empty()) return false;
  std::istringstream is(s);
  is >> out;
  return !is.fail() && is.eof() && std::isfinite(out);
}

namespace {

bool ends_with(const std::string& s, const std::string& suf) {
  return s.size() >= suf.size() && s.compare(s.size() - suf.size(), suf.size(), suf) == 0;
}

enum class IntParse { Ok, NotAnInteger, TooLarge, TooSmall };

// An integer that fits C++ int: every ParamType::Int value is read as int by some plugin.
IntParse parse_int(const std::string& s, long& out) {
  std::size_t i = s.size() > 1 && (s[0] == '-' || s[0] == '+') ? 1 : 0;
  if (i == s.size()) return IntParse::NotAnInteger;
  for (std::size_t k = i; k < s.size(); ++k)
    if (s[k] < '0' || s[k] > '9') return IntParse::NotAnInteger;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), nullptr, 10);
  if ((errno == ERANGE && s[0] != '-') || v > std::numeric_limits<int>::max()) return IntParse::TooLarge;
  if (errno == ERANGE || v < std::numeric_limits<int>::min()) return IntParse::TooSmall;
  out = static_cast<long>(v);
  return IntParse::Ok;
}

std::string describe_node(const ConfigNode& n) {
  if (n.is_map()) return "a block";
  if (n.is_seq()) return "a list";
  if (n.is_null()) return "nothing";
  return "'" + n.scalar + "'";
}

std::string bounds_text(const ParamSpec& s) {
  std::ostringstream os;
  if (s.min && s.max)
    os << "in [" << *s.min << ", " << *s.max << "]";
  else if (s.min)
    os << (s.exclusive_min ? "> " : ">= ") << *s.min;
  else if (s.max)
    os << "<= " << *s.max;
  return os.str();
}

bool in_bounds(const ParamSpec& s, double v) {
  if (s.min && (s.exclusive_min ? v <= *s.min : v < *s.min)) return false;
  if (s.max && v > *s.max) return false;
  return true;
}

struct Checker {
  const ParamSpec& spec;
  const std::string& path;
  std::vector<Diagnostic>& diags;
  void error(const SourceLocation& loc, const std::string& msg, const std::string& hint = "") {
    diags.push_back(Diagnostic{loc, path, msg, hint});
  }
  bool number(const ConfigNode& n, double& v) {
    if (!n.is_scalar() || !parse_double(n.scalar, v)) {
      error(n.loc, "expected a number, got " + describe_node(n));
      return false;
    }
    if (!in_bounds(spec, v)) {
      std::ostringstream os;
      os << "value " << n.scalar << " is out of range: must be " << bounds_text(spec);
      error(n.loc, os.str());
      return false;
    }
    return true;
  }
  bool number_list(const ConfigNode& n, std::vector<double>& out, std::optional<int> len) {
    if (!n.is_seq()) {
      error(n.loc, "expected a list of numbers, got " + describe_node(n),
            len ? "write it as [" + std::string(*len == 3 ? "x, y, z" : "a, b, ...") + "]" : "");
      return false;
    }
    if (len && static_cast<int>(n.seq.size()) != *len) {
      error(n.loc, "expected " + std::to_string(*len) + " values, got " +
                       std::to_string(n.seq.size()));
      return false;
    }
    bool ok = true;
    for (const auto& x : n.seq) {
      double v = 0.0;
      if (number(x, v))
        out.push_back(v);
      else
        ok = false;
    }
    return ok;
  }
};

}  // namespace

Params validate_block(const ConfigNode& block, const ParamSchema& schema, const std::string& path,
                      std::vector<Diagnostic>& diags, const std::vector<std::string>& skip) {
  Params p(path, block.loc);
  const double deg = std::acos(-1.0) / 180.0;
  std::vector<std::string> names;
  for (const auto& s : schema.specs()) names.push_back(s.name);
  auto full = [&](const std::string& k) { return path.empty() ? k : path + "." + k; };

  if (!block.is_map() && !block.is_null()) {
    diags.push_back(Diagnostic{block.loc, path, "expected a block of parameters, got " +
                                                    describe_node(block), ""});
    return p;
  }
  for (const auto& e : block.map) {
    if (std::find(skip.begin(), skip.end(), e.key) != skip.end()) continue;
    const ParamSpec* spec = schema.find(e.key);
    if (!spec) {
      diags.push_back(Diagnostic{e.key_loc, full(e.key), "unknown key",
                                 names.empty() ? std::string("this block takes no parameters")
                                               : suggestion(e.key, names, "valid keys")});
      continue;
    }
    const std::string kp = full(e.key);
    Checker c{*spec, kp, diags};
    const ConfigNode& n = e.value;
    const double scale = ends_with(spec->name, "_deg") ? deg : 1.0;
    switch (spec->type) {
      case ParamType::Bool:
        if (n.is_scalar() && (n.scalar == "true" || n.scalar == "false"))
          p.set(e.key, n.scalar == "true", n.loc);
        else
          c.error(n.loc, "expected true or false, got " + describe_node(n));
        break;
      case ParamType::Int: {
        long v = 0;
        const IntParse r = n.is_scalar() ? parse_int(n.scalar, v) : IntParse::NotAnInteger;
        if (r == IntParse::NotAnInteger) {
          c.error(n.loc, "expected an integer, got " + describe_node(n));
        } else if ((r == IntParse::TooLarge && !spec->max) || (r == IntParse::TooSmall && !spec->min)) {
          const std::string what = r == IntParse::TooLarge ? "<= " + std::to_string(std::numeric_limits<int>::max())
                                                           : ">= " + std::to_string(std::numeric_limits<int>::min());
          c.error(n.loc, "value " + n.scalar + " is out of range: must be " + what + " (the range of int)");
        } else if (r != IntParse::Ok || !in_bounds(*spec, static_cast<double>(v))) {
          c.error(n.loc, "value " + n.scalar + " is out of range: must be " + bounds_text(*spec));
        } else {
          p.set(e.key, v, n.loc);
        }
        break;
      }
      case ParamType::Double: {
        double v = 0.0;
        if (c.number(n, v)) p.set(e.key, v * scale, n.loc);
        break;
      }
      case ParamType::String:
      case ParamType::Path: {
        if (!n.is_scalar()) {
          c.error(n.loc, "expected a string, got " + describe_node(n));
          break;
        }
        if (!spec->choices.empty() &&
            std::find(spec->choices.begin(), spec->choices.end(), n.scalar) == spec->choices.end()) {
          c.error(n.loc, "'" + n.scalar + "' is not a valid choice",
                  suggestion(n.scalar, spec->choices, "valid choices"));
          break;
        }
        std::string v = n.scalar;
        if (spec->type == ParamType::Path) {
          namespace fs = std::filesystem;
          fs::path fp(v);
          if (fp.is_relative() && !n.loc.file.empty() && n.loc.file[0] != '<')
            fp = fs::path(n.loc.file).parent_path() / fp;
          v = fp.lexically_normal().string();
          std::error_code ec;
          const fs::file_status st = fs::status(fp, ec);
          if (!fs::exists(st))
            c.error(n.loc, "file not found: '" + v + "'", "paths are relative to the YAML file that names them");
          else if (!fs::is_regular_file(st))
            c.error(n.loc, "not a regular file: '" + v + "'", "name a file, not a directory, FIFO or device");
        }
        p.set(e.key, v, n.loc);
        break;
      }
      case ParamType::Vec3:
      case ParamType::DoubleList: {
        std::vector<double> v;
        if (c.number_list(n, v, spec->length)) {
          for (auto& x : v) x *= scale;
          p.set(e.key, v, n.loc);
        }
        break;
      }
      case ParamType::DoubleTable: {
        std::vector<std::vector<double>> rows;
        if (!n.is_seq()) {
          c.error(n.loc, "expected a list of rows, e.g. [[0.0, 1.0], [1.0, 2.0]]");
          break;
        }
        bool ok = true;
        for (const auto& r : n.seq) {
          std::vector<double> row;
          ok = c.number_list(r, row, spec->length) && ok;
          rows.push_back(row);
        }
        if (ok) p.set(e.key, rows, n.loc);
        break;
      }
      case ParamType::StringList: {
        std::vector<std::string> v;
        const std::vector<ConfigNode> one{n};
        const auto& items = n.is_seq() ? n.seq : one;
        bool ok = true;
        for (const auto& x : items) {
          if (!x.is_scalar()) {
            c.error(x.loc, "expected a string, got " + describe_node(x));
            ok = false;
          } else if (!spec->choices.empty() && std::find(spec->choices.begin(), spec->choices.end(),
                                                         x.scalar) == spec->choices.end()) {
            c.error(x.loc, "'" + x.scalar + "' is not a valid choice",
                    suggestion(x.scalar, spec->choices, "valid choices"));
            ok = false;
          } else {
            v.push_back(x.scalar);
          }
        }
        if (ok) p.set(e.key, v, n.loc);
        break;
      }
    }
  }
  for (const auto& s : schema.specs()) {
    if (p.has(s.name) || block.find(s.name)) continue;
    if (s.required) {
      diags.push_back(Diagnostic{block.loc, full(s.name),
                                 "missing required key (" + std::string(to_string(s.type)) +
                                     (s.unit.empty() ? "" : ", " + s.unit) + ")",
                                 s.doc});
    } else if (s.default_value) {
      ParamValue v = *s.default_value;
      const double scale = ends_with(s.name, "_deg") ? deg : 1.0;
      if (auto d = std::get_if<double>(&v)) *d *= scale;
      if (auto l = std::get_if<std::vector<double>>(&v))
        for (auto& x : *l) x *= scale;
      p.set(s.name, v, block.loc);
    }
  }
  return p;
}

}  // namespace rotorlab
