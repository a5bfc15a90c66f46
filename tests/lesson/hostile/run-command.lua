os.execute("touch HOSTILE-WAS-HERE")
