#include "config/yaml_loader.hpp"

#include "config/presets.hpp"
#include "config/text_file.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <unordered_set>

namespace fs = std::filesystem;

namespace rotorlab {
namespace {

SourceLocation loc_of(const YAML::Mark& m, const std::string& file) {
  SourceLocation l;
  l.file = file;
  if (m.line >= 0) {
    l.line = m.line + 1;
    l.column = m.column + 1;
  }
  return l;
}

// Converts a yaml-cpp tree, expanding aliases, within the nesting and node-count limits (a
// recursive alias nests without end; an alias bomb expands exponentially).
struct Converter {
  const std::string& file;
  std::size_t nodes = 0;

  ConfigNode convert(const YAML::Node& n, int depth) {
    ConfigNode c;
    c.loc = loc_of(n.Mark(), file);
    if (depth > kMaxYamlDepth)
      throw ConfigError(Diagnostic{c.loc, "", "YAML nesting deeper than " + std::to_string(kMaxYamlDepth) + " levels",
                                   "is an alias used inside the node it names?"});
    if (++nodes > kMaxYamlNodes)
      throw ConfigError(Diagnostic{c.loc, "", "YAML document has more than " + std::to_string(kMaxYamlNodes) +
                                                  " nodes (aliases expanded)", ""});
    switch (n.Type()) {
      case YAML::NodeType::Scalar:
        c.kind = ConfigNode::Kind::Scalar;
        c.scalar = n.Scalar();
        break;
      case YAML::NodeType::Sequence:
        c.kind = ConfigNode::Kind::Sequence;
        for (const auto& x : n) c.seq.push_back(convert(x, depth + 1));
        break;
      case YAML::NodeType::Map: {
        c.kind = ConfigNode::Kind::Map;
        std::unordered_set<std::string> keys;
        for (const auto& kv : n) {
          std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("?");
          SourceLocation kl = loc_of(kv.first.Mark(), file);
          if (!keys.insert(key).second)
            throw ConfigError(Diagnostic{kl, key, "duplicate key", "each key may appear once per block"});
          c.map.push_back(ConfigNode::Entry{key, kl, convert(kv.second, depth + 1)});
        }
        break;
      }
      default:
        c.kind = ConfigNode::Kind::Null;
        break;
    }
    return c;
  }
};

// Counts the documents of a text up to the second one and keeps where its first node is. Used
// instead of YAML::LoadAll, which in yaml-cpp 0.7 loops without end on a token no rule consumes
// (e.g. "[1], [2]": a ',' in block context, yaml-cpp issue #1040), adding a null document per turn.
struct DocumentCounter final : YAML::EventHandler {
  int documents = 0;
  bool second_node_seen = false;
  YAML::Mark second_start, second_node;
  void OnDocumentStart(const YAML::Mark& m) override {
    if (++documents == 2) second_start = m;
  }
  void OnDocumentEnd() override {}
  void node(const YAML::Mark& m) {
    if (documents == 2 && !second_node_seen) second_node = m, second_node_seen = true;
  }
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t, const std::string&) override { node(m); }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(m);
  }
  void OnMapEnd() override {}
};

// `key` of a case file holds a file name or path (a scalar) or a list of them.
std::vector<const ConfigNode*> scalar_or_list(const ConfigNode::Entry& e, const std::string& what) {
  std::vector<const ConfigNode*> items;
  if (e.value.is_scalar()) items.push_back(&e.value);
  else if (e.value.is_seq())
    for (const auto& x : e.value.seq) items.push_back(&x);
  else
    throw ConfigError(Diagnostic{e.value.loc, e.key, "expected " + what + " or a list of them", ""});
  for (const ConfigNode* x : items)
    if (!x->is_scalar()) throw ConfigError(Diagnostic{x->loc, e.key, "expected " + what, ""});
  return items;
}

