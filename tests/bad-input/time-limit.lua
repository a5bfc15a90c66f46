-- a lesson within the default time and budget, past a microsecond or one unit of work
scene "good.scene"
step_into()
