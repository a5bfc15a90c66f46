-- near-preset.lua — a preset one slip away from one the schematic has.
title { en = "Preset", pt = "Predefinição" }
view { preset = "sied" }