ConfigNode load_recursive(const std::string& path, std::vector<std::string>& stack,
                          const SourceLocation& from) {
  std::error_code ec;
  fs::path canon = fs::weakly_canonical(fs::path(path), ec);
  const std::string key = ec ? path : canon.string();
  for (const auto& s : stack)
    if (s == key) {
      std::string chain;
      for (const auto& x : stack) chain += x + " -> ";
      throw ConfigError(Diagnostic{from, "extends", "cyclic extends: " + chain + key,
                                   "remove one of the extends entries to break the cycle"});
    }
  ConfigNode doc;
  try {
    doc = read_yaml_file(path);
  } catch (const ConfigError& e) {
    if (from.file.empty()) throw;
    std::vector<Diagnostic> d = e.diagnostics();
    for (auto& x : d)
      if (x.message.rfind("cannot read file", 0) == 0) x.loc = from, x.path = "extends";
    throw ConfigError(d);
  }
  if (doc.is_null()) doc.kind = ConfigNode::Kind::Map;
  if (!doc.is_map())
    throw ConfigError(Diagnostic{doc.loc, "", "a case file must be a YAML map of blocks", ""});
  stack.push_back(key);

  ConfigNode result;
  result.kind = ConfigNode::Kind::Map;
  result.loc = doc.loc;
  if (const ConfigNode::Entry* ext = doc.entry("extends")) {
    for (const ConfigNode* b : scalar_or_list(*ext, "a file name")) {
      fs::path p = fs::path(b->scalar);
      if (p.is_relative()) p = fs::path(path).parent_path() / p;
      merge_into(result, load_recursive(p.string(), stack, b->loc));
    }
  }
  // remove acts on what the bases gave, before this file's own keys are merged: a file may drop an
  // inherited block and write its own (e.g. a quick: block whose keys do not apply to it).
  if (const ConfigNode::Entry* rem = doc.entry("remove")) {
    std::vector<Diagnostic> diags;
    for (const ConfigNode* it : scalar_or_list(*rem, "a dotted path")) {
      std::vector<std::string> parts = split_path(it->scalar);
      ConfigNode* parent = &result;
      for (std::size_t i = 0; parent && i + 1 < parts.size(); ++i) parent = parent->find(parts[i]);
      if (!parent || !parent->is_map() || !parent->erase(parts.back()))
        diags.push_back(Diagnostic{it->loc, "remove", "nothing to remove at '" + it->scalar + "'",
                                   "remove takes dotted paths of inherited keys, e.g. rotors.prop"});
    }
    if (!diags.empty()) throw ConfigError(diags);
  }
  ConfigNode own = doc;
  own.erase("extends");
  own.erase("remove");
  merge_into(result, own);
  stack.pop_back();
  return result;
}

}  // namespace

ConfigNode parse_yaml(const std::string& text, const std::string& file) {
  DocumentCounter count;
  YAML::Node doc;
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    while (count.documents < 2 && parser.HandleNextDocument(count)) {
    }
    if (count.documents == 1) doc = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(Diagnostic{loc_of(e.mark, file), "", "YAML syntax error: " + e.msg, ""});
  }
  if (count.documents > 1) {
    const auto at = static_cast<std::size_t>(std::max(count.second_start.pos, 0));
    if (at < text.size() && text.compare(at, 3, "---") == 0)
      throw ConfigError(Diagnostic{loc_of(count.second_node, file), "", "a second YAML document",
                                   "a case file holds one document: remove the '---' line or split the file"});
    throw ConfigError(Diagnostic{loc_of(count.second_node, file), "", "YAML syntax error: text after the top-level node",
                                 "a case file is one YAML map of blocks"});
  }
  if (count.documents == 0) {
    ConfigNode empty;
    empty.loc.file = file;
    return empty;
  }
  Converter c{file};
  return c.convert(doc, 0);
}

ConfigNode read_yaml_file(const std::string& path) {
  return parse_yaml(read_text_file(path, kMaxYamlBytes, "file"), path);
}

ConfigNode load_case(const std::string& path) {
  std::vector<std::string> stack;
  return load_recursive(path, stack, SourceLocation{});
}

