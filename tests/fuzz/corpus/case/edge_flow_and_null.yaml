{rotors: ~, wake: [], blade: "", trim: {type: ~}, bodies: {b: {type: vortex_panels, mesh: ../../tests/fixtures/cli/malformed.stl}}, output: {blade_maps: maybe}}
