// json_writer.hpp (private) — builds a JSON document (summary.json, study.json, `describe --json`)
// in the order it is written, on nlohmann::ordered_json (Debian nlohmann-json3-dev): nested
// objects and arrays by begin_/end_ calls, values by key. Output: 2-space indentation, numbers
// as the shortest text that reads back to the same double, non-finite numbers as null, and any
// byte that starts no well-formed UTF-8 sequence replaced by U+FFFD (RFC 8259 §8.1: valid JSON).
#pragma once
#include <rotorlab/export.hpp>

#include <memory>
#include <string>

namespace rotorlab {

class ROTORLAB_API JsonWriter {
 public:
  JsonWriter();
  ~JsonWriter();
  JsonWriter(const JsonWriter&) = delete;
  JsonWriter& operator=(const JsonWriter&) = delete;

  /// Opens an object or array: the document itself (first call, key ""), an array element
  /// (key ""), or the value of `key` in the enclosing object. A key given twice in one object is
  /// a programming error (std::logic_error): a reader would see only one of them.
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
  /// The document as text, with a final newline.
  std::string str() const;
  /// A JSON string literal of `s`, as str() writes strings.
  static std::string escape(const std::string& s);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rotorlab
