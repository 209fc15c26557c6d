// error: tests/bad/unit_power_offset.nut:3:24: error: unit 'degC^0.5': 'degC' has an offset and cannot be multiplied or raised
// a temperature with an offset has no square root
class Z { param a = 1 [degC^0.5]; var x; rel x = a; }
task z on Z { find x; static; }
