drone_at(0, 0, 12).
holding(nothing).
battery(83).
is_landed(false).
spray_range(30).
person_radius(50).
bed(bed0).
at(bed0, 237, -139, 0).
target(bed0).
sprayed(bed0).
bed(bed1).
at(bed1, 359, -33, 0).
bed(bed2).
at(bed2, 307, 357, 0).
bed(bed3).
at(bed3, 267, 142, 0).
target(bed3).
bed(bed4).
at(bed4, -371, 76, 0).
bed(bed5).
at(bed5, 394, -145, 0).
bed(bed6).
at(bed6, 264, -347, 0).
target(bed6).
bed(bed7).
at(bed7, -240, -285, 0).
sprayed(bed7).
bed(bed8).
at(bed8, -20, 80, 0).
bed(bed9).
at(bed9, -148, -11, 0).
target(bed9).
bed(bed10).
at(bed10, 156, -296, 0).
bed(bed11).
at(bed11, 187, -145, 0).
bed(bed12).
at(bed12, -387, 348, 0).
target(bed12).
bed(bed13).
at(bed13, -179, 17, 0).
bed(bed14).
at(bed14, -114, -214, 0).
sprayed(bed14).
bed(bed15).
at(bed15, 384, -2, 0).
target(bed15).
bed(bed16).
at(bed16, -237, 380, 0).
bed(bed17).
at(bed17, -327, -258, 0).
bed(bed18).
at(bed18, 232, 232, 0).
target(bed18).
bed(bed19).
at(bed19, 55, -271, 0).
bed(bed20).
at(bed20, -265, -399, 0).
bed(bed21).
at(bed21, -395, -186, 0).
target(bed21).
sprayed(bed21).
bed(bed22).
at(bed22, 392, -180, 0).
bed(bed23).
at(bed23, -231, -230, 0).
bed(bed24).
at(bed24, -104, -79, 0).
target(bed24).
bed(bed25).
at(bed25, -197, 152, 0).
bed(bed26).
at(bed26, 294, 240, 0).
bed(bed27).
at(bed27, -191, -214, 0).
target(bed27).
bed(bed28).
at(bed28, 307, -199, 0).
sprayed(bed28).
bed(bed29).
at(bed29, -8, -95, 0).
bed(bed30).
at(bed30, -378, -31, 0).
target(bed30).
bed(bed31).
at(bed31, 24, -231, 0).
bed(bed32).
at(bed32, -251, -130, 0).
bed(bed33).
at(bed33, -334, -61, 0).
target(bed33).
bed(bed34).
at(bed34, -92, 217, 0).
bed(bed35).
at(bed35, 200, -397, 0).
sprayed(bed35).
bed(bed36).
at(bed36, 210, 294, 0).
target(bed36).
bed(bed37).
at(bed37, 324, -54, 0).
bed(bed38).
at(bed38, -333, -83, 0).
bed(bed39).
at(bed39, -37, -87, 0).
target(bed39).
object(o0, rock).
at(o0, 92, 313, 0).
object(o1, car).
at(o1, -77, -211, 0).
object(o2, truck).
at(o2, 92, 83, 0).
object(o3, person).
at(o3, 321, -220, 0).
object(o4, tree).
at(o4, -342, -138, 0).
object(o5, van).
at(o5, -377, 367, 0).
object(o6, bench).
at(o6, -34, 13, 0).
object(o7, rock).
at(o7, -382, 162, 0).
object(o8, car).
at(o8, 28, -26, 0).
object(o9, truck).
at(o9, -15, 192, 0).
object(o10, person).
at(o10, -391, 63, 0).
object(o11, tree).
at(o11, -353, 324, 0).
object(o12, van).
at(o12, -215, 238, 0).
object(o13, bench).
at(o13, -199, -279, 0).
object(o14, rock).
at(o14, 373, -149, 0).
object(o15, car).
at(o15, 73, -48, 0).
object(o16, truck).
at(o16, 124, -37, 0).
object(o17, person).
at(o17, 137, -144, 0).
object(o18, tree).
at(o18, 394, 73, 0).
object(o19, van).
at(o19, -290, 203, 0).
object(o20, bench).
at(o20, 366, 399, 0).
object(o21, rock).
at(o21, -24, -98, 0).
object(o22, car).
at(o22, -363, 43, 0).
object(o23, truck).
at(o23, -307, -187, 0).
object(o24, person).
at(o24, -52, 125, 0).
object(o25, tree).
at(o25, 225, -29, 0).
object(o26, van).
at(o26, -249, -52, 0).
object(o27, bench).
at(o27, -118, 319, 0).
object(o28, rock).
at(o28, 158, -306, 0).
object(o29, car).
at(o29, -81, 302, 0).
object(o30, truck).
at(o30, -76, -87, 0).
object(o31, person).
at(o31, -219, -320, 0).
object(o32, tree).
at(o32, 241, -248, 0).
object(o33, van).
at(o33, 338, 305, 0).
object(o34, bench).
at(o34, -84, 95, 0).
object(o35, rock).
at(o35, -235, 337, 0).
object(o36, car).
at(o36, -351, -318, 0).
object(o37, truck).
at(o37, 215, 146, 0).
object(o38, person).
at(o38, 15, -368, 0).
object(o39, tree).
at(o39, -157, 358, 0).
object(o40, van).
at(o40, 208, -48, 0).
object(o41, bench).
at(o41, -144, 66, 0).
object(o42, rock).
at(o42, 266, 31, 0).
object(o43, car).
at(o43, -251, -343, 0).
object(o44, truck).
at(o44, 253, -367, 0).
object(o45, person).
at(o45, 105, -58, 0).
object(o46, tree).
at(o46, -188, -267, 0).
object(o47, van).
at(o47, 349, 177, 0).
object(o48, bench).
at(o48, -265, 245, 0).
object(o49, rock).
at(o49, 23, -291, 0).
object(o50, car).
at(o50, -228, 44, 0).
object(o51, truck).
at(o51, -19, -248, 0).
object(o52, person).
at(o52, -340, 30, 0).
object(o53, tree).
at(o53, -99, -256, 0).
object(o54, van).
at(o54, 64, 235, 0).
object(o55, bench).
at(o55, -227, 134, 0).
object(o56, rock).
at(o56, 64, 99, 0).
object(o57, car).
at(o57, 305, 347, 0).
object(o58, truck).
at(o58, -75, 90, 0).
object(o59, person).
at(o59, -120, -102, 0).
object(o60, tree).
at(o60, 81, 13, 0).
object(o61, van).
at(o61, -250, -285, 0).
object(o62, bench).
at(o62, -14, 144, 0).
object(o63, rock).
at(o63, -217, 242, 0).
object(o64, car).
at(o64, 111, -54, 0).
object(o65, truck).
at(o65, -216, -309, 0).
object(o66, person).
at(o66, 103, -122, 0).
object(o67, tree).
at(o67, 127, 400, 0).
object(o68, van).
at(o68, 161, 114, 0).
object(o69, bench).
at(o69, -31, -336, 0).
object(o70, rock).
at(o70, 393, -36, 0).
object(o71, car).
at(o71, 311, 201, 0).
object(o72, truck).
at(o72, 279, -365, 0).
object(o73, person).
at(o73, 377, -87, 0).
object(o74, tree).
at(o74, -28, 172, 0).
object(o75, van).
at(o75, 321, 284, 0).
object(o76, bench).
at(o76, -113, 97, 0).
object(o77, rock).
at(o77, -129, 388, 0).
object(o78, car).
at(o78, 307, 333, 0).
object(o79, truck).
at(o79, -100, -52, 0).
object(o80, person).
at(o80, 265, -218, 0).
object(o81, tree).
at(o81, 194, -389, 0).
object(o82, van).
at(o82, 85, 160, 0).
object(o83, bench).
at(o83, 392, -144, 0).
object(o84, rock).
at(o84, -67, 287, 0).
object(o85, car).
at(o85, -120, 74, 0).
object(o86, truck).
at(o86, -105, 112, 0).
object(o87, person).
at(o87, 262, 289, 0).
object(o88, tree).
at(o88, -35, -44, 0).
object(o89, van).
at(o89, -120, 259, 0).
object(o90, bench).
at(o90, -47, 355, 0).
object(o91, rock).
at(o91, 18, -42, 0).
object(o92, car).
at(o92, -224, 304, 0).
object(o93, truck).
at(o93, 60, -27, 0).
object(o94, person).
at(o94, -58, 130, 0).
object(o95, tree).
at(o95, -255, 142, 0).
object(o96, van).
at(o96, -230, -197, 0).
object(o97, bench).
at(o97, -30, 88, 0).
object(o98, rock).
at(o98, -111, 308, 0).
object(o99, car).
at(o99, -320, 336, 0).
object(o100, truck).
at(o100, 286, 347, 0).
object(o101, person).
at(o101, 26, -225, 0).
object(o102, tree).
at(o102, 231, 399, 0).
object(o103, van).
at(o103, 194, 128, 0).
object(o104, bench).
at(o104, 281, 30, 0).
object(o105, rock).
at(o105, -91, 238, 0).
object(o106, car).
at(o106, 166, 393, 0).
object(o107, truck).
at(o107, 252, -123, 0).
object(o108, person).
at(o108, 337, -372, 0).
object(o109, tree).
at(o109, -200, -237, 0).
object(o110, van).
at(o110, 200, 51, 0).
object(o111, bench).
at(o111, 239, 265, 0).
object(o112, rock).
at(o112, -215, -176, 0).
object(o113, car).
at(o113, 377, 302, 0).
object(o114, truck).
at(o114, -216, 246, 0).
object(o115, person).
at(o115, 335, -358, 0).
object(o116, tree).
at(o116, 82, -169, 0).
object(o117, van).
at(o117, -231, -345, 0).
object(o118, bench).
at(o118, -264, -287, 0).
object(o119, rock).
at(o119, -76, -215, 0).
on(o0, bed0).
on(o5, bed5).
on(o10, bed10).
on(o15, bed15).
on(o20, bed20).
on(o25, bed25).
on(o30, bed30).
on(o35, bed35).
dist2(A, B, D) :- at(A, X1, Y1, _), at(B, X2, Y2, _), DX is X1 - X2, DY is Y1 - Y2, D is DX*DX + DY*DY.
drone_dist2(B, D) :- drone_at(X, Y, _), at(B, X2, Y2, _), DX is X - X2, DY is Y - Y2, D is DX*DX + DY*DY.

