# An anchor on the whole document, aliased inside it: a cycle (found by the fuzzer).
&a
x: 1
y: *a
