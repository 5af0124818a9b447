// json_writer.hpp (private) — a minimal JSON emitter (objects, arrays, numbers, strings).
#pragma once
#include <rotorlab/export.hpp>

#include <string>
#include <vector>

namespace rotorlab {

class ROTORLAB_API JsonWriter {
 public:
  JsonWriter& begin_object(const std::string& key = "");
  JsonWriter& end_object();
  JsonWriter& begin_array(const std::string& key = "");
  JsonWriter& end_array();
  JsonWriter& value(const std::string& key, double v);
  JsonWriter& value(const std::string& key, long v);
  JsonWriter& value(const std::string& key, int v) { return value(key, static_cast<long>(v)); }
  JsonWriter& value(const std::string& key, bool v);
  JsonWriter& value(const std::string& key, const std::string& v);
  JsonWriter& value(const std::string& key, const char* v) { return value(key, std::string(v)); }
  JsonWriter& null(const std::string& key);
  std::string str() const { return out_ + "\n"; }
  /// A JSON string literal of `s`: quotes, backslashes and control characters escaped, and every
  /// byte that starts no well-formed UTF-8 sequence replaced by the escape of U+FFFD (valid JSON).
  static std::string escape(const std::string& s);
  static std::string number(double v);

 private:
  void prefix(const std::string& key);
  std::string out_;
  std::vector<bool> first_;
};

}  // namespace rotorlab
