-- a lesson that names itself where a scene belongs
scene "lesson-self.lua"
