-- Captures of shortest repetitions, tried from every start of the subject.
for a, b in (("a"):rep(20000)):gmatch("(a-)(a-)b") do say { en = a .. b } end
