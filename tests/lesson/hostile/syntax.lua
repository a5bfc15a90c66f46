say { en = "a syntax error on the next line" }
if then
