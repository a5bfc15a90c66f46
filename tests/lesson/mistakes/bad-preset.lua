-- bad-preset.lua — a preset the schematic does not have.
title { en = "Preset", pt = "Predefinição" }
view { preset = "sideways" }
