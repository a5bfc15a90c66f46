-- One action, a whole frame of 16 × 16 samples with shadows: the core's
-- work inside run_to_end() looks at the lesson's clock as it goes.
scene "../../../scenes/lecture.scene"
effects "phong shadows antialias 16"
run_to_end()
