-- One accuracy{} of a large frame: float's render, then quad's reference.
scene "heavy.scene"
local e = accuracy { precision = "float" }
