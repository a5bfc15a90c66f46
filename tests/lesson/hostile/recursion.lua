local function deeper(n) return deeper(n + 1) + 1 end
deeper(1)
