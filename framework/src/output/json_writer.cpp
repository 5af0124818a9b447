#include "output/json_writer.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace rotorlab {

using Json = nlohmann::ordered_json;

struct JsonWriter::Impl {
  Json root;
  std::vector<Json*> open;  // the enclosing containers, innermost last

  Json& add(const std::string& key, Json v) {
    if (open.empty()) {
      root = std::move(v);
      return root;
    }
    Json& c = *open.back();
    if (c.is_array()) {
      c.push_back(std::move(v));
      return c.back();
    }
    if (c.contains(key)) throw std::logic_error("JsonWriter: key '" + key + "' written twice in one object");
    c[key] = std::move(v);
    return c[key];
  }
};

JsonWriter::JsonWriter() : impl_(std::make_unique<Impl>()) {}
JsonWriter::~JsonWriter() = default;

JsonWriter& JsonWriter::begin_object(const std::string& key) {
  Json& j = impl_->add(key, Json::object());
  impl_->open.push_back(&j);
  return *this;
}
JsonWriter& JsonWriter::end_object() {
  impl_->open.pop_back();
  return *this;
}
JsonWriter& JsonWriter::begin_array(const std::string& key) {
  Json& j = impl_->add(key, Json::array());
  impl_->open.push_back(&j);
  return *this;
}
JsonWriter& JsonWriter::end_array() {
  impl_->open.pop_back();
  return *this;
}
JsonWriter& JsonWriter::value(const std::string& key, double v) {
  impl_->add(key, std::isfinite(v) ? Json(v) : Json(nullptr));
  return *this;
}
JsonWriter& JsonWriter::value(const std::string& key, long v) {
  impl_->add(key, Json(v));
  return *this;
}
JsonWriter& JsonWriter::value(const std::string& key, bool v) {
  impl_->add(key, Json(v));
  return *this;
}
JsonWriter& JsonWriter::value(const std::string& key, const std::string& v) {
  impl_->add(key, Json(v));
  return *this;
}
JsonWriter& JsonWriter::null(const std::string& key) {
  impl_->add(key, Json(nullptr));
  return *this;
}

std::string JsonWriter::str() const {
  return impl_->root.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

std::string JsonWriter::escape(const std::string& s) {
  return Json(s).dump(-1, ' ', false, Json::error_handler_t::replace);
}

}  // namespace rotorlab
