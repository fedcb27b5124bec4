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
bed(bed40).
at(bed40, 92, 313, 0).
bed(bed41).
at(bed41, -77, -211, 0).
bed(bed42).
at(bed42, 92, 83, 0).
target(bed42).
sprayed(bed42).
bed(bed43).
at(bed43, 321, -220, 0).
bed(bed44).
at(bed44, -342, -138, 0).
bed(bed45).
at(bed45, -377, 367, 0).
target(bed45).
bed(bed46).
at(bed46, -34, 13, 0).
bed(bed47).
at(bed47, -382, 162, 0).
bed(bed48).
at(bed48, 28, -26, 0).
target(bed48).
bed(bed49).
at(bed49, -15, 192, 0).
sprayed(bed49).
bed(bed50).
at(bed50, -391, 63, 0).
bed(bed51).
at(bed51, -353, 324, 0).
target(bed51).
bed(bed52).
at(bed52, -215, 238, 0).
bed(bed53).
at(bed53, -199, -279, 0).
bed(bed54).
at(bed54, 373, -149, 0).
target(bed54).
bed(bed55).
at(bed55, 73, -48, 0).
bed(bed56).
at(bed56, 124, -37, 0).
sprayed(bed56).
bed(bed57).
at(bed57, 137, -144, 0).
target(bed57).
bed(bed58).
at(bed58, 394, 73, 0).
bed(bed59).
at(bed59, -290, 203, 0).
bed(bed60).
at(bed60, 366, 399, 0).
target(bed60).
bed(bed61).
at(bed61, -24, -98, 0).
bed(bed62).
at(bed62, -363, 43, 0).
bed(bed63).
at(bed63, -307, -187, 0).
target(bed63).
sprayed(bed63).
bed(bed64).
at(bed64, -52, 125, 0).
bed(bed65).
at(bed65, 225, -29, 0).
bed(bed66).
at(bed66, -249, -52, 0).
target(bed66).
bed(bed67).
at(bed67, -118, 319, 0).
bed(bed68).
at(bed68, 158, -306, 0).
bed(bed69).
at(bed69, -81, 302, 0).
target(bed69).
bed(bed70).
at(bed70, -76, -87, 0).
sprayed(bed70).
bed(bed71).
at(bed71, -219, -320, 0).
bed(bed72).
at(bed72, 241, -248, 0).
target(bed72).
bed(bed73).
at(bed73, 338, 305, 0).
bed(bed74).
at(bed74, -84, 95, 0).
bed(bed75).
at(bed75, -235, 337, 0).
target(bed75).
bed(bed76).
at(bed76, -351, -318, 0).
bed(bed77).
at(bed77, 215, 146, 0).
sprayed(bed77).
bed(bed78).
at(bed78, 15, -368, 0).
target(bed78).
bed(bed79).
at(bed79, -157, 358, 0).
bed(bed80).
at(bed80, 208, -48, 0).
bed(bed81).
at(bed81, -144, 66, 0).
target(bed81).
bed(bed82).
at(bed82, 266, 31, 0).
bed(bed83).
at(bed83, -251, -343, 0).
bed(bed84).
at(bed84, 253, -367, 0).
target(bed84).
sprayed(bed84).
bed(bed85).
at(bed85, 105, -58, 0).
bed(bed86).
at(bed86, -188, -267, 0).
bed(bed87).
at(bed87, 349, 177, 0).
target(bed87).
bed(bed88).
at(bed88, -265, 245, 0).
bed(bed89).
at(bed89, 23, -291, 0).
bed(bed90).
at(bed90, -228, 44, 0).
target(bed90).
bed(bed91).
at(bed91, -19, -248, 0).
sprayed(bed91).
bed(bed92).
at(bed92, -340, 30, 0).
bed(bed93).
at(bed93, -99, -256, 0).
target(bed93).
bed(bed94).
at(bed94, 64, 235, 0).
bed(bed95).
at(bed95, -227, 134, 0).
bed(bed96).
at(bed96, 64, 99, 0).
target(bed96).
bed(bed97).
at(bed97, 305, 347, 0).
bed(bed98).
at(bed98, -75, 90, 0).
sprayed(bed98).
bed(bed99).
at(bed99, -120, -102, 0).
target(bed99).
object(o0, rock).
at(o0, 81, 13, 0).
object(o1, car).
at(o1, -250, -285, 0).
object(o2, truck).
at(o2, -14, 144, 0).
object(o3, person).
at(o3, -217, 242, 0).
object(o4, tree).
at(o4, 111, -54, 0).
object(o5, van).
at(o5, -216, -309, 0).
object(o6, bench).
at(o6, 103, -122, 0).
object(o7, rock).
at(o7, 127, 400, 0).
object(o8, car).
at(o8, 161, 114, 0).
object(o9, truck).
at(o9, -31, -336, 0).
object(o10, person).
at(o10, 393, -36, 0).
object(o11, tree).
at(o11, 311, 201, 0).
object(o12, van).
at(o12, 279, -365, 0).
object(o13, bench).
at(o13, 377, -87, 0).
object(o14, rock).
at(o14, -28, 172, 0).
object(o15, car).
at(o15, 321, 284, 0).
object(o16, truck).
at(o16, -113, 97, 0).
object(o17, person).
at(o17, -129, 388, 0).
object(o18, tree).
at(o18, 307, 333, 0).
object(o19, van).
at(o19, -100, -52, 0).
object(o20, bench).
at(o20, 265, -218, 0).
object(o21, rock).
at(o21, 194, -389, 0).
object(o22, car).
at(o22, 85, 160, 0).
object(o23, truck).
at(o23, 392, -144, 0).
object(o24, person).
at(o24, -67, 287, 0).
object(o25, tree).
at(o25, -120, 74, 0).
object(o26, van).
at(o26, -105, 112, 0).
object(o27, bench).
at(o27, 262, 289, 0).
object(o28, rock).
at(o28, -35, -44, 0).
object(o29, car).
at(o29, -120, 259, 0).
object(o30, truck).
at(o30, -47, 355, 0).
object(o31, person).
at(o31, 18, -42, 0).
object(o32, tree).
at(o32, -224, 304, 0).
object(o33, van).
at(o33, 60, -27, 0).
object(o34, bench).
at(o34, -58, 130, 0).
object(o35, rock).
at(o35, -255, 142, 0).
object(o36, car).
at(o36, -230, -197, 0).
object(o37, truck).
at(o37, -30, 88, 0).
object(o38, person).
at(o38, -111, 308, 0).
object(o39, tree).
at(o39, -320, 336, 0).
object(o40, van).
at(o40, 286, 347, 0).
object(o41, bench).
at(o41, 26, -225, 0).
object(o42, rock).
at(o42, 231, 399, 0).
object(o43, car).
at(o43, 194, 128, 0).
object(o44, truck).
at(o44, 281, 30, 0).
object(o45, person).
at(o45, -91, 238, 0).
object(o46, tree).
at(o46, 166, 393, 0).
object(o47, van).
at(o47, 252, -123, 0).
object(o48, bench).
at(o48, 337, -372, 0).
object(o49, rock).
at(o49, -200, -237, 0).
object(o50, car).
at(o50, 200, 51, 0).
object(o51, truck).
at(o51, 239, 265, 0).
object(o52, person).
at(o52, -215, -176, 0).
object(o53, tree).
at(o53, 377, 302, 0).
object(o54, van).
at(o54, -216, 246, 0).
object(o55, bench).
at(o55, 335, -358, 0).
object(o56, rock).
at(o56, 82, -169, 0).
object(o57, car).
at(o57, -231, -345, 0).
object(o58, truck).
at(o58, -264, -287, 0).
object(o59, person).
at(o59, -76, -215, 0).
object(o60, tree).
at(o60, 94, -202, 0).
object(o61, van).
at(o61, 161, -364, 0).
object(o62, bench).
at(o62, 25, 76, 0).
object(o63, rock).
at(o63, -41, -11, 0).
object(o64, car).
at(o64, 278, 226, 0).
object(o65, truck).
at(o65, -327, 204, 0).
object(o66, person).
at(o66, -191, -157, 0).
object(o67, tree).
at(o67, 335, -18, 0).
object(o68, van).
at(o68, -400, -42, 0).
object(o69, bench).
at(o69, 15, -115, 0).
object(o70, rock).
at(o70, 19, -283, 0).
object(o71, car).
at(o71, 305, 160, 0).
object(o72, truck).
at(o72, -18, -364, 0).
object(o73, person).
at(o73, 163, 228, 0).
object(o74, tree).
at(o74, -92, -303, 0).
object(o75, van).
at(o75, -98, 158, 0).
object(o76, bench).
at(o76, 124, -53, 0).
object(o77, rock).
at(o77, 194, -100, 0).
object(o78, car).
at(o78, -40, -268, 0).
object(o79, truck).
at(o79, 29, 19, 0).
object(o80, person).
at(o80, 177, 257, 0).
object(o81, tree).
at(o81, 151, -22, 0).
object(o82, van).
at(o82, 78, -255, 0).
object(o83, bench).
at(o83, -240, 210, 0).
object(o84, rock).
at(o84, -9, 177, 0).
object(o85, car).
at(o85, 88, -197, 0).
object(o86, truck).
at(o86, -264, 223, 0).
object(o87, person).
at(o87, -307, -41, 0).
object(o88, tree).
at(o88, 277, -400, 0).
object(o89, van).
at(o89, -9, -290, 0).
object(o90, bench).
at(o90, -67, 179, 0).
object(o91, rock).
at(o91, 229, 152, 0).
object(o92, car).
at(o92, -256, -67, 0).
object(o93, truck).
at(o93, 244, 177, 0).
object(o94, person).
at(o94, -16, 39, 0).
object(o95, tree).
at(o95, 42, -169, 0).
object(o96, van).
at(o96, 105, -102, 0).
object(o97, bench).
at(o97, 91, 325, 0).
object(o98, rock).
at(o98, -12, -7, 0).
object(o99, car).
at(o99, -238, 210, 0).
object(o100, truck).
at(o100, 208, -134, 0).
object(o101, person).
at(o101, 358, -92, 0).
object(o102, tree).
at(o102, 108, -143, 0).
object(o103, van).
at(o103, 25, -380, 0).
object(o104, bench).
at(o104, -74, -86, 0).
object(o105, rock).
at(o105, 103, -107, 0).
object(o106, car).
at(o106, -254, 88, 0).
object(o107, truck).
at(o107, -376, -276, 0).
object(o108, person).
at(o108, 275, 236, 0).
object(o109, tree).
at(o109, 54, -149, 0).
object(o110, van).
at(o110, -100, -360, 0).
object(o111, bench).
at(o111, 400, -261, 0).
object(o112, rock).
at(o112, 1, -387, 0).
object(o113, car).
at(o113, 91, 145, 0).
object(o114, truck).
at(o114, 173, -120, 0).
object(o115, person).
at(o115, -151, 85, 0).
object(o116, tree).
at(o116, 400, -363, 0).
object(o117, van).
at(o117, -149, 101, 0).
object(o118, bench).
at(o118, -126, -242, 0).
object(o119, rock).
at(o119, 338, -108, 0).
object(o120, car).
at(o120, -100, 104, 0).
object(o121, truck).
at(o121, 222, 86, 0).
object(o122, person).
at(o122, 130, 260, 0).
object(o123, tree).
at(o123, 218, 361, 0).
object(o124, van).
at(o124, -279, -384, 0).
object(o125, bench).
at(o125, 378, -271, 0).
object(o126, rock).
at(o126, -93, -111, 0).
object(o127, car).
at(o127, 146, 325, 0).
object(o128, truck).
at(o128, -56, 228, 0).
object(o129, person).
at(o129, -97, 348, 0).
object(o130, tree).
at(o130, 142, -373, 0).
object(o131, van).
at(o131, 75, -42, 0).
object(o132, bench).
at(o132, -31, 298, 0).
object(o133, rock).
at(o133, 362, 204, 0).
object(o134, car).
at(o134, -265, -363, 0).
object(o135, truck).
at(o135, -398, -142, 0).
object(o136, person).
at(o136, 166, 66, 0).
object(o137, tree).
at(o137, 302, -290, 0).
object(o138, van).
at(o138, 303, 158, 0).
object(o139, bench).
at(o139, -205, -386, 0).
object(o140, rock).
at(o140, 39, 397, 0).
object(o141, car).
at(o141, 37, 209, 0).
object(o142, truck).
at(o142, 189, 305, 0).
object(o143, person).
at(o143, 325, 247, 0).
object(o144, tree).
at(o144, 264, 93, 0).
object(o145, van).
at(o145, -6, 87, 0).
object(o146, bench).
at(o146, 1, 298, 0).
object(o147, rock).
at(o147, 336, -199, 0).
object(o148, car).
at(o148, -97, 76, 0).
object(o149, truck).
at(o149, 376, -333, 0).
object(o150, person).
at(o150, -90, -397, 0).
object(o151, tree).
at(o151, 311, 397, 0).
object(o152, van).
at(o152, 43, 196, 0).
object(o153, bench).
at(o153, -107, 263, 0).
object(o154, rock).
at(o154, 399, 83, 0).
object(o155, car).
at(o155, -82, -254, 0).
object(o156, truck).
at(o156, -231, 89, 0).
object(o157, person).
at(o157, 311, 162, 0).
object(o158, tree).
at(o158, 109, -62, 0).
object(o159, van).
at(o159, 150, -243, 0).
object(o160, bench).
at(o160, 35, 199, 0).
object(o161, rock).
at(o161, 154, -351, 0).
object(o162, car).
at(o162, -330, 350, 0).
object(o163, truck).
at(o163, -165, -127, 0).
object(o164, person).
at(o164, -313, -336, 0).
object(o165, tree).
at(o165, 279, -374, 0).
object(o166, van).
at(o166, -59, 339, 0).
object(o167, bench).
at(o167, 39, -330, 0).
object(o168, rock).
at(o168, 14, 318, 0).
object(o169, car).
at(o169, 98, -350, 0).
object(o170, truck).
at(o170, -274, -275, 0).
object(o171, person).
at(o171, -176, 229, 0).
object(o172, tree).
at(o172, 261, -287, 0).
object(o173, van).
at(o173, 329, -263, 0).
object(o174, bench).
at(o174, -101, 322, 0).
object(o175, rock).
at(o175, 48, -247, 0).
object(o176, car).
at(o176, -213, 225, 0).
object(o177, truck).
at(o177, -211, 23, 0).
object(o178, person).
at(o178, -235, -332, 0).
object(o179, tree).
at(o179, 237, -182, 0).
object(o180, van).
at(o180, -356, 168, 0).
object(o181, bench).
at(o181, -290, 276, 0).
object(o182, rock).
at(o182, -12, 363, 0).
object(o183, car).
at(o183, -327, -114, 0).
object(o184, truck).
at(o184, -342, 184, 0).
object(o185, person).
at(o185, 189, -279, 0).
object(o186, tree).
at(o186, 360, 8, 0).
object(o187, van).
at(o187, 238, -263, 0).
object(o188, bench).
at(o188, -390, 42, 0).
object(o189, rock).
at(o189, -307, -78, 0).
object(o190, car).
at(o190, 301, 214, 0).
object(o191, truck).
at(o191, 101, 101, 0).
object(o192, person).
at(o192, -39, 271, 0).
object(o193, tree).
at(o193, -17, -343, 0).
object(o194, van).
at(o194, -259, 314, 0).
object(o195, bench).
at(o195, -99, -246, 0).
object(o196, rock).
at(o196, 182, 246, 0).
object(o197, car).
at(o197, 294, 117, 0).
object(o198, truck).
at(o198, -103, 168, 0).
object(o199, person).
at(o199, 163, 235, 0).
object(o200, tree).
at(o200, -175, -131, 0).
object(o201, van).
at(o201, -336, 164, 0).
object(o202, bench).
at(o202, -159, -140, 0).
object(o203, rock).
at(o203, 368, -110, 0).
object(o204, car).
at(o204, 129, -264, 0).
object(o205, truck).
at(o205, -160, -20, 0).
object(o206, person).
at(o206, 64, 354, 0).
object(o207, tree).
at(o207, -2, -217, 0).
object(o208, van).
at(o208, -266, 330, 0).
object(o209, bench).
at(o209, -381, 270, 0).
object(o210, rock).
at(o210, -51, -313, 0).
object(o211, car).
at(o211, 186, 283, 0).
object(o212, truck).
at(o212, -364, -307, 0).
object(o213, person).
at(o213, -273, 118, 0).
object(o214, tree).
at(o214, 208, 64, 0).
object(o215, van).
at(o215, -156, -1, 0).
object(o216, bench).
at(o216, 73, 91, 0).
object(o217, rock).
at(o217, -69, -290, 0).
object(o218, car).
at(o218, 143, -370, 0).
object(o219, truck).
at(o219, 155, 342, 0).
object(o220, person).
at(o220, -7, -346, 0).
object(o221, tree).
at(o221, -246, 39, 0).
object(o222, van).
at(o222, 297, -172, 0).
object(o223, bench).
at(o223, 367, -282, 0).
object(o224, rock).
at(o224, -315, 281, 0).
object(o225, car).
at(o225, 103, -184, 0).
object(o226, truck).
at(o226, -257, 318, 0).
object(o227, person).
at(o227, 239, -16, 0).
object(o228, tree).
at(o228, -38, -160, 0).
object(o229, van).
at(o229, -104, -59, 0).
object(o230, bench).
at(o230, 228, 322, 0).
object(o231, rock).
at(o231, -43, -5, 0).
object(o232, car).
at(o232, -13, -261, 0).
object(o233, truck).
at(o233, 340, -34, 0).
object(o234, person).
at(o234, 263, -97, 0).
object(o235, tree).
at(o235, 246, 43, 0).
object(o236, van).
at(o236, -30, 129, 0).
object(o237, bench).
at(o237, -363, 206, 0).
object(o238, rock).
at(o238, 187, -180, 0).
object(o239, car).
at(o239, 357, -216, 0).
object(o240, truck).
at(o240, 5, -336, 0).
object(o241, person).
at(o241, -301, -363, 0).
object(o242, tree).
at(o242, -367, -210, 0).
object(o243, van).
at(o243, -193, -200, 0).
object(o244, bench).
at(o244, -360, 101, 0).
object(o245, rock).
at(o245, 92, 277, 0).
object(o246, car).
at(o246, 378, -44, 0).
object(o247, truck).
at(o247, -400, 37, 0).
object(o248, person).
at(o248, 81, -93, 0).
object(o249, tree).
at(o249, 234, 38, 0).
object(o250, van).
at(o250, -69, 76, 0).
object(o251, bench).
at(o251, 72, -298, 0).
object(o252, rock).
at(o252, -204, -242, 0).
object(o253, car).
at(o253, 269, -238, 0).
object(o254, truck).
at(o254, -328, -17, 0).
object(o255, person).
at(o255, -6, 80, 0).
object(o256, tree).
at(o256, -245, 165, 0).
object(o257, van).
at(o257, -140, -288, 0).
object(o258, bench).
at(o258, -116, -235, 0).
object(o259, rock).
at(o259, 368, -107, 0).
object(o260, car).
at(o260, 288, -160, 0).
object(o261, truck).
at(o261, -367, 93, 0).
object(o262, person).
at(o262, -368, -48, 0).
object(o263, tree).
at(o263, 370, -23, 0).
object(o264, van).
at(o264, -77, -340, 0).
object(o265, bench).
at(o265, 304, -378, 0).
object(o266, rock).
at(o266, 289, 67, 0).
object(o267, car).
at(o267, 83, -241, 0).
object(o268, truck).
at(o268, -280, 284, 0).
object(o269, person).
at(o269, -68, -102, 0).
object(o270, tree).
at(o270, 64, 290, 0).
object(o271, van).
at(o271, -155, 346, 0).
object(o272, bench).
at(o272, -233, -366, 0).
object(o273, rock).
at(o273, -195, 331, 0).
object(o274, car).
at(o274, -375, 188, 0).
object(o275, truck).
at(o275, -164, 272, 0).
object(o276, person).
at(o276, -320, 232, 0).
object(o277, tree).
at(o277, 10, 323, 0).
object(o278, van).
at(o278, -28, 296, 0).
object(o279, bench).
at(o279, -81, -212, 0).
object(o280, rock).
at(o280, 79, -30, 0).
object(o281, car).
at(o281, -111, -332, 0).
object(o282, truck).
at(o282, 349, 335, 0).
object(o283, person).
at(o283, 79, -233, 0).
object(o284, tree).
at(o284, 394, -154, 0).
object(o285, van).
at(o285, -221, 288, 0).
object(o286, bench).
at(o286, -187, -356, 0).
object(o287, rock).
at(o287, 261, 223, 0).
object(o288, car).
at(o288, 40, 343, 0).
object(o289, truck).
at(o289, -123, -394, 0).
object(o290, person).
at(o290, 73, -338, 0).
object(o291, tree).
at(o291, 63, 397, 0).
object(o292, van).
at(o292, 297, 20, 0).
object(o293, bench).
at(o293, -227, -354, 0).
object(o294, rock).
at(o294, -366, 161, 0).
object(o295, car).
at(o295, 131, 178, 0).
object(o296, truck).
at(o296, -42, -304, 0).
object(o297, person).
at(o297, 333, -328, 0).
object(o298, tree).
at(o298, -158, 102, 0).
object(o299, van).
at(o299, -306, 82, 0).
object(o300, bench).
at(o300, -345, 299, 0).
object(o301, rock).
at(o301, -151, 259, 0).
object(o302, car).
at(o302, -349, 109, 0).
object(o303, truck).
at(o303, 6, 400, 0).
object(o304, person).
at(o304, -339, -351, 0).
object(o305, tree).
at(o305, -139, 17, 0).
object(o306, van).
at(o306, 56, -87, 0).
object(o307, bench).
at(o307, 255, -348, 0).
object(o308, rock).
at(o308, -362, -201, 0).
object(o309, car).
at(o309, -217, 312, 0).
object(o310, truck).
at(o310, 120, 255, 0).
object(o311, person).
at(o311, 12, -208, 0).
object(o312, tree).
at(o312, 144, -161, 0).
object(o313, van).
at(o313, -314, -79, 0).
object(o314, bench).
at(o314, -290, -312, 0).
object(o315, rock).
at(o315, 154, -235, 0).
object(o316, car).
at(o316, 212, -323, 0).
object(o317, truck).
at(o317, 347, -181, 0).
object(o318, person).
at(o318, 239, -383, 0).
object(o319, tree).
at(o319, 51, 152, 0).
object(o320, van).
at(o320, -34, 98, 0).
object(o321, bench).
at(o321, 33, 185, 0).
object(o322, rock).
at(o322, 386, -15, 0).
object(o323, car).
at(o323, 134, 240, 0).
object(o324, truck).
at(o324, -265, 343, 0).
object(o325, person).
at(o325, -388, 374, 0).
object(o326, tree).
at(o326, -86, 305, 0).
object(o327, van).
at(o327, 59, -171, 0).
object(o328, bench).
at(o328, 167, -282, 0).
object(o329, rock).
at(o329, -258, -81, 0).
object(o330, car).
at(o330, 94, -311, 0).
object(o331, truck).
at(o331, 398, 390, 0).
object(o332, person).
at(o332, -131, 12, 0).
object(o333, tree).
at(o333, -80, -265, 0).
object(o334, van).
at(o334, -268, 149, 0).
object(o335, bench).
at(o335, -317, 82, 0).
object(o336, rock).
at(o336, -150, 313, 0).
object(o337, car).
at(o337, -314, 38, 0).
object(o338, truck).
at(o338, 190, 282, 0).
object(o339, person).
at(o339, -149, -118, 0).
object(o340, tree).
at(o340, -338, 104, 0).
object(o341, van).
at(o341, 317, -146, 0).
object(o342, bench).
at(o342, -351, 320, 0).
object(o343, rock).
at(o343, -196, -108, 0).
object(o344, car).
at(o344, -18, -300, 0).
object(o345, truck).
at(o345, -327, 30, 0).
object(o346, person).
at(o346, 387, -79, 0).
object(o347, tree).
at(o347, -12, 370, 0).
object(o348, van).
at(o348, 387, 169, 0).
object(o349, bench).
at(o349, -400, -108, 0).
object(o350, rock).
at(o350, 269, 377, 0).
object(o351, car).
at(o351, -266, 188, 0).
object(o352, truck).
at(o352, -372, 52, 0).
object(o353, person).
at(o353, -254, 304, 0).
object(o354, tree).
at(o354, 271, 400, 0).
object(o355, van).
at(o355, -381, 345, 0).
object(o356, bench).
at(o356, -352, 318, 0).
object(o357, rock).
at(o357, 37, -126, 0).
object(o358, car).
at(o358, -291, -9, 0).
object(o359, truck).
at(o359, 175, -267, 0).
object(o360, person).
at(o360, -72, -333, 0).
object(o361, tree).
at(o361, -87, -227, 0).
object(o362, van).
at(o362, -260, -132, 0).
object(o363, bench).
at(o363, 109, 292, 0).
object(o364, rock).
at(o364, -70, -108, 0).
object(o365, car).
at(o365, -366, -335, 0).
object(o366, truck).
at(o366, 155, 382, 0).
object(o367, person).
at(o367, 356, 170, 0).
object(o368, tree).
at(o368, -372, -372, 0).
object(o369, van).
at(o369, -276, -349, 0).
object(o370, bench).
at(o370, -267, -35, 0).
object(o371, rock).
at(o371, 46, -136, 0).
object(o372, car).
at(o372, 226, -383, 0).
object(o373, truck).
at(o373, -164, 140, 0).
object(o374, person).
at(o374, 39, -272, 0).
object(o375, tree).
at(o375, -29, -194, 0).
object(o376, van).
at(o376, -62, -34, 0).
object(o377, bench).
at(o377, -388, -233, 0).
object(o378, rock).
at(o378, 198, 234, 0).
object(o379, car).
at(o379, -233, 344, 0).
object(o380, truck).
at(o380, -303, -126, 0).
object(o381, person).
at(o381, 143, 220, 0).
object(o382, tree).
at(o382, -225, 245, 0).
object(o383, van).
at(o383, 326, -253, 0).
object(o384, bench).
at(o384, 56, 383, 0).
object(o385, rock).
at(o385, 44, 39, 0).
object(o386, car).
at(o386, -279, -59, 0).
object(o387, truck).
at(o387, -76, 56, 0).
object(o388, person).
at(o388, -167, 72, 0).
object(o389, tree).
at(o389, 210, 44, 0).
object(o390, van).
at(o390, -225, 52, 0).
object(o391, bench).
at(o391, -351, 385, 0).
object(o392, rock).
at(o392, 284, -236, 0).
object(o393, car).
at(o393, 145, 84, 0).
object(o394, truck).
at(o394, 103, 210, 0).
object(o395, person).
at(o395, -399, -294, 0).
object(o396, tree).
at(o396, -271, 29, 0).
object(o397, van).
at(o397, 301, -347, 0).
object(o398, bench).
at(o398, -188, -399, 0).
object(o399, rock).
at(o399, -367, 190, 0).
object(o400, car).
at(o400, -159, 93, 0).
object(o401, truck).
at(o401, 321, -38, 0).
object(o402, person).
at(o402, 2, 75, 0).
object(o403, tree).
at(o403, -180, -194, 0).
object(o404, van).
at(o404, -117, -195, 0).
object(o405, bench).
at(o405, -90, 175, 0).
object(o406, rock).
at(o406, 128, -35, 0).
object(o407, car).
at(o407, 382, 369, 0).
object(o408, truck).
at(o408, -153, -25, 0).
object(o409, person).
at(o409, -40, -146, 0).
object(o410, tree).
at(o410, 279, -337, 0).
object(o411, van).
at(o411, 232, 106, 0).
object(o412, bench).
at(o412, 10, -43, 0).
object(o413, rock).
at(o413, -254, -254, 0).
object(o414, car).
at(o414, -156, 101, 0).
object(o415, truck).
at(o415, -10, -362, 0).
object(o416, person).
at(o416, -304, -227, 0).
object(o417, tree).
at(o417, 6, -299, 0).
object(o418, van).
at(o418, 371, 334, 0).
object(o419, bench).
at(o419, -112, -196, 0).
object(o420, rock).
at(o420, 373, -69, 0).
object(o421, car).
at(o421, 88, 299, 0).
object(o422, truck).
at(o422, 81, 146, 0).
object(o423, person).
at(o423, 238, -307, 0).
object(o424, tree).
at(o424, -197, -15, 0).
object(o425, van).
at(o425, 305, -390, 0).
object(o426, bench).
at(o426, -294, 124, 0).
object(o427, rock).
at(o427, 219, 200, 0).
object(o428, car).
at(o428, 235, -211, 0).
object(o429, truck).
at(o429, -2, -378, 0).
object(o430, person).
at(o430, -76, 294, 0).
object(o431, tree).
at(o431, -373, 224, 0).
object(o432, van).
at(o432, -81, 125, 0).
object(o433, bench).
at(o433, -8, 113, 0).
object(o434, rock).
at(o434, 87, 158, 0).
object(o435, car).
at(o435, 320, 307, 0).
object(o436, truck).
at(o436, 8, 60, 0).
object(o437, person).
at(o437, 193, 309, 0).
object(o438, tree).
at(o438, 170, 286, 0).
object(o439, van).
at(o439, -338, 149, 0).
object(o440, bench).
at(o440, -250, 26, 0).
object(o441, rock).
at(o441, -29, 207, 0).
object(o442, car).
at(o442, -380, 295, 0).
object(o443, truck).
at(o443, 388, 134, 0).
object(o444, person).
at(o444, -189, -110, 0).
object(o445, tree).
at(o445, -107, -321, 0).
object(o446, van).
at(o446, -373, -311, 0).
object(o447, bench).
at(o447, 392, -36, 0).
object(o448, rock).
at(o448, 225, 194, 0).
object(o449, car).
at(o449, 377, 331, 0).
object(o450, truck).
at(o450, 23, -86, 0).
object(o451, person).
at(o451, -386, -119, 0).
object(o452, tree).
at(o452, 333, -160, 0).
object(o453, van).
at(o453, -327, -362, 0).
object(o454, bench).
at(o454, 371, -310, 0).
object(o455, rock).
at(o455, 286, -93, 0).
object(o456, car).
at(o456, -41, 304, 0).
object(o457, truck).
at(o457, 356, 220, 0).
object(o458, person).
at(o458, 225, 175, 0).
object(o459, tree).
at(o459, -187, 94, 0).
object(o460, van).
at(o460, 129, -306, 0).
object(o461, bench).
at(o461, -277, -156, 0).
object(o462, rock).
at(o462, -50, 157, 0).
object(o463, car).
at(o463, 33, 2, 0).
object(o464, truck).
at(o464, -397, 287, 0).
object(o465, person).
at(o465, -1, -13, 0).
object(o466, tree).
at(o466, -218, 368, 0).
object(o467, van).
at(o467, 268, 141, 0).
object(o468, bench).
at(o468, -188, 293, 0).
object(o469, rock).
at(o469, 228, -71, 0).
object(o470, car).
at(o470, -5, -69, 0).
object(o471, truck).
at(o471, -289, 305, 0).
object(o472, person).
at(o472, 166, 304, 0).
object(o473, tree).
at(o473, 332, -18, 0).
object(o474, van).
at(o474, -146, -298, 0).
object(o475, bench).
at(o475, -183, -100, 0).
object(o476, rock).
at(o476, -88, -126, 0).
object(o477, car).
at(o477, 237, -321, 0).
object(o478, truck).
at(o478, -229, -322, 0).
object(o479, person).
at(o479, 247, 22, 0).
object(o480, tree).
at(o480, 384, -211, 0).
object(o481, van).
at(o481, -170, 271, 0).
object(o482, bench).
at(o482, -336, 183, 0).
object(o483, rock).
at(o483, 179, 241, 0).
object(o484, car).
at(o484, 255, 159, 0).
object(o485, truck).
at(o485, 345, 16, 0).
object(o486, person).
at(o486, 26, -164, 0).
object(o487, tree).
at(o487, 35, 94, 0).
object(o488, van).
at(o488, 141, 210, 0).
object(o489, bench).
at(o489, -150, -91, 0).
object(o490, rock).
at(o490, 28, -113, 0).
object(o491, car).
at(o491, -314, 219, 0).
object(o492, truck).
at(o492, -62, -209, 0).
object(o493, person).
at(o493, 31, -369, 0).
object(o494, tree).
at(o494, -248, -282, 0).
object(o495, van).
at(o495, -98, 176, 0).
object(o496, bench).
at(o496, 168, 217, 0).
object(o497, rock).
at(o497, 176, -212, 0).
object(o498, car).
at(o498, 44, -206, 0).
object(o499, truck).
at(o499, -67, 208, 0).
object(o500, person).
at(o500, -296, 261, 0).
object(o501, tree).
at(o501, 306, -62, 0).
object(o502, van).
at(o502, 346, -322, 0).
object(o503, bench).
at(o503, -338, 96, 0).
object(o504, rock).
at(o504, -259, 131, 0).
object(o505, car).
at(o505, -326, -74, 0).
object(o506, truck).
at(o506, -207, 79, 0).
object(o507, person).
at(o507, 260, -7, 0).
object(o508, tree).
at(o508, -166, 313, 0).
object(o509, van).
at(o509, 230, 88, 0).
object(o510, bench).
at(o510, -297, -399, 0).
object(o511, rock).
at(o511, -202, 288, 0).
object(o512, car).
at(o512, -240, -286, 0).
object(o513, truck).
at(o513, -305, -57, 0).
object(o514, person).
at(o514, -245, -24, 0).
object(o515, tree).
at(o515, 230, 378, 0).
object(o516, van).
at(o516, -293, 188, 0).
object(o517, bench).
at(o517, 376, 51, 0).
object(o518, rock).
at(o518, 353, -70, 0).
object(o519, car).
at(o519, 388, -213, 0).
object(o520, truck).
at(o520, 330, 162, 0).
object(o521, person).
at(o521, 194, 240, 0).
object(o522, tree).
at(o522, -295, -26, 0).
object(o523, van).
at(o523, -295, -334, 0).
object(o524, bench).
at(o524, -200, -189, 0).
object(o525, rock).
at(o525, -69, -17, 0).
object(o526, car).
at(o526, -223, 69, 0).
object(o527, truck).
at(o527, 296, 360, 0).
object(o528, person).
at(o528, 383, -315, 0).
object(o529, tree).
at(o529, -149, 12, 0).
object(o530, van).
at(o530, 156, 77, 0).
object(o531, bench).
at(o531, -16, -395, 0).
object(o532, rock).
at(o532, -280, 211, 0).
object(o533, car).
at(o533, -17, -265, 0).
object(o534, truck).
at(o534, 300, -397, 0).
object(o535, person).
at(o535, 107, -10, 0).
object(o536, tree).
at(o536, -50, 360, 0).
object(o537, van).
at(o537, -327, 102, 0).
object(o538, bench).
at(o538, 378, 338, 0).
object(o539, rock).
at(o539, 329, -97, 0).
object(o540, car).
at(o540, -384, -281, 0).
object(o541, truck).
at(o541, 90, -38, 0).
object(o542, person).
at(o542, 368, 355, 0).
object(o543, tree).
at(o543, -200, -49, 0).
object(o544, van).
at(o544, -9, -255, 0).
object(o545, bench).
at(o545, -103, 110, 0).
object(o546, rock).
at(o546, 257, 313, 0).
object(o547, car).
at(o547, 384, -310, 0).
object(o548, truck).
at(o548, 189, -288, 0).
object(o549, person).
at(o549, -97, 17, 0).
object(o550, tree).
at(o550, -55, -336, 0).
object(o551, van).
at(o551, 131, 42, 0).
object(o552, bench).
at(o552, -349, -175, 0).
object(o553, rock).
at(o553, 30, -157, 0).
object(o554, car).
at(o554, -123, 282, 0).
object(o555, truck).
at(o555, 337, -325, 0).
object(o556, person).
at(o556, -251, -123, 0).
object(o557, tree).
at(o557, -302, 166, 0).
object(o558, van).
at(o558, 89, 42, 0).
object(o559, bench).
at(o559, -216, 154, 0).
object(o560, rock).
at(o560, -5, -150, 0).
object(o561, car).
at(o561, -306, 63, 0).
object(o562, truck).
at(o562, -36, -268, 0).
object(o563, person).
at(o563, -315, -395, 0).
object(o564, tree).
at(o564, 384, -256, 0).
object(o565, van).
at(o565, -31, -384, 0).
object(o566, bench).
at(o566, -379, -144, 0).
object(o567, rock).
at(o567, 175, 69, 0).
object(o568, car).
at(o568, -8, 129, 0).
object(o569, truck).
at(o569, -320, -346, 0).
object(o570, person).
at(o570, -177, -202, 0).
object(o571, tree).
at(o571, 53, -388, 0).
object(o572, van).
at(o572, 83, 131, 0).
object(o573, bench).
at(o573, -313, -115, 0).
object(o574, rock).
at(o574, 212, 303, 0).
object(o575, car).
at(o575, 81, 120, 0).
object(o576, truck).
at(o576, -377, -346, 0).
object(o577, person).
at(o577, -237, 2, 0).
object(o578, tree).
at(o578, 389, 397, 0).
object(o579, van).
at(o579, 112, 45, 0).
object(o580, bench).
at(o580, 207, 276, 0).
object(o581, rock).
at(o581, 260, 233, 0).
object(o582, car).
at(o582, 251, 201, 0).
object(o583, truck).
at(o583, -364, -180, 0).
object(o584, person).
at(o584, -376, 31, 0).
object(o585, tree).
at(o585, 388, 340, 0).
object(o586, van).
at(o586, 23, 42, 0).
object(o587, bench).
at(o587, -13, -385, 0).
object(o588, rock).
at(o588, 374, -230, 0).
object(o589, car).
at(o589, -54, -249, 0).
object(o590, truck).
at(o590, -90, 399, 0).
object(o591, person).
at(o591, -205, 32, 0).
object(o592, tree).
at(o592, -322, -22, 0).
object(o593, van).
at(o593, -179, 3, 0).
object(o594, bench).
at(o594, 31, -205, 0).
object(o595, rock).
at(o595, -123, -258, 0).
object(o596, car).
at(o596, 81, -28, 0).
object(o597, truck).
at(o597, -107, -398, 0).
object(o598, person).
at(o598, 282, 248, 0).
object(o599, tree).
at(o599, -274, 387, 0).
object(o600, van).
at(o600, -227, 376, 0).
object(o601, bench).
at(o601, 68, -322, 0).
object(o602, rock).
at(o602, -325, 303, 0).
object(o603, car).
at(o603, -10, -364, 0).
object(o604, truck).
at(o604, 19, -247, 0).
object(o605, person).
at(o605, -199, 263, 0).
object(o606, tree).
at(o606, -382, 365, 0).
object(o607, van).
at(o607, 105, -75, 0).
object(o608, bench).
at(o608, 213, 69, 0).
object(o609, rock).
at(o609, -261, 79, 0).
object(o610, car).
at(o610, -158, -321, 0).
object(o611, truck).
at(o611, -27, 233, 0).
object(o612, person).
at(o612, -369, -386, 0).
object(o613, tree).
at(o613, -211, 39, 0).
object(o614, van).
at(o614, -313, -127, 0).
object(o615, bench).
at(o615, -266, 371, 0).
object(o616, rock).
at(o616, 269, -19, 0).
object(o617, car).
at(o617, -58, 393, 0).
object(o618, truck).
at(o618, -181, -245, 0).
object(o619, person).
at(o619, -100, 130, 0).
object(o620, tree).
at(o620, 318, 170, 0).
object(o621, van).
at(o621, -308, -110, 0).
object(o622, bench).
at(o622, -287, -292, 0).
object(o623, rock).
at(o623, 258, 9, 0).
object(o624, car).
at(o624, -17, -90, 0).
object(o625, truck).
at(o625, -23, 89, 0).
object(o626, person).
at(o626, 160, 195, 0).
object(o627, tree).
at(o627, 54, -154, 0).
object(o628, van).
at(o628, 182, -257, 0).
object(o629, bench).
at(o629, -131, -383, 0).
object(o630, rock).
at(o630, 158, -388, 0).
object(o631, car).
at(o631, 349, -6, 0).
object(o632, truck).
at(o632, -264, -157, 0).
object(o633, person).
at(o633, 92, 280, 0).
object(o634, tree).
at(o634, 322, -343, 0).
object(o635, van).
at(o635, -392, -385, 0).
object(o636, bench).
at(o636, 389, -184, 0).
object(o637, rock).
at(o637, 28, -162, 0).
object(o638, car).
at(o638, 116, 333, 0).
object(o639, truck).
at(o639, 225, -159, 0).
object(o640, person).
at(o640, -86, -343, 0).
object(o641, tree).
at(o641, 112, -156, 0).
object(o642, van).
at(o642, -361, 308, 0).
object(o643, bench).
at(o643, -6, -46, 0).
object(o644, rock).
at(o644, 395, -379, 0).
object(o645, car).
at(o645, 171, -96, 0).
object(o646, truck).
at(o646, 50, 60, 0).
object(o647, person).
at(o647, -295, 270, 0).
object(o648, tree).
at(o648, -274, -21, 0).
object(o649, van).
at(o649, 182, 142, 0).
object(o650, bench).
at(o650, -118, 330, 0).
object(o651, rock).
at(o651, 197, 208, 0).
object(o652, car).
at(o652, -1, -14, 0).
object(o653, truck).
at(o653, -91, -230, 0).
object(o654, person).
at(o654, 205, 298, 0).
object(o655, tree).
at(o655, -321, 260, 0).
object(o656, van).
at(o656, 59, -344, 0).
object(o657, bench).
at(o657, 353, -183, 0).
object(o658, rock).
at(o658, 141, 234, 0).
object(o659, car).
at(o659, -2, -300, 0).
object(o660, truck).
at(o660, 125, -94, 0).
object(o661, person).
at(o661, 164, -18, 0).
object(o662, tree).
at(o662, 18, -259, 0).
object(o663, van).
at(o663, 67, -41, 0).
object(o664, bench).
at(o664, -336, 106, 0).
object(o665, rock).
at(o665, -397, 179, 0).
object(o666, car).
at(o666, 178, -188, 0).
object(o667, truck).
at(o667, 180, 64, 0).
object(o668, person).
at(o668, -357, -339, 0).
object(o669, tree).
at(o669, 359, -310, 0).
object(o670, van).
at(o670, -281, -50, 0).
object(o671, bench).
at(o671, -253, -17, 0).
object(o672, rock).
at(o672, -52, -131, 0).
object(o673, car).
at(o673, -118, 95, 0).
object(o674, truck).
at(o674, -253, 358, 0).
object(o675, person).
at(o675, -273, -132, 0).
object(o676, tree).
at(o676, -143, -375, 0).
object(o677, van).
at(o677, 240, -142, 0).
object(o678, bench).
at(o678, -3, -230, 0).
object(o679, rock).
at(o679, 243, -149, 0).
object(o680, car).
at(o680, 318, -131, 0).
object(o681, truck).
at(o681, 206, 49, 0).
object(o682, person).
at(o682, -219, 208, 0).
object(o683, tree).
at(o683, -260, 179, 0).
object(o684, van).
at(o684, -347, 357, 0).
object(o685, bench).
at(o685, -37, 174, 0).
object(o686, rock).
at(o686, -274, -391, 0).
object(o687, car).
at(o687, 66, -356, 0).
object(o688, truck).
at(o688, 310, 225, 0).
object(o689, person).
at(o689, 106, 290, 0).
object(o690, tree).
at(o690, 265, -360, 0).
object(o691, van).
at(o691, -374, 202, 0).
object(o692, bench).
at(o692, 21, -280, 0).
object(o693, rock).
at(o693, 22, 338, 0).
object(o694, car).
at(o694, 143, 225, 0).
object(o695, truck).
at(o695, 53, 226, 0).
object(o696, person).
at(o696, 190, -174, 0).
object(o697, tree).
at(o697, 149, 312, 0).
object(o698, van).
at(o698, -287, 322, 0).
object(o699, bench).
at(o699, -335, 336, 0).
object(o700, rock).
at(o700, 300, 205, 0).
object(o701, car).
at(o701, -305, -357, 0).
object(o702, truck).
at(o702, -332, 332, 0).
object(o703, person).
at(o703, 71, -89, 0).
object(o704, tree).
at(o704, 264, 137, 0).
object(o705, van).
at(o705, 154, 338, 0).
object(o706, bench).
at(o706, -329, 258, 0).
object(o707, rock).
at(o707, 296, -121, 0).
object(o708, car).
at(o708, -277, 14, 0).
object(o709, truck).
at(o709, 372, -88, 0).
object(o710, person).
at(o710, -136, 64, 0).
object(o711, tree).
at(o711, -95, -94, 0).
object(o712, van).
at(o712, -399, 376, 0).
object(o713, bench).
at(o713, -70, 128, 0).
object(o714, rock).
at(o714, 273, 109, 0).
object(o715, car).
at(o715, 76, -11, 0).
object(o716, truck).
at(o716, -241, 271, 0).
object(o717, person).
at(o717, -179, -131, 0).
object(o718, tree).
at(o718, -78, 226, 0).
object(o719, van).
at(o719, -190, 68, 0).
object(o720, bench).
at(o720, -310, -247, 0).
object(o721, rock).
at(o721, -39, -319, 0).
object(o722, car).
at(o722, 255, 35, 0).
object(o723, truck).
at(o723, 48, 236, 0).
object(o724, person).
at(o724, 130, 266, 0).
object(o725, tree).
at(o725, 4, -221, 0).
object(o726, van).
at(o726, -199, -258, 0).
object(o727, bench).
at(o727, 102, -227, 0).
object(o728, rock).
at(o728, 303, 114, 0).
object(o729, car).
at(o729, 57, 187, 0).
object(o730, truck).
at(o730, -48, -383, 0).
object(o731, person).
at(o731, -252, 44, 0).
object(o732, tree).
at(o732, -126, 176, 0).
object(o733, van).
at(o733, 105, 114, 0).
object(o734, bench).
at(o734, 148, -179, 0).
object(o735, rock).
at(o735, 168, -155, 0).
object(o736, car).
at(o736, 278, -228, 0).
object(o737, truck).
at(o737, 29, 165, 0).
object(o738, person).
at(o738, -143, -79, 0).
object(o739, tree).
at(o739, -100, 231, 0).
object(o740, van).
at(o740, -290, -200, 0).
object(o741, bench).
at(o741, -135, 35, 0).
object(o742, rock).
at(o742, -34, 128, 0).
object(o743, car).
at(o743, -130, 98, 0).
object(o744, truck).
at(o744, 244, 326, 0).
object(o745, person).
at(o745, 256, -312, 0).
object(o746, tree).
at(o746, -281, 306, 0).
object(o747, van).
at(o747, 388, -287, 0).
object(o748, bench).
at(o748, -56, -302, 0).
object(o749, rock).
at(o749, -295, 247, 0).
object(o750, car).
at(o750, -109, 373, 0).
object(o751, truck).
at(o751, 196, -217, 0).
object(o752, person).
at(o752, -349, 395, 0).
object(o753, tree).
at(o753, 156, -7, 0).
object(o754, van).
at(o754, -224, 251, 0).
object(o755, bench).
at(o755, -58, 341, 0).
object(o756, rock).
at(o756, 384, -134, 0).
object(o757, car).
at(o757, -298, 18, 0).
object(o758, truck).
at(o758, -63, -302, 0).
object(o759, person).
at(o759, -81, -335, 0).
object(o760, tree).
at(o760, -101, 334, 0).
object(o761, van).
at(o761, -55, 20, 0).
object(o762, bench).
at(o762, 18, -336, 0).
object(o763, rock).
at(o763, -333, -92, 0).
object(o764, car).
at(o764, -330, -216, 0).
object(o765, truck).
at(o765, -360, -304, 0).
object(o766, person).
at(o766, 354, 118, 0).
object(o767, tree).
at(o767, 16, -294, 0).
object(o768, van).
at(o768, 72, 26, 0).
object(o769, bench).
at(o769, -327, -169, 0).
object(o770, rock).
at(o770, 31, -373, 0).
object(o771, car).
at(o771, 178, 154, 0).
object(o772, truck).
at(o772, -104, 267, 0).
object(o773, person).
at(o773, -290, 297, 0).
object(o774, tree).
at(o774, 123, -69, 0).
object(o775, van).
at(o775, -30, -323, 0).
object(o776, bench).
at(o776, 77, -11, 0).
object(o777, rock).
at(o777, -295, -226, 0).
object(o778, car).
at(o778, 387, -149, 0).
object(o779, truck).
at(o779, -283, 229, 0).
object(o780, person).
at(o780, 150, -303, 0).
object(o781, tree).
at(o781, -315, 270, 0).
object(o782, van).
at(o782, 279, 155, 0).
object(o783, bench).
at(o783, -11, 47, 0).
object(o784, rock).
at(o784, -283, -122, 0).
object(o785, car).
at(o785, -87, 164, 0).
object(o786, truck).
at(o786, 64, 38, 0).
object(o787, person).
at(o787, -360, -186, 0).
object(o788, tree).
at(o788, 127, -264, 0).
object(o789, van).
at(o789, -10, 272, 0).
object(o790, bench).
at(o790, 249, -215, 0).
object(o791, rock).
at(o791, -204, -67, 0).
object(o792, car).
at(o792, 328, 141, 0).
object(o793, truck).
at(o793, -328, -258, 0).
object(o794, person).
at(o794, -87, -346, 0).
object(o795, tree).
at(o795, 256, 77, 0).
object(o796, van).
at(o796, -87, 53, 0).
object(o797, bench).
at(o797, 166, 187, 0).
object(o798, rock).
at(o798, 250, 112, 0).
object(o799, car).
at(o799, -139, -110, 0).
object(o800, truck).
at(o800, -230, 362, 0).
object(o801, person).
at(o801, 243, -138, 0).
object(o802, tree).
at(o802, 67, 81, 0).
object(o803, van).
at(o803, 13, 376, 0).
object(o804, bench).
at(o804, 327, 219, 0).
object(o805, rock).
at(o805, -300, -263, 0).
object(o806, car).
at(o806, 210, -193, 0).
object(o807, truck).
at(o807, 68, 311, 0).
object(o808, person).
at(o808, 346, 387, 0).
object(o809, tree).
at(o809, -295, 55, 0).
object(o810, van).
at(o810, -161, -264, 0).
object(o811, bench).
at(o811, -145, -229, 0).
object(o812, rock).
at(o812, 258, -309, 0).
object(o813, car).
at(o813, 336, 57, 0).
object(o814, truck).
at(o814, -137, 234, 0).
object(o815, person).
at(o815, 75, 293, 0).
object(o816, tree).
at(o816, -233, 315, 0).
object(o817, van).
at(o817, 93, -293, 0).
object(o818, bench).
at(o818, -95, 194, 0).
object(o819, rock).
at(o819, -143, 242, 0).
object(o820, car).
at(o820, -36, 314, 0).
object(o821, truck).
at(o821, -347, 155, 0).
object(o822, person).
at(o822, 337, 168, 0).
object(o823, tree).
at(o823, -275, -189, 0).
object(o824, van).
at(o824, 382, -376, 0).
object(o825, bench).
at(o825, -56, 191, 0).
object(o826, rock).
at(o826, 205, 92, 0).
object(o827, car).
at(o827, 254, 100, 0).
object(o828, truck).
at(o828, 133, 218, 0).
object(o829, person).
at(o829, -112, 219, 0).
object(o830, tree).
at(o830, -59, -341, 0).
object(o831, van).
at(o831, -105, -264, 0).
object(o832, bench).
at(o832, 136, 30, 0).
object(o833, rock).
at(o833, -99, 24, 0).
object(o834, car).
at(o834, -21, 391, 0).
object(o835, truck).
at(o835, -269, -104, 0).
object(o836, person).
at(o836, 270, -201, 0).
object(o837, tree).
at(o837, 375, 345, 0).
object(o838, van).
at(o838, -367, -399, 0).
object(o839, bench).
at(o839, 99, -237, 0).
object(o840, rock).
at(o840, -81, 27, 0).
object(o841, car).
at(o841, 277, -112, 0).
object(o842, truck).
at(o842, 30, 205, 0).
object(o843, person).
at(o843, 291, 72, 0).
object(o844, tree).
at(o844, -52, 349, 0).
object(o845, van).
at(o845, 136, 117, 0).
object(o846, bench).
at(o846, -65, 328, 0).
object(o847, rock).
at(o847, 305, 229, 0).
object(o848, car).
at(o848, -386, -237, 0).
object(o849, truck).
at(o849, 190, 106, 0).
object(o850, person).
at(o850, 267, -399, 0).
object(o851, tree).
at(o851, 151, 94, 0).
object(o852, van).
at(o852, 390, 76, 0).
object(o853, bench).
at(o853, -18, -356, 0).
object(o854, rock).
at(o854, -168, 148, 0).
object(o855, car).
at(o855, -398, 90, 0).
object(o856, truck).
at(o856, -278, 354, 0).
object(o857, person).
at(o857, -193, -227, 0).
object(o858, tree).
at(o858, -226, 119, 0).
object(o859, van).
at(o859, -157, 281, 0).
object(o860, bench).
at(o860, 8, 266, 0).
object(o861, rock).
at(o861, -296, -6, 0).
object(o862, car).
at(o862, 27, 260, 0).
object(o863, truck).
at(o863, -166, 261, 0).
object(o864, person).
at(o864, -120, -390, 0).
object(o865, tree).
at(o865, -191, 272, 0).
object(o866, van).
at(o866, -159, 195, 0).
object(o867, bench).
at(o867, -332, 361, 0).
object(o868, rock).
at(o868, 115, -18, 0).
object(o869, car).
at(o869, 45, 196, 0).
object(o870, truck).
at(o870, -87, -172, 0).
object(o871, person).
at(o871, 352, -304, 0).
object(o872, tree).
at(o872, -19, 170, 0).
object(o873, van).
at(o873, 211, 164, 0).
object(o874, bench).
at(o874, 375, 55, 0).
object(o875, rock).
at(o875, 302, 344, 0).
object(o876, car).
at(o876, -337, -134, 0).
object(o877, truck).
at(o877, 143, -398, 0).
object(o878, person).
at(o878, -250, 35, 0).
object(o879, tree).
at(o879, -342, 74, 0).
object(o880, van).
at(o880, -386, -206, 0).
object(o881, bench).
at(o881, 384, -206, 0).
object(o882, rock).
at(o882, -292, -224, 0).
object(o883, car).
at(o883, 69, 48, 0).
object(o884, truck).
at(o884, 80, 88, 0).
object(o885, person).
at(o885, -104, 134, 0).
object(o886, tree).
at(o886, -324, -375, 0).
object(o887, van).
at(o887, 387, 315, 0).
object(o888, bench).
at(o888, 385, 227, 0).
object(o889, rock).
at(o889, 238, 76, 0).
object(o890, car).
at(o890, 233, 228, 0).
object(o891, truck).
at(o891, 218, 333, 0).
object(o892, person).
at(o892, 232, -191, 0).
object(o893, tree).
at(o893, -380, 267, 0).
object(o894, van).
at(o894, 54, 114, 0).
object(o895, bench).
at(o895, -194, -333, 0).
object(o896, rock).
at(o896, 313, -52, 0).
object(o897, car).
at(o897, -195, -298, 0).
object(o898, truck).
at(o898, 146, -22, 0).
object(o899, person).
at(o899, -309, -224, 0).
object(o900, tree).
at(o900, -175, 5, 0).
object(o901, van).
at(o901, -397, -366, 0).
object(o902, bench).
at(o902, 38, -341, 0).
object(o903, rock).
at(o903, -93, -208, 0).
object(o904, car).
at(o904, 346, -2, 0).
object(o905, truck).
at(o905, 0, -230, 0).
object(o906, person).
at(o906, 390, -283, 0).
object(o907, tree).
at(o907, -7, 305, 0).
object(o908, van).
at(o908, -208, -178, 0).
object(o909, bench).
at(o909, -265, 12, 0).
object(o910, rock).
at(o910, 61, -250, 0).
object(o911, car).
at(o911, 18, -374, 0).
object(o912, truck).
at(o912, -120, 66, 0).
object(o913, person).
at(o913, 137, 386, 0).
object(o914, tree).
at(o914, -194, 310, 0).
object(o915, van).
at(o915, 304, 299, 0).
object(o916, bench).
at(o916, -127, 381, 0).
object(o917, rock).
at(o917, -306, -162, 0).
object(o918, car).
at(o918, 32, 26, 0).
object(o919, truck).
at(o919, 275, 274, 0).
object(o920, person).
at(o920, 174, 330, 0).
object(o921, tree).
at(o921, 352, 54, 0).
object(o922, van).
at(o922, 350, -205, 0).
object(o923, bench).
at(o923, -193, -65, 0).
object(o924, rock).
at(o924, 196, -144, 0).
object(o925, car).
at(o925, 333, 298, 0).
object(o926, truck).
at(o926, 387, -353, 0).
object(o927, person).
at(o927, -204, 146, 0).
object(o928, tree).
at(o928, -236, -26, 0).
object(o929, van).
at(o929, 248, -304, 0).
object(o930, bench).
at(o930, 325, 220, 0).
object(o931, rock).
at(o931, 43, -29, 0).
object(o932, car).
at(o932, -253, 242, 0).
object(o933, truck).
at(o933, -106, -214, 0).
object(o934, person).
at(o934, -393, 157, 0).
object(o935, tree).
at(o935, -248, 322, 0).
object(o936, van).
at(o936, 35, -293, 0).
object(o937, bench).
at(o937, 360, -394, 0).
object(o938, rock).
at(o938, 317, 163, 0).
object(o939, car).
at(o939, 77, -67, 0).
object(o940, truck).
at(o940, 343, -319, 0).
object(o941, person).
at(o941, 99, -246, 0).
object(o942, tree).
at(o942, -24, -394, 0).
object(o943, van).
at(o943, -341, 340, 0).
object(o944, bench).
at(o944, 216, -22, 0).
object(o945, rock).
at(o945, 375, 89, 0).
object(o946, car).
at(o946, -129, 185, 0).
object(o947, truck).
at(o947, 62, -63, 0).
object(o948, person).
at(o948, 222, 149, 0).
object(o949, tree).
at(o949, 22, -226, 0).
object(o950, van).
at(o950, 2, 36, 0).
object(o951, bench).
at(o951, 172, 50, 0).
object(o952, rock).
at(o952, -384, -165, 0).
object(o953, car).
at(o953, 91, -99, 0).
object(o954, truck).
at(o954, -289, 126, 0).
object(o955, person).
at(o955, -328, 395, 0).
object(o956, tree).
at(o956, 149, 95, 0).
object(o957, van).
at(o957, -176, -315, 0).
object(o958, bench).
at(o958, 281, 270, 0).
object(o959, rock).
at(o959, 208, -79, 0).
object(o960, car).
at(o960, -304, -318, 0).
object(o961, truck).
at(o961, 347, -67, 0).
object(o962, person).
at(o962, 17, -222, 0).
object(o963, tree).
at(o963, -72, -42, 0).
object(o964, van).
at(o964, 387, 397, 0).
object(o965, bench).
at(o965, -358, -84, 0).
object(o966, rock).
at(o966, 244, 293, 0).
object(o967, car).
at(o967, 398, -274, 0).
object(o968, truck).
at(o968, 131, -316, 0).
object(o969, person).
at(o969, 382, 256, 0).
object(o970, tree).
at(o970, 297, 251, 0).
object(o971, van).
at(o971, -313, -359, 0).
object(o972, bench).
at(o972, 98, 125, 0).
object(o973, rock).
at(o973, 80, -179, 0).
object(o974, car).
at(o974, 53, -89, 0).
object(o975, truck).
at(o975, -246, 34, 0).
object(o976, person).
at(o976, -116, 230, 0).
object(o977, tree).
at(o977, 60, 186, 0).
object(o978, van).
at(o978, -328, 290, 0).
object(o979, bench).
at(o979, 129, -151, 0).
object(o980, rock).
at(o980, -103, -307, 0).
object(o981, car).
at(o981, 204, -91, 0).
object(o982, truck).
at(o982, -326, -15, 0).
object(o983, person).
at(o983, -102, 23, 0).
object(o984, tree).
at(o984, -302, -237, 0).
object(o985, van).
at(o985, -46, 240, 0).
object(o986, bench).
at(o986, 34, -310, 0).
object(o987, rock).
at(o987, -50, -186, 0).
object(o988, car).
at(o988, -36, 298, 0).
object(o989, truck).
at(o989, -294, 72, 0).
object(o990, person).
at(o990, -68, -300, 0).
object(o991, tree).
at(o991, 108, -65, 0).
object(o992, van).
at(o992, -364, 302, 0).
object(o993, bench).
at(o993, 63, 317, 0).
object(o994, rock).
at(o994, -341, 209, 0).
object(o995, car).
at(o995, -167, -108, 0).
object(o996, truck).
at(o996, -84, -130, 0).
object(o997, person).
at(o997, 70, 114, 0).
object(o998, tree).
at(o998, 138, -45, 0).
object(o999, van).
at(o999, 125, 119, 0).
on(o0, bed0).
on(o5, bed5).
on(o10, bed10).
on(o15, bed15).
on(o20, bed20).
on(o25, bed25).
on(o30, bed30).
on(o35, bed35).
on(o40, bed40).
on(o45, bed45).
on(o50, bed50).
on(o55, bed55).
on(o60, bed60).
on(o65, bed65).
on(o70, bed70).
on(o75, bed75).
on(o80, bed80).
on(o85, bed85).
on(o90, bed90).
on(o95, bed95).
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

