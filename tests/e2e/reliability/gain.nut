// A C method whose constant lives in a header it includes (gain.h): the
// cache must see the header change.
class Amp {
  var u, y;
  rel u -> y { amplify };
}
task amp on Amp { given u = 1.5; find y; static; }
