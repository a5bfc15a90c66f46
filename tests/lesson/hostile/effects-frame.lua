-- A frame of 2048 × 2048 pixels of 16 × 16 samples with shadows written in
-- the lesson: building the debugger alone walks every sub-step of the frame
-- once, to count them.
scene_text [[
observer 4 3 10
target 0 1 0
angle 60
screen 2048 2048
up 0 1 0
effects lambert shadows antialias 16
plane point 0 0 0 normal 0 1 0 color 0.55 0.55 0.55
sphere center 0 1 0 radius 1 color 0.902 0.624 0.000
light position 5 8 6 color 1 1 1
]]
