// Names and strings made to break out of the generated C: C keywords and the
// generated code's own names as class, variable, parameter and task names,
// comment ends, quotes, backslashes and trigraphs in doc comments,
// descriptions, a table's file name, the output file name; hardening.sh puts
// this file in a directory whose name holds them too (it shows in the C as
// file:line), with a C method beside it.
/// Doc */ #error doc comment broke out ??/
/// "quoted" \ back ??= ??/
class int super double {
  /** block doc /* #error inside ??/
  */
  param main = 2 "descr */ #error descr \" \\ ??/", NAN = 1 "??'??(??)??!??<??>??-??=";
  var P, V, y = 1 "start */ \n #error", ydot;
  var u "table */ \" ??/";
  alias port = (P, V) "alias */ #error \" \\";
  rel der(y) = -main*y;   // */ #error
  rel P = 2*/* inline */y;
  rel V = if y > 0.5 then u else 0;
  var m;
  rel y -> m { twice };   // inject.c: fails below y = 0.3, with the file name in the message
  var s, exit, nrt_main, z;   // names of the generated code and of C's library
  rel s = exit + nrt_main; rel exit = 1; rel nrt_main = 2;
  rel z = 2*table("tab*/\"q\"\\??/n.csv");
}

/// t: doc */ #error */
class double { var goto, w; rel goto = 2*w; }

/// a task doc */ #error ??/
task return on int {
  given w = 1, u = table("tab*/\"q\"\\??/n.csv");
  find y, P, V, goto, z, m, s;
  transient(t1 = 1, dt = 0.25);
  output "o\"\\??=*x.csv";
}
