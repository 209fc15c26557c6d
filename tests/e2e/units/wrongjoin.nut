// A mass joined to a laminar resistance: a translational port to a hydraulic one.
use "hydraulics.nut";
use "mechanics.nut";
class Wrong {
  var mass: Mass;
  var res: LaminarResistance;
  rel mass.right = res.left;
}
