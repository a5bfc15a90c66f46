-- View factors far out of range: each is drawn at the limit the window's
-- keys stop at, so every odd slide must be the same picture as the next one,
-- which asks for that limit itself, and the deck is written at once.
scene_text [[
observer 0 0 10
target 0 0 0
angle 60
screen 8 6
sphere center 0 0 0 radius 1
]]
step_into()
action "schematic-zoom:1e308" -- slide 1: as far in as the keys go
slide()
pause()
view { distance = 16 }        -- slide 2
slide()
pause()
action "schematic-zoom:1e-308" -- slide 3: as far out
slide()
pause()
view { distance = 0.25 }      -- slide 4
slide()
pause()
view { distance = 1e300, pitch = 1e300 } -- slide 5
slide()
pause()
view { distance = 16, pitch = 90 }        -- slide 6
slide()
pause()
action "orbit:1e300:-1e300"   -- slide 7: any turn is some turn
view { yaw = 1e300 }
slide()
pause()
