name: !!str 12
description: "\u00e9\x00\ud800 \xff"
flight: {speed: .inf, alpha_deg: -.nan, density: 0x10}
time: {revolutions: 1e400, steps_per_rev: 2147483648, substeps: -9223372036854775809}
rotors: {r: {twist_table_deg: [[0.2], [0.5, 1, 2], [], [0.1, 3]], blades: 2, rpm: 1, chord: 1}}
