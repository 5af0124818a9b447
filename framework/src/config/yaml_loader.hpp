// yaml_loader.hpp (private) — reads case files into ConfigNode trees and composes them.
//
// Composition rules (docs/configuration.md):
//  * `extends: base.yaml` (or a list, applied in order) at the top of a file: the file is deep-
//    merged over its bases (maps merge key by key; scalars and lists replace). Paths are relative
//    to the extending file. Cycles are reported.
//  * `remove: [rotors.prop, bodies.fuselage]`: after merging the bases, these paths are deleted
//    (so a configuration can drop a component it inherited). A path that does not exist is an error.
//  * `--set path=value` on the command line: value parsed as YAML (`--set rotors.upper.hub=[0,0,1]`),
//    applied after everything else; creates the path if needed.
#pragma once
#include <rotorlab/export.hpp>
#include "config/config_node.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace rotorlab {

/// Limits of one YAML document (docs/configuration.md §Limits): nesting depth and node count,
/// counted with aliases expanded. The file size is limited by kMaxYamlBytes (text_file.hpp).
inline constexpr int kMaxYamlDepth = 64;
inline constexpr std::size_t kMaxYamlNodes = 100000;

/// Parses YAML text (one document); `file` is used for locations. Throws ConfigError on syntax
/// errors, a second document, duplicate keys and the limits above.
ROTORLAB_API ConfigNode parse_yaml(const std::string& text, const std::string& file);
/// Reads one file (no composition). Throws ConfigError when it is not a regular file, is larger
/// than kMaxYamlBytes, or is unreadable or malformed.
ROTORLAB_API ConfigNode read_yaml_file(const std::string& path);
/// Reads a case with its `extends` chain and `remove` lists applied.
ROTORLAB_API ConfigNode load_case(const std::string& path);
/// Applies "path=value" overrides, numbered in messages. A value that changes a model block's type
/// is a model switch (presets.hpp); what it dropped and applied is appended to `notes`.
ROTORLAB_API void apply_overrides(ConfigNode& root, const std::vector<std::string>& sets,
                                  std::vector<std::string>* notes = nullptr);
/// Deletes each dotted path (`--unset`) from `root`, with the `fitted:` entries at or below it
/// (noted in `notes`); ConfigError naming any path that is absent.
ROTORLAB_API void apply_unsets(ConfigNode& root, const std::vector<std::string>& paths,
                               std::vector<std::string>* notes = nullptr);

}  // namespace rotorlab
