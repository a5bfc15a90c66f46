local f = io.open("/etc/passwd")
say { en = f:read("a") }
