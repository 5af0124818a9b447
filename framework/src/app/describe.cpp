#include "app/describe.hpp"

#include "output/json_writer.hpp"

#include <iomanip>
#include <sstream>

namespace rotorlab {

std::string format_value(const ParamValue& v) {
  std::ostringstream os;
  os << std::setprecision(8);
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>) os << (x ? "true" : "false");
        else if constexpr (std::is_same_v<T, long> || std::is_same_v<T, double>) os << x;
        else if constexpr (std::is_same_v<T, std::string>) os << x;
        else if constexpr (std::is_same_v<T, std::vector<double>>) {
          os << "[";
          for (std::size_t i = 0; i < x.size(); ++i) os << (i ? ", " : "") << x[i];
          os << "]";
        } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
          os << "[";
          for (std::size_t i = 0; i < x.size(); ++i) os << (i ? ", " : "") << x[i];
          os << "]";
        } else {
          os << "[" << x.size() << " rows]";
        }
      },
      v);
  return os.str();
}

namespace {
std::string constraint(const ParamSpec& s) {
  std::ostringstream os;
  os << std::setprecision(8);
  if (s.min && s.max) os << "in [" << *s.min << ", " << *s.max << "]";
  else if (s.min) os << (s.exclusive_min ? "> " : ">= ") << *s.min;
  else if (s.max) os << "<= " << *s.max;
  if (!s.choices.empty()) {
    os << "one of ";
    for (std::size_t i = 0; i < s.choices.size(); ++i) os << (i ? ", " : "") << s.choices[i];
  }
  if (s.length && s.type != ParamType::Vec3) os << (os.str().empty() ? "" : "; ") << "length " << *s.length;
  return os.str();
}
std::string deflt(const ParamSpec& s) {
  if (s.required) return "required";
  if (s.default_value) return format_value(*s.default_value);
  return "(optional)";
}
}  // namespace

std::string describe_schema(const std::string& title, const std::string& subtitle,
                            const ParamSchema& schema, DescribeFormat fmt) {
  std::ostringstream os;
  if (fmt == DescribeFormat::Json) {
    JsonWriter j;
    j.begin_object();
    j.value("type", title);
    j.value("info", subtitle);
    j.value("summary", schema.summary());
    j.begin_array("parameters");
    for (const auto& s : schema.specs()) {
      j.begin_object();
      j.value("name", s.name);
      j.value("type", to_string(s.type));
      j.value("unit", s.unit);
      j.value("required", s.required);
      if (s.default_value) j.value("default", format_value(*s.default_value));
      j.value("constraint", constraint(s));
      j.value("doc", s.doc);
      j.end_object();
    }
    j.end_array();
    j.end_object();
    return j.str();
  }
  if (fmt == DescribeFormat::Markdown) {
    os << "## `" << title << "`\n\n" << subtitle << "\n\n" << schema.summary() << "\n\n";
    if (schema.specs().empty()) {
      os << "No parameters.\n\n";
      return os.str();
    }
    os << "| key | type | unit | default | constraint | description |\n|---|---|---|---|---|---|\n";
    for (const auto& s : schema.specs())
      os << "| `" << s.name << "` | " << to_string(s.type) << " | " << (s.unit.empty() ? "" : s.unit)
         << " | " << deflt(s) << " | " << constraint(s) << " | " << s.doc << " |\n";
    os << "\n";
    return os.str();
  }
  os << title << " — " << subtitle << "\n" << schema.summary() << "\n\n";
  std::size_t w = 4, wd = 12;  // column widths: key, default (+2 spaces each)
  for (const auto& s : schema.specs()) {
    w = std::max(w, s.name.size());
    wd = std::max(wd, deflt(s).size());
  }
  os << std::left << std::setw(static_cast<int>(w) + 2) << "key" << std::setw(16) << "type"
     << std::setw(10) << "unit" << std::setw(static_cast<int>(wd) + 2) << "default" << "description\n";
  for (const auto& s : schema.specs()) {
    os << std::left << std::setw(static_cast<int>(w) + 2) << s.name << std::setw(16) << to_string(s.type)
       << std::setw(10) << s.unit << std::setw(static_cast<int>(wd) + 2) << deflt(s) << s.doc;
    const std::string c = constraint(s);
    if (!c.empty()) os << " (" << c << ")";
    os << "\n";
  }
  if (schema.specs().empty()) os << "(no parameters)\n";
  return os.str();
}

}  // namespace rotorlab
