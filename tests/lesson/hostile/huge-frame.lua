-- A frame of 16384 × 16384 pixels written in the lesson, run to its end:
-- 2^28 pixels, minutes of work in one action.
scene_text [[
observer 4 3 10
target 0 1 0
angle 60
screen 16384 16384
up 0 1 0
plane point 0 0 0 normal 0 1 0 color 0.55 0.55 0.55
sphere center 0 1 0 radius 1 color 0.902 0.624 0.000
]]
run_to_end()
