// error: tests/bad/modification_nested.nut:4:23: error: expected '=' or ':' in modification: a component's member is modified by a dotted name (oil.rho = ...), its class chosen with ':' (oil: Class(rho = ...))
class L { param rho = 870; }
class P { var oil: L; }
class S { var p: P(oil(rho = 900)); }
