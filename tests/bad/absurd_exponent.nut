// error: tests/bad/absurd_exponent.nut:2:26: error: number out of range
class A { var x; rel x = 1e99999999999999999999; }
