// error: tests/bad/top_level_param.nut:2:1: error: 'param' must be inside a class
param g = 9.81;