obstructed(B) :- on(O, B), object(O, rock).
obstructed(B) :- on(O, B), object(O, car).
person_near(B) :- object(P, person), dist2(P, B, D), person_radius(R), R2 is R*R, D < R2.
in_range(B) :- drone_dist2(B, D), spray_range(R), R2 is R*R, D < R2.

needs_spray(B) :- target(B), not sprayed(B).
sprayable(B) :- needs_spray(B), not obstructed(B), not person_near(B).

done(goal(spray_all)) :- not pending.
pending :- sprayable(_).

legal_action(spray(B), _) :- bed(B), in_range(B), sprayable(B).
legal_action(move_to(B), _) :- bed(B), is_landed(false), battery(L), L > 20, not obstructed(B).
legal_action(land, _) :- is_landed(false).
legal_action(takeoff, _) :- is_landed(true), battery(L), L > 20.

suggest(spray(B), S, goal(spray_all)) :- sprayable(B), in_range(B).
suggest(move_to(B), S, goal(spray_all)) :- sprayable(B), not in_range(B).
suggest(land, S, G) :- done(G).

choose_action(A, S, G) :- suggest(A, S, G), legal_action(A, S).
choose_action(A, S, _) :- legal_action(A, S).

% (the person check lives in sprayable/1)


?- choose_action(A, s0, goal(spray_all)).

