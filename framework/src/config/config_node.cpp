#include "config/config_node.hpp"

#include <sstream>
#include <unordered_map>

namespace rotorlab {

const ConfigNode* ConfigNode::find(const std::string& key) const {
  for (const auto& e : map)
    if (e.key == key) return &e.value;
  return nullptr;
}

ConfigNode* ConfigNode::find(const std::string& key) {
  for (auto& e : map)
    if (e.key == key) return &e.value;
  return nullptr;
}

const ConfigNode::Entry* ConfigNode::entry(const std::string& key) const {
  for (const auto& e : map)
    if (e.key == key) return &e;
  return nullptr;
}

ConfigNode& ConfigNode::set(const std::string& key, ConfigNode value, SourceLocation key_loc) {
  kind = Kind::Map;
  for (auto& e : map)
    if (e.key == key) {
      e.value = std::move(value);
      e.key_loc = std::move(key_loc);
      return e.value;
    }
  map.push_back(Entry{key, std::move(key_loc), std::move(value)});
  return map.back().value;
}

bool ConfigNode::erase(const std::string& key) {
  for (auto it = map.begin(); it != map.end(); ++it)
    if (it->key == key) {
      map.erase(it);
      return true;
    }
  return false;
}

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : path) {
    if (c == '.') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

const ConfigNode* ConfigNode::at_path(const std::string& path) const {
  const ConfigNode* n = this;
  for (const auto& k : split_path(path)) {
    if (!n->is_map()) return nullptr;
    n = n->find(k);
    if (!n) return nullptr;
  }
  return n;
}

void merge_into(ConfigNode& base, const ConfigNode& over) {
  if (base.is_map() && over.is_map()) {
    // An index of base's keys keeps the merge linear in the number of keys.
    std::unordered_map<std::string, std::size_t> index;
    for (std::size_t i = 0; i < base.map.size(); ++i) index.emplace(base.map[i].key, i);
    for (const auto& e : over.map) {
      const auto it = index.find(e.key);
      if (it == index.end()) {
        index.emplace(e.key, base.map.size());
        base.map.push_back(e);
        continue;
      }
      ConfigNode::Entry& b = base.map[it->second];
      if (b.value.is_map() && e.value.is_map()) {
        merge_into(b.value, e.value);
      } else {
        b.value = e.value;
        b.key_loc = e.key_loc;
      }
    }
    return;
  }
  base = over;
}

namespace {
bool needs_quotes(const std::string& s) {
  if (s.empty()) return true;
  for (char c : s)
    if (c == ':' || c == '#' || c == '\'' || c == '"' || c == '{' || c == '}' || c == '[' ||
        c == ']' || c == ',' || c == '&' || c == '*' || c == '!' || c == '|' || c == '>' ||
        c == '%' || c == '@' || c == '`')
      return true;
  return s.front() == ' ' || s.back() == ' ' || s.front() == '-' || s.front() == '?';
}
std::string quoted(const std::string& s) {
  if (!needs_quotes(s)) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}
bool is_flat_seq(const ConfigNode& n) {
  for (const auto& x : n.seq)
    if (!(x.is_scalar() || (x.is_seq() && is_flat_seq(x)))) return false;
  return true;
}
std::string flow(const ConfigNode& n) {
  if (n.is_scalar()) return quoted(n.scalar);
  if (n.is_null()) return "~";
  std::string s = "[";
  for (std::size_t i = 0; i < n.seq.size(); ++i) s += (i ? ", " : "") + flow(n.seq[i]);
  return s + "]";
}
}  // namespace

std::string ConfigNode::to_yaml(int indent) const {
  std::ostringstream os;
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  if (is_map()) {
    for (const auto& e : map) {
      os << pad << quoted(e.key) << ":";
      const ConfigNode& v = e.value;
      if (v.is_map() && !v.map.empty())
        os << "\n" << v.to_yaml(indent + 2);
      else if (v.is_map())
        os << " {}\n";
      else if (v.is_seq() && !is_flat_seq(v))
        os << "\n" << v.to_yaml(indent + 2);
      else
        os << " " << flow(v) << "\n";
    }
  } else if (is_seq()) {
    for (const auto& x : seq) {
      if (x.is_map()) {
        std::string inner = x.to_yaml(indent + 2);
        os << pad << "-" << inner.substr(static_cast<std::size_t>(indent) + 1);
      } else {
        os << pad << "- " << flow(x) << "\n";
      }
    }
  } else {
    os << pad << flow(*this) << "\n";
  }
  return os.str();
}

}  // namespace rotorlab
