-- A length of 2^30 and a comparison by a C function, which the hook never
-- sees: sort runs a billion comparisons before it finds the order invalid.
local t = {}
for k = 30, 3, -1 do t[1 << k] = true end
t[4], t[2], t[1] = true, true, true
table.sort(t, type)
