local io = require("io")
io.open("HOSTILE-WAS-HERE", "w")
