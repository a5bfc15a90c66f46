-- Work the instruction count cannot see: the wall-time limit stops it.
scene "../../../scenes/lecture.scene"
while true do run_to_end(); back_to_start() end
