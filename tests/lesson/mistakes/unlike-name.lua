-- unlike-name.lua — a call to a function no lesson has.
teleport_camera()
