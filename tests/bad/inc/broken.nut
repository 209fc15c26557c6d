class Helper {
  param x = ;
}
