#include "config/presets.hpp"

#include "config/diagnostics.hpp"
#include "config/text_file.hpp"
#include "config/yaml_loader.hpp"

#include <filesystem>
#include <system_error>

namespace fs = std::filesystem;

namespace rotorlab {

#ifndef ROTORLAB_PRESETS_DIR
#define ROTORLAB_PRESETS_DIR nullptr  // no source tree: only the installed presets
#endif

std::string presets_dir() { return shipped_dir("ROTORLAB_PRESETS_DIR", ROTORLAB_PRESETS_DIR, "configs/presets"); }

std::vector<std::string> reset_model_block(ConfigNode& node, const SourceLocation& loc) {
  std::vector<std::string> dropped;
  std::vector<ConfigNode::Entry> keep;
  for (auto& e : node.map) {
    if (e.key == "type")
      keep.push_back(e);
    else
      dropped.push_back(e.key);
  }
  node.map = std::move(keep);
  node.loc = loc;
  return dropped;
}

// Erases the case's fitted entries at `path` or below it (or above it: a block that holds the
// key): the value they describe is no longer the one chosen on the experiment.
void drop_fitted_entries(ConfigNode& root, const std::string& path, const std::string& why, std::vector<std::string>& notes) {
  ConfigNode* f = root.find("fitted");
  if (!f || !f->is_map()) return;
  std::vector<ConfigNode::Entry> keep;
  for (auto& e : f->map) {
    const bool hit = e.key == path || e.key.rfind(path + ".", 0) == 0 || path.rfind(e.key + ".", 0) == 0;
    if (hit)
      notes.push_back("fitted entry " + e.key + " no longer applies: " + why);
    else
      keep.push_back(e);
  }
  f->map = std::move(keep);
}

namespace {

// Per-rotor `rotors.<name>.blade` blocks without a type of their own add keys to the top-level
// blade block: after a switch of its type they belong to the old model.
void reset_inherited_blades(ConfigNode& root, const SourceLocation& loc, std::vector<std::string>& notes) {
  ConfigNode* rotors = root.find("rotors");
  if (!rotors || !rotors->is_map()) return;
  for (auto& r : rotors->map) {
    ConfigNode* b = r.value.is_map() ? r.value.find("blade") : nullptr;
    if (!b || !b->is_map() || b->find("type") || b->map.empty()) continue;
    const std::vector<std::string> dropped = reset_model_block(*b, loc);  // it has no type to keep
    notes.push_back("dropped rotors." + r.key + ".blade.{" + join_list(dropped) + "}: keys of the blade model switched away from");
    drop_fitted_entries(root, "rotors." + r.key + ".blade", "its blade model was switched", notes);
  }
}


std::string type_of(const ConfigNode& root, const std::string& block) {
  const ConfigNode* b = root.find(block);
  const ConfigNode* t = b && b->is_map() ? b->find("type") : nullptr;
  return t && t->is_scalar() ? t->scalar : "";
}

// Dotted paths of the leaves of `n` under `prefix`.
void leaves(const ConfigNode& n, const std::string& prefix, std::vector<std::string>& out) {
  if (!n.is_map() || n.map.empty()) {
    out.push_back(prefix);
    return;
  }
  for (const auto& e : n.map) leaves(e.value, prefix + "." + e.key, out);
}

}  // namespace

void after_model_switch(ConfigNode& root, const std::string& block, const SourceLocation& loc,
                        const std::vector<std::string>& given, std::vector<std::string>& notes) {
  drop_fitted_entries(root, block, "its block was switched to another type on the command line", notes);
  if (block == "blade") reset_inherited_blades(root, loc, notes);
  if (block == "wake" || block == "blade") apply_model_preset(root, block, given, notes);
}

void apply_model_preset(ConfigNode& root, const std::string& block, const std::vector<std::string>& given,
                        std::vector<std::string>& notes) {
  const std::string wake = type_of(root, "wake"), blade = type_of(root, "blade");
  if (wake.empty() || blade.empty()) return;
  const fs::path file = fs::path(presets_dir()) / "wake" / (wake + ".yaml");
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    notes.push_back("no preset file " + file.string() + " for the " + wake + " wake; only the type changed");
    return;
  }
  const ConfigNode presets = read_yaml_file(file.string());
  const ConfigNode* p = presets.is_map() ? presets.find(blade) : nullptr;
  if (!p) {
    notes.push_back(file.string() + " has no preset for blade model " + blade + "; only the type changed");
    return;
  }
  if (!p->is_map())
    throw ConfigError({Diagnostic{p->loc, blade, "a preset is a block of case blocks", "e.g. weissinger_l: {blade: {...}}"}});
  const std::string source = file.string() + " (" + blade + ")";
  for (const auto& e : p->map) {
    if (e.key == "note") {
      if (e.value.is_scalar()) notes.push_back(e.value.scalar);
      continue;
    }
    if (e.key == "fitted") continue;  // merged below, after the case's entries were pruned
    ConfigNode patch = e.value;
    ConfigNode* target = root.find(e.key);
    if (target && target->is_map() && patch.is_map()) {
      const ConfigNode* pt = patch.find("type");
      if (pt && pt->is_scalar() && pt->scalar != type_of(root, e.key) && e.key == block) {
        notes.push_back("preset " + source + " would make " + e.key + ".type " + pt->scalar + "; not applied: " +
                        e.key + ".type was set on the command line");
        continue;
      }
      if (pt && pt->is_scalar() && pt->scalar != type_of(root, e.key)) {
        const std::string old = type_of(root, e.key);
        const std::vector<std::string> dropped = reset_model_block(*target, pt->loc);
        notes.push_back("preset " + source + " switches " + e.key + ".type " + old + " -> " + pt->scalar +
                        (dropped.empty() ? std::string() : "; dropped " + e.key + "." + "{" + join_list(dropped) + "}"));
        drop_fitted_entries(root, e.key, "its block was switched to another type by a preset", notes);
        if (e.key == "blade") reset_inherited_blades(root, pt->loc, notes);
      }
      if (e.key == block)  // the user's own keys in the switched block win over the preset
        for (const auto& k : given) patch.erase(k);
    }
    std::vector<std::string> set;
    leaves(patch, e.key, set);
    for (const auto& s : set) drop_fitted_entries(root, s, "preset " + source + " sets it", notes);
    if (target)
      merge_into(*target, patch);
    else
      root.set(e.key, patch, e.key_loc);
    if (!set.empty()) notes.push_back("preset " + source + " sets " + join_list(set));
  }
  if (const ConfigNode* pf = p->find("fitted"); pf && pf->is_map() && !pf->map.empty()) {
    ConfigNode* f = root.find("fitted");
    if (!f) {
      ConfigNode m;
      m.kind = ConfigNode::Kind::Map;
      m.loc = pf->loc;
      f = &root.set("fitted", m, pf->loc);
    }
    merge_into(*f, *pf);
  }
}

}  // namespace rotorlab