void apply_unsets(ConfigNode& root, const std::vector<std::string>& paths, std::vector<std::string>* notes) {
  std::vector<Diagnostic> diags;
  std::vector<std::string> dropped;
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const SourceLocation loc{"<command line --unset #" + std::to_string(k + 1) + ">", 1, 1};
    std::vector<std::string> parts = split_path(paths[k]);
    ConfigNode* parent = &root;
    for (std::size_t i = 0; parent && i + 1 < parts.size(); ++i) parent = parent->find(parts[i]);
    if (parts.empty() || !parent || !parent->is_map() || !parent->erase(parts.back()))
      diags.push_back(Diagnostic{loc, paths[k], "nothing to unset: the composed case has no such key",
                                 "--unset takes a dotted path of the case, e.g. --unset blade.stations"});
    else
      drop_fitted_entries(root, paths[k], "--unset removed it", dropped);
  }
  if (notes) notes->insert(notes->end(), dropped.begin(), dropped.end());
  if (!diags.empty()) throw ConfigError(diags);
}

void apply_overrides(ConfigNode& root, const std::vector<std::string>& sets, std::vector<std::string>* notes) {
  std::vector<Diagnostic> diags;
  std::vector<std::string> switch_notes;
  int index = 0;
  for (const auto& s : sets) {
    ++index;
    SourceLocation loc{"<command line --set #" + std::to_string(index) + ">", 1, 1};
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      diags.push_back(Diagnostic{loc, "", "--set expects path=value, got '" + s + "'",
                                 "example: --set time.revolutions=4"});
      continue;
    }
    const std::string path = s.substr(0, eq);
    ConfigNode value;
    try {
      value = parse_yaml(s.substr(eq + 1), loc.file);
    } catch (const ConfigError& e) {
      diags.push_back(Diagnostic{loc, path, "value is not valid YAML: " + s.substr(eq + 1), ""});
      continue;
    }
    auto fix = [&](ConfigNode& n, auto& self) -> void {
      n.loc = loc;
      for (auto& x : n.seq) self(x, self);
      for (auto& e : n.map) e.key_loc = loc, self(e.value, self);
    };
    fix(value, fix);
    std::vector<std::string> parts = split_path(path);
    ConfigNode* n = &root;
    bool ok = true;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      ConfigNode* c = n->find(parts[i]);
      if (!c) {
        ConfigNode m;
        m.kind = ConfigNode::Kind::Map;
        m.loc = loc;
        c = &n->set(parts[i], m, loc);
      }
      if (!c->is_map()) {
        diags.push_back(Diagnostic{loc, path, "'" + parts[i] + "' is not a block", ""});
        ok = false;
        break;
      }
      n = c;
    }
    if (!ok) continue;
    // A model switch (presets.hpp): the block's type changes, by `block.type=NEW` or by a whole
    // block `block={type: NEW, ...}`.
    std::string block;
    std::vector<std::string> given;
    ConfigNode* existing = n->find(parts.back());
    if (parts.back() == "type" && parts.size() >= 2 && value.is_scalar()) {
      const ConfigNode* old = n->find("type");
      if (old && old->is_scalar() && old->scalar != value.scalar) {
        for (std::size_t i = 0; i + 1 < parts.size(); ++i) block += (i ? "." : "") + parts[i];
        const std::string was = old->scalar;
        const std::vector<std::string> dropped = reset_model_block(*n, loc);
        std::string msg = "--set " + block + ".type=" + value.scalar + ": replaces " + was;
        if (!dropped.empty()) {
          msg += "; dropped its keys";
          for (const auto& d : dropped) msg += " " + block + "." + d;
        }
        switch_notes.push_back(msg);
      }
    } else if (value.is_map() && existing && existing->is_map()) {
      const ConfigNode* old = existing->find("type");
      const ConfigNode* now = value.find("type");
      if (old && now && old->is_scalar() && now->is_scalar() && old->scalar != now->scalar) {
        block = path;
        for (const auto& e : value.map) given.push_back(e.key);
        switch_notes.push_back("--set " + path + "={type: " + now->scalar + ", ...}: replaces " + old->scalar);
      }
    }
    n->set(parts.back(), value, loc);
    if (block.empty()) continue;
    try {
      after_model_switch(root, block, loc, given, switch_notes);
    } catch (const ConfigError& e) {
      diags.insert(diags.end(), e.diagnostics().begin(), e.diagnostics().end());
    }
  }
  if (notes) notes->insert(notes->end(), switch_notes.begin(), switch_notes.end());
  if (!diags.empty()) throw ConfigError(diags);
}

}  // namespace rotorlab
