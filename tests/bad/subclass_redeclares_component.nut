// error: tests/bad/subclass_redeclares_component.nut:7:32: error: duplicate declaration of 'fluid' in class 'OilPipe'
// A subclass cannot give an inherited component another class; the note
// says how: a class choice where the class is used.
class Liquid { param rho = 870; }
class Oil super Liquid { param rho = 860; }
class Pipe { var fluid: Liquid; var Q, dp; rel dp = fluid.rho*Q; }
class OilPipe super Pipe { var fluid: Oil; }
