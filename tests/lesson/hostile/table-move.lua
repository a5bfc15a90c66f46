-- 2^63 moves of nothing: no memory, no instruction, one C call.
table.move({}, 1, math.maxinteger - 1, 2)
