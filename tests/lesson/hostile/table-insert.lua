-- A table of a few dozen keys whose length is 2^40: insert shifts them all.
local t = {}
for k = 40, 3, -1 do t[1 << k] = true end
t[4], t[2], t[1] = true, true, true
table.insert(t, 1, false)
