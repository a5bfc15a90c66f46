-- a lesson well within the default wall time, past a limit of a microsecond
scene "good.scene"
step_into()
