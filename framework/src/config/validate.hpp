// validate.hpp (private) — checks one YAML block against a ParamSchema and builds its Params.
#pragma once
#include <rotorlab/export.hpp>
#include <rotorlab/params.hpp>

#include "config/config_node.hpp"

#include <string>
#include <vector>

namespace rotorlab {

/// A YAML scalar read as a finite double, the whole text (as the schemas read Double values).
ROTORLAB_API bool parse_double(const std::string& s, double& out);

/// Validates `block` (a map) against `schema`. Every problem is appended to `diags` (unknown keys
/// with did-you-mean, wrong types, out-of-range values, bad choices, missing required keys).
/// `path` is the dotted block path used in messages; keys in `skip` are ignored (e.g. "type").
/// `_deg` values are converted to radians; Path values are resolved relative to their file.
ROTORLAB_API Params validate_block(const ConfigNode& block, const ParamSchema& schema, const std::string& path,
                      std::vector<Diagnostic>& diags, const std::vector<std::string>& skip = {});

}  // namespace rotorlab
