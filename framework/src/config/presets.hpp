// presets.hpp (private) — switching a model from the command line (docs/configuration.md,
// "Switching models").
//
// `--set wake.type=vtm` (or `--set 'wake={type: vtm, ...}'`) on a case whose wake is another type
// is a model switch: the old type's keys no longer apply, so the block keeps only its new type
// (and what the same --set gave), with a note naming the keys dropped. Then the wake model's
// preset for the case's blade model is applied: configs/presets/wake/<wake type>.yaml holds one
// entry per blade model, each a patch of case blocks (for example the blade's near lattice that
// the wake continues) with an optional `note:` and `fitted:` block. A patch block whose `type`
// differs from the case's is itself a switch (the vtm preset for blade_element sets
// blade.type: weissinger_l, since blade_element releases no vorticity). A switch of blade.type
// applies the preset of the case's wake for the new blade model in the same way, except that a
// preset never changes the type the user just chose. A `fitted:` entry of the case whose key a
// preset sets no longer holds and is dropped, with a note. A block created anew (after
// `--unset wake`, say) is not a switch: no preset applies.
#pragma once
#include <rotorlab/export.hpp>
#include "config/config_node.hpp"

#include <string>
#include <vector>

namespace rotorlab {

/// The presets folder: $ROTORLAB_PRESETS_DIR, else the source tree's configs/presets the build
/// came from, else an installed <prefix>/share/rotorlab/configs/presets beside the executable.
ROTORLAB_API std::string presets_dir();

/// After `--set` has switched the type of `block` ("wake" or "blade") in `root`, applies the
/// preset of the composed (wake, blade) pair if one ships. `given` holds the keys of `block` that
/// the same --set gave (they win over the preset). Appends human-readable notes. Throws
/// ConfigError for a malformed preset file.
ROTORLAB_API void apply_model_preset(ConfigNode& root, const std::string& block, const std::vector<std::string>& given,
                                     std::vector<std::string>& notes);

/// What follows a switch of `block`'s type by --set (`given`: the keys that --set gave the block):
/// the block's fitted entries are dropped, per-rotor blade blocks without their own type are
/// emptied when `block` is "blade", and the (wake, blade) preset is applied.
ROTORLAB_API void after_model_switch(ConfigNode& root, const std::string& block, const SourceLocation& loc,
                                     const std::vector<std::string>& given, std::vector<std::string>& notes);

/// Erases the `fitted:` entries of `root` at `path`, below it or above it, with a note saying `why`.
ROTORLAB_API void drop_fitted_entries(ConfigNode& root, const std::string& path, const std::string& why,
                                      std::vector<std::string>& notes);

/// Resets `node` (a model block) to its `type` entry only and returns the keys it dropped.
ROTORLAB_API std::vector<std::string> reset_model_block(ConfigNode& node, const SourceLocation& loc);

}  // namespace rotorlab
