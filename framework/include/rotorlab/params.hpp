// rotorlab/params.hpp — parameter schemas and validated parameter values.
//
// Every plugin type declares its parameters once, in `static ParamSchema schema()` (MOOSE's
// validParams() habit): name, type, unit, default or required, range or choices, and a doc string.
// The kernel uses that one declaration to validate the YAML block (unknown keys, wrong types,
// out-of-range values and missing keys are all reported with file:line:col), to print
// `rotorlab describe TYPE` and to generate docs/plugins.md. Plugins then receive a `Params` holding
// only validated, SI-converted values, each with the SourceLocation it came from, so a constructor
// can still report a cross-parameter mistake with `p.fail(key, message)`.
//
// Units: keys ending in `_deg` are given in degrees in YAML and are stored in radians in Params
// under the same key (get<double>("twist_deg") returns radians). All other keys are SI.
//
// Integers: a ParamType::Int value (declared as int or long) is accepted only within the range of
// C++ int and the schema's bounds, so get<int> never truncates; get<int> of a value set outside
// that range fails (ConfigError at the key) instead of cutting it.
#pragma once
#include <rotorlab/error.hpp>
#include <rotorlab/export.hpp>
#include <rotorlab/types.hpp>

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace rotorlab {

/// Value types a parameter may take.
enum class ParamType { Bool, Int, Double, String, Path, Vec3, DoubleList, DoubleTable, StringList };
ROTORLAB_API const char* to_string(ParamType t);

using ParamValue = std::variant<bool, long, double, std::string, std::vector<double>,
                                std::vector<std::vector<double>>, std::vector<std::string>>;

/// Declaration of one parameter.
struct ParamSpec {
  std::string name;
  ParamType type = ParamType::Double;
  std::string doc;
  std::string unit;                      ///< unit as written in YAML ("m", "deg", "-", ...)
  bool required = false;
  std::optional<ParamValue> default_value;
  std::optional<double> min, max;        ///< inclusive bounds (scalars, and every list element)
  bool exclusive_min = false;            ///< min is exclusive (positive())
  std::vector<std::string> choices;      ///< allowed strings (String only)
  std::optional<int> length;             ///< required list length (DoubleList), row length (Table)
};

/// Fluent builder returned by ParamSchema::required/optional.
class ROTORLAB_API ParamBuilder {
 public:
  explicit ParamBuilder(ParamSpec& s) : s_(s) {}
  ParamBuilder& min(double v) { s_.min = v; return *this; }
  ParamBuilder& max(double v) { s_.max = v; return *this; }
  ParamBuilder& range(double lo, double hi) { s_.min = lo; s_.max = hi; return *this; }
  ParamBuilder& positive() { s_.min = 0.0; s_.exclusive_min = true; return *this; }
  ParamBuilder& one_of(std::vector<std::string> c) { s_.choices = std::move(c); return *this; }
  ParamBuilder& length(int n) { s_.length = n; return *this; }
  ParamBuilder& unit(std::string u) { s_.unit = std::move(u); return *this; }
 private:
  ParamSpec& s_;
};

/// The parameter declaration of one plugin type (or of a kernel-owned YAML block).
class ROTORLAB_API ParamSchema {
 public:
  explicit ParamSchema(std::string summary = {}) : summary_(std::move(summary)) {}

  /// A parameter that must be given.
  template <class T>
  ParamBuilder required(const std::string& name, const std::string& doc, const std::string& unit = "");
  /// A parameter with a default value.
  template <class T>
  ParamBuilder optional(const std::string& name, T def, const std::string& doc,
                        const std::string& unit = "");
  /// A parameter with no default that may be absent (check with Params::has()).
  template <class T>
  ParamBuilder optional_nodefault(const std::string& name, const std::string& doc,
                                  const std::string& unit = "");

  const std::string& summary() const { return summary_; }
  const std::vector<ParamSpec>& specs() const { return specs_; }
  const ParamSpec* find(const std::string& name) const;
  /// Keys reserved by the kernel in every plugin block (never passed to plugins): "type".
  static const std::vector<std::string>& reserved_keys();

 private:
  ParamBuilder add(ParamSpec s);
  std::string summary_;
  std::vector<ParamSpec> specs_;
};

template <class T> constexpr ParamType param_type_of();
template <> constexpr ParamType param_type_of<bool>() { return ParamType::Bool; }
template <> constexpr ParamType param_type_of<int>() { return ParamType::Int; }
template <> constexpr ParamType param_type_of<long>() { return ParamType::Int; }
template <> constexpr ParamType param_type_of<double>() { return ParamType::Double; }
template <> constexpr ParamType param_type_of<std::string>() { return ParamType::String; }
template <> constexpr ParamType param_type_of<Vec3>() { return ParamType::Vec3; }
template <> constexpr ParamType param_type_of<std::vector<double>>() { return ParamType::DoubleList; }
template <> constexpr ParamType param_type_of<std::vector<std::vector<double>>>() {
  return ParamType::DoubleTable;
}
template <> constexpr ParamType param_type_of<std::vector<std::string>>() {
  return ParamType::StringList;
}

/// Marker type for file paths (resolved relative to the YAML file that gave them).
struct PathParam { std::string value; };
template <> constexpr ParamType param_type_of<PathParam>() { return ParamType::Path; }

namespace detail {
template <class T> ParamValue to_value(const T& v) {
  if constexpr (std::is_same_v<T, int>) return static_cast<long>(v);
  else if constexpr (std::is_same_v<T, Vec3>) return std::vector<double>{v.x(), v.y(), v.z()};
  else if constexpr (std::is_same_v<T, PathParam>) return v.value;
  else if constexpr (std::is_same_v<T, const char*>) return std::string(v);
  else return v;
}
}  // namespace detail

template <class T>
ParamBuilder ParamSchema::required(const std::string& name, const std::string& doc,
                                   const std::string& unit) {
  ParamSpec s;
  s.name = name; s.type = param_type_of<T>(); s.doc = doc; s.unit = unit; s.required = true;
  if constexpr (std::is_same_v<T, Vec3>) s.length = 3;
  return add(std::move(s));
}
template <class T>
ParamBuilder ParamSchema::optional(const std::string& name, T def, const std::string& doc,
                                   const std::string& unit) {
  ParamSpec s;
  s.name = name; s.type = param_type_of<T>(); s.doc = doc; s.unit = unit;
  s.default_value = detail::to_value(def);
  if constexpr (std::is_same_v<T, Vec3>) s.length = 3;
  return add(std::move(s));
}
template <class T>
ParamBuilder ParamSchema::optional_nodefault(const std::string& name, const std::string& doc,
                                             const std::string& unit) {
  ParamSpec s;
  s.name = name; s.type = param_type_of<T>(); s.doc = doc; s.unit = unit;
  if constexpr (std::is_same_v<T, Vec3>) s.length = 3;
  return add(std::move(s));
}

/// Validated parameter values of one component, SI, with their source locations.
class ROTORLAB_API Params {
 public:
  Params() = default;
  Params(std::string component, SourceLocation block_loc)
      : component_(std::move(component)), block_loc_(std::move(block_loc)) {}

  bool has(const std::string& key) const { return values_.count(key) != 0; }
  /// The value of `key` (bool, int, long, double, std::string, Vec3, std::vector<double>,
  /// std::vector<std::vector<double>>). Throws ConfigError if absent or of another type.
  template <class T> T get(const std::string& key) const;
  /// The value, or `fallback` when absent.
  template <class T> T get_or(const std::string& key, T fallback) const {
    return has(key) ? get<T>(key) : fallback;
  }
  /// Where `key` was given (the enclosing block when it took its default).
  SourceLocation location(const std::string& key) const;
  /// Dotted path of the component block, e.g. "wake" or "rotors.upper".
  const std::string& component() const { return component_; }
  /// Throws a ConfigError pointing at `key`: for checks that span several parameters.
  [[noreturn]] void fail(const std::string& key, const std::string& message,
                         const std::string& hint = "") const;

  void set(const std::string& key, ParamValue v, SourceLocation loc);
  const std::map<std::string, ParamValue>& values() const { return values_; }

 private:
  std::string component_;
  SourceLocation block_loc_;
  std::map<std::string, ParamValue> values_;
  std::map<std::string, SourceLocation> locs_;
};

template <class T> T Params::get(const std::string& key) const {
  auto it = values_.find(key);
  if (it == values_.end()) fail(key, "parameter is not set");
  const ParamValue& v = it->second;
  if constexpr (std::is_same_v<T, int>) {
    if (auto p = std::get_if<long>(&v)) {
      if (*p < std::numeric_limits<int>::min() || *p > std::numeric_limits<int>::max())
        fail(key, "value " + std::to_string(*p) + " is out of the range of int");
      return static_cast<int>(*p);
    }
  } else if constexpr (std::is_same_v<T, double>) {
    if (auto p = std::get_if<double>(&v)) return *p;
    if (auto p = std::get_if<long>(&v)) return static_cast<double>(*p);
  } else if constexpr (std::is_same_v<T, Vec3>) {
    if (auto p = std::get_if<std::vector<double>>(&v); p && p->size() == 3)
      return Vec3((*p)[0], (*p)[1], (*p)[2]);
  } else {
    if (auto p = std::get_if<T>(&v)) return *p;
  }
  fail(key, "parameter has another type than the one requested (plugin bug)");
}

}  // namespace rotorlab
