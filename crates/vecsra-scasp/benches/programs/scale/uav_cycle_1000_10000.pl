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
bed(bed100).
at(bed100, 81, 13, 0).
bed(bed101).
at(bed101, -250, -285, 0).
bed(bed102).
at(bed102, -14, 144, 0).
target(bed102).
bed(bed103).
at(bed103, -217, 242, 0).
bed(bed104).
at(bed104, 111, -54, 0).
bed(bed105).
at(bed105, -216, -309, 0).
target(bed105).
sprayed(bed105).
bed(bed106).
at(bed106, 103, -122, 0).
bed(bed107).
at(bed107, 127, 400, 0).
bed(bed108).
at(bed108, 161, 114, 0).
target(bed108).
bed(bed109).
at(bed109, -31, -336, 0).
bed(bed110).
at(bed110, 393, -36, 0).
bed(bed111).
at(bed111, 311, 201, 0).
target(bed111).
bed(bed112).
at(bed112, 279, -365, 0).
sprayed(bed112).
bed(bed113).
at(bed113, 377, -87, 0).
bed(bed114).
at(bed114, -28, 172, 0).
target(bed114).
bed(bed115).
at(bed115, 321, 284, 0).
bed(bed116).
at(bed116, -113, 97, 0).
bed(bed117).
at(bed117, -129, 388, 0).
target(bed117).
bed(bed118).
at(bed118, 307, 333, 0).
bed(bed119).
at(bed119, -100, -52, 0).
sprayed(bed119).
bed(bed120).
at(bed120, 265, -218, 0).
target(bed120).
bed(bed121).
at(bed121, 194, -389, 0).
bed(bed122).
at(bed122, 85, 160, 0).
bed(bed123).
at(bed123, 392, -144, 0).
target(bed123).
bed(bed124).
at(bed124, -67, 287, 0).
bed(bed125).
at(bed125, -120, 74, 0).
bed(bed126).
at(bed126, -105, 112, 0).
target(bed126).
sprayed(bed126).
bed(bed127).
at(bed127, 262, 289, 0).
bed(bed128).
at(bed128, -35, -44, 0).
bed(bed129).
at(bed129, -120, 259, 0).
target(bed129).
bed(bed130).
at(bed130, -47, 355, 0).
bed(bed131).
at(bed131, 18, -42, 0).
bed(bed132).
at(bed132, -224, 304, 0).
target(bed132).
bed(bed133).
at(bed133, 60, -27, 0).
sprayed(bed133).
bed(bed134).
at(bed134, -58, 130, 0).
bed(bed135).
at(bed135, -255, 142, 0).
target(bed135).
bed(bed136).
at(bed136, -230, -197, 0).
bed(bed137).
at(bed137, -30, 88, 0).
bed(bed138).
at(bed138, -111, 308, 0).
target(bed138).
bed(bed139).
at(bed139, -320, 336, 0).
bed(bed140).
at(bed140, 286, 347, 0).
sprayed(bed140).
bed(bed141).
at(bed141, 26, -225, 0).
target(bed141).
bed(bed142).
at(bed142, 231, 399, 0).
bed(bed143).
at(bed143, 194, 128, 0).
bed(bed144).
at(bed144, 281, 30, 0).
target(bed144).
bed(bed145).
at(bed145, -91, 238, 0).
bed(bed146).
at(bed146, 166, 393, 0).
bed(bed147).
at(bed147, 252, -123, 0).
target(bed147).
sprayed(bed147).
bed(bed148).
at(bed148, 337, -372, 0).
bed(bed149).
at(bed149, -200, -237, 0).
bed(bed150).
at(bed150, 200, 51, 0).
target(bed150).
bed(bed151).
at(bed151, 239, 265, 0).
bed(bed152).
at(bed152, -215, -176, 0).
bed(bed153).
at(bed153, 377, 302, 0).
target(bed153).
bed(bed154).
at(bed154, -216, 246, 0).
sprayed(bed154).
bed(bed155).
at(bed155, 335, -358, 0).
bed(bed156).
at(bed156, 82, -169, 0).
target(bed156).
bed(bed157).
at(bed157, -231, -345, 0).
bed(bed158).
at(bed158, -264, -287, 0).
bed(bed159).
at(bed159, -76, -215, 0).
target(bed159).
bed(bed160).
at(bed160, 94, -202, 0).
bed(bed161).
at(bed161, 161, -364, 0).
sprayed(bed161).
bed(bed162).
at(bed162, 25, 76, 0).
target(bed162).
bed(bed163).
at(bed163, -41, -11, 0).
bed(bed164).
at(bed164, 278, 226, 0).
bed(bed165).
at(bed165, -327, 204, 0).
target(bed165).
bed(bed166).
at(bed166, -191, -157, 0).
bed(bed167).
at(bed167, 335, -18, 0).
bed(bed168).
at(bed168, -400, -42, 0).
target(bed168).
sprayed(bed168).
bed(bed169).
at(bed169, 15, -115, 0).
bed(bed170).
at(bed170, 19, -283, 0).
bed(bed171).
at(bed171, 305, 160, 0).
target(bed171).
bed(bed172).
at(bed172, -18, -364, 0).
bed(bed173).
at(bed173, 163, 228, 0).
bed(bed174).
at(bed174, -92, -303, 0).
target(bed174).
bed(bed175).
at(bed175, -98, 158, 0).
sprayed(bed175).
bed(bed176).
at(bed176, 124, -53, 0).
bed(bed177).
at(bed177, 194, -100, 0).
target(bed177).
bed(bed178).
at(bed178, -40, -268, 0).
bed(bed179).
at(bed179, 29, 19, 0).
bed(bed180).
at(bed180, 177, 257, 0).
target(bed180).
bed(bed181).
at(bed181, 151, -22, 0).
bed(bed182).
at(bed182, 78, -255, 0).
sprayed(bed182).
bed(bed183).
at(bed183, -240, 210, 0).
target(bed183).
bed(bed184).
at(bed184, -9, 177, 0).
bed(bed185).
at(bed185, 88, -197, 0).
bed(bed186).
at(bed186, -264, 223, 0).
target(bed186).
bed(bed187).
at(bed187, -307, -41, 0).
bed(bed188).
at(bed188, 277, -400, 0).
bed(bed189).
at(bed189, -9, -290, 0).
target(bed189).
sprayed(bed189).
bed(bed190).
at(bed190, -67, 179, 0).
bed(bed191).
at(bed191, 229, 152, 0).
bed(bed192).
at(bed192, -256, -67, 0).
target(bed192).
bed(bed193).
at(bed193, 244, 177, 0).
bed(bed194).
at(bed194, -16, 39, 0).
bed(bed195).
at(bed195, 42, -169, 0).
target(bed195).
bed(bed196).
at(bed196, 105, -102, 0).
sprayed(bed196).
bed(bed197).
at(bed197, 91, 325, 0).
bed(bed198).
at(bed198, -12, -7, 0).
target(bed198).
bed(bed199).
at(bed199, -238, 210, 0).
bed(bed200).
at(bed200, 208, -134, 0).
bed(bed201).
at(bed201, 358, -92, 0).
target(bed201).
bed(bed202).
at(bed202, 108, -143, 0).
bed(bed203).
at(bed203, 25, -380, 0).
sprayed(bed203).
bed(bed204).
at(bed204, -74, -86, 0).
target(bed204).
bed(bed205).
at(bed205, 103, -107, 0).
bed(bed206).
at(bed206, -254, 88, 0).
bed(bed207).
at(bed207, -376, -276, 0).
target(bed207).
bed(bed208).
at(bed208, 275, 236, 0).
bed(bed209).
at(bed209, 54, -149, 0).
bed(bed210).
at(bed210, -100, -360, 0).
target(bed210).
sprayed(bed210).
bed(bed211).
at(bed211, 400, -261, 0).
bed(bed212).
at(bed212, 1, -387, 0).
bed(bed213).
at(bed213, 91, 145, 0).
target(bed213).
bed(bed214).
at(bed214, 173, -120, 0).
bed(bed215).
at(bed215, -151, 85, 0).
bed(bed216).
at(bed216, 400, -363, 0).
target(bed216).
bed(bed217).
at(bed217, -149, 101, 0).
sprayed(bed217).
bed(bed218).
at(bed218, -126, -242, 0).
bed(bed219).
at(bed219, 338, -108, 0).
target(bed219).
bed(bed220).
at(bed220, -100, 104, 0).
bed(bed221).
at(bed221, 222, 86, 0).
bed(bed222).
at(bed222, 130, 260, 0).
target(bed222).
bed(bed223).
at(bed223, 218, 361, 0).
bed(bed224).
at(bed224, -279, -384, 0).
sprayed(bed224).
bed(bed225).
at(bed225, 378, -271, 0).
target(bed225).
bed(bed226).
at(bed226, -93, -111, 0).
bed(bed227).
at(bed227, 146, 325, 0).
bed(bed228).
at(bed228, -56, 228, 0).
target(bed228).
bed(bed229).
at(bed229, -97, 348, 0).
bed(bed230).
at(bed230, 142, -373, 0).
bed(bed231).
at(bed231, 75, -42, 0).
target(bed231).
sprayed(bed231).
bed(bed232).
at(bed232, -31, 298, 0).
bed(bed233).
at(bed233, 362, 204, 0).
bed(bed234).
at(bed234, -265, -363, 0).
target(bed234).
bed(bed235).
at(bed235, -398, -142, 0).
bed(bed236).
at(bed236, 166, 66, 0).
bed(bed237).
at(bed237, 302, -290, 0).
target(bed237).
bed(bed238).
at(bed238, 303, 158, 0).
sprayed(bed238).
bed(bed239).
at(bed239, -205, -386, 0).
bed(bed240).
at(bed240, 39, 397, 0).
target(bed240).
bed(bed241).
at(bed241, 37, 209, 0).
bed(bed242).
at(bed242, 189, 305, 0).
bed(bed243).
at(bed243, 325, 247, 0).
target(bed243).
bed(bed244).
at(bed244, 264, 93, 0).
bed(bed245).
at(bed245, -6, 87, 0).
sprayed(bed245).
bed(bed246).
at(bed246, 1, 298, 0).
target(bed246).
bed(bed247).
at(bed247, 336, -199, 0).
bed(bed248).
at(bed248, -97, 76, 0).
bed(bed249).
at(bed249, 376, -333, 0).
target(bed249).
bed(bed250).
at(bed250, -90, -397, 0).
bed(bed251).
at(bed251, 311, 397, 0).
bed(bed252).
at(bed252, 43, 196, 0).
target(bed252).
sprayed(bed252).
bed(bed253).
at(bed253, -107, 263, 0).
bed(bed254).
at(bed254, 399, 83, 0).
bed(bed255).
at(bed255, -82, -254, 0).
target(bed255).
bed(bed256).
at(bed256, -231, 89, 0).
bed(bed257).
at(bed257, 311, 162, 0).
bed(bed258).
at(bed258, 109, -62, 0).
target(bed258).
bed(bed259).
at(bed259, 150, -243, 0).
sprayed(bed259).
bed(bed260).
at(bed260, 35, 199, 0).
bed(bed261).
at(bed261, 154, -351, 0).
target(bed261).
bed(bed262).
at(bed262, -330, 350, 0).
bed(bed263).
at(bed263, -165, -127, 0).
bed(bed264).
at(bed264, -313, -336, 0).
target(bed264).
bed(bed265).
at(bed265, 279, -374, 0).
bed(bed266).
at(bed266, -59, 339, 0).
sprayed(bed266).
bed(bed267).
at(bed267, 39, -330, 0).
target(bed267).
bed(bed268).
at(bed268, 14, 318, 0).
bed(bed269).
at(bed269, 98, -350, 0).
bed(bed270).
at(bed270, -274, -275, 0).
target(bed270).
bed(bed271).
at(bed271, -176, 229, 0).
bed(bed272).
at(bed272, 261, -287, 0).
bed(bed273).
at(bed273, 329, -263, 0).
target(bed273).
sprayed(bed273).
bed(bed274).
at(bed274, -101, 322, 0).
bed(bed275).
at(bed275, 48, -247, 0).
bed(bed276).
at(bed276, -213, 225, 0).
target(bed276).
bed(bed277).
at(bed277, -211, 23, 0).
bed(bed278).
at(bed278, -235, -332, 0).
bed(bed279).
at(bed279, 237, -182, 0).
target(bed279).
bed(bed280).
at(bed280, -356, 168, 0).
sprayed(bed280).
bed(bed281).
at(bed281, -290, 276, 0).
bed(bed282).
at(bed282, -12, 363, 0).
target(bed282).
bed(bed283).
at(bed283, -327, -114, 0).
bed(bed284).
at(bed284, -342, 184, 0).
bed(bed285).
at(bed285, 189, -279, 0).
target(bed285).
bed(bed286).
at(bed286, 360, 8, 0).
bed(bed287).
at(bed287, 238, -263, 0).
sprayed(bed287).
bed(bed288).
at(bed288, -390, 42, 0).
target(bed288).
bed(bed289).
at(bed289, -307, -78, 0).
bed(bed290).
at(bed290, 301, 214, 0).
bed(bed291).
at(bed291, 101, 101, 0).
target(bed291).
bed(bed292).
at(bed292, -39, 271, 0).
bed(bed293).
at(bed293, -17, -343, 0).
bed(bed294).
at(bed294, -259, 314, 0).
target(bed294).
sprayed(bed294).
bed(bed295).
at(bed295, -99, -246, 0).
bed(bed296).
at(bed296, 182, 246, 0).
bed(bed297).
at(bed297, 294, 117, 0).
target(bed297).
bed(bed298).
at(bed298, -103, 168, 0).
bed(bed299).
at(bed299, 163, 235, 0).
bed(bed300).
at(bed300, -175, -131, 0).
target(bed300).
bed(bed301).
at(bed301, -336, 164, 0).
sprayed(bed301).
bed(bed302).
at(bed302, -159, -140, 0).
bed(bed303).
at(bed303, 368, -110, 0).
target(bed303).
bed(bed304).
at(bed304, 129, -264, 0).
bed(bed305).
at(bed305, -160, -20, 0).
bed(bed306).
at(bed306, 64, 354, 0).
target(bed306).
bed(bed307).
at(bed307, -2, -217, 0).
bed(bed308).
at(bed308, -266, 330, 0).
sprayed(bed308).
bed(bed309).
at(bed309, -381, 270, 0).
target(bed309).
bed(bed310).
at(bed310, -51, -313, 0).
bed(bed311).
at(bed311, 186, 283, 0).
bed(bed312).
at(bed312, -364, -307, 0).
target(bed312).
bed(bed313).
at(bed313, -273, 118, 0).
bed(bed314).
at(bed314, 208, 64, 0).
bed(bed315).
at(bed315, -156, -1, 0).
target(bed315).
sprayed(bed315).
bed(bed316).
at(bed316, 73, 91, 0).
bed(bed317).
at(bed317, -69, -290, 0).
bed(bed318).
at(bed318, 143, -370, 0).
target(bed318).
bed(bed319).
at(bed319, 155, 342, 0).
bed(bed320).
at(bed320, -7, -346, 0).
bed(bed321).
at(bed321, -246, 39, 0).
target(bed321).
bed(bed322).
at(bed322, 297, -172, 0).
sprayed(bed322).
bed(bed323).
at(bed323, 367, -282, 0).
bed(bed324).
at(bed324, -315, 281, 0).
target(bed324).
bed(bed325).
at(bed325, 103, -184, 0).
bed(bed326).
at(bed326, -257, 318, 0).
bed(bed327).
at(bed327, 239, -16, 0).
target(bed327).
bed(bed328).
at(bed328, -38, -160, 0).
bed(bed329).
at(bed329, -104, -59, 0).
sprayed(bed329).
bed(bed330).
at(bed330, 228, 322, 0).
target(bed330).
bed(bed331).
at(bed331, -43, -5, 0).
bed(bed332).
at(bed332, -13, -261, 0).
bed(bed333).
at(bed333, 340, -34, 0).
target(bed333).
bed(bed334).
at(bed334, 263, -97, 0).
bed(bed335).
at(bed335, 246, 43, 0).
bed(bed336).
at(bed336, -30, 129, 0).
target(bed336).
sprayed(bed336).
bed(bed337).
at(bed337, -363, 206, 0).
bed(bed338).
at(bed338, 187, -180, 0).
bed(bed339).
at(bed339, 357, -216, 0).
target(bed339).
bed(bed340).
at(bed340, 5, -336, 0).
bed(bed341).
at(bed341, -301, -363, 0).
bed(bed342).
at(bed342, -367, -210, 0).
target(bed342).
bed(bed343).
at(bed343, -193, -200, 0).
sprayed(bed343).
bed(bed344).
at(bed344, -360, 101, 0).
bed(bed345).
at(bed345, 92, 277, 0).
target(bed345).
bed(bed346).
at(bed346, 378, -44, 0).
bed(bed347).
at(bed347, -400, 37, 0).
bed(bed348).
at(bed348, 81, -93, 0).
target(bed348).
bed(bed349).
at(bed349, 234, 38, 0).
bed(bed350).
at(bed350, -69, 76, 0).
sprayed(bed350).
bed(bed351).
at(bed351, 72, -298, 0).
target(bed351).
bed(bed352).
at(bed352, -204, -242, 0).
bed(bed353).
at(bed353, 269, -238, 0).
bed(bed354).
at(bed354, -328, -17, 0).
target(bed354).
bed(bed355).
at(bed355, -6, 80, 0).
bed(bed356).
at(bed356, -245, 165, 0).
bed(bed357).
at(bed357, -140, -288, 0).
target(bed357).
sprayed(bed357).
bed(bed358).
at(bed358, -116, -235, 0).
bed(bed359).
at(bed359, 368, -107, 0).
bed(bed360).
at(bed360, 288, -160, 0).
target(bed360).
bed(bed361).
at(bed361, -367, 93, 0).
bed(bed362).
at(bed362, -368, -48, 0).
bed(bed363).
at(bed363, 370, -23, 0).
target(bed363).
bed(bed364).
at(bed364, -77, -340, 0).
sprayed(bed364).
bed(bed365).
at(bed365, 304, -378, 0).
bed(bed366).
at(bed366, 289, 67, 0).
target(bed366).
bed(bed367).
at(bed367, 83, -241, 0).
bed(bed368).
at(bed368, -280, 284, 0).
bed(bed369).
at(bed369, -68, -102, 0).
target(bed369).
bed(bed370).
at(bed370, 64, 290, 0).
bed(bed371).
at(bed371, -155, 346, 0).
sprayed(bed371).
bed(bed372).
at(bed372, -233, -366, 0).
target(bed372).
bed(bed373).
at(bed373, -195, 331, 0).
bed(bed374).
at(bed374, -375, 188, 0).
bed(bed375).
at(bed375, -164, 272, 0).
target(bed375).
bed(bed376).
at(bed376, -320, 232, 0).
bed(bed377).
at(bed377, 10, 323, 0).
bed(bed378).
at(bed378, -28, 296, 0).
target(bed378).
sprayed(bed378).
bed(bed379).
at(bed379, -81, -212, 0).
bed(bed380).
at(bed380, 79, -30, 0).
bed(bed381).
at(bed381, -111, -332, 0).
target(bed381).
bed(bed382).
at(bed382, 349, 335, 0).
bed(bed383).
at(bed383, 79, -233, 0).
bed(bed384).
at(bed384, 394, -154, 0).
target(bed384).
bed(bed385).
at(bed385, -221, 288, 0).
sprayed(bed385).
bed(bed386).
at(bed386, -187, -356, 0).
bed(bed387).
at(bed387, 261, 223, 0).
target(bed387).
bed(bed388).
at(bed388, 40, 343, 0).
bed(bed389).
at(bed389, -123, -394, 0).
bed(bed390).
at(bed390, 73, -338, 0).
target(bed390).
bed(bed391).
at(bed391, 63, 397, 0).
bed(bed392).
at(bed392, 297, 20, 0).
sprayed(bed392).
bed(bed393).
at(bed393, -227, -354, 0).
target(bed393).
bed(bed394).
at(bed394, -366, 161, 0).
bed(bed395).
at(bed395, 131, 178, 0).
bed(bed396).
at(bed396, -42, -304, 0).
target(bed396).
bed(bed397).
at(bed397, 333, -328, 0).
bed(bed398).
at(bed398, -158, 102, 0).
bed(bed399).
at(bed399, -306, 82, 0).
target(bed399).
sprayed(bed399).
bed(bed400).
at(bed400, -345, 299, 0).
bed(bed401).
at(bed401, -151, 259, 0).
bed(bed402).
at(bed402, -349, 109, 0).
target(bed402).
bed(bed403).
at(bed403, 6, 400, 0).
bed(bed404).
at(bed404, -339, -351, 0).
bed(bed405).
at(bed405, -139, 17, 0).
target(bed405).
bed(bed406).
at(bed406, 56, -87, 0).
sprayed(bed406).
bed(bed407).
at(bed407, 255, -348, 0).
bed(bed408).
at(bed408, -362, -201, 0).
target(bed408).
bed(bed409).
at(bed409, -217, 312, 0).
bed(bed410).
at(bed410, 120, 255, 0).
bed(bed411).
at(bed411, 12, -208, 0).
target(bed411).
bed(bed412).
at(bed412, 144, -161, 0).
bed(bed413).
at(bed413, -314, -79, 0).
sprayed(bed413).
bed(bed414).
at(bed414, -290, -312, 0).
target(bed414).
bed(bed415).
at(bed415, 154, -235, 0).
bed(bed416).
at(bed416, 212, -323, 0).
bed(bed417).
at(bed417, 347, -181, 0).
target(bed417).
bed(bed418).
at(bed418, 239, -383, 0).
bed(bed419).
at(bed419, 51, 152, 0).
bed(bed420).
at(bed420, -34, 98, 0).
target(bed420).
sprayed(bed420).
bed(bed421).
at(bed421, 33, 185, 0).
bed(bed422).
at(bed422, 386, -15, 0).
bed(bed423).
at(bed423, 134, 240, 0).
target(bed423).
bed(bed424).
at(bed424, -265, 343, 0).
bed(bed425).
at(bed425, -388, 374, 0).
bed(bed426).
at(bed426, -86, 305, 0).
target(bed426).
bed(bed427).
at(bed427, 59, -171, 0).
sprayed(bed427).
bed(bed428).
at(bed428, 167, -282, 0).
bed(bed429).
at(bed429, -258, -81, 0).
target(bed429).
bed(bed430).
at(bed430, 94, -311, 0).
bed(bed431).
at(bed431, 398, 390, 0).
bed(bed432).
at(bed432, -131, 12, 0).
target(bed432).
bed(bed433).
at(bed433, -80, -265, 0).
bed(bed434).
at(bed434, -268, 149, 0).
sprayed(bed434).
bed(bed435).
at(bed435, -317, 82, 0).
target(bed435).
bed(bed436).
at(bed436, -150, 313, 0).
bed(bed437).
at(bed437, -314, 38, 0).
bed(bed438).
at(bed438, 190, 282, 0).
target(bed438).
bed(bed439).
at(bed439, -149, -118, 0).
bed(bed440).
at(bed440, -338, 104, 0).
bed(bed441).
at(bed441, 317, -146, 0).
target(bed441).
sprayed(bed441).
bed(bed442).
at(bed442, -351, 320, 0).
bed(bed443).
at(bed443, -196, -108, 0).
bed(bed444).
at(bed444, -18, -300, 0).
target(bed444).
bed(bed445).
at(bed445, -327, 30, 0).
bed(bed446).
at(bed446, 387, -79, 0).
bed(bed447).
at(bed447, -12, 370, 0).
target(bed447).
bed(bed448).
at(bed448, 387, 169, 0).
sprayed(bed448).
bed(bed449).
at(bed449, -400, -108, 0).
bed(bed450).
at(bed450, 269, 377, 0).
target(bed450).
bed(bed451).
at(bed451, -266, 188, 0).
bed(bed452).
at(bed452, -372, 52, 0).
bed(bed453).
at(bed453, -254, 304, 0).
target(bed453).
bed(bed454).
at(bed454, 271, 400, 0).
bed(bed455).
at(bed455, -381, 345, 0).
sprayed(bed455).
bed(bed456).
at(bed456, -352, 318, 0).
target(bed456).
bed(bed457).
at(bed457, 37, -126, 0).
bed(bed458).
at(bed458, -291, -9, 0).
bed(bed459).
at(bed459, 175, -267, 0).
target(bed459).
bed(bed460).
at(bed460, -72, -333, 0).
bed(bed461).
at(bed461, -87, -227, 0).
bed(bed462).
at(bed462, -260, -132, 0).
target(bed462).
sprayed(bed462).
bed(bed463).
at(bed463, 109, 292, 0).
bed(bed464).
at(bed464, -70, -108, 0).
bed(bed465).
at(bed465, -366, -335, 0).
target(bed465).
bed(bed466).
at(bed466, 155, 382, 0).
bed(bed467).
at(bed467, 356, 170, 0).
bed(bed468).
at(bed468, -372, -372, 0).
target(bed468).
bed(bed469).
at(bed469, -276, -349, 0).
sprayed(bed469).
bed(bed470).
at(bed470, -267, -35, 0).
bed(bed471).
at(bed471, 46, -136, 0).
target(bed471).
bed(bed472).
at(bed472, 226, -383, 0).
bed(bed473).
at(bed473, -164, 140, 0).
bed(bed474).
at(bed474, 39, -272, 0).
target(bed474).
bed(bed475).
at(bed475, -29, -194, 0).
bed(bed476).
at(bed476, -62, -34, 0).
sprayed(bed476).
bed(bed477).
at(bed477, -388, -233, 0).
target(bed477).
bed(bed478).
at(bed478, 198, 234, 0).
bed(bed479).
at(bed479, -233, 344, 0).
bed(bed480).
at(bed480, -303, -126, 0).
target(bed480).
bed(bed481).
at(bed481, 143, 220, 0).
bed(bed482).
at(bed482, -225, 245, 0).
bed(bed483).
at(bed483, 326, -253, 0).
target(bed483).
sprayed(bed483).
bed(bed484).
at(bed484, 56, 383, 0).
bed(bed485).
at(bed485, 44, 39, 0).
bed(bed486).
at(bed486, -279, -59, 0).
target(bed486).
bed(bed487).
at(bed487, -76, 56, 0).
bed(bed488).
at(bed488, -167, 72, 0).
bed(bed489).
at(bed489, 210, 44, 0).
target(bed489).
bed(bed490).
at(bed490, -225, 52, 0).
sprayed(bed490).
bed(bed491).
at(bed491, -351, 385, 0).
bed(bed492).
at(bed492, 284, -236, 0).
target(bed492).
bed(bed493).
at(bed493, 145, 84, 0).
bed(bed494).
at(bed494, 103, 210, 0).
bed(bed495).
at(bed495, -399, -294, 0).
target(bed495).
bed(bed496).
at(bed496, -271, 29, 0).
bed(bed497).
at(bed497, 301, -347, 0).
sprayed(bed497).
bed(bed498).
at(bed498, -188, -399, 0).
target(bed498).
bed(bed499).
at(bed499, -367, 190, 0).
bed(bed500).
at(bed500, -159, 93, 0).
bed(bed501).
at(bed501, 321, -38, 0).
target(bed501).
bed(bed502).
at(bed502, 2, 75, 0).
bed(bed503).
at(bed503, -180, -194, 0).
bed(bed504).
at(bed504, -117, -195, 0).
target(bed504).
sprayed(bed504).
bed(bed505).
at(bed505, -90, 175, 0).
bed(bed506).
at(bed506, 128, -35, 0).
bed(bed507).
at(bed507, 382, 369, 0).
target(bed507).
bed(bed508).
at(bed508, -153, -25, 0).
bed(bed509).
at(bed509, -40, -146, 0).
bed(bed510).
at(bed510, 279, -337, 0).
target(bed510).
bed(bed511).
at(bed511, 232, 106, 0).
sprayed(bed511).
bed(bed512).
at(bed512, 10, -43, 0).
bed(bed513).
at(bed513, -254, -254, 0).
target(bed513).
bed(bed514).
at(bed514, -156, 101, 0).
bed(bed515).
at(bed515, -10, -362, 0).
bed(bed516).
at(bed516, -304, -227, 0).
target(bed516).
bed(bed517).
at(bed517, 6, -299, 0).
bed(bed518).
at(bed518, 371, 334, 0).
sprayed(bed518).
bed(bed519).
at(bed519, -112, -196, 0).
target(bed519).
bed(bed520).
at(bed520, 373, -69, 0).
bed(bed521).
at(bed521, 88, 299, 0).
bed(bed522).
at(bed522, 81, 146, 0).
target(bed522).
bed(bed523).
at(bed523, 238, -307, 0).
bed(bed524).
at(bed524, -197, -15, 0).
bed(bed525).
at(bed525, 305, -390, 0).
target(bed525).
sprayed(bed525).
bed(bed526).
at(bed526, -294, 124, 0).
bed(bed527).
at(bed527, 219, 200, 0).
bed(bed528).
at(bed528, 235, -211, 0).
target(bed528).
bed(bed529).
at(bed529, -2, -378, 0).
bed(bed530).
at(bed530, -76, 294, 0).
bed(bed531).
at(bed531, -373, 224, 0).
target(bed531).
bed(bed532).
at(bed532, -81, 125, 0).
sprayed(bed532).
bed(bed533).
at(bed533, -8, 113, 0).
bed(bed534).
at(bed534, 87, 158, 0).
target(bed534).
bed(bed535).
at(bed535, 320, 307, 0).
bed(bed536).
at(bed536, 8, 60, 0).
bed(bed537).
at(bed537, 193, 309, 0).
target(bed537).
bed(bed538).
at(bed538, 170, 286, 0).
bed(bed539).
at(bed539, -338, 149, 0).
sprayed(bed539).
bed(bed540).
at(bed540, -250, 26, 0).
target(bed540).
bed(bed541).
at(bed541, -29, 207, 0).
bed(bed542).
at(bed542, -380, 295, 0).
bed(bed543).
at(bed543, 388, 134, 0).
target(bed543).
bed(bed544).
at(bed544, -189, -110, 0).
bed(bed545).
at(bed545, -107, -321, 0).
bed(bed546).
at(bed546, -373, -311, 0).
target(bed546).
sprayed(bed546).
bed(bed547).
at(bed547, 392, -36, 0).
bed(bed548).
at(bed548, 225, 194, 0).
bed(bed549).
at(bed549, 377, 331, 0).
target(bed549).
bed(bed550).
at(bed550, 23, -86, 0).
bed(bed551).
at(bed551, -386, -119, 0).
bed(bed552).
at(bed552, 333, -160, 0).
target(bed552).
bed(bed553).
at(bed553, -327, -362, 0).
sprayed(bed553).
bed(bed554).
at(bed554, 371, -310, 0).
bed(bed555).
at(bed555, 286, -93, 0).
target(bed555).
bed(bed556).
at(bed556, -41, 304, 0).
bed(bed557).
at(bed557, 356, 220, 0).
bed(bed558).
at(bed558, 225, 175, 0).
target(bed558).
bed(bed559).
at(bed559, -187, 94, 0).
bed(bed560).
at(bed560, 129, -306, 0).
sprayed(bed560).
bed(bed561).
at(bed561, -277, -156, 0).
target(bed561).
bed(bed562).
at(bed562, -50, 157, 0).
bed(bed563).
at(bed563, 33, 2, 0).
bed(bed564).
at(bed564, -397, 287, 0).
target(bed564).
bed(bed565).
at(bed565, -1, -13, 0).
bed(bed566).
at(bed566, -218, 368, 0).
bed(bed567).
at(bed567, 268, 141, 0).
target(bed567).
sprayed(bed567).
bed(bed568).
at(bed568, -188, 293, 0).
bed(bed569).
at(bed569, 228, -71, 0).
bed(bed570).
at(bed570, -5, -69, 0).
target(bed570).
bed(bed571).
at(bed571, -289, 305, 0).
bed(bed572).
at(bed572, 166, 304, 0).
bed(bed573).
at(bed573, 332, -18, 0).
target(bed573).
bed(bed574).
at(bed574, -146, -298, 0).
sprayed(bed574).
bed(bed575).
at(bed575, -183, -100, 0).
bed(bed576).
at(bed576, -88, -126, 0).
target(bed576).
bed(bed577).
at(bed577, 237, -321, 0).
bed(bed578).
at(bed578, -229, -322, 0).
bed(bed579).
at(bed579, 247, 22, 0).
target(bed579).
bed(bed580).
at(bed580, 384, -211, 0).
bed(bed581).
at(bed581, -170, 271, 0).
sprayed(bed581).
bed(bed582).
at(bed582, -336, 183, 0).
target(bed582).
bed(bed583).
at(bed583, 179, 241, 0).
bed(bed584).
at(bed584, 255, 159, 0).
bed(bed585).
at(bed585, 345, 16, 0).
target(bed585).
bed(bed586).
at(bed586, 26, -164, 0).
bed(bed587).
at(bed587, 35, 94, 0).
bed(bed588).
at(bed588, 141, 210, 0).
target(bed588).
sprayed(bed588).
bed(bed589).
at(bed589, -150, -91, 0).
bed(bed590).
at(bed590, 28, -113, 0).
bed(bed591).
at(bed591, -314, 219, 0).
target(bed591).
bed(bed592).
at(bed592, -62, -209, 0).
bed(bed593).
at(bed593, 31, -369, 0).
bed(bed594).
at(bed594, -248, -282, 0).
target(bed594).
bed(bed595).
at(bed595, -98, 176, 0).
sprayed(bed595).
bed(bed596).
at(bed596, 168, 217, 0).
bed(bed597).
at(bed597, 176, -212, 0).
target(bed597).
bed(bed598).
at(bed598, 44, -206, 0).
bed(bed599).
at(bed599, -67, 208, 0).
bed(bed600).
at(bed600, -296, 261, 0).
target(bed600).
bed(bed601).
at(bed601, 306, -62, 0).
bed(bed602).
at(bed602, 346, -322, 0).
sprayed(bed602).
bed(bed603).
at(bed603, -338, 96, 0).
target(bed603).
bed(bed604).
at(bed604, -259, 131, 0).
bed(bed605).
at(bed605, -326, -74, 0).
bed(bed606).
at(bed606, -207, 79, 0).
target(bed606).
bed(bed607).
at(bed607, 260, -7, 0).
bed(bed608).
at(bed608, -166, 313, 0).
bed(bed609).
at(bed609, 230, 88, 0).
target(bed609).
sprayed(bed609).
bed(bed610).
at(bed610, -297, -399, 0).
bed(bed611).
at(bed611, -202, 288, 0).
bed(bed612).
at(bed612, -240, -286, 0).
target(bed612).
bed(bed613).
at(bed613, -305, -57, 0).
bed(bed614).
at(bed614, -245, -24, 0).
bed(bed615).
at(bed615, 230, 378, 0).
target(bed615).
bed(bed616).
at(bed616, -293, 188, 0).
sprayed(bed616).
bed(bed617).
at(bed617, 376, 51, 0).
bed(bed618).
at(bed618, 353, -70, 0).
target(bed618).
bed(bed619).
at(bed619, 388, -213, 0).
bed(bed620).
at(bed620, 330, 162, 0).
bed(bed621).
at(bed621, 194, 240, 0).
target(bed621).
bed(bed622).
at(bed622, -295, -26, 0).
bed(bed623).
at(bed623, -295, -334, 0).
sprayed(bed623).
bed(bed624).
at(bed624, -200, -189, 0).
target(bed624).
bed(bed625).
at(bed625, -69, -17, 0).
bed(bed626).
at(bed626, -223, 69, 0).
bed(bed627).
at(bed627, 296, 360, 0).
target(bed627).
bed(bed628).
at(bed628, 383, -315, 0).
bed(bed629).
at(bed629, -149, 12, 0).
bed(bed630).
at(bed630, 156, 77, 0).
target(bed630).
sprayed(bed630).
bed(bed631).
at(bed631, -16, -395, 0).
bed(bed632).
at(bed632, -280, 211, 0).
bed(bed633).
at(bed633, -17, -265, 0).
target(bed633).
bed(bed634).
at(bed634, 300, -397, 0).
bed(bed635).
at(bed635, 107, -10, 0).
bed(bed636).
at(bed636, -50, 360, 0).
target(bed636).
bed(bed637).
at(bed637, -327, 102, 0).
sprayed(bed637).
bed(bed638).
at(bed638, 378, 338, 0).
bed(bed639).
at(bed639, 329, -97, 0).
target(bed639).
bed(bed640).
at(bed640, -384, -281, 0).
bed(bed641).
at(bed641, 90, -38, 0).
bed(bed642).
at(bed642, 368, 355, 0).
target(bed642).
bed(bed643).
at(bed643, -200, -49, 0).
bed(bed644).
at(bed644, -9, -255, 0).
sprayed(bed644).
bed(bed645).
at(bed645, -103, 110, 0).
target(bed645).
bed(bed646).
at(bed646, 257, 313, 0).
bed(bed647).
at(bed647, 384, -310, 0).
bed(bed648).
at(bed648, 189, -288, 0).
target(bed648).
bed(bed649).
at(bed649, -97, 17, 0).
bed(bed650).
at(bed650, -55, -336, 0).
bed(bed651).
at(bed651, 131, 42, 0).
target(bed651).
sprayed(bed651).
bed(bed652).
at(bed652, -349, -175, 0).
bed(bed653).
at(bed653, 30, -157, 0).
bed(bed654).
at(bed654, -123, 282, 0).
target(bed654).
bed(bed655).
at(bed655, 337, -325, 0).
bed(bed656).
at(bed656, -251, -123, 0).
bed(bed657).
at(bed657, -302, 166, 0).
target(bed657).
bed(bed658).
at(bed658, 89, 42, 0).
sprayed(bed658).
bed(bed659).
at(bed659, -216, 154, 0).
bed(bed660).
at(bed660, -5, -150, 0).
target(bed660).
bed(bed661).
at(bed661, -306, 63, 0).
bed(bed662).
at(bed662, -36, -268, 0).
bed(bed663).
at(bed663, -315, -395, 0).
target(bed663).
bed(bed664).
at(bed664, 384, -256, 0).
bed(bed665).
at(bed665, -31, -384, 0).
sprayed(bed665).
bed(bed666).
at(bed666, -379, -144, 0).
target(bed666).
bed(bed667).
at(bed667, 175, 69, 0).
bed(bed668).
at(bed668, -8, 129, 0).
bed(bed669).
at(bed669, -320, -346, 0).
target(bed669).
bed(bed670).
at(bed670, -177, -202, 0).
bed(bed671).
at(bed671, 53, -388, 0).
bed(bed672).
at(bed672, 83, 131, 0).
target(bed672).
sprayed(bed672).
bed(bed673).
at(bed673, -313, -115, 0).
bed(bed674).
at(bed674, 212, 303, 0).
bed(bed675).
at(bed675, 81, 120, 0).
target(bed675).
bed(bed676).
at(bed676, -377, -346, 0).
bed(bed677).
at(bed677, -237, 2, 0).
bed(bed678).
at(bed678, 389, 397, 0).
target(bed678).
bed(bed679).
at(bed679, 112, 45, 0).
sprayed(bed679).
bed(bed680).
at(bed680, 207, 276, 0).
bed(bed681).
at(bed681, 260, 233, 0).
target(bed681).
bed(bed682).
at(bed682, 251, 201, 0).
bed(bed683).
at(bed683, -364, -180, 0).
bed(bed684).
at(bed684, -376, 31, 0).
target(bed684).
bed(bed685).
at(bed685, 388, 340, 0).
bed(bed686).
at(bed686, 23, 42, 0).
sprayed(bed686).
bed(bed687).
at(bed687, -13, -385, 0).
target(bed687).
bed(bed688).
at(bed688, 374, -230, 0).
bed(bed689).
at(bed689, -54, -249, 0).
bed(bed690).
at(bed690, -90, 399, 0).
target(bed690).
bed(bed691).
at(bed691, -205, 32, 0).
bed(bed692).
at(bed692, -322, -22, 0).
bed(bed693).
at(bed693, -179, 3, 0).
target(bed693).
sprayed(bed693).
bed(bed694).
at(bed694, 31, -205, 0).
bed(bed695).
at(bed695, -123, -258, 0).
bed(bed696).
at(bed696, 81, -28, 0).
target(bed696).
bed(bed697).
at(bed697, -107, -398, 0).
bed(bed698).
at(bed698, 282, 248, 0).
bed(bed699).
at(bed699, -274, 387, 0).
target(bed699).
bed(bed700).
at(bed700, -227, 376, 0).
sprayed(bed700).
bed(bed701).
at(bed701, 68, -322, 0).
bed(bed702).
at(bed702, -325, 303, 0).
target(bed702).
bed(bed703).
at(bed703, -10, -364, 0).
bed(bed704).
at(bed704, 19, -247, 0).
bed(bed705).
at(bed705, -199, 263, 0).
target(bed705).
bed(bed706).
at(bed706, -382, 365, 0).
bed(bed707).
at(bed707, 105, -75, 0).
sprayed(bed707).
bed(bed708).
at(bed708, 213, 69, 0).
target(bed708).
bed(bed709).
at(bed709, -261, 79, 0).
bed(bed710).
at(bed710, -158, -321, 0).
bed(bed711).
at(bed711, -27, 233, 0).
target(bed711).
bed(bed712).
at(bed712, -369, -386, 0).
bed(bed713).
at(bed713, -211, 39, 0).
bed(bed714).
at(bed714, -313, -127, 0).
target(bed714).
sprayed(bed714).
bed(bed715).
at(bed715, -266, 371, 0).
bed(bed716).
at(bed716, 269, -19, 0).
bed(bed717).
at(bed717, -58, 393, 0).
target(bed717).
bed(bed718).
at(bed718, -181, -245, 0).
bed(bed719).
at(bed719, -100, 130, 0).
bed(bed720).
at(bed720, 318, 170, 0).
target(bed720).
bed(bed721).
at(bed721, -308, -110, 0).
sprayed(bed721).
bed(bed722).
at(bed722, -287, -292, 0).
bed(bed723).
at(bed723, 258, 9, 0).
target(bed723).
bed(bed724).
at(bed724, -17, -90, 0).
bed(bed725).
at(bed725, -23, 89, 0).
bed(bed726).
at(bed726, 160, 195, 0).
target(bed726).
bed(bed727).
at(bed727, 54, -154, 0).
bed(bed728).
at(bed728, 182, -257, 0).
sprayed(bed728).
bed(bed729).
at(bed729, -131, -383, 0).
target(bed729).
bed(bed730).
at(bed730, 158, -388, 0).
bed(bed731).
at(bed731, 349, -6, 0).
bed(bed732).
at(bed732, -264, -157, 0).
target(bed732).
bed(bed733).
at(bed733, 92, 280, 0).
bed(bed734).
at(bed734, 322, -343, 0).
bed(bed735).
at(bed735, -392, -385, 0).
target(bed735).
sprayed(bed735).
bed(bed736).
at(bed736, 389, -184, 0).
bed(bed737).
at(bed737, 28, -162, 0).
bed(bed738).
at(bed738, 116, 333, 0).
target(bed738).
bed(bed739).
at(bed739, 225, -159, 0).
bed(bed740).
at(bed740, -86, -343, 0).
bed(bed741).
at(bed741, 112, -156, 0).
target(bed741).
bed(bed742).
at(bed742, -361, 308, 0).
sprayed(bed742).
bed(bed743).
at(bed743, -6, -46, 0).
bed(bed744).
at(bed744, 395, -379, 0).
target(bed744).
bed(bed745).
at(bed745, 171, -96, 0).
bed(bed746).
at(bed746, 50, 60, 0).
bed(bed747).
at(bed747, -295, 270, 0).
target(bed747).
bed(bed748).
at(bed748, -274, -21, 0).
bed(bed749).
at(bed749, 182, 142, 0).
sprayed(bed749).
bed(bed750).
at(bed750, -118, 330, 0).
target(bed750).
bed(bed751).
at(bed751, 197, 208, 0).
bed(bed752).
at(bed752, -1, -14, 0).
bed(bed753).
at(bed753, -91, -230, 0).
target(bed753).
bed(bed754).
at(bed754, 205, 298, 0).
bed(bed755).
at(bed755, -321, 260, 0).
bed(bed756).
at(bed756, 59, -344, 0).
target(bed756).
sprayed(bed756).
bed(bed757).
at(bed757, 353, -183, 0).
bed(bed758).
at(bed758, 141, 234, 0).
bed(bed759).
at(bed759, -2, -300, 0).
target(bed759).
bed(bed760).
at(bed760, 125, -94, 0).
bed(bed761).
at(bed761, 164, -18, 0).
bed(bed762).
at(bed762, 18, -259, 0).
target(bed762).
bed(bed763).
at(bed763, 67, -41, 0).
sprayed(bed763).
bed(bed764).
at(bed764, -336, 106, 0).
bed(bed765).
at(bed765, -397, 179, 0).
target(bed765).
bed(bed766).
at(bed766, 178, -188, 0).
bed(bed767).
at(bed767, 180, 64, 0).
bed(bed768).
at(bed768, -357, -339, 0).
target(bed768).
bed(bed769).
at(bed769, 359, -310, 0).
bed(bed770).
at(bed770, -281, -50, 0).
sprayed(bed770).
bed(bed771).
at(bed771, -253, -17, 0).
target(bed771).
bed(bed772).
at(bed772, -52, -131, 0).
bed(bed773).
at(bed773, -118, 95, 0).
bed(bed774).
at(bed774, -253, 358, 0).
target(bed774).
bed(bed775).
at(bed775, -273, -132, 0).
bed(bed776).
at(bed776, -143, -375, 0).
bed(bed777).
at(bed777, 240, -142, 0).
target(bed777).
sprayed(bed777).
bed(bed778).
at(bed778, -3, -230, 0).
bed(bed779).
at(bed779, 243, -149, 0).
bed(bed780).
at(bed780, 318, -131, 0).
target(bed780).
bed(bed781).
at(bed781, 206, 49, 0).
bed(bed782).
at(bed782, -219, 208, 0).
bed(bed783).
at(bed783, -260, 179, 0).
target(bed783).
bed(bed784).
at(bed784, -347, 357, 0).
sprayed(bed784).
bed(bed785).
at(bed785, -37, 174, 0).
bed(bed786).
at(bed786, -274, -391, 0).
target(bed786).
bed(bed787).
at(bed787, 66, -356, 0).
bed(bed788).
at(bed788, 310, 225, 0).
bed(bed789).
at(bed789, 106, 290, 0).
target(bed789).
bed(bed790).
at(bed790, 265, -360, 0).
bed(bed791).
at(bed791, -374, 202, 0).
sprayed(bed791).
bed(bed792).
at(bed792, 21, -280, 0).
target(bed792).
bed(bed793).
at(bed793, 22, 338, 0).
bed(bed794).
at(bed794, 143, 225, 0).
bed(bed795).
at(bed795, 53, 226, 0).
target(bed795).
bed(bed796).
at(bed796, 190, -174, 0).
bed(bed797).
at(bed797, 149, 312, 0).
bed(bed798).
at(bed798, -287, 322, 0).
target(bed798).
sprayed(bed798).
bed(bed799).
at(bed799, -335, 336, 0).
bed(bed800).
at(bed800, 300, 205, 0).
bed(bed801).
at(bed801, -305, -357, 0).
target(bed801).
bed(bed802).
at(bed802, -332, 332, 0).
bed(bed803).
at(bed803, 71, -89, 0).
bed(bed804).
at(bed804, 264, 137, 0).
target(bed804).
bed(bed805).
at(bed805, 154, 338, 0).
sprayed(bed805).
bed(bed806).
at(bed806, -329, 258, 0).
bed(bed807).
at(bed807, 296, -121, 0).
target(bed807).
bed(bed808).
at(bed808, -277, 14, 0).
bed(bed809).
at(bed809, 372, -88, 0).
bed(bed810).
at(bed810, -136, 64, 0).
target(bed810).
bed(bed811).
at(bed811, -95, -94, 0).
bed(bed812).
at(bed812, -399, 376, 0).
sprayed(bed812).
bed(bed813).
at(bed813, -70, 128, 0).
target(bed813).
bed(bed814).
at(bed814, 273, 109, 0).
bed(bed815).
at(bed815, 76, -11, 0).
bed(bed816).
at(bed816, -241, 271, 0).
target(bed816).
bed(bed817).
at(bed817, -179, -131, 0).
bed(bed818).
at(bed818, -78, 226, 0).
bed(bed819).
at(bed819, -190, 68, 0).
target(bed819).
sprayed(bed819).
bed(bed820).
at(bed820, -310, -247, 0).
bed(bed821).
at(bed821, -39, -319, 0).
bed(bed822).
at(bed822, 255, 35, 0).
target(bed822).
bed(bed823).
at(bed823, 48, 236, 0).
bed(bed824).
at(bed824, 130, 266, 0).
bed(bed825).
at(bed825, 4, -221, 0).
target(bed825).
bed(bed826).
at(bed826, -199, -258, 0).
sprayed(bed826).
bed(bed827).
at(bed827, 102, -227, 0).
bed(bed828).
at(bed828, 303, 114, 0).
target(bed828).
bed(bed829).
at(bed829, 57, 187, 0).
bed(bed830).
at(bed830, -48, -383, 0).
bed(bed831).
at(bed831, -252, 44, 0).
target(bed831).
bed(bed832).
at(bed832, -126, 176, 0).
bed(bed833).
at(bed833, 105, 114, 0).
sprayed(bed833).
bed(bed834).
at(bed834, 148, -179, 0).
target(bed834).
bed(bed835).
at(bed835, 168, -155, 0).
bed(bed836).
at(bed836, 278, -228, 0).
bed(bed837).
at(bed837, 29, 165, 0).
target(bed837).
bed(bed838).
at(bed838, -143, -79, 0).
bed(bed839).
at(bed839, -100, 231, 0).
bed(bed840).
at(bed840, -290, -200, 0).
target(bed840).
sprayed(bed840).
bed(bed841).
at(bed841, -135, 35, 0).
bed(bed842).
at(bed842, -34, 128, 0).
bed(bed843).
at(bed843, -130, 98, 0).
target(bed843).
bed(bed844).
at(bed844, 244, 326, 0).
bed(bed845).
at(bed845, 256, -312, 0).
bed(bed846).
at(bed846, -281, 306, 0).
target(bed846).
bed(bed847).
at(bed847, 388, -287, 0).
sprayed(bed847).
bed(bed848).
at(bed848, -56, -302, 0).
bed(bed849).
at(bed849, -295, 247, 0).
target(bed849).
bed(bed850).
at(bed850, -109, 373, 0).
bed(bed851).
at(bed851, 196, -217, 0).
bed(bed852).
at(bed852, -349, 395, 0).
target(bed852).
bed(bed853).
at(bed853, 156, -7, 0).
bed(bed854).
at(bed854, -224, 251, 0).
sprayed(bed854).
bed(bed855).
at(bed855, -58, 341, 0).
target(bed855).
bed(bed856).
at(bed856, 384, -134, 0).
bed(bed857).
at(bed857, -298, 18, 0).
bed(bed858).
at(bed858, -63, -302, 0).
target(bed858).
bed(bed859).
at(bed859, -81, -335, 0).
bed(bed860).
at(bed860, -101, 334, 0).
bed(bed861).
at(bed861, -55, 20, 0).
target(bed861).
sprayed(bed861).
bed(bed862).
at(bed862, 18, -336, 0).
bed(bed863).
at(bed863, -333, -92, 0).
bed(bed864).
at(bed864, -330, -216, 0).
target(bed864).
bed(bed865).
at(bed865, -360, -304, 0).
bed(bed866).
at(bed866, 354, 118, 0).
bed(bed867).
at(bed867, 16, -294, 0).
target(bed867).
bed(bed868).
at(bed868, 72, 26, 0).
sprayed(bed868).
bed(bed869).
at(bed869, -327, -169, 0).
bed(bed870).
at(bed870, 31, -373, 0).
target(bed870).
bed(bed871).
at(bed871, 178, 154, 0).
bed(bed872).
at(bed872, -104, 267, 0).
bed(bed873).
at(bed873, -290, 297, 0).
target(bed873).
bed(bed874).
at(bed874, 123, -69, 0).
bed(bed875).
at(bed875, -30, -323, 0).
sprayed(bed875).
bed(bed876).
at(bed876, 77, -11, 0).
target(bed876).
bed(bed877).
at(bed877, -295, -226, 0).
bed(bed878).
at(bed878, 387, -149, 0).
bed(bed879).
at(bed879, -283, 229, 0).
target(bed879).
bed(bed880).
at(bed880, 150, -303, 0).
bed(bed881).
at(bed881, -315, 270, 0).
bed(bed882).
at(bed882, 279, 155, 0).
target(bed882).
sprayed(bed882).
bed(bed883).
at(bed883, -11, 47, 0).
bed(bed884).
at(bed884, -283, -122, 0).
bed(bed885).
at(bed885, -87, 164, 0).
target(bed885).
bed(bed886).
at(bed886, 64, 38, 0).
bed(bed887).
at(bed887, -360, -186, 0).
bed(bed888).
at(bed888, 127, -264, 0).
target(bed888).
bed(bed889).
at(bed889, -10, 272, 0).
sprayed(bed889).
bed(bed890).
at(bed890, 249, -215, 0).
bed(bed891).
at(bed891, -204, -67, 0).
target(bed891).
bed(bed892).
at(bed892, 328, 141, 0).
bed(bed893).
at(bed893, -328, -258, 0).
bed(bed894).
at(bed894, -87, -346, 0).
target(bed894).
bed(bed895).
at(bed895, 256, 77, 0).
bed(bed896).
at(bed896, -87, 53, 0).
sprayed(bed896).
bed(bed897).
at(bed897, 166, 187, 0).
target(bed897).
bed(bed898).
at(bed898, 250, 112, 0).
bed(bed899).
at(bed899, -139, -110, 0).
bed(bed900).
at(bed900, -230, 362, 0).
target(bed900).
bed(bed901).
at(bed901, 243, -138, 0).
bed(bed902).
at(bed902, 67, 81, 0).
bed(bed903).
at(bed903, 13, 376, 0).
target(bed903).
sprayed(bed903).
bed(bed904).
at(bed904, 327, 219, 0).
bed(bed905).
at(bed905, -300, -263, 0).
bed(bed906).
at(bed906, 210, -193, 0).
target(bed906).
bed(bed907).
at(bed907, 68, 311, 0).
bed(bed908).
at(bed908, 346, 387, 0).
bed(bed909).
at(bed909, -295, 55, 0).
target(bed909).
bed(bed910).
at(bed910, -161, -264, 0).
sprayed(bed910).
bed(bed911).
at(bed911, -145, -229, 0).
bed(bed912).
at(bed912, 258, -309, 0).
target(bed912).
bed(bed913).
at(bed913, 336, 57, 0).
bed(bed914).
at(bed914, -137, 234, 0).
bed(bed915).
at(bed915, 75, 293, 0).
target(bed915).
bed(bed916).
at(bed916, -233, 315, 0).
bed(bed917).
at(bed917, 93, -293, 0).
sprayed(bed917).
bed(bed918).
at(bed918, -95, 194, 0).
target(bed918).
bed(bed919).
at(bed919, -143, 242, 0).
bed(bed920).
at(bed920, -36, 314, 0).
bed(bed921).
at(bed921, -347, 155, 0).
target(bed921).
bed(bed922).
at(bed922, 337, 168, 0).
bed(bed923).
at(bed923, -275, -189, 0).
bed(bed924).
at(bed924, 382, -376, 0).
target(bed924).
sprayed(bed924).
bed(bed925).
at(bed925, -56, 191, 0).
bed(bed926).
at(bed926, 205, 92, 0).
bed(bed927).
at(bed927, 254, 100, 0).
target(bed927).
bed(bed928).
at(bed928, 133, 218, 0).
bed(bed929).
at(bed929, -112, 219, 0).
bed(bed930).
at(bed930, -59, -341, 0).
target(bed930).
bed(bed931).
at(bed931, -105, -264, 0).
sprayed(bed931).
bed(bed932).
at(bed932, 136, 30, 0).
bed(bed933).
at(bed933, -99, 24, 0).
target(bed933).
bed(bed934).
at(bed934, -21, 391, 0).
bed(bed935).
at(bed935, -269, -104, 0).
bed(bed936).
at(bed936, 270, -201, 0).
target(bed936).
bed(bed937).
at(bed937, 375, 345, 0).
bed(bed938).
at(bed938, -367, -399, 0).
sprayed(bed938).
bed(bed939).
at(bed939, 99, -237, 0).
target(bed939).
bed(bed940).
at(bed940, -81, 27, 0).
bed(bed941).
at(bed941, 277, -112, 0).
bed(bed942).
at(bed942, 30, 205, 0).
target(bed942).
bed(bed943).
at(bed943, 291, 72, 0).
bed(bed944).
at(bed944, -52, 349, 0).
bed(bed945).
at(bed945, 136, 117, 0).
target(bed945).
sprayed(bed945).
bed(bed946).
at(bed946, -65, 328, 0).
bed(bed947).
at(bed947, 305, 229, 0).
bed(bed948).
at(bed948, -386, -237, 0).
target(bed948).
bed(bed949).
at(bed949, 190, 106, 0).
bed(bed950).
at(bed950, 267, -399, 0).
bed(bed951).
at(bed951, 151, 94, 0).
target(bed951).
bed(bed952).
at(bed952, 390, 76, 0).
sprayed(bed952).
bed(bed953).
at(bed953, -18, -356, 0).
bed(bed954).
at(bed954, -168, 148, 0).
target(bed954).
bed(bed955).
at(bed955, -398, 90, 0).
bed(bed956).
at(bed956, -278, 354, 0).
bed(bed957).
at(bed957, -193, -227, 0).
target(bed957).
bed(bed958).
at(bed958, -226, 119, 0).
bed(bed959).
at(bed959, -157, 281, 0).
sprayed(bed959).
bed(bed960).
at(bed960, 8, 266, 0).
target(bed960).
bed(bed961).
at(bed961, -296, -6, 0).
bed(bed962).
at(bed962, 27, 260, 0).
bed(bed963).
at(bed963, -166, 261, 0).
target(bed963).
bed(bed964).
at(bed964, -120, -390, 0).
bed(bed965).
at(bed965, -191, 272, 0).
bed(bed966).
at(bed966, -159, 195, 0).
target(bed966).
sprayed(bed966).
bed(bed967).
at(bed967, -332, 361, 0).
bed(bed968).
at(bed968, 115, -18, 0).
bed(bed969).
at(bed969, 45, 196, 0).
target(bed969).
bed(bed970).
at(bed970, -87, -172, 0).
bed(bed971).
at(bed971, 352, -304, 0).
bed(bed972).
at(bed972, -19, 170, 0).
target(bed972).
bed(bed973).
at(bed973, 211, 164, 0).
sprayed(bed973).
bed(bed974).
at(bed974, 375, 55, 0).
bed(bed975).
at(bed975, 302, 344, 0).
target(bed975).
bed(bed976).
at(bed976, -337, -134, 0).
bed(bed977).
at(bed977, 143, -398, 0).
bed(bed978).
at(bed978, -250, 35, 0).
target(bed978).
bed(bed979).
at(bed979, -342, 74, 0).
bed(bed980).
at(bed980, -386, -206, 0).
sprayed(bed980).
bed(bed981).
at(bed981, 384, -206, 0).
target(bed981).
bed(bed982).
at(bed982, -292, -224, 0).
bed(bed983).
at(bed983, 69, 48, 0).
bed(bed984).
at(bed984, 80, 88, 0).
target(bed984).
bed(bed985).
at(bed985, -104, 134, 0).
bed(bed986).
at(bed986, -324, -375, 0).
bed(bed987).
at(bed987, 387, 315, 0).
target(bed987).
sprayed(bed987).
bed(bed988).
at(bed988, 385, 227, 0).
bed(bed989).
at(bed989, 238, 76, 0).
bed(bed990).
at(bed990, 233, 228, 0).
target(bed990).
bed(bed991).
at(bed991, 218, 333, 0).
bed(bed992).
at(bed992, 232, -191, 0).
bed(bed993).
at(bed993, -380, 267, 0).
target(bed993).
bed(bed994).
at(bed994, 54, 114, 0).
sprayed(bed994).
bed(bed995).
at(bed995, -194, -333, 0).
bed(bed996).
at(bed996, 313, -52, 0).
target(bed996).
bed(bed997).
at(bed997, -195, -298, 0).
bed(bed998).
at(bed998, 146, -22, 0).
bed(bed999).
at(bed999, -309, -224, 0).
target(bed999).
object(o0, rock).
at(o0, -175, 5, 0).
object(o1, car).
at(o1, -397, -366, 0).
object(o2, truck).
at(o2, 38, -341, 0).
object(o3, person).
at(o3, -93, -208, 0).
object(o4, tree).
at(o4, 346, -2, 0).
object(o5, van).
at(o5, 0, -230, 0).
object(o6, bench).
at(o6, 390, -283, 0).
object(o7, rock).
at(o7, -7, 305, 0).
object(o8, car).
at(o8, -208, -178, 0).
object(o9, truck).
at(o9, -265, 12, 0).
object(o10, person).
at(o10, 61, -250, 0).
object(o11, tree).
at(o11, 18, -374, 0).
object(o12, van).
at(o12, -120, 66, 0).
object(o13, bench).
at(o13, 137, 386, 0).
object(o14, rock).
at(o14, -194, 310, 0).
object(o15, car).
at(o15, 304, 299, 0).
object(o16, truck).
at(o16, -127, 381, 0).
object(o17, person).
at(o17, -306, -162, 0).
object(o18, tree).
at(o18, 32, 26, 0).
object(o19, van).
at(o19, 275, 274, 0).
object(o20, bench).
at(o20, 174, 330, 0).
object(o21, rock).
at(o21, 352, 54, 0).
object(o22, car).
at(o22, 350, -205, 0).
object(o23, truck).
at(o23, -193, -65, 0).
object(o24, person).
at(o24, 196, -144, 0).
object(o25, tree).
at(o25, 333, 298, 0).
object(o26, van).
at(o26, 387, -353, 0).
object(o27, bench).
at(o27, -204, 146, 0).
object(o28, rock).
at(o28, -236, -26, 0).
object(o29, car).
at(o29, 248, -304, 0).
object(o30, truck).
at(o30, 325, 220, 0).
object(o31, person).
at(o31, 43, -29, 0).
object(o32, tree).
at(o32, -253, 242, 0).
object(o33, van).
at(o33, -106, -214, 0).
object(o34, bench).
at(o34, -393, 157, 0).
object(o35, rock).
at(o35, -248, 322, 0).
object(o36, car).
at(o36, 35, -293, 0).
object(o37, truck).
at(o37, 360, -394, 0).
object(o38, person).
at(o38, 317, 163, 0).
object(o39, tree).
at(o39, 77, -67, 0).
object(o40, van).
at(o40, 343, -319, 0).
object(o41, bench).
at(o41, 99, -246, 0).
object(o42, rock).
at(o42, -24, -394, 0).
object(o43, car).
at(o43, -341, 340, 0).
object(o44, truck).
at(o44, 216, -22, 0).
object(o45, person).
at(o45, 375, 89, 0).
object(o46, tree).
at(o46, -129, 185, 0).
object(o47, van).
at(o47, 62, -63, 0).
object(o48, bench).
at(o48, 222, 149, 0).
object(o49, rock).
at(o49, 22, -226, 0).
object(o50, car).
at(o50, 2, 36, 0).
object(o51, truck).
at(o51, 172, 50, 0).
object(o52, person).
at(o52, -384, -165, 0).
object(o53, tree).
at(o53, 91, -99, 0).
object(o54, van).
at(o54, -289, 126, 0).
object(o55, bench).
at(o55, -328, 395, 0).
object(o56, rock).
at(o56, 149, 95, 0).
object(o57, car).
at(o57, -176, -315, 0).
object(o58, truck).
at(o58, 281, 270, 0).
object(o59, person).
at(o59, 208, -79, 0).
object(o60, tree).
at(o60, -304, -318, 0).
object(o61, van).
at(o61, 347, -67, 0).
object(o62, bench).
at(o62, 17, -222, 0).
object(o63, rock).
at(o63, -72, -42, 0).
object(o64, car).
at(o64, 387, 397, 0).
object(o65, truck).
at(o65, -358, -84, 0).
object(o66, person).
at(o66, 244, 293, 0).
object(o67, tree).
at(o67, 398, -274, 0).
object(o68, van).
at(o68, 131, -316, 0).
object(o69, bench).
at(o69, 382, 256, 0).
object(o70, rock).
at(o70, 297, 251, 0).
object(o71, car).
at(o71, -313, -359, 0).
object(o72, truck).
at(o72, 98, 125, 0).
object(o73, person).
at(o73, 80, -179, 0).
object(o74, tree).
at(o74, 53, -89, 0).
object(o75, van).
at(o75, -246, 34, 0).
object(o76, bench).
at(o76, -116, 230, 0).
object(o77, rock).
at(o77, 60, 186, 0).
object(o78, car).
at(o78, -328, 290, 0).
object(o79, truck).
at(o79, 129, -151, 0).
object(o80, person).
at(o80, -103, -307, 0).
object(o81, tree).
at(o81, 204, -91, 0).
object(o82, van).
at(o82, -326, -15, 0).
object(o83, bench).
at(o83, -102, 23, 0).
object(o84, rock).
at(o84, -302, -237, 0).
object(o85, car).
at(o85, -46, 240, 0).
object(o86, truck).
at(o86, 34, -310, 0).
object(o87, person).
at(o87, -50, -186, 0).
object(o88, tree).
at(o88, -36, 298, 0).
object(o89, van).
at(o89, -294, 72, 0).
object(o90, bench).
at(o90, -68, -300, 0).
object(o91, rock).
at(o91, 108, -65, 0).
object(o92, car).
at(o92, -364, 302, 0).
object(o93, truck).
at(o93, 63, 317, 0).
object(o94, person).
at(o94, -341, 209, 0).
object(o95, tree).
at(o95, -167, -108, 0).
object(o96, van).
at(o96, -84, -130, 0).
object(o97, bench).
at(o97, 70, 114, 0).
object(o98, rock).
at(o98, 138, -45, 0).
object(o99, car).
at(o99, 125, 119, 0).
object(o100, truck).
at(o100, -305, 122, 0).
object(o101, person).
at(o101, 183, 62, 0).
object(o102, tree).
at(o102, 22, 272, 0).
object(o103, van).
at(o103, -199, 229, 0).
object(o104, bench).
at(o104, 346, 15, 0).
object(o105, rock).
at(o105, 36, -274, 0).
object(o106, car).
at(o106, -266, -336, 0).
object(o107, truck).
at(o107, 49, -70, 0).
object(o108, person).
at(o108, -362, -87, 0).
object(o109, tree).
at(o109, -27, 31, 0).
object(o110, van).
at(o110, 217, 204, 0).
object(o111, bench).
at(o111, -290, -221, 0).
object(o112, rock).
at(o112, -391, 56, 0).
object(o113, car).
at(o113, -254, 351, 0).
object(o114, truck).
at(o114, -88, -358, 0).
object(o115, person).
at(o115, 181, -289, 0).
object(o116, tree).
at(o116, 203, 373, 0).
object(o117, van).
at(o117, 316, -352, 0).
object(o118, bench).
at(o118, -331, -317, 0).
object(o119, rock).
at(o119, -99, 241, 0).
object(o120, car).
at(o120, -101, -109, 0).
object(o121, truck).
at(o121, 42, 272, 0).
object(o122, person).
at(o122, -163, -365, 0).
object(o123, tree).
at(o123, 43, 67, 0).
object(o124, van).
at(o124, -97, -235, 0).
object(o125, bench).
at(o125, 311, -60, 0).
object(o126, rock).
at(o126, 140, 310, 0).
object(o127, car).
at(o127, 122, 177, 0).
object(o128, truck).
at(o128, 4, 77, 0).
object(o129, person).
at(o129, 234, 73, 0).
object(o130, tree).
at(o130, -361, -219, 0).
object(o131, van).
at(o131, -26, 85, 0).
object(o132, bench).
at(o132, -73, 239, 0).
object(o133, rock).
at(o133, -310, -287, 0).
object(o134, car).
at(o134, 48, -121, 0).
object(o135, truck).
at(o135, -21, -52, 0).
object(o136, person).
at(o136, 242, -282, 0).
object(o137, tree).
at(o137, -1, 11, 0).
object(o138, van).
at(o138, 60, -130, 0).
object(o139, bench).
at(o139, -267, -252, 0).
object(o140, rock).
at(o140, 365, 344, 0).
object(o141, car).
at(o141, 155, 68, 0).
object(o142, truck).
at(o142, -35, -116, 0).
object(o143, person).
at(o143, -215, -223, 0).
object(o144, tree).
at(o144, 21, -391, 0).
object(o145, van).
at(o145, 299, 11, 0).
object(o146, bench).
at(o146, -77, -139, 0).
object(o147, rock).
at(o147, -201, 234, 0).
object(o148, car).
at(o148, -241, 47, 0).
object(o149, truck).
at(o149, 228, 128, 0).
object(o150, person).
at(o150, 65, -279, 0).
object(o151, tree).
at(o151, -107, -13, 0).
object(o152, van).
at(o152, -364, -202, 0).
object(o153, bench).
at(o153, -202, 274, 0).
object(o154, rock).
at(o154, 15, -151, 0).
object(o155, car).
at(o155, 307, 111, 0).
object(o156, truck).
at(o156, 194, 283, 0).
object(o157, person).
at(o157, 115, -374, 0).
object(o158, tree).
at(o158, -284, 397, 0).
object(o159, van).
at(o159, 167, -87, 0).
object(o160, bench).
at(o160, -299, -54, 0).
object(o161, rock).
at(o161, -56, 226, 0).
object(o162, car).
at(o162, -45, -234, 0).
object(o163, truck).
at(o163, -388, -354, 0).
object(o164, person).
at(o164, -200, 111, 0).
object(o165, tree).
at(o165, -367, -121, 0).
object(o166, van).
at(o166, 86, 138, 0).
object(o167, bench).
at(o167, -191, -354, 0).
object(o168, rock).
at(o168, -171, -62, 0).
object(o169, car).
at(o169, -79, -174, 0).
object(o170, truck).
at(o170, -24, 66, 0).
object(o171, person).
at(o171, -383, -367, 0).
object(o172, tree).
at(o172, 315, -276, 0).
object(o173, van).
at(o173, 377, -204, 0).
object(o174, bench).
at(o174, -289, 310, 0).
object(o175, rock).
at(o175, -81, -278, 0).
object(o176, car).
at(o176, -147, -334, 0).
object(o177, truck).
at(o177, 249, -288, 0).
object(o178, person).
at(o178, 390, 357, 0).
object(o179, tree).
at(o179, 198, -41, 0).
object(o180, van).
at(o180, -55, -139, 0).
object(o181, bench).
at(o181, 20, -227, 0).
object(o182, rock).
at(o182, 395, -124, 0).
object(o183, car).
at(o183, -87, -334, 0).
object(o184, truck).
at(o184, 0, -221, 0).
object(o185, person).
at(o185, -154, 337, 0).
object(o186, tree).
at(o186, 102, -390, 0).
object(o187, van).
at(o187, 385, -88, 0).
object(o188, bench).
at(o188, 81, -163, 0).
object(o189, rock).
at(o189, -344, 346, 0).
object(o190, car).
at(o190, 364, 348, 0).
object(o191, truck).
at(o191, 374, 170, 0).
object(o192, person).
at(o192, -177, -8, 0).
object(o193, tree).
at(o193, 281, 186, 0).
object(o194, van).
at(o194, -301, -111, 0).
object(o195, bench).
at(o195, 96, -363, 0).
object(o196, rock).
at(o196, 304, -134, 0).
object(o197, car).
at(o197, -397, 68, 0).
object(o198, truck).
at(o198, -250, -277, 0).
object(o199, person).
at(o199, 359, -318, 0).
object(o200, tree).
at(o200, -147, -73, 0).
object(o201, van).
at(o201, -24, -154, 0).
object(o202, bench).
at(o202, 229, 98, 0).
object(o203, rock).
at(o203, -394, 313, 0).
object(o204, car).
at(o204, 362, -399, 0).
object(o205, truck).
at(o205, 206, -71, 0).
object(o206, person).
at(o206, 134, 2, 0).
object(o207, tree).
at(o207, -39, -76, 0).
object(o208, van).
at(o208, -126, 249, 0).
object(o209, bench).
at(o209, -180, 197, 0).
object(o210, rock).
at(o210, -98, 63, 0).
object(o211, car).
at(o211, -247, 302, 0).
object(o212, truck).
at(o212, -391, 206, 0).
object(o213, person).
at(o213, 198, -197, 0).
object(o214, tree).
at(o214, -167, -395, 0).
object(o215, van).
at(o215, 177, -91, 0).
object(o216, bench).
at(o216, -309, -167, 0).
object(o217, rock).
at(o217, -158, -190, 0).
object(o218, car).
at(o218, -8, 280, 0).
object(o219, truck).
at(o219, 262, 198, 0).
object(o220, person).
at(o220, -178, -112, 0).
object(o221, tree).
at(o221, 348, -259, 0).
object(o222, van).
at(o222, -189, 377, 0).
object(o223, bench).
at(o223, -227, -279, 0).
object(o224, rock).
at(o224, 220, 206, 0).
object(o225, car).
at(o225, 229, 321, 0).
object(o226, truck).
at(o226, 350, 210, 0).
object(o227, person).
at(o227, 98, -173, 0).
object(o228, tree).
at(o228, 49, 244, 0).
object(o229, van).
at(o229, -87, 307, 0).
object(o230, bench).
at(o230, -140, -320, 0).
object(o231, rock).
at(o231, 211, -209, 0).
object(o232, car).
at(o232, 203, 76, 0).
object(o233, truck).
at(o233, 158, 265, 0).
object(o234, person).
at(o234, -303, 292, 0).
object(o235, tree).
at(o235, 359, 255, 0).
object(o236, van).
at(o236, -46, 181, 0).
object(o237, bench).
at(o237, 86, 134, 0).
object(o238, rock).
at(o238, -386, -91, 0).
object(o239, car).
at(o239, -386, 173, 0).
object(o240, truck).
at(o240, -231, 219, 0).
object(o241, person).
at(o241, -237, 271, 0).
object(o242, tree).
at(o242, -81, -12, 0).
object(o243, van).
at(o243, -115, 81, 0).
object(o244, bench).
at(o244, 215, 220, 0).
object(o245, rock).
at(o245, 260, -55, 0).
object(o246, car).
at(o246, -264, -202, 0).
object(o247, truck).
at(o247, 56, 161, 0).
object(o248, person).
at(o248, 173, 246, 0).
object(o249, tree).
at(o249, -201, 359, 0).
object(o250, van).
at(o250, -296, 225, 0).
object(o251, bench).
at(o251, -379, 110, 0).
object(o252, rock).
at(o252, -215, -99, 0).
object(o253, car).
at(o253, 159, -369, 0).
object(o254, truck).
at(o254, -197, -124, 0).
object(o255, person).
at(o255, 333, -235, 0).
object(o256, tree).
at(o256, -117, 9, 0).
object(o257, van).
at(o257, -123, -319, 0).
object(o258, bench).
at(o258, 255, -40, 0).
object(o259, rock).
at(o259, -81, 311, 0).
object(o260, car).
at(o260, -285, 239, 0).
object(o261, truck).
at(o261, -151, -379, 0).
object(o262, person).
at(o262, 218, -166, 0).
object(o263, tree).
at(o263, -113, -13, 0).
object(o264, van).
at(o264, 52, -137, 0).
object(o265, bench).
at(o265, -332, 91, 0).
object(o266, rock).
at(o266, 4, 96, 0).
object(o267, car).
at(o267, -247, 15, 0).
object(o268, truck).
at(o268, 283, 338, 0).
object(o269, person).
at(o269, 88, 150, 0).
object(o270, tree).
at(o270, -337, 389, 0).
object(o271, van).
at(o271, 7, 227, 0).
object(o272, bench).
at(o272, 212, -355, 0).
object(o273, rock).
at(o273, -194, 117, 0).
object(o274, car).
at(o274, 390, 278, 0).
object(o275, truck).
at(o275, -136, -62, 0).
object(o276, person).
at(o276, 115, 300, 0).
object(o277, tree).
at(o277, -221, -24, 0).
object(o278, van).
at(o278, 41, 231, 0).
object(o279, bench).
at(o279, 228, 293, 0).
object(o280, rock).
at(o280, 286, -234, 0).
object(o281, car).
at(o281, -8, 324, 0).
object(o282, truck).
at(o282, 326, 321, 0).
object(o283, person).
at(o283, -164, 179, 0).
object(o284, tree).
at(o284, 228, 235, 0).
object(o285, van).
at(o285, 276, -338, 0).
object(o286, bench).
at(o286, -111, 372, 0).
object(o287, rock).
at(o287, -168, 27, 0).
object(o288, car).
at(o288, 103, 91, 0).
object(o289, truck).
at(o289, 136, 339, 0).
object(o290, person).
at(o290, -220, 383, 0).
object(o291, tree).
at(o291, 79, 92, 0).
object(o292, van).
at(o292, 102, 53, 0).
object(o293, bench).
at(o293, 246, 180, 0).
object(o294, rock).
at(o294, -156, -158, 0).
object(o295, car).
at(o295, -69, 327, 0).
object(o296, truck).
at(o296, 331, -175, 0).
object(o297, person).
at(o297, -250, -314, 0).
object(o298, tree).
at(o298, -275, 395, 0).
object(o299, van).
at(o299, 56, 267, 0).
object(o300, bench).
at(o300, 79, 152, 0).
object(o301, rock).
at(o301, 266, -389, 0).
object(o302, car).
at(o302, 291, -250, 0).
object(o303, truck).
at(o303, -386, 98, 0).
object(o304, person).
at(o304, 314, 230, 0).
object(o305, tree).
at(o305, 295, 315, 0).
object(o306, van).
at(o306, -257, -286, 0).
object(o307, bench).
at(o307, -353, 379, 0).
object(o308, rock).
at(o308, -334, 36, 0).
object(o309, car).
at(o309, 51, -212, 0).
object(o310, truck).
at(o310, -278, 374, 0).
object(o311, person).
at(o311, -379, -59, 0).
object(o312, tree).
at(o312, 388, 46, 0).
object(o313, van).
at(o313, 144, 283, 0).
object(o314, bench).
at(o314, 132, 252, 0).
object(o315, rock).
at(o315, 373, -53, 0).
object(o316, car).
at(o316, 331, -171, 0).
object(o317, truck).
at(o317, -233, 105, 0).
object(o318, person).
at(o318, 124, 105, 0).
object(o319, tree).
at(o319, 273, 175, 0).
object(o320, van).
at(o320, -70, -350, 0).
object(o321, bench).
at(o321, 388, 201, 0).
object(o322, rock).
at(o322, -74, -391, 0).
object(o323, car).
at(o323, 111, -357, 0).
object(o324, truck).
at(o324, -192, -206, 0).
object(o325, person).
at(o325, 161, -141, 0).
object(o326, tree).
at(o326, -116, -95, 0).
object(o327, van).
at(o327, -165, 285, 0).
object(o328, bench).
at(o328, -153, 54, 0).
object(o329, rock).
at(o329, 283, -332, 0).
object(o330, car).
at(o330, 182, 108, 0).
object(o331, truck).
at(o331, 88, -162, 0).
object(o332, person).
at(o332, -64, 24, 0).
object(o333, tree).
at(o333, -135, -179, 0).
object(o334, van).
at(o334, -28, 46, 0).
object(o335, bench).
at(o335, -400, -78, 0).
object(o336, rock).
at(o336, -278, -248, 0).
object(o337, car).
at(o337, -157, -78, 0).
object(o338, truck).
at(o338, -107, 386, 0).
object(o339, person).
at(o339, -160, -38, 0).
object(o340, tree).
at(o340, 383, -145, 0).
object(o341, van).
at(o341, -100, -294, 0).
object(o342, bench).
at(o342, 244, 172, 0).
object(o343, rock).
at(o343, 90, -141, 0).
object(o344, car).
at(o344, -280, 144, 0).
object(o345, truck).
at(o345, 136, 245, 0).
object(o346, person).
at(o346, -125, -356, 0).
object(o347, tree).
at(o347, -253, 283, 0).
object(o348, van).
at(o348, -293, -297, 0).
object(o349, bench).
at(o349, 49, -93, 0).
object(o350, rock).
at(o350, 384, -252, 0).
object(o351, car).
at(o351, 155, -174, 0).
object(o352, truck).
at(o352, -76, -67, 0).
object(o353, person).
at(o353, -212, -356, 0).
object(o354, tree).
at(o354, 41, 266, 0).
object(o355, van).
at(o355, 34, -8, 0).
object(o356, bench).
at(o356, -397, -283, 0).
object(o357, rock).
at(o357, -135, 138, 0).
object(o358, car).
at(o358, 333, 0, 0).
object(o359, truck).
at(o359, 354, -311, 0).
object(o360, person).
at(o360, -302, -394, 0).
object(o361, tree).
at(o361, -79, -86, 0).
object(o362, van).
at(o362, 173, 76, 0).
object(o363, bench).
at(o363, -258, 337, 0).
object(o364, rock).
at(o364, 243, -247, 0).
object(o365, car).
at(o365, -28, 167, 0).
object(o366, truck).
at(o366, -89, -116, 0).
object(o367, person).
at(o367, -316, 47, 0).
object(o368, tree).
at(o368, 36, 133, 0).
object(o369, van).
at(o369, -393, 64, 0).
object(o370, bench).
at(o370, 91, -83, 0).
object(o371, rock).
at(o371, 356, 86, 0).
object(o372, car).
at(o372, -299, -85, 0).
object(o373, truck).
at(o373, 133, 396, 0).
object(o374, person).
at(o374, -324, -150, 0).
object(o375, tree).
at(o375, 32, -288, 0).
object(o376, van).
at(o376, -294, 197, 0).
object(o377, bench).
at(o377, -157, 256, 0).
object(o378, rock).
at(o378, 119, 236, 0).
object(o379, car).
at(o379, -2, 136, 0).
object(o380, truck).
at(o380, -204, 289, 0).
object(o381, person).
at(o381, 288, 288, 0).
object(o382, tree).
at(o382, 85, 133, 0).
object(o383, van).
at(o383, 133, -25, 0).
object(o384, bench).
at(o384, -194, -250, 0).
object(o385, rock).
at(o385, 327, -370, 0).
object(o386, car).
at(o386, -376, -277, 0).
object(o387, truck).
at(o387, 232, 15, 0).
object(o388, person).
at(o388, 23, -390, 0).
object(o389, tree).
at(o389, 290, 79, 0).
object(o390, van).
at(o390, -55, 174, 0).
object(o391, bench).
at(o391, -161, -79, 0).
object(o392, rock).
at(o392, 104, -136, 0).
object(o393, car).
at(o393, -186, -168, 0).
object(o394, truck).
at(o394, 99, 94, 0).
object(o395, person).
at(o395, -141, -330, 0).
object(o396, tree).
at(o396, -128, -313, 0).
object(o397, van).
at(o397, 229, 192, 0).
object(o398, bench).
at(o398, 161, -102, 0).
object(o399, rock).
at(o399, 330, 42, 0).
object(o400, car).
at(o400, -353, 287, 0).
object(o401, truck).
at(o401, 79, -346, 0).
object(o402, person).
at(o402, 280, -223, 0).
object(o403, tree).
at(o403, -349, -162, 0).
object(o404, van).
at(o404, 35, 129, 0).
object(o405, bench).
at(o405, 207, -247, 0).
object(o406, rock).
at(o406, -187, -41, 0).
object(o407, car).
at(o407, -160, 302, 0).
object(o408, truck).
at(o408, -335, 393, 0).
object(o409, person).
at(o409, 134, 39, 0).
object(o410, tree).
at(o410, -215, -172, 0).
object(o411, van).
at(o411, 56, 262, 0).
object(o412, bench).
at(o412, 103, 187, 0).
object(o413, rock).
at(o413, -263, 55, 0).
object(o414, car).
at(o414, -234, -29, 0).
object(o415, truck).
at(o415, 94, -283, 0).
object(o416, person).
at(o416, 79, -96, 0).
object(o417, tree).
at(o417, -327, 73, 0).
object(o418, van).
at(o418, -70, 284, 0).
object(o419, bench).
at(o419, -32, 221, 0).
object(o420, rock).
at(o420, 344, -151, 0).
object(o421, car).
at(o421, -325, 127, 0).
object(o422, truck).
at(o422, -114, 274, 0).
object(o423, person).
at(o423, 271, -20, 0).
object(o424, tree).
at(o424, -86, 297, 0).
object(o425, van).
at(o425, 131, -361, 0).
object(o426, bench).
at(o426, 361, -45, 0).
object(o427, rock).
at(o427, -20, -47, 0).
object(o428, car).
at(o428, -225, -170, 0).
object(o429, truck).
at(o429, -10, 128, 0).
object(o430, person).
at(o430, 20, -19, 0).
object(o431, tree).
at(o431, 218, -127, 0).
object(o432, van).
at(o432, 31, 21, 0).
object(o433, bench).
at(o433, -175, 211, 0).
object(o434, rock).
at(o434, -216, 369, 0).
object(o435, car).
at(o435, 329, -369, 0).
object(o436, truck).
at(o436, -50, -355, 0).
object(o437, person).
at(o437, -303, 395, 0).
object(o438, tree).
at(o438, -200, 357, 0).
object(o439, van).
at(o439, 37, 370, 0).
object(o440, bench).
at(o440, 138, 229, 0).
object(o441, rock).
at(o441, 87, 287, 0).
object(o442, car).
at(o442, 339, -284, 0).
object(o443, truck).
at(o443, 38, -201, 0).
object(o444, person).
at(o444, -22, -176, 0).
object(o445, tree).
at(o445, 4, -285, 0).
object(o446, van).
at(o446, 177, -363, 0).
object(o447, bench).
at(o447, -13, -78, 0).
object(o448, rock).
at(o448, -168, -44, 0).
object(o449, car).
at(o449, -240, 22, 0).
object(o450, truck).
at(o450, -60, -115, 0).
object(o451, person).
at(o451, 400, -82, 0).
object(o452, tree).
at(o452, 104, -65, 0).
object(o453, van).
at(o453, -226, -164, 0).
object(o454, bench).
at(o454, -353, 375, 0).
object(o455, rock).
at(o455, 70, -65, 0).
object(o456, car).
at(o456, -174, -311, 0).
object(o457, truck).
at(o457, 254, 109, 0).
object(o458, person).
at(o458, -33, -95, 0).
object(o459, tree).
at(o459, -309, -91, 0).
object(o460, van).
at(o460, -249, 221, 0).
object(o461, bench).
at(o461, -64, 115, 0).
object(o462, rock).
at(o462, 314, 99, 0).
object(o463, car).
at(o463, 382, 296, 0).
object(o464, truck).
at(o464, -231, 84, 0).
object(o465, person).
at(o465, -198, 2, 0).
object(o466, tree).
at(o466, 49, -123, 0).
object(o467, van).
at(o467, 259, 236, 0).
object(o468, bench).
at(o468, 203, -374, 0).
object(o469, rock).
at(o469, 328, 212, 0).
object(o470, car).
at(o470, -202, -292, 0).
object(o471, truck).
at(o471, 26, 373, 0).
object(o472, person).
at(o472, -240, 125, 0).
object(o473, tree).
at(o473, -379, 324, 0).
object(o474, van).
at(o474, 303, 187, 0).
object(o475, bench).
at(o475, -64, 316, 0).
object(o476, rock).
at(o476, -140, 388, 0).
object(o477, car).
at(o477, -374, -377, 0).
object(o478, truck).
at(o478, 287, 172, 0).
object(o479, person).
at(o479, -34, 46, 0).
object(o480, tree).
at(o480, 303, 292, 0).
object(o481, van).
at(o481, -283, 317, 0).
object(o482, bench).
at(o482, 138, -176, 0).
object(o483, rock).
at(o483, 281, 372, 0).
object(o484, car).
at(o484, -212, 307, 0).
object(o485, truck).
at(o485, 194, 259, 0).
object(o486, person).
at(o486, -74, -106, 0).
object(o487, tree).
at(o487, 315, -192, 0).
object(o488, van).
at(o488, 224, 4, 0).
object(o489, bench).
at(o489, 327, -236, 0).
object(o490, rock).
at(o490, -259, 219, 0).
object(o491, car).
at(o491, 95, -106, 0).
object(o492, truck).
at(o492, 232, 7, 0).
object(o493, person).
at(o493, 354, 65, 0).
object(o494, tree).
at(o494, -71, 335, 0).
object(o495, van).
at(o495, -129, -78, 0).
object(o496, bench).
at(o496, -62, -365, 0).
object(o497, rock).
at(o497, -109, 273, 0).
object(o498, car).
at(o498, 5, 82, 0).
object(o499, truck).
at(o499, 223, 175, 0).
object(o500, person).
at(o500, 394, 271, 0).
object(o501, tree).
at(o501, -158, -132, 0).
object(o502, van).
at(o502, -323, -289, 0).
object(o503, bench).
at(o503, -315, 196, 0).
object(o504, rock).
at(o504, -294, 213, 0).
object(o505, car).
at(o505, 17, 262, 0).
object(o506, truck).
at(o506, 235, -291, 0).
object(o507, person).
at(o507, -32, -263, 0).
object(o508, tree).
at(o508, 108, 31, 0).
object(o509, van).
at(o509, -363, 82, 0).
object(o510, bench).
at(o510, 215, -20, 0).
object(o511, rock).
at(o511, -71, 378, 0).
object(o512, car).
at(o512, 272, 189, 0).
object(o513, truck).
at(o513, -137, -275, 0).
object(o514, person).
at(o514, 139, 366, 0).
object(o515, tree).
at(o515, 244, 160, 0).
object(o516, van).
at(o516, -201, 202, 0).
object(o517, bench).
at(o517, 189, 326, 0).
object(o518, rock).
at(o518, -283, 108, 0).
object(o519, car).
at(o519, -267, 348, 0).
object(o520, truck).
at(o520, -332, -43, 0).
object(o521, person).
at(o521, -112, -269, 0).
object(o522, tree).
at(o522, 240, 208, 0).
object(o523, van).
at(o523, 365, -161, 0).
object(o524, bench).
at(o524, 382, -348, 0).
object(o525, rock).
at(o525, -4, -288, 0).
object(o526, car).
at(o526, -266, 58, 0).
object(o527, truck).
at(o527, 377, -321, 0).
object(o528, person).
at(o528, -180, 284, 0).
object(o529, tree).
at(o529, 50, 313, 0).
object(o530, van).
at(o530, -323, -121, 0).
object(o531, bench).
at(o531, 365, -398, 0).
object(o532, rock).
at(o532, -298, 204, 0).
object(o533, car).
at(o533, 131, -186, 0).
object(o534, truck).
at(o534, 202, 219, 0).
object(o535, person).
at(o535, 282, -167, 0).
object(o536, tree).
at(o536, 195, 348, 0).
object(o537, van).
at(o537, 45, 116, 0).
object(o538, bench).
at(o538, 194, 108, 0).
object(o539, rock).
at(o539, -91, -288, 0).
object(o540, car).
at(o540, -165, -258, 0).
object(o541, truck).
at(o541, 161, 96, 0).
object(o542, person).
at(o542, 222, -24, 0).
object(o543, tree).
at(o543, 266, 218, 0).
object(o544, van).
at(o544, 111, -382, 0).
object(o545, bench).
at(o545, 266, -258, 0).
object(o546, rock).
at(o546, 243, 17, 0).
object(o547, car).
at(o547, 245, -127, 0).
object(o548, truck).
at(o548, -263, 298, 0).
object(o549, person).
at(o549, -367, -4, 0).
object(o550, tree).
at(o550, 370, -362, 0).
object(o551, van).
at(o551, 25, -226, 0).
object(o552, bench).
at(o552, -33, 203, 0).
object(o553, rock).
at(o553, 303, 69, 0).
object(o554, car).
at(o554, 271, 91, 0).
object(o555, truck).
at(o555, 101, 31, 0).
object(o556, person).
at(o556, -168, -66, 0).
object(o557, tree).
at(o557, -41, 87, 0).
object(o558, van).
at(o558, 369, 295, 0).
object(o559, bench).
at(o559, 36, -278, 0).
object(o560, rock).
at(o560, 339, -374, 0).
object(o561, car).
at(o561, 149, 357, 0).
object(o562, truck).
at(o562, 307, -378, 0).
object(o563, person).
at(o563, -203, 287, 0).
object(o564, tree).
at(o564, 336, 145, 0).
object(o565, van).
at(o565, 57, -258, 0).
object(o566, bench).
at(o566, -64, -66, 0).
object(o567, rock).
at(o567, 280, 257, 0).
object(o568, car).
at(o568, 21, -319, 0).
object(o569, truck).
at(o569, -53, -121, 0).
object(o570, person).
at(o570, -2, -324, 0).
object(o571, tree).
at(o571, -273, -322, 0).
object(o572, van).
at(o572, 300, -326, 0).
object(o573, bench).
at(o573, -328, 288, 0).
object(o574, rock).
at(o574, 127, -251, 0).
object(o575, car).
at(o575, -326, -205, 0).
object(o576, truck).
at(o576, 110, 47, 0).
object(o577, person).
at(o577, 372, -47, 0).
object(o578, tree).
at(o578, -9, -152, 0).
object(o579, van).
at(o579, 213, -23, 0).
object(o580, bench).
at(o580, -205, -204, 0).
object(o581, rock).
at(o581, -314, 278, 0).
object(o582, car).
at(o582, 296, -83, 0).
object(o583, truck).
at(o583, -128, -365, 0).
object(o584, person).
at(o584, 348, 23, 0).
object(o585, tree).
at(o585, 207, -4, 0).
object(o586, van).
at(o586, -175, 224, 0).
object(o587, bench).
at(o587, -72, -271, 0).
object(o588, rock).
at(o588, 204, 217, 0).
object(o589, car).
at(o589, -248, -388, 0).
object(o590, truck).
at(o590, -193, 51, 0).
object(o591, person).
at(o591, 245, -200, 0).
object(o592, tree).
at(o592, -351, -399, 0).
object(o593, van).
at(o593, 292, -17, 0).
object(o594, bench).
at(o594, -137, 107, 0).
object(o595, rock).
at(o595, 105, 104, 0).
object(o596, car).
at(o596, -325, 62, 0).
object(o597, truck).
at(o597, 173, -321, 0).
object(o598, person).
at(o598, 291, -76, 0).
object(o599, tree).
at(o599, -223, 195, 0).
object(o600, van).
at(o600, 139, -358, 0).
object(o601, bench).
at(o601, 190, -336, 0).
object(o602, rock).
at(o602, 253, -378, 0).
object(o603, car).
at(o603, 177, -67, 0).
object(o604, truck).
at(o604, -302, -284, 0).
object(o605, person).
at(o605, 85, -392, 0).
object(o606, tree).
at(o606, 150, -158, 0).
object(o607, van).
at(o607, 223, 72, 0).
object(o608, bench).
at(o608, -374, 317, 0).
object(o609, rock).
at(o609, -158, -15, 0).
object(o610, car).
at(o610, -41, -284, 0).
object(o611, truck).
at(o611, -359, 383, 0).
object(o612, person).
at(o612, -286, 327, 0).
object(o613, tree).
at(o613, -200, 81, 0).
object(o614, van).
at(o614, -73, -123, 0).
object(o615, bench).
at(o615, -174, -28, 0).
object(o616, rock).
at(o616, 179, 74, 0).
object(o617, car).
at(o617, 202, -185, 0).
object(o618, truck).
at(o618, -159, -203, 0).
object(o619, person).
at(o619, -219, -199, 0).
object(o620, tree).
at(o620, -273, 347, 0).
object(o621, van).
at(o621, 205, -4, 0).
object(o622, bench).
at(o622, 240, 85, 0).
object(o623, rock).
at(o623, -384, 300, 0).
object(o624, car).
at(o624, -121, 208, 0).
object(o625, truck).
at(o625, 91, -191, 0).
object(o626, person).
at(o626, -385, -174, 0).
object(o627, tree).
at(o627, -381, 158, 0).
object(o628, van).
at(o628, 365, 37, 0).
object(o629, bench).
at(o629, -241, -254, 0).
object(o630, rock).
at(o630, -7, -132, 0).
object(o631, car).
at(o631, -223, -49, 0).
object(o632, truck).
at(o632, 149, -292, 0).
object(o633, person).
at(o633, 307, -77, 0).
object(o634, tree).
at(o634, -131, -195, 0).
object(o635, van).
at(o635, -30, 266, 0).
object(o636, bench).
at(o636, 153, 276, 0).
object(o637, rock).
at(o637, 312, -20, 0).
object(o638, car).
at(o638, -212, 381, 0).
object(o639, truck).
at(o639, 41, 341, 0).
object(o640, person).
at(o640, -229, 101, 0).
object(o641, tree).
at(o641, -145, -58, 0).
object(o642, van).
at(o642, -344, -231, 0).
object(o643, bench).
at(o643, 296, 135, 0).
object(o644, rock).
at(o644, 162, -103, 0).
object(o645, car).
at(o645, -140, -255, 0).
object(o646, truck).
at(o646, -283, 49, 0).
object(o647, person).
at(o647, -324, -276, 0).
object(o648, tree).
at(o648, 135, -272, 0).
object(o649, van).
at(o649, -139, 356, 0).
object(o650, bench).
at(o650, 390, -30, 0).
object(o651, rock).
at(o651, -127, -343, 0).
object(o652, car).
at(o652, 50, -167, 0).
object(o653, truck).
at(o653, 274, 83, 0).
object(o654, person).
at(o654, 398, -161, 0).
object(o655, tree).
at(o655, 75, -221, 0).
object(o656, van).
at(o656, 153, -235, 0).
object(o657, bench).
at(o657, -136, 375, 0).
object(o658, rock).
at(o658, 279, -24, 0).
object(o659, car).
at(o659, 255, -194, 0).
object(o660, truck).
at(o660, 324, 273, 0).
object(o661, person).
at(o661, 39, -369, 0).
object(o662, tree).
at(o662, -354, -125, 0).
object(o663, van).
at(o663, -52, 27, 0).
object(o664, bench).
at(o664, -167, -21, 0).
object(o665, rock).
at(o665, -287, 196, 0).
object(o666, car).
at(o666, -395, 329, 0).
object(o667, truck).
at(o667, 78, 351, 0).
object(o668, person).
at(o668, 191, -69, 0).
object(o669, tree).
at(o669, 305, 120, 0).
object(o670, van).
at(o670, 302, 217, 0).
object(o671, bench).
at(o671, -274, -51, 0).
object(o672, rock).
at(o672, 71, 322, 0).
object(o673, car).
at(o673, 107, -3, 0).
object(o674, truck).
at(o674, 387, 164, 0).
object(o675, person).
at(o675, -319, 212, 0).
object(o676, tree).
at(o676, 338, -86, 0).
object(o677, van).
at(o677, 280, 199, 0).
object(o678, bench).
at(o678, 100, -183, 0).
object(o679, rock).
at(o679, 36, -140, 0).
object(o680, car).
at(o680, -356, -326, 0).
object(o681, truck).
at(o681, -29, -53, 0).
object(o682, person).
at(o682, 38, -23, 0).
object(o683, tree).
at(o683, 171, -138, 0).
object(o684, van).
at(o684, -200, -297, 0).
object(o685, bench).
at(o685, -144, 393, 0).
object(o686, rock).
at(o686, -270, -135, 0).
object(o687, car).
at(o687, -253, 362, 0).
object(o688, truck).
at(o688, -320, -203, 0).
object(o689, person).
at(o689, -319, -230, 0).
object(o690, tree).
at(o690, -20, 234, 0).
object(o691, van).
at(o691, -327, -267, 0).
object(o692, bench).
at(o692, 170, 265, 0).
object(o693, rock).
at(o693, 219, -134, 0).
object(o694, car).
at(o694, 343, 193, 0).
object(o695, truck).
at(o695, 348, -127, 0).
object(o696, person).
at(o696, 248, 32, 0).
object(o697, tree).
at(o697, -280, -12, 0).
object(o698, van).
at(o698, -109, 1, 0).
object(o699, bench).
at(o699, 53, 46, 0).
object(o700, rock).
at(o700, -150, 245, 0).
object(o701, car).
at(o701, -316, -268, 0).
object(o702, truck).
at(o702, -185, 191, 0).
object(o703, person).
at(o703, -24, -162, 0).
object(o704, tree).
at(o704, 115, -145, 0).
object(o705, van).
at(o705, -128, -14, 0).
object(o706, bench).
at(o706, -234, 70, 0).
object(o707, rock).
at(o707, -40, 30, 0).
object(o708, car).
at(o708, -7, 222, 0).
object(o709, truck).
at(o709, -262, -116, 0).
object(o710, person).
at(o710, 310, -48, 0).
object(o711, tree).
at(o711, -319, 119, 0).
object(o712, van).
at(o712, -60, -236, 0).
object(o713, bench).
at(o713, 282, 1, 0).
object(o714, rock).
at(o714, -334, 303, 0).
object(o715, car).
at(o715, 272, 247, 0).
object(o716, truck).
at(o716, 233, 211, 0).
object(o717, person).
at(o717, 221, -7, 0).
object(o718, tree).
at(o718, -284, 173, 0).
object(o719, van).
at(o719, 168, -98, 0).
object(o720, bench).
at(o720, -220, -372, 0).
object(o721, rock).
at(o721, 153, 269, 0).
object(o722, car).
at(o722, 109, 122, 0).
object(o723, truck).
at(o723, -198, -383, 0).
object(o724, person).
at(o724, 53, 110, 0).
object(o725, tree).
at(o725, -334, 256, 0).
object(o726, van).
at(o726, -61, -64, 0).
object(o727, bench).
at(o727, -240, -156, 0).
object(o728, rock).
at(o728, 245, 51, 0).
object(o729, car).
at(o729, 166, -391, 0).
object(o730, truck).
at(o730, -95, -239, 0).
object(o731, person).
at(o731, 82, -298, 0).
object(o732, tree).
at(o732, 16, 391, 0).
object(o733, van).
at(o733, 242, -44, 0).
object(o734, bench).
at(o734, 233, -19, 0).
object(o735, rock).
at(o735, 150, -248, 0).
object(o736, car).
at(o736, 175, 283, 0).
object(o737, truck).
at(o737, -136, -151, 0).
object(o738, person).
at(o738, 243, -148, 0).
object(o739, tree).
at(o739, -214, -252, 0).
object(o740, van).
at(o740, 319, 297, 0).
object(o741, bench).
at(o741, -218, -134, 0).
object(o742, rock).
at(o742, 32, 102, 0).
object(o743, car).
at(o743, 253, 62, 0).
object(o744, truck).
at(o744, 333, -156, 0).
object(o745, person).
at(o745, -220, 23, 0).
object(o746, tree).
at(o746, 139, -361, 0).
object(o747, van).
at(o747, -254, -222, 0).
object(o748, bench).
at(o748, 356, -20, 0).
object(o749, rock).
at(o749, 204, -201, 0).
object(o750, car).
at(o750, -399, 394, 0).
object(o751, truck).
at(o751, -99, -188, 0).
object(o752, person).
at(o752, 323, 5, 0).
object(o753, tree).
at(o753, 238, 211, 0).
object(o754, van).
at(o754, 230, 392, 0).
object(o755, bench).
at(o755, 279, -389, 0).
object(o756, rock).
at(o756, -266, 250, 0).
object(o757, car).
at(o757, 52, -140, 0).
object(o758, truck).
at(o758, 322, -244, 0).
object(o759, person).
at(o759, -310, 334, 0).
object(o760, tree).
at(o760, 65, -59, 0).
object(o761, van).
at(o761, 266, -238, 0).
object(o762, bench).
at(o762, -335, 153, 0).
object(o763, rock).
at(o763, 317, -177, 0).
object(o764, car).
at(o764, 332, 50, 0).
object(o765, truck).
at(o765, -203, 247, 0).
object(o766, person).
at(o766, 299, -35, 0).
object(o767, tree).
at(o767, 111, 70, 0).
object(o768, van).
at(o768, -324, 199, 0).
object(o769, bench).
at(o769, -252, 340, 0).
object(o770, rock).
at(o770, -118, 326, 0).
object(o771, car).
at(o771, -336, -249, 0).
object(o772, truck).
at(o772, -309, -293, 0).
object(o773, person).
at(o773, -317, 299, 0).
object(o774, tree).
at(o774, -134, 38, 0).
object(o775, van).
at(o775, 74, -169, 0).
object(o776, bench).
at(o776, -162, 381, 0).
object(o777, rock).
at(o777, 400, 297, 0).
object(o778, car).
at(o778, 343, 85, 0).
object(o779, truck).
at(o779, 40, 102, 0).
object(o780, person).
at(o780, -330, 5, 0).
object(o781, tree).
at(o781, 76, -85, 0).
object(o782, van).
at(o782, -67, -149, 0).
object(o783, bench).
at(o783, 80, -392, 0).
object(o784, rock).
at(o784, -262, -371, 0).
object(o785, car).
at(o785, 286, -121, 0).
object(o786, truck).
at(o786, -47, 222, 0).
object(o787, person).
at(o787, 201, -328, 0).
object(o788, tree).
at(o788, 59, 240, 0).
object(o789, van).
at(o789, 164, -11, 0).
object(o790, bench).
at(o790, -171, 77, 0).
object(o791, rock).
at(o791, -314, 161, 0).
object(o792, car).
at(o792, 168, 215, 0).
object(o793, truck).
at(o793, 245, 103, 0).
object(o794, person).
at(o794, -146, -58, 0).
object(o795, tree).
at(o795, 45, 1, 0).
object(o796, van).
at(o796, -181, -214, 0).
object(o797, bench).
at(o797, -41, -71, 0).
object(o798, rock).
at(o798, 191, -170, 0).
object(o799, car).
at(o799, -195, 103, 0).
object(o800, truck).
at(o800, 142, 290, 0).
object(o801, person).
at(o801, -324, -66, 0).
object(o802, tree).
at(o802, 255, 156, 0).
object(o803, van).
at(o803, 41, 159, 0).
object(o804, bench).
at(o804, -108, -256, 0).
object(o805, rock).
at(o805, 146, -129, 0).
object(o806, car).
at(o806, 346, 314, 0).
object(o807, truck).
at(o807, -35, -129, 0).
object(o808, person).
at(o808, -31, 299, 0).
object(o809, tree).
at(o809, 230, 180, 0).
object(o810, van).
at(o810, -23, -206, 0).
object(o811, bench).
at(o811, 287, -348, 0).
object(o812, rock).
at(o812, -16, -263, 0).
object(o813, car).
at(o813, 399, 283, 0).
object(o814, truck).
at(o814, -3, 191, 0).
object(o815, person).
at(o815, -96, -225, 0).
object(o816, tree).
at(o816, -388, -63, 0).
object(o817, van).
at(o817, -80, -272, 0).
object(o818, bench).
at(o818, -258, -56, 0).
object(o819, rock).
at(o819, 26, 394, 0).
object(o820, car).
at(o820, -155, -55, 0).
object(o821, truck).
at(o821, 5, -148, 0).
object(o822, person).
at(o822, -150, 181, 0).
object(o823, tree).
at(o823, -88, 109, 0).
object(o824, van).
at(o824, -265, 139, 0).
object(o825, bench).
at(o825, -185, 271, 0).
object(o826, rock).
at(o826, 6, 291, 0).
object(o827, car).
at(o827, -278, -253, 0).
object(o828, truck).
at(o828, 328, 219, 0).
object(o829, person).
at(o829, 119, -93, 0).
object(o830, tree).
at(o830, 39, 279, 0).
object(o831, van).
at(o831, -361, 286, 0).
object(o832, bench).
at(o832, -309, -119, 0).
object(o833, rock).
at(o833, 377, 201, 0).
object(o834, car).
at(o834, -54, -245, 0).
object(o835, truck).
at(o835, 33, -187, 0).
object(o836, person).
at(o836, 308, 368, 0).
object(o837, tree).
at(o837, -383, 319, 0).
object(o838, van).
at(o838, 80, 370, 0).
object(o839, bench).
at(o839, -50, -245, 0).
object(o840, rock).
at(o840, 129, -23, 0).
object(o841, car).
at(o841, 0, -363, 0).
object(o842, truck).
at(o842, -226, -112, 0).
object(o843, person).
at(o843, -84, 50, 0).
object(o844, tree).
at(o844, -317, -376, 0).
object(o845, van).
at(o845, -224, 193, 0).
object(o846, bench).
at(o846, -294, -317, 0).
object(o847, rock).
at(o847, -382, -358, 0).
object(o848, car).
at(o848, -53, 211, 0).
object(o849, truck).
at(o849, 343, 45, 0).
object(o850, person).
at(o850, 63, 149, 0).
object(o851, tree).
at(o851, 261, -114, 0).
object(o852, van).
at(o852, 125, 206, 0).
object(o853, bench).
at(o853, -31, 7, 0).
object(o854, rock).
at(o854, 17, -359, 0).
object(o855, car).
at(o855, -116, 350, 0).
object(o856, truck).
at(o856, -301, -230, 0).
object(o857, person).
at(o857, -193, -11, 0).
object(o858, tree).
at(o858, 119, -45, 0).
object(o859, van).
at(o859, 366, -381, 0).
object(o860, bench).
at(o860, 369, -187, 0).
object(o861, rock).
at(o861, -252, 182, 0).
object(o862, car).
at(o862, -310, -194, 0).
object(o863, truck).
at(o863, -136, -259, 0).
object(o864, person).
at(o864, 390, 365, 0).
object(o865, tree).
at(o865, 380, 168, 0).
object(o866, van).
at(o866, -90, -6, 0).
object(o867, bench).
at(o867, 351, -99, 0).
object(o868, rock).
at(o868, -337, 55, 0).
object(o869, car).
at(o869, -215, -268, 0).
object(o870, truck).
at(o870, -104, -272, 0).
object(o871, person).
at(o871, -46, -149, 0).
object(o872, tree).
at(o872, 185, -198, 0).
object(o873, van).
at(o873, 346, 48, 0).
object(o874, bench).
at(o874, 321, -225, 0).
object(o875, rock).
at(o875, -153, 257, 0).
object(o876, car).
at(o876, 184, 210, 0).
object(o877, truck).
at(o877, 190, 103, 0).
object(o878, person).
at(o878, 110, 115, 0).
object(o879, tree).
at(o879, 311, -272, 0).
object(o880, van).
at(o880, -175, -169, 0).
object(o881, bench).
at(o881, 203, 400, 0).
object(o882, rock).
at(o882, -255, 343, 0).
object(o883, car).
at(o883, 390, 224, 0).
object(o884, truck).
at(o884, 369, -88, 0).
object(o885, person).
at(o885, 144, 114, 0).
object(o886, tree).
at(o886, -176, -67, 0).
object(o887, van).
at(o887, 150, 35, 0).
object(o888, bench).
at(o888, 139, -210, 0).
object(o889, rock).
at(o889, -368, 256, 0).
object(o890, car).
at(o890, -214, 208, 0).
object(o891, truck).
at(o891, 241, -91, 0).
object(o892, person).
at(o892, 103, 66, 0).
object(o893, tree).
at(o893, -342, 245, 0).
object(o894, van).
at(o894, -125, 229, 0).
object(o895, bench).
at(o895, -125, 100, 0).
object(o896, rock).
at(o896, -88, 258, 0).
object(o897, car).
at(o897, -351, 400, 0).
object(o898, truck).
at(o898, -391, 342, 0).
object(o899, person).
at(o899, -309, 336, 0).
object(o900, tree).
at(o900, -161, -198, 0).
object(o901, van).
at(o901, -207, 102, 0).
object(o902, bench).
at(o902, -127, -191, 0).
object(o903, rock).
at(o903, -240, 368, 0).
object(o904, car).
at(o904, -164, -199, 0).
object(o905, truck).
at(o905, -61, -210, 0).
object(o906, person).
at(o906, 14, 74, 0).
object(o907, tree).
at(o907, -375, -42, 0).
object(o908, van).
at(o908, -219, -276, 0).
object(o909, bench).
at(o909, 260, -233, 0).
object(o910, rock).
at(o910, 326, 244, 0).
object(o911, car).
at(o911, -37, 315, 0).
object(o912, truck).
at(o912, 213, 4, 0).
object(o913, person).
at(o913, -234, 27, 0).
object(o914, tree).
at(o914, 273, -150, 0).
object(o915, van).
at(o915, 400, 243, 0).
object(o916, bench).
at(o916, 176, 143, 0).
object(o917, rock).
at(o917, 187, -398, 0).
object(o918, car).
at(o918, 70, -128, 0).
object(o919, truck).
at(o919, -146, 16, 0).
object(o920, person).
at(o920, 328, -326, 0).
object(o921, tree).
at(o921, 381, -325, 0).
object(o922, van).
at(o922, -255, 213, 0).
object(o923, bench).
at(o923, 299, 313, 0).
object(o924, rock).
at(o924, 175, -182, 0).
object(o925, car).
at(o925, 305, -263, 0).
object(o926, truck).
at(o926, 250, 37, 0).
object(o927, person).
at(o927, -185, 1, 0).
object(o928, tree).
at(o928, 44, 398, 0).
object(o929, van).
at(o929, 74, -245, 0).
object(o930, bench).
at(o930, -215, 61, 0).
object(o931, rock).
at(o931, 258, 219, 0).
object(o932, car).
at(o932, -49, -390, 0).
object(o933, truck).
at(o933, 311, -114, 0).
object(o934, person).
at(o934, -119, 318, 0).
object(o935, tree).
at(o935, 363, -86, 0).
object(o936, van).
at(o936, 172, 45, 0).
object(o937, bench).
at(o937, 199, -302, 0).
object(o938, rock).
at(o938, -343, 144, 0).
object(o939, car).
at(o939, 390, 160, 0).
object(o940, truck).
at(o940, 379, -41, 0).
object(o941, person).
at(o941, -100, -64, 0).
object(o942, tree).
at(o942, 339, -305, 0).
object(o943, van).
at(o943, -281, -251, 0).
object(o944, bench).
at(o944, 159, -47, 0).
object(o945, rock).
at(o945, 82, -104, 0).
object(o946, car).
at(o946, -180, -328, 0).
object(o947, truck).
at(o947, -354, 45, 0).
object(o948, person).
at(o948, -208, -157, 0).
object(o949, tree).
at(o949, 115, -221, 0).
object(o950, van).
at(o950, -61, 375, 0).
object(o951, bench).
at(o951, -273, -379, 0).
object(o952, rock).
at(o952, -378, -317, 0).
object(o953, car).
at(o953, 307, -344, 0).
object(o954, truck).
at(o954, -35, -136, 0).
object(o955, person).
at(o955, 29, -95, 0).
object(o956, tree).
at(o956, -277, -398, 0).
object(o957, van).
at(o957, 39, 239, 0).
object(o958, bench).
at(o958, 119, -50, 0).
object(o959, rock).
at(o959, -344, 236, 0).
object(o960, car).
at(o960, 155, 263, 0).
object(o961, truck).
at(o961, -393, -371, 0).
object(o962, person).
at(o962, -95, -19, 0).
object(o963, tree).
at(o963, 328, 345, 0).
object(o964, van).
at(o964, -218, 16, 0).
object(o965, bench).
at(o965, -38, 225, 0).
object(o966, rock).
at(o966, -78, -36, 0).
object(o967, car).
at(o967, -280, 161, 0).
object(o968, truck).
at(o968, -148, -47, 0).
object(o969, person).
at(o969, -240, 281, 0).
object(o970, tree).
at(o970, 38, -200, 0).
object(o971, van).
at(o971, 236, -198, 0).
object(o972, bench).
at(o972, 124, 92, 0).
object(o973, rock).
at(o973, -138, -67, 0).
object(o974, car).
at(o974, 63, 90, 0).
object(o975, truck).
at(o975, 234, 229, 0).
object(o976, person).
at(o976, 21, -144, 0).
object(o977, tree).
at(o977, 305, -134, 0).
object(o978, van).
at(o978, 120, -111, 0).
object(o979, bench).
at(o979, -89, 119, 0).
object(o980, rock).
at(o980, 216, -203, 0).
object(o981, car).
at(o981, 380, 286, 0).
object(o982, truck).
at(o982, -124, -183, 0).
object(o983, person).
at(o983, -2, -203, 0).
object(o984, tree).
at(o984, 96, 254, 0).
object(o985, van).
at(o985, -367, -92, 0).
object(o986, bench).
at(o986, -31, 201, 0).
object(o987, rock).
at(o987, 122, 85, 0).
object(o988, car).
at(o988, -24, 249, 0).
object(o989, truck).
at(o989, 67, 209, 0).
object(o990, person).
at(o990, 315, 114, 0).
object(o991, tree).
at(o991, 14, 194, 0).
object(o992, van).
at(o992, 306, -118, 0).
object(o993, bench).
at(o993, 145, 299, 0).
object(o994, rock).
at(o994, 119, 34, 0).
object(o995, car).
at(o995, 169, 322, 0).
object(o996, truck).
at(o996, -98, -44, 0).
object(o997, person).
at(o997, 253, -200, 0).
object(o998, tree).
at(o998, 321, 96, 0).
object(o999, van).
at(o999, 274, 104, 0).
object(o1000, bench).
at(o1000, -22, -385, 0).
object(o1001, rock).
at(o1001, -355, -271, 0).
object(o1002, car).
at(o1002, -115, 71, 0).
object(o1003, truck).
at(o1003, 251, 383, 0).
object(o1004, person).
at(o1004, 10, -300, 0).
object(o1005, tree).
at(o1005, 201, -81, 0).
object(o1006, van).
at(o1006, -200, -286, 0).
object(o1007, bench).
at(o1007, -246, -259, 0).
object(o1008, rock).
at(o1008, 44, 246, 0).
object(o1009, car).
at(o1009, -206, -72, 0).
object(o1010, truck).
at(o1010, -76, 345, 0).
object(o1011, person).
at(o1011, -259, 78, 0).
object(o1012, tree).
at(o1012, 10, -186, 0).
object(o1013, van).
at(o1013, 303, -159, 0).
object(o1014, bench).
at(o1014, -27, 208, 0).
object(o1015, rock).
at(o1015, 255, 320, 0).
object(o1016, car).
at(o1016, -361, 165, 0).
object(o1017, truck).
at(o1017, 193, -373, 0).
object(o1018, person).
at(o1018, 142, 293, 0).
object(o1019, tree).
at(o1019, 167, 148, 0).
object(o1020, van).
at(o1020, 127, 317, 0).
object(o1021, bench).
at(o1021, 323, 2, 0).
object(o1022, rock).
at(o1022, 28, -62, 0).
object(o1023, car).
at(o1023, -358, 184, 0).
object(o1024, truck).
at(o1024, 81, -373, 0).
object(o1025, person).
at(o1025, -200, 251, 0).
object(o1026, tree).
at(o1026, 91, -323, 0).
object(o1027, van).
at(o1027, 364, 251, 0).
object(o1028, bench).
at(o1028, 333, 350, 0).
object(o1029, rock).
at(o1029, -20, 310, 0).
object(o1030, car).
at(o1030, 365, -60, 0).
object(o1031, truck).
at(o1031, 343, 254, 0).
object(o1032, person).
at(o1032, -176, -301, 0).
object(o1033, tree).
at(o1033, 157, 84, 0).
object(o1034, van).
at(o1034, -232, 143, 0).
object(o1035, bench).
at(o1035, -198, 139, 0).
object(o1036, rock).
at(o1036, 277, 85, 0).
object(o1037, car).
at(o1037, 254, 360, 0).
object(o1038, truck).
at(o1038, -349, 131, 0).
object(o1039, person).
at(o1039, 199, 349, 0).
object(o1040, tree).
at(o1040, 74, 118, 0).
object(o1041, van).
at(o1041, -157, -42, 0).
object(o1042, bench).
at(o1042, -287, -365, 0).
object(o1043, rock).
at(o1043, -200, -367, 0).
object(o1044, car).
at(o1044, -231, 81, 0).
object(o1045, truck).
at(o1045, 387, -319, 0).
object(o1046, person).
at(o1046, 14, 49, 0).
object(o1047, tree).
at(o1047, -273, -50, 0).
object(o1048, van).
at(o1048, 190, -154, 0).
object(o1049, bench).
at(o1049, 300, 394, 0).
object(o1050, rock).
at(o1050, -207, 195, 0).
object(o1051, car).
at(o1051, -141, -218, 0).
object(o1052, truck).
at(o1052, -201, -158, 0).
object(o1053, person).
at(o1053, -11, 231, 0).
object(o1054, tree).
at(o1054, 158, 391, 0).
object(o1055, van).
at(o1055, 38, -210, 0).
object(o1056, bench).
at(o1056, 69, -6, 0).
object(o1057, rock).
at(o1057, 375, 181, 0).
object(o1058, car).
at(o1058, -181, 266, 0).
object(o1059, truck).
at(o1059, 335, -331, 0).
object(o1060, person).
at(o1060, 281, 38, 0).
object(o1061, tree).
at(o1061, 298, 118, 0).
object(o1062, van).
at(o1062, 231, -339, 0).
object(o1063, bench).
at(o1063, 340, -9, 0).
object(o1064, rock).
at(o1064, 9, -317, 0).
object(o1065, car).
at(o1065, -207, 111, 0).
object(o1066, truck).
at(o1066, 349, 223, 0).
object(o1067, person).
at(o1067, -101, 40, 0).
object(o1068, tree).
at(o1068, -129, 130, 0).
object(o1069, van).
at(o1069, -144, -77, 0).
object(o1070, bench).
at(o1070, 303, 361, 0).
object(o1071, rock).
at(o1071, 261, 292, 0).
object(o1072, car).
at(o1072, 180, 203, 0).
object(o1073, truck).
at(o1073, 346, 95, 0).
object(o1074, person).
at(o1074, 390, -334, 0).
object(o1075, tree).
at(o1075, -259, -287, 0).
object(o1076, van).
at(o1076, 203, 157, 0).
object(o1077, bench).
at(o1077, 208, -59, 0).
object(o1078, rock).
at(o1078, -282, -245, 0).
object(o1079, car).
at(o1079, 190, -284, 0).
object(o1080, truck).
at(o1080, 234, -372, 0).
object(o1081, person).
at(o1081, 237, 349, 0).
object(o1082, tree).
at(o1082, -316, 22, 0).
object(o1083, van).
at(o1083, 391, -374, 0).
object(o1084, bench).
at(o1084, 350, -87, 0).
object(o1085, rock).
at(o1085, -291, -130, 0).
object(o1086, car).
at(o1086, 179, -130, 0).
object(o1087, truck).
at(o1087, -371, -139, 0).
object(o1088, person).
at(o1088, -53, 339, 0).
object(o1089, tree).
at(o1089, 63, -135, 0).
object(o1090, van).
at(o1090, 143, 331, 0).
object(o1091, bench).
at(o1091, 90, -290, 0).
object(o1092, rock).
at(o1092, -263, 166, 0).
object(o1093, car).
at(o1093, -110, -106, 0).
object(o1094, truck).
at(o1094, 396, 151, 0).
object(o1095, person).
at(o1095, 74, -88, 0).
object(o1096, tree).
at(o1096, 315, -372, 0).
object(o1097, van).
at(o1097, -259, 183, 0).
object(o1098, bench).
at(o1098, 82, -304, 0).
object(o1099, rock).
at(o1099, -20, -215, 0).
object(o1100, car).
at(o1100, 320, -116, 0).
object(o1101, truck).
at(o1101, 179, -138, 0).
object(o1102, person).
at(o1102, -113, 399, 0).
object(o1103, tree).
at(o1103, 6, 378, 0).
object(o1104, van).
at(o1104, -337, 155, 0).
object(o1105, bench).
at(o1105, 13, -215, 0).
object(o1106, rock).
at(o1106, -4, -330, 0).
object(o1107, car).
at(o1107, 77, 316, 0).
object(o1108, truck).
at(o1108, -229, 329, 0).
object(o1109, person).
at(o1109, -360, 26, 0).
object(o1110, tree).
at(o1110, -6, 391, 0).
object(o1111, van).
at(o1111, -312, -97, 0).
object(o1112, bench).
at(o1112, -55, -321, 0).
object(o1113, rock).
at(o1113, 257, -361, 0).
object(o1114, car).
at(o1114, 355, -346, 0).
object(o1115, truck).
at(o1115, -38, -47, 0).
object(o1116, person).
at(o1116, -32, 121, 0).
object(o1117, tree).
at(o1117, 138, 16, 0).
object(o1118, van).
at(o1118, -320, -267, 0).
object(o1119, bench).
at(o1119, -201, -105, 0).
object(o1120, rock).
at(o1120, -27, 201, 0).
object(o1121, car).
at(o1121, -168, -298, 0).
object(o1122, truck).
at(o1122, 278, 198, 0).
object(o1123, person).
at(o1123, 17, -222, 0).
object(o1124, tree).
at(o1124, -330, 391, 0).
object(o1125, van).
at(o1125, -51, -25, 0).
object(o1126, bench).
at(o1126, -364, -342, 0).
object(o1127, rock).
at(o1127, -27, -317, 0).
object(o1128, car).
at(o1128, -287, -369, 0).
object(o1129, truck).
at(o1129, -19, -264, 0).
object(o1130, person).
at(o1130, -316, -262, 0).
object(o1131, tree).
at(o1131, -230, 353, 0).
object(o1132, van).
at(o1132, -92, 56, 0).
object(o1133, bench).
at(o1133, -169, -187, 0).
object(o1134, rock).
at(o1134, -346, -369, 0).
object(o1135, car).
at(o1135, 382, 72, 0).
object(o1136, truck).
at(o1136, -141, 394, 0).
object(o1137, person).
at(o1137, -328, 344, 0).
object(o1138, tree).
at(o1138, 103, 167, 0).
object(o1139, van).
at(o1139, -265, 202, 0).
object(o1140, bench).
at(o1140, 211, -360, 0).
object(o1141, rock).
at(o1141, 146, -227, 0).
object(o1142, car).
at(o1142, -255, 334, 0).
object(o1143, truck).
at(o1143, -329, 257, 0).
object(o1144, person).
at(o1144, 393, -225, 0).
object(o1145, tree).
at(o1145, -94, 372, 0).
object(o1146, van).
at(o1146, -109, 357, 0).
object(o1147, bench).
at(o1147, -188, 107, 0).
object(o1148, rock).
at(o1148, 310, -156, 0).
object(o1149, car).
at(o1149, -214, 102, 0).
object(o1150, truck).
at(o1150, 40, -134, 0).
object(o1151, person).
at(o1151, -241, 159, 0).
object(o1152, tree).
at(o1152, -6, 144, 0).
object(o1153, van).
at(o1153, 78, 316, 0).
object(o1154, bench).
at(o1154, 141, -53, 0).
object(o1155, rock).
at(o1155, 229, 347, 0).
object(o1156, car).
at(o1156, -198, -229, 0).
object(o1157, truck).
at(o1157, 134, -360, 0).
object(o1158, person).
at(o1158, -155, 323, 0).
object(o1159, tree).
at(o1159, -205, 160, 0).
object(o1160, van).
at(o1160, -103, 134, 0).
object(o1161, bench).
at(o1161, -329, -355, 0).
object(o1162, rock).
at(o1162, -94, -215, 0).
object(o1163, car).
at(o1163, 154, 212, 0).
object(o1164, truck).
at(o1164, -167, 176, 0).
object(o1165, person).
at(o1165, -277, 0, 0).
object(o1166, tree).
at(o1166, -361, -83, 0).
object(o1167, van).
at(o1167, -280, -179, 0).
object(o1168, bench).
at(o1168, -383, 8, 0).
object(o1169, rock).
at(o1169, 364, -327, 0).
object(o1170, car).
at(o1170, 21, 158, 0).
object(o1171, truck).
at(o1171, -58, 164, 0).
object(o1172, person).
at(o1172, 113, -293, 0).
object(o1173, tree).
at(o1173, -341, 298, 0).
object(o1174, van).
at(o1174, 18, 367, 0).
object(o1175, bench).
at(o1175, 167, 262, 0).
object(o1176, rock).
at(o1176, -347, 138, 0).
object(o1177, car).
at(o1177, -102, 114, 0).
object(o1178, truck).
at(o1178, 175, 318, 0).
object(o1179, person).
at(o1179, -234, 293, 0).
object(o1180, tree).
at(o1180, 362, 124, 0).
object(o1181, van).
at(o1181, 307, -220, 0).
object(o1182, bench).
at(o1182, -176, 235, 0).
object(o1183, rock).
at(o1183, -115, -183, 0).
object(o1184, car).
at(o1184, 74, 241, 0).
object(o1185, truck).
at(o1185, 237, -36, 0).
object(o1186, person).
at(o1186, 80, -77, 0).
object(o1187, tree).
at(o1187, 328, -116, 0).
object(o1188, van).
at(o1188, 183, 149, 0).
object(o1189, bench).
at(o1189, -192, 31, 0).
object(o1190, rock).
at(o1190, 315, -149, 0).
object(o1191, car).
at(o1191, 88, -164, 0).
object(o1192, truck).
at(o1192, -195, -22, 0).
object(o1193, person).
at(o1193, -273, -234, 0).
object(o1194, tree).
at(o1194, 189, -132, 0).
object(o1195, van).
at(o1195, -348, -394, 0).
object(o1196, bench).
at(o1196, 306, 180, 0).
object(o1197, rock).
at(o1197, -29, 87, 0).
object(o1198, car).
at(o1198, -62, -254, 0).
object(o1199, truck).
at(o1199, -24, -211, 0).
object(o1200, person).
at(o1200, 320, -136, 0).
object(o1201, tree).
at(o1201, -68, 238, 0).
object(o1202, van).
at(o1202, -249, 181, 0).
object(o1203, bench).
at(o1203, 369, -347, 0).
object(o1204, rock).
at(o1204, -104, 179, 0).
object(o1205, car).
at(o1205, -282, 28, 0).
object(o1206, truck).
at(o1206, -223, -362, 0).
object(o1207, person).
at(o1207, -100, 23, 0).
object(o1208, tree).
at(o1208, 297, 76, 0).
object(o1209, van).
at(o1209, 58, 45, 0).
object(o1210, bench).
at(o1210, 201, -257, 0).
object(o1211, rock).
at(o1211, 104, -172, 0).
object(o1212, car).
at(o1212, -248, -213, 0).
object(o1213, truck).
at(o1213, 371, -153, 0).
object(o1214, person).
at(o1214, -167, 159, 0).
object(o1215, tree).
at(o1215, 394, 119, 0).
object(o1216, van).
at(o1216, 85, -82, 0).
object(o1217, bench).
at(o1217, -351, -111, 0).
object(o1218, rock).
at(o1218, -293, 398, 0).
object(o1219, car).
at(o1219, 22, 275, 0).
object(o1220, truck).
at(o1220, -250, -384, 0).
object(o1221, person).
at(o1221, 305, -249, 0).
object(o1222, tree).
at(o1222, -163, -296, 0).
object(o1223, van).
at(o1223, -78, -370, 0).
object(o1224, bench).
at(o1224, -267, -41, 0).
object(o1225, rock).
at(o1225, 298, -373, 0).
object(o1226, car).
at(o1226, 177, -242, 0).
object(o1227, truck).
at(o1227, 329, -105, 0).
object(o1228, person).
at(o1228, -140, -378, 0).
object(o1229, tree).
at(o1229, 332, -356, 0).
object(o1230, van).
at(o1230, -182, 121, 0).
object(o1231, bench).
at(o1231, -387, -132, 0).
object(o1232, rock).
at(o1232, -393, -276, 0).
object(o1233, car).
at(o1233, -219, 149, 0).
object(o1234, truck).
at(o1234, 67, -34, 0).
object(o1235, person).
at(o1235, -145, -61, 0).
object(o1236, tree).
at(o1236, -352, 256, 0).
object(o1237, van).
at(o1237, -55, -77, 0).
object(o1238, bench).
at(o1238, 234, -216, 0).
object(o1239, rock).
at(o1239, 47, 328, 0).
object(o1240, car).
at(o1240, 286, -51, 0).
object(o1241, truck).
at(o1241, -317, 174, 0).
object(o1242, person).
at(o1242, 107, -208, 0).
object(o1243, tree).
at(o1243, -225, 172, 0).
object(o1244, van).
at(o1244, 302, -357, 0).
object(o1245, bench).
at(o1245, 270, 320, 0).
object(o1246, rock).
at(o1246, 189, -224, 0).
object(o1247, car).
at(o1247, 85, -100, 0).
object(o1248, truck).
at(o1248, 6, 201, 0).
object(o1249, person).
at(o1249, 366, 192, 0).
object(o1250, tree).
at(o1250, 171, 326, 0).
object(o1251, van).
at(o1251, 397, 53, 0).
object(o1252, bench).
at(o1252, -4, 9, 0).
object(o1253, rock).
at(o1253, -55, 340, 0).
object(o1254, car).
at(o1254, -215, 161, 0).
object(o1255, truck).
at(o1255, -50, -165, 0).
object(o1256, person).
at(o1256, -154, 76, 0).
object(o1257, tree).
at(o1257, -190, 387, 0).
object(o1258, van).
at(o1258, 92, -81, 0).
object(o1259, bench).
at(o1259, -386, 354, 0).
object(o1260, rock).
at(o1260, 225, -351, 0).
object(o1261, car).
at(o1261, 202, -359, 0).
object(o1262, truck).
at(o1262, 79, 307, 0).
object(o1263, person).
at(o1263, 361, 207, 0).
object(o1264, tree).
at(o1264, -292, 218, 0).
object(o1265, van).
at(o1265, -105, -305, 0).
object(o1266, bench).
at(o1266, 77, -8, 0).
object(o1267, rock).
at(o1267, 249, 387, 0).
object(o1268, car).
at(o1268, 380, -322, 0).
object(o1269, truck).
at(o1269, -335, -319, 0).
object(o1270, person).
at(o1270, -69, -93, 0).
object(o1271, tree).
at(o1271, 348, -105, 0).
object(o1272, van).
at(o1272, -372, -312, 0).
object(o1273, bench).
at(o1273, 56, 245, 0).
object(o1274, rock).
at(o1274, -297, 56, 0).
object(o1275, car).
at(o1275, 313, 369, 0).
object(o1276, truck).
at(o1276, 184, -173, 0).
object(o1277, person).
at(o1277, -207, -177, 0).
object(o1278, tree).
at(o1278, 347, 357, 0).
object(o1279, van).
at(o1279, -285, 209, 0).
object(o1280, bench).
at(o1280, 134, -46, 0).
object(o1281, rock).
at(o1281, 3, 167, 0).
object(o1282, car).
at(o1282, -55, -220, 0).
object(o1283, truck).
at(o1283, 118, -309, 0).
object(o1284, person).
at(o1284, 284, -90, 0).
object(o1285, tree).
at(o1285, 116, -122, 0).
object(o1286, van).
at(o1286, -265, 279, 0).
object(o1287, bench).
at(o1287, 226, 292, 0).
object(o1288, rock).
at(o1288, -263, 264, 0).
object(o1289, car).
at(o1289, -58, -389, 0).
object(o1290, truck).
at(o1290, 182, 393, 0).
object(o1291, person).
at(o1291, 113, 370, 0).
object(o1292, tree).
at(o1292, 259, 395, 0).
object(o1293, van).
at(o1293, -83, 192, 0).
object(o1294, bench).
at(o1294, -70, 178, 0).
object(o1295, rock).
at(o1295, -44, -63, 0).
object(o1296, car).
at(o1296, 374, -63, 0).
object(o1297, truck).
at(o1297, 90, 119, 0).
object(o1298, person).
at(o1298, -190, 19, 0).
object(o1299, tree).
at(o1299, -78, 340, 0).
object(o1300, van).
at(o1300, 232, 134, 0).
object(o1301, bench).
at(o1301, 318, -380, 0).
object(o1302, rock).
at(o1302, 4, -273, 0).
object(o1303, car).
at(o1303, 337, -315, 0).
object(o1304, truck).
at(o1304, 179, 170, 0).
object(o1305, person).
at(o1305, 29, -390, 0).
object(o1306, tree).
at(o1306, 54, -370, 0).
object(o1307, van).
at(o1307, -258, -276, 0).
object(o1308, bench).
at(o1308, -42, 15, 0).
object(o1309, rock).
at(o1309, 378, 257, 0).
object(o1310, car).
at(o1310, -220, 107, 0).
object(o1311, truck).
at(o1311, -389, 354, 0).
object(o1312, person).
at(o1312, -349, -320, 0).
object(o1313, tree).
at(o1313, 172, -116, 0).
object(o1314, van).
at(o1314, 311, -288, 0).
object(o1315, bench).
at(o1315, -59, 304, 0).
object(o1316, rock).
at(o1316, 400, -9, 0).
object(o1317, car).
at(o1317, 180, 364, 0).
object(o1318, truck).
at(o1318, 284, 192, 0).
object(o1319, person).
at(o1319, 5, -308, 0).
object(o1320, tree).
at(o1320, 166, 287, 0).
object(o1321, van).
at(o1321, 151, -136, 0).
object(o1322, bench).
at(o1322, 338, 396, 0).
object(o1323, rock).
at(o1323, 146, -291, 0).
object(o1324, car).
at(o1324, -303, 244, 0).
object(o1325, truck).
at(o1325, 67, -353, 0).
object(o1326, person).
at(o1326, -1, 356, 0).
object(o1327, tree).
at(o1327, -203, -391, 0).
object(o1328, van).
at(o1328, 78, -220, 0).
object(o1329, bench).
at(o1329, -134, 203, 0).
object(o1330, rock).
at(o1330, 93, -296, 0).
object(o1331, car).
at(o1331, 231, -371, 0).
object(o1332, truck).
at(o1332, -199, -389, 0).
object(o1333, person).
at(o1333, 156, 316, 0).
object(o1334, tree).
at(o1334, -143, -247, 0).
object(o1335, van).
at(o1335, 238, -177, 0).
object(o1336, bench).
at(o1336, 282, -201, 0).
object(o1337, rock).
at(o1337, -291, 95, 0).
object(o1338, car).
at(o1338, -388, -94, 0).
object(o1339, truck).
at(o1339, 376, -330, 0).
object(o1340, person).
at(o1340, -360, 192, 0).
object(o1341, tree).
at(o1341, 257, -188, 0).
object(o1342, van).
at(o1342, -291, -282, 0).
object(o1343, bench).
at(o1343, 85, 255, 0).
object(o1344, rock).
at(o1344, 288, 47, 0).
object(o1345, car).
at(o1345, 315, 305, 0).
object(o1346, truck).
at(o1346, -158, -210, 0).
object(o1347, person).
at(o1347, -248, 246, 0).
object(o1348, tree).
at(o1348, 120, -100, 0).
object(o1349, van).
at(o1349, 273, 219, 0).
object(o1350, bench).
at(o1350, 226, 357, 0).
object(o1351, rock).
at(o1351, 110, -367, 0).
object(o1352, car).
at(o1352, 66, 342, 0).
object(o1353, truck).
at(o1353, 17, 12, 0).
object(o1354, person).
at(o1354, -299, 188, 0).
object(o1355, tree).
at(o1355, -337, -63, 0).
object(o1356, van).
at(o1356, 317, -173, 0).
object(o1357, bench).
at(o1357, 345, -298, 0).
object(o1358, rock).
at(o1358, 114, 54, 0).
object(o1359, car).
at(o1359, -285, 183, 0).
object(o1360, truck).
at(o1360, -47, -192, 0).
object(o1361, person).
at(o1361, -385, 147, 0).
object(o1362, tree).
at(o1362, 285, -2, 0).
object(o1363, van).
at(o1363, 298, 365, 0).
object(o1364, bench).
at(o1364, 271, -361, 0).
object(o1365, rock).
at(o1365, -176, -41, 0).
object(o1366, car).
at(o1366, 328, -138, 0).
object(o1367, truck).
at(o1367, -309, 64, 0).
object(o1368, person).
at(o1368, -386, -361, 0).
object(o1369, tree).
at(o1369, 226, 91, 0).
object(o1370, van).
at(o1370, 98, 210, 0).
object(o1371, bench).
at(o1371, 187, 397, 0).
object(o1372, rock).
at(o1372, 83, 54, 0).
object(o1373, car).
at(o1373, -130, 70, 0).
object(o1374, truck).
at(o1374, 120, -389, 0).
object(o1375, person).
at(o1375, -365, 204, 0).
object(o1376, tree).
at(o1376, -101, -310, 0).
object(o1377, van).
at(o1377, -20, 195, 0).
object(o1378, bench).
at(o1378, 130, 217, 0).
object(o1379, rock).
at(o1379, -86, -222, 0).
object(o1380, car).
at(o1380, -42, -93, 0).
object(o1381, truck).
at(o1381, 346, -391, 0).
object(o1382, person).
at(o1382, 9, 112, 0).
object(o1383, tree).
at(o1383, -10, 335, 0).
object(o1384, van).
at(o1384, 316, -138, 0).
object(o1385, bench).
at(o1385, -378, 225, 0).
object(o1386, rock).
at(o1386, -131, 309, 0).
object(o1387, car).
at(o1387, 139, -257, 0).
object(o1388, truck).
at(o1388, -216, -60, 0).
object(o1389, person).
at(o1389, 228, -57, 0).
object(o1390, tree).
at(o1390, -78, 77, 0).
object(o1391, van).
at(o1391, 356, 24, 0).
object(o1392, bench).
at(o1392, 171, 324, 0).
object(o1393, rock).
at(o1393, -330, -233, 0).
object(o1394, car).
at(o1394, 113, -51, 0).
object(o1395, truck).
at(o1395, 39, -40, 0).
object(o1396, person).
at(o1396, -291, -268, 0).
object(o1397, tree).
at(o1397, -325, -97, 0).
object(o1398, van).
at(o1398, 280, 267, 0).
object(o1399, bench).
at(o1399, -129, -369, 0).
object(o1400, rock).
at(o1400, 154, -331, 0).
object(o1401, car).
at(o1401, 276, -35, 0).
object(o1402, truck).
at(o1402, 86, -254, 0).
object(o1403, person).
at(o1403, -78, 119, 0).
object(o1404, tree).
at(o1404, -313, 110, 0).
object(o1405, van).
at(o1405, 327, -194, 0).
object(o1406, bench).
at(o1406, -58, 357, 0).
object(o1407, rock).
at(o1407, 127, -231, 0).
object(o1408, car).
at(o1408, 236, 329, 0).
object(o1409, truck).
at(o1409, 212, -18, 0).
object(o1410, person).
at(o1410, -160, -40, 0).
object(o1411, tree).
at(o1411, -236, -345, 0).
object(o1412, van).
at(o1412, -291, 31, 0).
object(o1413, bench).
at(o1413, -307, -243, 0).
object(o1414, rock).
at(o1414, 317, 368, 0).
object(o1415, car).
at(o1415, -86, -316, 0).
object(o1416, truck).
at(o1416, -130, 230, 0).
object(o1417, person).
at(o1417, -45, 257, 0).
object(o1418, tree).
at(o1418, 149, -84, 0).
object(o1419, van).
at(o1419, -197, 349, 0).
object(o1420, bench).
at(o1420, 242, 159, 0).
object(o1421, rock).
at(o1421, 281, 130, 0).
object(o1422, car).
at(o1422, -371, -200, 0).
object(o1423, truck).
at(o1423, -284, 305, 0).
object(o1424, person).
at(o1424, -317, 24, 0).
object(o1425, tree).
at(o1425, -243, 61, 0).
object(o1426, van).
at(o1426, 56, -151, 0).
object(o1427, bench).
at(o1427, -5, -383, 0).
object(o1428, rock).
at(o1428, 345, 325, 0).
object(o1429, car).
at(o1429, 273, -160, 0).
object(o1430, truck).
at(o1430, 222, 116, 0).
object(o1431, person).
at(o1431, 78, 398, 0).
object(o1432, tree).
at(o1432, 201, -365, 0).
object(o1433, van).
at(o1433, -312, 98, 0).
object(o1434, bench).
at(o1434, -206, 32, 0).
object(o1435, rock).
at(o1435, -149, -341, 0).
object(o1436, car).
at(o1436, -316, -8, 0).
object(o1437, truck).
at(o1437, 207, 220, 0).
object(o1438, person).
at(o1438, -146, 51, 0).
object(o1439, tree).
at(o1439, -357, 150, 0).
object(o1440, van).
at(o1440, -127, -48, 0).
object(o1441, bench).
at(o1441, 288, 216, 0).
object(o1442, rock).
at(o1442, 368, -276, 0).
object(o1443, car).
at(o1443, -138, -279, 0).
object(o1444, truck).
at(o1444, 183, 54, 0).
object(o1445, person).
at(o1445, 56, 255, 0).
object(o1446, tree).
at(o1446, -204, 217, 0).
object(o1447, van).
at(o1447, -344, 218, 0).
object(o1448, bench).
at(o1448, 5, -243, 0).
object(o1449, rock).
at(o1449, -340, -134, 0).
object(o1450, car).
at(o1450, -96, -323, 0).
object(o1451, truck).
at(o1451, 333, -96, 0).
object(o1452, person).
at(o1452, -288, 127, 0).
object(o1453, tree).
at(o1453, 172, 369, 0).
object(o1454, van).
at(o1454, 194, 179, 0).
object(o1455, bench).
at(o1455, 297, -207, 0).
object(o1456, rock).
at(o1456, -221, -12, 0).
object(o1457, car).
at(o1457, 187, -125, 0).
object(o1458, truck).
at(o1458, 204, 40, 0).
object(o1459, person).
at(o1459, 312, -280, 0).
object(o1460, tree).
at(o1460, 118, 27, 0).
object(o1461, van).
at(o1461, -297, 400, 0).
object(o1462, bench).
at(o1462, 332, -113, 0).
object(o1463, rock).
at(o1463, -327, 195, 0).
object(o1464, car).
at(o1464, -394, 339, 0).
object(o1465, truck).
at(o1465, 300, -256, 0).
object(o1466, person).
at(o1466, 237, -285, 0).
object(o1467, tree).
at(o1467, -96, 309, 0).
object(o1468, van).
at(o1468, -309, -27, 0).
object(o1469, bench).
at(o1469, -137, 240, 0).
object(o1470, rock).
at(o1470, 259, 146, 0).
object(o1471, car).
at(o1471, -367, 45, 0).
object(o1472, truck).
at(o1472, -225, -192, 0).
object(o1473, person).
at(o1473, 235, -148, 0).
object(o1474, tree).
at(o1474, -90, 197, 0).
object(o1475, van).
at(o1475, -357, -93, 0).
object(o1476, bench).
at(o1476, -209, 307, 0).
object(o1477, rock).
at(o1477, -287, -355, 0).
object(o1478, car).
at(o1478, -237, 79, 0).
object(o1479, truck).
at(o1479, -362, 277, 0).
object(o1480, person).
at(o1480, -32, 364, 0).
object(o1481, tree).
at(o1481, 375, 216, 0).
object(o1482, van).
at(o1482, 32, -336, 0).
object(o1483, bench).
at(o1483, 123, -180, 0).
object(o1484, rock).
at(o1484, -143, -114, 0).
object(o1485, car).
at(o1485, -184, -8, 0).
object(o1486, truck).
at(o1486, -63, 398, 0).
object(o1487, person).
at(o1487, 82, 6, 0).
object(o1488, tree).
at(o1488, -301, 268, 0).
object(o1489, van).
at(o1489, 360, 193, 0).
object(o1490, bench).
at(o1490, 181, 180, 0).
object(o1491, rock).
at(o1491, 243, 56, 0).
object(o1492, car).
at(o1492, 221, -375, 0).
object(o1493, truck).
at(o1493, 23, -256, 0).
object(o1494, person).
at(o1494, -117, 142, 0).
object(o1495, tree).
at(o1495, 317, -213, 0).
object(o1496, van).
at(o1496, 158, 370, 0).
object(o1497, bench).
at(o1497, -399, -277, 0).
object(o1498, rock).
at(o1498, 48, -97, 0).
object(o1499, car).
at(o1499, -156, 297, 0).
object(o1500, truck).
at(o1500, 356, -12, 0).
object(o1501, person).
at(o1501, -118, -248, 0).
object(o1502, tree).
at(o1502, -70, 200, 0).
object(o1503, van).
at(o1503, 5, -30, 0).
object(o1504, bench).
at(o1504, -141, -155, 0).
object(o1505, rock).
at(o1505, 367, -292, 0).
object(o1506, car).
at(o1506, -3, -365, 0).
object(o1507, truck).
at(o1507, -371, 40, 0).
object(o1508, person).
at(o1508, 215, -277, 0).
object(o1509, tree).
at(o1509, -192, -110, 0).
object(o1510, van).
at(o1510, -71, -60, 0).
object(o1511, bench).
at(o1511, -261, 52, 0).
object(o1512, rock).
at(o1512, -194, -192, 0).
object(o1513, car).
at(o1513, -138, 231, 0).
object(o1514, truck).
at(o1514, 5, 34, 0).
object(o1515, person).
at(o1515, -376, 232, 0).
object(o1516, tree).
at(o1516, -34, 153, 0).
object(o1517, van).
at(o1517, -27, -283, 0).
object(o1518, bench).
at(o1518, 141, 355, 0).
object(o1519, rock).
at(o1519, 208, 301, 0).
object(o1520, car).
at(o1520, -60, -175, 0).
object(o1521, truck).
at(o1521, 222, 129, 0).
object(o1522, person).
at(o1522, -62, 13, 0).
object(o1523, tree).
at(o1523, 367, -126, 0).
object(o1524, van).
at(o1524, -278, -158, 0).
object(o1525, bench).
at(o1525, 236, -53, 0).
object(o1526, rock).
at(o1526, 360, 242, 0).
object(o1527, car).
at(o1527, 185, -162, 0).
object(o1528, truck).
at(o1528, -181, -270, 0).
object(o1529, person).
at(o1529, -12, 255, 0).
object(o1530, tree).
at(o1530, -188, -7, 0).
object(o1531, van).
at(o1531, 122, 319, 0).
object(o1532, bench).
at(o1532, 97, -301, 0).
object(o1533, rock).
at(o1533, 88, 54, 0).
object(o1534, car).
at(o1534, -233, 216, 0).
object(o1535, truck).
at(o1535, 283, 2, 0).
object(o1536, person).
at(o1536, 157, 328, 0).
object(o1537, tree).
at(o1537, 189, -12, 0).
object(o1538, van).
at(o1538, 118, -218, 0).
object(o1539, bench).
at(o1539, 202, -36, 0).
object(o1540, rock).
at(o1540, 155, 380, 0).
object(o1541, car).
at(o1541, -172, 222, 0).
object(o1542, truck).
at(o1542, 126, 183, 0).
object(o1543, person).
at(o1543, 275, 357, 0).
object(o1544, tree).
at(o1544, -225, 265, 0).
object(o1545, van).
at(o1545, 43, 325, 0).
object(o1546, bench).
at(o1546, -142, -301, 0).
object(o1547, rock).
at(o1547, 368, 296, 0).
object(o1548, car).
at(o1548, 184, -380, 0).
object(o1549, truck).
at(o1549, 206, -229, 0).
object(o1550, person).
at(o1550, -29, -383, 0).
object(o1551, tree).
at(o1551, -266, -369, 0).
object(o1552, van).
at(o1552, 144, -80, 0).
object(o1553, bench).
at(o1553, 7, 396, 0).
object(o1554, rock).
at(o1554, 216, 53, 0).
object(o1555, car).
at(o1555, 241, 196, 0).
object(o1556, truck).
at(o1556, 354, -334, 0).
object(o1557, person).
at(o1557, -17, 152, 0).
object(o1558, tree).
at(o1558, 253, -329, 0).
object(o1559, van).
at(o1559, -181, 350, 0).
object(o1560, bench).
at(o1560, -237, -132, 0).
object(o1561, rock).
at(o1561, 9, 148, 0).
object(o1562, car).
at(o1562, -369, -249, 0).
object(o1563, truck).
at(o1563, 364, -28, 0).
object(o1564, person).
at(o1564, -197, 294, 0).
object(o1565, tree).
at(o1565, -396, -134, 0).
object(o1566, van).
at(o1566, 371, -263, 0).
object(o1567, bench).
at(o1567, -276, -190, 0).
object(o1568, rock).
at(o1568, 132, -285, 0).
object(o1569, car).
at(o1569, 289, -306, 0).
object(o1570, truck).
at(o1570, 257, 236, 0).
object(o1571, person).
at(o1571, -240, -34, 0).
object(o1572, tree).
at(o1572, 159, -65, 0).
object(o1573, van).
at(o1573, 356, 253, 0).
object(o1574, bench).
at(o1574, -374, -77, 0).
object(o1575, rock).
at(o1575, 135, 85, 0).
object(o1576, car).
at(o1576, -374, 23, 0).
object(o1577, truck).
at(o1577, 327, -9, 0).
object(o1578, person).
at(o1578, -398, -381, 0).
object(o1579, tree).
at(o1579, 261, -286, 0).
object(o1580, van).
at(o1580, -37, 43, 0).
object(o1581, bench).
at(o1581, -285, -23, 0).
object(o1582, rock).
at(o1582, -220, 286, 0).
object(o1583, car).
at(o1583, -45, 361, 0).
object(o1584, truck).
at(o1584, 26, 25, 0).
object(o1585, person).
at(o1585, 9, -282, 0).
object(o1586, tree).
at(o1586, 241, 338, 0).
object(o1587, van).
at(o1587, 214, -203, 0).
object(o1588, bench).
at(o1588, 95, 274, 0).
object(o1589, rock).
at(o1589, -25, 281, 0).
object(o1590, car).
at(o1590, 135, 365, 0).
object(o1591, truck).
at(o1591, -370, -190, 0).
object(o1592, person).
at(o1592, -264, -136, 0).
object(o1593, tree).
at(o1593, -202, 254, 0).
object(o1594, van).
at(o1594, -209, -222, 0).
object(o1595, bench).
at(o1595, -147, -290, 0).
object(o1596, rock).
at(o1596, -190, 201, 0).
object(o1597, car).
at(o1597, -319, 101, 0).
object(o1598, truck).
at(o1598, -302, 175, 0).
object(o1599, person).
at(o1599, -234, -111, 0).
object(o1600, tree).
at(o1600, -393, -343, 0).
object(o1601, van).
at(o1601, 353, 264, 0).
object(o1602, bench).
at(o1602, 37, -92, 0).
object(o1603, rock).
at(o1603, -378, -296, 0).
object(o1604, car).
at(o1604, -400, -364, 0).
object(o1605, truck).
at(o1605, -224, 343, 0).
object(o1606, person).
at(o1606, -139, -369, 0).
object(o1607, tree).
at(o1607, -47, 60, 0).
object(o1608, van).
at(o1608, -231, 130, 0).
object(o1609, bench).
at(o1609, 288, -21, 0).
object(o1610, rock).
at(o1610, 61, -96, 0).
object(o1611, car).
at(o1611, 363, 24, 0).
object(o1612, truck).
at(o1612, -151, 373, 0).
object(o1613, person).
at(o1613, 361, 150, 0).
object(o1614, tree).
at(o1614, -251, 318, 0).
object(o1615, van).
at(o1615, -220, -164, 0).
object(o1616, bench).
at(o1616, 178, -257, 0).
object(o1617, rock).
at(o1617, -188, -251, 0).
object(o1618, car).
at(o1618, -244, -294, 0).
object(o1619, truck).
at(o1619, -1, 290, 0).
object(o1620, person).
at(o1620, 222, 111, 0).
object(o1621, tree).
at(o1621, -187, 148, 0).
object(o1622, van).
at(o1622, -317, 336, 0).
object(o1623, bench).
at(o1623, -55, -292, 0).
object(o1624, rock).
at(o1624, 68, -30, 0).
object(o1625, car).
at(o1625, 107, -360, 0).
object(o1626, truck).
at(o1626, -289, -134, 0).
object(o1627, person).
at(o1627, -351, -86, 0).
object(o1628, tree).
at(o1628, -113, 199, 0).
object(o1629, van).
at(o1629, 147, 80, 0).
object(o1630, bench).
at(o1630, -162, -326, 0).
object(o1631, rock).
at(o1631, 153, -131, 0).
object(o1632, car).
at(o1632, 254, -51, 0).
object(o1633, truck).
at(o1633, -160, 95, 0).
object(o1634, person).
at(o1634, 400, -153, 0).
object(o1635, tree).
at(o1635, -208, -193, 0).
object(o1636, van).
at(o1636, -392, -344, 0).
object(o1637, bench).
at(o1637, 49, 178, 0).
object(o1638, rock).
at(o1638, -50, 250, 0).
object(o1639, car).
at(o1639, -142, -352, 0).
object(o1640, truck).
at(o1640, 117, -61, 0).
object(o1641, person).
at(o1641, 278, -105, 0).
object(o1642, tree).
at(o1642, -229, 216, 0).
object(o1643, van).
at(o1643, -361, 282, 0).
object(o1644, bench).
at(o1644, -261, 147, 0).
object(o1645, rock).
at(o1645, -74, -60, 0).
object(o1646, car).
at(o1646, 353, 167, 0).
object(o1647, truck).
at(o1647, 113, 106, 0).
object(o1648, person).
at(o1648, 228, -242, 0).
object(o1649, tree).
at(o1649, 156, 147, 0).
object(o1650, van).
at(o1650, 326, 122, 0).
object(o1651, bench).
at(o1651, -214, 342, 0).
object(o1652, rock).
at(o1652, -227, 167, 0).
object(o1653, car).
at(o1653, -286, -68, 0).
object(o1654, truck).
at(o1654, 123, -223, 0).
object(o1655, person).
at(o1655, 251, -188, 0).
object(o1656, tree).
at(o1656, 337, 191, 0).
object(o1657, van).
at(o1657, -156, 224, 0).
object(o1658, bench).
at(o1658, -375, -243, 0).
object(o1659, rock).
at(o1659, 84, 230, 0).
object(o1660, car).
at(o1660, -278, -283, 0).
object(o1661, truck).
at(o1661, -223, 272, 0).
object(o1662, person).
at(o1662, 336, -333, 0).
object(o1663, tree).
at(o1663, 239, 333, 0).
object(o1664, van).
at(o1664, 179, -380, 0).
object(o1665, bench).
at(o1665, -184, -250, 0).
object(o1666, rock).
at(o1666, 398, -154, 0).
object(o1667, car).
at(o1667, -121, 48, 0).
object(o1668, truck).
at(o1668, 217, -2, 0).
object(o1669, person).
at(o1669, 184, -388, 0).
object(o1670, tree).
at(o1670, -217, 153, 0).
object(o1671, van).
at(o1671, -12, -201, 0).
object(o1672, bench).
at(o1672, -197, -104, 0).
object(o1673, rock).
at(o1673, -319, -278, 0).
object(o1674, car).
at(o1674, -106, 370, 0).
object(o1675, truck).
at(o1675, 4, 136, 0).
object(o1676, person).
at(o1676, 288, -389, 0).
object(o1677, tree).
at(o1677, -338, 203, 0).
object(o1678, van).
at(o1678, -381, 277, 0).
object(o1679, bench).
at(o1679, 286, -271, 0).
object(o1680, rock).
at(o1680, -162, -296, 0).
object(o1681, car).
at(o1681, 258, -59, 0).
object(o1682, truck).
at(o1682, 24, -54, 0).
object(o1683, person).
at(o1683, 315, 159, 0).
object(o1684, tree).
at(o1684, 278, 94, 0).
object(o1685, van).
at(o1685, 40, -342, 0).
object(o1686, bench).
at(o1686, -108, -262, 0).
object(o1687, rock).
at(o1687, 50, 81, 0).
object(o1688, car).
at(o1688, -169, 129, 0).
object(o1689, truck).
at(o1689, -293, 22, 0).
object(o1690, person).
at(o1690, 259, 313, 0).
object(o1691, tree).
at(o1691, 329, -370, 0).
object(o1692, van).
at(o1692, 87, -293, 0).
object(o1693, bench).
at(o1693, 198, -318, 0).
object(o1694, rock).
at(o1694, 361, 236, 0).
object(o1695, car).
at(o1695, 32, 305, 0).
object(o1696, truck).
at(o1696, -262, -98, 0).
object(o1697, person).
at(o1697, 351, 365, 0).
object(o1698, tree).
at(o1698, 68, 176, 0).
object(o1699, van).
at(o1699, 257, 305, 0).
object(o1700, bench).
at(o1700, -318, -308, 0).
object(o1701, rock).
at(o1701, -230, -373, 0).
object(o1702, car).
at(o1702, 257, 34, 0).
object(o1703, truck).
at(o1703, 399, -222, 0).
object(o1704, person).
at(o1704, -46, -107, 0).
object(o1705, tree).
at(o1705, 294, -220, 0).
object(o1706, van).
at(o1706, 276, -276, 0).
object(o1707, bench).
at(o1707, -220, -284, 0).
object(o1708, rock).
at(o1708, -291, -227, 0).
object(o1709, car).
at(o1709, 392, -150, 0).
object(o1710, truck).
at(o1710, 150, -326, 0).
object(o1711, person).
at(o1711, -20, 46, 0).
object(o1712, tree).
at(o1712, 50, 226, 0).
object(o1713, van).
at(o1713, -220, 105, 0).
object(o1714, bench).
at(o1714, 155, -285, 0).
object(o1715, rock).
at(o1715, -175, 126, 0).
object(o1716, car).
at(o1716, -144, -273, 0).
object(o1717, truck).
at(o1717, 316, -126, 0).
object(o1718, person).
at(o1718, 381, 267, 0).
object(o1719, tree).
at(o1719, -301, -108, 0).
object(o1720, van).
at(o1720, -225, 365, 0).
object(o1721, bench).
at(o1721, -385, 167, 0).
object(o1722, rock).
at(o1722, -161, 396, 0).
object(o1723, car).
at(o1723, -279, -258, 0).
object(o1724, truck).
at(o1724, 151, -57, 0).
object(o1725, person).
at(o1725, -8, 327, 0).
object(o1726, tree).
at(o1726, 68, -356, 0).
object(o1727, van).
at(o1727, -326, 315, 0).
object(o1728, bench).
at(o1728, -332, -363, 0).
object(o1729, rock).
at(o1729, 117, 176, 0).
object(o1730, car).
at(o1730, -213, -178, 0).
object(o1731, truck).
at(o1731, 21, -279, 0).
object(o1732, person).
at(o1732, 29, 315, 0).
object(o1733, tree).
at(o1733, 209, 253, 0).
object(o1734, van).
at(o1734, -60, -40, 0).
object(o1735, bench).
at(o1735, -347, -166, 0).
object(o1736, rock).
at(o1736, 396, 4, 0).
object(o1737, car).
at(o1737, -334, 256, 0).
object(o1738, truck).
at(o1738, 197, -202, 0).
object(o1739, person).
at(o1739, 344, 366, 0).
object(o1740, tree).
at(o1740, 243, -162, 0).
object(o1741, van).
at(o1741, -374, 261, 0).
object(o1742, bench).
at(o1742, -316, -357, 0).
object(o1743, rock).
at(o1743, 257, 370, 0).
object(o1744, car).
at(o1744, 227, 248, 0).
object(o1745, truck).
at(o1745, 56, -205, 0).
object(o1746, person).
at(o1746, 317, -291, 0).
object(o1747, tree).
at(o1747, 36, -394, 0).
object(o1748, van).
at(o1748, -157, -297, 0).
object(o1749, bench).
at(o1749, -287, 273, 0).
object(o1750, rock).
at(o1750, -1, 1, 0).
object(o1751, car).
at(o1751, -372, -82, 0).
object(o1752, truck).
at(o1752, 181, 185, 0).
object(o1753, person).
at(o1753, 146, -19, 0).
object(o1754, tree).
at(o1754, -207, 333, 0).
object(o1755, van).
at(o1755, 225, 80, 0).
object(o1756, bench).
at(o1756, -313, 316, 0).
object(o1757, rock).
at(o1757, 220, -2, 0).
object(o1758, car).
at(o1758, 113, 299, 0).
object(o1759, truck).
at(o1759, -299, 187, 0).
object(o1760, person).
at(o1760, -83, 283, 0).
object(o1761, tree).
at(o1761, -9, -200, 0).
object(o1762, van).
at(o1762, -299, -20, 0).
object(o1763, bench).
at(o1763, 140, 133, 0).
object(o1764, rock).
at(o1764, 257, -123, 0).
object(o1765, car).
at(o1765, 260, -316, 0).
object(o1766, truck).
at(o1766, -90, -108, 0).
object(o1767, person).
at(o1767, -103, 23, 0).
object(o1768, tree).
at(o1768, 311, 391, 0).
object(o1769, van).
at(o1769, -269, -163, 0).
object(o1770, bench).
at(o1770, 37, 294, 0).
object(o1771, rock).
at(o1771, 124, -126, 0).
object(o1772, car).
at(o1772, 233, -371, 0).
object(o1773, truck).
at(o1773, -300, 337, 0).
object(o1774, person).
at(o1774, -197, 14, 0).
object(o1775, tree).
at(o1775, -47, 299, 0).
object(o1776, van).
at(o1776, 224, 109, 0).
object(o1777, bench).
at(o1777, -302, 201, 0).
object(o1778, rock).
at(o1778, 38, 69, 0).
object(o1779, car).
at(o1779, -173, -76, 0).
object(o1780, truck).
at(o1780, 22, 135, 0).
object(o1781, person).
at(o1781, -359, -107, 0).
object(o1782, tree).
at(o1782, 319, 89, 0).
object(o1783, van).
at(o1783, 234, 190, 0).
object(o1784, bench).
at(o1784, -57, -382, 0).
object(o1785, rock).
at(o1785, 60, 116, 0).
object(o1786, car).
at(o1786, -250, 48, 0).
object(o1787, truck).
at(o1787, -376, -226, 0).
object(o1788, person).
at(o1788, 240, -15, 0).
object(o1789, tree).
at(o1789, -282, -187, 0).
object(o1790, van).
at(o1790, -93, 338, 0).
object(o1791, bench).
at(o1791, -181, -336, 0).
object(o1792, rock).
at(o1792, 86, 276, 0).
object(o1793, car).
at(o1793, -252, -288, 0).
object(o1794, truck).
at(o1794, -378, -289, 0).
object(o1795, person).
at(o1795, 217, -101, 0).
object(o1796, tree).
at(o1796, 238, 100, 0).
object(o1797, van).
at(o1797, -362, 37, 0).
object(o1798, bench).
at(o1798, -191, 385, 0).
object(o1799, rock).
at(o1799, 127, 209, 0).
object(o1800, car).
at(o1800, -245, -152, 0).
object(o1801, truck).
at(o1801, 157, -393, 0).
object(o1802, person).
at(o1802, -175, 42, 0).
object(o1803, tree).
at(o1803, 164, 242, 0).
object(o1804, van).
at(o1804, 158, 137, 0).
object(o1805, bench).
at(o1805, 220, 48, 0).
object(o1806, rock).
at(o1806, 265, 48, 0).
object(o1807, car).
at(o1807, 18, -80, 0).
object(o1808, truck).
at(o1808, 100, -365, 0).
object(o1809, person).
at(o1809, -270, 332, 0).
object(o1810, tree).
at(o1810, -228, 379, 0).
object(o1811, van).
at(o1811, -235, -185, 0).
object(o1812, bench).
at(o1812, -357, -161, 0).
object(o1813, rock).
at(o1813, 44, -341, 0).
object(o1814, car).
at(o1814, -400, -79, 0).
object(o1815, truck).
at(o1815, -317, -81, 0).
object(o1816, person).
at(o1816, 259, 238, 0).
object(o1817, tree).
at(o1817, -365, -285, 0).
object(o1818, van).
at(o1818, -115, -315, 0).
object(o1819, bench).
at(o1819, 133, -287, 0).
object(o1820, rock).
at(o1820, 250, 105, 0).
object(o1821, car).
at(o1821, -257, -123, 0).
object(o1822, truck).
at(o1822, 354, 40, 0).
object(o1823, person).
at(o1823, 163, 94, 0).
object(o1824, tree).
at(o1824, 319, 32, 0).
object(o1825, van).
at(o1825, 63, 293, 0).
object(o1826, bench).
at(o1826, 251, -382, 0).
object(o1827, rock).
at(o1827, 307, 56, 0).
object(o1828, car).
at(o1828, 126, -354, 0).
object(o1829, truck).
at(o1829, -221, 356, 0).
object(o1830, person).
at(o1830, 372, -258, 0).
object(o1831, tree).
at(o1831, 307, -273, 0).
object(o1832, van).
at(o1832, -124, 212, 0).
object(o1833, bench).
at(o1833, 50, 108, 0).
object(o1834, rock).
at(o1834, -238, 379, 0).
object(o1835, car).
at(o1835, -316, 358, 0).
object(o1836, truck).
at(o1836, 78, -34, 0).
object(o1837, person).
at(o1837, 331, -307, 0).
object(o1838, tree).
at(o1838, 327, 394, 0).
object(o1839, van).
at(o1839, -118, 319, 0).
object(o1840, bench).
at(o1840, 363, -168, 0).
object(o1841, rock).
at(o1841, -145, -315, 0).
object(o1842, car).
at(o1842, 393, 173, 0).
object(o1843, truck).
at(o1843, 351, -282, 0).
object(o1844, person).
at(o1844, -66, -385, 0).
object(o1845, tree).
at(o1845, -315, 188, 0).
object(o1846, van).
at(o1846, -224, 125, 0).
object(o1847, bench).
at(o1847, -311, 29, 0).
object(o1848, rock).
at(o1848, 89, 140, 0).
object(o1849, car).
at(o1849, -276, -326, 0).
object(o1850, truck).
at(o1850, 222, -322, 0).
object(o1851, person).
at(o1851, -284, -209, 0).
object(o1852, tree).
at(o1852, 238, 65, 0).
object(o1853, van).
at(o1853, -135, 170, 0).
object(o1854, bench).
at(o1854, -204, -322, 0).
object(o1855, rock).
at(o1855, 211, 383, 0).
object(o1856, car).
at(o1856, -337, -122, 0).
object(o1857, truck).
at(o1857, -345, -271, 0).
object(o1858, person).
at(o1858, -79, -227, 0).
object(o1859, tree).
at(o1859, -76, 179, 0).
object(o1860, van).
at(o1860, -59, -25, 0).
object(o1861, bench).
at(o1861, 255, 138, 0).
object(o1862, rock).
at(o1862, 206, 69, 0).
object(o1863, car).
at(o1863, 154, 155, 0).
object(o1864, truck).
at(o1864, -127, 113, 0).
object(o1865, person).
at(o1865, 115, -389, 0).
object(o1866, tree).
at(o1866, -184, 365, 0).
object(o1867, van).
at(o1867, 28, 326, 0).
object(o1868, bench).
at(o1868, 73, -5, 0).
object(o1869, rock).
at(o1869, 61, 275, 0).
object(o1870, car).
at(o1870, -50, 226, 0).
object(o1871, truck).
at(o1871, 242, -36, 0).
object(o1872, person).
at(o1872, -68, -247, 0).
object(o1873, tree).
at(o1873, -141, 57, 0).
object(o1874, van).
at(o1874, -400, -77, 0).
object(o1875, bench).
at(o1875, 309, -212, 0).
object(o1876, rock).
at(o1876, -24, 256, 0).
object(o1877, car).
at(o1877, 117, 344, 0).
object(o1878, truck).
at(o1878, 297, -138, 0).
object(o1879, person).
at(o1879, -333, 145, 0).
object(o1880, tree).
at(o1880, 254, -145, 0).
object(o1881, van).
at(o1881, 65, 225, 0).
object(o1882, bench).
at(o1882, -193, 126, 0).
object(o1883, rock).
at(o1883, -35, 295, 0).
object(o1884, car).
at(o1884, 94, 277, 0).
object(o1885, truck).
at(o1885, -135, 385, 0).
object(o1886, person).
at(o1886, 382, 266, 0).
object(o1887, tree).
at(o1887, -169, 302, 0).
object(o1888, van).
at(o1888, 329, -387, 0).
object(o1889, bench).
at(o1889, -142, 361, 0).
object(o1890, rock).
at(o1890, 224, -396, 0).
object(o1891, car).
at(o1891, 113, -86, 0).
object(o1892, truck).
at(o1892, 246, 22, 0).
object(o1893, person).
at(o1893, -48, -227, 0).
object(o1894, tree).
at(o1894, -155, -37, 0).
object(o1895, van).
at(o1895, -183, 179, 0).
object(o1896, bench).
at(o1896, -34, -12, 0).
object(o1897, rock).
at(o1897, 205, -118, 0).
object(o1898, car).
at(o1898, 108, -333, 0).
object(o1899, truck).
at(o1899, -306, -122, 0).
object(o1900, person).
at(o1900, 242, 384, 0).
object(o1901, tree).
at(o1901, 269, -260, 0).
object(o1902, van).
at(o1902, -294, 93, 0).
object(o1903, bench).
at(o1903, 391, -288, 0).
object(o1904, rock).
at(o1904, -317, -322, 0).
object(o1905, car).
at(o1905, 130, -201, 0).
object(o1906, truck).
at(o1906, 50, 78, 0).
object(o1907, person).
at(o1907, -157, -325, 0).
object(o1908, tree).
at(o1908, -267, -236, 0).
object(o1909, van).
at(o1909, -79, 128, 0).
object(o1910, bench).
at(o1910, -233, -68, 0).
object(o1911, rock).
at(o1911, 8, 310, 0).
object(o1912, car).
at(o1912, 124, 314, 0).
object(o1913, truck).
at(o1913, -174, -93, 0).
object(o1914, person).
at(o1914, 161, -259, 0).
object(o1915, tree).
at(o1915, -68, -87, 0).
object(o1916, van).
at(o1916, 69, -204, 0).
object(o1917, bench).
at(o1917, -237, 356, 0).
object(o1918, rock).
at(o1918, 103, 51, 0).
object(o1919, car).
at(o1919, 74, -62, 0).
object(o1920, truck).
at(o1920, 172, -299, 0).
object(o1921, person).
at(o1921, -252, 383, 0).
object(o1922, tree).
at(o1922, -75, -76, 0).
object(o1923, van).
at(o1923, 211, -138, 0).
object(o1924, bench).
at(o1924, 320, 345, 0).
object(o1925, rock).
at(o1925, -60, -80, 0).
object(o1926, car).
at(o1926, 170, -191, 0).
object(o1927, truck).
at(o1927, 303, 247, 0).
object(o1928, person).
at(o1928, 370, -323, 0).
object(o1929, tree).
at(o1929, 284, 190, 0).
object(o1930, van).
at(o1930, 244, -85, 0).
object(o1931, bench).
at(o1931, 89, 283, 0).
object(o1932, rock).
at(o1932, 48, -293, 0).
object(o1933, car).
at(o1933, 44, 305, 0).
object(o1934, truck).
at(o1934, 268, -127, 0).
object(o1935, person).
at(o1935, 321, 189, 0).
object(o1936, tree).
at(o1936, -67, 339, 0).
object(o1937, van).
at(o1937, -322, -229, 0).
object(o1938, bench).
at(o1938, -67, -73, 0).
object(o1939, rock).
at(o1939, 331, -254, 0).
object(o1940, car).
at(o1940, 305, -346, 0).
object(o1941, truck).
at(o1941, 133, -370, 0).
object(o1942, person).
at(o1942, -228, -2, 0).
object(o1943, tree).
at(o1943, -43, 20, 0).
object(o1944, van).
at(o1944, 111, -65, 0).
object(o1945, bench).
at(o1945, 36, -237, 0).
object(o1946, rock).
at(o1946, -326, 54, 0).
object(o1947, car).
at(o1947, -53, -346, 0).
object(o1948, truck).
at(o1948, -379, 244, 0).
object(o1949, person).
at(o1949, -400, -310, 0).
object(o1950, tree).
at(o1950, 16, -241, 0).
object(o1951, van).
at(o1951, 61, -128, 0).
object(o1952, bench).
at(o1952, 364, -213, 0).
object(o1953, rock).
at(o1953, -155, -30, 0).
object(o1954, car).
at(o1954, -53, 348, 0).
object(o1955, truck).
at(o1955, 346, -205, 0).
object(o1956, person).
at(o1956, -243, 148, 0).
object(o1957, tree).
at(o1957, -168, -126, 0).
object(o1958, van).
at(o1958, 388, -52, 0).
object(o1959, bench).
at(o1959, 208, 126, 0).
object(o1960, rock).
at(o1960, 37, 126, 0).
object(o1961, car).
at(o1961, 334, -104, 0).
object(o1962, truck).
at(o1962, -395, 342, 0).
object(o1963, person).
at(o1963, 175, -71, 0).
object(o1964, tree).
at(o1964, 311, 102, 0).
object(o1965, van).
at(o1965, -40, 133, 0).
object(o1966, bench).
at(o1966, 309, -322, 0).
object(o1967, rock).
at(o1967, -184, 59, 0).
object(o1968, car).
at(o1968, 388, 115, 0).
object(o1969, truck).
at(o1969, 207, -235, 0).
object(o1970, person).
at(o1970, 370, -371, 0).
object(o1971, tree).
at(o1971, 309, -39, 0).
object(o1972, van).
at(o1972, 387, -191, 0).
object(o1973, bench).
at(o1973, 50, 377, 0).
object(o1974, rock).
at(o1974, 139, -285, 0).
object(o1975, car).
at(o1975, 329, 233, 0).
object(o1976, truck).
at(o1976, -315, -196, 0).
object(o1977, person).
at(o1977, 153, -305, 0).
object(o1978, tree).
at(o1978, -310, 132, 0).
object(o1979, van).
at(o1979, 335, 76, 0).
object(o1980, bench).
at(o1980, -257, 183, 0).
object(o1981, rock).
at(o1981, 9, 333, 0).
object(o1982, car).
at(o1982, -49, -179, 0).
object(o1983, truck).
at(o1983, 35, -49, 0).
object(o1984, person).
at(o1984, -247, 296, 0).
object(o1985, tree).
at(o1985, -227, 239, 0).
object(o1986, van).
at(o1986, 161, 196, 0).
object(o1987, bench).
at(o1987, -313, -75, 0).
object(o1988, rock).
at(o1988, -157, -203, 0).
object(o1989, car).
at(o1989, 170, 245, 0).
object(o1990, truck).
at(o1990, 47, -150, 0).
object(o1991, person).
at(o1991, 226, 112, 0).
object(o1992, tree).
at(o1992, 6, 324, 0).
object(o1993, van).
at(o1993, 283, -310, 0).
object(o1994, bench).
at(o1994, 322, -101, 0).
object(o1995, rock).
at(o1995, 133, -307, 0).
object(o1996, car).
at(o1996, -385, -275, 0).
object(o1997, truck).
at(o1997, 55, -82, 0).
object(o1998, person).
at(o1998, -170, 154, 0).
object(o1999, tree).
at(o1999, 54, 246, 0).
object(o2000, van).
at(o2000, -17, 192, 0).
object(o2001, bench).
at(o2001, 108, -175, 0).
object(o2002, rock).
at(o2002, -58, -64, 0).
object(o2003, car).
at(o2003, -69, -341, 0).
object(o2004, truck).
at(o2004, -235, 330, 0).
object(o2005, person).
at(o2005, 206, 157, 0).
object(o2006, tree).
at(o2006, 108, 383, 0).
object(o2007, van).
at(o2007, -16, -232, 0).
object(o2008, bench).
at(o2008, 32, -325, 0).
object(o2009, rock).
at(o2009, 354, -207, 0).
object(o2010, car).
at(o2010, 35, -288, 0).
object(o2011, truck).
at(o2011, -328, -141, 0).
object(o2012, person).
at(o2012, -181, -335, 0).
object(o2013, tree).
at(o2013, 29, 211, 0).
object(o2014, van).
at(o2014, 104, 256, 0).
object(o2015, bench).
at(o2015, 153, -4, 0).
object(o2016, rock).
at(o2016, 34, 103, 0).
object(o2017, car).
at(o2017, 364, -200, 0).
object(o2018, truck).
at(o2018, -330, 184, 0).
object(o2019, person).
at(o2019, 271, -206, 0).
object(o2020, tree).
at(o2020, -185, 166, 0).
object(o2021, van).
at(o2021, 339, 170, 0).
object(o2022, bench).
at(o2022, -111, -75, 0).
object(o2023, rock).
at(o2023, -372, 60, 0).
object(o2024, car).
at(o2024, -131, -164, 0).
object(o2025, truck).
at(o2025, 359, 118, 0).
object(o2026, person).
at(o2026, -394, 24, 0).
object(o2027, tree).
at(o2027, 43, 236, 0).
object(o2028, van).
at(o2028, -175, -395, 0).
object(o2029, bench).
at(o2029, -31, -226, 0).
object(o2030, rock).
at(o2030, 225, 391, 0).
object(o2031, car).
at(o2031, 357, -311, 0).
object(o2032, truck).
at(o2032, 93, 37, 0).
object(o2033, person).
at(o2033, 205, -107, 0).
object(o2034, tree).
at(o2034, -387, 223, 0).
object(o2035, van).
at(o2035, 164, 358, 0).
object(o2036, bench).
at(o2036, -155, -264, 0).
object(o2037, rock).
at(o2037, -271, -216, 0).
object(o2038, car).
at(o2038, 320, -52, 0).
object(o2039, truck).
at(o2039, -127, -258, 0).
object(o2040, person).
at(o2040, 374, 98, 0).
object(o2041, tree).
at(o2041, 168, -274, 0).
object(o2042, van).
at(o2042, -306, 372, 0).
object(o2043, bench).
at(o2043, -49, 311, 0).
object(o2044, rock).
at(o2044, -60, 181, 0).
object(o2045, car).
at(o2045, 268, 240, 0).
object(o2046, truck).
at(o2046, 259, 250, 0).
object(o2047, person).
at(o2047, -150, 328, 0).
object(o2048, tree).
at(o2048, 111, 146, 0).
object(o2049, van).
at(o2049, 194, -108, 0).
object(o2050, bench).
at(o2050, 72, 73, 0).
object(o2051, rock).
at(o2051, 356, -374, 0).
object(o2052, car).
at(o2052, 310, 297, 0).
object(o2053, truck).
at(o2053, -208, 296, 0).
object(o2054, person).
at(o2054, -286, -87, 0).
object(o2055, tree).
at(o2055, 343, -96, 0).
object(o2056, van).
at(o2056, -311, -35, 0).
object(o2057, bench).
at(o2057, -333, -339, 0).
object(o2058, rock).
at(o2058, -235, 357, 0).
object(o2059, car).
at(o2059, 388, -116, 0).
object(o2060, truck).
at(o2060, -72, 216, 0).
object(o2061, person).
at(o2061, 110, 100, 0).
object(o2062, tree).
at(o2062, 378, 211, 0).
object(o2063, van).
at(o2063, 19, -110, 0).
object(o2064, bench).
at(o2064, 334, 61, 0).
object(o2065, rock).
at(o2065, 398, 250, 0).
object(o2066, car).
at(o2066, 43, -21, 0).
object(o2067, truck).
at(o2067, -375, 282, 0).
object(o2068, person).
at(o2068, 265, 184, 0).
object(o2069, tree).
at(o2069, -292, -38, 0).
object(o2070, van).
at(o2070, -123, -193, 0).
object(o2071, bench).
at(o2071, -251, -97, 0).
object(o2072, rock).
at(o2072, 124, -307, 0).
object(o2073, car).
at(o2073, -286, 382, 0).
object(o2074, truck).
at(o2074, 205, 229, 0).
object(o2075, person).
at(o2075, -260, 112, 0).
object(o2076, tree).
at(o2076, 319, -272, 0).
object(o2077, van).
at(o2077, 270, -367, 0).
object(o2078, bench).
at(o2078, -118, 351, 0).
object(o2079, rock).
at(o2079, -145, 85, 0).
object(o2080, car).
at(o2080, -104, 386, 0).
object(o2081, truck).
at(o2081, 232, 222, 0).
object(o2082, person).
at(o2082, -209, -201, 0).
object(o2083, tree).
at(o2083, 356, -291, 0).
object(o2084, van).
at(o2084, 316, 29, 0).
object(o2085, bench).
at(o2085, 366, 352, 0).
object(o2086, rock).
at(o2086, 62, 63, 0).
object(o2087, car).
at(o2087, -160, 220, 0).
object(o2088, truck).
at(o2088, -12, -229, 0).
object(o2089, person).
at(o2089, 203, 277, 0).
object(o2090, tree).
at(o2090, 203, 294, 0).
object(o2091, van).
at(o2091, -264, 235, 0).
object(o2092, bench).
at(o2092, -106, -21, 0).
object(o2093, rock).
at(o2093, 221, 363, 0).
object(o2094, car).
at(o2094, 30, 244, 0).
object(o2095, truck).
at(o2095, 361, -221, 0).
object(o2096, person).
at(o2096, 67, -108, 0).
object(o2097, tree).
at(o2097, -82, 273, 0).
object(o2098, van).
at(o2098, -80, 59, 0).
object(o2099, bench).
at(o2099, 300, 101, 0).
object(o2100, rock).
at(o2100, -14, 342, 0).
object(o2101, car).
at(o2101, -188, 179, 0).
object(o2102, truck).
at(o2102, -103, 194, 0).
object(o2103, person).
at(o2103, 159, 40, 0).
object(o2104, tree).
at(o2104, -279, 215, 0).
object(o2105, van).
at(o2105, -328, 80, 0).
object(o2106, bench).
at(o2106, -399, -373, 0).
object(o2107, rock).
at(o2107, -313, -323, 0).
object(o2108, car).
at(o2108, 211, 19, 0).
object(o2109, truck).
at(o2109, 364, -361, 0).
object(o2110, person).
at(o2110, 212, -51, 0).
object(o2111, tree).
at(o2111, -143, 201, 0).
object(o2112, van).
at(o2112, 225, -232, 0).
object(o2113, bench).
at(o2113, -236, -17, 0).
object(o2114, rock).
at(o2114, -264, -150, 0).
object(o2115, car).
at(o2115, 331, 117, 0).
object(o2116, truck).
at(o2116, 30, -287, 0).
object(o2117, person).
at(o2117, 203, 260, 0).
object(o2118, tree).
at(o2118, 373, 315, 0).
object(o2119, van).
at(o2119, 243, -387, 0).
object(o2120, bench).
at(o2120, -206, -299, 0).
object(o2121, rock).
at(o2121, 102, 103, 0).
object(o2122, car).
at(o2122, -221, 26, 0).
object(o2123, truck).
at(o2123, 353, -141, 0).
object(o2124, person).
at(o2124, -320, 90, 0).
object(o2125, tree).
at(o2125, 57, 329, 0).
object(o2126, van).
at(o2126, 325, 12, 0).
object(o2127, bench).
at(o2127, -331, 361, 0).
object(o2128, rock).
at(o2128, -134, -90, 0).
object(o2129, car).
at(o2129, 228, -361, 0).
object(o2130, truck).
at(o2130, 5, 164, 0).
object(o2131, person).
at(o2131, 314, 140, 0).
object(o2132, tree).
at(o2132, -146, -121, 0).
object(o2133, van).
at(o2133, -67, 228, 0).
object(o2134, bench).
at(o2134, -157, -13, 0).
object(o2135, rock).
at(o2135, -396, -397, 0).
object(o2136, car).
at(o2136, 274, 350, 0).
object(o2137, truck).
at(o2137, 127, -67, 0).
object(o2138, person).
at(o2138, -77, 26, 0).
object(o2139, tree).
at(o2139, -388, 247, 0).
object(o2140, van).
at(o2140, 324, 139, 0).
object(o2141, bench).
at(o2141, 344, -83, 0).
object(o2142, rock).
at(o2142, -89, -49, 0).
object(o2143, car).
at(o2143, -374, -196, 0).
object(o2144, truck).
at(o2144, -242, 15, 0).
object(o2145, person).
at(o2145, -377, -298, 0).
object(o2146, tree).
at(o2146, 340, 377, 0).
object(o2147, van).
at(o2147, 389, -26, 0).
object(o2148, bench).
at(o2148, -69, 101, 0).
object(o2149, rock).
at(o2149, -164, -192, 0).
object(o2150, car).
at(o2150, -101, 139, 0).
object(o2151, truck).
at(o2151, -205, -394, 0).
object(o2152, person).
at(o2152, 90, 130, 0).
object(o2153, tree).
at(o2153, 19, 125, 0).
object(o2154, van).
at(o2154, -357, -359, 0).
object(o2155, bench).
at(o2155, -39, 76, 0).
object(o2156, rock).
at(o2156, -293, 48, 0).
object(o2157, car).
at(o2157, 197, 270, 0).
object(o2158, truck).
at(o2158, 74, -14, 0).
object(o2159, person).
at(o2159, 65, 16, 0).
object(o2160, tree).
at(o2160, -242, 154, 0).
object(o2161, van).
at(o2161, -91, -144, 0).
object(o2162, bench).
at(o2162, 158, 362, 0).
object(o2163, rock).
at(o2163, -355, -263, 0).
object(o2164, car).
at(o2164, 114, 361, 0).
object(o2165, truck).
at(o2165, -387, -270, 0).
object(o2166, person).
at(o2166, 245, -309, 0).
object(o2167, tree).
at(o2167, -3, -283, 0).
object(o2168, van).
at(o2168, -7, 118, 0).
object(o2169, bench).
at(o2169, -179, -230, 0).
object(o2170, rock).
at(o2170, -73, 375, 0).
object(o2171, car).
at(o2171, 133, 0, 0).
object(o2172, truck).
at(o2172, 163, 169, 0).
object(o2173, person).
at(o2173, -44, 344, 0).
object(o2174, tree).
at(o2174, 216, 10, 0).
object(o2175, van).
at(o2175, -21, 141, 0).
object(o2176, bench).
at(o2176, -350, 323, 0).
object(o2177, rock).
at(o2177, -84, -285, 0).
object(o2178, car).
at(o2178, -326, -339, 0).
object(o2179, truck).
at(o2179, 109, 93, 0).
object(o2180, person).
at(o2180, -67, -184, 0).
object(o2181, tree).
at(o2181, -89, -31, 0).
object(o2182, van).
at(o2182, -390, -300, 0).
object(o2183, bench).
at(o2183, 154, -81, 0).
object(o2184, rock).
at(o2184, 279, 347, 0).
object(o2185, car).
at(o2185, 66, 121, 0).
object(o2186, truck).
at(o2186, 319, -87, 0).
object(o2187, person).
at(o2187, 47, 318, 0).
object(o2188, tree).
at(o2188, -252, -284, 0).
object(o2189, van).
at(o2189, -66, 60, 0).
object(o2190, bench).
at(o2190, -389, -361, 0).
object(o2191, rock).
at(o2191, -178, -177, 0).
object(o2192, car).
at(o2192, -358, 254, 0).
object(o2193, truck).
at(o2193, -231, 293, 0).
object(o2194, person).
at(o2194, -232, 291, 0).
object(o2195, tree).
at(o2195, 180, -257, 0).
object(o2196, van).
at(o2196, -378, 309, 0).
object(o2197, bench).
at(o2197, -351, -336, 0).
object(o2198, rock).
at(o2198, 179, 363, 0).
object(o2199, car).
at(o2199, -286, 55, 0).
object(o2200, truck).
at(o2200, -380, -23, 0).
object(o2201, person).
at(o2201, 87, -92, 0).
object(o2202, tree).
at(o2202, 327, -201, 0).
object(o2203, van).
at(o2203, 7, -270, 0).
object(o2204, bench).
at(o2204, -230, -111, 0).
object(o2205, rock).
at(o2205, -368, -221, 0).
object(o2206, car).
at(o2206, -350, 32, 0).
object(o2207, truck).
at(o2207, 121, 342, 0).
object(o2208, person).
at(o2208, -318, 188, 0).
object(o2209, tree).
at(o2209, 209, 21, 0).
object(o2210, van).
at(o2210, -140, 152, 0).
object(o2211, bench).
at(o2211, 128, 310, 0).
object(o2212, rock).
at(o2212, 249, -288, 0).
object(o2213, car).
at(o2213, -222, 160, 0).
object(o2214, truck).
at(o2214, 67, -365, 0).
object(o2215, person).
at(o2215, 106, -381, 0).
object(o2216, tree).
at(o2216, 100, -123, 0).
object(o2217, van).
at(o2217, 120, 220, 0).
object(o2218, bench).
at(o2218, -53, -80, 0).
object(o2219, rock).
at(o2219, -47, -243, 0).
object(o2220, car).
at(o2220, 369, 156, 0).
object(o2221, truck).
at(o2221, -113, 86, 0).
object(o2222, person).
at(o2222, 303, 334, 0).
object(o2223, tree).
at(o2223, -62, -25, 0).
object(o2224, van).
at(o2224, -109, 42, 0).
object(o2225, bench).
at(o2225, -200, 229, 0).
object(o2226, rock).
at(o2226, -383, -146, 0).
object(o2227, car).
at(o2227, -320, 145, 0).
object(o2228, truck).
at(o2228, -332, 246, 0).
object(o2229, person).
at(o2229, -271, -11, 0).
object(o2230, tree).
at(o2230, -347, -356, 0).
object(o2231, van).
at(o2231, 160, -384, 0).
object(o2232, bench).
at(o2232, 325, -130, 0).
object(o2233, rock).
at(o2233, -109, -377, 0).
object(o2234, car).
at(o2234, -187, 223, 0).
object(o2235, truck).
at(o2235, 389, -230, 0).
object(o2236, person).
at(o2236, -316, 198, 0).
object(o2237, tree).
at(o2237, 121, -211, 0).
object(o2238, van).
at(o2238, -79, -196, 0).
object(o2239, bench).
at(o2239, -371, -351, 0).
object(o2240, rock).
at(o2240, 248, -314, 0).
object(o2241, car).
at(o2241, -51, 312, 0).
object(o2242, truck).
at(o2242, -240, 31, 0).
object(o2243, person).
at(o2243, -242, -32, 0).
object(o2244, tree).
at(o2244, -306, 221, 0).
object(o2245, van).
at(o2245, 298, 395, 0).
object(o2246, bench).
at(o2246, -83, -306, 0).
object(o2247, rock).
at(o2247, 260, -205, 0).
object(o2248, car).
at(o2248, -259, -150, 0).
object(o2249, truck).
at(o2249, -76, 202, 0).
object(o2250, person).
at(o2250, -138, -209, 0).
object(o2251, tree).
at(o2251, -279, 266, 0).
object(o2252, van).
at(o2252, 196, 113, 0).
object(o2253, bench).
at(o2253, -310, -166, 0).
object(o2254, rock).
at(o2254, -55, -153, 0).
object(o2255, car).
at(o2255, 286, -357, 0).
object(o2256, truck).
at(o2256, -157, -266, 0).
object(o2257, person).
at(o2257, -286, 6, 0).
object(o2258, tree).
at(o2258, 141, -378, 0).
object(o2259, van).
at(o2259, -341, -57, 0).
object(o2260, bench).
at(o2260, -283, 40, 0).
object(o2261, rock).
at(o2261, -94, 322, 0).
object(o2262, car).
at(o2262, -19, 4, 0).
object(o2263, truck).
at(o2263, -366, 357, 0).
object(o2264, person).
at(o2264, -313, 12, 0).
object(o2265, tree).
at(o2265, 136, -172, 0).
object(o2266, van).
at(o2266, 150, 317, 0).
object(o2267, bench).
at(o2267, 148, 391, 0).
object(o2268, rock).
at(o2268, 364, -357, 0).
object(o2269, car).
at(o2269, -271, 387, 0).
object(o2270, truck).
at(o2270, 212, 92, 0).
object(o2271, person).
at(o2271, -358, 367, 0).
object(o2272, tree).
at(o2272, -318, -398, 0).
object(o2273, van).
at(o2273, -393, 166, 0).
object(o2274, bench).
at(o2274, -349, 212, 0).
object(o2275, rock).
at(o2275, 163, -297, 0).
object(o2276, car).
at(o2276, 207, -392, 0).
object(o2277, truck).
at(o2277, 18, -258, 0).
object(o2278, person).
at(o2278, 199, -70, 0).
object(o2279, tree).
at(o2279, -130, -181, 0).
object(o2280, van).
at(o2280, -185, 71, 0).
object(o2281, bench).
at(o2281, 132, -299, 0).
object(o2282, rock).
at(o2282, -337, -158, 0).
object(o2283, car).
at(o2283, 357, -258, 0).
object(o2284, truck).
at(o2284, 51, 282, 0).
object(o2285, person).
at(o2285, 167, 293, 0).
object(o2286, tree).
at(o2286, -21, 38, 0).
object(o2287, van).
at(o2287, -243, -244, 0).
object(o2288, bench).
at(o2288, -380, 329, 0).
object(o2289, rock).
at(o2289, -1, 216, 0).
object(o2290, car).
at(o2290, 223, -339, 0).
object(o2291, truck).
at(o2291, 54, 252, 0).
object(o2292, person).
at(o2292, -219, -51, 0).
object(o2293, tree).
at(o2293, -192, -242, 0).
object(o2294, van).
at(o2294, -360, -228, 0).
object(o2295, bench).
at(o2295, 140, 50, 0).
object(o2296, rock).
at(o2296, 15, 47, 0).
object(o2297, car).
at(o2297, -269, 196, 0).
object(o2298, truck).
at(o2298, 91, -175, 0).
object(o2299, person).
at(o2299, 355, 339, 0).
object(o2300, tree).
at(o2300, 261, -111, 0).
object(o2301, van).
at(o2301, -383, 71, 0).
object(o2302, bench).
at(o2302, 392, 71, 0).
object(o2303, rock).
at(o2303, 386, -61, 0).
object(o2304, car).
at(o2304, -198, 150, 0).
object(o2305, truck).
at(o2305, -232, 338, 0).
object(o2306, person).
at(o2306, -236, -8, 0).
object(o2307, tree).
at(o2307, -123, -52, 0).
object(o2308, van).
at(o2308, -72, 377, 0).
object(o2309, bench).
at(o2309, 78, 83, 0).
object(o2310, rock).
at(o2310, -329, 35, 0).
object(o2311, car).
at(o2311, -366, -83, 0).
object(o2312, truck).
at(o2312, 133, -141, 0).
object(o2313, person).
at(o2313, -133, -311, 0).
object(o2314, tree).
at(o2314, 246, 284, 0).
object(o2315, van).
at(o2315, -112, -257, 0).
object(o2316, bench).
at(o2316, 171, 197, 0).
object(o2317, rock).
at(o2317, -194, 250, 0).
object(o2318, car).
at(o2318, 343, 354, 0).
object(o2319, truck).
at(o2319, 171, 347, 0).
object(o2320, person).
at(o2320, 67, -179, 0).
object(o2321, tree).
at(o2321, 121, 74, 0).
object(o2322, van).
at(o2322, 360, -334, 0).
object(o2323, bench).
at(o2323, 377, -155, 0).
object(o2324, rock).
at(o2324, 361, -195, 0).
object(o2325, car).
at(o2325, -161, 398, 0).
object(o2326, truck).
at(o2326, 344, -223, 0).
object(o2327, person).
at(o2327, -109, -168, 0).
object(o2328, tree).
at(o2328, -86, 99, 0).
object(o2329, van).
at(o2329, 315, -78, 0).
object(o2330, bench).
at(o2330, -248, -105, 0).
object(o2331, rock).
at(o2331, -296, 155, 0).
object(o2332, car).
at(o2332, -261, -391, 0).
object(o2333, truck).
at(o2333, -277, -55, 0).
object(o2334, person).
at(o2334, -184, 180, 0).
object(o2335, tree).
at(o2335, -131, -37, 0).
object(o2336, van).
at(o2336, 306, -287, 0).
object(o2337, bench).
at(o2337, 186, -189, 0).
object(o2338, rock).
at(o2338, 140, 187, 0).
object(o2339, car).
at(o2339, -177, -11, 0).
object(o2340, truck).
at(o2340, -143, 273, 0).
object(o2341, person).
at(o2341, 18, -150, 0).
object(o2342, tree).
at(o2342, 17, -388, 0).
object(o2343, van).
at(o2343, 185, 318, 0).
object(o2344, bench).
at(o2344, -334, 1, 0).
object(o2345, rock).
at(o2345, 254, 296, 0).
object(o2346, car).
at(o2346, -295, 51, 0).
object(o2347, truck).
at(o2347, 118, 284, 0).
object(o2348, person).
at(o2348, 148, 28, 0).
object(o2349, tree).
at(o2349, 55, -191, 0).
object(o2350, van).
at(o2350, -197, -70, 0).
object(o2351, bench).
at(o2351, 269, 85, 0).
object(o2352, rock).
at(o2352, -260, 356, 0).
object(o2353, car).
at(o2353, -103, -150, 0).
object(o2354, truck).
at(o2354, 214, -380, 0).
object(o2355, person).
at(o2355, 106, -170, 0).
object(o2356, tree).
at(o2356, 373, 210, 0).
object(o2357, van).
at(o2357, 284, 103, 0).
object(o2358, bench).
at(o2358, -252, 133, 0).
object(o2359, rock).
at(o2359, -256, 248, 0).
object(o2360, car).
at(o2360, -96, 153, 0).
object(o2361, truck).
at(o2361, -134, 149, 0).
object(o2362, person).
at(o2362, -41, -126, 0).
object(o2363, tree).
at(o2363, 367, 39, 0).
object(o2364, van).
at(o2364, -27, 292, 0).
object(o2365, bench).
at(o2365, 362, 269, 0).
object(o2366, rock).
at(o2366, 211, -394, 0).
object(o2367, car).
at(o2367, 203, 161, 0).
object(o2368, truck).
at(o2368, -18, -274, 0).
object(o2369, person).
at(o2369, 159, -370, 0).
object(o2370, tree).
at(o2370, -196, -191, 0).
object(o2371, van).
at(o2371, -385, -41, 0).
object(o2372, bench).
at(o2372, 330, 132, 0).
object(o2373, rock).
at(o2373, -101, 68, 0).
object(o2374, car).
at(o2374, 49, -40, 0).
object(o2375, truck).
at(o2375, 374, -65, 0).
object(o2376, person).
at(o2376, 79, 179, 0).
object(o2377, tree).
at(o2377, -388, 70, 0).
object(o2378, van).
at(o2378, 112, 394, 0).
object(o2379, bench).
at(o2379, 304, -269, 0).
object(o2380, rock).
at(o2380, -32, 42, 0).
object(o2381, car).
at(o2381, 178, 244, 0).
object(o2382, truck).
at(o2382, 75, -155, 0).
object(o2383, person).
at(o2383, 337, -212, 0).
object(o2384, tree).
at(o2384, 268, 388, 0).
object(o2385, van).
at(o2385, -110, -174, 0).
object(o2386, bench).
at(o2386, 2, -342, 0).
object(o2387, rock).
at(o2387, -359, -144, 0).
object(o2388, car).
at(o2388, 100, -74, 0).
object(o2389, truck).
at(o2389, -130, 231, 0).
object(o2390, person).
at(o2390, 248, -288, 0).
object(o2391, tree).
at(o2391, -276, 66, 0).
object(o2392, van).
at(o2392, -87, 388, 0).
object(o2393, bench).
at(o2393, 155, 0, 0).
object(o2394, rock).
at(o2394, 145, 378, 0).
object(o2395, car).
at(o2395, 200, -286, 0).
object(o2396, truck).
at(o2396, -223, -284, 0).
object(o2397, person).
at(o2397, -134, 45, 0).
object(o2398, tree).
at(o2398, 388, 103, 0).
object(o2399, van).
at(o2399, -228, 149, 0).
object(o2400, bench).
at(o2400, -313, 251, 0).
object(o2401, rock).
at(o2401, -126, -13, 0).
object(o2402, car).
at(o2402, 12, 26, 0).
object(o2403, truck).
at(o2403, 122, 208, 0).
object(o2404, person).
at(o2404, -338, -12, 0).
object(o2405, tree).
at(o2405, -357, -345, 0).
object(o2406, van).
at(o2406, -378, -374, 0).
object(o2407, bench).
at(o2407, 78, -8, 0).
object(o2408, rock).
at(o2408, -290, -81, 0).
object(o2409, car).
at(o2409, 392, -66, 0).
object(o2410, truck).
at(o2410, -399, 189, 0).
object(o2411, person).
at(o2411, -202, -261, 0).
object(o2412, tree).
at(o2412, 360, -193, 0).
object(o2413, van).
at(o2413, 360, 359, 0).
object(o2414, bench).
at(o2414, 126, 319, 0).
object(o2415, rock).
at(o2415, 224, -196, 0).
object(o2416, car).
at(o2416, 209, -135, 0).
object(o2417, truck).
at(o2417, -244, -41, 0).
object(o2418, person).
at(o2418, 390, 236, 0).
object(o2419, tree).
at(o2419, -95, -161, 0).
object(o2420, van).
at(o2420, 300, 68, 0).
object(o2421, bench).
at(o2421, 89, 242, 0).
object(o2422, rock).
at(o2422, -231, -110, 0).
object(o2423, car).
at(o2423, 185, 202, 0).
object(o2424, truck).
at(o2424, -149, 56, 0).
object(o2425, person).
at(o2425, 3, -343, 0).
object(o2426, tree).
at(o2426, -381, -28, 0).
object(o2427, van).
at(o2427, -1, 11, 0).
object(o2428, bench).
at(o2428, -17, -284, 0).
object(o2429, rock).
at(o2429, 392, 158, 0).
object(o2430, car).
at(o2430, -147, 383, 0).
object(o2431, truck).
at(o2431, 298, -30, 0).
object(o2432, person).
at(o2432, 335, 246, 0).
object(o2433, tree).
at(o2433, -147, 219, 0).
object(o2434, van).
at(o2434, 209, -370, 0).
object(o2435, bench).
at(o2435, 339, 207, 0).
object(o2436, rock).
at(o2436, 154, 158, 0).
object(o2437, car).
at(o2437, -97, -141, 0).
object(o2438, truck).
at(o2438, 291, -129, 0).
object(o2439, person).
at(o2439, -329, -72, 0).
object(o2440, tree).
at(o2440, -174, 112, 0).
object(o2441, van).
at(o2441, 248, 27, 0).
object(o2442, bench).
at(o2442, -136, -189, 0).
object(o2443, rock).
at(o2443, -342, 229, 0).
object(o2444, car).
at(o2444, 24, -35, 0).
object(o2445, truck).
at(o2445, 199, -234, 0).
object(o2446, person).
at(o2446, -227, -209, 0).
object(o2447, tree).
at(o2447, 325, -165, 0).
object(o2448, van).
at(o2448, -199, -398, 0).
object(o2449, bench).
at(o2449, -174, 316, 0).
object(o2450, rock).
at(o2450, 229, 317, 0).
object(o2451, car).
at(o2451, 198, -223, 0).
object(o2452, truck).
at(o2452, 38, 139, 0).
object(o2453, person).
at(o2453, 258, 340, 0).
object(o2454, tree).
at(o2454, -236, 300, 0).
object(o2455, van).
at(o2455, 374, -385, 0).
object(o2456, bench).
at(o2456, -311, -32, 0).
object(o2457, rock).
at(o2457, -268, -21, 0).
object(o2458, car).
at(o2458, 342, 144, 0).
object(o2459, truck).
at(o2459, 57, -350, 0).
object(o2460, person).
at(o2460, 325, -338, 0).
object(o2461, tree).
at(o2461, 344, -257, 0).
object(o2462, van).
at(o2462, 390, 71, 0).
object(o2463, bench).
at(o2463, 329, -296, 0).
object(o2464, rock).
at(o2464, 35, 39, 0).
object(o2465, car).
at(o2465, 36, 286, 0).
object(o2466, truck).
at(o2466, -71, 93, 0).
object(o2467, person).
at(o2467, -251, -49, 0).
object(o2468, tree).
at(o2468, -279, -47, 0).
object(o2469, van).
at(o2469, 200, 208, 0).
object(o2470, bench).
at(o2470, 372, -206, 0).
object(o2471, rock).
at(o2471, 270, -103, 0).
object(o2472, car).
at(o2472, 319, -295, 0).
object(o2473, truck).
at(o2473, -98, 265, 0).
object(o2474, person).
at(o2474, -339, 88, 0).
object(o2475, tree).
at(o2475, -199, 89, 0).
object(o2476, van).
at(o2476, -54, -35, 0).
object(o2477, bench).
at(o2477, 236, -25, 0).
object(o2478, rock).
at(o2478, 118, 194, 0).
object(o2479, car).
at(o2479, 2, -238, 0).
object(o2480, truck).
at(o2480, -166, 90, 0).
object(o2481, person).
at(o2481, 227, -250, 0).
object(o2482, tree).
at(o2482, 255, 122, 0).
object(o2483, van).
at(o2483, -130, 108, 0).
object(o2484, bench).
at(o2484, 355, 20, 0).
object(o2485, rock).
at(o2485, -78, -120, 0).
object(o2486, car).
at(o2486, 98, -160, 0).
object(o2487, truck).
at(o2487, 139, -25, 0).
object(o2488, person).
at(o2488, 116, 30, 0).
object(o2489, tree).
at(o2489, 299, -35, 0).
object(o2490, van).
at(o2490, 109, 173, 0).
object(o2491, bench).
at(o2491, 399, -371, 0).
object(o2492, rock).
at(o2492, -354, -160, 0).
object(o2493, car).
at(o2493, -147, 114, 0).
object(o2494, truck).
at(o2494, 364, 84, 0).
object(o2495, person).
at(o2495, -172, 68, 0).
object(o2496, tree).
at(o2496, 68, 252, 0).
object(o2497, van).
at(o2497, 205, -204, 0).
object(o2498, bench).
at(o2498, -307, -114, 0).
object(o2499, rock).
at(o2499, 244, -149, 0).
object(o2500, car).
at(o2500, 333, 46, 0).
object(o2501, truck).
at(o2501, 180, -78, 0).
object(o2502, person).
at(o2502, 9, -94, 0).
object(o2503, tree).
at(o2503, -350, 111, 0).
object(o2504, van).
at(o2504, 233, -77, 0).
object(o2505, bench).
at(o2505, -217, -301, 0).
object(o2506, rock).
at(o2506, 190, 249, 0).
object(o2507, car).
at(o2507, -330, 216, 0).
object(o2508, truck).
at(o2508, -324, 184, 0).
object(o2509, person).
at(o2509, -164, -354, 0).
object(o2510, tree).
at(o2510, 10, 219, 0).
object(o2511, van).
at(o2511, -293, -298, 0).
object(o2512, bench).
at(o2512, 178, -193, 0).
object(o2513, rock).
at(o2513, 284, 270, 0).
object(o2514, car).
at(o2514, -38, -156, 0).
object(o2515, truck).
at(o2515, -12, -116, 0).
object(o2516, person).
at(o2516, -134, -349, 0).
object(o2517, tree).
at(o2517, 382, 318, 0).
object(o2518, van).
at(o2518, 362, 153, 0).
object(o2519, bench).
at(o2519, 100, 122, 0).
object(o2520, rock).
at(o2520, 255, -100, 0).
object(o2521, car).
at(o2521, 256, 111, 0).
object(o2522, truck).
at(o2522, -361, 178, 0).
object(o2523, person).
at(o2523, 356, -85, 0).
object(o2524, tree).
at(o2524, -375, 198, 0).
object(o2525, van).
at(o2525, -328, 339, 0).
object(o2526, bench).
at(o2526, -190, -278, 0).
object(o2527, rock).
at(o2527, 62, 110, 0).
object(o2528, car).
at(o2528, 117, -373, 0).
object(o2529, truck).
at(o2529, 390, -61, 0).
object(o2530, person).
at(o2530, -182, 314, 0).
object(o2531, tree).
at(o2531, -5, -224, 0).
object(o2532, van).
at(o2532, 383, -390, 0).
object(o2533, bench).
at(o2533, -66, 313, 0).
object(o2534, rock).
at(o2534, 196, -303, 0).
object(o2535, car).
at(o2535, -208, -83, 0).
object(o2536, truck).
at(o2536, 207, 304, 0).
object(o2537, person).
at(o2537, 381, -388, 0).
object(o2538, tree).
at(o2538, 252, 172, 0).
object(o2539, van).
at(o2539, 102, 27, 0).
object(o2540, bench).
at(o2540, -167, -118, 0).
object(o2541, rock).
at(o2541, -90, 177, 0).
object(o2542, car).
at(o2542, 66, -91, 0).
object(o2543, truck).
at(o2543, 318, 254, 0).
object(o2544, person).
at(o2544, -146, -262, 0).
object(o2545, tree).
at(o2545, 238, -185, 0).
object(o2546, van).
at(o2546, 302, 335, 0).
object(o2547, bench).
at(o2547, -49, 29, 0).
object(o2548, rock).
at(o2548, -258, 285, 0).
object(o2549, car).
at(o2549, 2, -219, 0).
object(o2550, truck).
at(o2550, -108, -2, 0).
object(o2551, person).
at(o2551, -311, -344, 0).
object(o2552, tree).
at(o2552, 387, -32, 0).
object(o2553, van).
at(o2553, 265, 210, 0).
object(o2554, bench).
at(o2554, 354, 368, 0).
object(o2555, rock).
at(o2555, 55, 113, 0).
object(o2556, car).
at(o2556, 291, 358, 0).
object(o2557, truck).
at(o2557, 395, 394, 0).
object(o2558, person).
at(o2558, -36, 27, 0).
object(o2559, tree).
at(o2559, 382, 167, 0).
object(o2560, van).
at(o2560, 93, -184, 0).
object(o2561, bench).
at(o2561, -106, 389, 0).
object(o2562, rock).
at(o2562, 285, 161, 0).
object(o2563, car).
at(o2563, 323, 332, 0).
object(o2564, truck).
at(o2564, -351, -226, 0).
object(o2565, person).
at(o2565, 330, -199, 0).
object(o2566, tree).
at(o2566, -366, 255, 0).
object(o2567, van).
at(o2567, -33, 35, 0).
object(o2568, bench).
at(o2568, 225, -365, 0).
object(o2569, rock).
at(o2569, 2, 65, 0).
object(o2570, car).
at(o2570, 271, -92, 0).
object(o2571, truck).
at(o2571, -356, -161, 0).
object(o2572, person).
at(o2572, -207, 272, 0).
object(o2573, tree).
at(o2573, -54, 278, 0).
object(o2574, van).
at(o2574, -374, -103, 0).
object(o2575, bench).
at(o2575, 148, -89, 0).
object(o2576, rock).
at(o2576, 353, -107, 0).
object(o2577, car).
at(o2577, -264, -155, 0).
object(o2578, truck).
at(o2578, 121, -368, 0).
object(o2579, person).
at(o2579, 214, -222, 0).
object(o2580, tree).
at(o2580, 237, -35, 0).
object(o2581, van).
at(o2581, 273, -260, 0).
object(o2582, bench).
at(o2582, 172, 14, 0).
object(o2583, rock).
at(o2583, -90, -146, 0).
object(o2584, car).
at(o2584, 74, 292, 0).
object(o2585, truck).
at(o2585, -163, 2, 0).
object(o2586, person).
at(o2586, 352, -186, 0).
object(o2587, tree).
at(o2587, -246, -163, 0).
object(o2588, van).
at(o2588, -182, 306, 0).
object(o2589, bench).
at(o2589, -169, -181, 0).
object(o2590, rock).
at(o2590, -78, -224, 0).
object(o2591, car).
at(o2591, 26, -281, 0).
object(o2592, truck).
at(o2592, 205, 197, 0).
object(o2593, person).
at(o2593, 162, 93, 0).
object(o2594, tree).
at(o2594, -395, -222, 0).
object(o2595, van).
at(o2595, -136, -31, 0).
object(o2596, bench).
at(o2596, 147, -114, 0).
object(o2597, rock).
at(o2597, 285, 163, 0).
object(o2598, car).
at(o2598, 383, 345, 0).
object(o2599, truck).
at(o2599, 21, 107, 0).
object(o2600, person).
at(o2600, -170, -125, 0).
object(o2601, tree).
at(o2601, 7, 303, 0).
object(o2602, van).
at(o2602, -284, 329, 0).
object(o2603, bench).
at(o2603, 118, 219, 0).
object(o2604, rock).
at(o2604, -104, 152, 0).
object(o2605, car).
at(o2605, 26, 338, 0).
object(o2606, truck).
at(o2606, -265, 10, 0).
object(o2607, person).
at(o2607, 243, -290, 0).
object(o2608, tree).
at(o2608, -120, -139, 0).
object(o2609, van).
at(o2609, 268, 171, 0).
object(o2610, bench).
at(o2610, 124, -265, 0).
object(o2611, rock).
at(o2611, -45, -170, 0).
object(o2612, car).
at(o2612, -371, -33, 0).
object(o2613, truck).
at(o2613, 156, -14, 0).
object(o2614, person).
at(o2614, -280, -97, 0).
object(o2615, tree).
at(o2615, 211, 291, 0).
object(o2616, van).
at(o2616, -366, -56, 0).
object(o2617, bench).
at(o2617, 9, -175, 0).
object(o2618, rock).
at(o2618, 49, -322, 0).
object(o2619, car).
at(o2619, -227, 269, 0).
object(o2620, truck).
at(o2620, 196, 107, 0).
object(o2621, person).
at(o2621, -248, 20, 0).
object(o2622, tree).
at(o2622, 4, 51, 0).
object(o2623, van).
at(o2623, -92, -225, 0).
object(o2624, bench).
at(o2624, -376, -268, 0).
object(o2625, rock).
at(o2625, 335, -21, 0).
object(o2626, car).
at(o2626, -69, -187, 0).
object(o2627, truck).
at(o2627, -145, 86, 0).
object(o2628, person).
at(o2628, -194, -3, 0).
object(o2629, tree).
at(o2629, 245, -233, 0).
object(o2630, van).
at(o2630, 315, 14, 0).
object(o2631, bench).
at(o2631, 221, -60, 0).
object(o2632, rock).
at(o2632, -375, -18, 0).
object(o2633, car).
at(o2633, 51, 357, 0).
object(o2634, truck).
at(o2634, 25, -282, 0).
object(o2635, person).
at(o2635, -220, -289, 0).
object(o2636, tree).
at(o2636, 362, 12, 0).
object(o2637, van).
at(o2637, 250, -41, 0).
object(o2638, bench).
at(o2638, 105, 272, 0).
object(o2639, rock).
at(o2639, -154, 345, 0).
object(o2640, car).
at(o2640, -341, -381, 0).
object(o2641, truck).
at(o2641, -43, -344, 0).
object(o2642, person).
at(o2642, -29, 347, 0).
object(o2643, tree).
at(o2643, -288, -245, 0).
object(o2644, van).
at(o2644, 253, 35, 0).
object(o2645, bench).
at(o2645, -92, -143, 0).
object(o2646, rock).
at(o2646, -277, -359, 0).
object(o2647, car).
at(o2647, 384, -200, 0).
object(o2648, truck).
at(o2648, 282, -172, 0).
object(o2649, person).
at(o2649, 322, -162, 0).
object(o2650, tree).
at(o2650, -165, 275, 0).
object(o2651, van).
at(o2651, -56, -68, 0).
object(o2652, bench).
at(o2652, 250, 1, 0).
object(o2653, rock).
at(o2653, -28, -381, 0).
object(o2654, car).
at(o2654, 319, 26, 0).
object(o2655, truck).
at(o2655, 393, 272, 0).
object(o2656, person).
at(o2656, -47, 29, 0).
object(o2657, tree).
at(o2657, 376, 196, 0).
object(o2658, van).
at(o2658, -33, 291, 0).
object(o2659, bench).
at(o2659, -389, -345, 0).
object(o2660, rock).
at(o2660, -289, -329, 0).
object(o2661, car).
at(o2661, -334, -381, 0).
object(o2662, truck).
at(o2662, -117, 395, 0).
object(o2663, person).
at(o2663, 172, 333, 0).
object(o2664, tree).
at(o2664, 268, -29, 0).
object(o2665, van).
at(o2665, 7, 215, 0).
object(o2666, bench).
at(o2666, -257, 50, 0).
object(o2667, rock).
at(o2667, 98, -68, 0).
object(o2668, car).
at(o2668, -45, -100, 0).
object(o2669, truck).
at(o2669, 365, -5, 0).
object(o2670, person).
at(o2670, -341, -162, 0).
object(o2671, tree).
at(o2671, 224, 155, 0).
object(o2672, van).
at(o2672, -21, -6, 0).
object(o2673, bench).
at(o2673, -213, -269, 0).
object(o2674, rock).
at(o2674, -199, -349, 0).
object(o2675, car).
at(o2675, 151, 10, 0).
object(o2676, truck).
at(o2676, -20, -100, 0).
object(o2677, person).
at(o2677, 161, 300, 0).
object(o2678, tree).
at(o2678, -194, 45, 0).
object(o2679, van).
at(o2679, -381, 222, 0).
object(o2680, bench).
at(o2680, 210, 184, 0).
object(o2681, rock).
at(o2681, -218, 129, 0).
object(o2682, car).
at(o2682, -47, -185, 0).
object(o2683, truck).
at(o2683, 354, -122, 0).
object(o2684, person).
at(o2684, -68, 291, 0).
object(o2685, tree).
at(o2685, -112, -178, 0).
object(o2686, van).
at(o2686, -292, -321, 0).
object(o2687, bench).
at(o2687, -347, 35, 0).
object(o2688, rock).
at(o2688, 61, -9, 0).
object(o2689, car).
at(o2689, 253, -174, 0).
object(o2690, truck).
at(o2690, 7, 227, 0).
object(o2691, person).
at(o2691, -326, -326, 0).
object(o2692, tree).
at(o2692, -74, -331, 0).
object(o2693, van).
at(o2693, -372, -36, 0).
object(o2694, bench).
at(o2694, -211, -83, 0).
object(o2695, rock).
at(o2695, 152, -50, 0).
object(o2696, car).
at(o2696, -283, -263, 0).
object(o2697, truck).
at(o2697, -34, 78, 0).
object(o2698, person).
at(o2698, -184, 266, 0).
object(o2699, tree).
at(o2699, -367, -352, 0).
object(o2700, van).
at(o2700, 80, -79, 0).
object(o2701, bench).
at(o2701, 355, 376, 0).
object(o2702, rock).
at(o2702, 156, -296, 0).
object(o2703, car).
at(o2703, -276, -398, 0).
object(o2704, truck).
at(o2704, 67, -88, 0).
object(o2705, person).
at(o2705, -140, 39, 0).
object(o2706, tree).
at(o2706, 72, -212, 0).
object(o2707, van).
at(o2707, -201, -30, 0).
object(o2708, bench).
at(o2708, 145, 355, 0).
object(o2709, rock).
at(o2709, 79, 149, 0).
object(o2710, car).
at(o2710, 52, 17, 0).
object(o2711, truck).
at(o2711, -329, -34, 0).
object(o2712, person).
at(o2712, 259, -179, 0).
object(o2713, tree).
at(o2713, -245, 66, 0).
object(o2714, van).
at(o2714, 119, -155, 0).
object(o2715, bench).
at(o2715, -84, -28, 0).
object(o2716, rock).
at(o2716, -343, 172, 0).
object(o2717, car).
at(o2717, -30, -357, 0).
object(o2718, truck).
at(o2718, 210, -174, 0).
object(o2719, person).
at(o2719, -59, -345, 0).
object(o2720, tree).
at(o2720, -175, -119, 0).
object(o2721, van).
at(o2721, -263, -275, 0).
object(o2722, bench).
at(o2722, -320, -280, 0).
object(o2723, rock).
at(o2723, -180, 310, 0).
object(o2724, car).
at(o2724, 85, -85, 0).
object(o2725, truck).
at(o2725, -267, -84, 0).
object(o2726, person).
at(o2726, -237, 125, 0).
object(o2727, tree).
at(o2727, 25, 241, 0).
object(o2728, van).
at(o2728, 146, 158, 0).
object(o2729, bench).
at(o2729, 392, -153, 0).
object(o2730, rock).
at(o2730, 57, -288, 0).
object(o2731, car).
at(o2731, 301, -368, 0).
object(o2732, truck).
at(o2732, 220, -300, 0).
object(o2733, person).
at(o2733, 252, -75, 0).
object(o2734, tree).
at(o2734, -303, -116, 0).
object(o2735, van).
at(o2735, 136, 291, 0).
object(o2736, bench).
at(o2736, 318, -165, 0).
object(o2737, rock).
at(o2737, 297, 105, 0).
object(o2738, car).
at(o2738, -260, -116, 0).
object(o2739, truck).
at(o2739, -384, 186, 0).
object(o2740, person).
at(o2740, -320, -17, 0).
object(o2741, tree).
at(o2741, 57, -104, 0).
object(o2742, van).
at(o2742, -147, -348, 0).
object(o2743, bench).
at(o2743, -302, 237, 0).
object(o2744, rock).
at(o2744, -137, -84, 0).
object(o2745, car).
at(o2745, 37, -213, 0).
object(o2746, truck).
at(o2746, 377, 110, 0).
object(o2747, person).
at(o2747, 89, -159, 0).
object(o2748, tree).
at(o2748, 95, 80, 0).
object(o2749, van).
at(o2749, -282, -188, 0).
object(o2750, bench).
at(o2750, 216, 292, 0).
object(o2751, rock).
at(o2751, 365, -300, 0).
object(o2752, car).
at(o2752, 265, -41, 0).
object(o2753, truck).
at(o2753, -202, -266, 0).
object(o2754, person).
at(o2754, -23, -310, 0).
object(o2755, tree).
at(o2755, -278, -158, 0).
object(o2756, van).
at(o2756, 138, 158, 0).
object(o2757, bench).
at(o2757, 328, -148, 0).
object(o2758, rock).
at(o2758, 255, 338, 0).
object(o2759, car).
at(o2759, 229, 263, 0).
object(o2760, truck).
at(o2760, 331, 11, 0).
object(o2761, person).
at(o2761, -186, -356, 0).
object(o2762, tree).
at(o2762, 194, -109, 0).
object(o2763, van).
at(o2763, 202, 192, 0).
object(o2764, bench).
at(o2764, -79, 335, 0).
object(o2765, rock).
at(o2765, -341, 14, 0).
object(o2766, car).
at(o2766, 163, -346, 0).
object(o2767, truck).
at(o2767, 224, 230, 0).
object(o2768, person).
at(o2768, 90, 13, 0).
object(o2769, tree).
at(o2769, -118, -295, 0).
object(o2770, van).
at(o2770, -5, -18, 0).
object(o2771, bench).
at(o2771, -63, 120, 0).
object(o2772, rock).
at(o2772, 73, -159, 0).
object(o2773, car).
at(o2773, 274, -215, 0).
object(o2774, truck).
at(o2774, -167, -58, 0).
object(o2775, person).
at(o2775, 54, -291, 0).
object(o2776, tree).
at(o2776, -150, 138, 0).
object(o2777, van).
at(o2777, -372, 120, 0).
object(o2778, bench).
at(o2778, 373, 377, 0).
object(o2779, rock).
at(o2779, 123, -29, 0).
object(o2780, car).
at(o2780, 71, 179, 0).
object(o2781, truck).
at(o2781, 33, -3, 0).
object(o2782, person).
at(o2782, 15, -235, 0).
object(o2783, tree).
at(o2783, -335, -384, 0).
object(o2784, van).
at(o2784, -333, -37, 0).
object(o2785, bench).
at(o2785, -109, 227, 0).
object(o2786, rock).
at(o2786, 246, -123, 0).
object(o2787, car).
at(o2787, -279, -268, 0).
object(o2788, truck).
at(o2788, -275, 86, 0).
object(o2789, person).
at(o2789, 163, -269, 0).
object(o2790, tree).
at(o2790, -102, -176, 0).
object(o2791, van).
at(o2791, -58, 110, 0).
object(o2792, bench).
at(o2792, -35, 339, 0).
object(o2793, rock).
at(o2793, -175, -53, 0).
object(o2794, car).
at(o2794, 304, -261, 0).
object(o2795, truck).
at(o2795, -74, 75, 0).
object(o2796, person).
at(o2796, -258, 272, 0).
object(o2797, tree).
at(o2797, -234, 263, 0).
object(o2798, van).
at(o2798, 216, 272, 0).
object(o2799, bench).
at(o2799, 362, 74, 0).
object(o2800, rock).
at(o2800, 124, -359, 0).
object(o2801, car).
at(o2801, -333, 289, 0).
object(o2802, truck).
at(o2802, -247, -383, 0).
object(o2803, person).
at(o2803, 154, -155, 0).
object(o2804, tree).
at(o2804, 272, -363, 0).
object(o2805, van).
at(o2805, 217, 349, 0).
object(o2806, bench).
at(o2806, -185, -203, 0).
object(o2807, rock).
at(o2807, 216, 343, 0).
object(o2808, car).
at(o2808, 101, -225, 0).
object(o2809, truck).
at(o2809, 370, -374, 0).
object(o2810, person).
at(o2810, 270, 146, 0).
object(o2811, tree).
at(o2811, 365, 9, 0).
object(o2812, van).
at(o2812, -277, 123, 0).
object(o2813, bench).
at(o2813, 15, -351, 0).
object(o2814, rock).
at(o2814, 362, 351, 0).
object(o2815, car).
at(o2815, 349, 214, 0).
object(o2816, truck).
at(o2816, -377, 74, 0).
object(o2817, person).
at(o2817, 298, -16, 0).
object(o2818, tree).
at(o2818, -92, 232, 0).
object(o2819, van).
at(o2819, -393, 207, 0).
object(o2820, bench).
at(o2820, -182, -9, 0).
object(o2821, rock).
at(o2821, 167, -305, 0).
object(o2822, car).
at(o2822, 309, -224, 0).
object(o2823, truck).
at(o2823, 365, 223, 0).
object(o2824, person).
at(o2824, 383, -391, 0).
object(o2825, tree).
at(o2825, 93, 183, 0).
object(o2826, van).
at(o2826, 353, -202, 0).
object(o2827, bench).
at(o2827, 104, -146, 0).
object(o2828, rock).
at(o2828, 388, -359, 0).
object(o2829, car).
at(o2829, -197, -189, 0).
object(o2830, truck).
at(o2830, -91, -376, 0).
object(o2831, person).
at(o2831, 224, 283, 0).
object(o2832, tree).
at(o2832, 94, 158, 0).
object(o2833, van).
at(o2833, 155, -270, 0).
object(o2834, bench).
at(o2834, -122, 88, 0).
object(o2835, rock).
at(o2835, -276, 25, 0).
object(o2836, car).
at(o2836, 393, 55, 0).
object(o2837, truck).
at(o2837, -45, -34, 0).
object(o2838, person).
at(o2838, 153, 389, 0).
object(o2839, tree).
at(o2839, -351, 97, 0).
object(o2840, van).
at(o2840, 363, -54, 0).
object(o2841, bench).
at(o2841, -44, -67, 0).
object(o2842, rock).
at(o2842, -183, -129, 0).
object(o2843, car).
at(o2843, -57, -356, 0).
object(o2844, truck).
at(o2844, 347, 283, 0).
object(o2845, person).
at(o2845, -25, -234, 0).
object(o2846, tree).
at(o2846, 83, 327, 0).
object(o2847, van).
at(o2847, 222, 14, 0).
object(o2848, bench).
at(o2848, -171, 148, 0).
object(o2849, rock).
at(o2849, 307, -88, 0).
object(o2850, car).
at(o2850, 299, 81, 0).
object(o2851, truck).
at(o2851, -113, -38, 0).
object(o2852, person).
at(o2852, -31, -344, 0).
object(o2853, tree).
at(o2853, 151, 400, 0).
object(o2854, van).
at(o2854, 399, -388, 0).
object(o2855, bench).
at(o2855, -189, 261, 0).
object(o2856, rock).
at(o2856, -269, -299, 0).
object(o2857, car).
at(o2857, 324, -21, 0).
object(o2858, truck).
at(o2858, 384, -383, 0).
object(o2859, person).
at(o2859, -77, 376, 0).
object(o2860, tree).
at(o2860, -375, 325, 0).
object(o2861, van).
at(o2861, -263, 144, 0).
object(o2862, bench).
at(o2862, -354, -284, 0).
object(o2863, rock).
at(o2863, -272, 303, 0).
object(o2864, car).
at(o2864, -206, 224, 0).
object(o2865, truck).
at(o2865, -53, 339, 0).
object(o2866, person).
at(o2866, -380, -272, 0).
object(o2867, tree).
at(o2867, -346, 177, 0).
object(o2868, van).
at(o2868, 35, -294, 0).
object(o2869, bench).
at(o2869, 98, 313, 0).
object(o2870, rock).
at(o2870, 152, -1, 0).
object(o2871, car).
at(o2871, 121, 264, 0).
object(o2872, truck).
at(o2872, 85, 161, 0).
object(o2873, person).
at(o2873, 219, 270, 0).
object(o2874, tree).
at(o2874, -210, 362, 0).
object(o2875, van).
at(o2875, -120, -285, 0).
object(o2876, bench).
at(o2876, -385, -159, 0).
object(o2877, rock).
at(o2877, -231, -278, 0).
object(o2878, car).
at(o2878, -170, 185, 0).
object(o2879, truck).
at(o2879, 201, -269, 0).
object(o2880, person).
at(o2880, -39, -359, 0).
object(o2881, tree).
at(o2881, 194, 121, 0).
object(o2882, van).
at(o2882, 183, 186, 0).
object(o2883, bench).
at(o2883, -256, 267, 0).
object(o2884, rock).
at(o2884, -326, 228, 0).
object(o2885, car).
at(o2885, 177, 96, 0).
object(o2886, truck).
at(o2886, 331, -295, 0).
object(o2887, person).
at(o2887, -265, -32, 0).
object(o2888, tree).
at(o2888, -400, 85, 0).
object(o2889, van).
at(o2889, -147, -243, 0).
object(o2890, bench).
at(o2890, 107, 81, 0).
object(o2891, rock).
at(o2891, 263, -289, 0).
object(o2892, car).
at(o2892, 273, 234, 0).
object(o2893, truck).
at(o2893, 379, 287, 0).
object(o2894, person).
at(o2894, 375, -288, 0).
object(o2895, tree).
at(o2895, -304, -171, 0).
object(o2896, van).
at(o2896, -202, -194, 0).
object(o2897, bench).
at(o2897, -31, 39, 0).
object(o2898, rock).
at(o2898, 268, -91, 0).
object(o2899, car).
at(o2899, 264, 14, 0).
object(o2900, truck).
at(o2900, -305, 105, 0).
object(o2901, person).
at(o2901, -340, -205, 0).
object(o2902, tree).
at(o2902, 360, 116, 0).
object(o2903, van).
at(o2903, -336, -62, 0).
object(o2904, bench).
at(o2904, -350, -388, 0).
object(o2905, rock).
at(o2905, -134, 108, 0).
object(o2906, car).
at(o2906, 0, -305, 0).
object(o2907, truck).
at(o2907, 112, 203, 0).
object(o2908, person).
at(o2908, -322, 368, 0).
object(o2909, tree).
at(o2909, -388, 66, 0).
object(o2910, van).
at(o2910, -136, -31, 0).
object(o2911, bench).
at(o2911, 62, -7, 0).
object(o2912, rock).
at(o2912, -78, -210, 0).
object(o2913, car).
at(o2913, 248, 172, 0).
object(o2914, truck).
at(o2914, -373, -101, 0).
object(o2915, person).
at(o2915, -174, 181, 0).
object(o2916, tree).
at(o2916, -236, -287, 0).
object(o2917, van).
at(o2917, -314, 268, 0).
object(o2918, bench).
at(o2918, 11, -138, 0).
object(o2919, rock).
at(o2919, 5, 253, 0).
object(o2920, car).
at(o2920, 30, -281, 0).
object(o2921, truck).
at(o2921, -208, -181, 0).
object(o2922, person).
at(o2922, 381, 58, 0).
object(o2923, tree).
at(o2923, 213, 210, 0).
object(o2924, van).
at(o2924, -44, -47, 0).
object(o2925, bench).
at(o2925, 162, -63, 0).
object(o2926, rock).
at(o2926, 207, -320, 0).
object(o2927, car).
at(o2927, -88, -83, 0).
object(o2928, truck).
at(o2928, -239, 245, 0).
object(o2929, person).
at(o2929, 79, 342, 0).
object(o2930, tree).
at(o2930, 82, 360, 0).
object(o2931, van).
at(o2931, 214, 365, 0).
object(o2932, bench).
at(o2932, -318, 338, 0).
object(o2933, rock).
at(o2933, -273, 147, 0).
object(o2934, car).
at(o2934, -274, -293, 0).
object(o2935, truck).
at(o2935, 216, -175, 0).
object(o2936, person).
at(o2936, 250, -372, 0).
object(o2937, tree).
at(o2937, 400, -51, 0).
object(o2938, van).
at(o2938, -288, -269, 0).
object(o2939, bench).
at(o2939, -198, 77, 0).
object(o2940, rock).
at(o2940, -396, -114, 0).
object(o2941, car).
at(o2941, 236, 95, 0).
object(o2942, truck).
at(o2942, 345, 210, 0).
object(o2943, person).
at(o2943, -109, -208, 0).
object(o2944, tree).
at(o2944, 169, -66, 0).
object(o2945, van).
at(o2945, 266, -152, 0).
object(o2946, bench).
at(o2946, -50, 25, 0).
object(o2947, rock).
at(o2947, 359, 46, 0).
object(o2948, car).
at(o2948, 15, 196, 0).
object(o2949, truck).
at(o2949, 162, -188, 0).
object(o2950, person).
at(o2950, -12, -270, 0).
object(o2951, tree).
at(o2951, 114, 102, 0).
object(o2952, van).
at(o2952, -111, -357, 0).
object(o2953, bench).
at(o2953, 166, 23, 0).
object(o2954, rock).
at(o2954, 219, -163, 0).
object(o2955, car).
at(o2955, -212, -237, 0).
object(o2956, truck).
at(o2956, 193, 30, 0).
object(o2957, person).
at(o2957, 202, 163, 0).
object(o2958, tree).
at(o2958, 7, 110, 0).
object(o2959, van).
at(o2959, -38, 73, 0).
object(o2960, bench).
at(o2960, -27, -360, 0).
object(o2961, rock).
at(o2961, -183, -80, 0).
object(o2962, car).
at(o2962, 197, 388, 0).
object(o2963, truck).
at(o2963, -75, 258, 0).
object(o2964, person).
at(o2964, -315, 125, 0).
object(o2965, tree).
at(o2965, 124, -288, 0).
object(o2966, van).
at(o2966, 373, -345, 0).
object(o2967, bench).
at(o2967, -64, -131, 0).
object(o2968, rock).
at(o2968, 89, -19, 0).
object(o2969, car).
at(o2969, 27, -346, 0).
object(o2970, truck).
at(o2970, 230, -201, 0).
object(o2971, person).
at(o2971, 306, 303, 0).
object(o2972, tree).
at(o2972, -380, 391, 0).
object(o2973, van).
at(o2973, -331, 352, 0).
object(o2974, bench).
at(o2974, -222, -323, 0).
object(o2975, rock).
at(o2975, -153, -183, 0).
object(o2976, car).
at(o2976, -144, 86, 0).
object(o2977, truck).
at(o2977, 31, -100, 0).
object(o2978, person).
at(o2978, 227, 348, 0).
object(o2979, tree).
at(o2979, 49, 189, 0).
object(o2980, van).
at(o2980, -182, 207, 0).
object(o2981, bench).
at(o2981, -290, -361, 0).
object(o2982, rock).
at(o2982, 163, 235, 0).
object(o2983, car).
at(o2983, 254, -96, 0).
object(o2984, truck).
at(o2984, 35, 195, 0).
object(o2985, person).
at(o2985, 185, 174, 0).
object(o2986, tree).
at(o2986, -320, 228, 0).
object(o2987, van).
at(o2987, 294, -20, 0).
object(o2988, bench).
at(o2988, -281, 355, 0).
object(o2989, rock).
at(o2989, -44, 302, 0).
object(o2990, car).
at(o2990, -56, 359, 0).
object(o2991, truck).
at(o2991, 201, -85, 0).
object(o2992, person).
at(o2992, 396, -90, 0).
object(o2993, tree).
at(o2993, 203, 20, 0).
object(o2994, van).
at(o2994, 175, -207, 0).
object(o2995, bench).
at(o2995, 396, 77, 0).
object(o2996, rock).
at(o2996, -33, -332, 0).
object(o2997, car).
at(o2997, 284, 333, 0).
object(o2998, truck).
at(o2998, 386, 78, 0).
object(o2999, person).
at(o2999, -281, 374, 0).
object(o3000, tree).
at(o3000, -104, -383, 0).
object(o3001, van).
at(o3001, 20, 231, 0).
object(o3002, bench).
at(o3002, -208, 344, 0).
object(o3003, rock).
at(o3003, 243, 312, 0).
object(o3004, car).
at(o3004, -54, -291, 0).
object(o3005, truck).
at(o3005, 130, 250, 0).
object(o3006, person).
at(o3006, 211, 328, 0).
object(o3007, tree).
at(o3007, -122, -19, 0).
object(o3008, van).
at(o3008, -285, 90, 0).
object(o3009, bench).
at(o3009, -180, -398, 0).
object(o3010, rock).
at(o3010, 282, -99, 0).
object(o3011, car).
at(o3011, -357, 281, 0).
object(o3012, truck).
at(o3012, 50, -189, 0).
object(o3013, person).
at(o3013, -349, 247, 0).
object(o3014, tree).
at(o3014, 84, 246, 0).
object(o3015, van).
at(o3015, 24, -291, 0).
object(o3016, bench).
at(o3016, 276, -252, 0).
object(o3017, rock).
at(o3017, 372, -52, 0).
object(o3018, car).
at(o3018, -192, -83, 0).
object(o3019, truck).
at(o3019, 101, 202, 0).
object(o3020, person).
at(o3020, -65, -24, 0).
object(o3021, tree).
at(o3021, -379, 173, 0).
object(o3022, van).
at(o3022, -338, 228, 0).
object(o3023, bench).
at(o3023, -206, 36, 0).
object(o3024, rock).
at(o3024, 19, -226, 0).
object(o3025, car).
at(o3025, 276, 183, 0).
object(o3026, truck).
at(o3026, -322, -149, 0).
object(o3027, person).
at(o3027, 204, 13, 0).
object(o3028, tree).
at(o3028, -24, 394, 0).
object(o3029, van).
at(o3029, -316, 325, 0).
object(o3030, bench).
at(o3030, 268, -188, 0).
object(o3031, rock).
at(o3031, -143, -1, 0).
object(o3032, car).
at(o3032, -203, -215, 0).
object(o3033, truck).
at(o3033, -229, -65, 0).
object(o3034, person).
at(o3034, -109, -170, 0).
object(o3035, tree).
at(o3035, -200, 293, 0).
object(o3036, van).
at(o3036, 333, -170, 0).
object(o3037, bench).
at(o3037, 349, 8, 0).
object(o3038, rock).
at(o3038, -195, 152, 0).
object(o3039, car).
at(o3039, -275, 139, 0).
object(o3040, truck).
at(o3040, 45, 146, 0).
object(o3041, person).
at(o3041, 394, 116, 0).
object(o3042, tree).
at(o3042, -255, 109, 0).
object(o3043, van).
at(o3043, 369, 225, 0).
object(o3044, bench).
at(o3044, 366, 29, 0).
object(o3045, rock).
at(o3045, -277, 369, 0).
object(o3046, car).
at(o3046, -160, 195, 0).
object(o3047, truck).
at(o3047, 156, 239, 0).
object(o3048, person).
at(o3048, 225, -114, 0).
object(o3049, tree).
at(o3049, -346, -10, 0).
object(o3050, van).
at(o3050, 231, -299, 0).
object(o3051, bench).
at(o3051, -302, -291, 0).
object(o3052, rock).
at(o3052, -302, -114, 0).
object(o3053, car).
at(o3053, 364, -394, 0).
object(o3054, truck).
at(o3054, -242, 211, 0).
object(o3055, person).
at(o3055, -205, 58, 0).
object(o3056, tree).
at(o3056, 102, -30, 0).
object(o3057, van).
at(o3057, -333, -313, 0).
object(o3058, bench).
at(o3058, -271, -383, 0).
object(o3059, rock).
at(o3059, -158, -224, 0).
object(o3060, car).
at(o3060, 124, 67, 0).
object(o3061, truck).
at(o3061, 264, -207, 0).
object(o3062, person).
at(o3062, 293, 119, 0).
object(o3063, tree).
at(o3063, 37, -299, 0).
object(o3064, van).
at(o3064, -366, -21, 0).
object(o3065, bench).
at(o3065, -263, 328, 0).
object(o3066, rock).
at(o3066, 192, -56, 0).
object(o3067, car).
at(o3067, -292, -281, 0).
object(o3068, truck).
at(o3068, -372, -345, 0).
object(o3069, person).
at(o3069, 95, 94, 0).
object(o3070, tree).
at(o3070, -58, -124, 0).
object(o3071, van).
at(o3071, -350, 214, 0).
object(o3072, bench).
at(o3072, 91, 70, 0).
object(o3073, rock).
at(o3073, 365, -217, 0).
object(o3074, car).
at(o3074, -78, -399, 0).
object(o3075, truck).
at(o3075, 296, -92, 0).
object(o3076, person).
at(o3076, -6, 346, 0).
object(o3077, tree).
at(o3077, -175, 372, 0).
object(o3078, van).
at(o3078, -324, 202, 0).
object(o3079, bench).
at(o3079, -35, 287, 0).
object(o3080, rock).
at(o3080, 169, 137, 0).
object(o3081, car).
at(o3081, -56, -109, 0).
object(o3082, truck).
at(o3082, -298, -362, 0).
object(o3083, person).
at(o3083, -220, -361, 0).
object(o3084, tree).
at(o3084, -11, -307, 0).
object(o3085, van).
at(o3085, 220, -338, 0).
object(o3086, bench).
at(o3086, -226, -153, 0).
object(o3087, rock).
at(o3087, -332, -185, 0).
object(o3088, car).
at(o3088, -66, -130, 0).
object(o3089, truck).
at(o3089, -68, 41, 0).
object(o3090, person).
at(o3090, -87, -236, 0).
object(o3091, tree).
at(o3091, -61, 49, 0).
object(o3092, van).
at(o3092, 73, 151, 0).
object(o3093, bench).
at(o3093, -10, -117, 0).
object(o3094, rock).
at(o3094, -396, 323, 0).
object(o3095, car).
at(o3095, 19, 286, 0).
object(o3096, truck).
at(o3096, 223, -102, 0).
object(o3097, person).
at(o3097, -51, 246, 0).
object(o3098, tree).
at(o3098, -361, 295, 0).
object(o3099, van).
at(o3099, -265, 45, 0).
object(o3100, bench).
at(o3100, -204, 178, 0).
object(o3101, rock).
at(o3101, 225, -221, 0).
object(o3102, car).
at(o3102, 380, -215, 0).
object(o3103, truck).
at(o3103, 358, -300, 0).
object(o3104, person).
at(o3104, -323, 214, 0).
object(o3105, tree).
at(o3105, 290, 388, 0).
object(o3106, van).
at(o3106, 320, -106, 0).
object(o3107, bench).
at(o3107, 199, 381, 0).
object(o3108, rock).
at(o3108, 362, -61, 0).
object(o3109, car).
at(o3109, 117, -237, 0).
object(o3110, truck).
at(o3110, -165, -115, 0).
object(o3111, person).
at(o3111, 378, -305, 0).
object(o3112, tree).
at(o3112, -14, -94, 0).
object(o3113, van).
at(o3113, -14, -311, 0).
object(o3114, bench).
at(o3114, 84, 138, 0).
object(o3115, rock).
at(o3115, 148, -252, 0).
object(o3116, car).
at(o3116, -253, 50, 0).
object(o3117, truck).
at(o3117, 315, -38, 0).
object(o3118, person).
at(o3118, 70, 195, 0).
object(o3119, tree).
at(o3119, 66, -79, 0).
object(o3120, van).
at(o3120, -385, -287, 0).
object(o3121, bench).
at(o3121, 247, -399, 0).
object(o3122, rock).
at(o3122, -176, 259, 0).
object(o3123, car).
at(o3123, -9, 257, 0).
object(o3124, truck).
at(o3124, 73, -327, 0).
object(o3125, person).
at(o3125, -329, -96, 0).
object(o3126, tree).
at(o3126, 147, 252, 0).
object(o3127, van).
at(o3127, 180, 134, 0).
object(o3128, bench).
at(o3128, -129, -10, 0).
object(o3129, rock).
at(o3129, -235, 47, 0).
object(o3130, car).
at(o3130, -17, 186, 0).
object(o3131, truck).
at(o3131, -310, -38, 0).
object(o3132, person).
at(o3132, 285, -136, 0).
object(o3133, tree).
at(o3133, -207, -214, 0).
object(o3134, van).
at(o3134, 222, 151, 0).
object(o3135, bench).
at(o3135, -61, 391, 0).
object(o3136, rock).
at(o3136, -257, -70, 0).
object(o3137, car).
at(o3137, 36, 239, 0).
object(o3138, truck).
at(o3138, 310, -361, 0).
object(o3139, person).
at(o3139, -33, -66, 0).
object(o3140, tree).
at(o3140, -68, 243, 0).
object(o3141, van).
at(o3141, 216, -205, 0).
object(o3142, bench).
at(o3142, -282, 120, 0).
object(o3143, rock).
at(o3143, -153, 115, 0).
object(o3144, car).
at(o3144, 254, 150, 0).
object(o3145, truck).
at(o3145, 237, 250, 0).
object(o3146, person).
at(o3146, 380, 353, 0).
object(o3147, tree).
at(o3147, -188, 239, 0).
object(o3148, van).
at(o3148, 122, 289, 0).
object(o3149, bench).
at(o3149, 282, -319, 0).
object(o3150, rock).
at(o3150, -267, 181, 0).
object(o3151, car).
at(o3151, 385, 88, 0).
object(o3152, truck).
at(o3152, -397, 6, 0).
object(o3153, person).
at(o3153, 195, -315, 0).
object(o3154, tree).
at(o3154, 120, 55, 0).
object(o3155, van).
at(o3155, -282, -68, 0).
object(o3156, bench).
at(o3156, 184, -304, 0).
object(o3157, rock).
at(o3157, 174, 140, 0).
object(o3158, car).
at(o3158, -68, 32, 0).
object(o3159, truck).
at(o3159, 60, -383, 0).
object(o3160, person).
at(o3160, -155, 194, 0).
object(o3161, tree).
at(o3161, -259, -42, 0).
object(o3162, van).
at(o3162, 136, -155, 0).
object(o3163, bench).
at(o3163, -4, -129, 0).
object(o3164, rock).
at(o3164, -307, -371, 0).
object(o3165, car).
at(o3165, -268, 39, 0).
object(o3166, truck).
at(o3166, -228, 81, 0).
object(o3167, person).
at(o3167, 391, 141, 0).
object(o3168, tree).
at(o3168, 122, -388, 0).
object(o3169, van).
at(o3169, 118, 148, 0).
object(o3170, bench).
at(o3170, -308, -192, 0).
object(o3171, rock).
at(o3171, -268, 263, 0).
object(o3172, car).
at(o3172, -205, 229, 0).
object(o3173, truck).
at(o3173, -234, -91, 0).
object(o3174, person).
at(o3174, -281, -65, 0).
object(o3175, tree).
at(o3175, -191, 156, 0).
object(o3176, van).
at(o3176, 276, 123, 0).
object(o3177, bench).
at(o3177, -13, 26, 0).
object(o3178, rock).
at(o3178, -68, 117, 0).
object(o3179, car).
at(o3179, 1, -343, 0).
object(o3180, truck).
at(o3180, 284, 18, 0).
object(o3181, person).
at(o3181, 347, 275, 0).
object(o3182, tree).
at(o3182, 113, -378, 0).
object(o3183, van).
at(o3183, -87, 280, 0).
object(o3184, bench).
at(o3184, 156, -76, 0).
object(o3185, rock).
at(o3185, -104, -87, 0).
object(o3186, car).
at(o3186, 86, -316, 0).
object(o3187, truck).
at(o3187, 373, -338, 0).
object(o3188, person).
at(o3188, 171, 281, 0).
object(o3189, tree).
at(o3189, 145, 93, 0).
object(o3190, van).
at(o3190, -223, -357, 0).
object(o3191, bench).
at(o3191, 157, 344, 0).
object(o3192, rock).
at(o3192, -313, 250, 0).
object(o3193, car).
at(o3193, -148, 10, 0).
object(o3194, truck).
at(o3194, -57, -353, 0).
object(o3195, person).
at(o3195, -361, -139, 0).
object(o3196, tree).
at(o3196, 354, -355, 0).
object(o3197, van).
at(o3197, -39, -228, 0).
object(o3198, bench).
at(o3198, 309, 316, 0).
object(o3199, rock).
at(o3199, -378, -211, 0).
object(o3200, car).
at(o3200, 293, -19, 0).
object(o3201, truck).
at(o3201, -54, -219, 0).
object(o3202, person).
at(o3202, -272, 391, 0).
object(o3203, tree).
at(o3203, 224, -26, 0).
object(o3204, van).
at(o3204, 257, -8, 0).
object(o3205, bench).
at(o3205, -36, -28, 0).
object(o3206, rock).
at(o3206, 285, 154, 0).
object(o3207, car).
at(o3207, 53, -393, 0).
object(o3208, truck).
at(o3208, -357, 43, 0).
object(o3209, person).
at(o3209, 127, 124, 0).
object(o3210, tree).
at(o3210, 367, 258, 0).
object(o3211, van).
at(o3211, -263, 127, 0).
object(o3212, bench).
at(o3212, 64, 147, 0).
object(o3213, rock).
at(o3213, -147, 235, 0).
object(o3214, car).
at(o3214, -354, -91, 0).
object(o3215, truck).
at(o3215, 79, -378, 0).
object(o3216, person).
at(o3216, -213, -13, 0).
object(o3217, tree).
at(o3217, -195, 194, 0).
object(o3218, van).
at(o3218, 392, 317, 0).
object(o3219, bench).
at(o3219, 24, -93, 0).
object(o3220, rock).
at(o3220, 24, -105, 0).
object(o3221, car).
at(o3221, -196, 7, 0).
object(o3222, truck).
at(o3222, 42, 98, 0).
object(o3223, person).
at(o3223, 340, 154, 0).
object(o3224, tree).
at(o3224, 121, 304, 0).
object(o3225, van).
at(o3225, 272, -282, 0).
object(o3226, bench).
at(o3226, -355, 331, 0).
object(o3227, rock).
at(o3227, -263, 72, 0).
object(o3228, car).
at(o3228, -152, -382, 0).
object(o3229, truck).
at(o3229, -23, 379, 0).
object(o3230, person).
at(o3230, -40, -4, 0).
object(o3231, tree).
at(o3231, -384, -209, 0).
object(o3232, van).
at(o3232, 225, -187, 0).
object(o3233, bench).
at(o3233, 162, -270, 0).
object(o3234, rock).
at(o3234, -93, 100, 0).
object(o3235, car).
at(o3235, 154, -393, 0).
object(o3236, truck).
at(o3236, 75, 323, 0).
object(o3237, person).
at(o3237, 354, -29, 0).
object(o3238, tree).
at(o3238, 161, -130, 0).
object(o3239, van).
at(o3239, -170, 27, 0).
object(o3240, bench).
at(o3240, -389, -197, 0).
object(o3241, rock).
at(o3241, -127, -245, 0).
object(o3242, car).
at(o3242, -258, 298, 0).
object(o3243, truck).
at(o3243, 387, -248, 0).
object(o3244, person).
at(o3244, 52, 132, 0).
object(o3245, tree).
at(o3245, -129, 316, 0).
object(o3246, van).
at(o3246, -63, -244, 0).
object(o3247, bench).
at(o3247, -240, 114, 0).
object(o3248, rock).
at(o3248, 278, -46, 0).
object(o3249, car).
at(o3249, -123, 185, 0).
object(o3250, truck).
at(o3250, 3, 230, 0).
object(o3251, person).
at(o3251, -123, -274, 0).
object(o3252, tree).
at(o3252, -370, 140, 0).
object(o3253, van).
at(o3253, 67, 251, 0).
object(o3254, bench).
at(o3254, -36, -89, 0).
object(o3255, rock).
at(o3255, -215, -291, 0).
object(o3256, car).
at(o3256, -134, -295, 0).
object(o3257, truck).
at(o3257, -274, -350, 0).
object(o3258, person).
at(o3258, -312, 316, 0).
object(o3259, tree).
at(o3259, 28, -138, 0).
object(o3260, van).
at(o3260, 305, 69, 0).
object(o3261, bench).
at(o3261, 188, 164, 0).
object(o3262, rock).
at(o3262, 325, 122, 0).
object(o3263, car).
at(o3263, 370, 123, 0).
object(o3264, truck).
at(o3264, 251, -220, 0).
object(o3265, person).
at(o3265, -245, 321, 0).
object(o3266, tree).
at(o3266, 217, 302, 0).
object(o3267, van).
at(o3267, -179, 6, 0).
object(o3268, bench).
at(o3268, -223, 370, 0).
object(o3269, rock).
at(o3269, 2, -199, 0).
object(o3270, car).
at(o3270, 28, -197, 0).
object(o3271, truck).
at(o3271, -241, -6, 0).
object(o3272, person).
at(o3272, 321, -122, 0).
object(o3273, tree).
at(o3273, 271, -178, 0).
object(o3274, van).
at(o3274, 175, 363, 0).
object(o3275, bench).
at(o3275, -82, -54, 0).
object(o3276, rock).
at(o3276, 396, 70, 0).
object(o3277, car).
at(o3277, 25, -312, 0).
object(o3278, truck).
at(o3278, 260, -151, 0).
object(o3279, person).
at(o3279, -347, -367, 0).
object(o3280, tree).
at(o3280, 39, 180, 0).
object(o3281, van).
at(o3281, 27, 316, 0).
object(o3282, bench).
at(o3282, 364, -275, 0).
object(o3283, rock).
at(o3283, -290, 157, 0).
object(o3284, car).
at(o3284, -248, 264, 0).
object(o3285, truck).
at(o3285, -19, -149, 0).
object(o3286, person).
at(o3286, -131, 197, 0).
object(o3287, tree).
at(o3287, 339, -348, 0).
object(o3288, van).
at(o3288, 350, 180, 0).
object(o3289, bench).
at(o3289, 205, -369, 0).
object(o3290, rock).
at(o3290, -160, -95, 0).
object(o3291, car).
at(o3291, -98, -345, 0).
object(o3292, truck).
at(o3292, -130, 276, 0).
object(o3293, person).
at(o3293, 122, 298, 0).
object(o3294, tree).
at(o3294, 3, 358, 0).
object(o3295, van).
at(o3295, -75, 88, 0).
object(o3296, bench).
at(o3296, 17, 196, 0).
object(o3297, rock).
at(o3297, 215, 283, 0).
object(o3298, car).
at(o3298, -117, -283, 0).
object(o3299, truck).
at(o3299, 328, -67, 0).
object(o3300, person).
at(o3300, -95, 88, 0).
object(o3301, tree).
at(o3301, -50, 53, 0).
object(o3302, van).
at(o3302, 318, -181, 0).
object(o3303, bench).
at(o3303, -318, -375, 0).
object(o3304, rock).
at(o3304, -249, 150, 0).
object(o3305, car).
at(o3305, -392, 336, 0).
object(o3306, truck).
at(o3306, -308, 10, 0).
object(o3307, person).
at(o3307, 35, -347, 0).
object(o3308, tree).
at(o3308, -18, 69, 0).
object(o3309, van).
at(o3309, 84, 50, 0).
object(o3310, bench).
at(o3310, 208, 63, 0).
object(o3311, rock).
at(o3311, 165, 311, 0).
object(o3312, car).
at(o3312, -255, -169, 0).
object(o3313, truck).
at(o3313, 303, 352, 0).
object(o3314, person).
at(o3314, 310, 93, 0).
object(o3315, tree).
at(o3315, -47, 200, 0).
object(o3316, van).
at(o3316, 330, 232, 0).
object(o3317, bench).
at(o3317, 374, 46, 0).
object(o3318, rock).
at(o3318, -386, -5, 0).
object(o3319, car).
at(o3319, 326, 146, 0).
object(o3320, truck).
at(o3320, 122, 255, 0).
object(o3321, person).
at(o3321, 78, -160, 0).
object(o3322, tree).
at(o3322, -333, 51, 0).
object(o3323, van).
at(o3323, 27, 143, 0).
object(o3324, bench).
at(o3324, 18, 84, 0).
object(o3325, rock).
at(o3325, -91, -366, 0).
object(o3326, car).
at(o3326, 58, -262, 0).
object(o3327, truck).
at(o3327, -354, 355, 0).
object(o3328, person).
at(o3328, -61, -145, 0).
object(o3329, tree).
at(o3329, -335, 0, 0).
object(o3330, van).
at(o3330, -11, -238, 0).
object(o3331, bench).
at(o3331, -101, 236, 0).
object(o3332, rock).
at(o3332, -54, -16, 0).
object(o3333, car).
at(o3333, 74, 79, 0).
object(o3334, truck).
at(o3334, -251, 253, 0).
object(o3335, person).
at(o3335, 256, -364, 0).
object(o3336, tree).
at(o3336, 85, 198, 0).
object(o3337, van).
at(o3337, 31, 160, 0).
object(o3338, bench).
at(o3338, 127, 383, 0).
object(o3339, rock).
at(o3339, 268, -346, 0).
object(o3340, car).
at(o3340, -36, 290, 0).
object(o3341, truck).
at(o3341, -362, -331, 0).
object(o3342, person).
at(o3342, -254, 264, 0).
object(o3343, tree).
at(o3343, -176, 6, 0).
object(o3344, van).
at(o3344, 233, 20, 0).
object(o3345, bench).
at(o3345, 191, 61, 0).
object(o3346, rock).
at(o3346, -161, -228, 0).
object(o3347, car).
at(o3347, 215, -397, 0).
object(o3348, truck).
at(o3348, -297, -393, 0).
object(o3349, person).
at(o3349, -291, -12, 0).
object(o3350, tree).
at(o3350, 62, 384, 0).
object(o3351, van).
at(o3351, -191, -323, 0).
object(o3352, bench).
at(o3352, 260, 372, 0).
object(o3353, rock).
at(o3353, 256, -224, 0).
object(o3354, car).
at(o3354, 0, 11, 0).
object(o3355, truck).
at(o3355, -202, -270, 0).
object(o3356, person).
at(o3356, -246, -217, 0).
object(o3357, tree).
at(o3357, 182, -342, 0).
object(o3358, van).
at(o3358, 344, -139, 0).
object(o3359, bench).
at(o3359, -377, -255, 0).
object(o3360, rock).
at(o3360, 293, 245, 0).
object(o3361, car).
at(o3361, -172, 97, 0).
object(o3362, truck).
at(o3362, 135, -95, 0).
object(o3363, person).
at(o3363, 113, -130, 0).
object(o3364, tree).
at(o3364, 351, 40, 0).
object(o3365, van).
at(o3365, 13, 397, 0).
object(o3366, bench).
at(o3366, 124, -87, 0).
object(o3367, rock).
at(o3367, 102, -38, 0).
object(o3368, car).
at(o3368, 370, -230, 0).
object(o3369, truck).
at(o3369, -85, -71, 0).
object(o3370, person).
at(o3370, 261, -96, 0).
object(o3371, tree).
at(o3371, 309, 330, 0).
object(o3372, van).
at(o3372, -69, -292, 0).
object(o3373, bench).
at(o3373, -291, 358, 0).
object(o3374, rock).
at(o3374, 305, 179, 0).
object(o3375, car).
at(o3375, 335, 316, 0).
object(o3376, truck).
at(o3376, -261, 214, 0).
object(o3377, person).
at(o3377, -26, -197, 0).
object(o3378, tree).
at(o3378, -140, 230, 0).
object(o3379, van).
at(o3379, 57, -190, 0).
object(o3380, bench).
at(o3380, 225, -224, 0).
object(o3381, rock).
at(o3381, -196, 124, 0).
object(o3382, car).
at(o3382, -245, 336, 0).
object(o3383, truck).
at(o3383, -175, -82, 0).
object(o3384, person).
at(o3384, -8, -251, 0).
object(o3385, tree).
at(o3385, -350, 306, 0).
object(o3386, van).
at(o3386, 329, 240, 0).
object(o3387, bench).
at(o3387, -268, 30, 0).
object(o3388, rock).
at(o3388, 86, -70, 0).
object(o3389, car).
at(o3389, 54, -73, 0).
object(o3390, truck).
at(o3390, 154, -147, 0).
object(o3391, person).
at(o3391, -302, 233, 0).
object(o3392, tree).
at(o3392, -20, 181, 0).
object(o3393, van).
at(o3393, 156, -93, 0).
object(o3394, bench).
at(o3394, -121, -356, 0).
object(o3395, rock).
at(o3395, 27, 155, 0).
object(o3396, car).
at(o3396, 265, -296, 0).
object(o3397, truck).
at(o3397, -10, 114, 0).
object(o3398, person).
at(o3398, -83, 319, 0).
object(o3399, tree).
at(o3399, -48, 155, 0).
object(o3400, van).
at(o3400, 102, 163, 0).
object(o3401, bench).
at(o3401, 167, -35, 0).
object(o3402, rock).
at(o3402, 174, -53, 0).
object(o3403, car).
at(o3403, 290, -19, 0).
object(o3404, truck).
at(o3404, 25, -81, 0).
object(o3405, person).
at(o3405, -383, 323, 0).
object(o3406, tree).
at(o3406, -227, 47, 0).
object(o3407, van).
at(o3407, 381, 37, 0).
object(o3408, bench).
at(o3408, -231, -100, 0).
object(o3409, rock).
at(o3409, -27, 276, 0).
object(o3410, car).
at(o3410, 377, 228, 0).
object(o3411, truck).
at(o3411, -370, -70, 0).
object(o3412, person).
at(o3412, -231, -178, 0).
object(o3413, tree).
at(o3413, -340, 184, 0).
object(o3414, van).
at(o3414, 149, -359, 0).
object(o3415, bench).
at(o3415, -71, -44, 0).
object(o3416, rock).
at(o3416, 234, 80, 0).
object(o3417, car).
at(o3417, 358, 278, 0).
object(o3418, truck).
at(o3418, 105, 265, 0).
object(o3419, person).
at(o3419, 86, -56, 0).
object(o3420, tree).
at(o3420, -306, -348, 0).
object(o3421, van).
at(o3421, 272, -166, 0).
object(o3422, bench).
at(o3422, 344, -40, 0).
object(o3423, rock).
at(o3423, -29, 318, 0).
object(o3424, car).
at(o3424, 49, 228, 0).
object(o3425, truck).
at(o3425, 286, -244, 0).
object(o3426, person).
at(o3426, -43, 332, 0).
object(o3427, tree).
at(o3427, -335, -96, 0).
object(o3428, van).
at(o3428, -276, 171, 0).
object(o3429, bench).
at(o3429, 192, 367, 0).
object(o3430, rock).
at(o3430, 331, 192, 0).
object(o3431, car).
at(o3431, 151, 247, 0).
object(o3432, truck).
at(o3432, -68, -50, 0).
object(o3433, person).
at(o3433, 171, -188, 0).
object(o3434, tree).
at(o3434, 229, -355, 0).
object(o3435, van).
at(o3435, 59, -63, 0).
object(o3436, bench).
at(o3436, -105, 333, 0).
object(o3437, rock).
at(o3437, -204, 25, 0).
object(o3438, car).
at(o3438, -375, -245, 0).
object(o3439, truck).
at(o3439, -266, -280, 0).
object(o3440, person).
at(o3440, -211, 338, 0).
object(o3441, tree).
at(o3441, 164, 398, 0).
object(o3442, van).
at(o3442, 349, 199, 0).
object(o3443, bench).
at(o3443, -57, -61, 0).
object(o3444, rock).
at(o3444, -52, 16, 0).
object(o3445, car).
at(o3445, -309, -226, 0).
object(o3446, truck).
at(o3446, 125, 392, 0).
object(o3447, person).
at(o3447, -374, -161, 0).
object(o3448, tree).
at(o3448, 205, -154, 0).
object(o3449, van).
at(o3449, 232, 278, 0).
object(o3450, bench).
at(o3450, -228, -131, 0).
object(o3451, rock).
at(o3451, -59, 317, 0).
object(o3452, car).
at(o3452, -137, -175, 0).
object(o3453, truck).
at(o3453, -12, 150, 0).
object(o3454, person).
at(o3454, 238, -38, 0).
object(o3455, tree).
at(o3455, 297, -176, 0).
object(o3456, van).
at(o3456, 230, -36, 0).
object(o3457, bench).
at(o3457, 390, -273, 0).
object(o3458, rock).
at(o3458, 276, -309, 0).
object(o3459, car).
at(o3459, -260, 191, 0).
object(o3460, truck).
at(o3460, 306, -138, 0).
object(o3461, person).
at(o3461, -237, 134, 0).
object(o3462, tree).
at(o3462, 236, -321, 0).
object(o3463, van).
at(o3463, -168, -207, 0).
object(o3464, bench).
at(o3464, -63, 114, 0).
object(o3465, rock).
at(o3465, 270, -90, 0).
object(o3466, car).
at(o3466, -37, -394, 0).
object(o3467, truck).
at(o3467, -2, -245, 0).
object(o3468, person).
at(o3468, -101, 308, 0).
object(o3469, tree).
at(o3469, 67, -87, 0).
object(o3470, van).
at(o3470, 246, -78, 0).
object(o3471, bench).
at(o3471, -231, -381, 0).
object(o3472, rock).
at(o3472, -384, -143, 0).
object(o3473, car).
at(o3473, -234, -326, 0).
object(o3474, truck).
at(o3474, -286, 341, 0).
object(o3475, person).
at(o3475, -183, 170, 0).
object(o3476, tree).
at(o3476, 289, 119, 0).
object(o3477, van).
at(o3477, -159, -265, 0).
object(o3478, bench).
at(o3478, 170, 103, 0).
object(o3479, rock).
at(o3479, 5, 182, 0).
object(o3480, car).
at(o3480, 315, -128, 0).
object(o3481, truck).
at(o3481, -181, -207, 0).
object(o3482, person).
at(o3482, -136, -264, 0).
object(o3483, tree).
at(o3483, 254, 190, 0).
object(o3484, van).
at(o3484, 271, -185, 0).
object(o3485, bench).
at(o3485, 117, 44, 0).
object(o3486, rock).
at(o3486, -256, -124, 0).
object(o3487, car).
at(o3487, -289, -226, 0).
object(o3488, truck).
at(o3488, 278, 70, 0).
object(o3489, person).
at(o3489, -62, -269, 0).
object(o3490, tree).
at(o3490, -98, -141, 0).
object(o3491, van).
at(o3491, 268, -214, 0).
object(o3492, bench).
at(o3492, 181, 15, 0).
object(o3493, rock).
at(o3493, -371, 298, 0).
object(o3494, car).
at(o3494, -316, 332, 0).
object(o3495, truck).
at(o3495, -286, 197, 0).
object(o3496, person).
at(o3496, -43, 181, 0).
object(o3497, tree).
at(o3497, -375, 219, 0).
object(o3498, van).
at(o3498, 370, -270, 0).
object(o3499, bench).
at(o3499, 256, 176, 0).
object(o3500, rock).
at(o3500, 303, -130, 0).
object(o3501, car).
at(o3501, -241, 232, 0).
object(o3502, truck).
at(o3502, -293, 65, 0).
object(o3503, person).
at(o3503, 154, -97, 0).
object(o3504, tree).
at(o3504, 14, 68, 0).
object(o3505, van).
at(o3505, -200, 156, 0).
object(o3506, bench).
at(o3506, 229, -208, 0).
object(o3507, rock).
at(o3507, 139, -368, 0).
object(o3508, car).
at(o3508, -128, 23, 0).
object(o3509, truck).
at(o3509, -319, -273, 0).
object(o3510, person).
at(o3510, 76, 144, 0).
object(o3511, tree).
at(o3511, 320, -353, 0).
object(o3512, van).
at(o3512, -179, -210, 0).
object(o3513, bench).
at(o3513, 103, 214, 0).
object(o3514, rock).
at(o3514, 317, -341, 0).
object(o3515, car).
at(o3515, -367, 272, 0).
object(o3516, truck).
at(o3516, 123, 28, 0).
object(o3517, person).
at(o3517, 16, 114, 0).
object(o3518, tree).
at(o3518, 67, 42, 0).
object(o3519, van).
at(o3519, -105, -145, 0).
object(o3520, bench).
at(o3520, 316, 127, 0).
object(o3521, rock).
at(o3521, 193, -190, 0).
object(o3522, car).
at(o3522, 137, -53, 0).
object(o3523, truck).
at(o3523, -18, -388, 0).
object(o3524, person).
at(o3524, 123, 161, 0).
object(o3525, tree).
at(o3525, -206, -349, 0).
object(o3526, van).
at(o3526, -199, 38, 0).
object(o3527, bench).
at(o3527, -228, 267, 0).
object(o3528, rock).
at(o3528, -130, 136, 0).
object(o3529, car).
at(o3529, -199, -351, 0).
object(o3530, truck).
at(o3530, -400, 187, 0).
object(o3531, person).
at(o3531, 49, -165, 0).
object(o3532, tree).
at(o3532, 387, 273, 0).
object(o3533, van).
at(o3533, 269, 7, 0).
object(o3534, bench).
at(o3534, 3, -249, 0).
object(o3535, rock).
at(o3535, -245, -329, 0).
object(o3536, car).
at(o3536, 278, -274, 0).
object(o3537, truck).
at(o3537, -71, -269, 0).
object(o3538, person).
at(o3538, -352, 363, 0).
object(o3539, tree).
at(o3539, 144, -120, 0).
object(o3540, van).
at(o3540, 218, -394, 0).
object(o3541, bench).
at(o3541, -102, -43, 0).
object(o3542, rock).
at(o3542, 62, -165, 0).
object(o3543, car).
at(o3543, 292, 129, 0).
object(o3544, truck).
at(o3544, -249, -341, 0).
object(o3545, person).
at(o3545, -18, 340, 0).
object(o3546, tree).
at(o3546, -213, 296, 0).
object(o3547, van).
at(o3547, 327, 291, 0).
object(o3548, bench).
at(o3548, 185, 82, 0).
object(o3549, rock).
at(o3549, 121, -355, 0).
object(o3550, car).
at(o3550, 121, -292, 0).
object(o3551, truck).
at(o3551, -147, 252, 0).
object(o3552, person).
at(o3552, 125, -304, 0).
object(o3553, tree).
at(o3553, -172, 275, 0).
object(o3554, van).
at(o3554, -326, 288, 0).
object(o3555, bench).
at(o3555, -243, 237, 0).
object(o3556, rock).
at(o3556, 395, 175, 0).
object(o3557, car).
at(o3557, 242, -366, 0).
object(o3558, truck).
at(o3558, -85, -148, 0).
object(o3559, person).
at(o3559, 331, -370, 0).
object(o3560, tree).
at(o3560, -51, -99, 0).
object(o3561, van).
at(o3561, -229, -312, 0).
object(o3562, bench).
at(o3562, 177, 10, 0).
object(o3563, rock).
at(o3563, 309, 306, 0).
object(o3564, car).
at(o3564, 120, 92, 0).
object(o3565, truck).
at(o3565, 366, 84, 0).
object(o3566, person).
at(o3566, -374, 305, 0).
object(o3567, tree).
at(o3567, -80, 24, 0).
object(o3568, van).
at(o3568, 229, -259, 0).
object(o3569, bench).
at(o3569, -186, 361, 0).
object(o3570, rock).
at(o3570, -195, 166, 0).
object(o3571, car).
at(o3571, -33, -289, 0).
object(o3572, truck).
at(o3572, 72, -92, 0).
object(o3573, person).
at(o3573, 279, -68, 0).
object(o3574, tree).
at(o3574, 167, -120, 0).
object(o3575, van).
at(o3575, 76, 321, 0).
object(o3576, bench).
at(o3576, 270, 245, 0).
object(o3577, rock).
at(o3577, -290, 234, 0).
object(o3578, car).
at(o3578, 161, -141, 0).
object(o3579, truck).
at(o3579, 122, 334, 0).
object(o3580, person).
at(o3580, -170, -117, 0).
object(o3581, tree).
at(o3581, 346, -389, 0).
object(o3582, van).
at(o3582, -44, -148, 0).
object(o3583, bench).
at(o3583, -245, 279, 0).
object(o3584, rock).
at(o3584, 347, 291, 0).
object(o3585, car).
at(o3585, 49, -213, 0).
object(o3586, truck).
at(o3586, -228, 178, 0).
object(o3587, person).
at(o3587, -207, 88, 0).
object(o3588, tree).
at(o3588, 121, 374, 0).
object(o3589, van).
at(o3589, -380, -23, 0).
object(o3590, bench).
at(o3590, -293, -117, 0).
object(o3591, rock).
at(o3591, 96, -28, 0).
object(o3592, car).
at(o3592, 53, -132, 0).
object(o3593, truck).
at(o3593, -192, 128, 0).
object(o3594, person).
at(o3594, -171, -118, 0).
object(o3595, tree).
at(o3595, 375, -200, 0).
object(o3596, van).
at(o3596, -131, -393, 0).
object(o3597, bench).
at(o3597, -15, -375, 0).
object(o3598, rock).
at(o3598, -197, -218, 0).
object(o3599, car).
at(o3599, 129, -150, 0).
object(o3600, truck).
at(o3600, 13, 9, 0).
object(o3601, person).
at(o3601, -226, -109, 0).
object(o3602, tree).
at(o3602, 266, 256, 0).
object(o3603, van).
at(o3603, -83, 360, 0).
object(o3604, bench).
at(o3604, 335, -119, 0).
object(o3605, rock).
at(o3605, -70, -8, 0).
object(o3606, car).
at(o3606, 270, -49, 0).
object(o3607, truck).
at(o3607, -46, -94, 0).
object(o3608, person).
at(o3608, -144, -313, 0).
object(o3609, tree).
at(o3609, -326, 387, 0).
object(o3610, van).
at(o3610, -188, 321, 0).
object(o3611, bench).
at(o3611, -135, 226, 0).
object(o3612, rock).
at(o3612, -342, 78, 0).
object(o3613, car).
at(o3613, 29, -150, 0).
object(o3614, truck).
at(o3614, 306, 326, 0).
object(o3615, person).
at(o3615, -77, -163, 0).
object(o3616, tree).
at(o3616, 386, -77, 0).
object(o3617, van).
at(o3617, 236, 151, 0).
object(o3618, bench).
at(o3618, 280, 303, 0).
object(o3619, rock).
at(o3619, 75, 72, 0).
object(o3620, car).
at(o3620, 303, 272, 0).
object(o3621, truck).
at(o3621, 256, -74, 0).
object(o3622, person).
at(o3622, 167, 241, 0).
object(o3623, tree).
at(o3623, -102, -342, 0).
object(o3624, van).
at(o3624, -197, 84, 0).
object(o3625, bench).
at(o3625, -71, 314, 0).
object(o3626, rock).
at(o3626, -175, -230, 0).
object(o3627, car).
at(o3627, -20, 384, 0).
object(o3628, truck).
at(o3628, 136, 364, 0).
object(o3629, person).
at(o3629, -18, -282, 0).
object(o3630, tree).
at(o3630, 62, -254, 0).
object(o3631, van).
at(o3631, 123, 181, 0).
object(o3632, bench).
at(o3632, -40, -170, 0).
object(o3633, rock).
at(o3633, 362, -382, 0).
object(o3634, car).
at(o3634, -165, 301, 0).
object(o3635, truck).
at(o3635, -324, -147, 0).
object(o3636, person).
at(o3636, -7, -325, 0).
object(o3637, tree).
at(o3637, 345, 382, 0).
object(o3638, van).
at(o3638, 247, -42, 0).
object(o3639, bench).
at(o3639, -162, 121, 0).
object(o3640, rock).
at(o3640, 184, 347, 0).
object(o3641, car).
at(o3641, 50, -38, 0).
object(o3642, truck).
at(o3642, -148, 360, 0).
object(o3643, person).
at(o3643, 297, 16, 0).
object(o3644, tree).
at(o3644, -324, 146, 0).
object(o3645, van).
at(o3645, -342, 12, 0).
object(o3646, bench).
at(o3646, 339, -349, 0).
object(o3647, rock).
at(o3647, -174, -396, 0).
object(o3648, car).
at(o3648, 354, -148, 0).
object(o3649, truck).
at(o3649, 40, 314, 0).
object(o3650, person).
at(o3650, 210, 361, 0).
object(o3651, tree).
at(o3651, 68, -284, 0).
object(o3652, van).
at(o3652, -1, -97, 0).
object(o3653, bench).
at(o3653, -142, 123, 0).
object(o3654, rock).
at(o3654, -175, -270, 0).
object(o3655, car).
at(o3655, -238, -81, 0).
object(o3656, truck).
at(o3656, -59, -216, 0).
object(o3657, person).
at(o3657, -225, 10, 0).
object(o3658, tree).
at(o3658, -280, -372, 0).
object(o3659, van).
at(o3659, 306, 282, 0).
object(o3660, bench).
at(o3660, -285, -35, 0).
object(o3661, rock).
at(o3661, -281, -95, 0).
object(o3662, car).
at(o3662, -108, 388, 0).
object(o3663, truck).
at(o3663, -389, 12, 0).
object(o3664, person).
at(o3664, -147, 372, 0).
object(o3665, tree).
at(o3665, -231, 139, 0).
object(o3666, van).
at(o3666, -74, 189, 0).
object(o3667, bench).
at(o3667, 114, 386, 0).
object(o3668, rock).
at(o3668, 378, -347, 0).
object(o3669, car).
at(o3669, 297, -12, 0).
object(o3670, truck).
at(o3670, -250, -317, 0).
object(o3671, person).
at(o3671, -180, -34, 0).
object(o3672, tree).
at(o3672, 168, 244, 0).
object(o3673, van).
at(o3673, 383, -236, 0).
object(o3674, bench).
at(o3674, -127, 370, 0).
object(o3675, rock).
at(o3675, 395, 276, 0).
object(o3676, car).
at(o3676, -223, -326, 0).
object(o3677, truck).
at(o3677, 271, 162, 0).
object(o3678, person).
at(o3678, -239, -68, 0).
object(o3679, tree).
at(o3679, -314, -312, 0).
object(o3680, van).
at(o3680, 141, -267, 0).
object(o3681, bench).
at(o3681, -173, 319, 0).
object(o3682, rock).
at(o3682, 248, -21, 0).
object(o3683, car).
at(o3683, -245, 256, 0).
object(o3684, truck).
at(o3684, -220, -40, 0).
object(o3685, person).
at(o3685, -181, 185, 0).
object(o3686, tree).
at(o3686, 232, 49, 0).
object(o3687, van).
at(o3687, -222, -350, 0).
object(o3688, bench).
at(o3688, -330, 262, 0).
object(o3689, rock).
at(o3689, 220, 12, 0).
object(o3690, car).
at(o3690, -96, 132, 0).
object(o3691, truck).
at(o3691, -342, -158, 0).
object(o3692, person).
at(o3692, -240, 93, 0).
object(o3693, tree).
at(o3693, 62, -379, 0).
object(o3694, van).
at(o3694, 18, 81, 0).
object(o3695, bench).
at(o3695, 160, 58, 0).
object(o3696, rock).
at(o3696, 121, 260, 0).
object(o3697, car).
at(o3697, 286, 310, 0).
object(o3698, truck).
at(o3698, -365, -119, 0).
object(o3699, person).
at(o3699, 43, 270, 0).
object(o3700, tree).
at(o3700, -22, 326, 0).
object(o3701, van).
at(o3701, 305, 176, 0).
object(o3702, bench).
at(o3702, -76, -294, 0).
object(o3703, rock).
at(o3703, -330, -368, 0).
object(o3704, car).
at(o3704, -290, -351, 0).
object(o3705, truck).
at(o3705, -94, -77, 0).
object(o3706, person).
at(o3706, -236, -97, 0).
object(o3707, tree).
at(o3707, 326, 386, 0).
object(o3708, van).
at(o3708, 50, 322, 0).
object(o3709, bench).
at(o3709, -73, -184, 0).
object(o3710, rock).
at(o3710, -246, -189, 0).
object(o3711, car).
at(o3711, 215, 62, 0).
object(o3712, truck).
at(o3712, 103, -374, 0).
object(o3713, person).
at(o3713, -195, 23, 0).
object(o3714, tree).
at(o3714, 194, 72, 0).
object(o3715, van).
at(o3715, 239, 268, 0).
object(o3716, bench).
at(o3716, 4, 385, 0).
object(o3717, rock).
at(o3717, -336, 390, 0).
object(o3718, car).
at(o3718, -166, -232, 0).
object(o3719, truck).
at(o3719, 262, -88, 0).
object(o3720, person).
at(o3720, -108, 344, 0).
object(o3721, tree).
at(o3721, 331, 62, 0).
object(o3722, van).
at(o3722, -195, -20, 0).
object(o3723, bench).
at(o3723, 190, 155, 0).
object(o3724, rock).
at(o3724, -100, -227, 0).
object(o3725, car).
at(o3725, 79, -386, 0).
object(o3726, truck).
at(o3726, -256, 60, 0).
object(o3727, person).
at(o3727, -273, -333, 0).
object(o3728, tree).
at(o3728, 155, -375, 0).
object(o3729, van).
at(o3729, -320, 364, 0).
object(o3730, bench).
at(o3730, 191, 132, 0).
object(o3731, rock).
at(o3731, -280, -45, 0).
object(o3732, car).
at(o3732, -84, -273, 0).
object(o3733, truck).
at(o3733, 217, -244, 0).
object(o3734, person).
at(o3734, -379, 16, 0).
object(o3735, tree).
at(o3735, -71, 22, 0).
object(o3736, van).
at(o3736, 74, -49, 0).
object(o3737, bench).
at(o3737, -163, -390, 0).
object(o3738, rock).
at(o3738, 369, -110, 0).
object(o3739, car).
at(o3739, 337, 80, 0).
object(o3740, truck).
at(o3740, -233, -16, 0).
object(o3741, person).
at(o3741, -264, 101, 0).
object(o3742, tree).
at(o3742, -195, -308, 0).
object(o3743, van).
at(o3743, 277, 189, 0).
object(o3744, bench).
at(o3744, 274, 346, 0).
object(o3745, rock).
at(o3745, -295, -142, 0).
object(o3746, car).
at(o3746, -317, 163, 0).
object(o3747, truck).
at(o3747, 156, 49, 0).
object(o3748, person).
at(o3748, 283, 163, 0).
object(o3749, tree).
at(o3749, -148, -235, 0).
object(o3750, van).
at(o3750, 62, 157, 0).
object(o3751, bench).
at(o3751, 326, 294, 0).
object(o3752, rock).
at(o3752, -75, 337, 0).
object(o3753, car).
at(o3753, -31, -205, 0).
object(o3754, truck).
at(o3754, 189, -344, 0).
object(o3755, person).
at(o3755, -62, -27, 0).
object(o3756, tree).
at(o3756, -236, 272, 0).
object(o3757, van).
at(o3757, 176, -22, 0).
object(o3758, bench).
at(o3758, -138, -74, 0).
object(o3759, rock).
at(o3759, 187, -170, 0).
object(o3760, car).
at(o3760, -43, 296, 0).
object(o3761, truck).
at(o3761, -5, -187, 0).
object(o3762, person).
at(o3762, -87, 171, 0).
object(o3763, tree).
at(o3763, 366, -274, 0).
object(o3764, van).
at(o3764, -114, -384, 0).
object(o3765, bench).
at(o3765, -99, -192, 0).
object(o3766, rock).
at(o3766, 74, 186, 0).
object(o3767, car).
at(o3767, 225, -212, 0).
object(o3768, truck).
at(o3768, 157, -243, 0).
object(o3769, person).
at(o3769, 278, -51, 0).
object(o3770, tree).
at(o3770, -92, -356, 0).
object(o3771, van).
at(o3771, 87, -380, 0).
object(o3772, bench).
at(o3772, -221, 181, 0).
object(o3773, rock).
at(o3773, -126, 333, 0).
object(o3774, car).
at(o3774, -319, -376, 0).
object(o3775, truck).
at(o3775, -400, -338, 0).
object(o3776, person).
at(o3776, -133, 21, 0).
object(o3777, tree).
at(o3777, 87, -234, 0).
object(o3778, van).
at(o3778, 185, -145, 0).
object(o3779, bench).
at(o3779, -262, 238, 0).
object(o3780, rock).
at(o3780, -52, 274, 0).
object(o3781, car).
at(o3781, 300, -246, 0).
object(o3782, truck).
at(o3782, 378, -330, 0).
object(o3783, person).
at(o3783, -377, -384, 0).
object(o3784, tree).
at(o3784, -52, 301, 0).
object(o3785, van).
at(o3785, 140, 110, 0).
object(o3786, bench).
at(o3786, 108, -312, 0).
object(o3787, rock).
at(o3787, 163, -225, 0).
object(o3788, car).
at(o3788, 375, -141, 0).
object(o3789, truck).
at(o3789, 267, 221, 0).
object(o3790, person).
at(o3790, 49, 122, 0).
object(o3791, tree).
at(o3791, 251, 8, 0).
object(o3792, van).
at(o3792, 181, 63, 0).
object(o3793, bench).
at(o3793, 195, 134, 0).
object(o3794, rock).
at(o3794, -157, -51, 0).
object(o3795, car).
at(o3795, 341, 280, 0).
object(o3796, truck).
at(o3796, 63, 38, 0).
object(o3797, person).
at(o3797, -164, -380, 0).
object(o3798, tree).
at(o3798, -29, -92, 0).
object(o3799, van).
at(o3799, 379, -156, 0).
object(o3800, bench).
at(o3800, 22, 66, 0).
object(o3801, rock).
at(o3801, -204, 38, 0).
object(o3802, car).
at(o3802, -344, -68, 0).
object(o3803, truck).
at(o3803, -242, 32, 0).
object(o3804, person).
at(o3804, 239, 252, 0).
object(o3805, tree).
at(o3805, -370, -167, 0).
object(o3806, van).
at(o3806, -132, 79, 0).
object(o3807, bench).
at(o3807, 273, -356, 0).
object(o3808, rock).
at(o3808, -132, -355, 0).
object(o3809, car).
at(o3809, 88, 43, 0).
object(o3810, truck).
at(o3810, -16, -252, 0).
object(o3811, person).
at(o3811, 345, 334, 0).
object(o3812, tree).
at(o3812, 234, -195, 0).
object(o3813, van).
at(o3813, 182, 234, 0).
object(o3814, bench).
at(o3814, -362, 100, 0).
object(o3815, rock).
at(o3815, -238, 342, 0).
object(o3816, car).
at(o3816, -316, 245, 0).
object(o3817, truck).
at(o3817, -209, 349, 0).
object(o3818, person).
at(o3818, 2, 32, 0).
object(o3819, tree).
at(o3819, -182, -135, 0).
object(o3820, van).
at(o3820, -30, -242, 0).
object(o3821, bench).
at(o3821, 54, 325, 0).
object(o3822, rock).
at(o3822, -207, 224, 0).
object(o3823, car).
at(o3823, -209, 83, 0).
object(o3824, truck).
at(o3824, -220, 110, 0).
object(o3825, person).
at(o3825, 59, 25, 0).
object(o3826, tree).
at(o3826, 180, 258, 0).
object(o3827, van).
at(o3827, -294, 31, 0).
object(o3828, bench).
at(o3828, -368, 66, 0).
object(o3829, rock).
at(o3829, -103, -308, 0).
object(o3830, car).
at(o3830, -97, 123, 0).
object(o3831, truck).
at(o3831, 288, -29, 0).
object(o3832, person).
at(o3832, -99, 37, 0).
object(o3833, tree).
at(o3833, 241, 249, 0).
object(o3834, van).
at(o3834, 361, 345, 0).
object(o3835, bench).
at(o3835, 394, 228, 0).
object(o3836, rock).
at(o3836, -325, -356, 0).
object(o3837, car).
at(o3837, 371, -303, 0).
object(o3838, truck).
at(o3838, 17, 299, 0).
object(o3839, person).
at(o3839, 255, -276, 0).
object(o3840, tree).
at(o3840, -380, -4, 0).
object(o3841, van).
at(o3841, -290, -91, 0).
object(o3842, bench).
at(o3842, 275, -139, 0).
object(o3843, rock).
at(o3843, -90, 329, 0).
object(o3844, car).
at(o3844, 358, -81, 0).
object(o3845, truck).
at(o3845, -31, -106, 0).
object(o3846, person).
at(o3846, 395, -298, 0).
object(o3847, tree).
at(o3847, -29, 51, 0).
object(o3848, van).
at(o3848, 19, -38, 0).
object(o3849, bench).
at(o3849, -258, -213, 0).
object(o3850, rock).
at(o3850, 331, 288, 0).
object(o3851, car).
at(o3851, 351, 245, 0).
object(o3852, truck).
at(o3852, 396, -17, 0).
object(o3853, person).
at(o3853, -27, 87, 0).
object(o3854, tree).
at(o3854, -313, -210, 0).
object(o3855, van).
at(o3855, -69, -378, 0).
object(o3856, bench).
at(o3856, -186, 180, 0).
object(o3857, rock).
at(o3857, 225, 188, 0).
object(o3858, car).
at(o3858, 55, -146, 0).
object(o3859, truck).
at(o3859, 377, -87, 0).
object(o3860, person).
at(o3860, -5, 305, 0).
object(o3861, tree).
at(o3861, -278, 372, 0).
object(o3862, van).
at(o3862, -342, -290, 0).
object(o3863, bench).
at(o3863, 179, 120, 0).
object(o3864, rock).
at(o3864, 316, -115, 0).
object(o3865, car).
at(o3865, 386, 377, 0).
object(o3866, truck).
at(o3866, -6, 195, 0).
object(o3867, person).
at(o3867, -310, 150, 0).
object(o3868, tree).
at(o3868, -315, 194, 0).
object(o3869, van).
at(o3869, -366, 158, 0).
object(o3870, bench).
at(o3870, 170, 82, 0).
object(o3871, rock).
at(o3871, 339, 289, 0).
object(o3872, car).
at(o3872, -14, -322, 0).
object(o3873, truck).
at(o3873, 103, 133, 0).
object(o3874, person).
at(o3874, 16, 95, 0).
object(o3875, tree).
at(o3875, -145, 343, 0).
object(o3876, van).
at(o3876, 240, -13, 0).
object(o3877, bench).
at(o3877, -38, 244, 0).
object(o3878, rock).
at(o3878, 92, -283, 0).
object(o3879, car).
at(o3879, 384, 387, 0).
object(o3880, truck).
at(o3880, 301, -380, 0).
object(o3881, person).
at(o3881, 131, 339, 0).
object(o3882, tree).
at(o3882, 181, -147, 0).
object(o3883, van).
at(o3883, 249, -367, 0).
object(o3884, bench).
at(o3884, 104, -280, 0).
object(o3885, rock).
at(o3885, 80, -11, 0).
object(o3886, car).
at(o3886, -329, -16, 0).
object(o3887, truck).
at(o3887, -161, 341, 0).
object(o3888, person).
at(o3888, 0, -18, 0).
object(o3889, tree).
at(o3889, -310, -180, 0).
object(o3890, van).
at(o3890, 174, -314, 0).
object(o3891, bench).
at(o3891, -139, 53, 0).
object(o3892, rock).
at(o3892, -247, 246, 0).
object(o3893, car).
at(o3893, 246, -100, 0).
object(o3894, truck).
at(o3894, 7, -138, 0).
object(o3895, person).
at(o3895, 324, -174, 0).
object(o3896, tree).
at(o3896, 221, 390, 0).
object(o3897, van).
at(o3897, 167, 264, 0).
object(o3898, bench).
at(o3898, -149, 144, 0).
object(o3899, rock).
at(o3899, -196, -63, 0).
object(o3900, car).
at(o3900, 50, -118, 0).
object(o3901, truck).
at(o3901, -1, 149, 0).
object(o3902, person).
at(o3902, 157, 29, 0).
object(o3903, tree).
at(o3903, -283, -359, 0).
object(o3904, van).
at(o3904, -49, 385, 0).
object(o3905, bench).
at(o3905, 48, -9, 0).
object(o3906, rock).
at(o3906, 329, -254, 0).
object(o3907, car).
at(o3907, -249, -32, 0).
object(o3908, truck).
at(o3908, 281, -367, 0).
object(o3909, person).
at(o3909, -270, 311, 0).
object(o3910, tree).
at(o3910, -165, 136, 0).
object(o3911, van).
at(o3911, -254, 195, 0).
object(o3912, bench).
at(o3912, 108, 262, 0).
object(o3913, rock).
at(o3913, 264, -228, 0).
object(o3914, car).
at(o3914, 95, 119, 0).
object(o3915, truck).
at(o3915, -145, -39, 0).
object(o3916, person).
at(o3916, -361, -99, 0).
object(o3917, tree).
at(o3917, 12, -171, 0).
object(o3918, van).
at(o3918, 124, 180, 0).
object(o3919, bench).
at(o3919, -215, 270, 0).
object(o3920, rock).
at(o3920, 188, -356, 0).
object(o3921, car).
at(o3921, -323, -143, 0).
object(o3922, truck).
at(o3922, 212, -121, 0).
object(o3923, person).
at(o3923, 321, 365, 0).
object(o3924, tree).
at(o3924, 334, -130, 0).
object(o3925, van).
at(o3925, -363, -62, 0).
object(o3926, bench).
at(o3926, -180, 176, 0).
object(o3927, rock).
at(o3927, -228, 203, 0).
object(o3928, car).
at(o3928, 145, 117, 0).
object(o3929, truck).
at(o3929, -397, 354, 0).
object(o3930, person).
at(o3930, -271, 62, 0).
object(o3931, tree).
at(o3931, -31, 357, 0).
object(o3932, van).
at(o3932, 373, 75, 0).
object(o3933, bench).
at(o3933, -141, -223, 0).
object(o3934, rock).
at(o3934, 312, 233, 0).
object(o3935, car).
at(o3935, -238, 188, 0).
object(o3936, truck).
at(o3936, 212, -166, 0).
object(o3937, person).
at(o3937, 230, -258, 0).
object(o3938, tree).
at(o3938, 257, 24, 0).
object(o3939, van).
at(o3939, 288, -187, 0).
object(o3940, bench).
at(o3940, 399, -140, 0).
object(o3941, rock).
at(o3941, -351, -136, 0).
object(o3942, car).
at(o3942, -386, -36, 0).
object(o3943, truck).
at(o3943, -259, 342, 0).
object(o3944, person).
at(o3944, -69, 347, 0).
object(o3945, tree).
at(o3945, 8, -93, 0).
object(o3946, van).
at(o3946, 229, -190, 0).
object(o3947, bench).
at(o3947, -355, 340, 0).
object(o3948, rock).
at(o3948, -254, 250, 0).
object(o3949, car).
at(o3949, -233, -13, 0).
object(o3950, truck).
at(o3950, 187, 62, 0).
object(o3951, person).
at(o3951, 159, 126, 0).
object(o3952, tree).
at(o3952, -8, 306, 0).
object(o3953, van).
at(o3953, 242, 311, 0).
object(o3954, bench).
at(o3954, -57, -92, 0).
object(o3955, rock).
at(o3955, -370, 84, 0).
object(o3956, car).
at(o3956, -335, -144, 0).
object(o3957, truck).
at(o3957, -372, 332, 0).
object(o3958, person).
at(o3958, 354, 221, 0).
object(o3959, tree).
at(o3959, 95, 225, 0).
object(o3960, van).
at(o3960, -101, -53, 0).
object(o3961, bench).
at(o3961, 265, 151, 0).
object(o3962, rock).
at(o3962, 199, -368, 0).
object(o3963, car).
at(o3963, -125, 303, 0).
object(o3964, truck).
at(o3964, -297, -123, 0).
object(o3965, person).
at(o3965, -306, 25, 0).
object(o3966, tree).
at(o3966, 99, 318, 0).
object(o3967, van).
at(o3967, -149, 219, 0).
object(o3968, bench).
at(o3968, 51, -254, 0).
object(o3969, rock).
at(o3969, 395, 49, 0).
object(o3970, car).
at(o3970, -41, -317, 0).
object(o3971, truck).
at(o3971, 274, 167, 0).
object(o3972, person).
at(o3972, -210, -136, 0).
object(o3973, tree).
at(o3973, 44, 179, 0).
object(o3974, van).
at(o3974, 178, -130, 0).
object(o3975, bench).
at(o3975, 125, 65, 0).
object(o3976, rock).
at(o3976, 85, 59, 0).
object(o3977, car).
at(o3977, -152, 55, 0).
object(o3978, truck).
at(o3978, 222, -247, 0).
object(o3979, person).
at(o3979, -45, 307, 0).
object(o3980, tree).
at(o3980, 318, 373, 0).
object(o3981, van).
at(o3981, 142, 275, 0).
object(o3982, bench).
at(o3982, 393, -235, 0).
object(o3983, rock).
at(o3983, 110, -193, 0).
object(o3984, car).
at(o3984, 287, -92, 0).
object(o3985, truck).
at(o3985, 27, -365, 0).
object(o3986, person).
at(o3986, -301, 28, 0).
object(o3987, tree).
at(o3987, -293, -65, 0).
object(o3988, van).
at(o3988, -153, -158, 0).
object(o3989, bench).
at(o3989, 128, -266, 0).
object(o3990, rock).
at(o3990, 153, -201, 0).
object(o3991, car).
at(o3991, -291, -297, 0).
object(o3992, truck).
at(o3992, 187, 130, 0).
object(o3993, person).
at(o3993, -295, 387, 0).
object(o3994, tree).
at(o3994, -357, 330, 0).
object(o3995, van).
at(o3995, -5, -45, 0).
object(o3996, bench).
at(o3996, 19, 113, 0).
object(o3997, rock).
at(o3997, 144, -16, 0).
object(o3998, car).
at(o3998, 23, -269, 0).
object(o3999, truck).
at(o3999, 183, -336, 0).
object(o4000, person).
at(o4000, -63, 95, 0).
object(o4001, tree).
at(o4001, 307, 184, 0).
object(o4002, van).
at(o4002, -108, 122, 0).
object(o4003, bench).
at(o4003, -41, -210, 0).
object(o4004, rock).
at(o4004, -64, -20, 0).
object(o4005, car).
at(o4005, -190, 103, 0).
object(o4006, truck).
at(o4006, 361, 383, 0).
object(o4007, person).
at(o4007, -390, 146, 0).
object(o4008, tree).
at(o4008, -263, -103, 0).
object(o4009, van).
at(o4009, -50, -208, 0).
object(o4010, bench).
at(o4010, -135, 54, 0).
object(o4011, rock).
at(o4011, -236, -141, 0).
object(o4012, car).
at(o4012, -234, -151, 0).
object(o4013, truck).
at(o4013, 217, -168, 0).
object(o4014, person).
at(o4014, -361, -294, 0).
object(o4015, tree).
at(o4015, -99, -342, 0).
object(o4016, van).
at(o4016, -331, 67, 0).
object(o4017, bench).
at(o4017, -7, 242, 0).
object(o4018, rock).
at(o4018, 332, -6, 0).
object(o4019, car).
at(o4019, 363, 152, 0).
object(o4020, truck).
at(o4020, 84, -392, 0).
object(o4021, person).
at(o4021, 98, 375, 0).
object(o4022, tree).
at(o4022, -205, -235, 0).
object(o4023, van).
at(o4023, -50, -342, 0).
object(o4024, bench).
at(o4024, -64, -351, 0).
object(o4025, rock).
at(o4025, -222, 227, 0).
object(o4026, car).
at(o4026, -188, 160, 0).
object(o4027, truck).
at(o4027, 377, -22, 0).
object(o4028, person).
at(o4028, 101, -249, 0).
object(o4029, tree).
at(o4029, -7, -310, 0).
object(o4030, van).
at(o4030, 181, 103, 0).
object(o4031, bench).
at(o4031, -227, -372, 0).
object(o4032, rock).
at(o4032, 122, -233, 0).
object(o4033, car).
at(o4033, -239, -129, 0).
object(o4034, truck).
at(o4034, 313, 102, 0).
object(o4035, person).
at(o4035, 215, -359, 0).
object(o4036, tree).
at(o4036, -295, -224, 0).
object(o4037, van).
at(o4037, -200, 205, 0).
object(o4038, bench).
at(o4038, -337, -271, 0).
object(o4039, rock).
at(o4039, 177, -345, 0).
object(o4040, car).
at(o4040, -117, 123, 0).
object(o4041, truck).
at(o4041, 254, -178, 0).
object(o4042, person).
at(o4042, 45, 395, 0).
object(o4043, tree).
at(o4043, -346, -69, 0).
object(o4044, van).
at(o4044, 129, -202, 0).
object(o4045, bench).
at(o4045, -270, -388, 0).
object(o4046, rock).
at(o4046, 148, 128, 0).
object(o4047, car).
at(o4047, -368, -371, 0).
object(o4048, truck).
at(o4048, 284, -236, 0).
object(o4049, person).
at(o4049, -179, -55, 0).
object(o4050, tree).
at(o4050, -194, 398, 0).
object(o4051, van).
at(o4051, 344, 217, 0).
object(o4052, bench).
at(o4052, -23, 195, 0).
object(o4053, rock).
at(o4053, -15, -394, 0).
object(o4054, car).
at(o4054, 4, 391, 0).
object(o4055, truck).
at(o4055, -17, 130, 0).
object(o4056, person).
at(o4056, -92, -172, 0).
object(o4057, tree).
at(o4057, 157, -263, 0).
object(o4058, van).
at(o4058, -40, 384, 0).
object(o4059, bench).
at(o4059, -322, 228, 0).
object(o4060, rock).
at(o4060, -112, 109, 0).
object(o4061, car).
at(o4061, 122, 57, 0).
object(o4062, truck).
at(o4062, -201, -195, 0).
object(o4063, person).
at(o4063, -199, -243, 0).
object(o4064, tree).
at(o4064, 240, -331, 0).
object(o4065, van).
at(o4065, -148, -208, 0).
object(o4066, bench).
at(o4066, -304, 152, 0).
object(o4067, rock).
at(o4067, 128, 60, 0).
object(o4068, car).
at(o4068, 341, 88, 0).
object(o4069, truck).
at(o4069, -368, 166, 0).
object(o4070, person).
at(o4070, 386, -53, 0).
object(o4071, tree).
at(o4071, -65, 311, 0).
object(o4072, van).
at(o4072, 79, 299, 0).
object(o4073, bench).
at(o4073, -33, 373, 0).
object(o4074, rock).
at(o4074, -372, 63, 0).
object(o4075, car).
at(o4075, -227, -101, 0).
object(o4076, truck).
at(o4076, 39, 150, 0).
object(o4077, person).
at(o4077, 305, -392, 0).
object(o4078, tree).
at(o4078, 242, 295, 0).
object(o4079, van).
at(o4079, -114, -282, 0).
object(o4080, bench).
at(o4080, -255, 189, 0).
object(o4081, rock).
at(o4081, -398, -115, 0).
object(o4082, car).
at(o4082, -79, 124, 0).
object(o4083, truck).
at(o4083, 316, 70, 0).
object(o4084, person).
at(o4084, -14, -358, 0).
object(o4085, tree).
at(o4085, -325, 285, 0).
object(o4086, van).
at(o4086, -45, 391, 0).
object(o4087, bench).
at(o4087, -182, 312, 0).
object(o4088, rock).
at(o4088, -219, 222, 0).
object(o4089, car).
at(o4089, 302, 286, 0).
object(o4090, truck).
at(o4090, 95, 27, 0).
object(o4091, person).
at(o4091, 108, 83, 0).
object(o4092, tree).
at(o4092, -43, -45, 0).
object(o4093, van).
at(o4093, 13, -231, 0).
object(o4094, bench).
at(o4094, 322, -74, 0).
object(o4095, rock).
at(o4095, 43, 22, 0).
object(o4096, car).
at(o4096, -196, -130, 0).
object(o4097, truck).
at(o4097, 327, 15, 0).
object(o4098, person).
at(o4098, 375, 120, 0).
object(o4099, tree).
at(o4099, -246, -1, 0).
object(o4100, van).
at(o4100, 49, 64, 0).
object(o4101, bench).
at(o4101, 267, -90, 0).
object(o4102, rock).
at(o4102, -164, 182, 0).
object(o4103, car).
at(o4103, 287, 192, 0).
object(o4104, truck).
at(o4104, 194, 205, 0).
object(o4105, person).
at(o4105, 224, 389, 0).
object(o4106, tree).
at(o4106, -326, 81, 0).
object(o4107, van).
at(o4107, -122, -353, 0).
object(o4108, bench).
at(o4108, 4, -331, 0).
object(o4109, rock).
at(o4109, 398, -115, 0).
object(o4110, car).
at(o4110, 274, 324, 0).
object(o4111, truck).
at(o4111, -38, 221, 0).
object(o4112, person).
at(o4112, -90, 227, 0).
object(o4113, tree).
at(o4113, 281, 347, 0).
object(o4114, van).
at(o4114, 368, 61, 0).
object(o4115, bench).
at(o4115, 136, 242, 0).
object(o4116, rock).
at(o4116, -248, -342, 0).
object(o4117, car).
at(o4117, 299, -300, 0).
object(o4118, truck).
at(o4118, 109, -395, 0).
object(o4119, person).
at(o4119, 8, -49, 0).
object(o4120, tree).
at(o4120, 288, 390, 0).
object(o4121, van).
at(o4121, -359, 4, 0).
object(o4122, bench).
at(o4122, -188, -213, 0).
object(o4123, rock).
at(o4123, -370, 374, 0).
object(o4124, car).
at(o4124, 258, 137, 0).
object(o4125, truck).
at(o4125, 122, -250, 0).
object(o4126, person).
at(o4126, 182, 184, 0).
object(o4127, tree).
at(o4127, 286, -137, 0).
object(o4128, van).
at(o4128, 246, -100, 0).
object(o4129, bench).
at(o4129, -371, -224, 0).
object(o4130, rock).
at(o4130, 301, 14, 0).
object(o4131, car).
at(o4131, 128, 295, 0).
object(o4132, truck).
at(o4132, -274, 150, 0).
object(o4133, person).
at(o4133, -117, 230, 0).
object(o4134, tree).
at(o4134, -318, 139, 0).
object(o4135, van).
at(o4135, -112, -39, 0).
object(o4136, bench).
at(o4136, -295, 266, 0).
object(o4137, rock).
at(o4137, -18, -25, 0).
object(o4138, car).
at(o4138, 27, -25, 0).
object(o4139, truck).
at(o4139, -48, 220, 0).
object(o4140, person).
at(o4140, -258, 170, 0).
object(o4141, tree).
at(o4141, -295, -198, 0).
object(o4142, van).
at(o4142, 279, 215, 0).
object(o4143, bench).
at(o4143, -355, -130, 0).
object(o4144, rock).
at(o4144, -348, 53, 0).
object(o4145, car).
at(o4145, 159, 116, 0).
object(o4146, truck).
at(o4146, 331, 111, 0).
object(o4147, person).
at(o4147, 305, 84, 0).
object(o4148, tree).
at(o4148, 381, -81, 0).
object(o4149, van).
at(o4149, 214, 396, 0).
object(o4150, bench).
at(o4150, 250, -6, 0).
object(o4151, rock).
at(o4151, -125, -262, 0).
object(o4152, car).
at(o4152, 344, 44, 0).
object(o4153, truck).
at(o4153, -264, -1, 0).
object(o4154, person).
at(o4154, 35, -239, 0).
object(o4155, tree).
at(o4155, -330, -360, 0).
object(o4156, van).
at(o4156, -246, 241, 0).
object(o4157, bench).
at(o4157, -42, -277, 0).
object(o4158, rock).
at(o4158, -96, -214, 0).
object(o4159, car).
at(o4159, 212, 297, 0).
object(o4160, truck).
at(o4160, 253, -324, 0).
object(o4161, person).
at(o4161, 201, -165, 0).
object(o4162, tree).
at(o4162, 255, -54, 0).
object(o4163, van).
at(o4163, -362, 284, 0).
object(o4164, bench).
at(o4164, 52, 321, 0).
object(o4165, rock).
at(o4165, 190, -59, 0).
object(o4166, car).
at(o4166, -112, -170, 0).
object(o4167, truck).
at(o4167, -334, -231, 0).
object(o4168, person).
at(o4168, 347, -196, 0).
object(o4169, tree).
at(o4169, 97, 183, 0).
object(o4170, van).
at(o4170, -284, 369, 0).
object(o4171, bench).
at(o4171, 117, -244, 0).
object(o4172, rock).
at(o4172, 229, -363, 0).
object(o4173, car).
at(o4173, 66, -118, 0).
object(o4174, truck).
at(o4174, -262, 6, 0).
object(o4175, person).
at(o4175, -383, 94, 0).
object(o4176, tree).
at(o4176, -72, -210, 0).
object(o4177, van).
at(o4177, -238, -66, 0).
object(o4178, bench).
at(o4178, 150, 158, 0).
object(o4179, rock).
at(o4179, -147, -341, 0).
object(o4180, car).
at(o4180, 204, -51, 0).
object(o4181, truck).
at(o4181, -317, -153, 0).
object(o4182, person).
at(o4182, -152, 41, 0).
object(o4183, tree).
at(o4183, -84, -195, 0).
object(o4184, van).
at(o4184, 312, 235, 0).
object(o4185, bench).
at(o4185, -350, 12, 0).
object(o4186, rock).
at(o4186, 336, -137, 0).
object(o4187, car).
at(o4187, 198, 83, 0).
object(o4188, truck).
at(o4188, 45, -179, 0).
object(o4189, person).
at(o4189, -134, -187, 0).
object(o4190, tree).
at(o4190, -54, -13, 0).
object(o4191, van).
at(o4191, 335, 393, 0).
object(o4192, bench).
at(o4192, 160, -205, 0).
object(o4193, rock).
at(o4193, 400, 189, 0).
object(o4194, car).
at(o4194, -272, -358, 0).
object(o4195, truck).
at(o4195, -13, -256, 0).
object(o4196, person).
at(o4196, -345, -324, 0).
object(o4197, tree).
at(o4197, 29, -267, 0).
object(o4198, van).
at(o4198, 8, 331, 0).
object(o4199, bench).
at(o4199, 283, 24, 0).
object(o4200, rock).
at(o4200, 11, 373, 0).
object(o4201, car).
at(o4201, -207, 305, 0).
object(o4202, truck).
at(o4202, 337, -79, 0).
object(o4203, person).
at(o4203, 78, 261, 0).
object(o4204, tree).
at(o4204, 66, 282, 0).
object(o4205, van).
at(o4205, -373, 4, 0).
object(o4206, bench).
at(o4206, 264, -308, 0).
object(o4207, rock).
at(o4207, 80, -132, 0).
object(o4208, car).
at(o4208, 64, 350, 0).
object(o4209, truck).
at(o4209, 140, -381, 0).
object(o4210, person).
at(o4210, 139, 280, 0).
object(o4211, tree).
at(o4211, -80, 101, 0).
object(o4212, van).
at(o4212, -215, 291, 0).
object(o4213, bench).
at(o4213, 387, 307, 0).
object(o4214, rock).
at(o4214, -108, 100, 0).
object(o4215, car).
at(o4215, 334, -239, 0).
object(o4216, truck).
at(o4216, -349, 340, 0).
object(o4217, person).
at(o4217, -343, -62, 0).
object(o4218, tree).
at(o4218, -150, -276, 0).
object(o4219, van).
at(o4219, 352, -129, 0).
object(o4220, bench).
at(o4220, -334, -234, 0).
object(o4221, rock).
at(o4221, 329, 319, 0).
object(o4222, car).
at(o4222, 343, -139, 0).
object(o4223, truck).
at(o4223, -52, -388, 0).
object(o4224, person).
at(o4224, -168, -395, 0).
object(o4225, tree).
at(o4225, 38, 149, 0).
object(o4226, van).
at(o4226, -93, 122, 0).
object(o4227, bench).
at(o4227, -311, -207, 0).
object(o4228, rock).
at(o4228, -244, -269, 0).
object(o4229, car).
at(o4229, -140, -351, 0).
object(o4230, truck).
at(o4230, -371, 343, 0).
object(o4231, person).
at(o4231, 240, 121, 0).
object(o4232, tree).
at(o4232, -269, -3, 0).
object(o4233, van).
at(o4233, -253, -175, 0).
object(o4234, bench).
at(o4234, -60, 363, 0).
object(o4235, rock).
at(o4235, -209, -35, 0).
object(o4236, car).
at(o4236, 393, 142, 0).
object(o4237, truck).
at(o4237, 297, 52, 0).
object(o4238, person).
at(o4238, 130, -201, 0).
object(o4239, tree).
at(o4239, 100, 297, 0).
object(o4240, van).
at(o4240, 290, 327, 0).
object(o4241, bench).
at(o4241, 20, -375, 0).
object(o4242, rock).
at(o4242, 355, -158, 0).
object(o4243, car).
at(o4243, 22, -77, 0).
object(o4244, truck).
at(o4244, 179, 18, 0).
object(o4245, person).
at(o4245, 255, 184, 0).
object(o4246, tree).
at(o4246, -113, -353, 0).
object(o4247, van).
at(o4247, 79, 234, 0).
object(o4248, bench).
at(o4248, -135, 61, 0).
object(o4249, rock).
at(o4249, 62, -17, 0).
object(o4250, car).
at(o4250, -158, -72, 0).
object(o4251, truck).
at(o4251, -71, -331, 0).
object(o4252, person).
at(o4252, 220, -327, 0).
object(o4253, tree).
at(o4253, -314, 98, 0).
object(o4254, van).
at(o4254, -223, -18, 0).
object(o4255, bench).
at(o4255, 358, -155, 0).
object(o4256, rock).
at(o4256, -70, 186, 0).
object(o4257, car).
at(o4257, -223, -96, 0).
object(o4258, truck).
at(o4258, 355, -177, 0).
object(o4259, person).
at(o4259, 117, 385, 0).
object(o4260, tree).
at(o4260, 193, 97, 0).
object(o4261, van).
at(o4261, -103, 257, 0).
object(o4262, bench).
at(o4262, 212, 157, 0).
object(o4263, rock).
at(o4263, -77, -392, 0).
object(o4264, car).
at(o4264, 355, -176, 0).
object(o4265, truck).
at(o4265, -192, 47, 0).
object(o4266, person).
at(o4266, -221, 80, 0).
object(o4267, tree).
at(o4267, 288, -130, 0).
object(o4268, van).
at(o4268, -321, 356, 0).
object(o4269, bench).
at(o4269, 55, -310, 0).
object(o4270, rock).
at(o4270, 339, -268, 0).
object(o4271, car).
at(o4271, -215, 198, 0).
object(o4272, truck).
at(o4272, -324, 44, 0).
object(o4273, person).
at(o4273, 352, 389, 0).
object(o4274, tree).
at(o4274, 39, 354, 0).
object(o4275, van).
at(o4275, -324, -170, 0).
object(o4276, bench).
at(o4276, -259, -87, 0).
object(o4277, rock).
at(o4277, 19, -255, 0).
object(o4278, car).
at(o4278, 326, 373, 0).
object(o4279, truck).
at(o4279, 229, -32, 0).
object(o4280, person).
at(o4280, -303, 52, 0).
object(o4281, tree).
at(o4281, 292, -27, 0).
object(o4282, van).
at(o4282, -155, 21, 0).
object(o4283, bench).
at(o4283, 156, -323, 0).
object(o4284, rock).
at(o4284, 209, -374, 0).
object(o4285, car).
at(o4285, 226, 136, 0).
object(o4286, truck).
at(o4286, -256, 81, 0).
object(o4287, person).
at(o4287, 211, 63, 0).
object(o4288, tree).
at(o4288, 179, 75, 0).
object(o4289, van).
at(o4289, 221, 400, 0).
object(o4290, bench).
at(o4290, 0, 377, 0).
object(o4291, rock).
at(o4291, 39, 342, 0).
object(o4292, car).
at(o4292, -42, -39, 0).
object(o4293, truck).
at(o4293, 179, 212, 0).
object(o4294, person).
at(o4294, -285, 235, 0).
object(o4295, tree).
at(o4295, 132, -365, 0).
object(o4296, van).
at(o4296, -399, -335, 0).
object(o4297, bench).
at(o4297, -371, 141, 0).
object(o4298, rock).
at(o4298, 167, 162, 0).
object(o4299, car).
at(o4299, -17, -287, 0).
object(o4300, truck).
at(o4300, 47, -286, 0).
object(o4301, person).
at(o4301, -77, -327, 0).
object(o4302, tree).
at(o4302, 322, -104, 0).
object(o4303, van).
at(o4303, -161, -343, 0).
object(o4304, bench).
at(o4304, 319, 223, 0).
object(o4305, rock).
at(o4305, -393, -286, 0).
object(o4306, car).
at(o4306, -26, -81, 0).
object(o4307, truck).
at(o4307, 49, 103, 0).
object(o4308, person).
at(o4308, 303, 259, 0).
object(o4309, tree).
at(o4309, -148, 32, 0).
object(o4310, van).
at(o4310, 377, -19, 0).
object(o4311, bench).
at(o4311, -386, -375, 0).
object(o4312, rock).
at(o4312, 27, -321, 0).
object(o4313, car).
at(o4313, -265, 327, 0).
object(o4314, truck).
at(o4314, 210, 354, 0).
object(o4315, person).
at(o4315, -216, 141, 0).
object(o4316, tree).
at(o4316, -284, 394, 0).
object(o4317, van).
at(o4317, 195, -257, 0).
object(o4318, bench).
at(o4318, 394, 315, 0).
object(o4319, rock).
at(o4319, -340, 47, 0).
object(o4320, car).
at(o4320, 214, -124, 0).
object(o4321, truck).
at(o4321, 98, 11, 0).
object(o4322, person).
at(o4322, 2, 327, 0).
object(o4323, tree).
at(o4323, -55, 386, 0).
object(o4324, van).
at(o4324, 347, 198, 0).
object(o4325, bench).
at(o4325, 132, 203, 0).
object(o4326, rock).
at(o4326, -341, -109, 0).
object(o4327, car).
at(o4327, -306, -306, 0).
object(o4328, truck).
at(o4328, -391, -174, 0).
object(o4329, person).
at(o4329, 10, 140, 0).
object(o4330, tree).
at(o4330, -106, 268, 0).
object(o4331, van).
at(o4331, -206, -140, 0).
object(o4332, bench).
at(o4332, -163, -328, 0).
object(o4333, rock).
at(o4333, -292, 92, 0).
object(o4334, car).
at(o4334, 117, -4, 0).
object(o4335, truck).
at(o4335, 285, 362, 0).
object(o4336, person).
at(o4336, -303, -371, 0).
object(o4337, tree).
at(o4337, -383, 124, 0).
object(o4338, van).
at(o4338, 328, 197, 0).
object(o4339, bench).
at(o4339, -354, 78, 0).
object(o4340, rock).
at(o4340, -88, 102, 0).
object(o4341, car).
at(o4341, -136, 13, 0).
object(o4342, truck).
at(o4342, -212, -110, 0).
object(o4343, person).
at(o4343, -235, -392, 0).
object(o4344, tree).
at(o4344, -158, 274, 0).
object(o4345, van).
at(o4345, -278, 228, 0).
object(o4346, bench).
at(o4346, -54, -193, 0).
object(o4347, rock).
at(o4347, -277, -105, 0).
object(o4348, car).
at(o4348, 394, -244, 0).
object(o4349, truck).
at(o4349, 364, -147, 0).
object(o4350, person).
at(o4350, 171, -2, 0).
object(o4351, tree).
at(o4351, -118, -67, 0).
object(o4352, van).
at(o4352, -314, -357, 0).
object(o4353, bench).
at(o4353, 329, -269, 0).
object(o4354, rock).
at(o4354, -5, 147, 0).
object(o4355, car).
at(o4355, -191, 380, 0).
object(o4356, truck).
at(o4356, 130, 115, 0).
object(o4357, person).
at(o4357, -26, -58, 0).
object(o4358, tree).
at(o4358, -192, 292, 0).
object(o4359, van).
at(o4359, 307, 251, 0).
object(o4360, bench).
at(o4360, 33, -229, 0).
object(o4361, rock).
at(o4361, 187, -251, 0).
object(o4362, car).
at(o4362, -385, 9, 0).
object(o4363, truck).
at(o4363, -228, 108, 0).
object(o4364, person).
at(o4364, 159, -51, 0).
object(o4365, tree).
at(o4365, -60, -227, 0).
object(o4366, van).
at(o4366, 268, 258, 0).
object(o4367, bench).
at(o4367, -94, -97, 0).
object(o4368, rock).
at(o4368, 248, -243, 0).
object(o4369, car).
at(o4369, 229, -192, 0).
object(o4370, truck).
at(o4370, 193, 30, 0).
object(o4371, person).
at(o4371, 212, -324, 0).
object(o4372, tree).
at(o4372, 367, 177, 0).
object(o4373, van).
at(o4373, -358, -247, 0).
object(o4374, bench).
at(o4374, 319, 17, 0).
object(o4375, rock).
at(o4375, 39, 5, 0).
object(o4376, car).
at(o4376, 154, 332, 0).
object(o4377, truck).
at(o4377, -62, 317, 0).
object(o4378, person).
at(o4378, -313, -87, 0).
object(o4379, tree).
at(o4379, -160, -71, 0).
object(o4380, van).
at(o4380, 244, 339, 0).
object(o4381, bench).
at(o4381, 105, 106, 0).
object(o4382, rock).
at(o4382, -316, 328, 0).
object(o4383, car).
at(o4383, -117, -212, 0).
object(o4384, truck).
at(o4384, -332, -342, 0).
object(o4385, person).
at(o4385, 278, 208, 0).
object(o4386, tree).
at(o4386, -386, 114, 0).
object(o4387, van).
at(o4387, 124, -89, 0).
object(o4388, bench).
at(o4388, -311, -126, 0).
object(o4389, rock).
at(o4389, -169, 361, 0).
object(o4390, car).
at(o4390, -163, 86, 0).
object(o4391, truck).
at(o4391, 169, -22, 0).
object(o4392, person).
at(o4392, 224, 331, 0).
object(o4393, tree).
at(o4393, -119, 274, 0).
object(o4394, van).
at(o4394, 159, 111, 0).
object(o4395, bench).
at(o4395, 53, -365, 0).
object(o4396, rock).
at(o4396, -378, 147, 0).
object(o4397, car).
at(o4397, 66, -254, 0).
object(o4398, truck).
at(o4398, -47, 280, 0).
object(o4399, person).
at(o4399, -234, 377, 0).
object(o4400, tree).
at(o4400, 363, -148, 0).
object(o4401, van).
at(o4401, 225, -196, 0).
object(o4402, bench).
at(o4402, 318, 385, 0).
object(o4403, rock).
at(o4403, 115, 46, 0).
object(o4404, car).
at(o4404, 356, 268, 0).
object(o4405, truck).
at(o4405, -160, -57, 0).
object(o4406, person).
at(o4406, -366, 134, 0).
object(o4407, tree).
at(o4407, -53, 207, 0).
object(o4408, van).
at(o4408, 147, -99, 0).
object(o4409, bench).
at(o4409, -291, 31, 0).
object(o4410, rock).
at(o4410, -216, -31, 0).
object(o4411, car).
at(o4411, -99, 398, 0).
object(o4412, truck).
at(o4412, 73, -96, 0).
object(o4413, person).
at(o4413, -17, -2, 0).
object(o4414, tree).
at(o4414, -59, -375, 0).
object(o4415, van).
at(o4415, 178, 16, 0).
object(o4416, bench).
at(o4416, -235, -353, 0).
object(o4417, rock).
at(o4417, -82, -343, 0).
object(o4418, car).
at(o4418, -42, -386, 0).
object(o4419, truck).
at(o4419, 93, -59, 0).
object(o4420, person).
at(o4420, -167, -18, 0).
object(o4421, tree).
at(o4421, -78, -132, 0).
object(o4422, van).
at(o4422, -267, -320, 0).
object(o4423, bench).
at(o4423, 41, 229, 0).
object(o4424, rock).
at(o4424, -145, 210, 0).
object(o4425, car).
at(o4425, -188, 174, 0).
object(o4426, truck).
at(o4426, -121, 59, 0).
object(o4427, person).
at(o4427, 100, 326, 0).
object(o4428, tree).
at(o4428, 236, 128, 0).
object(o4429, van).
at(o4429, 351, 96, 0).
object(o4430, bench).
at(o4430, -173, 185, 0).
object(o4431, rock).
at(o4431, 32, 256, 0).
object(o4432, car).
at(o4432, 103, -56, 0).
object(o4433, truck).
at(o4433, -162, -26, 0).
object(o4434, person).
at(o4434, -242, -388, 0).
object(o4435, tree).
at(o4435, -208, 207, 0).
object(o4436, van).
at(o4436, 178, -68, 0).
object(o4437, bench).
at(o4437, 33, 233, 0).
object(o4438, rock).
at(o4438, 272, 254, 0).
object(o4439, car).
at(o4439, 375, 181, 0).
object(o4440, truck).
at(o4440, -135, -223, 0).
object(o4441, person).
at(o4441, 254, 4, 0).
object(o4442, tree).
at(o4442, -119, -161, 0).
object(o4443, van).
at(o4443, 177, 345, 0).
object(o4444, bench).
at(o4444, -250, 215, 0).
object(o4445, rock).
at(o4445, -147, -228, 0).
object(o4446, car).
at(o4446, -125, 64, 0).
object(o4447, truck).
at(o4447, 195, 25, 0).
object(o4448, person).
at(o4448, -33, -351, 0).
object(o4449, tree).
at(o4449, 85, -252, 0).
object(o4450, van).
at(o4450, 174, 287, 0).
object(o4451, bench).
at(o4451, -362, -345, 0).
object(o4452, rock).
at(o4452, -343, -188, 0).
object(o4453, car).
at(o4453, -195, -150, 0).
object(o4454, truck).
at(o4454, 106, 384, 0).
object(o4455, person).
at(o4455, -153, 251, 0).
object(o4456, tree).
at(o4456, -141, -214, 0).
object(o4457, van).
at(o4457, 350, -17, 0).
object(o4458, bench).
at(o4458, 354, -367, 0).
object(o4459, rock).
at(o4459, 328, -70, 0).
object(o4460, car).
at(o4460, -137, 335, 0).
object(o4461, truck).
at(o4461, 327, 271, 0).
object(o4462, person).
at(o4462, 293, -306, 0).
object(o4463, tree).
at(o4463, 144, -28, 0).
object(o4464, van).
at(o4464, 362, -302, 0).
object(o4465, bench).
at(o4465, 392, -246, 0).
object(o4466, rock).
at(o4466, 339, -246, 0).
object(o4467, car).
at(o4467, 77, 145, 0).
object(o4468, truck).
at(o4468, 165, -24, 0).
object(o4469, person).
at(o4469, -218, -235, 0).
object(o4470, tree).
at(o4470, -124, -277, 0).
object(o4471, van).
at(o4471, -346, 211, 0).
object(o4472, bench).
at(o4472, -72, -375, 0).
object(o4473, rock).
at(o4473, 299, -287, 0).
object(o4474, car).
at(o4474, -329, -239, 0).
object(o4475, truck).
at(o4475, -249, 317, 0).
object(o4476, person).
at(o4476, -380, -111, 0).
object(o4477, tree).
at(o4477, 289, 48, 0).
object(o4478, van).
at(o4478, 254, 41, 0).
object(o4479, bench).
at(o4479, -43, -365, 0).
object(o4480, rock).
at(o4480, 389, 93, 0).
object(o4481, car).
at(o4481, 116, -155, 0).
object(o4482, truck).
at(o4482, 155, -223, 0).
object(o4483, person).
at(o4483, 91, 129, 0).
object(o4484, tree).
at(o4484, 203, 207, 0).
object(o4485, van).
at(o4485, 217, -302, 0).
object(o4486, bench).
at(o4486, 121, -306, 0).
object(o4487, rock).
at(o4487, -189, -268, 0).
object(o4488, car).
at(o4488, -82, -230, 0).
object(o4489, truck).
at(o4489, -243, -369, 0).
object(o4490, person).
at(o4490, 19, 222, 0).
object(o4491, tree).
at(o4491, 144, 231, 0).
object(o4492, van).
at(o4492, -214, 119, 0).
object(o4493, bench).
at(o4493, -383, -90, 0).
object(o4494, rock).
at(o4494, 213, -205, 0).
object(o4495, car).
at(o4495, 159, 197, 0).
object(o4496, truck).
at(o4496, 8, -296, 0).
object(o4497, person).
at(o4497, -117, -302, 0).
object(o4498, tree).
at(o4498, -314, -122, 0).
object(o4499, van).
at(o4499, -111, -242, 0).
object(o4500, bench).
at(o4500, -294, -196, 0).
object(o4501, rock).
at(o4501, -296, -376, 0).
object(o4502, car).
at(o4502, -324, -272, 0).
object(o4503, truck).
at(o4503, -345, 168, 0).
object(o4504, person).
at(o4504, 324, 157, 0).
object(o4505, tree).
at(o4505, 240, -142, 0).
object(o4506, van).
at(o4506, 22, 58, 0).
object(o4507, bench).
at(o4507, -21, 319, 0).
object(o4508, rock).
at(o4508, 62, 77, 0).
object(o4509, car).
at(o4509, 169, -103, 0).
object(o4510, truck).
at(o4510, -375, -372, 0).
object(o4511, person).
at(o4511, 232, -35, 0).
object(o4512, tree).
at(o4512, -335, -219, 0).
object(o4513, van).
at(o4513, 55, 313, 0).
object(o4514, bench).
at(o4514, -147, 220, 0).
object(o4515, rock).
at(o4515, 181, 236, 0).
object(o4516, car).
at(o4516, -188, -238, 0).
object(o4517, truck).
at(o4517, 195, -105, 0).
object(o4518, person).
at(o4518, -389, 146, 0).
object(o4519, tree).
at(o4519, 257, -36, 0).
object(o4520, van).
at(o4520, 84, 84, 0).
object(o4521, bench).
at(o4521, -77, 361, 0).
object(o4522, rock).
at(o4522, 56, -103, 0).
object(o4523, car).
at(o4523, -83, -164, 0).
object(o4524, truck).
at(o4524, -78, 371, 0).
object(o4525, person).
at(o4525, -314, -348, 0).
object(o4526, tree).
at(o4526, -399, -259, 0).
object(o4527, van).
at(o4527, 104, -209, 0).
object(o4528, bench).
at(o4528, 310, -112, 0).
object(o4529, rock).
at(o4529, 198, 120, 0).
object(o4530, car).
at(o4530, -244, 265, 0).
object(o4531, truck).
at(o4531, 129, -77, 0).
object(o4532, person).
at(o4532, 374, -299, 0).
object(o4533, tree).
at(o4533, -189, -34, 0).
object(o4534, van).
at(o4534, -342, 96, 0).
object(o4535, bench).
at(o4535, -52, 307, 0).
object(o4536, rock).
at(o4536, 242, 179, 0).
object(o4537, car).
at(o4537, 171, -333, 0).
object(o4538, truck).
at(o4538, 232, -251, 0).
object(o4539, person).
at(o4539, -45, -111, 0).
object(o4540, tree).
at(o4540, 79, 98, 0).
object(o4541, van).
at(o4541, 236, -327, 0).
object(o4542, bench).
at(o4542, 109, 9, 0).
object(o4543, rock).
at(o4543, 274, -94, 0).
object(o4544, car).
at(o4544, 383, 182, 0).
object(o4545, truck).
at(o4545, 173, 44, 0).
object(o4546, person).
at(o4546, 342, -362, 0).
object(o4547, tree).
at(o4547, -83, -44, 0).
object(o4548, van).
at(o4548, 85, 376, 0).
object(o4549, bench).
at(o4549, 389, 60, 0).
object(o4550, rock).
at(o4550, 366, -162, 0).
object(o4551, car).
at(o4551, 92, -244, 0).
object(o4552, truck).
at(o4552, 213, 195, 0).
object(o4553, person).
at(o4553, 263, 257, 0).
object(o4554, tree).
at(o4554, -225, -39, 0).
object(o4555, van).
at(o4555, -256, 218, 0).
object(o4556, bench).
at(o4556, 85, -313, 0).
object(o4557, rock).
at(o4557, -113, -153, 0).
object(o4558, car).
at(o4558, -45, -343, 0).
object(o4559, truck).
at(o4559, -111, 90, 0).
object(o4560, person).
at(o4560, 298, 363, 0).
object(o4561, tree).
at(o4561, -149, -128, 0).
object(o4562, van).
at(o4562, -398, 129, 0).
object(o4563, bench).
at(o4563, -339, -140, 0).
object(o4564, rock).
at(o4564, 42, 377, 0).
object(o4565, car).
at(o4565, -339, 198, 0).
object(o4566, truck).
at(o4566, 118, 192, 0).
object(o4567, person).
at(o4567, 203, -242, 0).
object(o4568, tree).
at(o4568, -394, -96, 0).
object(o4569, van).
at(o4569, 21, 167, 0).
object(o4570, bench).
at(o4570, 270, 25, 0).
object(o4571, rock).
at(o4571, -164, 111, 0).
object(o4572, car).
at(o4572, 34, -301, 0).
object(o4573, truck).
at(o4573, -162, -113, 0).
object(o4574, person).
at(o4574, -388, 256, 0).
object(o4575, tree).
at(o4575, -230, 195, 0).
object(o4576, van).
at(o4576, 399, -78, 0).
object(o4577, bench).
at(o4577, 23, 361, 0).
object(o4578, rock).
at(o4578, -297, -365, 0).
object(o4579, car).
at(o4579, -379, -368, 0).
object(o4580, truck).
at(o4580, -69, 313, 0).
object(o4581, person).
at(o4581, -395, -353, 0).
object(o4582, tree).
at(o4582, 176, -296, 0).
object(o4583, van).
at(o4583, -170, 368, 0).
object(o4584, bench).
at(o4584, 118, -351, 0).
object(o4585, rock).
at(o4585, 191, 148, 0).
object(o4586, car).
at(o4586, -257, 239, 0).
object(o4587, truck).
at(o4587, 381, 369, 0).
object(o4588, person).
at(o4588, -10, -210, 0).
object(o4589, tree).
at(o4589, -55, 220, 0).
object(o4590, van).
at(o4590, -256, 151, 0).
object(o4591, bench).
at(o4591, 301, -283, 0).
object(o4592, rock).
at(o4592, 322, 251, 0).
object(o4593, car).
at(o4593, -277, 220, 0).
object(o4594, truck).
at(o4594, 94, 17, 0).
object(o4595, person).
at(o4595, 215, -93, 0).
object(o4596, tree).
at(o4596, 262, -299, 0).
object(o4597, van).
at(o4597, 172, 98, 0).
object(o4598, bench).
at(o4598, 66, -362, 0).
object(o4599, rock).
at(o4599, 83, -206, 0).
object(o4600, car).
at(o4600, -211, -223, 0).
object(o4601, truck).
at(o4601, -305, 134, 0).
object(o4602, person).
at(o4602, -168, 135, 0).
object(o4603, tree).
at(o4603, -164, 23, 0).
object(o4604, van).
at(o4604, 97, 343, 0).
object(o4605, bench).
at(o4605, -312, -83, 0).
object(o4606, rock).
at(o4606, 305, 392, 0).
object(o4607, car).
at(o4607, 377, -121, 0).
object(o4608, truck).
at(o4608, 85, -166, 0).
object(o4609, person).
at(o4609, -374, -217, 0).
object(o4610, tree).
at(o4610, -94, -342, 0).
object(o4611, van).
at(o4611, -159, 379, 0).
object(o4612, bench).
at(o4612, -347, -134, 0).
object(o4613, rock).
at(o4613, -208, 351, 0).
object(o4614, car).
at(o4614, 399, 360, 0).
object(o4615, truck).
at(o4615, 41, -265, 0).
object(o4616, person).
at(o4616, 276, -288, 0).
object(o4617, tree).
at(o4617, 261, 216, 0).
object(o4618, van).
at(o4618, 116, 127, 0).
object(o4619, bench).
at(o4619, 178, -73, 0).
object(o4620, rock).
at(o4620, 318, -229, 0).
object(o4621, car).
at(o4621, 168, -107, 0).
object(o4622, truck).
at(o4622, 263, 390, 0).
object(o4623, person).
at(o4623, -43, 143, 0).
object(o4624, tree).
at(o4624, -397, 71, 0).
object(o4625, van).
at(o4625, 232, 302, 0).
object(o4626, bench).
at(o4626, 76, 210, 0).
object(o4627, rock).
at(o4627, -151, -343, 0).
object(o4628, car).
at(o4628, -235, -115, 0).
object(o4629, truck).
at(o4629, -245, -342, 0).
object(o4630, person).
at(o4630, -195, -292, 0).
object(o4631, tree).
at(o4631, -399, 308, 0).
object(o4632, van).
at(o4632, -114, 121, 0).
object(o4633, bench).
at(o4633, -354, -312, 0).
object(o4634, rock).
at(o4634, 266, -113, 0).
object(o4635, car).
at(o4635, 297, 235, 0).
object(o4636, truck).
at(o4636, -301, 145, 0).
object(o4637, person).
at(o4637, 189, 68, 0).
object(o4638, tree).
at(o4638, 82, -222, 0).
object(o4639, van).
at(o4639, 35, -394, 0).
object(o4640, bench).
at(o4640, 372, -173, 0).
object(o4641, rock).
at(o4641, 337, -299, 0).
object(o4642, car).
at(o4642, -384, 272, 0).
object(o4643, truck).
at(o4643, -25, -56, 0).
object(o4644, person).
at(o4644, -53, 194, 0).
object(o4645, tree).
at(o4645, -125, -381, 0).
object(o4646, van).
at(o4646, -145, 337, 0).
object(o4647, bench).
at(o4647, 391, 311, 0).
object(o4648, rock).
at(o4648, -30, 122, 0).
object(o4649, car).
at(o4649, 108, -263, 0).
object(o4650, truck).
at(o4650, 133, -274, 0).
object(o4651, person).
at(o4651, 130, -339, 0).
object(o4652, tree).
at(o4652, 368, 118, 0).
object(o4653, van).
at(o4653, 388, -129, 0).
object(o4654, bench).
at(o4654, 375, -186, 0).
object(o4655, rock).
at(o4655, 64, 238, 0).
object(o4656, car).
at(o4656, -270, 230, 0).
object(o4657, truck).
at(o4657, -326, 56, 0).
object(o4658, person).
at(o4658, -142, -37, 0).
object(o4659, tree).
at(o4659, 308, -47, 0).
object(o4660, van).
at(o4660, -213, 267, 0).
object(o4661, bench).
at(o4661, -32, -307, 0).
object(o4662, rock).
at(o4662, 291, 311, 0).
object(o4663, car).
at(o4663, 354, 317, 0).
object(o4664, truck).
at(o4664, -205, 305, 0).
object(o4665, person).
at(o4665, -227, -33, 0).
object(o4666, tree).
at(o4666, -265, 391, 0).
object(o4667, van).
at(o4667, -203, 117, 0).
object(o4668, bench).
at(o4668, 392, 294, 0).
object(o4669, rock).
at(o4669, -180, 205, 0).
object(o4670, car).
at(o4670, 315, 73, 0).
object(o4671, truck).
at(o4671, -17, 144, 0).
object(o4672, person).
at(o4672, 371, 94, 0).
object(o4673, tree).
at(o4673, 345, -181, 0).
object(o4674, van).
at(o4674, -46, -57, 0).
object(o4675, bench).
at(o4675, 395, 319, 0).
object(o4676, rock).
at(o4676, -53, 301, 0).
object(o4677, car).
at(o4677, 155, 145, 0).
object(o4678, truck).
at(o4678, 15, 41, 0).
object(o4679, person).
at(o4679, -248, -53, 0).
object(o4680, tree).
at(o4680, -270, 133, 0).
object(o4681, van).
at(o4681, -207, 365, 0).
object(o4682, bench).
at(o4682, 156, -255, 0).
object(o4683, rock).
at(o4683, -202, 99, 0).
object(o4684, car).
at(o4684, -119, 194, 0).
object(o4685, truck).
at(o4685, 283, 347, 0).
object(o4686, person).
at(o4686, 237, 305, 0).
object(o4687, tree).
at(o4687, -232, 67, 0).
object(o4688, van).
at(o4688, -351, -196, 0).
object(o4689, bench).
at(o4689, 25, 320, 0).
object(o4690, rock).
at(o4690, -137, -35, 0).
object(o4691, car).
at(o4691, -112, 102, 0).
object(o4692, truck).
at(o4692, 72, -394, 0).
object(o4693, person).
at(o4693, -319, 119, 0).
object(o4694, tree).
at(o4694, -134, 236, 0).
object(o4695, van).
at(o4695, 141, -320, 0).
object(o4696, bench).
at(o4696, -153, -268, 0).
object(o4697, rock).
at(o4697, -78, 179, 0).
object(o4698, car).
at(o4698, -340, 195, 0).
object(o4699, truck).
at(o4699, 106, -317, 0).
object(o4700, person).
at(o4700, 72, 260, 0).
object(o4701, tree).
at(o4701, 57, 386, 0).
object(o4702, van).
at(o4702, 376, 320, 0).
object(o4703, bench).
at(o4703, 238, 103, 0).
object(o4704, rock).
at(o4704, -344, -306, 0).
object(o4705, car).
at(o4705, 131, 29, 0).
object(o4706, truck).
at(o4706, 105, 45, 0).
object(o4707, person).
at(o4707, 103, -344, 0).
object(o4708, tree).
at(o4708, 145, -341, 0).
object(o4709, van).
at(o4709, 161, -374, 0).
object(o4710, bench).
at(o4710, 135, 178, 0).
object(o4711, rock).
at(o4711, -209, 379, 0).
object(o4712, car).
at(o4712, -151, 377, 0).
object(o4713, truck).
at(o4713, -344, 24, 0).
object(o4714, person).
at(o4714, -384, -124, 0).
object(o4715, tree).
at(o4715, -346, -151, 0).
object(o4716, van).
at(o4716, -272, 72, 0).
object(o4717, bench).
at(o4717, 115, -315, 0).
object(o4718, rock).
at(o4718, -338, -25, 0).
object(o4719, car).
at(o4719, -46, 314, 0).
object(o4720, truck).
at(o4720, -118, 244, 0).
object(o4721, person).
at(o4721, 246, -244, 0).
object(o4722, tree).
at(o4722, 160, 137, 0).
object(o4723, van).
at(o4723, -246, -226, 0).
object(o4724, bench).
at(o4724, -220, 372, 0).
object(o4725, rock).
at(o4725, 138, 222, 0).
object(o4726, car).
at(o4726, -234, 153, 0).
object(o4727, truck).
at(o4727, -181, -258, 0).
object(o4728, person).
at(o4728, 183, 394, 0).
object(o4729, tree).
at(o4729, 306, 344, 0).
object(o4730, van).
at(o4730, 186, -90, 0).
object(o4731, bench).
at(o4731, 65, 264, 0).
object(o4732, rock).
at(o4732, 358, 324, 0).
object(o4733, car).
at(o4733, -105, 57, 0).
object(o4734, truck).
at(o4734, -361, 126, 0).
object(o4735, person).
at(o4735, 146, -85, 0).
object(o4736, tree).
at(o4736, 202, -253, 0).
object(o4737, van).
at(o4737, -359, 120, 0).
object(o4738, bench).
at(o4738, -83, 2, 0).
object(o4739, rock).
at(o4739, -355, -327, 0).
object(o4740, car).
at(o4740, 204, -373, 0).
object(o4741, truck).
at(o4741, -364, 167, 0).
object(o4742, person).
at(o4742, -342, 219, 0).
object(o4743, tree).
at(o4743, 100, -32, 0).
object(o4744, van).
at(o4744, 264, 279, 0).
object(o4745, bench).
at(o4745, 240, -138, 0).
object(o4746, rock).
at(o4746, -361, 362, 0).
object(o4747, car).
at(o4747, -126, 5, 0).
object(o4748, truck).
at(o4748, -211, -156, 0).
object(o4749, person).
at(o4749, -81, 347, 0).
object(o4750, tree).
at(o4750, 132, 315, 0).
object(o4751, van).
at(o4751, 223, -134, 0).
object(o4752, bench).
at(o4752, -105, -57, 0).
object(o4753, rock).
at(o4753, -228, 168, 0).
object(o4754, car).
at(o4754, 172, -288, 0).
object(o4755, truck).
at(o4755, -201, 197, 0).
object(o4756, person).
at(o4756, 175, 142, 0).
object(o4757, tree).
at(o4757, -148, 231, 0).
object(o4758, van).
at(o4758, 217, -88, 0).
object(o4759, bench).
at(o4759, 374, 342, 0).
object(o4760, rock).
at(o4760, 109, -216, 0).
object(o4761, car).
at(o4761, -328, -74, 0).
object(o4762, truck).
at(o4762, 353, -25, 0).
object(o4763, person).
at(o4763, -137, -48, 0).
object(o4764, tree).
at(o4764, 85, -385, 0).
object(o4765, van).
at(o4765, 292, 305, 0).
object(o4766, bench).
at(o4766, -137, 241, 0).
object(o4767, rock).
at(o4767, -263, 373, 0).
object(o4768, car).
at(o4768, 218, 134, 0).
object(o4769, truck).
at(o4769, 51, -378, 0).
object(o4770, person).
at(o4770, -397, 292, 0).
object(o4771, tree).
at(o4771, -198, -116, 0).
object(o4772, van).
at(o4772, 159, 194, 0).
object(o4773, bench).
at(o4773, 201, 172, 0).
object(o4774, rock).
at(o4774, 104, 180, 0).
object(o4775, car).
at(o4775, -75, 158, 0).
object(o4776, truck).
at(o4776, -79, -387, 0).
object(o4777, person).
at(o4777, 326, -37, 0).
object(o4778, tree).
at(o4778, 0, -384, 0).
object(o4779, van).
at(o4779, -278, 131, 0).
object(o4780, bench).
at(o4780, 189, -171, 0).
object(o4781, rock).
at(o4781, 171, -398, 0).
object(o4782, car).
at(o4782, -169, 203, 0).
object(o4783, truck).
at(o4783, 189, -57, 0).
object(o4784, person).
at(o4784, 400, 284, 0).
object(o4785, tree).
at(o4785, 146, -303, 0).
object(o4786, van).
at(o4786, -92, -319, 0).
object(o4787, bench).
at(o4787, -74, 6, 0).
object(o4788, rock).
at(o4788, 29, -61, 0).
object(o4789, car).
at(o4789, 64, -138, 0).
object(o4790, truck).
at(o4790, 35, 316, 0).
object(o4791, person).
at(o4791, -158, -325, 0).
object(o4792, tree).
at(o4792, -12, 395, 0).
object(o4793, van).
at(o4793, 396, 394, 0).
object(o4794, bench).
at(o4794, -355, 22, 0).
object(o4795, rock).
at(o4795, 55, 246, 0).
object(o4796, car).
at(o4796, -366, 158, 0).
object(o4797, truck).
at(o4797, 25, -281, 0).
object(o4798, person).
at(o4798, -191, 248, 0).
object(o4799, tree).
at(o4799, -388, -163, 0).
object(o4800, van).
at(o4800, 140, -233, 0).
object(o4801, bench).
at(o4801, -104, -224, 0).
object(o4802, rock).
at(o4802, -330, 132, 0).
object(o4803, car).
at(o4803, 179, 330, 0).
object(o4804, truck).
at(o4804, -263, -289, 0).
object(o4805, person).
at(o4805, -400, -264, 0).
object(o4806, tree).
at(o4806, 38, 156, 0).
object(o4807, van).
at(o4807, -322, -232, 0).
object(o4808, bench).
at(o4808, 215, -212, 0).
object(o4809, rock).
at(o4809, -24, -155, 0).
object(o4810, car).
at(o4810, -305, -117, 0).
object(o4811, truck).
at(o4811, -125, -108, 0).
object(o4812, person).
at(o4812, 32, -246, 0).
object(o4813, tree).
at(o4813, 201, -303, 0).
object(o4814, van).
at(o4814, -388, -85, 0).
object(o4815, bench).
at(o4815, 277, 345, 0).
object(o4816, rock).
at(o4816, -36, 8, 0).
object(o4817, car).
at(o4817, -129, -33, 0).
object(o4818, truck).
at(o4818, -246, -15, 0).
object(o4819, person).
at(o4819, -198, -286, 0).
object(o4820, tree).
at(o4820, -230, 190, 0).
object(o4821, van).
at(o4821, 322, 1, 0).
object(o4822, bench).
at(o4822, 114, 309, 0).
object(o4823, rock).
at(o4823, -79, 209, 0).
object(o4824, car).
at(o4824, -234, 356, 0).
object(o4825, truck).
at(o4825, -48, -110, 0).
object(o4826, person).
at(o4826, -56, -273, 0).
object(o4827, tree).
at(o4827, 361, 270, 0).
object(o4828, van).
at(o4828, -144, -253, 0).
object(o4829, bench).
at(o4829, 285, 119, 0).
object(o4830, rock).
at(o4830, -293, -118, 0).
object(o4831, car).
at(o4831, -332, -181, 0).
object(o4832, truck).
at(o4832, 394, 254, 0).
object(o4833, person).
at(o4833, 377, -158, 0).
object(o4834, tree).
at(o4834, 342, -60, 0).
object(o4835, van).
at(o4835, -152, 307, 0).
object(o4836, bench).
at(o4836, -242, 148, 0).
object(o4837, rock).
at(o4837, -338, -285, 0).
object(o4838, car).
at(o4838, 235, -27, 0).
object(o4839, truck).
at(o4839, -320, 291, 0).
object(o4840, person).
at(o4840, -313, -378, 0).
object(o4841, tree).
at(o4841, -368, 61, 0).
object(o4842, van).
at(o4842, 165, 69, 0).
object(o4843, bench).
at(o4843, -190, -186, 0).
object(o4844, rock).
at(o4844, -13, 120, 0).
object(o4845, car).
at(o4845, -229, -326, 0).
object(o4846, truck).
at(o4846, -396, -101, 0).
object(o4847, person).
at(o4847, 197, 222, 0).
object(o4848, tree).
at(o4848, -172, -338, 0).
object(o4849, van).
at(o4849, -128, -155, 0).
object(o4850, bench).
at(o4850, -341, 279, 0).
object(o4851, rock).
at(o4851, 26, 15, 0).
object(o4852, car).
at(o4852, -397, 225, 0).
object(o4853, truck).
at(o4853, -48, -321, 0).
object(o4854, person).
at(o4854, 84, 101, 0).
object(o4855, tree).
at(o4855, 247, -375, 0).
object(o4856, van).
at(o4856, -246, -295, 0).
object(o4857, bench).
at(o4857, -273, -180, 0).
object(o4858, rock).
at(o4858, -188, 274, 0).
object(o4859, car).
at(o4859, 393, -135, 0).
object(o4860, truck).
at(o4860, -259, 46, 0).
object(o4861, person).
at(o4861, 104, -163, 0).
object(o4862, tree).
at(o4862, 162, 178, 0).
object(o4863, van).
at(o4863, 102, 73, 0).
object(o4864, bench).
at(o4864, 103, -287, 0).
object(o4865, rock).
at(o4865, 357, 297, 0).
object(o4866, car).
at(o4866, -268, 331, 0).
object(o4867, truck).
at(o4867, -125, -296, 0).
object(o4868, person).
at(o4868, 239, 333, 0).
object(o4869, tree).
at(o4869, -365, -155, 0).
object(o4870, van).
at(o4870, 132, 67, 0).
object(o4871, bench).
at(o4871, 42, -174, 0).
object(o4872, rock).
at(o4872, 109, 325, 0).
object(o4873, car).
at(o4873, -69, 353, 0).
object(o4874, truck).
at(o4874, 162, 282, 0).
object(o4875, person).
at(o4875, -349, -175, 0).
object(o4876, tree).
at(o4876, 233, 41, 0).
object(o4877, van).
at(o4877, -159, -140, 0).
object(o4878, bench).
at(o4878, -58, 89, 0).
object(o4879, rock).
at(o4879, 206, -215, 0).
object(o4880, car).
at(o4880, -22, 129, 0).
object(o4881, truck).
at(o4881, 372, -107, 0).
object(o4882, person).
at(o4882, 175, -252, 0).
object(o4883, tree).
at(o4883, -99, 31, 0).
object(o4884, van).
at(o4884, 383, -246, 0).
object(o4885, bench).
at(o4885, 76, 224, 0).
object(o4886, rock).
at(o4886, 252, -57, 0).
object(o4887, car).
at(o4887, -118, -313, 0).
object(o4888, truck).
at(o4888, -352, -265, 0).
object(o4889, person).
at(o4889, 337, 60, 0).
object(o4890, tree).
at(o4890, -83, -260, 0).
object(o4891, van).
at(o4891, -316, 26, 0).
object(o4892, bench).
at(o4892, -220, -34, 0).
object(o4893, rock).
at(o4893, 19, -21, 0).
object(o4894, car).
at(o4894, 13, 151, 0).
object(o4895, truck).
at(o4895, -34, 318, 0).
object(o4896, person).
at(o4896, 233, -294, 0).
object(o4897, tree).
at(o4897, -2, -132, 0).
object(o4898, van).
at(o4898, -307, 255, 0).
object(o4899, bench).
at(o4899, 218, 360, 0).
object(o4900, rock).
at(o4900, -322, -24, 0).
object(o4901, car).
at(o4901, 322, 143, 0).
object(o4902, truck).
at(o4902, 197, 176, 0).
object(o4903, person).
at(o4903, 398, 56, 0).
object(o4904, tree).
at(o4904, 155, 159, 0).
object(o4905, van).
at(o4905, -115, 174, 0).
object(o4906, bench).
at(o4906, -239, 247, 0).
object(o4907, rock).
at(o4907, 81, -257, 0).
object(o4908, car).
at(o4908, -173, 48, 0).
object(o4909, truck).
at(o4909, -375, -259, 0).
object(o4910, person).
at(o4910, -233, -367, 0).
object(o4911, tree).
at(o4911, 217, 183, 0).
object(o4912, van).
at(o4912, -211, 290, 0).
object(o4913, bench).
at(o4913, -1, 295, 0).
object(o4914, rock).
at(o4914, -79, 43, 0).
object(o4915, car).
at(o4915, 98, -360, 0).
object(o4916, truck).
at(o4916, -95, 276, 0).
object(o4917, person).
at(o4917, 167, -44, 0).
object(o4918, tree).
at(o4918, -53, -210, 0).
object(o4919, van).
at(o4919, -112, -215, 0).
object(o4920, bench).
at(o4920, -347, 131, 0).
object(o4921, rock).
at(o4921, -65, -380, 0).
object(o4922, car).
at(o4922, -380, -306, 0).
object(o4923, truck).
at(o4923, -365, -182, 0).
object(o4924, person).
at(o4924, -31, -75, 0).
object(o4925, tree).
at(o4925, 249, 271, 0).
object(o4926, van).
at(o4926, 208, -150, 0).
object(o4927, bench).
at(o4927, -89, 276, 0).
object(o4928, rock).
at(o4928, -383, -198, 0).
object(o4929, car).
at(o4929, 112, -179, 0).
object(o4930, truck).
at(o4930, 149, -79, 0).
object(o4931, person).
at(o4931, -264, 242, 0).
object(o4932, tree).
at(o4932, -74, 217, 0).
object(o4933, van).
at(o4933, -237, -199, 0).
object(o4934, bench).
at(o4934, 278, 17, 0).
object(o4935, rock).
at(o4935, -78, -82, 0).
object(o4936, car).
at(o4936, -347, 133, 0).
object(o4937, truck).
at(o4937, 31, -253, 0).
object(o4938, person).
at(o4938, 244, -133, 0).
object(o4939, tree).
at(o4939, -21, -67, 0).
object(o4940, van).
at(o4940, 162, -306, 0).
object(o4941, bench).
at(o4941, 304, 3, 0).
object(o4942, rock).
at(o4942, 394, -241, 0).
object(o4943, car).
at(o4943, -217, -30, 0).
object(o4944, truck).
at(o4944, 369, -263, 0).
object(o4945, person).
at(o4945, -328, -21, 0).
object(o4946, tree).
at(o4946, 43, 332, 0).
object(o4947, van).
at(o4947, 177, -164, 0).
object(o4948, bench).
at(o4948, 312, 192, 0).
object(o4949, rock).
at(o4949, -23, 307, 0).
object(o4950, car).
at(o4950, -389, 147, 0).
object(o4951, truck).
at(o4951, 45, -208, 0).
object(o4952, person).
at(o4952, -176, 85, 0).
object(o4953, tree).
at(o4953, -48, -305, 0).
object(o4954, van).
at(o4954, 275, 2, 0).
object(o4955, bench).
at(o4955, 199, 37, 0).
object(o4956, rock).
at(o4956, 6, 383, 0).
object(o4957, car).
at(o4957, -82, -326, 0).
object(o4958, truck).
at(o4958, 252, -191, 0).
object(o4959, person).
at(o4959, -359, -89, 0).
object(o4960, tree).
at(o4960, -192, 350, 0).
object(o4961, van).
at(o4961, 319, -67, 0).
object(o4962, bench).
at(o4962, -328, 59, 0).
object(o4963, rock).
at(o4963, 220, -393, 0).
object(o4964, car).
at(o4964, 214, -78, 0).
object(o4965, truck).
at(o4965, -116, -327, 0).
object(o4966, person).
at(o4966, 210, -349, 0).
object(o4967, tree).
at(o4967, -230, -158, 0).
object(o4968, van).
at(o4968, 87, -165, 0).
object(o4969, bench).
at(o4969, -237, -327, 0).
object(o4970, rock).
at(o4970, -353, -97, 0).
object(o4971, car).
at(o4971, -121, -140, 0).
object(o4972, truck).
at(o4972, 237, -344, 0).
object(o4973, person).
at(o4973, 297, 135, 0).
object(o4974, tree).
at(o4974, -209, 77, 0).
object(o4975, van).
at(o4975, -279, 361, 0).
object(o4976, bench).
at(o4976, 35, -279, 0).
object(o4977, rock).
at(o4977, 201, 362, 0).
object(o4978, car).
at(o4978, 244, 74, 0).
object(o4979, truck).
at(o4979, -262, -164, 0).
object(o4980, person).
at(o4980, 270, -315, 0).
object(o4981, tree).
at(o4981, -179, 339, 0).
object(o4982, van).
at(o4982, -137, -240, 0).
object(o4983, bench).
at(o4983, 350, -181, 0).
object(o4984, rock).
at(o4984, -235, -179, 0).
object(o4985, car).
at(o4985, 163, -139, 0).
object(o4986, truck).
at(o4986, 197, 195, 0).
object(o4987, person).
at(o4987, -53, 211, 0).
object(o4988, tree).
at(o4988, 121, 250, 0).
object(o4989, van).
at(o4989, -115, -144, 0).
object(o4990, bench).
at(o4990, 311, -253, 0).
object(o4991, rock).
at(o4991, 334, 120, 0).
object(o4992, car).
at(o4992, 105, -220, 0).
object(o4993, truck).
at(o4993, -314, -201, 0).
object(o4994, person).
at(o4994, 155, -358, 0).
object(o4995, tree).
at(o4995, 272, 375, 0).
object(o4996, van).
at(o4996, 286, 302, 0).
object(o4997, bench).
at(o4997, 128, 389, 0).
object(o4998, rock).
at(o4998, -128, 163, 0).
object(o4999, car).
at(o4999, -17, -60, 0).
object(o5000, truck).
at(o5000, -246, 121, 0).
object(o5001, person).
at(o5001, 177, -259, 0).
object(o5002, tree).
at(o5002, -71, -232, 0).
object(o5003, van).
at(o5003, 318, -11, 0).
object(o5004, bench).
at(o5004, -336, -30, 0).
object(o5005, rock).
at(o5005, -395, 148, 0).
object(o5006, car).
at(o5006, 362, 174, 0).
object(o5007, truck).
at(o5007, 234, -16, 0).
object(o5008, person).
at(o5008, -21, 283, 0).
object(o5009, tree).
at(o5009, 49, -264, 0).
object(o5010, van).
at(o5010, -41, -166, 0).
object(o5011, bench).
at(o5011, -117, -27, 0).
object(o5012, rock).
at(o5012, 243, 179, 0).
object(o5013, car).
at(o5013, 5, 95, 0).
object(o5014, truck).
at(o5014, 327, -381, 0).
object(o5015, person).
at(o5015, -74, 387, 0).
object(o5016, tree).
at(o5016, 186, -25, 0).
object(o5017, van).
at(o5017, 369, 330, 0).
object(o5018, bench).
at(o5018, -269, 167, 0).
object(o5019, rock).
at(o5019, -225, -316, 0).
object(o5020, car).
at(o5020, 110, 100, 0).
object(o5021, truck).
at(o5021, -301, 181, 0).
object(o5022, person).
at(o5022, -276, 279, 0).
object(o5023, tree).
at(o5023, 181, -186, 0).
object(o5024, van).
at(o5024, -149, 400, 0).
object(o5025, bench).
at(o5025, 116, 201, 0).
object(o5026, rock).
at(o5026, -294, 304, 0).
object(o5027, car).
at(o5027, -108, -44, 0).
object(o5028, truck).
at(o5028, 276, 188, 0).
object(o5029, person).
at(o5029, 378, -155, 0).
object(o5030, tree).
at(o5030, -84, 66, 0).
object(o5031, van).
at(o5031, 178, -160, 0).
object(o5032, bench).
at(o5032, -74, -252, 0).
object(o5033, rock).
at(o5033, 167, -395, 0).
object(o5034, car).
at(o5034, 60, 388, 0).
object(o5035, truck).
at(o5035, 142, 231, 0).
object(o5036, person).
at(o5036, -229, -136, 0).
object(o5037, tree).
at(o5037, 166, -206, 0).
object(o5038, van).
at(o5038, -190, -333, 0).
object(o5039, bench).
at(o5039, -11, -322, 0).
object(o5040, rock).
at(o5040, -143, -17, 0).
object(o5041, car).
at(o5041, 153, -257, 0).
object(o5042, truck).
at(o5042, -222, 286, 0).
object(o5043, person).
at(o5043, -98, 370, 0).
object(o5044, tree).
at(o5044, 25, -186, 0).
object(o5045, van).
at(o5045, 337, 36, 0).
object(o5046, bench).
at(o5046, -36, 92, 0).
object(o5047, rock).
at(o5047, 300, 150, 0).
object(o5048, car).
at(o5048, -131, -195, 0).
object(o5049, truck).
at(o5049, -114, 322, 0).
object(o5050, person).
at(o5050, 216, -119, 0).
object(o5051, tree).
at(o5051, 14, -235, 0).
object(o5052, van).
at(o5052, -312, -60, 0).
object(o5053, bench).
at(o5053, 226, -241, 0).
object(o5054, rock).
at(o5054, 295, -192, 0).
object(o5055, car).
at(o5055, -10, 121, 0).
object(o5056, truck).
at(o5056, -106, 161, 0).
object(o5057, person).
at(o5057, 192, -329, 0).
object(o5058, tree).
at(o5058, -377, 146, 0).
object(o5059, van).
at(o5059, -177, -369, 0).
object(o5060, bench).
at(o5060, 139, 334, 0).
object(o5061, rock).
at(o5061, 65, 316, 0).
object(o5062, car).
at(o5062, 322, 22, 0).
object(o5063, truck).
at(o5063, -121, 101, 0).
object(o5064, person).
at(o5064, 268, -18, 0).
object(o5065, tree).
at(o5065, -182, 301, 0).
object(o5066, van).
at(o5066, -44, -142, 0).
object(o5067, bench).
at(o5067, -186, 62, 0).
object(o5068, rock).
at(o5068, -125, -166, 0).
object(o5069, car).
at(o5069, 71, 363, 0).
object(o5070, truck).
at(o5070, -99, -12, 0).
object(o5071, person).
at(o5071, 102, 364, 0).
object(o5072, tree).
at(o5072, -106, -201, 0).
object(o5073, van).
at(o5073, -306, 75, 0).
object(o5074, bench).
at(o5074, -272, -38, 0).
object(o5075, rock).
at(o5075, 187, 391, 0).
object(o5076, car).
at(o5076, -258, -63, 0).
object(o5077, truck).
at(o5077, 124, -12, 0).
object(o5078, person).
at(o5078, -227, -393, 0).
object(o5079, tree).
at(o5079, 145, -146, 0).
object(o5080, van).
at(o5080, -229, -391, 0).
object(o5081, bench).
at(o5081, -31, -137, 0).
object(o5082, rock).
at(o5082, 11, 245, 0).
object(o5083, car).
at(o5083, 51, 247, 0).
object(o5084, truck).
at(o5084, -350, 234, 0).
object(o5085, person).
at(o5085, -10, 92, 0).
object(o5086, tree).
at(o5086, -252, 356, 0).
object(o5087, van).
at(o5087, 53, -23, 0).
object(o5088, bench).
at(o5088, 383, 126, 0).
object(o5089, rock).
at(o5089, 300, 244, 0).
object(o5090, car).
at(o5090, -264, -301, 0).
object(o5091, truck).
at(o5091, 200, -379, 0).
object(o5092, person).
at(o5092, -171, -75, 0).
object(o5093, tree).
at(o5093, 79, -386, 0).
object(o5094, van).
at(o5094, 114, -277, 0).
object(o5095, bench).
at(o5095, -246, 393, 0).
object(o5096, rock).
at(o5096, -302, -166, 0).
object(o5097, car).
at(o5097, -84, -1, 0).
object(o5098, truck).
at(o5098, -105, 212, 0).
object(o5099, person).
at(o5099, 377, -75, 0).
object(o5100, tree).
at(o5100, 311, 72, 0).
object(o5101, van).
at(o5101, 58, -333, 0).
object(o5102, bench).
at(o5102, -342, 378, 0).
object(o5103, rock).
at(o5103, -171, 180, 0).
object(o5104, car).
at(o5104, 60, 341, 0).
object(o5105, truck).
at(o5105, -259, -153, 0).
object(o5106, person).
at(o5106, 336, 27, 0).
object(o5107, tree).
at(o5107, -27, 344, 0).
object(o5108, van).
at(o5108, -257, -236, 0).
object(o5109, bench).
at(o5109, 324, 97, 0).
object(o5110, rock).
at(o5110, -255, 140, 0).
object(o5111, car).
at(o5111, 23, -347, 0).
object(o5112, truck).
at(o5112, -77, -396, 0).
object(o5113, person).
at(o5113, -74, 4, 0).
object(o5114, tree).
at(o5114, 17, 53, 0).
object(o5115, van).
at(o5115, 32, -88, 0).
object(o5116, bench).
at(o5116, 120, 115, 0).
object(o5117, rock).
at(o5117, -251, 215, 0).
object(o5118, car).
at(o5118, -182, -36, 0).
object(o5119, truck).
at(o5119, 249, 359, 0).
object(o5120, person).
at(o5120, -268, 74, 0).
object(o5121, tree).
at(o5121, 216, -159, 0).
object(o5122, van).
at(o5122, -212, -254, 0).
object(o5123, bench).
at(o5123, -139, -289, 0).
object(o5124, rock).
at(o5124, 233, -280, 0).
object(o5125, car).
at(o5125, -105, -29, 0).
object(o5126, truck).
at(o5126, -355, -391, 0).
object(o5127, person).
at(o5127, 266, -103, 0).
object(o5128, tree).
at(o5128, 162, -321, 0).
object(o5129, van).
at(o5129, -133, 66, 0).
object(o5130, bench).
at(o5130, -225, -306, 0).
object(o5131, rock).
at(o5131, -8, -254, 0).
object(o5132, car).
at(o5132, 375, -99, 0).
object(o5133, truck).
at(o5133, 74, -172, 0).
object(o5134, person).
at(o5134, -135, 296, 0).
object(o5135, tree).
at(o5135, -163, 71, 0).
object(o5136, van).
at(o5136, 391, 135, 0).
object(o5137, bench).
at(o5137, -99, -179, 0).
object(o5138, rock).
at(o5138, 290, 126, 0).
object(o5139, car).
at(o5139, 97, -212, 0).
object(o5140, truck).
at(o5140, 386, -263, 0).
object(o5141, person).
at(o5141, 386, 100, 0).
object(o5142, tree).
at(o5142, 36, 234, 0).
object(o5143, van).
at(o5143, 171, -280, 0).
object(o5144, bench).
at(o5144, -195, -227, 0).
object(o5145, rock).
at(o5145, -182, -121, 0).
object(o5146, car).
at(o5146, 237, 130, 0).
object(o5147, truck).
at(o5147, -160, 203, 0).
object(o5148, person).
at(o5148, -350, 16, 0).
object(o5149, tree).
at(o5149, -66, -8, 0).
object(o5150, van).
at(o5150, 365, -312, 0).
object(o5151, bench).
at(o5151, 316, 106, 0).
object(o5152, rock).
at(o5152, -53, -393, 0).
object(o5153, car).
at(o5153, -128, -227, 0).
object(o5154, truck).
at(o5154, 149, 156, 0).
object(o5155, person).
at(o5155, 42, -134, 0).
object(o5156, tree).
at(o5156, -310, -199, 0).
object(o5157, van).
at(o5157, -115, 123, 0).
object(o5158, bench).
at(o5158, 283, 67, 0).
object(o5159, rock).
at(o5159, -189, -132, 0).
object(o5160, car).
at(o5160, -20, 378, 0).
object(o5161, truck).
at(o5161, -155, -76, 0).
object(o5162, person).
at(o5162, -223, 12, 0).
object(o5163, tree).
at(o5163, -69, -375, 0).
object(o5164, van).
at(o5164, 101, -176, 0).
object(o5165, bench).
at(o5165, -1, 305, 0).
object(o5166, rock).
at(o5166, -12, -68, 0).
object(o5167, car).
at(o5167, -102, 197, 0).
object(o5168, truck).
at(o5168, -112, 245, 0).
object(o5169, person).
at(o5169, -372, 386, 0).
object(o5170, tree).
at(o5170, 257, -385, 0).
object(o5171, van).
at(o5171, -112, 13, 0).
object(o5172, bench).
at(o5172, 13, -362, 0).
object(o5173, rock).
at(o5173, -214, -326, 0).
object(o5174, car).
at(o5174, -247, 187, 0).
object(o5175, truck).
at(o5175, -345, 365, 0).
object(o5176, person).
at(o5176, 35, -259, 0).
object(o5177, tree).
at(o5177, -67, 162, 0).
object(o5178, van).
at(o5178, -257, -57, 0).
object(o5179, bench).
at(o5179, 175, -59, 0).
object(o5180, rock).
at(o5180, -186, -100, 0).
object(o5181, car).
at(o5181, 65, 16, 0).
object(o5182, truck).
at(o5182, -311, -325, 0).
object(o5183, person).
at(o5183, -194, -92, 0).
object(o5184, tree).
at(o5184, -207, -290, 0).
object(o5185, van).
at(o5185, -87, -216, 0).
object(o5186, bench).
at(o5186, -330, -12, 0).
object(o5187, rock).
at(o5187, 23, 68, 0).
object(o5188, car).
at(o5188, -95, -204, 0).
object(o5189, truck).
at(o5189, -348, 48, 0).
object(o5190, person).
at(o5190, 126, 21, 0).
object(o5191, tree).
at(o5191, -372, 4, 0).
object(o5192, van).
at(o5192, 109, 34, 0).
object(o5193, bench).
at(o5193, 84, 339, 0).
object(o5194, rock).
at(o5194, 394, 81, 0).
object(o5195, car).
at(o5195, -270, -140, 0).
object(o5196, truck).
at(o5196, -274, -101, 0).
object(o5197, person).
at(o5197, -125, 176, 0).
object(o5198, tree).
at(o5198, -255, -188, 0).
object(o5199, van).
at(o5199, -181, 182, 0).
object(o5200, bench).
at(o5200, 366, 306, 0).
object(o5201, rock).
at(o5201, 378, 72, 0).
object(o5202, car).
at(o5202, -48, 351, 0).
object(o5203, truck).
at(o5203, 204, 63, 0).
object(o5204, person).
at(o5204, 289, -49, 0).
object(o5205, tree).
at(o5205, -5, 14, 0).
object(o5206, van).
at(o5206, -72, 303, 0).
object(o5207, bench).
at(o5207, -153, 394, 0).
object(o5208, rock).
at(o5208, 224, -180, 0).
object(o5209, car).
at(o5209, 239, -255, 0).
object(o5210, truck).
at(o5210, -254, 224, 0).
object(o5211, person).
at(o5211, -276, -111, 0).
object(o5212, tree).
at(o5212, 303, -318, 0).
object(o5213, van).
at(o5213, -195, -172, 0).
object(o5214, bench).
at(o5214, -110, -237, 0).
object(o5215, rock).
at(o5215, 37, -352, 0).
object(o5216, car).
at(o5216, 70, -112, 0).
object(o5217, truck).
at(o5217, -99, 202, 0).
object(o5218, person).
at(o5218, -388, 200, 0).
object(o5219, tree).
at(o5219, -46, -64, 0).
object(o5220, van).
at(o5220, 264, -220, 0).
object(o5221, bench).
at(o5221, -283, -334, 0).
object(o5222, rock).
at(o5222, -283, -240, 0).
object(o5223, car).
at(o5223, 323, -151, 0).
object(o5224, truck).
at(o5224, 84, 207, 0).
object(o5225, person).
at(o5225, -356, -287, 0).
object(o5226, tree).
at(o5226, 17, 173, 0).
object(o5227, van).
at(o5227, -143, 330, 0).
object(o5228, bench).
at(o5228, 26, -326, 0).
object(o5229, rock).
at(o5229, -325, -102, 0).
object(o5230, car).
at(o5230, 262, 201, 0).
object(o5231, truck).
at(o5231, 122, 183, 0).
object(o5232, person).
at(o5232, 8, -382, 0).
object(o5233, tree).
at(o5233, -134, -242, 0).
object(o5234, van).
at(o5234, 146, -363, 0).
object(o5235, bench).
at(o5235, -268, -147, 0).
object(o5236, rock).
at(o5236, -61, 159, 0).
object(o5237, car).
at(o5237, -390, 389, 0).
object(o5238, truck).
at(o5238, 21, 266, 0).
object(o5239, person).
at(o5239, -114, -394, 0).
object(o5240, tree).
at(o5240, 328, -178, 0).
object(o5241, van).
at(o5241, 94, 350, 0).
object(o5242, bench).
at(o5242, -87, 181, 0).
object(o5243, rock).
at(o5243, -41, -157, 0).
object(o5244, car).
at(o5244, 391, 329, 0).
object(o5245, truck).
at(o5245, -229, 160, 0).
object(o5246, person).
at(o5246, 207, -42, 0).
object(o5247, tree).
at(o5247, -364, -81, 0).
object(o5248, van).
at(o5248, -320, -170, 0).
object(o5249, bench).
at(o5249, 171, 371, 0).
object(o5250, rock).
at(o5250, -189, 273, 0).
object(o5251, car).
at(o5251, -392, 201, 0).
object(o5252, truck).
at(o5252, 195, 237, 0).
object(o5253, person).
at(o5253, -367, 200, 0).
object(o5254, tree).
at(o5254, -302, -341, 0).
object(o5255, van).
at(o5255, -157, -387, 0).
object(o5256, bench).
at(o5256, -7, -206, 0).
object(o5257, rock).
at(o5257, -31, -50, 0).
object(o5258, car).
at(o5258, -329, -342, 0).
object(o5259, truck).
at(o5259, 323, 40, 0).
object(o5260, person).
at(o5260, 87, 254, 0).
object(o5261, tree).
at(o5261, 396, -323, 0).
object(o5262, van).
at(o5262, -146, 80, 0).
object(o5263, bench).
at(o5263, -205, 126, 0).
object(o5264, rock).
at(o5264, -18, 101, 0).
object(o5265, car).
at(o5265, -111, 284, 0).
object(o5266, truck).
at(o5266, 54, 255, 0).
object(o5267, person).
at(o5267, 7, 291, 0).
object(o5268, tree).
at(o5268, 115, -95, 0).
object(o5269, van).
at(o5269, -275, -348, 0).
object(o5270, bench).
at(o5270, -120, -22, 0).
object(o5271, rock).
at(o5271, -213, -363, 0).
object(o5272, car).
at(o5272, -185, 28, 0).
object(o5273, truck).
at(o5273, -14, 258, 0).
object(o5274, person).
at(o5274, -10, 328, 0).
object(o5275, tree).
at(o5275, -250, 70, 0).
object(o5276, van).
at(o5276, 27, -211, 0).
object(o5277, bench).
at(o5277, 32, 169, 0).
object(o5278, rock).
at(o5278, 388, 351, 0).
object(o5279, car).
at(o5279, -174, -290, 0).
object(o5280, truck).
at(o5280, -157, 396, 0).
object(o5281, person).
at(o5281, -371, 219, 0).
object(o5282, tree).
at(o5282, -298, -311, 0).
object(o5283, van).
at(o5283, 197, -318, 0).
object(o5284, bench).
at(o5284, 123, -111, 0).
object(o5285, rock).
at(o5285, 32, -277, 0).
object(o5286, car).
at(o5286, 234, 184, 0).
object(o5287, truck).
at(o5287, 345, -189, 0).
object(o5288, person).
at(o5288, 196, -45, 0).
object(o5289, tree).
at(o5289, -69, -23, 0).
object(o5290, van).
at(o5290, 160, -256, 0).
object(o5291, bench).
at(o5291, -96, -236, 0).
object(o5292, rock).
at(o5292, 326, 76, 0).
object(o5293, car).
at(o5293, -213, 363, 0).
object(o5294, truck).
at(o5294, -1, -393, 0).
object(o5295, person).
at(o5295, -161, -131, 0).
object(o5296, tree).
at(o5296, -108, 380, 0).
object(o5297, van).
at(o5297, -62, 80, 0).
object(o5298, bench).
at(o5298, 50, -357, 0).
object(o5299, rock).
at(o5299, -359, 46, 0).
object(o5300, car).
at(o5300, -98, 58, 0).
object(o5301, truck).
at(o5301, -41, 190, 0).
object(o5302, person).
at(o5302, -252, 318, 0).
object(o5303, tree).
at(o5303, 311, 181, 0).
object(o5304, van).
at(o5304, -103, -192, 0).
object(o5305, bench).
at(o5305, -364, -153, 0).
object(o5306, rock).
at(o5306, -395, -129, 0).
object(o5307, car).
at(o5307, 163, -132, 0).
object(o5308, truck).
at(o5308, 384, -335, 0).
object(o5309, person).
at(o5309, 334, 92, 0).
object(o5310, tree).
at(o5310, 161, 216, 0).
object(o5311, van).
at(o5311, -374, 8, 0).
object(o5312, bench).
at(o5312, 271, -237, 0).
object(o5313, rock).
at(o5313, -8, 56, 0).
object(o5314, car).
at(o5314, 311, -68, 0).
object(o5315, truck).
at(o5315, -191, -171, 0).
object(o5316, person).
at(o5316, -66, -190, 0).
object(o5317, tree).
at(o5317, -153, -233, 0).
object(o5318, van).
at(o5318, -351, -107, 0).
object(o5319, bench).
at(o5319, 39, 310, 0).
object(o5320, rock).
at(o5320, 155, -11, 0).
object(o5321, car).
at(o5321, 92, 86, 0).
object(o5322, truck).
at(o5322, 319, 103, 0).
object(o5323, person).
at(o5323, 397, -43, 0).
object(o5324, tree).
at(o5324, -215, -269, 0).
object(o5325, van).
at(o5325, -310, -284, 0).
object(o5326, bench).
at(o5326, -40, 206, 0).
object(o5327, rock).
at(o5327, 16, -91, 0).
object(o5328, car).
at(o5328, -12, -279, 0).
object(o5329, truck).
at(o5329, 29, 127, 0).
object(o5330, person).
at(o5330, 285, -375, 0).
object(o5331, tree).
at(o5331, -277, 48, 0).
object(o5332, van).
at(o5332, -360, -309, 0).
object(o5333, bench).
at(o5333, -345, 156, 0).
object(o5334, rock).
at(o5334, 198, -94, 0).
object(o5335, car).
at(o5335, -365, -136, 0).
object(o5336, truck).
at(o5336, -370, 392, 0).
object(o5337, person).
at(o5337, 22, 246, 0).
object(o5338, tree).
at(o5338, 361, 60, 0).
object(o5339, van).
at(o5339, -20, 183, 0).
object(o5340, bench).
at(o5340, 335, 323, 0).
object(o5341, rock).
at(o5341, -182, -175, 0).
object(o5342, car).
at(o5342, -289, 196, 0).
object(o5343, truck).
at(o5343, -213, -301, 0).
object(o5344, person).
at(o5344, -350, -183, 0).
object(o5345, tree).
at(o5345, -297, -341, 0).
object(o5346, van).
at(o5346, -40, -318, 0).
object(o5347, bench).
at(o5347, 245, -7, 0).
object(o5348, rock).
at(o5348, 238, -99, 0).
object(o5349, car).
at(o5349, 168, 323, 0).
object(o5350, truck).
at(o5350, 371, -126, 0).
object(o5351, person).
at(o5351, -277, 190, 0).
object(o5352, tree).
at(o5352, -179, 315, 0).
object(o5353, van).
at(o5353, -32, 330, 0).
object(o5354, bench).
at(o5354, -351, -55, 0).
object(o5355, rock).
at(o5355, 225, -179, 0).
object(o5356, car).
at(o5356, -331, 229, 0).
object(o5357, truck).
at(o5357, 184, -198, 0).
object(o5358, person).
at(o5358, 167, -96, 0).
object(o5359, tree).
at(o5359, -127, -70, 0).
object(o5360, van).
at(o5360, 87, -140, 0).
object(o5361, bench).
at(o5361, 146, 53, 0).
object(o5362, rock).
at(o5362, 194, 378, 0).
object(o5363, car).
at(o5363, 310, 65, 0).
object(o5364, truck).
at(o5364, -181, -43, 0).
object(o5365, person).
at(o5365, 92, -175, 0).
object(o5366, tree).
at(o5366, 62, 384, 0).
object(o5367, van).
at(o5367, 364, 227, 0).
object(o5368, bench).
at(o5368, 58, -244, 0).
object(o5369, rock).
at(o5369, -238, 126, 0).
object(o5370, car).
at(o5370, 129, -210, 0).
object(o5371, truck).
at(o5371, -31, -122, 0).
object(o5372, person).
at(o5372, 340, -147, 0).
object(o5373, tree).
at(o5373, 391, 142, 0).
object(o5374, van).
at(o5374, 194, 264, 0).
object(o5375, bench).
at(o5375, -251, -140, 0).
object(o5376, rock).
at(o5376, 280, -373, 0).
object(o5377, car).
at(o5377, 51, -348, 0).
object(o5378, truck).
at(o5378, -397, -186, 0).
object(o5379, person).
at(o5379, 157, -328, 0).
object(o5380, tree).
at(o5380, -216, 161, 0).
object(o5381, van).
at(o5381, 176, -92, 0).
object(o5382, bench).
at(o5382, 340, -30, 0).
object(o5383, rock).
at(o5383, 287, 399, 0).
object(o5384, car).
at(o5384, 185, -251, 0).
object(o5385, truck).
at(o5385, 279, 310, 0).
object(o5386, person).
at(o5386, 245, 76, 0).
object(o5387, tree).
at(o5387, 47, -244, 0).
object(o5388, van).
at(o5388, -165, 399, 0).
object(o5389, bench).
at(o5389, 276, 121, 0).
object(o5390, rock).
at(o5390, 58, -30, 0).
object(o5391, car).
at(o5391, 230, 247, 0).
object(o5392, truck).
at(o5392, -29, -371, 0).
object(o5393, person).
at(o5393, -265, 265, 0).
object(o5394, tree).
at(o5394, 359, 248, 0).
object(o5395, van).
at(o5395, 155, -333, 0).
object(o5396, bench).
at(o5396, -357, -145, 0).
object(o5397, rock).
at(o5397, -108, -9, 0).
object(o5398, car).
at(o5398, 283, -175, 0).
object(o5399, truck).
at(o5399, 42, -300, 0).
object(o5400, person).
at(o5400, -34, 198, 0).
object(o5401, tree).
at(o5401, -123, -373, 0).
object(o5402, van).
at(o5402, -284, -279, 0).
object(o5403, bench).
at(o5403, 54, 21, 0).
object(o5404, rock).
at(o5404, 61, -12, 0).
object(o5405, car).
at(o5405, 350, -75, 0).
object(o5406, truck).
at(o5406, -149, -274, 0).
object(o5407, person).
at(o5407, 169, 85, 0).
object(o5408, tree).
at(o5408, -118, 140, 0).
object(o5409, van).
at(o5409, -145, -29, 0).
object(o5410, bench).
at(o5410, -113, -7, 0).
object(o5411, rock).
at(o5411, -362, -299, 0).
object(o5412, car).
at(o5412, 32, -199, 0).
object(o5413, truck).
at(o5413, -141, 162, 0).
object(o5414, person).
at(o5414, 144, -225, 0).
object(o5415, tree).
at(o5415, -82, -44, 0).
object(o5416, van).
at(o5416, 256, 94, 0).
object(o5417, bench).
at(o5417, -220, -126, 0).
object(o5418, rock).
at(o5418, 43, -204, 0).
object(o5419, car).
at(o5419, -208, 212, 0).
object(o5420, truck).
at(o5420, 283, -100, 0).
object(o5421, person).
at(o5421, -137, -74, 0).
object(o5422, tree).
at(o5422, 35, 120, 0).
object(o5423, van).
at(o5423, 289, 273, 0).
object(o5424, bench).
at(o5424, -200, -167, 0).
object(o5425, rock).
at(o5425, -52, -349, 0).
object(o5426, car).
at(o5426, -312, 347, 0).
object(o5427, truck).
at(o5427, -191, 17, 0).
object(o5428, person).
at(o5428, 13, 12, 0).
object(o5429, tree).
at(o5429, 358, -367, 0).
object(o5430, van).
at(o5430, -336, 254, 0).
object(o5431, bench).
at(o5431, 336, 133, 0).
object(o5432, rock).
at(o5432, 256, 352, 0).
object(o5433, car).
at(o5433, 129, -326, 0).
object(o5434, truck).
at(o5434, 66, 13, 0).
object(o5435, person).
at(o5435, -352, 151, 0).
object(o5436, tree).
at(o5436, -303, -210, 0).
object(o5437, van).
at(o5437, 182, 340, 0).
object(o5438, bench).
at(o5438, -247, 212, 0).
object(o5439, rock).
at(o5439, 66, -291, 0).
object(o5440, car).
at(o5440, 393, 164, 0).
object(o5441, truck).
at(o5441, -135, -385, 0).
object(o5442, person).
at(o5442, -168, -284, 0).
object(o5443, tree).
at(o5443, 351, -309, 0).
object(o5444, van).
at(o5444, 77, -227, 0).
object(o5445, bench).
at(o5445, 113, -335, 0).
object(o5446, rock).
at(o5446, -298, 6, 0).
object(o5447, car).
at(o5447, 27, 130, 0).
object(o5448, truck).
at(o5448, 259, 252, 0).
object(o5449, person).
at(o5449, -385, -361, 0).
object(o5450, tree).
at(o5450, 282, 63, 0).
object(o5451, van).
at(o5451, 349, 10, 0).
object(o5452, bench).
at(o5452, -311, -93, 0).
object(o5453, rock).
at(o5453, 291, -44, 0).
object(o5454, car).
at(o5454, 159, 345, 0).
object(o5455, truck).
at(o5455, -73, -123, 0).
object(o5456, person).
at(o5456, -321, 202, 0).
object(o5457, tree).
at(o5457, 146, 208, 0).
object(o5458, van).
at(o5458, 340, -114, 0).
object(o5459, bench).
at(o5459, 187, -255, 0).
object(o5460, rock).
at(o5460, -82, -104, 0).
object(o5461, car).
at(o5461, 177, 216, 0).
object(o5462, truck).
at(o5462, 383, 257, 0).
object(o5463, person).
at(o5463, -19, -181, 0).
object(o5464, tree).
at(o5464, 199, 303, 0).
object(o5465, van).
at(o5465, -263, 97, 0).
object(o5466, bench).
at(o5466, 121, 7, 0).
object(o5467, rock).
at(o5467, -107, -382, 0).
object(o5468, car).
at(o5468, -167, -20, 0).
object(o5469, truck).
at(o5469, -66, 119, 0).
object(o5470, person).
at(o5470, -10, -187, 0).
object(o5471, tree).
at(o5471, -59, 224, 0).
object(o5472, van).
at(o5472, 293, 218, 0).
object(o5473, bench).
at(o5473, 297, 31, 0).
object(o5474, rock).
at(o5474, -148, 30, 0).
object(o5475, car).
at(o5475, -38, 303, 0).
object(o5476, truck).
at(o5476, 380, -109, 0).
object(o5477, person).
at(o5477, -67, -348, 0).
object(o5478, tree).
at(o5478, 316, 65, 0).
object(o5479, van).
at(o5479, 330, -266, 0).
object(o5480, bench).
at(o5480, -370, -313, 0).
object(o5481, rock).
at(o5481, 350, -123, 0).
object(o5482, car).
at(o5482, 221, 46, 0).
object(o5483, truck).
at(o5483, -396, -376, 0).
object(o5484, person).
at(o5484, -316, -326, 0).
object(o5485, tree).
at(o5485, -391, -317, 0).
object(o5486, van).
at(o5486, 181, 61, 0).
object(o5487, bench).
at(o5487, -1, -307, 0).
object(o5488, rock).
at(o5488, -51, -178, 0).
object(o5489, car).
at(o5489, 182, -118, 0).
object(o5490, truck).
at(o5490, -177, -201, 0).
object(o5491, person).
at(o5491, 19, 30, 0).
object(o5492, tree).
at(o5492, -204, -178, 0).
object(o5493, van).
at(o5493, -311, 243, 0).
object(o5494, bench).
at(o5494, 126, -212, 0).
object(o5495, rock).
at(o5495, -357, -64, 0).
object(o5496, car).
at(o5496, -180, -20, 0).
object(o5497, truck).
at(o5497, 295, -207, 0).
object(o5498, person).
at(o5498, -46, -106, 0).
object(o5499, tree).
at(o5499, 331, 322, 0).
object(o5500, van).
at(o5500, -233, -293, 0).
object(o5501, bench).
at(o5501, 43, 244, 0).
object(o5502, rock).
at(o5502, -251, -373, 0).
object(o5503, car).
at(o5503, 160, 157, 0).
object(o5504, truck).
at(o5504, 268, -171, 0).
object(o5505, person).
at(o5505, 2, -185, 0).
object(o5506, tree).
at(o5506, -48, -383, 0).
object(o5507, van).
at(o5507, 362, -271, 0).
object(o5508, bench).
at(o5508, 223, -264, 0).
object(o5509, rock).
at(o5509, -144, -21, 0).
object(o5510, car).
at(o5510, -175, -67, 0).
object(o5511, truck).
at(o5511, -2, -201, 0).
object(o5512, person).
at(o5512, -8, 385, 0).
object(o5513, tree).
at(o5513, 319, -104, 0).
object(o5514, van).
at(o5514, 42, -328, 0).
object(o5515, bench).
at(o5515, 98, 143, 0).
object(o5516, rock).
at(o5516, 4, -171, 0).
object(o5517, car).
at(o5517, -119, -263, 0).
object(o5518, truck).
at(o5518, -101, 279, 0).
object(o5519, person).
at(o5519, -198, -163, 0).
object(o5520, tree).
at(o5520, -344, 121, 0).
object(o5521, van).
at(o5521, -164, 82, 0).
object(o5522, bench).
at(o5522, -50, -46, 0).
object(o5523, rock).
at(o5523, 303, -189, 0).
object(o5524, car).
at(o5524, -167, 171, 0).
object(o5525, truck).
at(o5525, -48, -222, 0).
object(o5526, person).
at(o5526, 358, 392, 0).
object(o5527, tree).
at(o5527, -395, 255, 0).
object(o5528, van).
at(o5528, 200, -234, 0).
object(o5529, bench).
at(o5529, 281, -143, 0).
object(o5530, rock).
at(o5530, 131, -177, 0).
object(o5531, car).
at(o5531, 3, -299, 0).
object(o5532, truck).
at(o5532, -233, 128, 0).
object(o5533, person).
at(o5533, 208, 293, 0).
object(o5534, tree).
at(o5534, -77, 76, 0).
object(o5535, van).
at(o5535, 143, 332, 0).
object(o5536, bench).
at(o5536, -11, -155, 0).
object(o5537, rock).
at(o5537, 250, -309, 0).
object(o5538, car).
at(o5538, -282, 179, 0).
object(o5539, truck).
at(o5539, 386, -213, 0).
object(o5540, person).
at(o5540, -365, -380, 0).
object(o5541, tree).
at(o5541, 24, -190, 0).
object(o5542, van).
at(o5542, 293, 160, 0).
object(o5543, bench).
at(o5543, -274, 377, 0).
object(o5544, rock).
at(o5544, 202, 7, 0).
object(o5545, car).
at(o5545, 119, 326, 0).
object(o5546, truck).
at(o5546, -50, -352, 0).
object(o5547, person).
at(o5547, 329, -187, 0).
object(o5548, tree).
at(o5548, 133, 34, 0).
object(o5549, van).
at(o5549, -23, 91, 0).
object(o5550, bench).
at(o5550, 255, -246, 0).
object(o5551, rock).
at(o5551, 262, 132, 0).
object(o5552, car).
at(o5552, 338, 156, 0).
object(o5553, truck).
at(o5553, 116, 355, 0).
object(o5554, person).
at(o5554, -223, -4, 0).
object(o5555, tree).
at(o5555, -192, -174, 0).
object(o5556, van).
at(o5556, 9, -164, 0).
object(o5557, bench).
at(o5557, 66, -191, 0).
object(o5558, rock).
at(o5558, -45, 323, 0).
object(o5559, car).
at(o5559, 379, 241, 0).
object(o5560, truck).
at(o5560, -265, -375, 0).
object(o5561, person).
at(o5561, -292, -321, 0).
object(o5562, tree).
at(o5562, 21, -369, 0).
object(o5563, van).
at(o5563, -114, -270, 0).
object(o5564, bench).
at(o5564, 364, -386, 0).
object(o5565, rock).
at(o5565, 357, 225, 0).
object(o5566, car).
at(o5566, 130, -377, 0).
object(o5567, truck).
at(o5567, 20, -392, 0).
object(o5568, person).
at(o5568, 356, -321, 0).
object(o5569, tree).
at(o5569, -268, 362, 0).
object(o5570, van).
at(o5570, -357, 227, 0).
object(o5571, bench).
at(o5571, -85, -302, 0).
object(o5572, rock).
at(o5572, -124, -66, 0).
object(o5573, car).
at(o5573, 0, 363, 0).
object(o5574, truck).
at(o5574, -103, -314, 0).
object(o5575, person).
at(o5575, 280, -228, 0).
object(o5576, tree).
at(o5576, 328, -239, 0).
object(o5577, van).
at(o5577, -134, -254, 0).
object(o5578, bench).
at(o5578, -254, -334, 0).
object(o5579, rock).
at(o5579, 164, -364, 0).
object(o5580, car).
at(o5580, -94, -181, 0).
object(o5581, truck).
at(o5581, -193, 263, 0).
object(o5582, person).
at(o5582, 18, -50, 0).
object(o5583, tree).
at(o5583, 266, -122, 0).
object(o5584, van).
at(o5584, 41, 88, 0).
object(o5585, bench).
at(o5585, 187, 58, 0).
object(o5586, rock).
at(o5586, 188, -222, 0).
object(o5587, car).
at(o5587, 110, -186, 0).
object(o5588, truck).
at(o5588, 77, -387, 0).
object(o5589, person).
at(o5589, 169, 369, 0).
object(o5590, tree).
at(o5590, 116, -194, 0).
object(o5591, van).
at(o5591, 213, -204, 0).
object(o5592, bench).
at(o5592, -114, 164, 0).
object(o5593, rock).
at(o5593, -85, 85, 0).
object(o5594, car).
at(o5594, 318, -308, 0).
object(o5595, truck).
at(o5595, -325, -247, 0).
object(o5596, person).
at(o5596, -198, -200, 0).
object(o5597, tree).
at(o5597, -388, -96, 0).
object(o5598, van).
at(o5598, 203, 23, 0).
object(o5599, bench).
at(o5599, -108, 200, 0).
object(o5600, rock).
at(o5600, 384, 285, 0).
object(o5601, car).
at(o5601, -78, 347, 0).
object(o5602, truck).
at(o5602, 256, -297, 0).
object(o5603, person).
at(o5603, -208, -114, 0).
object(o5604, tree).
at(o5604, 251, 223, 0).
object(o5605, van).
at(o5605, 349, 202, 0).
object(o5606, bench).
at(o5606, 159, -295, 0).
object(o5607, rock).
at(o5607, 218, -106, 0).
object(o5608, car).
at(o5608, -162, 389, 0).
object(o5609, truck).
at(o5609, 224, 25, 0).
object(o5610, person).
at(o5610, 222, -370, 0).
object(o5611, tree).
at(o5611, -323, 385, 0).
object(o5612, van).
at(o5612, 128, 78, 0).
object(o5613, bench).
at(o5613, 241, -3, 0).
object(o5614, rock).
at(o5614, -11, 202, 0).
object(o5615, car).
at(o5615, -240, 72, 0).
object(o5616, truck).
at(o5616, 22, 304, 0).
object(o5617, person).
at(o5617, -67, 58, 0).
object(o5618, tree).
at(o5618, 397, -294, 0).
object(o5619, van).
at(o5619, -47, 382, 0).
object(o5620, bench).
at(o5620, -67, 295, 0).
object(o5621, rock).
at(o5621, 228, -78, 0).
object(o5622, car).
at(o5622, -56, -228, 0).
object(o5623, truck).
at(o5623, 87, -315, 0).
object(o5624, person).
at(o5624, 347, 198, 0).
object(o5625, tree).
at(o5625, -90, -71, 0).
object(o5626, van).
at(o5626, 12, -349, 0).
object(o5627, bench).
at(o5627, -177, 11, 0).
object(o5628, rock).
at(o5628, 176, 206, 0).
object(o5629, car).
at(o5629, -55, 394, 0).
object(o5630, truck).
at(o5630, -257, -167, 0).
object(o5631, person).
at(o5631, 330, 114, 0).
object(o5632, tree).
at(o5632, -62, 209, 0).
object(o5633, van).
at(o5633, 285, -196, 0).
object(o5634, bench).
at(o5634, 47, 65, 0).
object(o5635, rock).
at(o5635, 100, -234, 0).
object(o5636, car).
at(o5636, -109, -96, 0).
object(o5637, truck).
at(o5637, -86, 359, 0).
object(o5638, person).
at(o5638, -97, -275, 0).
object(o5639, tree).
at(o5639, 73, -179, 0).
object(o5640, van).
at(o5640, -44, -262, 0).
object(o5641, bench).
at(o5641, -96, -230, 0).
object(o5642, rock).
at(o5642, 188, 0, 0).
object(o5643, car).
at(o5643, 153, 189, 0).
object(o5644, truck).
at(o5644, -280, -184, 0).
object(o5645, person).
at(o5645, -3, 265, 0).
object(o5646, tree).
at(o5646, 224, -400, 0).
object(o5647, van).
at(o5647, -175, 267, 0).
object(o5648, bench).
at(o5648, -350, -74, 0).
object(o5649, rock).
at(o5649, 297, 298, 0).
object(o5650, car).
at(o5650, -357, 295, 0).
object(o5651, truck).
at(o5651, -397, 33, 0).
object(o5652, person).
at(o5652, -264, 184, 0).
object(o5653, tree).
at(o5653, -43, 10, 0).
object(o5654, van).
at(o5654, -239, 251, 0).
object(o5655, bench).
at(o5655, 74, -108, 0).
object(o5656, rock).
at(o5656, -134, -11, 0).
object(o5657, car).
at(o5657, -385, -210, 0).
object(o5658, truck).
at(o5658, -368, -353, 0).
object(o5659, person).
at(o5659, 335, -49, 0).
object(o5660, tree).
at(o5660, 107, 56, 0).
object(o5661, van).
at(o5661, -32, -400, 0).
object(o5662, bench).
at(o5662, -330, -376, 0).
object(o5663, rock).
at(o5663, 222, -167, 0).
object(o5664, car).
at(o5664, 265, 60, 0).
object(o5665, truck).
at(o5665, 183, 341, 0).
object(o5666, person).
at(o5666, -12, 259, 0).
object(o5667, tree).
at(o5667, 95, 304, 0).
object(o5668, van).
at(o5668, -174, 5, 0).
object(o5669, bench).
at(o5669, 123, -271, 0).
object(o5670, rock).
at(o5670, 51, 182, 0).
object(o5671, car).
at(o5671, 387, -101, 0).
object(o5672, truck).
at(o5672, 176, -366, 0).
object(o5673, person).
at(o5673, 342, 103, 0).
object(o5674, tree).
at(o5674, 275, -235, 0).
object(o5675, van).
at(o5675, -30, -31, 0).
object(o5676, bench).
at(o5676, -47, -254, 0).
object(o5677, rock).
at(o5677, -166, -348, 0).
object(o5678, car).
at(o5678, -374, -147, 0).
object(o5679, truck).
at(o5679, 172, 1, 0).
object(o5680, person).
at(o5680, -55, 364, 0).
object(o5681, tree).
at(o5681, -240, -291, 0).
object(o5682, van).
at(o5682, -394, -141, 0).
object(o5683, bench).
at(o5683, 346, -129, 0).
object(o5684, rock).
at(o5684, 253, 192, 0).
object(o5685, car).
at(o5685, -167, 150, 0).
object(o5686, truck).
at(o5686, 344, -314, 0).
object(o5687, person).
at(o5687, -72, 197, 0).
object(o5688, tree).
at(o5688, 384, -302, 0).
object(o5689, van).
at(o5689, -293, 249, 0).
object(o5690, bench).
at(o5690, -108, -57, 0).
object(o5691, rock).
at(o5691, 256, 314, 0).
object(o5692, car).
at(o5692, 44, -274, 0).
object(o5693, truck).
at(o5693, 237, 232, 0).
object(o5694, person).
at(o5694, 7, -285, 0).
object(o5695, tree).
at(o5695, 34, -231, 0).
object(o5696, van).
at(o5696, 48, 331, 0).
object(o5697, bench).
at(o5697, 89, -223, 0).
object(o5698, rock).
at(o5698, -216, -69, 0).
object(o5699, car).
at(o5699, 42, 331, 0).
object(o5700, truck).
at(o5700, -387, -100, 0).
object(o5701, person).
at(o5701, -118, -119, 0).
object(o5702, tree).
at(o5702, -345, 201, 0).
object(o5703, van).
at(o5703, 284, -190, 0).
object(o5704, bench).
at(o5704, 249, -390, 0).
object(o5705, rock).
at(o5705, -98, 380, 0).
object(o5706, car).
at(o5706, -118, -45, 0).
object(o5707, truck).
at(o5707, -143, -302, 0).
object(o5708, person).
at(o5708, 220, 328, 0).
object(o5709, tree).
at(o5709, 0, -347, 0).
object(o5710, van).
at(o5710, 95, -246, 0).
object(o5711, bench).
at(o5711, 204, 201, 0).
object(o5712, rock).
at(o5712, -238, -69, 0).
object(o5713, car).
at(o5713, -208, 239, 0).
object(o5714, truck).
at(o5714, -146, 240, 0).
object(o5715, person).
at(o5715, -338, 321, 0).
object(o5716, tree).
at(o5716, -73, -226, 0).
object(o5717, van).
at(o5717, 354, 370, 0).
object(o5718, bench).
at(o5718, -319, -275, 0).
object(o5719, rock).
at(o5719, -200, 354, 0).
object(o5720, car).
at(o5720, -12, 335, 0).
object(o5721, truck).
at(o5721, 313, 307, 0).
object(o5722, person).
at(o5722, 35, 344, 0).
object(o5723, tree).
at(o5723, 348, 118, 0).
object(o5724, van).
at(o5724, -227, -174, 0).
object(o5725, bench).
at(o5725, 23, 381, 0).
object(o5726, rock).
at(o5726, -331, 379, 0).
object(o5727, car).
at(o5727, 393, -98, 0).
object(o5728, truck).
at(o5728, 23, 107, 0).
object(o5729, person).
at(o5729, 52, -161, 0).
object(o5730, tree).
at(o5730, 386, -158, 0).
object(o5731, van).
at(o5731, 307, -150, 0).
object(o5732, bench).
at(o5732, -207, 103, 0).
object(o5733, rock).
at(o5733, 379, -2, 0).
object(o5734, car).
at(o5734, -92, -88, 0).
object(o5735, truck).
at(o5735, 364, -284, 0).
object(o5736, person).
at(o5736, 257, 121, 0).
object(o5737, tree).
at(o5737, 266, -195, 0).
object(o5738, van).
at(o5738, 259, -217, 0).
object(o5739, bench).
at(o5739, 137, 159, 0).
object(o5740, rock).
at(o5740, -357, 258, 0).
object(o5741, car).
at(o5741, 345, 258, 0).
object(o5742, truck).
at(o5742, -68, 225, 0).
object(o5743, person).
at(o5743, -376, -316, 0).
object(o5744, tree).
at(o5744, -58, 330, 0).
object(o5745, van).
at(o5745, 281, 25, 0).
object(o5746, bench).
at(o5746, -233, -103, 0).
object(o5747, rock).
at(o5747, -29, -5, 0).
object(o5748, car).
at(o5748, -165, 314, 0).
object(o5749, truck).
at(o5749, -160, 132, 0).
object(o5750, person).
at(o5750, 126, 201, 0).
object(o5751, tree).
at(o5751, -107, 385, 0).
object(o5752, van).
at(o5752, 183, 0, 0).
object(o5753, bench).
at(o5753, 147, 319, 0).
object(o5754, rock).
at(o5754, 261, -70, 0).
object(o5755, car).
at(o5755, 27, 398, 0).
object(o5756, truck).
at(o5756, -244, 264, 0).
object(o5757, person).
at(o5757, -280, -202, 0).
object(o5758, tree).
at(o5758, -166, 46, 0).
object(o5759, van).
at(o5759, -159, 3, 0).
object(o5760, bench).
at(o5760, -197, -61, 0).
object(o5761, rock).
at(o5761, -36, -193, 0).
object(o5762, car).
at(o5762, 241, -118, 0).
object(o5763, truck).
at(o5763, 250, -177, 0).
object(o5764, person).
at(o5764, -217, -374, 0).
object(o5765, tree).
at(o5765, 348, -372, 0).
object(o5766, van).
at(o5766, 367, -113, 0).
object(o5767, bench).
at(o5767, 219, 25, 0).
object(o5768, rock).
at(o5768, -102, 326, 0).
object(o5769, car).
at(o5769, -175, 379, 0).
object(o5770, truck).
at(o5770, 255, 120, 0).
object(o5771, person).
at(o5771, 364, 230, 0).
object(o5772, tree).
at(o5772, -227, 361, 0).
object(o5773, van).
at(o5773, -251, 27, 0).
object(o5774, bench).
at(o5774, -304, 242, 0).
object(o5775, rock).
at(o5775, 171, -331, 0).
object(o5776, car).
at(o5776, 241, -111, 0).
object(o5777, truck).
at(o5777, 127, -338, 0).
object(o5778, person).
at(o5778, 212, 144, 0).
object(o5779, tree).
at(o5779, 259, 109, 0).
object(o5780, van).
at(o5780, 53, 186, 0).
object(o5781, bench).
at(o5781, 194, 73, 0).
object(o5782, rock).
at(o5782, 245, 174, 0).
object(o5783, car).
at(o5783, 62, -38, 0).
object(o5784, truck).
at(o5784, -285, 213, 0).
object(o5785, person).
at(o5785, 17, -201, 0).
object(o5786, tree).
at(o5786, -107, 389, 0).
object(o5787, van).
at(o5787, -190, 285, 0).
object(o5788, bench).
at(o5788, 239, -96, 0).
object(o5789, rock).
at(o5789, -297, -387, 0).
object(o5790, car).
at(o5790, -165, -212, 0).
object(o5791, truck).
at(o5791, -40, 355, 0).
object(o5792, person).
at(o5792, -374, 289, 0).
object(o5793, tree).
at(o5793, -162, -46, 0).
object(o5794, van).
at(o5794, 75, -367, 0).
object(o5795, bench).
at(o5795, -234, 38, 0).
object(o5796, rock).
at(o5796, 152, -290, 0).
object(o5797, car).
at(o5797, -25, -190, 0).
object(o5798, truck).
at(o5798, 180, -343, 0).
object(o5799, person).
at(o5799, 346, 227, 0).
object(o5800, tree).
at(o5800, -178, 313, 0).
object(o5801, van).
at(o5801, -190, -282, 0).
object(o5802, bench).
at(o5802, 89, -175, 0).
object(o5803, rock).
at(o5803, 52, -37, 0).
object(o5804, car).
at(o5804, 336, -111, 0).
object(o5805, truck).
at(o5805, 284, -99, 0).
object(o5806, person).
at(o5806, -39, -175, 0).
object(o5807, tree).
at(o5807, 378, -44, 0).
object(o5808, van).
at(o5808, 376, 384, 0).
object(o5809, bench).
at(o5809, -207, -78, 0).
object(o5810, rock).
at(o5810, 266, -383, 0).
object(o5811, car).
at(o5811, -4, 5, 0).
object(o5812, truck).
at(o5812, 11, 136, 0).
object(o5813, person).
at(o5813, -91, 259, 0).
object(o5814, tree).
at(o5814, -190, 246, 0).
object(o5815, van).
at(o5815, -230, 83, 0).
object(o5816, bench).
at(o5816, -204, 320, 0).
object(o5817, rock).
at(o5817, 61, 386, 0).
object(o5818, car).
at(o5818, -28, 257, 0).
object(o5819, truck).
at(o5819, -312, -116, 0).
object(o5820, person).
at(o5820, -241, 116, 0).
object(o5821, tree).
at(o5821, 155, 381, 0).
object(o5822, van).
at(o5822, -69, -200, 0).
object(o5823, bench).
at(o5823, -279, -162, 0).
object(o5824, rock).
at(o5824, -21, 328, 0).
object(o5825, car).
at(o5825, 193, 340, 0).
object(o5826, truck).
at(o5826, 5, -268, 0).
object(o5827, person).
at(o5827, 245, 94, 0).
object(o5828, tree).
at(o5828, 201, 141, 0).
object(o5829, van).
at(o5829, 353, -159, 0).
object(o5830, bench).
at(o5830, 267, 229, 0).
object(o5831, rock).
at(o5831, 386, 353, 0).
object(o5832, car).
at(o5832, 262, 48, 0).
object(o5833, truck).
at(o5833, -57, -68, 0).
object(o5834, person).
at(o5834, -121, 138, 0).
object(o5835, tree).
at(o5835, 181, -265, 0).
object(o5836, van).
at(o5836, -234, -38, 0).
object(o5837, bench).
at(o5837, 148, -160, 0).
object(o5838, rock).
at(o5838, -366, -56, 0).
object(o5839, car).
at(o5839, -259, 108, 0).
object(o5840, truck).
at(o5840, -168, -372, 0).
object(o5841, person).
at(o5841, 110, -70, 0).
object(o5842, tree).
at(o5842, 189, 300, 0).
object(o5843, van).
at(o5843, -337, 47, 0).
object(o5844, bench).
at(o5844, -346, 392, 0).
object(o5845, rock).
at(o5845, -276, 233, 0).
object(o5846, car).
at(o5846, 207, 99, 0).
object(o5847, truck).
at(o5847, 154, 126, 0).
object(o5848, person).
at(o5848, 30, -258, 0).
object(o5849, tree).
at(o5849, -249, -228, 0).
object(o5850, van).
at(o5850, 390, 115, 0).
object(o5851, bench).
at(o5851, 336, -150, 0).
object(o5852, rock).
at(o5852, -212, -68, 0).
object(o5853, car).
at(o5853, -291, 25, 0).
object(o5854, truck).
at(o5854, 359, -109, 0).
object(o5855, person).
at(o5855, -2, -36, 0).
object(o5856, tree).
at(o5856, 393, 221, 0).
object(o5857, van).
at(o5857, -165, -20, 0).
object(o5858, bench).
at(o5858, 125, -388, 0).
object(o5859, rock).
at(o5859, 337, -139, 0).
object(o5860, car).
at(o5860, -87, -6, 0).
object(o5861, truck).
at(o5861, 336, 328, 0).
object(o5862, person).
at(o5862, -387, 154, 0).
object(o5863, tree).
at(o5863, 181, -246, 0).
object(o5864, van).
at(o5864, 374, -55, 0).
object(o5865, bench).
at(o5865, -304, -51, 0).
object(o5866, rock).
at(o5866, 145, 293, 0).
object(o5867, car).
at(o5867, 170, 298, 0).
object(o5868, truck).
at(o5868, 214, -364, 0).
object(o5869, person).
at(o5869, -30, 158, 0).
object(o5870, tree).
at(o5870, 157, 20, 0).
object(o5871, van).
at(o5871, -302, 357, 0).
object(o5872, bench).
at(o5872, 194, -21, 0).
object(o5873, rock).
at(o5873, -148, -219, 0).
object(o5874, car).
at(o5874, 355, -342, 0).
object(o5875, truck).
at(o5875, -175, -60, 0).
object(o5876, person).
at(o5876, 217, 385, 0).
object(o5877, tree).
at(o5877, 292, 207, 0).
object(o5878, van).
at(o5878, 198, 116, 0).
object(o5879, bench).
at(o5879, 102, 232, 0).
object(o5880, rock).
at(o5880, 252, -364, 0).
object(o5881, car).
at(o5881, 335, 258, 0).
object(o5882, truck).
at(o5882, 210, -133, 0).
object(o5883, person).
at(o5883, 3, -92, 0).
object(o5884, tree).
at(o5884, -93, 184, 0).
object(o5885, van).
at(o5885, -123, 74, 0).
object(o5886, bench).
at(o5886, 331, 107, 0).
object(o5887, rock).
at(o5887, 398, -238, 0).
object(o5888, car).
at(o5888, 205, 44, 0).
object(o5889, truck).
at(o5889, 71, -363, 0).
object(o5890, person).
at(o5890, -100, -236, 0).
object(o5891, tree).
at(o5891, 380, -132, 0).
object(o5892, van).
at(o5892, 394, 157, 0).
object(o5893, bench).
at(o5893, 247, -360, 0).
object(o5894, rock).
at(o5894, 198, -238, 0).
object(o5895, car).
at(o5895, -35, -314, 0).
object(o5896, truck).
at(o5896, 311, 57, 0).
object(o5897, person).
at(o5897, -288, 201, 0).
object(o5898, tree).
at(o5898, -302, 92, 0).
object(o5899, van).
at(o5899, 245, -260, 0).
object(o5900, bench).
at(o5900, -119, 170, 0).
object(o5901, rock).
at(o5901, 237, 27, 0).
object(o5902, car).
at(o5902, 75, 210, 0).
object(o5903, truck).
at(o5903, 5, -9, 0).
object(o5904, person).
at(o5904, -358, 177, 0).
object(o5905, tree).
at(o5905, 232, -388, 0).
object(o5906, van).
at(o5906, -1, -184, 0).
object(o5907, bench).
at(o5907, -257, -289, 0).
object(o5908, rock).
at(o5908, 361, -176, 0).
object(o5909, car).
at(o5909, 48, -90, 0).
object(o5910, truck).
at(o5910, 185, 199, 0).
object(o5911, person).
at(o5911, 332, 53, 0).
object(o5912, tree).
at(o5912, 178, -300, 0).
object(o5913, van).
at(o5913, 355, -44, 0).
object(o5914, bench).
at(o5914, -348, -375, 0).
object(o5915, rock).
at(o5915, 315, -100, 0).
object(o5916, car).
at(o5916, 15, 25, 0).
object(o5917, truck).
at(o5917, -161, -297, 0).
object(o5918, person).
at(o5918, 314, 75, 0).
object(o5919, tree).
at(o5919, -273, 327, 0).
object(o5920, van).
at(o5920, -377, 151, 0).
object(o5921, bench).
at(o5921, 367, 36, 0).
object(o5922, rock).
at(o5922, -260, 241, 0).
object(o5923, car).
at(o5923, -50, -331, 0).
object(o5924, truck).
at(o5924, 365, -107, 0).
object(o5925, person).
at(o5925, -50, 147, 0).
object(o5926, tree).
at(o5926, 125, 248, 0).
object(o5927, van).
at(o5927, -294, -400, 0).
object(o5928, bench).
at(o5928, 62, 105, 0).
object(o5929, rock).
at(o5929, -386, 254, 0).
object(o5930, car).
at(o5930, -98, -354, 0).
object(o5931, truck).
at(o5931, -323, -185, 0).
object(o5932, person).
at(o5932, 135, -206, 0).
object(o5933, tree).
at(o5933, 210, 47, 0).
object(o5934, van).
at(o5934, 174, 24, 0).
object(o5935, bench).
at(o5935, -255, -325, 0).
object(o5936, rock).
at(o5936, -172, -348, 0).
object(o5937, car).
at(o5937, 357, -386, 0).
object(o5938, truck).
at(o5938, -80, 187, 0).
object(o5939, person).
at(o5939, -203, -79, 0).
object(o5940, tree).
at(o5940, 173, -340, 0).
object(o5941, van).
at(o5941, 105, 120, 0).
object(o5942, bench).
at(o5942, -327, 146, 0).
object(o5943, rock).
at(o5943, 67, -383, 0).
object(o5944, car).
at(o5944, 265, -76, 0).
object(o5945, truck).
at(o5945, 289, 226, 0).
object(o5946, person).
at(o5946, 125, -91, 0).
object(o5947, tree).
at(o5947, 194, 249, 0).
object(o5948, van).
at(o5948, -37, 241, 0).
object(o5949, bench).
at(o5949, 284, -169, 0).
object(o5950, rock).
at(o5950, 361, -229, 0).
object(o5951, car).
at(o5951, -354, -115, 0).
object(o5952, truck).
at(o5952, -183, 131, 0).
object(o5953, person).
at(o5953, -226, -256, 0).
object(o5954, tree).
at(o5954, 315, 78, 0).
object(o5955, van).
at(o5955, 17, 332, 0).
object(o5956, bench).
at(o5956, 194, -339, 0).
object(o5957, rock).
at(o5957, -396, 287, 0).
object(o5958, car).
at(o5958, 328, -208, 0).
object(o5959, truck).
at(o5959, -243, 164, 0).
object(o5960, person).
at(o5960, -48, 196, 0).
object(o5961, tree).
at(o5961, 70, 16, 0).
object(o5962, van).
at(o5962, -258, -195, 0).
object(o5963, bench).
at(o5963, -104, -163, 0).
object(o5964, rock).
at(o5964, 350, -23, 0).
object(o5965, car).
at(o5965, 206, 100, 0).
object(o5966, truck).
at(o5966, -198, 117, 0).
object(o5967, person).
at(o5967, 198, 235, 0).
object(o5968, tree).
at(o5968, -174, -34, 0).
object(o5969, van).
at(o5969, 194, -109, 0).
object(o5970, bench).
at(o5970, 99, 386, 0).
object(o5971, rock).
at(o5971, -380, -206, 0).
object(o5972, car).
at(o5972, 190, -174, 0).
object(o5973, truck).
at(o5973, -243, 65, 0).
object(o5974, person).
at(o5974, 333, 229, 0).
object(o5975, tree).
at(o5975, -244, 392, 0).
object(o5976, van).
at(o5976, 25, -180, 0).
object(o5977, bench).
at(o5977, 181, 312, 0).
object(o5978, rock).
at(o5978, -16, -151, 0).
object(o5979, car).
at(o5979, 340, -364, 0).
object(o5980, truck).
at(o5980, -153, -395, 0).
object(o5981, person).
at(o5981, -76, -387, 0).
object(o5982, tree).
at(o5982, 288, 344, 0).
object(o5983, van).
at(o5983, 169, -301, 0).
object(o5984, bench).
at(o5984, -134, -370, 0).
object(o5985, rock).
at(o5985, -164, 32, 0).
object(o5986, car).
at(o5986, -386, 218, 0).
object(o5987, truck).
at(o5987, -105, -345, 0).
object(o5988, person).
at(o5988, -288, 270, 0).
object(o5989, tree).
at(o5989, 129, 114, 0).
object(o5990, van).
at(o5990, 378, -112, 0).
object(o5991, bench).
at(o5991, 246, 259, 0).
object(o5992, rock).
at(o5992, 15, -229, 0).
object(o5993, car).
at(o5993, 173, -221, 0).
object(o5994, truck).
at(o5994, 368, 292, 0).
object(o5995, person).
at(o5995, 399, -347, 0).
object(o5996, tree).
at(o5996, 149, -287, 0).
object(o5997, van).
at(o5997, 383, -87, 0).
object(o5998, bench).
at(o5998, -10, 184, 0).
object(o5999, rock).
at(o5999, 381, -35, 0).
object(o6000, car).
at(o6000, 57, 199, 0).
object(o6001, truck).
at(o6001, 41, -267, 0).
object(o6002, person).
at(o6002, -81, -383, 0).
object(o6003, tree).
at(o6003, -122, -189, 0).
object(o6004, van).
at(o6004, -247, -65, 0).
object(o6005, bench).
at(o6005, 331, -135, 0).
object(o6006, rock).
at(o6006, -137, -311, 0).
object(o6007, car).
at(o6007, 108, -281, 0).
object(o6008, truck).
at(o6008, -396, 17, 0).
object(o6009, person).
at(o6009, 251, -23, 0).
object(o6010, tree).
at(o6010, 106, 142, 0).
object(o6011, van).
at(o6011, -181, -31, 0).
object(o6012, bench).
at(o6012, -297, 93, 0).
object(o6013, rock).
at(o6013, -111, -181, 0).
object(o6014, car).
at(o6014, 185, 261, 0).
object(o6015, truck).
at(o6015, -36, -321, 0).
object(o6016, person).
at(o6016, -329, 322, 0).
object(o6017, tree).
at(o6017, 67, 257, 0).
object(o6018, van).
at(o6018, 297, 108, 0).
object(o6019, bench).
at(o6019, 38, 398, 0).
object(o6020, rock).
at(o6020, -197, 244, 0).
object(o6021, car).
at(o6021, -41, 144, 0).
object(o6022, truck).
at(o6022, -41, -81, 0).
object(o6023, person).
at(o6023, 58, 378, 0).
object(o6024, tree).
at(o6024, 95, 69, 0).
object(o6025, van).
at(o6025, 337, 243, 0).
object(o6026, bench).
at(o6026, 240, -47, 0).
object(o6027, rock).
at(o6027, -378, 194, 0).
object(o6028, car).
at(o6028, -229, -397, 0).
object(o6029, truck).
at(o6029, -172, -252, 0).
object(o6030, person).
at(o6030, -149, -379, 0).
object(o6031, tree).
at(o6031, -171, -219, 0).
object(o6032, van).
at(o6032, -47, -2, 0).
object(o6033, bench).
at(o6033, 296, 82, 0).
object(o6034, rock).
at(o6034, -266, 378, 0).
object(o6035, car).
at(o6035, 124, -235, 0).
object(o6036, truck).
at(o6036, -185, 8, 0).
object(o6037, person).
at(o6037, 37, 342, 0).
object(o6038, tree).
at(o6038, 205, 299, 0).
object(o6039, van).
at(o6039, 178, -42, 0).
object(o6040, bench).
at(o6040, -364, 342, 0).
object(o6041, rock).
at(o6041, -306, 250, 0).
object(o6042, car).
at(o6042, -28, -236, 0).
object(o6043, truck).
at(o6043, -356, -378, 0).
object(o6044, person).
at(o6044, -342, -17, 0).
object(o6045, tree).
at(o6045, -62, 5, 0).
object(o6046, van).
at(o6046, 49, -398, 0).
object(o6047, bench).
at(o6047, -74, 1, 0).
object(o6048, rock).
at(o6048, 21, -181, 0).
object(o6049, car).
at(o6049, 364, 7, 0).
object(o6050, truck).
at(o6050, 32, -250, 0).
object(o6051, person).
at(o6051, 41, 147, 0).
object(o6052, tree).
at(o6052, -3, -110, 0).
object(o6053, van).
at(o6053, 150, 137, 0).
object(o6054, bench).
at(o6054, 283, 283, 0).
object(o6055, rock).
at(o6055, -328, -332, 0).
object(o6056, car).
at(o6056, -265, -180, 0).
object(o6057, truck).
at(o6057, 104, 243, 0).
object(o6058, person).
at(o6058, 201, -49, 0).
object(o6059, tree).
at(o6059, 399, -198, 0).
object(o6060, van).
at(o6060, -293, 37, 0).
object(o6061, bench).
at(o6061, 55, -264, 0).
object(o6062, rock).
at(o6062, -241, -7, 0).
object(o6063, car).
at(o6063, 94, 397, 0).
object(o6064, truck).
at(o6064, -130, 330, 0).
object(o6065, person).
at(o6065, 313, -387, 0).
object(o6066, tree).
at(o6066, 385, -136, 0).
object(o6067, van).
at(o6067, 14, -81, 0).
object(o6068, bench).
at(o6068, 339, 174, 0).
object(o6069, rock).
at(o6069, 163, -184, 0).
object(o6070, car).
at(o6070, 250, 211, 0).
object(o6071, truck).
at(o6071, 269, 381, 0).
object(o6072, person).
at(o6072, 6, 365, 0).
object(o6073, tree).
at(o6073, -306, 371, 0).
object(o6074, van).
at(o6074, 288, -282, 0).
object(o6075, bench).
at(o6075, -214, 317, 0).
object(o6076, rock).
at(o6076, 170, 188, 0).
object(o6077, car).
at(o6077, 286, 66, 0).
object(o6078, truck).
at(o6078, -69, -85, 0).
object(o6079, person).
at(o6079, -94, 155, 0).
object(o6080, tree).
at(o6080, 177, 327, 0).
object(o6081, van).
at(o6081, -318, 380, 0).
object(o6082, bench).
at(o6082, 212, -313, 0).
object(o6083, rock).
at(o6083, 326, -84, 0).
object(o6084, car).
at(o6084, -229, -7, 0).
object(o6085, truck).
at(o6085, -165, -328, 0).
object(o6086, person).
at(o6086, -101, -6, 0).
object(o6087, tree).
at(o6087, -158, -325, 0).
object(o6088, van).
at(o6088, 216, -153, 0).
object(o6089, bench).
at(o6089, 290, 317, 0).
object(o6090, rock).
at(o6090, -327, 21, 0).
object(o6091, car).
at(o6091, 240, 106, 0).
object(o6092, truck).
at(o6092, -390, -393, 0).
object(o6093, person).
at(o6093, -305, 380, 0).
object(o6094, tree).
at(o6094, 170, 46, 0).
object(o6095, van).
at(o6095, -250, 399, 0).
object(o6096, bench).
at(o6096, -46, -391, 0).
object(o6097, rock).
at(o6097, -203, -36, 0).
object(o6098, car).
at(o6098, 316, -354, 0).
object(o6099, truck).
at(o6099, -159, -382, 0).
object(o6100, person).
at(o6100, -303, 11, 0).
object(o6101, tree).
at(o6101, 263, -355, 0).
object(o6102, van).
at(o6102, 219, -98, 0).
object(o6103, bench).
at(o6103, 177, -148, 0).
object(o6104, rock).
at(o6104, 78, -147, 0).
object(o6105, car).
at(o6105, 208, 165, 0).
object(o6106, truck).
at(o6106, -131, -184, 0).
object(o6107, person).
at(o6107, -20, -48, 0).
object(o6108, tree).
at(o6108, 164, 163, 0).
object(o6109, van).
at(o6109, -322, -331, 0).
object(o6110, bench).
at(o6110, -99, -212, 0).
object(o6111, rock).
at(o6111, 263, 3, 0).
object(o6112, car).
at(o6112, 104, -357, 0).
object(o6113, truck).
at(o6113, 173, -374, 0).
object(o6114, person).
at(o6114, 195, -68, 0).
object(o6115, tree).
at(o6115, 94, 159, 0).
object(o6116, van).
at(o6116, 251, 353, 0).
object(o6117, bench).
at(o6117, -385, -106, 0).
object(o6118, rock).
at(o6118, -337, -23, 0).
object(o6119, car).
at(o6119, 189, -305, 0).
object(o6120, truck).
at(o6120, 74, 248, 0).
object(o6121, person).
at(o6121, 210, 88, 0).
object(o6122, tree).
at(o6122, -231, -22, 0).
object(o6123, van).
at(o6123, 173, -25, 0).
object(o6124, bench).
at(o6124, -373, -74, 0).
object(o6125, rock).
at(o6125, -146, 271, 0).
object(o6126, car).
at(o6126, 34, 372, 0).
object(o6127, truck).
at(o6127, 122, 141, 0).
object(o6128, person).
at(o6128, 130, 123, 0).
object(o6129, tree).
at(o6129, -24, 172, 0).
object(o6130, van).
at(o6130, -168, -247, 0).
object(o6131, bench).
at(o6131, -283, 161, 0).
object(o6132, rock).
at(o6132, -157, 218, 0).
object(o6133, car).
at(o6133, -228, -265, 0).
object(o6134, truck).
at(o6134, 388, -326, 0).
object(o6135, person).
at(o6135, 121, 379, 0).
object(o6136, tree).
at(o6136, 236, 250, 0).
object(o6137, van).
at(o6137, 34, 252, 0).
object(o6138, bench).
at(o6138, -88, -397, 0).
object(o6139, rock).
at(o6139, -266, 166, 0).
object(o6140, car).
at(o6140, 208, -196, 0).
object(o6141, truck).
at(o6141, -99, -333, 0).
object(o6142, person).
at(o6142, 157, 347, 0).
object(o6143, tree).
at(o6143, 16, -215, 0).
object(o6144, van).
at(o6144, -117, 66, 0).
object(o6145, bench).
at(o6145, 93, 52, 0).
object(o6146, rock).
at(o6146, -285, 339, 0).
object(o6147, car).
at(o6147, -387, -334, 0).
object(o6148, truck).
at(o6148, -371, 58, 0).
object(o6149, person).
at(o6149, 171, 169, 0).
object(o6150, tree).
at(o6150, 4, 329, 0).
object(o6151, van).
at(o6151, 239, 39, 0).
object(o6152, bench).
at(o6152, 271, 108, 0).
object(o6153, rock).
at(o6153, 148, -227, 0).
object(o6154, car).
at(o6154, -169, -264, 0).
object(o6155, truck).
at(o6155, 56, -376, 0).
object(o6156, person).
at(o6156, -318, -206, 0).
object(o6157, tree).
at(o6157, 145, -335, 0).
object(o6158, van).
at(o6158, 276, -378, 0).
object(o6159, bench).
at(o6159, 6, 55, 0).
object(o6160, rock).
at(o6160, -288, -182, 0).
object(o6161, car).
at(o6161, 203, -6, 0).
object(o6162, truck).
at(o6162, 182, -196, 0).
object(o6163, person).
at(o6163, -366, 379, 0).
object(o6164, tree).
at(o6164, 92, 126, 0).
object(o6165, van).
at(o6165, 145, -359, 0).
object(o6166, bench).
at(o6166, 325, -281, 0).
object(o6167, rock).
at(o6167, -387, -195, 0).
object(o6168, car).
at(o6168, -158, 329, 0).
object(o6169, truck).
at(o6169, 368, -72, 0).
object(o6170, person).
at(o6170, 250, -387, 0).
object(o6171, tree).
at(o6171, -64, 280, 0).
object(o6172, van).
at(o6172, -256, 362, 0).
object(o6173, bench).
at(o6173, -43, -108, 0).
object(o6174, rock).
at(o6174, 284, 129, 0).
object(o6175, car).
at(o6175, -94, 118, 0).
object(o6176, truck).
at(o6176, 56, 63, 0).
object(o6177, person).
at(o6177, -355, -384, 0).
object(o6178, tree).
at(o6178, 278, 10, 0).
object(o6179, van).
at(o6179, -94, 221, 0).
object(o6180, bench).
at(o6180, -156, 156, 0).
object(o6181, rock).
at(o6181, -205, 223, 0).
object(o6182, car).
at(o6182, 95, 282, 0).
object(o6183, truck).
at(o6183, 368, -223, 0).
object(o6184, person).
at(o6184, 396, 323, 0).
object(o6185, tree).
at(o6185, -93, 160, 0).
object(o6186, van).
at(o6186, -82, 388, 0).
object(o6187, bench).
at(o6187, 127, -98, 0).
object(o6188, rock).
at(o6188, 308, -325, 0).
object(o6189, car).
at(o6189, 250, -152, 0).
object(o6190, truck).
at(o6190, -40, -131, 0).
object(o6191, person).
at(o6191, 215, 100, 0).
object(o6192, tree).
at(o6192, -394, 109, 0).
object(o6193, van).
at(o6193, 271, -346, 0).
object(o6194, bench).
at(o6194, 237, -335, 0).
object(o6195, rock).
at(o6195, -388, -62, 0).
object(o6196, car).
at(o6196, 368, -204, 0).
object(o6197, truck).
at(o6197, -249, 95, 0).
object(o6198, person).
at(o6198, -187, -43, 0).
object(o6199, tree).
at(o6199, -113, -77, 0).
object(o6200, van).
at(o6200, 70, 276, 0).
object(o6201, bench).
at(o6201, -38, -35, 0).
object(o6202, rock).
at(o6202, 188, 91, 0).
object(o6203, car).
at(o6203, -292, 221, 0).
object(o6204, truck).
at(o6204, -314, 398, 0).
object(o6205, person).
at(o6205, 34, 110, 0).
object(o6206, tree).
at(o6206, 9, 311, 0).
object(o6207, van).
at(o6207, 6, 296, 0).
object(o6208, bench).
at(o6208, -320, 266, 0).
object(o6209, rock).
at(o6209, 72, -164, 0).
object(o6210, car).
at(o6210, 172, -105, 0).
object(o6211, truck).
at(o6211, 61, 192, 0).
object(o6212, person).
at(o6212, 139, -316, 0).
object(o6213, tree).
at(o6213, -52, 336, 0).
object(o6214, van).
at(o6214, 77, 147, 0).
object(o6215, bench).
at(o6215, -96, -170, 0).
object(o6216, rock).
at(o6216, 299, 4, 0).
object(o6217, car).
at(o6217, -280, -213, 0).
object(o6218, truck).
at(o6218, 42, -346, 0).
object(o6219, person).
at(o6219, -88, 272, 0).
object(o6220, tree).
at(o6220, 299, 147, 0).
object(o6221, van).
at(o6221, -11, -301, 0).
object(o6222, bench).
at(o6222, 317, -134, 0).
object(o6223, rock).
at(o6223, -328, 57, 0).
object(o6224, car).
at(o6224, 399, 196, 0).
object(o6225, truck).
at(o6225, 278, -153, 0).
object(o6226, person).
at(o6226, 105, -350, 0).
object(o6227, tree).
at(o6227, 123, -176, 0).
object(o6228, van).
at(o6228, -78, -123, 0).
object(o6229, bench).
at(o6229, -202, -332, 0).
object(o6230, rock).
at(o6230, -358, -234, 0).
object(o6231, car).
at(o6231, -397, 116, 0).
object(o6232, truck).
at(o6232, -123, -276, 0).
object(o6233, person).
at(o6233, -265, -40, 0).
object(o6234, tree).
at(o6234, 235, -252, 0).
object(o6235, van).
at(o6235, -377, 343, 0).
object(o6236, bench).
at(o6236, -221, 259, 0).
object(o6237, rock).
at(o6237, 147, -96, 0).
object(o6238, car).
at(o6238, -275, 138, 0).
object(o6239, truck).
at(o6239, -343, 140, 0).
object(o6240, person).
at(o6240, 148, -307, 0).
object(o6241, tree).
at(o6241, -274, 20, 0).
object(o6242, van).
at(o6242, -158, -92, 0).
object(o6243, bench).
at(o6243, -38, 134, 0).
object(o6244, rock).
at(o6244, -212, 353, 0).
object(o6245, car).
at(o6245, -156, 247, 0).
object(o6246, truck).
at(o6246, -13, 386, 0).
object(o6247, person).
at(o6247, -29, -317, 0).
object(o6248, tree).
at(o6248, -290, 30, 0).
object(o6249, van).
at(o6249, 276, 162, 0).
object(o6250, bench).
at(o6250, 329, 357, 0).
object(o6251, rock).
at(o6251, 365, -295, 0).
object(o6252, car).
at(o6252, -244, 170, 0).
object(o6253, truck).
at(o6253, 48, 289, 0).
object(o6254, person).
at(o6254, -339, 242, 0).
object(o6255, tree).
at(o6255, -296, -259, 0).
object(o6256, van).
at(o6256, 327, -133, 0).
object(o6257, bench).
at(o6257, 172, 250, 0).
object(o6258, rock).
at(o6258, -300, 16, 0).
object(o6259, car).
at(o6259, 104, -330, 0).
object(o6260, truck).
at(o6260, -174, 42, 0).
object(o6261, person).
at(o6261, 117, -30, 0).
object(o6262, tree).
at(o6262, 348, -111, 0).
object(o6263, van).
at(o6263, -263, 173, 0).
object(o6264, bench).
at(o6264, -116, 257, 0).
object(o6265, rock).
at(o6265, -382, 50, 0).
object(o6266, car).
at(o6266, -37, -314, 0).
object(o6267, truck).
at(o6267, -86, -34, 0).
object(o6268, person).
at(o6268, -181, 111, 0).
object(o6269, tree).
at(o6269, -363, -380, 0).
object(o6270, van).
at(o6270, -12, 13, 0).
object(o6271, bench).
at(o6271, -148, 162, 0).
object(o6272, rock).
at(o6272, -362, 190, 0).
object(o6273, car).
at(o6273, -326, 199, 0).
object(o6274, truck).
at(o6274, 83, -161, 0).
object(o6275, person).
at(o6275, 336, -82, 0).
object(o6276, tree).
at(o6276, 301, -247, 0).
object(o6277, van).
at(o6277, 313, 294, 0).
object(o6278, bench).
at(o6278, -84, -153, 0).
object(o6279, rock).
at(o6279, -386, -210, 0).
object(o6280, car).
at(o6280, 117, 64, 0).
object(o6281, truck).
at(o6281, 210, -352, 0).
object(o6282, person).
at(o6282, 321, -66, 0).
object(o6283, tree).
at(o6283, -120, -88, 0).
object(o6284, van).
at(o6284, 366, 367, 0).
object(o6285, bench).
at(o6285, -217, -379, 0).
object(o6286, rock).
at(o6286, 256, -349, 0).
object(o6287, car).
at(o6287, -275, 259, 0).
object(o6288, truck).
at(o6288, 17, -108, 0).
object(o6289, person).
at(o6289, 43, 169, 0).
object(o6290, tree).
at(o6290, -8, -355, 0).
object(o6291, van).
at(o6291, 369, -42, 0).
object(o6292, bench).
at(o6292, 317, -17, 0).
object(o6293, rock).
at(o6293, 202, 360, 0).
object(o6294, car).
at(o6294, 182, 161, 0).
object(o6295, truck).
at(o6295, 83, -156, 0).
object(o6296, person).
at(o6296, -368, 170, 0).
object(o6297, tree).
at(o6297, -400, 294, 0).
object(o6298, van).
at(o6298, -59, 51, 0).
object(o6299, bench).
at(o6299, 94, 117, 0).
object(o6300, rock).
at(o6300, 227, -351, 0).
object(o6301, car).
at(o6301, 369, 108, 0).
object(o6302, truck).
at(o6302, -285, 156, 0).
object(o6303, person).
at(o6303, -123, -231, 0).
object(o6304, tree).
at(o6304, 298, 55, 0).
object(o6305, van).
at(o6305, 325, -213, 0).
object(o6306, bench).
at(o6306, -269, 320, 0).
object(o6307, rock).
at(o6307, -11, 171, 0).
object(o6308, car).
at(o6308, -120, -93, 0).
object(o6309, truck).
at(o6309, -374, 18, 0).
object(o6310, person).
at(o6310, -399, -310, 0).
object(o6311, tree).
at(o6311, 146, 68, 0).
object(o6312, van).
at(o6312, 63, 181, 0).
object(o6313, bench).
at(o6313, 240, 368, 0).
object(o6314, rock).
at(o6314, -352, 289, 0).
object(o6315, car).
at(o6315, 389, -367, 0).
object(o6316, truck).
at(o6316, -233, 201, 0).
object(o6317, person).
at(o6317, 27, -38, 0).
object(o6318, tree).
at(o6318, 274, -331, 0).
object(o6319, van).
at(o6319, 175, -278, 0).
object(o6320, bench).
at(o6320, 315, -291, 0).
object(o6321, rock).
at(o6321, 56, 139, 0).
object(o6322, car).
at(o6322, 333, -354, 0).
object(o6323, truck).
at(o6323, 229, -94, 0).
object(o6324, person).
at(o6324, -333, -168, 0).
object(o6325, tree).
at(o6325, -300, -84, 0).
object(o6326, van).
at(o6326, -386, 351, 0).
object(o6327, bench).
at(o6327, -151, 261, 0).
object(o6328, rock).
at(o6328, -97, -374, 0).
object(o6329, car).
at(o6329, -271, 2, 0).
object(o6330, truck).
at(o6330, 358, 229, 0).
object(o6331, person).
at(o6331, 138, -160, 0).
object(o6332, tree).
at(o6332, -22, -105, 0).
object(o6333, van).
at(o6333, 143, -269, 0).
object(o6334, bench).
at(o6334, 224, -298, 0).
object(o6335, rock).
at(o6335, -347, -162, 0).
object(o6336, car).
at(o6336, -373, -65, 0).
object(o6337, truck).
at(o6337, -108, -210, 0).
object(o6338, person).
at(o6338, -254, 320, 0).
object(o6339, tree).
at(o6339, -358, -38, 0).
object(o6340, van).
at(o6340, 354, -71, 0).
object(o6341, bench).
at(o6341, 292, -254, 0).
object(o6342, rock).
at(o6342, 92, 240, 0).
object(o6343, car).
at(o6343, -283, -307, 0).
object(o6344, truck).
at(o6344, 58, 150, 0).
object(o6345, person).
at(o6345, 394, 366, 0).
object(o6346, tree).
at(o6346, -386, -221, 0).
object(o6347, van).
at(o6347, -163, 67, 0).
object(o6348, bench).
at(o6348, -139, -66, 0).
object(o6349, rock).
at(o6349, 278, -110, 0).
object(o6350, car).
at(o6350, -358, 180, 0).
object(o6351, truck).
at(o6351, 188, -236, 0).
object(o6352, person).
at(o6352, 131, -299, 0).
object(o6353, tree).
at(o6353, -82, -73, 0).
object(o6354, van).
at(o6354, -48, 123, 0).
object(o6355, bench).
at(o6355, 48, 0, 0).
object(o6356, rock).
at(o6356, 375, -218, 0).
object(o6357, car).
at(o6357, 258, -241, 0).
object(o6358, truck).
at(o6358, -300, -357, 0).
object(o6359, person).
at(o6359, 366, 250, 0).
object(o6360, tree).
at(o6360, -300, -75, 0).
object(o6361, van).
at(o6361, -29, -37, 0).
object(o6362, bench).
at(o6362, 392, -302, 0).
object(o6363, rock).
at(o6363, -17, -298, 0).
object(o6364, car).
at(o6364, 400, 93, 0).
object(o6365, truck).
at(o6365, 246, 348, 0).
object(o6366, person).
at(o6366, 271, 354, 0).
object(o6367, tree).
at(o6367, -297, -85, 0).
object(o6368, van).
at(o6368, -239, 142, 0).
object(o6369, bench).
at(o6369, -178, 25, 0).
object(o6370, rock).
at(o6370, -103, 186, 0).
object(o6371, car).
at(o6371, -68, 381, 0).
object(o6372, truck).
at(o6372, -206, -87, 0).
object(o6373, person).
at(o6373, 176, -102, 0).
object(o6374, tree).
at(o6374, -254, -159, 0).
object(o6375, van).
at(o6375, -373, 100, 0).
object(o6376, bench).
at(o6376, -39, -201, 0).
object(o6377, rock).
at(o6377, -26, -309, 0).
object(o6378, car).
at(o6378, -117, -204, 0).
object(o6379, truck).
at(o6379, 356, 157, 0).
object(o6380, person).
at(o6380, -272, -340, 0).
object(o6381, tree).
at(o6381, 164, 368, 0).
object(o6382, van).
at(o6382, -19, -284, 0).
object(o6383, bench).
at(o6383, 250, -330, 0).
object(o6384, rock).
at(o6384, -307, 82, 0).
object(o6385, car).
at(o6385, 227, 380, 0).
object(o6386, truck).
at(o6386, -145, -176, 0).
object(o6387, person).
at(o6387, 180, 144, 0).
object(o6388, tree).
at(o6388, -11, -248, 0).
object(o6389, van).
at(o6389, 282, -209, 0).
object(o6390, bench).
at(o6390, -207, -316, 0).
object(o6391, rock).
at(o6391, -213, 17, 0).
object(o6392, car).
at(o6392, -201, 356, 0).
object(o6393, truck).
at(o6393, -329, -179, 0).
object(o6394, person).
at(o6394, -388, -296, 0).
object(o6395, tree).
at(o6395, 273, -322, 0).
object(o6396, van).
at(o6396, 350, -222, 0).
object(o6397, bench).
at(o6397, -6, 359, 0).
object(o6398, rock).
at(o6398, -74, -237, 0).
object(o6399, car).
at(o6399, 371, 354, 0).
object(o6400, truck).
at(o6400, 322, -141, 0).
object(o6401, person).
at(o6401, -363, -101, 0).
object(o6402, tree).
at(o6402, 28, 43, 0).
object(o6403, van).
at(o6403, 209, 397, 0).
object(o6404, bench).
at(o6404, 53, -263, 0).
object(o6405, rock).
at(o6405, 379, -282, 0).
object(o6406, car).
at(o6406, -367, -156, 0).
object(o6407, truck).
at(o6407, -78, 362, 0).
object(o6408, person).
at(o6408, -38, -247, 0).
object(o6409, tree).
at(o6409, 173, -84, 0).
object(o6410, van).
at(o6410, 83, -242, 0).
object(o6411, bench).
at(o6411, -353, 347, 0).
object(o6412, rock).
at(o6412, -226, 322, 0).
object(o6413, car).
at(o6413, -40, -209, 0).
object(o6414, truck).
at(o6414, 170, -116, 0).
object(o6415, person).
at(o6415, -126, -297, 0).
object(o6416, tree).
at(o6416, -151, -370, 0).
object(o6417, van).
at(o6417, -265, -252, 0).
object(o6418, bench).
at(o6418, -324, 341, 0).
object(o6419, rock).
at(o6419, -133, -333, 0).
object(o6420, car).
at(o6420, -207, 175, 0).
object(o6421, truck).
at(o6421, -169, 273, 0).
object(o6422, person).
at(o6422, 353, 213, 0).
object(o6423, tree).
at(o6423, -300, 373, 0).
object(o6424, van).
at(o6424, -225, 392, 0).
object(o6425, bench).
at(o6425, -191, -148, 0).
object(o6426, rock).
at(o6426, 100, 22, 0).
object(o6427, car).
at(o6427, 391, -114, 0).
object(o6428, truck).
at(o6428, -143, 230, 0).
object(o6429, person).
at(o6429, 34, -133, 0).
object(o6430, tree).
at(o6430, 398, -4, 0).
object(o6431, van).
at(o6431, -92, -18, 0).
object(o6432, bench).
at(o6432, -175, 18, 0).
object(o6433, rock).
at(o6433, -374, 85, 0).
object(o6434, car).
at(o6434, -83, -280, 0).
object(o6435, truck).
at(o6435, 119, -149, 0).
object(o6436, person).
at(o6436, 128, 177, 0).
object(o6437, tree).
at(o6437, 204, -281, 0).
object(o6438, van).
at(o6438, -318, -28, 0).
object(o6439, bench).
at(o6439, -271, 46, 0).
object(o6440, rock).
at(o6440, 178, -176, 0).
object(o6441, car).
at(o6441, -371, 369, 0).
object(o6442, truck).
at(o6442, -168, 153, 0).
object(o6443, person).
at(o6443, 117, 58, 0).
object(o6444, tree).
at(o6444, -382, -285, 0).
object(o6445, van).
at(o6445, -311, -275, 0).
object(o6446, bench).
at(o6446, 308, 96, 0).
object(o6447, rock).
at(o6447, -211, -400, 0).
object(o6448, car).
at(o6448, 379, -46, 0).
object(o6449, truck).
at(o6449, -149, -98, 0).
object(o6450, person).
at(o6450, 255, -30, 0).
object(o6451, tree).
at(o6451, 179, 282, 0).
object(o6452, van).
at(o6452, -44, 373, 0).
object(o6453, bench).
at(o6453, -217, 399, 0).
object(o6454, rock).
at(o6454, -54, 310, 0).
object(o6455, car).
at(o6455, 176, 34, 0).
object(o6456, truck).
at(o6456, 218, 240, 0).
object(o6457, person).
at(o6457, 399, -216, 0).
object(o6458, tree).
at(o6458, -27, -256, 0).
object(o6459, van).
at(o6459, -112, 376, 0).
object(o6460, bench).
at(o6460, 161, 270, 0).
object(o6461, rock).
at(o6461, 45, -303, 0).
object(o6462, car).
at(o6462, -100, -1, 0).
object(o6463, truck).
at(o6463, -38, 367, 0).
object(o6464, person).
at(o6464, -317, 80, 0).
object(o6465, tree).
at(o6465, 90, 272, 0).
object(o6466, van).
at(o6466, 383, 301, 0).
object(o6467, bench).
at(o6467, -337, -190, 0).
object(o6468, rock).
at(o6468, 129, 274, 0).
object(o6469, car).
at(o6469, 38, -150, 0).
object(o6470, truck).
at(o6470, 183, -260, 0).
object(o6471, person).
at(o6471, 313, -310, 0).
object(o6472, tree).
at(o6472, -160, 141, 0).
object(o6473, van).
at(o6473, -212, -57, 0).
object(o6474, bench).
at(o6474, 316, 245, 0).
object(o6475, rock).
at(o6475, 30, 319, 0).
object(o6476, car).
at(o6476, 74, -104, 0).
object(o6477, truck).
at(o6477, 343, 143, 0).
object(o6478, person).
at(o6478, 200, -178, 0).
object(o6479, tree).
at(o6479, -229, -79, 0).
object(o6480, van).
at(o6480, 332, -295, 0).
object(o6481, bench).
at(o6481, -35, -93, 0).
object(o6482, rock).
at(o6482, -179, 328, 0).
object(o6483, car).
at(o6483, -226, -354, 0).
object(o6484, truck).
at(o6484, -315, 191, 0).
object(o6485, person).
at(o6485, -97, 159, 0).
object(o6486, tree).
at(o6486, 278, -138, 0).
object(o6487, van).
at(o6487, 123, -265, 0).
object(o6488, bench).
at(o6488, 27, 287, 0).
object(o6489, rock).
at(o6489, 280, 353, 0).
object(o6490, car).
at(o6490, -32, 105, 0).
object(o6491, truck).
at(o6491, 42, 250, 0).
object(o6492, person).
at(o6492, -50, 395, 0).
object(o6493, tree).
at(o6493, -153, -318, 0).
object(o6494, van).
at(o6494, 166, 215, 0).
object(o6495, bench).
at(o6495, 348, -104, 0).
object(o6496, rock).
at(o6496, -354, 184, 0).
object(o6497, car).
at(o6497, 400, -335, 0).
object(o6498, truck).
at(o6498, -42, -109, 0).
object(o6499, person).
at(o6499, -131, -222, 0).
object(o6500, tree).
at(o6500, 269, 199, 0).
object(o6501, van).
at(o6501, 278, -7, 0).
object(o6502, bench).
at(o6502, -154, -319, 0).
object(o6503, rock).
at(o6503, 111, -350, 0).
object(o6504, car).
at(o6504, -121, -183, 0).
object(o6505, truck).
at(o6505, 38, -172, 0).
object(o6506, person).
at(o6506, 113, -32, 0).
object(o6507, tree).
at(o6507, -6, -186, 0).
object(o6508, van).
at(o6508, -175, -358, 0).
object(o6509, bench).
at(o6509, -109, -157, 0).
object(o6510, rock).
at(o6510, -162, -40, 0).
object(o6511, car).
at(o6511, -9, 314, 0).
object(o6512, truck).
at(o6512, -129, 323, 0).
object(o6513, person).
at(o6513, 54, 332, 0).
object(o6514, tree).
at(o6514, 157, 224, 0).
object(o6515, van).
at(o6515, -203, 35, 0).
object(o6516, bench).
at(o6516, -68, -120, 0).
object(o6517, rock).
at(o6517, -240, -368, 0).
object(o6518, car).
at(o6518, 230, -76, 0).
object(o6519, truck).
at(o6519, -261, -326, 0).
object(o6520, person).
at(o6520, -294, -160, 0).
object(o6521, tree).
at(o6521, 201, -174, 0).
object(o6522, van).
at(o6522, 67, 188, 0).
object(o6523, bench).
at(o6523, 141, -106, 0).
object(o6524, rock).
at(o6524, -72, -17, 0).
object(o6525, car).
at(o6525, -248, -79, 0).
object(o6526, truck).
at(o6526, 130, 53, 0).
object(o6527, person).
at(o6527, -143, 22, 0).
object(o6528, tree).
at(o6528, -64, -47, 0).
object(o6529, van).
at(o6529, 159, -165, 0).
object(o6530, bench).
at(o6530, -86, 290, 0).
object(o6531, rock).
at(o6531, -4, -200, 0).
object(o6532, car).
at(o6532, 390, -39, 0).
object(o6533, truck).
at(o6533, 368, -132, 0).
object(o6534, person).
at(o6534, 277, 41, 0).
object(o6535, tree).
at(o6535, -54, -200, 0).
object(o6536, van).
at(o6536, -304, -244, 0).
object(o6537, bench).
at(o6537, -288, -96, 0).
object(o6538, rock).
at(o6538, -377, 200, 0).
object(o6539, car).
at(o6539, -91, 312, 0).
object(o6540, truck).
at(o6540, 304, 351, 0).
object(o6541, person).
at(o6541, 279, -207, 0).
object(o6542, tree).
at(o6542, -96, -6, 0).
object(o6543, van).
at(o6543, -311, -98, 0).
object(o6544, bench).
at(o6544, 125, 327, 0).
object(o6545, rock).
at(o6545, 354, 292, 0).
object(o6546, car).
at(o6546, -51, -94, 0).
object(o6547, truck).
at(o6547, 171, 293, 0).
object(o6548, person).
at(o6548, 291, -271, 0).
object(o6549, tree).
at(o6549, 357, -322, 0).
object(o6550, van).
at(o6550, -326, 136, 0).
object(o6551, bench).
at(o6551, 355, -109, 0).
object(o6552, rock).
at(o6552, 373, -336, 0).
object(o6553, car).
at(o6553, 38, -204, 0).
object(o6554, truck).
at(o6554, 24, 381, 0).
object(o6555, person).
at(o6555, 334, -15, 0).
object(o6556, tree).
at(o6556, -262, -22, 0).
object(o6557, van).
at(o6557, -269, 136, 0).
object(o6558, bench).
at(o6558, -282, 376, 0).
object(o6559, rock).
at(o6559, -40, -61, 0).
object(o6560, car).
at(o6560, -320, 17, 0).
object(o6561, truck).
at(o6561, 231, 14, 0).
object(o6562, person).
at(o6562, -159, 270, 0).
object(o6563, tree).
at(o6563, 271, -14, 0).
object(o6564, van).
at(o6564, 355, 91, 0).
object(o6565, bench).
at(o6565, -275, -101, 0).
object(o6566, rock).
at(o6566, -194, 191, 0).
object(o6567, car).
at(o6567, 225, -300, 0).
object(o6568, truck).
at(o6568, 342, -34, 0).
object(o6569, person).
at(o6569, 58, -179, 0).
object(o6570, tree).
at(o6570, -140, -235, 0).
object(o6571, van).
at(o6571, 384, 109, 0).
object(o6572, bench).
at(o6572, 162, -176, 0).
object(o6573, rock).
at(o6573, 296, -24, 0).
object(o6574, car).
at(o6574, -131, -27, 0).
object(o6575, truck).
at(o6575, -258, -6, 0).
object(o6576, person).
at(o6576, 380, 242, 0).
object(o6577, tree).
at(o6577, -176, 374, 0).
object(o6578, van).
at(o6578, -244, 352, 0).
object(o6579, bench).
at(o6579, 321, 178, 0).
object(o6580, rock).
at(o6580, 277, -251, 0).
object(o6581, car).
at(o6581, 278, -284, 0).
object(o6582, truck).
at(o6582, 165, 237, 0).
object(o6583, person).
at(o6583, 250, 111, 0).
object(o6584, tree).
at(o6584, 296, -149, 0).
object(o6585, van).
at(o6585, -33, -332, 0).
object(o6586, bench).
at(o6586, -240, -260, 0).
object(o6587, rock).
at(o6587, 281, -15, 0).
object(o6588, car).
at(o6588, 6, -137, 0).
object(o6589, truck).
at(o6589, -207, -137, 0).
object(o6590, person).
at(o6590, -151, -138, 0).
object(o6591, tree).
at(o6591, -367, -391, 0).
object(o6592, van).
at(o6592, -341, -33, 0).
object(o6593, bench).
at(o6593, -279, 321, 0).
object(o6594, rock).
at(o6594, -118, 286, 0).
object(o6595, car).
at(o6595, -72, -194, 0).
object(o6596, truck).
at(o6596, -358, -37, 0).
object(o6597, person).
at(o6597, -313, -23, 0).
object(o6598, tree).
at(o6598, 33, -324, 0).
object(o6599, van).
at(o6599, 194, -320, 0).
object(o6600, bench).
at(o6600, -244, -272, 0).
object(o6601, rock).
at(o6601, 238, 327, 0).
object(o6602, car).
at(o6602, -9, 23, 0).
object(o6603, truck).
at(o6603, 199, 360, 0).
object(o6604, person).
at(o6604, 293, 210, 0).
object(o6605, tree).
at(o6605, -162, 230, 0).
object(o6606, van).
at(o6606, -160, -180, 0).
object(o6607, bench).
at(o6607, -356, -23, 0).
object(o6608, rock).
at(o6608, 173, -177, 0).
object(o6609, car).
at(o6609, -119, 117, 0).
object(o6610, truck).
at(o6610, -257, -196, 0).
object(o6611, person).
at(o6611, -303, 314, 0).
object(o6612, tree).
at(o6612, 216, 172, 0).
object(o6613, van).
at(o6613, 116, 260, 0).
object(o6614, bench).
at(o6614, -143, 318, 0).
object(o6615, rock).
at(o6615, 319, 316, 0).
object(o6616, car).
at(o6616, -193, -156, 0).
object(o6617, truck).
at(o6617, -314, -117, 0).
object(o6618, person).
at(o6618, -359, 360, 0).
object(o6619, tree).
at(o6619, -194, -187, 0).
object(o6620, van).
at(o6620, 325, 289, 0).
object(o6621, bench).
at(o6621, -388, 318, 0).
object(o6622, rock).
at(o6622, 143, -280, 0).
object(o6623, car).
at(o6623, -75, -253, 0).
object(o6624, truck).
at(o6624, 94, -146, 0).
object(o6625, person).
at(o6625, 308, 254, 0).
object(o6626, tree).
at(o6626, 61, -356, 0).
object(o6627, van).
at(o6627, -56, 205, 0).
object(o6628, bench).
at(o6628, 289, -85, 0).
object(o6629, rock).
at(o6629, -160, -76, 0).
object(o6630, car).
at(o6630, 258, -155, 0).
object(o6631, truck).
at(o6631, 370, -76, 0).
object(o6632, person).
at(o6632, -290, -376, 0).
object(o6633, tree).
at(o6633, -23, 176, 0).
object(o6634, van).
at(o6634, 292, 77, 0).
object(o6635, bench).
at(o6635, 84, -276, 0).
object(o6636, rock).
at(o6636, 136, 269, 0).
object(o6637, car).
at(o6637, 383, 330, 0).
object(o6638, truck).
at(o6638, 192, -157, 0).
object(o6639, person).
at(o6639, 74, -116, 0).
object(o6640, tree).
at(o6640, 196, 309, 0).
object(o6641, van).
at(o6641, -167, -166, 0).
object(o6642, bench).
at(o6642, 224, -234, 0).
object(o6643, rock).
at(o6643, 278, 210, 0).
object(o6644, car).
at(o6644, -4, 376, 0).
object(o6645, truck).
at(o6645, -257, -142, 0).
object(o6646, person).
at(o6646, 75, 197, 0).
object(o6647, tree).
at(o6647, 350, -1, 0).
object(o6648, van).
at(o6648, 132, -112, 0).
object(o6649, bench).
at(o6649, 223, 218, 0).
object(o6650, rock).
at(o6650, -180, -169, 0).
object(o6651, car).
at(o6651, 391, -179, 0).
object(o6652, truck).
at(o6652, 73, -225, 0).
object(o6653, person).
at(o6653, 177, -100, 0).
object(o6654, tree).
at(o6654, -125, -52, 0).
object(o6655, van).
at(o6655, -352, 137, 0).
object(o6656, bench).
at(o6656, -359, -272, 0).
object(o6657, rock).
at(o6657, -283, -46, 0).
object(o6658, car).
at(o6658, -334, 15, 0).
object(o6659, truck).
at(o6659, 331, 296, 0).
object(o6660, person).
at(o6660, 17, -145, 0).
object(o6661, tree).
at(o6661, -280, 98, 0).
object(o6662, van).
at(o6662, 292, 333, 0).
object(o6663, bench).
at(o6663, -43, 156, 0).
object(o6664, rock).
at(o6664, 350, 304, 0).
object(o6665, car).
at(o6665, -346, 196, 0).
object(o6666, truck).
at(o6666, -32, -318, 0).
object(o6667, person).
at(o6667, -174, -20, 0).
object(o6668, tree).
at(o6668, -3, -58, 0).
object(o6669, van).
at(o6669, -191, 303, 0).
object(o6670, bench).
at(o6670, -153, -11, 0).
object(o6671, rock).
at(o6671, 67, -153, 0).
object(o6672, car).
at(o6672, -1, -171, 0).
object(o6673, truck).
at(o6673, 149, -385, 0).
object(o6674, person).
at(o6674, -21, -311, 0).
object(o6675, tree).
at(o6675, -212, -306, 0).
object(o6676, van).
at(o6676, 147, -167, 0).
object(o6677, bench).
at(o6677, -95, 349, 0).
object(o6678, rock).
at(o6678, 371, 21, 0).
object(o6679, car).
at(o6679, 63, 110, 0).
object(o6680, truck).
at(o6680, -92, 147, 0).
object(o6681, person).
at(o6681, 44, 233, 0).
object(o6682, tree).
at(o6682, 267, -87, 0).
object(o6683, van).
at(o6683, 272, -283, 0).
object(o6684, bench).
at(o6684, -230, 210, 0).
object(o6685, rock).
at(o6685, 264, -230, 0).
object(o6686, car).
at(o6686, 351, -48, 0).
object(o6687, truck).
at(o6687, 302, 170, 0).
object(o6688, person).
at(o6688, 61, -80, 0).
object(o6689, tree).
at(o6689, -211, -363, 0).
object(o6690, van).
at(o6690, 58, -11, 0).
object(o6691, bench).
at(o6691, 60, -181, 0).
object(o6692, rock).
at(o6692, 293, -111, 0).
object(o6693, car).
at(o6693, -22, -93, 0).
object(o6694, truck).
at(o6694, 235, 305, 0).
object(o6695, person).
at(o6695, -46, -273, 0).
object(o6696, tree).
at(o6696, -321, 394, 0).
object(o6697, van).
at(o6697, 168, -234, 0).
object(o6698, bench).
at(o6698, -151, -94, 0).
object(o6699, rock).
at(o6699, -350, 114, 0).
object(o6700, car).
at(o6700, -118, 22, 0).
object(o6701, truck).
at(o6701, 383, 380, 0).
object(o6702, person).
at(o6702, 86, 226, 0).
object(o6703, tree).
at(o6703, 33, 103, 0).
object(o6704, van).
at(o6704, 164, 305, 0).
object(o6705, bench).
at(o6705, -43, 209, 0).
object(o6706, rock).
at(o6706, 103, -54, 0).
object(o6707, car).
at(o6707, -400, 346, 0).
object(o6708, truck).
at(o6708, 222, -79, 0).
object(o6709, person).
at(o6709, -387, 256, 0).
object(o6710, tree).
at(o6710, -128, 6, 0).
object(o6711, van).
at(o6711, -141, 266, 0).
object(o6712, bench).
at(o6712, -216, -338, 0).
object(o6713, rock).
at(o6713, -261, 360, 0).
object(o6714, car).
at(o6714, 377, 120, 0).
object(o6715, truck).
at(o6715, 287, 63, 0).
object(o6716, person).
at(o6716, 353, -193, 0).
object(o6717, tree).
at(o6717, -315, 22, 0).
object(o6718, van).
at(o6718, -70, 396, 0).
object(o6719, bench).
at(o6719, 305, 47, 0).
object(o6720, rock).
at(o6720, -352, 150, 0).
object(o6721, car).
at(o6721, -159, -115, 0).
object(o6722, truck).
at(o6722, -139, 167, 0).
object(o6723, person).
at(o6723, 321, -323, 0).
object(o6724, tree).
at(o6724, -17, 209, 0).
object(o6725, van).
at(o6725, -46, -106, 0).
object(o6726, bench).
at(o6726, -47, -289, 0).
object(o6727, rock).
at(o6727, 275, -58, 0).
object(o6728, car).
at(o6728, 21, -182, 0).
object(o6729, truck).
at(o6729, 70, -108, 0).
object(o6730, person).
at(o6730, 126, -224, 0).
object(o6731, tree).
at(o6731, 3, 334, 0).
object(o6732, van).
at(o6732, 258, 145, 0).
object(o6733, bench).
at(o6733, 43, 83, 0).
object(o6734, rock).
at(o6734, 22, 306, 0).
object(o6735, car).
at(o6735, 201, 217, 0).
object(o6736, truck).
at(o6736, 192, -126, 0).
object(o6737, person).
at(o6737, -262, -253, 0).
object(o6738, tree).
at(o6738, -57, -284, 0).
object(o6739, van).
at(o6739, 123, 190, 0).
object(o6740, bench).
at(o6740, 132, -80, 0).
object(o6741, rock).
at(o6741, 327, 382, 0).
object(o6742, car).
at(o6742, 206, -217, 0).
object(o6743, truck).
at(o6743, 76, 141, 0).
object(o6744, person).
at(o6744, 225, -376, 0).
object(o6745, tree).
at(o6745, 204, 25, 0).
object(o6746, van).
at(o6746, 202, -85, 0).
object(o6747, bench).
at(o6747, -81, -181, 0).
object(o6748, rock).
at(o6748, 356, 166, 0).
object(o6749, car).
at(o6749, -148, 69, 0).
object(o6750, truck).
at(o6750, -190, 262, 0).
object(o6751, person).
at(o6751, -244, -92, 0).
object(o6752, tree).
at(o6752, 352, -55, 0).
object(o6753, van).
at(o6753, -223, 7, 0).
object(o6754, bench).
at(o6754, 18, 286, 0).
object(o6755, rock).
at(o6755, 30, 64, 0).
object(o6756, car).
at(o6756, -100, -143, 0).
object(o6757, truck).
at(o6757, 286, 317, 0).
object(o6758, person).
at(o6758, 202, 55, 0).
object(o6759, tree).
at(o6759, 193, -86, 0).
object(o6760, van).
at(o6760, 17, 197, 0).
object(o6761, bench).
at(o6761, -233, -316, 0).
object(o6762, rock).
at(o6762, -222, 32, 0).
object(o6763, car).
at(o6763, -142, -99, 0).
object(o6764, truck).
at(o6764, -97, -9, 0).
object(o6765, person).
at(o6765, 203, -50, 0).
object(o6766, tree).
at(o6766, 276, -295, 0).
object(o6767, van).
at(o6767, 39, -326, 0).
object(o6768, bench).
at(o6768, -44, -73, 0).
object(o6769, rock).
at(o6769, 55, -220, 0).
object(o6770, car).
at(o6770, 160, -36, 0).
object(o6771, truck).
at(o6771, -110, 157, 0).
object(o6772, person).
at(o6772, 7, 366, 0).
object(o6773, tree).
at(o6773, -243, 358, 0).
object(o6774, van).
at(o6774, -107, 279, 0).
object(o6775, bench).
at(o6775, 85, -67, 0).
object(o6776, rock).
at(o6776, 123, -50, 0).
object(o6777, car).
at(o6777, -245, -283, 0).
object(o6778, truck).
at(o6778, -385, 67, 0).
object(o6779, person).
at(o6779, 242, 177, 0).
object(o6780, tree).
at(o6780, 147, 359, 0).
object(o6781, van).
at(o6781, -284, 345, 0).
object(o6782, bench).
at(o6782, -362, -68, 0).
object(o6783, rock).
at(o6783, -280, 275, 0).
object(o6784, car).
at(o6784, -297, 267, 0).
object(o6785, truck).
at(o6785, -234, 268, 0).
object(o6786, person).
at(o6786, -5, -350, 0).
object(o6787, tree).
at(o6787, 322, 204, 0).
object(o6788, van).
at(o6788, 217, -79, 0).
object(o6789, bench).
at(o6789, 275, 100, 0).
object(o6790, rock).
at(o6790, 292, -59, 0).
object(o6791, car).
at(o6791, 126, -99, 0).
object(o6792, truck).
at(o6792, -106, -10, 0).
object(o6793, person).
at(o6793, -240, 254, 0).
object(o6794, tree).
at(o6794, -351, -47, 0).
object(o6795, van).
at(o6795, -74, 359, 0).
object(o6796, bench).
at(o6796, -331, -153, 0).
object(o6797, rock).
at(o6797, -78, 18, 0).
object(o6798, car).
at(o6798, 263, -11, 0).
object(o6799, truck).
at(o6799, 61, -212, 0).
object(o6800, person).
at(o6800, 67, -206, 0).
object(o6801, tree).
at(o6801, 127, -137, 0).
object(o6802, van).
at(o6802, -227, 336, 0).
object(o6803, bench).
at(o6803, -361, 367, 0).
object(o6804, rock).
at(o6804, -284, -43, 0).
object(o6805, car).
at(o6805, 252, -220, 0).
object(o6806, truck).
at(o6806, -45, 54, 0).
object(o6807, person).
at(o6807, 93, 295, 0).
object(o6808, tree).
at(o6808, -17, 196, 0).
object(o6809, van).
at(o6809, -248, 239, 0).
object(o6810, bench).
at(o6810, 253, 217, 0).
object(o6811, rock).
at(o6811, -70, 243, 0).
object(o6812, car).
at(o6812, -127, -173, 0).
object(o6813, truck).
at(o6813, -285, -288, 0).
object(o6814, person).
at(o6814, 2, -126, 0).
object(o6815, tree).
at(o6815, 382, 293, 0).
object(o6816, van).
at(o6816, -180, 51, 0).
object(o6817, bench).
at(o6817, -222, 6, 0).
object(o6818, rock).
at(o6818, 122, -137, 0).
object(o6819, car).
at(o6819, -346, -389, 0).
object(o6820, truck).
at(o6820, -198, 327, 0).
object(o6821, person).
at(o6821, 68, -50, 0).
object(o6822, tree).
at(o6822, -239, 78, 0).
object(o6823, van).
at(o6823, -260, -246, 0).
object(o6824, bench).
at(o6824, 324, 228, 0).
object(o6825, rock).
at(o6825, 140, -154, 0).
object(o6826, car).
at(o6826, 172, 130, 0).
object(o6827, truck).
at(o6827, -197, -236, 0).
object(o6828, person).
at(o6828, -49, 336, 0).
object(o6829, tree).
at(o6829, 263, 122, 0).
object(o6830, van).
at(o6830, -227, 140, 0).
object(o6831, bench).
at(o6831, -396, -58, 0).
object(o6832, rock).
at(o6832, -328, 33, 0).
object(o6833, car).
at(o6833, -296, 41, 0).
object(o6834, truck).
at(o6834, 124, -226, 0).
object(o6835, person).
at(o6835, -175, 110, 0).
object(o6836, tree).
at(o6836, -69, 304, 0).
object(o6837, van).
at(o6837, 276, 385, 0).
object(o6838, bench).
at(o6838, -392, -189, 0).
object(o6839, rock).
at(o6839, 259, 307, 0).
object(o6840, car).
at(o6840, 67, 177, 0).
object(o6841, truck).
at(o6841, -140, -300, 0).
object(o6842, person).
at(o6842, -206, 301, 0).
object(o6843, tree).
at(o6843, 20, -135, 0).
object(o6844, van).
at(o6844, 193, -74, 0).
object(o6845, bench).
at(o6845, 208, 306, 0).
object(o6846, rock).
at(o6846, 185, 77, 0).
object(o6847, car).
at(o6847, -275, 26, 0).
object(o6848, truck).
at(o6848, 283, -226, 0).
object(o6849, person).
at(o6849, 353, 102, 0).
object(o6850, tree).
at(o6850, -247, 266, 0).
object(o6851, van).
at(o6851, -143, -130, 0).
object(o6852, bench).
at(o6852, 152, 88, 0).
object(o6853, rock).
at(o6853, -225, 294, 0).
object(o6854, car).
at(o6854, 31, 350, 0).
object(o6855, truck).
at(o6855, -241, 116, 0).
object(o6856, person).
at(o6856, 338, 109, 0).
object(o6857, tree).
at(o6857, 335, -386, 0).
object(o6858, van).
at(o6858, -163, -77, 0).
object(o6859, bench).
at(o6859, 85, 293, 0).
object(o6860, rock).
at(o6860, 189, 260, 0).
object(o6861, car).
at(o6861, -16, 373, 0).
object(o6862, truck).
at(o6862, 191, -70, 0).
object(o6863, person).
at(o6863, 146, 41, 0).
object(o6864, tree).
at(o6864, 136, 297, 0).
object(o6865, van).
at(o6865, -264, -143, 0).
object(o6866, bench).
at(o6866, 323, -369, 0).
object(o6867, rock).
at(o6867, 321, -120, 0).
object(o6868, car).
at(o6868, -46, 245, 0).
object(o6869, truck).
at(o6869, -221, -215, 0).
object(o6870, person).
at(o6870, 276, 210, 0).
object(o6871, tree).
at(o6871, 24, 51, 0).
object(o6872, van).
at(o6872, 233, 356, 0).
object(o6873, bench).
at(o6873, -379, -238, 0).
object(o6874, rock).
at(o6874, 186, 199, 0).
object(o6875, car).
at(o6875, 326, 301, 0).
object(o6876, truck).
at(o6876, -250, 83, 0).
object(o6877, person).
at(o6877, 304, 283, 0).
object(o6878, tree).
at(o6878, -345, -295, 0).
object(o6879, van).
at(o6879, -70, 247, 0).
object(o6880, bench).
at(o6880, -145, 14, 0).
object(o6881, rock).
at(o6881, -151, 330, 0).
object(o6882, car).
at(o6882, -42, -297, 0).
object(o6883, truck).
at(o6883, 79, -250, 0).
object(o6884, person).
at(o6884, 14, 313, 0).
object(o6885, tree).
at(o6885, 124, -153, 0).
object(o6886, van).
at(o6886, 279, -275, 0).
object(o6887, bench).
at(o6887, -42, -278, 0).
object(o6888, rock).
at(o6888, -235, 43, 0).
object(o6889, car).
at(o6889, 266, -78, 0).
object(o6890, truck).
at(o6890, -92, -281, 0).
object(o6891, person).
at(o6891, 345, -347, 0).
object(o6892, tree).
at(o6892, 259, 144, 0).
object(o6893, van).
at(o6893, -356, -187, 0).
object(o6894, bench).
at(o6894, 296, 57, 0).
object(o6895, rock).
at(o6895, 9, 276, 0).
object(o6896, car).
at(o6896, 127, 294, 0).
object(o6897, truck).
at(o6897, -289, 143, 0).
object(o6898, person).
at(o6898, -279, -94, 0).
object(o6899, tree).
at(o6899, 67, -356, 0).
object(o6900, van).
at(o6900, -138, -178, 0).
object(o6901, bench).
at(o6901, 279, 287, 0).
object(o6902, rock).
at(o6902, 308, -339, 0).
object(o6903, car).
at(o6903, -164, 399, 0).
object(o6904, truck).
at(o6904, -70, -115, 0).
object(o6905, person).
at(o6905, -225, -277, 0).
object(o6906, tree).
at(o6906, 179, 318, 0).
object(o6907, van).
at(o6907, -302, -233, 0).
object(o6908, bench).
at(o6908, 128, 96, 0).
object(o6909, rock).
at(o6909, -104, 372, 0).
object(o6910, car).
at(o6910, 263, 115, 0).
object(o6911, truck).
at(o6911, -74, 350, 0).
object(o6912, person).
at(o6912, -282, -61, 0).
object(o6913, tree).
at(o6913, 280, -289, 0).
object(o6914, van).
at(o6914, 323, 204, 0).
object(o6915, bench).
at(o6915, 178, 381, 0).
object(o6916, rock).
at(o6916, 228, -56, 0).
object(o6917, car).
at(o6917, 325, -58, 0).
object(o6918, truck).
at(o6918, -155, 351, 0).
object(o6919, person).
at(o6919, -336, 253, 0).
object(o6920, tree).
at(o6920, -151, 11, 0).
object(o6921, van).
at(o6921, 110, 69, 0).
object(o6922, bench).
at(o6922, -26, -349, 0).
object(o6923, rock).
at(o6923, 289, -275, 0).
object(o6924, car).
at(o6924, 167, 2, 0).
object(o6925, truck).
at(o6925, -400, -182, 0).
object(o6926, person).
at(o6926, -76, -358, 0).
object(o6927, tree).
at(o6927, 261, -275, 0).
object(o6928, van).
at(o6928, 6, 390, 0).
object(o6929, bench).
at(o6929, 365, -220, 0).
object(o6930, rock).
at(o6930, -340, 20, 0).
object(o6931, car).
at(o6931, 227, -38, 0).
object(o6932, truck).
at(o6932, 154, -222, 0).
object(o6933, person).
at(o6933, -149, 174, 0).
object(o6934, tree).
at(o6934, -327, 289, 0).
object(o6935, van).
at(o6935, -199, -75, 0).
object(o6936, bench).
at(o6936, 83, 356, 0).
object(o6937, rock).
at(o6937, 93, 221, 0).
object(o6938, car).
at(o6938, 317, 354, 0).
object(o6939, truck).
at(o6939, -299, -172, 0).
object(o6940, person).
at(o6940, -398, 223, 0).
object(o6941, tree).
at(o6941, 38, -91, 0).
object(o6942, van).
at(o6942, -131, 262, 0).
object(o6943, bench).
at(o6943, -105, 230, 0).
object(o6944, rock).
at(o6944, 275, -64, 0).
object(o6945, car).
at(o6945, -105, -146, 0).
object(o6946, truck).
at(o6946, -131, 145, 0).
object(o6947, person).
at(o6947, 50, -278, 0).
object(o6948, tree).
at(o6948, 212, -194, 0).
object(o6949, van).
at(o6949, 263, -46, 0).
object(o6950, bench).
at(o6950, -359, -390, 0).
object(o6951, rock).
at(o6951, 10, -65, 0).
object(o6952, car).
at(o6952, -105, -189, 0).
object(o6953, truck).
at(o6953, 261, 244, 0).
object(o6954, person).
at(o6954, -30, 236, 0).
object(o6955, tree).
at(o6955, -133, -136, 0).
object(o6956, van).
at(o6956, 218, -46, 0).
object(o6957, bench).
at(o6957, 345, 198, 0).
object(o6958, rock).
at(o6958, 256, 261, 0).
object(o6959, car).
at(o6959, 329, -262, 0).
object(o6960, truck).
at(o6960, 185, -213, 0).
object(o6961, person).
at(o6961, 150, -302, 0).
object(o6962, tree).
at(o6962, 145, 271, 0).
object(o6963, van).
at(o6963, -299, -122, 0).
object(o6964, bench).
at(o6964, -275, -142, 0).
object(o6965, rock).
at(o6965, 83, 334, 0).
object(o6966, car).
at(o6966, 342, 269, 0).
object(o6967, truck).
at(o6967, -33, 138, 0).
object(o6968, person).
at(o6968, -62, -126, 0).
object(o6969, tree).
at(o6969, 106, -396, 0).
object(o6970, van).
at(o6970, 126, -30, 0).
object(o6971, bench).
at(o6971, -298, -271, 0).
object(o6972, rock).
at(o6972, 281, 207, 0).
object(o6973, car).
at(o6973, 5, -24, 0).
object(o6974, truck).
at(o6974, 40, 186, 0).
object(o6975, person).
at(o6975, 111, -21, 0).
object(o6976, tree).
at(o6976, -125, 82, 0).
object(o6977, van).
at(o6977, 68, 9, 0).
object(o6978, bench).
at(o6978, 107, -185, 0).
object(o6979, rock).
at(o6979, 23, -230, 0).
object(o6980, car).
at(o6980, -123, 76, 0).
object(o6981, truck).
at(o6981, 74, -179, 0).
object(o6982, person).
at(o6982, 381, -38, 0).
object(o6983, tree).
at(o6983, 319, -132, 0).
object(o6984, van).
at(o6984, -308, -8, 0).
object(o6985, bench).
at(o6985, 375, 102, 0).
object(o6986, rock).
at(o6986, -171, -235, 0).
object(o6987, car).
at(o6987, -315, 230, 0).
object(o6988, truck).
at(o6988, -131, 396, 0).
object(o6989, person).
at(o6989, -7, 359, 0).
object(o6990, tree).
at(o6990, 178, -269, 0).
object(o6991, van).
at(o6991, -369, -80, 0).
object(o6992, bench).
at(o6992, 98, -277, 0).
object(o6993, rock).
at(o6993, 2, -158, 0).
object(o6994, car).
at(o6994, 378, -13, 0).
object(o6995, truck).
at(o6995, 147, -76, 0).
object(o6996, person).
at(o6996, 359, 15, 0).
object(o6997, tree).
at(o6997, -226, 318, 0).
object(o6998, van).
at(o6998, -327, -24, 0).
object(o6999, bench).
at(o6999, 338, -23, 0).
object(o7000, rock).
at(o7000, 352, 42, 0).
object(o7001, car).
at(o7001, -47, 400, 0).
object(o7002, truck).
at(o7002, 236, 321, 0).
object(o7003, person).
at(o7003, -221, -338, 0).
object(o7004, tree).
at(o7004, 105, 142, 0).
object(o7005, van).
at(o7005, -108, -296, 0).
object(o7006, bench).
at(o7006, 125, 126, 0).
object(o7007, rock).
at(o7007, 393, -312, 0).
object(o7008, car).
at(o7008, -162, 185, 0).
object(o7009, truck).
at(o7009, -364, 293, 0).
object(o7010, person).
at(o7010, -46, 110, 0).
object(o7011, tree).
at(o7011, 160, 297, 0).
object(o7012, van).
at(o7012, -49, -261, 0).
object(o7013, bench).
at(o7013, -207, 308, 0).
object(o7014, rock).
at(o7014, -24, 199, 0).
object(o7015, car).
at(o7015, 270, 286, 0).
object(o7016, truck).
at(o7016, 173, 235, 0).
object(o7017, person).
at(o7017, -262, 131, 0).
object(o7018, tree).
at(o7018, 93, 238, 0).
object(o7019, van).
at(o7019, 21, 282, 0).
object(o7020, bench).
at(o7020, -276, 114, 0).
object(o7021, rock).
at(o7021, -248, 171, 0).
object(o7022, car).
at(o7022, -15, 50, 0).
object(o7023, truck).
at(o7023, 175, 195, 0).
object(o7024, person).
at(o7024, 167, -248, 0).
object(o7025, tree).
at(o7025, -311, -325, 0).
object(o7026, van).
at(o7026, -186, 15, 0).
object(o7027, bench).
at(o7027, -322, 116, 0).
object(o7028, rock).
at(o7028, 108, 314, 0).
object(o7029, car).
at(o7029, -182, 196, 0).
object(o7030, truck).
at(o7030, -202, -230, 0).
object(o7031, person).
at(o7031, -15, -275, 0).
object(o7032, tree).
at(o7032, -3, 109, 0).
object(o7033, van).
at(o7033, -303, -114, 0).
object(o7034, bench).
at(o7034, -143, 101, 0).
object(o7035, rock).
at(o7035, 366, -279, 0).
object(o7036, car).
at(o7036, -165, -350, 0).
object(o7037, truck).
at(o7037, 398, -78, 0).
object(o7038, person).
at(o7038, 276, -397, 0).
object(o7039, tree).
at(o7039, 206, 211, 0).
object(o7040, van).
at(o7040, 321, 335, 0).
object(o7041, bench).
at(o7041, 55, 311, 0).
object(o7042, rock).
at(o7042, 202, 168, 0).
object(o7043, car).
at(o7043, -308, -331, 0).
object(o7044, truck).
at(o7044, -202, -222, 0).
object(o7045, person).
at(o7045, 358, -263, 0).
object(o7046, tree).
at(o7046, -229, -230, 0).
object(o7047, van).
at(o7047, 21, 223, 0).
object(o7048, bench).
at(o7048, -106, 223, 0).
object(o7049, rock).
at(o7049, 390, -34, 0).
object(o7050, car).
at(o7050, -124, -319, 0).
object(o7051, truck).
at(o7051, 206, 39, 0).
object(o7052, person).
at(o7052, -208, 94, 0).
object(o7053, tree).
at(o7053, -332, -136, 0).
object(o7054, van).
at(o7054, 129, -240, 0).
object(o7055, bench).
at(o7055, 387, -352, 0).
object(o7056, rock).
at(o7056, -159, -268, 0).
object(o7057, car).
at(o7057, -102, 120, 0).
object(o7058, truck).
at(o7058, -26, -368, 0).
object(o7059, person).
at(o7059, -220, 314, 0).
object(o7060, tree).
at(o7060, -73, -331, 0).
object(o7061, van).
at(o7061, -34, 13, 0).
object(o7062, bench).
at(o7062, -183, 305, 0).
object(o7063, rock).
at(o7063, -29, -159, 0).
object(o7064, car).
at(o7064, 124, -183, 0).
object(o7065, truck).
at(o7065, -35, 63, 0).
object(o7066, person).
at(o7066, 377, -280, 0).
object(o7067, tree).
at(o7067, -133, 137, 0).
object(o7068, van).
at(o7068, 247, 1, 0).
object(o7069, bench).
at(o7069, -190, -255, 0).
object(o7070, rock).
at(o7070, -146, 269, 0).
object(o7071, car).
at(o7071, -178, 168, 0).
object(o7072, truck).
at(o7072, 197, -242, 0).
object(o7073, person).
at(o7073, -26, -27, 0).
object(o7074, tree).
at(o7074, 229, 286, 0).
object(o7075, van).
at(o7075, 119, -341, 0).
object(o7076, bench).
at(o7076, -51, 249, 0).
object(o7077, rock).
at(o7077, -262, -217, 0).
object(o7078, car).
at(o7078, 181, -61, 0).
object(o7079, truck).
at(o7079, 114, -322, 0).
object(o7080, person).
at(o7080, 156, 94, 0).
object(o7081, tree).
at(o7081, 344, 383, 0).
object(o7082, van).
at(o7082, -46, 340, 0).
object(o7083, bench).
at(o7083, 170, 205, 0).
object(o7084, rock).
at(o7084, 366, 272, 0).
object(o7085, car).
at(o7085, -397, -238, 0).
object(o7086, truck).
at(o7086, -20, 175, 0).
object(o7087, person).
at(o7087, 371, 180, 0).
object(o7088, tree).
at(o7088, -143, 62, 0).
object(o7089, van).
at(o7089, -377, 116, 0).
object(o7090, bench).
at(o7090, 180, -335, 0).
object(o7091, rock).
at(o7091, -262, 31, 0).
object(o7092, car).
at(o7092, -123, 75, 0).
object(o7093, truck).
at(o7093, -149, -212, 0).
object(o7094, person).
at(o7094, 331, -178, 0).
object(o7095, tree).
at(o7095, -354, 63, 0).
object(o7096, van).
at(o7096, 207, 31, 0).
object(o7097, bench).
at(o7097, -104, -75, 0).
object(o7098, rock).
at(o7098, -59, 303, 0).
object(o7099, car).
at(o7099, 316, -33, 0).
object(o7100, truck).
at(o7100, -225, 102, 0).
object(o7101, person).
at(o7101, 17, 316, 0).
object(o7102, tree).
at(o7102, 141, 259, 0).
object(o7103, van).
at(o7103, -151, 236, 0).
object(o7104, bench).
at(o7104, 398, -2, 0).
object(o7105, rock).
at(o7105, 87, 160, 0).
object(o7106, car).
at(o7106, -377, 45, 0).
object(o7107, truck).
at(o7107, -219, 306, 0).
object(o7108, person).
at(o7108, 236, -245, 0).
object(o7109, tree).
at(o7109, 209, 196, 0).
object(o7110, van).
at(o7110, 91, -278, 0).
object(o7111, bench).
at(o7111, 92, 251, 0).
object(o7112, rock).
at(o7112, -223, -94, 0).
object(o7113, car).
at(o7113, -169, 376, 0).
object(o7114, truck).
at(o7114, -244, 317, 0).
object(o7115, person).
at(o7115, 221, -50, 0).
object(o7116, tree).
at(o7116, 26, 257, 0).
object(o7117, van).
at(o7117, 215, -79, 0).
object(o7118, bench).
at(o7118, -217, -139, 0).
object(o7119, rock).
at(o7119, -224, 331, 0).
object(o7120, car).
at(o7120, 331, 290, 0).
object(o7121, truck).
at(o7121, -94, -400, 0).
object(o7122, person).
at(o7122, 39, -117, 0).
object(o7123, tree).
at(o7123, -109, -198, 0).
object(o7124, van).
at(o7124, 24, -332, 0).
object(o7125, bench).
at(o7125, -180, 305, 0).
object(o7126, rock).
at(o7126, -349, 341, 0).
object(o7127, car).
at(o7127, -36, 299, 0).
object(o7128, truck).
at(o7128, 332, 53, 0).
object(o7129, person).
at(o7129, 365, -187, 0).
object(o7130, tree).
at(o7130, -188, 305, 0).
object(o7131, van).
at(o7131, 146, 388, 0).
object(o7132, bench).
at(o7132, 226, 203, 0).
object(o7133, rock).
at(o7133, -197, -343, 0).
object(o7134, car).
at(o7134, 251, -204, 0).
object(o7135, truck).
at(o7135, -164, 175, 0).
object(o7136, person).
at(o7136, -198, -26, 0).
object(o7137, tree).
at(o7137, -259, 171, 0).
object(o7138, van).
at(o7138, 331, -262, 0).
object(o7139, bench).
at(o7139, 132, -73, 0).
object(o7140, rock).
at(o7140, 254, 304, 0).
object(o7141, car).
at(o7141, 21, 377, 0).
object(o7142, truck).
at(o7142, 277, -11, 0).
object(o7143, person).
at(o7143, 266, 337, 0).
object(o7144, tree).
at(o7144, -226, -36, 0).
object(o7145, van).
at(o7145, 334, 56, 0).
object(o7146, bench).
at(o7146, 317, 208, 0).
object(o7147, rock).
at(o7147, 50, -310, 0).
object(o7148, car).
at(o7148, -156, -124, 0).
object(o7149, truck).
at(o7149, -70, -123, 0).
object(o7150, person).
at(o7150, -286, 213, 0).
object(o7151, tree).
at(o7151, 27, -344, 0).
object(o7152, van).
at(o7152, -140, 147, 0).
object(o7153, bench).
at(o7153, -9, -400, 0).
object(o7154, rock).
at(o7154, 60, 212, 0).
object(o7155, car).
at(o7155, 64, 266, 0).
object(o7156, truck).
at(o7156, -234, -92, 0).
object(o7157, person).
at(o7157, -189, 331, 0).
object(o7158, tree).
at(o7158, 268, -366, 0).
object(o7159, van).
at(o7159, -3, -391, 0).
object(o7160, bench).
at(o7160, 388, 393, 0).
object(o7161, rock).
at(o7161, -336, -344, 0).
object(o7162, car).
at(o7162, 178, -80, 0).
object(o7163, truck).
at(o7163, -175, 160, 0).
object(o7164, person).
at(o7164, 110, 48, 0).
object(o7165, tree).
at(o7165, 195, 389, 0).
object(o7166, van).
at(o7166, -255, -155, 0).
object(o7167, bench).
at(o7167, -182, 117, 0).
object(o7168, rock).
at(o7168, -54, -99, 0).
object(o7169, car).
at(o7169, 70, -49, 0).
object(o7170, truck).
at(o7170, -222, 66, 0).
object(o7171, person).
at(o7171, -35, 271, 0).
object(o7172, tree).
at(o7172, -65, -210, 0).
object(o7173, van).
at(o7173, -286, -96, 0).
object(o7174, bench).
at(o7174, 283, 127, 0).
object(o7175, rock).
at(o7175, -22, 124, 0).
object(o7176, car).
at(o7176, -200, -102, 0).
object(o7177, truck).
at(o7177, -209, 315, 0).
object(o7178, person).
at(o7178, -394, -206, 0).
object(o7179, tree).
at(o7179, -102, -282, 0).
object(o7180, van).
at(o7180, -244, 165, 0).
object(o7181, bench).
at(o7181, 67, -295, 0).
object(o7182, rock).
at(o7182, -329, 101, 0).
object(o7183, car).
at(o7183, -189, 348, 0).
object(o7184, truck).
at(o7184, -155, -72, 0).
object(o7185, person).
at(o7185, 396, -241, 0).
object(o7186, tree).
at(o7186, -174, -348, 0).
object(o7187, van).
at(o7187, -99, -215, 0).
object(o7188, bench).
at(o7188, -385, 50, 0).
object(o7189, rock).
at(o7189, 251, 112, 0).
object(o7190, car).
at(o7190, -300, 211, 0).
object(o7191, truck).
at(o7191, -29, 14, 0).
object(o7192, person).
at(o7192, -165, 23, 0).
object(o7193, tree).
at(o7193, 4, -320, 0).
object(o7194, van).
at(o7194, 217, -296, 0).
object(o7195, bench).
at(o7195, -264, 216, 0).
object(o7196, rock).
at(o7196, 201, -378, 0).
object(o7197, car).
at(o7197, 362, 232, 0).
object(o7198, truck).
at(o7198, 378, -290, 0).
object(o7199, person).
at(o7199, 40, 77, 0).
object(o7200, tree).
at(o7200, -123, 204, 0).
object(o7201, van).
at(o7201, -394, 187, 0).
object(o7202, bench).
at(o7202, 63, 385, 0).
object(o7203, rock).
at(o7203, -352, -219, 0).
object(o7204, car).
at(o7204, 13, -305, 0).
object(o7205, truck).
at(o7205, 116, -23, 0).
object(o7206, person).
at(o7206, -345, 104, 0).
object(o7207, tree).
at(o7207, -95, -362, 0).
object(o7208, van).
at(o7208, -232, 235, 0).
object(o7209, bench).
at(o7209, -299, 99, 0).
object(o7210, rock).
at(o7210, 17, -319, 0).
object(o7211, car).
at(o7211, 391, 350, 0).
object(o7212, truck).
at(o7212, 194, -307, 0).
object(o7213, person).
at(o7213, 144, 179, 0).
object(o7214, tree).
at(o7214, -261, 283, 0).
object(o7215, van).
at(o7215, -109, 292, 0).
object(o7216, bench).
at(o7216, -384, 58, 0).
object(o7217, rock).
at(o7217, 21, 165, 0).
object(o7218, car).
at(o7218, -295, -107, 0).
object(o7219, truck).
at(o7219, -346, -309, 0).
object(o7220, person).
at(o7220, 264, 102, 0).
object(o7221, tree).
at(o7221, 209, 347, 0).
object(o7222, van).
at(o7222, 349, 292, 0).
object(o7223, bench).
at(o7223, -358, 232, 0).
object(o7224, rock).
at(o7224, 176, -333, 0).
object(o7225, car).
at(o7225, -103, 16, 0).
object(o7226, truck).
at(o7226, 84, 288, 0).
object(o7227, person).
at(o7227, -344, -159, 0).
object(o7228, tree).
at(o7228, -196, 233, 0).
object(o7229, van).
at(o7229, 177, 101, 0).
object(o7230, bench).
at(o7230, 379, 71, 0).
object(o7231, rock).
at(o7231, 374, -197, 0).
object(o7232, car).
at(o7232, 127, -125, 0).
object(o7233, truck).
at(o7233, -214, 126, 0).
object(o7234, person).
at(o7234, -64, -240, 0).
object(o7235, tree).
at(o7235, -308, 293, 0).
object(o7236, van).
at(o7236, 222, -330, 0).
object(o7237, bench).
at(o7237, -325, -36, 0).
object(o7238, rock).
at(o7238, -158, -49, 0).
object(o7239, car).
at(o7239, 108, -66, 0).
object(o7240, truck).
at(o7240, 325, -18, 0).
object(o7241, person).
at(o7241, -248, 269, 0).
object(o7242, tree).
at(o7242, -352, -135, 0).
object(o7243, van).
at(o7243, 159, 75, 0).
object(o7244, bench).
at(o7244, -30, 321, 0).
object(o7245, rock).
at(o7245, 177, -270, 0).
object(o7246, car).
at(o7246, -295, 188, 0).
object(o7247, truck).
at(o7247, -55, 124, 0).
object(o7248, person).
at(o7248, -377, 399, 0).
object(o7249, tree).
at(o7249, -80, -302, 0).
object(o7250, van).
at(o7250, -91, -179, 0).
object(o7251, bench).
at(o7251, 261, 218, 0).
object(o7252, rock).
at(o7252, 101, 341, 0).
object(o7253, car).
at(o7253, 62, 345, 0).
object(o7254, truck).
at(o7254, 318, 21, 0).
object(o7255, person).
at(o7255, -360, 69, 0).
object(o7256, tree).
at(o7256, -290, -135, 0).
object(o7257, van).
at(o7257, -61, -165, 0).
object(o7258, bench).
at(o7258, 305, 236, 0).
object(o7259, rock).
at(o7259, 5, 108, 0).
object(o7260, car).
at(o7260, 43, 184, 0).
object(o7261, truck).
at(o7261, 84, 88, 0).
object(o7262, person).
at(o7262, -86, 120, 0).
object(o7263, tree).
at(o7263, -302, -50, 0).
object(o7264, van).
at(o7264, 110, -132, 0).
object(o7265, bench).
at(o7265, 277, 111, 0).
object(o7266, rock).
at(o7266, -110, 138, 0).
object(o7267, car).
at(o7267, 233, -32, 0).
object(o7268, truck).
at(o7268, 234, -166, 0).
object(o7269, person).
at(o7269, 53, 197, 0).
object(o7270, tree).
at(o7270, 309, 299, 0).
object(o7271, van).
at(o7271, 204, -283, 0).
object(o7272, bench).
at(o7272, 13, 294, 0).
object(o7273, rock).
at(o7273, -77, -291, 0).
object(o7274, car).
at(o7274, -369, -383, 0).
object(o7275, truck).
at(o7275, -44, 370, 0).
object(o7276, person).
at(o7276, -399, 297, 0).
object(o7277, tree).
at(o7277, -167, 264, 0).
object(o7278, van).
at(o7278, 268, -12, 0).
object(o7279, bench).
at(o7279, 157, -319, 0).
object(o7280, rock).
at(o7280, 398, 83, 0).
object(o7281, car).
at(o7281, 228, -141, 0).
object(o7282, truck).
at(o7282, -151, 182, 0).
object(o7283, person).
at(o7283, -305, 374, 0).
object(o7284, tree).
at(o7284, -301, -336, 0).
object(o7285, van).
at(o7285, -28, 174, 0).
object(o7286, bench).
at(o7286, -98, 372, 0).
object(o7287, rock).
at(o7287, -376, 26, 0).
object(o7288, car).
at(o7288, -383, 372, 0).
object(o7289, truck).
at(o7289, -216, -94, 0).
object(o7290, person).
at(o7290, 319, -196, 0).
object(o7291, tree).
at(o7291, 40, 328, 0).
object(o7292, van).
at(o7292, -9, 125, 0).
object(o7293, bench).
at(o7293, 179, -354, 0).
object(o7294, rock).
at(o7294, 67, 192, 0).
object(o7295, car).
at(o7295, -76, 43, 0).
object(o7296, truck).
at(o7296, -201, -186, 0).
object(o7297, person).
at(o7297, -258, 55, 0).
object(o7298, tree).
at(o7298, -306, 335, 0).
object(o7299, van).
at(o7299, 156, -253, 0).
object(o7300, bench).
at(o7300, 41, 373, 0).
object(o7301, rock).
at(o7301, -170, -321, 0).
object(o7302, car).
at(o7302, 366, 167, 0).
object(o7303, truck).
at(o7303, 339, 325, 0).
object(o7304, person).
at(o7304, 31, 19, 0).
object(o7305, tree).
at(o7305, -220, 26, 0).
object(o7306, van).
at(o7306, -244, -96, 0).
object(o7307, bench).
at(o7307, -334, 348, 0).
object(o7308, rock).
at(o7308, 391, 139, 0).
object(o7309, car).
at(o7309, -336, -309, 0).
object(o7310, truck).
at(o7310, 397, 11, 0).
object(o7311, person).
at(o7311, -231, 10, 0).
object(o7312, tree).
at(o7312, -169, 261, 0).
object(o7313, van).
at(o7313, 4, -382, 0).
object(o7314, bench).
at(o7314, -386, 396, 0).
object(o7315, rock).
at(o7315, 115, 251, 0).
object(o7316, car).
at(o7316, 139, 43, 0).
object(o7317, truck).
at(o7317, -170, -42, 0).
object(o7318, person).
at(o7318, -219, -14, 0).
object(o7319, tree).
at(o7319, -209, 208, 0).
object(o7320, van).
at(o7320, -89, -64, 0).
object(o7321, bench).
at(o7321, -26, 292, 0).
object(o7322, rock).
at(o7322, -360, -167, 0).
object(o7323, car).
at(o7323, 362, -174, 0).
object(o7324, truck).
at(o7324, -297, -32, 0).
object(o7325, person).
at(o7325, -214, 61, 0).
object(o7326, tree).
at(o7326, 64, 356, 0).
object(o7327, van).
at(o7327, -200, -190, 0).
object(o7328, bench).
at(o7328, -158, -24, 0).
object(o7329, rock).
at(o7329, 357, 236, 0).
object(o7330, car).
at(o7330, 12, 311, 0).
object(o7331, truck).
at(o7331, 107, -237, 0).
object(o7332, person).
at(o7332, 199, -285, 0).
object(o7333, tree).
at(o7333, 50, -71, 0).
object(o7334, van).
at(o7334, -391, -276, 0).
object(o7335, bench).
at(o7335, 143, 37, 0).
object(o7336, rock).
at(o7336, -283, -252, 0).
object(o7337, car).
at(o7337, -338, 347, 0).
object(o7338, truck).
at(o7338, 180, 20, 0).
object(o7339, person).
at(o7339, -173, 185, 0).
object(o7340, tree).
at(o7340, -179, 69, 0).
object(o7341, van).
at(o7341, 111, 277, 0).
object(o7342, bench).
at(o7342, 375, -21, 0).
object(o7343, rock).
at(o7343, 287, -305, 0).
object(o7344, car).
at(o7344, 230, -48, 0).
object(o7345, truck).
at(o7345, 6, -187, 0).
object(o7346, person).
at(o7346, -268, -183, 0).
object(o7347, tree).
at(o7347, -320, 66, 0).
object(o7348, van).
at(o7348, -344, -183, 0).
object(o7349, bench).
at(o7349, 51, 206, 0).
object(o7350, rock).
at(o7350, 356, 332, 0).
object(o7351, car).
at(o7351, 127, 324, 0).
object(o7352, truck).
at(o7352, 346, -173, 0).
object(o7353, person).
at(o7353, -4, -393, 0).
object(o7354, tree).
at(o7354, 363, -262, 0).
object(o7355, van).
at(o7355, -347, 129, 0).
object(o7356, bench).
at(o7356, 217, 52, 0).
object(o7357, rock).
at(o7357, 44, -35, 0).
object(o7358, car).
at(o7358, 117, -400, 0).
object(o7359, truck).
at(o7359, 42, 27, 0).
object(o7360, person).
at(o7360, 322, 252, 0).
object(o7361, tree).
at(o7361, 332, -360, 0).
object(o7362, van).
at(o7362, -85, -98, 0).
object(o7363, bench).
at(o7363, 173, -257, 0).
object(o7364, rock).
at(o7364, 231, 260, 0).
object(o7365, car).
at(o7365, 379, 94, 0).
object(o7366, truck).
at(o7366, -354, -258, 0).
object(o7367, person).
at(o7367, -25, 149, 0).
object(o7368, tree).
at(o7368, 348, -236, 0).
object(o7369, van).
at(o7369, 348, 206, 0).
object(o7370, bench).
at(o7370, -383, -187, 0).
object(o7371, rock).
at(o7371, -386, 303, 0).
object(o7372, car).
at(o7372, 315, -85, 0).
object(o7373, truck).
at(o7373, 244, -183, 0).
object(o7374, person).
at(o7374, -345, -286, 0).
object(o7375, tree).
at(o7375, -180, -244, 0).
object(o7376, van).
at(o7376, 1, 316, 0).
object(o7377, bench).
at(o7377, -276, -18, 0).
object(o7378, rock).
at(o7378, 377, 128, 0).
object(o7379, car).
at(o7379, -309, 262, 0).
object(o7380, truck).
at(o7380, 358, -368, 0).
object(o7381, person).
at(o7381, 18, 140, 0).
object(o7382, tree).
at(o7382, 96, -373, 0).
object(o7383, van).
at(o7383, 167, 179, 0).
object(o7384, bench).
at(o7384, 258, -12, 0).
object(o7385, rock).
at(o7385, -331, 257, 0).
object(o7386, car).
at(o7386, -370, 215, 0).
object(o7387, truck).
at(o7387, -334, -181, 0).
object(o7388, person).
at(o7388, -77, -139, 0).
object(o7389, tree).
at(o7389, -240, -397, 0).
object(o7390, van).
at(o7390, -267, 178, 0).
object(o7391, bench).
at(o7391, -55, -14, 0).
object(o7392, rock).
at(o7392, 375, -52, 0).
object(o7393, car).
at(o7393, -72, -119, 0).
object(o7394, truck).
at(o7394, -373, 382, 0).
object(o7395, person).
at(o7395, 186, -121, 0).
object(o7396, tree).
at(o7396, 340, -268, 0).
object(o7397, van).
at(o7397, 131, -23, 0).
object(o7398, bench).
at(o7398, -231, 233, 0).
object(o7399, rock).
at(o7399, 145, 311, 0).
object(o7400, car).
at(o7400, 2, -226, 0).
object(o7401, truck).
at(o7401, -127, 2, 0).
object(o7402, person).
at(o7402, -294, 183, 0).
object(o7403, tree).
at(o7403, 201, -358, 0).
object(o7404, van).
at(o7404, 59, -107, 0).
object(o7405, bench).
at(o7405, 22, -7, 0).
object(o7406, rock).
at(o7406, 56, -400, 0).
object(o7407, car).
at(o7407, 204, -90, 0).
object(o7408, truck).
at(o7408, 118, -56, 0).
object(o7409, person).
at(o7409, -384, -156, 0).
object(o7410, tree).
at(o7410, 185, 31, 0).
object(o7411, van).
at(o7411, -110, 144, 0).
object(o7412, bench).
at(o7412, 279, 35, 0).
object(o7413, rock).
at(o7413, -385, 217, 0).
object(o7414, car).
at(o7414, -372, 301, 0).
object(o7415, truck).
at(o7415, -350, -126, 0).
object(o7416, person).
at(o7416, 272, 346, 0).
object(o7417, tree).
at(o7417, 100, 106, 0).
object(o7418, van).
at(o7418, 21, -40, 0).
object(o7419, bench).
at(o7419, -389, 38, 0).
object(o7420, rock).
at(o7420, -322, 393, 0).
object(o7421, car).
at(o7421, 228, -200, 0).
object(o7422, truck).
at(o7422, -296, -285, 0).
object(o7423, person).
at(o7423, -307, -295, 0).
object(o7424, tree).
at(o7424, 383, 51, 0).
object(o7425, van).
at(o7425, -276, -275, 0).
object(o7426, bench).
at(o7426, 221, -229, 0).
object(o7427, rock).
at(o7427, 42, -71, 0).
object(o7428, car).
at(o7428, -33, -158, 0).
object(o7429, truck).
at(o7429, 50, 118, 0).
object(o7430, person).
at(o7430, 91, -362, 0).
object(o7431, tree).
at(o7431, -171, 218, 0).
object(o7432, van).
at(o7432, -174, -338, 0).
object(o7433, bench).
at(o7433, -295, 115, 0).
object(o7434, rock).
at(o7434, -388, -64, 0).
object(o7435, car).
at(o7435, 222, 245, 0).
object(o7436, truck).
at(o7436, -165, -131, 0).
object(o7437, person).
at(o7437, 114, -138, 0).
object(o7438, tree).
at(o7438, -191, 195, 0).
object(o7439, van).
at(o7439, 55, 229, 0).
object(o7440, bench).
at(o7440, -24, 392, 0).
object(o7441, rock).
at(o7441, -209, -386, 0).
object(o7442, car).
at(o7442, -259, 130, 0).
object(o7443, truck).
at(o7443, 30, 218, 0).
object(o7444, person).
at(o7444, 98, 87, 0).
object(o7445, tree).
at(o7445, 181, -366, 0).
object(o7446, van).
at(o7446, -283, 86, 0).
object(o7447, bench).
at(o7447, 20, 307, 0).
object(o7448, rock).
at(o7448, 341, 271, 0).
object(o7449, car).
at(o7449, 146, -278, 0).
object(o7450, truck).
at(o7450, -60, -96, 0).
object(o7451, person).
at(o7451, 70, -197, 0).
object(o7452, tree).
at(o7452, -178, -266, 0).
object(o7453, van).
at(o7453, -241, -389, 0).
object(o7454, bench).
at(o7454, -302, -357, 0).
object(o7455, rock).
at(o7455, -24, -329, 0).
object(o7456, car).
at(o7456, 108, 83, 0).
object(o7457, truck).
at(o7457, 185, -388, 0).
object(o7458, person).
at(o7458, -229, -171, 0).
object(o7459, tree).
at(o7459, 49, -289, 0).
object(o7460, van).
at(o7460, -372, -336, 0).
object(o7461, bench).
at(o7461, 395, -62, 0).
object(o7462, rock).
at(o7462, 76, -221, 0).
object(o7463, car).
at(o7463, 257, 393, 0).
object(o7464, truck).
at(o7464, 364, -266, 0).
object(o7465, person).
at(o7465, 205, -149, 0).
object(o7466, tree).
at(o7466, -40, -358, 0).
object(o7467, van).
at(o7467, -223, -377, 0).
object(o7468, bench).
at(o7468, 179, 222, 0).
object(o7469, rock).
at(o7469, 266, 302, 0).
object(o7470, car).
at(o7470, -391, 309, 0).
object(o7471, truck).
at(o7471, -134, -3, 0).
object(o7472, person).
at(o7472, 91, -40, 0).
object(o7473, tree).
at(o7473, 213, 210, 0).
object(o7474, van).
at(o7474, -169, -283, 0).
object(o7475, bench).
at(o7475, -147, -33, 0).
object(o7476, rock).
at(o7476, 251, 153, 0).
object(o7477, car).
at(o7477, 80, 271, 0).
object(o7478, truck).
at(o7478, -296, 137, 0).
object(o7479, person).
at(o7479, 90, 213, 0).
object(o7480, tree).
at(o7480, -116, -294, 0).
object(o7481, van).
at(o7481, 231, 381, 0).
object(o7482, bench).
at(o7482, 333, -379, 0).
object(o7483, rock).
at(o7483, -51, 240, 0).
object(o7484, car).
at(o7484, 215, -174, 0).
object(o7485, truck).
at(o7485, -356, -35, 0).
object(o7486, person).
at(o7486, -212, 331, 0).
object(o7487, tree).
at(o7487, 233, -49, 0).
object(o7488, van).
at(o7488, 57, 175, 0).
object(o7489, bench).
at(o7489, 16, 288, 0).
object(o7490, rock).
at(o7490, 36, -211, 0).
object(o7491, car).
at(o7491, -207, -11, 0).
object(o7492, truck).
at(o7492, -291, 211, 0).
object(o7493, person).
at(o7493, -283, -278, 0).
object(o7494, tree).
at(o7494, -72, -396, 0).
object(o7495, van).
at(o7495, -330, 324, 0).
object(o7496, bench).
at(o7496, 228, -49, 0).
object(o7497, rock).
at(o7497, 112, -8, 0).
object(o7498, car).
at(o7498, -132, -1, 0).
object(o7499, truck).
at(o7499, -25, -44, 0).
object(o7500, person).
at(o7500, -38, 309, 0).
object(o7501, tree).
at(o7501, 274, -326, 0).
object(o7502, van).
at(o7502, 55, 271, 0).
object(o7503, bench).
at(o7503, -95, 244, 0).
object(o7504, rock).
at(o7504, -314, 48, 0).
object(o7505, car).
at(o7505, 42, -273, 0).
object(o7506, truck).
at(o7506, 377, 300, 0).
object(o7507, person).
at(o7507, -257, 27, 0).
object(o7508, tree).
at(o7508, -104, -119, 0).
object(o7509, van).
at(o7509, -126, 242, 0).
object(o7510, bench).
at(o7510, 334, -288, 0).
object(o7511, rock).
at(o7511, -230, -255, 0).
object(o7512, car).
at(o7512, -184, 331, 0).
object(o7513, truck).
at(o7513, 260, 16, 0).
object(o7514, person).
at(o7514, -362, -99, 0).
object(o7515, tree).
at(o7515, 177, 96, 0).
object(o7516, van).
at(o7516, -273, -400, 0).
object(o7517, bench).
at(o7517, -70, 386, 0).
object(o7518, rock).
at(o7518, -83, 139, 0).
object(o7519, car).
at(o7519, -88, -192, 0).
object(o7520, truck).
at(o7520, -395, 303, 0).
object(o7521, person).
at(o7521, 128, -245, 0).
object(o7522, tree).
at(o7522, -284, 391, 0).
object(o7523, van).
at(o7523, -141, 357, 0).
object(o7524, bench).
at(o7524, 289, -286, 0).
object(o7525, rock).
at(o7525, 306, 45, 0).
object(o7526, car).
at(o7526, 7, 235, 0).
object(o7527, truck).
at(o7527, -19, 22, 0).
object(o7528, person).
at(o7528, 181, -229, 0).
object(o7529, tree).
at(o7529, -6, -252, 0).
object(o7530, van).
at(o7530, 236, 210, 0).
object(o7531, bench).
at(o7531, -393, 115, 0).
object(o7532, rock).
at(o7532, 190, 19, 0).
object(o7533, car).
at(o7533, 147, 225, 0).
object(o7534, truck).
at(o7534, -48, -235, 0).
object(o7535, person).
at(o7535, -315, -286, 0).
object(o7536, tree).
at(o7536, 143, 74, 0).
object(o7537, van).
at(o7537, -5, 280, 0).
object(o7538, bench).
at(o7538, 122, 269, 0).
object(o7539, rock).
at(o7539, 235, -221, 0).
object(o7540, car).
at(o7540, 358, 265, 0).
object(o7541, truck).
at(o7541, -368, 188, 0).
object(o7542, person).
at(o7542, -90, -369, 0).
object(o7543, tree).
at(o7543, 262, 161, 0).
object(o7544, van).
at(o7544, 213, 245, 0).
object(o7545, bench).
at(o7545, -82, -103, 0).
object(o7546, rock).
at(o7546, -42, 39, 0).
object(o7547, car).
at(o7547, -327, 144, 0).
object(o7548, truck).
at(o7548, 364, 324, 0).
object(o7549, person).
at(o7549, 210, -77, 0).
object(o7550, tree).
at(o7550, -111, -114, 0).
object(o7551, van).
at(o7551, 36, 50, 0).
object(o7552, bench).
at(o7552, 327, -346, 0).
object(o7553, rock).
at(o7553, 171, 122, 0).
object(o7554, car).
at(o7554, -295, 259, 0).
object(o7555, truck).
at(o7555, 243, 344, 0).
object(o7556, person).
at(o7556, -198, 380, 0).
object(o7557, tree).
at(o7557, -374, -210, 0).
object(o7558, van).
at(o7558, -363, -60, 0).
object(o7559, bench).
at(o7559, 111, 113, 0).
object(o7560, rock).
at(o7560, -32, -335, 0).
object(o7561, car).
at(o7561, -361, -226, 0).
object(o7562, truck).
at(o7562, -305, -7, 0).
object(o7563, person).
at(o7563, 20, -182, 0).
object(o7564, tree).
at(o7564, -261, -68, 0).
object(o7565, van).
at(o7565, 247, 307, 0).
object(o7566, bench).
at(o7566, 76, 301, 0).
object(o7567, rock).
at(o7567, 217, -232, 0).
object(o7568, car).
at(o7568, -305, -99, 0).
object(o7569, truck).
at(o7569, 63, -150, 0).
object(o7570, person).
at(o7570, -68, 196, 0).
object(o7571, tree).
at(o7571, 169, 137, 0).
object(o7572, van).
at(o7572, -203, 164, 0).
object(o7573, bench).
at(o7573, -149, 74, 0).
object(o7574, rock).
at(o7574, 287, -276, 0).
object(o7575, car).
at(o7575, -202, -284, 0).
object(o7576, truck).
at(o7576, 132, 285, 0).
object(o7577, person).
at(o7577, -69, -23, 0).
object(o7578, tree).
at(o7578, -316, 47, 0).
object(o7579, van).
at(o7579, 291, 171, 0).
object(o7580, bench).
at(o7580, -112, -101, 0).
object(o7581, rock).
at(o7581, 394, -68, 0).
object(o7582, car).
at(o7582, 292, -154, 0).
object(o7583, truck).
at(o7583, 312, -40, 0).
object(o7584, person).
at(o7584, 174, 286, 0).
object(o7585, tree).
at(o7585, 33, -303, 0).
object(o7586, van).
at(o7586, -378, 232, 0).
object(o7587, bench).
at(o7587, -77, -283, 0).
object(o7588, rock).
at(o7588, 255, -374, 0).
object(o7589, car).
at(o7589, -58, -399, 0).
object(o7590, truck).
at(o7590, -304, 154, 0).
object(o7591, person).
at(o7591, -283, -332, 0).
object(o7592, tree).
at(o7592, 135, -143, 0).
object(o7593, van).
at(o7593, -333, -137, 0).
object(o7594, bench).
at(o7594, -56, -275, 0).
object(o7595, rock).
at(o7595, -340, -110, 0).
object(o7596, car).
at(o7596, 344, 196, 0).
object(o7597, truck).
at(o7597, -127, -347, 0).
object(o7598, person).
at(o7598, 11, 295, 0).
object(o7599, tree).
at(o7599, 88, 162, 0).
object(o7600, van).
at(o7600, 353, -241, 0).
object(o7601, bench).
at(o7601, 117, 359, 0).
object(o7602, rock).
at(o7602, -69, -103, 0).
object(o7603, car).
at(o7603, 149, 236, 0).
object(o7604, truck).
at(o7604, 103, -83, 0).
object(o7605, person).
at(o7605, 370, 221, 0).
object(o7606, tree).
at(o7606, -366, 231, 0).
object(o7607, van).
at(o7607, -64, -199, 0).
object(o7608, bench).
at(o7608, -350, 365, 0).
object(o7609, rock).
at(o7609, 15, -8, 0).
object(o7610, car).
at(o7610, 17, 317, 0).
object(o7611, truck).
at(o7611, -150, 44, 0).
object(o7612, person).
at(o7612, -120, 20, 0).
object(o7613, tree).
at(o7613, -18, 208, 0).
object(o7614, van).
at(o7614, -155, -318, 0).
object(o7615, bench).
at(o7615, -73, 276, 0).
object(o7616, rock).
at(o7616, 164, 44, 0).
object(o7617, car).
at(o7617, -57, 173, 0).
object(o7618, truck).
at(o7618, -213, 252, 0).
object(o7619, person).
at(o7619, 329, 216, 0).
object(o7620, tree).
at(o7620, -332, -59, 0).
object(o7621, van).
at(o7621, 186, 305, 0).
object(o7622, bench).
at(o7622, -26, -65, 0).
object(o7623, rock).
at(o7623, -335, -170, 0).
object(o7624, car).
at(o7624, 64, 131, 0).
object(o7625, truck).
at(o7625, 160, 183, 0).
object(o7626, person).
at(o7626, -146, -349, 0).
object(o7627, tree).
at(o7627, -296, -132, 0).
object(o7628, van).
at(o7628, -379, -137, 0).
object(o7629, bench).
at(o7629, 163, -94, 0).
object(o7630, rock).
at(o7630, -285, -276, 0).
object(o7631, car).
at(o7631, -201, -75, 0).
object(o7632, truck).
at(o7632, -362, 322, 0).
object(o7633, person).
at(o7633, -317, -52, 0).
object(o7634, tree).
at(o7634, -308, 54, 0).
object(o7635, van).
at(o7635, -325, -260, 0).
object(o7636, bench).
at(o7636, -94, -331, 0).
object(o7637, rock).
at(o7637, -69, 25, 0).
object(o7638, car).
at(o7638, -383, 135, 0).
object(o7639, truck).
at(o7639, -141, 66, 0).
object(o7640, person).
at(o7640, -111, 68, 0).
object(o7641, tree).
at(o7641, -356, 216, 0).
object(o7642, van).
at(o7642, -184, 336, 0).
object(o7643, bench).
at(o7643, -15, 92, 0).
object(o7644, rock).
at(o7644, 261, -341, 0).
object(o7645, car).
at(o7645, -132, -131, 0).
object(o7646, truck).
at(o7646, 259, -52, 0).
object(o7647, person).
at(o7647, -358, 239, 0).
object(o7648, tree).
at(o7648, -327, -290, 0).
object(o7649, van).
at(o7649, 131, 216, 0).
object(o7650, bench).
at(o7650, -312, -299, 0).
object(o7651, rock).
at(o7651, -69, -110, 0).
object(o7652, car).
at(o7652, 77, 243, 0).
object(o7653, truck).
at(o7653, -318, -57, 0).
object(o7654, person).
at(o7654, -162, -66, 0).
object(o7655, tree).
at(o7655, 122, -231, 0).
object(o7656, van).
at(o7656, -314, -398, 0).
object(o7657, bench).
at(o7657, -366, 361, 0).
object(o7658, rock).
at(o7658, -318, 370, 0).
object(o7659, car).
at(o7659, 243, -89, 0).
object(o7660, truck).
at(o7660, -177, -76, 0).
object(o7661, person).
at(o7661, 290, 4, 0).
object(o7662, tree).
at(o7662, 56, 307, 0).
object(o7663, van).
at(o7663, -18, 71, 0).
object(o7664, bench).
at(o7664, 195, 257, 0).
object(o7665, rock).
at(o7665, 87, 215, 0).
object(o7666, car).
at(o7666, 351, 214, 0).
object(o7667, truck).
at(o7667, 330, -198, 0).
object(o7668, person).
at(o7668, 201, 153, 0).
object(o7669, tree).
at(o7669, -366, -148, 0).
object(o7670, van).
at(o7670, -358, -21, 0).
object(o7671, bench).
at(o7671, -72, -397, 0).
object(o7672, rock).
at(o7672, 155, 139, 0).
object(o7673, car).
at(o7673, 225, -182, 0).
object(o7674, truck).
at(o7674, -112, 163, 0).
object(o7675, person).
at(o7675, -125, 192, 0).
object(o7676, tree).
at(o7676, -80, -393, 0).
object(o7677, van).
at(o7677, -332, -256, 0).
object(o7678, bench).
at(o7678, -273, -85, 0).
object(o7679, rock).
at(o7679, -79, -27, 0).
object(o7680, car).
at(o7680, -235, -94, 0).
object(o7681, truck).
at(o7681, 165, 162, 0).
object(o7682, person).
at(o7682, 367, -155, 0).
object(o7683, tree).
at(o7683, 21, -140, 0).
object(o7684, van).
at(o7684, -60, -84, 0).
object(o7685, bench).
at(o7685, 46, -223, 0).
object(o7686, rock).
at(o7686, 10, -116, 0).
object(o7687, car).
at(o7687, 148, 198, 0).
object(o7688, truck).
at(o7688, 33, -349, 0).
object(o7689, person).
at(o7689, -293, -161, 0).
object(o7690, tree).
at(o7690, -315, -178, 0).
object(o7691, van).
at(o7691, -237, 257, 0).
object(o7692, bench).
at(o7692, -348, -190, 0).
object(o7693, rock).
at(o7693, -4, 77, 0).
object(o7694, car).
at(o7694, 104, 273, 0).
object(o7695, truck).
at(o7695, -390, -369, 0).
object(o7696, person).
at(o7696, 112, 324, 0).
object(o7697, tree).
at(o7697, 359, 339, 0).
object(o7698, van).
at(o7698, 106, 2, 0).
object(o7699, bench).
at(o7699, 178, -78, 0).
object(o7700, rock).
at(o7700, -233, -202, 0).
object(o7701, car).
at(o7701, -240, 381, 0).
object(o7702, truck).
at(o7702, 229, 220, 0).
object(o7703, person).
at(o7703, 170, 115, 0).
object(o7704, tree).
at(o7704, -283, 341, 0).
object(o7705, van).
at(o7705, -391, 241, 0).
object(o7706, bench).
at(o7706, 382, -72, 0).
object(o7707, rock).
at(o7707, -307, -159, 0).
object(o7708, car).
at(o7708, 111, -216, 0).
object(o7709, truck).
at(o7709, -136, 375, 0).
object(o7710, person).
at(o7710, 282, 28, 0).
object(o7711, tree).
at(o7711, -343, -312, 0).
object(o7712, van).
at(o7712, 295, -256, 0).
object(o7713, bench).
at(o7713, -168, -76, 0).
object(o7714, rock).
at(o7714, 335, -42, 0).
object(o7715, car).
at(o7715, -145, 130, 0).
object(o7716, truck).
at(o7716, -264, 295, 0).
object(o7717, person).
at(o7717, 152, 50, 0).
object(o7718, tree).
at(o7718, -255, 250, 0).
object(o7719, van).
at(o7719, -250, 150, 0).
object(o7720, bench).
at(o7720, 1, 383, 0).
object(o7721, rock).
at(o7721, -133, 286, 0).
object(o7722, car).
at(o7722, -332, 133, 0).
object(o7723, truck).
at(o7723, 49, -160, 0).
object(o7724, person).
at(o7724, 260, 86, 0).
object(o7725, tree).
at(o7725, -233, -256, 0).
object(o7726, van).
at(o7726, 35, 137, 0).
object(o7727, bench).
at(o7727, -103, -194, 0).
object(o7728, rock).
at(o7728, -273, 279, 0).
object(o7729, car).
at(o7729, -366, 256, 0).
object(o7730, truck).
at(o7730, -359, -4, 0).
object(o7731, person).
at(o7731, 79, 137, 0).
object(o7732, tree).
at(o7732, 392, 187, 0).
object(o7733, van).
at(o7733, 400, 188, 0).
object(o7734, bench).
at(o7734, 287, 309, 0).
object(o7735, rock).
at(o7735, -86, -202, 0).
object(o7736, car).
at(o7736, 180, 385, 0).
object(o7737, truck).
at(o7737, 268, -114, 0).
object(o7738, person).
at(o7738, -351, 382, 0).
object(o7739, tree).
at(o7739, -345, -284, 0).
object(o7740, van).
at(o7740, 151, -304, 0).
object(o7741, bench).
at(o7741, 145, 241, 0).
object(o7742, rock).
at(o7742, 144, 106, 0).
object(o7743, car).
at(o7743, -223, -240, 0).
object(o7744, truck).
at(o7744, -353, 354, 0).
object(o7745, person).
at(o7745, -241, -338, 0).
object(o7746, tree).
at(o7746, -317, -321, 0).
object(o7747, van).
at(o7747, -1, 96, 0).
object(o7748, bench).
at(o7748, -12, -196, 0).
object(o7749, rock).
at(o7749, -332, 122, 0).
object(o7750, car).
at(o7750, -236, -285, 0).
object(o7751, truck).
at(o7751, 56, 257, 0).
object(o7752, person).
at(o7752, -32, -219, 0).
object(o7753, tree).
at(o7753, -119, 210, 0).
object(o7754, van).
at(o7754, 214, 265, 0).
object(o7755, bench).
at(o7755, 41, -213, 0).
object(o7756, rock).
at(o7756, -11, -238, 0).
object(o7757, car).
at(o7757, -348, -347, 0).
object(o7758, truck).
at(o7758, -325, -151, 0).
object(o7759, person).
at(o7759, 173, -348, 0).
object(o7760, tree).
at(o7760, 147, -237, 0).
object(o7761, van).
at(o7761, -295, -196, 0).
object(o7762, bench).
at(o7762, 18, -182, 0).
object(o7763, rock).
at(o7763, -67, -5, 0).
object(o7764, car).
at(o7764, 182, 229, 0).
object(o7765, truck).
at(o7765, -156, -33, 0).
object(o7766, person).
at(o7766, -123, -224, 0).
object(o7767, tree).
at(o7767, 149, -303, 0).
object(o7768, van).
at(o7768, -376, 233, 0).
object(o7769, bench).
at(o7769, 85, -307, 0).
object(o7770, rock).
at(o7770, 46, -328, 0).
object(o7771, car).
at(o7771, 308, 356, 0).
object(o7772, truck).
at(o7772, 29, 155, 0).
object(o7773, person).
at(o7773, -121, -187, 0).
object(o7774, tree).
at(o7774, 63, -383, 0).
object(o7775, van).
at(o7775, -79, -337, 0).
object(o7776, bench).
at(o7776, 307, 319, 0).
object(o7777, rock).
at(o7777, -59, 210, 0).
object(o7778, car).
at(o7778, -61, 211, 0).
object(o7779, truck).
at(o7779, -380, 6, 0).
object(o7780, person).
at(o7780, 56, 99, 0).
object(o7781, tree).
at(o7781, -327, 320, 0).
object(o7782, van).
at(o7782, -343, 101, 0).
object(o7783, bench).
at(o7783, -380, -207, 0).
object(o7784, rock).
at(o7784, 386, 299, 0).
object(o7785, car).
at(o7785, -106, 69, 0).
object(o7786, truck).
at(o7786, -326, -28, 0).
object(o7787, person).
at(o7787, 288, 25, 0).
object(o7788, tree).
at(o7788, 193, -292, 0).
object(o7789, van).
at(o7789, -105, 38, 0).
object(o7790, bench).
at(o7790, -356, -87, 0).
object(o7791, rock).
at(o7791, -296, 180, 0).
object(o7792, car).
at(o7792, -382, 5, 0).
object(o7793, truck).
at(o7793, 90, 191, 0).
object(o7794, person).
at(o7794, 269, -127, 0).
object(o7795, tree).
at(o7795, 95, 125, 0).
object(o7796, van).
at(o7796, 185, 218, 0).
object(o7797, bench).
at(o7797, -151, 44, 0).
object(o7798, rock).
at(o7798, -315, 382, 0).
object(o7799, car).
at(o7799, 284, -243, 0).
object(o7800, truck).
at(o7800, 395, -367, 0).
object(o7801, person).
at(o7801, 224, -320, 0).
object(o7802, tree).
at(o7802, -294, -344, 0).
object(o7803, van).
at(o7803, 271, 238, 0).
object(o7804, bench).
at(o7804, 44, -227, 0).
object(o7805, rock).
at(o7805, -377, 1, 0).
object(o7806, car).
at(o7806, -382, -203, 0).
object(o7807, truck).
at(o7807, 357, 368, 0).
object(o7808, person).
at(o7808, -291, 386, 0).
object(o7809, tree).
at(o7809, -31, 333, 0).
object(o7810, van).
at(o7810, -393, 94, 0).
object(o7811, bench).
at(o7811, 324, -26, 0).
object(o7812, rock).
at(o7812, 233, 206, 0).
object(o7813, car).
at(o7813, 220, -371, 0).
object(o7814, truck).
at(o7814, -7, 361, 0).
object(o7815, person).
at(o7815, -257, -283, 0).
object(o7816, tree).
at(o7816, 73, 370, 0).
object(o7817, van).
at(o7817, 302, -181, 0).
object(o7818, bench).
at(o7818, 354, -309, 0).
object(o7819, rock).
at(o7819, 86, -342, 0).
object(o7820, car).
at(o7820, -216, -277, 0).
object(o7821, truck).
at(o7821, 139, -251, 0).
object(o7822, person).
at(o7822, -209, 160, 0).
object(o7823, tree).
at(o7823, -270, 328, 0).
object(o7824, van).
at(o7824, -150, -317, 0).
object(o7825, bench).
at(o7825, -144, -215, 0).
object(o7826, rock).
at(o7826, -220, 297, 0).
object(o7827, car).
at(o7827, 289, 215, 0).
object(o7828, truck).
at(o7828, -112, 240, 0).
object(o7829, person).
at(o7829, 317, 207, 0).
object(o7830, tree).
at(o7830, 187, 131, 0).
object(o7831, van).
at(o7831, -396, -397, 0).
object(o7832, bench).
at(o7832, 122, 150, 0).
object(o7833, rock).
at(o7833, -167, 176, 0).
object(o7834, car).
at(o7834, 84, 283, 0).
object(o7835, truck).
at(o7835, 33, -39, 0).
object(o7836, person).
at(o7836, -39, -358, 0).
object(o7837, tree).
at(o7837, 5, -135, 0).
object(o7838, van).
at(o7838, 353, -374, 0).
object(o7839, bench).
at(o7839, -311, -303, 0).
object(o7840, rock).
at(o7840, -136, 365, 0).
object(o7841, car).
at(o7841, -390, -105, 0).
object(o7842, truck).
at(o7842, 271, -10, 0).
object(o7843, person).
at(o7843, -67, -141, 0).
object(o7844, tree).
at(o7844, 316, 354, 0).
object(o7845, van).
at(o7845, 89, -65, 0).
object(o7846, bench).
at(o7846, 284, -195, 0).
object(o7847, rock).
at(o7847, -333, 79, 0).
object(o7848, car).
at(o7848, -193, -267, 0).
object(o7849, truck).
at(o7849, 259, -382, 0).
object(o7850, person).
at(o7850, -212, 142, 0).
object(o7851, tree).
at(o7851, 34, -156, 0).
object(o7852, van).
at(o7852, -309, 255, 0).
object(o7853, bench).
at(o7853, -56, 53, 0).
object(o7854, rock).
at(o7854, -322, -26, 0).
object(o7855, car).
at(o7855, -290, 319, 0).
object(o7856, truck).
at(o7856, 125, 382, 0).
object(o7857, person).
at(o7857, -257, -212, 0).
object(o7858, tree).
at(o7858, 14, 6, 0).
object(o7859, van).
at(o7859, 42, 104, 0).
object(o7860, bench).
at(o7860, -42, 17, 0).
object(o7861, rock).
at(o7861, 20, 169, 0).
object(o7862, car).
at(o7862, 27, -17, 0).
object(o7863, truck).
at(o7863, 57, -330, 0).
object(o7864, person).
at(o7864, -33, 351, 0).
object(o7865, tree).
at(o7865, 228, 272, 0).
object(o7866, van).
at(o7866, 186, -354, 0).
object(o7867, bench).
at(o7867, -253, -354, 0).
object(o7868, rock).
at(o7868, -137, -373, 0).
object(o7869, car).
at(o7869, -251, 233, 0).
object(o7870, truck).
at(o7870, 330, -310, 0).
object(o7871, person).
at(o7871, 395, 376, 0).
object(o7872, tree).
at(o7872, -321, 334, 0).
object(o7873, van).
at(o7873, -34, 54, 0).
object(o7874, bench).
at(o7874, -3, -189, 0).
object(o7875, rock).
at(o7875, 21, 7, 0).
object(o7876, car).
at(o7876, -180, 211, 0).
object(o7877, truck).
at(o7877, 136, -141, 0).
object(o7878, person).
at(o7878, -117, 257, 0).
object(o7879, tree).
at(o7879, 196, -396, 0).
object(o7880, van).
at(o7880, -381, 321, 0).
object(o7881, bench).
at(o7881, 29, 250, 0).
object(o7882, rock).
at(o7882, -340, -122, 0).
object(o7883, car).
at(o7883, -263, 263, 0).
object(o7884, truck).
at(o7884, -189, 391, 0).
object(o7885, person).
at(o7885, 153, 333, 0).
object(o7886, tree).
at(o7886, -102, -215, 0).
object(o7887, van).
at(o7887, 70, 388, 0).
object(o7888, bench).
at(o7888, 55, 79, 0).
object(o7889, rock).
at(o7889, 61, -152, 0).
object(o7890, car).
at(o7890, 222, 233, 0).
object(o7891, truck).
at(o7891, -126, 286, 0).
object(o7892, person).
at(o7892, -344, 245, 0).
object(o7893, tree).
at(o7893, 362, 134, 0).
object(o7894, van).
at(o7894, 202, -374, 0).
object(o7895, bench).
at(o7895, -86, -100, 0).
object(o7896, rock).
at(o7896, 293, -221, 0).
object(o7897, car).
at(o7897, 170, 79, 0).
object(o7898, truck).
at(o7898, -329, 270, 0).
object(o7899, person).
at(o7899, 245, -329, 0).
object(o7900, tree).
at(o7900, -62, 119, 0).
object(o7901, van).
at(o7901, 185, 17, 0).
object(o7902, bench).
at(o7902, 336, -129, 0).
object(o7903, rock).
at(o7903, 217, -320, 0).
object(o7904, car).
at(o7904, 289, -338, 0).
object(o7905, truck).
at(o7905, 298, -391, 0).
object(o7906, person).
at(o7906, -381, -381, 0).
object(o7907, tree).
at(o7907, -206, 50, 0).
object(o7908, van).
at(o7908, 166, -101, 0).
object(o7909, bench).
at(o7909, -194, 289, 0).
object(o7910, rock).
at(o7910, 96, 368, 0).
object(o7911, car).
at(o7911, 68, -210, 0).
object(o7912, truck).
at(o7912, -208, -259, 0).
object(o7913, person).
at(o7913, -227, -293, 0).
object(o7914, tree).
at(o7914, 20, -217, 0).
object(o7915, van).
at(o7915, 5, -109, 0).
object(o7916, bench).
at(o7916, -106, 161, 0).
object(o7917, rock).
at(o7917, 252, 280, 0).
object(o7918, car).
at(o7918, -55, 69, 0).
object(o7919, truck).
at(o7919, 63, 274, 0).
object(o7920, person).
at(o7920, -78, -330, 0).
object(o7921, tree).
at(o7921, 231, 129, 0).
object(o7922, van).
at(o7922, -347, -381, 0).
object(o7923, bench).
at(o7923, -260, 249, 0).
object(o7924, rock).
at(o7924, 236, -183, 0).
object(o7925, car).
at(o7925, -143, -147, 0).
object(o7926, truck).
at(o7926, 43, 244, 0).
object(o7927, person).
at(o7927, -333, 195, 0).
object(o7928, tree).
at(o7928, 41, 26, 0).
object(o7929, van).
at(o7929, 238, -65, 0).
object(o7930, bench).
at(o7930, -141, 311, 0).
object(o7931, rock).
at(o7931, 49, 359, 0).
object(o7932, car).
at(o7932, -368, 61, 0).
object(o7933, truck).
at(o7933, 209, 139, 0).
object(o7934, person).
at(o7934, -169, -36, 0).
object(o7935, tree).
at(o7935, -194, -296, 0).
object(o7936, van).
at(o7936, -247, -99, 0).
object(o7937, bench).
at(o7937, -27, -39, 0).
object(o7938, rock).
at(o7938, 99, -316, 0).
object(o7939, car).
at(o7939, 19, -320, 0).
object(o7940, truck).
at(o7940, 294, -390, 0).
object(o7941, person).
at(o7941, 181, -285, 0).
object(o7942, tree).
at(o7942, -192, -20, 0).
object(o7943, van).
at(o7943, 67, -390, 0).
object(o7944, bench).
at(o7944, -355, -243, 0).
object(o7945, rock).
at(o7945, -335, 266, 0).
object(o7946, car).
at(o7946, -116, -251, 0).
object(o7947, truck).
at(o7947, -24, 10, 0).
object(o7948, person).
at(o7948, 69, -388, 0).
object(o7949, tree).
at(o7949, 172, -276, 0).
object(o7950, van).
at(o7950, -397, 101, 0).
object(o7951, bench).
at(o7951, 346, -201, 0).
object(o7952, rock).
at(o7952, -188, 199, 0).
object(o7953, car).
at(o7953, 215, 60, 0).
object(o7954, truck).
at(o7954, -53, -43, 0).
object(o7955, person).
at(o7955, 283, 259, 0).
object(o7956, tree).
at(o7956, 15, -87, 0).
object(o7957, van).
at(o7957, 397, -208, 0).
object(o7958, bench).
at(o7958, -62, -94, 0).
object(o7959, rock).
at(o7959, 271, -180, 0).
object(o7960, car).
at(o7960, 102, -395, 0).
object(o7961, truck).
at(o7961, 26, -216, 0).
object(o7962, person).
at(o7962, 394, 0, 0).
object(o7963, tree).
at(o7963, 257, -307, 0).
object(o7964, van).
at(o7964, 164, 65, 0).
object(o7965, bench).
at(o7965, -332, 140, 0).
object(o7966, rock).
at(o7966, 153, -193, 0).
object(o7967, car).
at(o7967, -158, 202, 0).
object(o7968, truck).
at(o7968, -354, -88, 0).
object(o7969, person).
at(o7969, 273, -10, 0).
object(o7970, tree).
at(o7970, 304, 358, 0).
object(o7971, van).
at(o7971, -219, -87, 0).
object(o7972, bench).
at(o7972, -95, -359, 0).
object(o7973, rock).
at(o7973, -170, -170, 0).
object(o7974, car).
at(o7974, -59, 361, 0).
object(o7975, truck).
at(o7975, -282, -354, 0).
object(o7976, person).
at(o7976, -119, -199, 0).
object(o7977, tree).
at(o7977, -188, 133, 0).
object(o7978, van).
at(o7978, -154, 267, 0).
object(o7979, bench).
at(o7979, -300, -378, 0).
object(o7980, rock).
at(o7980, -106, 248, 0).
object(o7981, car).
at(o7981, 280, 365, 0).
object(o7982, truck).
at(o7982, 129, -4, 0).
object(o7983, person).
at(o7983, -363, 36, 0).
object(o7984, tree).
at(o7984, -333, -234, 0).
object(o7985, van).
at(o7985, -323, -224, 0).
object(o7986, bench).
at(o7986, 114, 189, 0).
object(o7987, rock).
at(o7987, 95, 308, 0).
object(o7988, car).
at(o7988, 182, -144, 0).
object(o7989, truck).
at(o7989, -118, -386, 0).
object(o7990, person).
at(o7990, 231, 72, 0).
object(o7991, tree).
at(o7991, 72, 201, 0).
object(o7992, van).
at(o7992, -150, -101, 0).
object(o7993, bench).
at(o7993, -187, 285, 0).
object(o7994, rock).
at(o7994, -350, 117, 0).
object(o7995, car).
at(o7995, 231, -172, 0).
object(o7996, truck).
at(o7996, 247, 21, 0).
object(o7997, person).
at(o7997, -371, -346, 0).
object(o7998, tree).
at(o7998, 294, -42, 0).
object(o7999, van).
at(o7999, -168, 111, 0).
object(o8000, bench).
at(o8000, 138, -370, 0).
object(o8001, rock).
at(o8001, 328, -288, 0).
object(o8002, car).
at(o8002, -168, -269, 0).
object(o8003, truck).
at(o8003, -43, -263, 0).
object(o8004, person).
at(o8004, 95, -388, 0).
object(o8005, tree).
at(o8005, 292, -17, 0).
object(o8006, van).
at(o8006, 53, 104, 0).
object(o8007, bench).
at(o8007, 97, 345, 0).
object(o8008, rock).
at(o8008, -325, -180, 0).
object(o8009, car).
at(o8009, 112, 355, 0).
object(o8010, truck).
at(o8010, -326, 71, 0).
object(o8011, person).
at(o8011, 367, -231, 0).
object(o8012, tree).
at(o8012, 331, 349, 0).
object(o8013, van).
at(o8013, -340, -113, 0).
object(o8014, bench).
at(o8014, 73, -25, 0).
object(o8015, rock).
at(o8015, 212, -137, 0).
object(o8016, car).
at(o8016, 205, -331, 0).
object(o8017, truck).
at(o8017, 69, -106, 0).
object(o8018, person).
at(o8018, -155, 185, 0).
object(o8019, tree).
at(o8019, 124, -134, 0).
object(o8020, van).
at(o8020, 152, -268, 0).
object(o8021, bench).
at(o8021, -295, 261, 0).
object(o8022, rock).
at(o8022, 186, 364, 0).
object(o8023, car).
at(o8023, 58, 74, 0).
object(o8024, truck).
at(o8024, -77, 83, 0).
object(o8025, person).
at(o8025, 175, -272, 0).
object(o8026, tree).
at(o8026, 94, 95, 0).
object(o8027, van).
at(o8027, 279, 372, 0).
object(o8028, bench).
at(o8028, -90, 44, 0).
object(o8029, rock).
at(o8029, 247, 96, 0).
object(o8030, car).
at(o8030, 60, -373, 0).
object(o8031, truck).
at(o8031, 235, -286, 0).
object(o8032, person).
at(o8032, -174, -3, 0).
object(o8033, tree).
at(o8033, -121, 294, 0).
object(o8034, van).
at(o8034, 59, -202, 0).
object(o8035, bench).
at(o8035, -128, 337, 0).
object(o8036, rock).
at(o8036, 163, -384, 0).
object(o8037, car).
at(o8037, -119, -242, 0).
object(o8038, truck).
at(o8038, 303, 224, 0).
object(o8039, person).
at(o8039, 65, -347, 0).
object(o8040, tree).
at(o8040, 151, -90, 0).
object(o8041, van).
at(o8041, -250, 306, 0).
object(o8042, bench).
at(o8042, -168, 247, 0).
object(o8043, rock).
at(o8043, 34, -24, 0).
object(o8044, car).
at(o8044, -11, -34, 0).
object(o8045, truck).
at(o8045, -19, -15, 0).
object(o8046, person).
at(o8046, 53, -320, 0).
object(o8047, tree).
at(o8047, -359, -375, 0).
object(o8048, van).
at(o8048, 53, -168, 0).
object(o8049, bench).
at(o8049, -331, -356, 0).
object(o8050, rock).
at(o8050, -245, -201, 0).
object(o8051, car).
at(o8051, -359, -191, 0).
object(o8052, truck).
at(o8052, -281, 310, 0).
object(o8053, person).
at(o8053, -306, 258, 0).
object(o8054, tree).
at(o8054, 69, 116, 0).
object(o8055, van).
at(o8055, -360, 28, 0).
object(o8056, bench).
at(o8056, 202, -34, 0).
object(o8057, rock).
at(o8057, -80, -182, 0).
object(o8058, car).
at(o8058, -246, 359, 0).
object(o8059, truck).
at(o8059, 394, -109, 0).
object(o8060, person).
at(o8060, 369, 136, 0).
object(o8061, tree).
at(o8061, -78, 374, 0).
object(o8062, van).
at(o8062, 2, -134, 0).
object(o8063, bench).
at(o8063, 57, 243, 0).
object(o8064, rock).
at(o8064, 248, 207, 0).
object(o8065, car).
at(o8065, 73, -35, 0).
object(o8066, truck).
at(o8066, 400, -379, 0).
object(o8067, person).
at(o8067, 323, -253, 0).
object(o8068, tree).
at(o8068, -253, 119, 0).
object(o8069, van).
at(o8069, 347, -385, 0).
object(o8070, bench).
at(o8070, 248, -237, 0).
object(o8071, rock).
at(o8071, 271, 32, 0).
object(o8072, car).
at(o8072, -61, -372, 0).
object(o8073, truck).
at(o8073, 5, -153, 0).
object(o8074, person).
at(o8074, -211, 202, 0).
object(o8075, tree).
at(o8075, -55, -252, 0).
object(o8076, van).
at(o8076, -232, 303, 0).
object(o8077, bench).
at(o8077, 154, -394, 0).
object(o8078, rock).
at(o8078, 270, 56, 0).
object(o8079, car).
at(o8079, 55, -256, 0).
object(o8080, truck).
at(o8080, 8, 113, 0).
object(o8081, person).
at(o8081, -39, 328, 0).
object(o8082, tree).
at(o8082, 333, -21, 0).
object(o8083, van).
at(o8083, 395, -287, 0).
object(o8084, bench).
at(o8084, 355, -269, 0).
object(o8085, rock).
at(o8085, 223, -268, 0).
object(o8086, car).
at(o8086, -359, -290, 0).
object(o8087, truck).
at(o8087, 392, 376, 0).
object(o8088, person).
at(o8088, 289, 241, 0).
object(o8089, tree).
at(o8089, 91, 239, 0).
object(o8090, van).
at(o8090, -395, -13, 0).
object(o8091, bench).
at(o8091, 67, 48, 0).
object(o8092, rock).
at(o8092, 398, 82, 0).
object(o8093, car).
at(o8093, 278, 198, 0).
object(o8094, truck).
at(o8094, 328, 78, 0).
object(o8095, person).
at(o8095, 69, -80, 0).
object(o8096, tree).
at(o8096, -370, -221, 0).
object(o8097, van).
at(o8097, -32, 167, 0).
object(o8098, bench).
at(o8098, 176, -55, 0).
object(o8099, rock).
at(o8099, -91, 121, 0).
object(o8100, car).
at(o8100, 61, -41, 0).
object(o8101, truck).
at(o8101, -280, -178, 0).
object(o8102, person).
at(o8102, 90, 377, 0).
object(o8103, tree).
at(o8103, -215, 21, 0).
object(o8104, van).
at(o8104, 165, -316, 0).
object(o8105, bench).
at(o8105, 180, 105, 0).
object(o8106, rock).
at(o8106, -237, 116, 0).
object(o8107, car).
at(o8107, 287, 51, 0).
object(o8108, truck).
at(o8108, 227, -325, 0).
object(o8109, person).
at(o8109, -68, -128, 0).
object(o8110, tree).
at(o8110, -379, -342, 0).
object(o8111, van).
at(o8111, 278, -167, 0).
object(o8112, bench).
at(o8112, 146, -141, 0).
object(o8113, rock).
at(o8113, 81, 267, 0).
object(o8114, car).
at(o8114, 257, -334, 0).
object(o8115, truck).
at(o8115, 382, 106, 0).
object(o8116, person).
at(o8116, 329, 325, 0).
object(o8117, tree).
at(o8117, -30, 104, 0).
object(o8118, van).
at(o8118, 110, 294, 0).
object(o8119, bench).
at(o8119, 92, 350, 0).
object(o8120, rock).
at(o8120, 115, 388, 0).
object(o8121, car).
at(o8121, -310, 309, 0).
object(o8122, truck).
at(o8122, 366, -116, 0).
object(o8123, person).
at(o8123, -326, 281, 0).
object(o8124, tree).
at(o8124, 283, -252, 0).
object(o8125, van).
at(o8125, -121, -350, 0).
object(o8126, bench).
at(o8126, 288, 78, 0).
object(o8127, rock).
at(o8127, 396, 388, 0).
object(o8128, car).
at(o8128, -130, -192, 0).
object(o8129, truck).
at(o8129, -12, -213, 0).
object(o8130, person).
at(o8130, -294, 94, 0).
object(o8131, tree).
at(o8131, -236, 269, 0).
object(o8132, van).
at(o8132, 23, -194, 0).
object(o8133, bench).
at(o8133, 173, 396, 0).
object(o8134, rock).
at(o8134, 158, -293, 0).
object(o8135, car).
at(o8135, 235, 159, 0).
object(o8136, truck).
at(o8136, 261, 340, 0).
object(o8137, person).
at(o8137, 377, 2, 0).
object(o8138, tree).
at(o8138, 326, 213, 0).
object(o8139, van).
at(o8139, 214, -323, 0).
object(o8140, bench).
at(o8140, 139, -345, 0).
object(o8141, rock).
at(o8141, -376, 324, 0).
object(o8142, car).
at(o8142, -175, 209, 0).
object(o8143, truck).
at(o8143, 399, 50, 0).
object(o8144, person).
at(o8144, 112, -353, 0).
object(o8145, tree).
at(o8145, -379, 355, 0).
object(o8146, van).
at(o8146, 348, -23, 0).
object(o8147, bench).
at(o8147, -114, 150, 0).
object(o8148, rock).
at(o8148, -126, 251, 0).
object(o8149, car).
at(o8149, -382, -98, 0).
object(o8150, truck).
at(o8150, 1, 245, 0).
object(o8151, person).
at(o8151, -311, -138, 0).
object(o8152, tree).
at(o8152, 88, -276, 0).
object(o8153, van).
at(o8153, 235, -309, 0).
object(o8154, bench).
at(o8154, -379, 290, 0).
object(o8155, rock).
at(o8155, -240, -325, 0).
object(o8156, car).
at(o8156, 294, -173, 0).
object(o8157, truck).
at(o8157, -400, 59, 0).
object(o8158, person).
at(o8158, -246, -121, 0).
object(o8159, tree).
at(o8159, 145, -365, 0).
object(o8160, van).
at(o8160, 399, -111, 0).
object(o8161, bench).
at(o8161, -369, 323, 0).
object(o8162, rock).
at(o8162, -7, -14, 0).
object(o8163, car).
at(o8163, 156, -44, 0).
object(o8164, truck).
at(o8164, 66, -359, 0).
object(o8165, person).
at(o8165, -291, -33, 0).
object(o8166, tree).
at(o8166, 102, 347, 0).
object(o8167, van).
at(o8167, -319, 151, 0).
object(o8168, bench).
at(o8168, 195, 363, 0).
object(o8169, rock).
at(o8169, -292, 322, 0).
object(o8170, car).
at(o8170, -230, 320, 0).
object(o8171, truck).
at(o8171, -365, -76, 0).
object(o8172, person).
at(o8172, 82, -304, 0).
object(o8173, tree).
at(o8173, 383, -246, 0).
object(o8174, van).
at(o8174, 370, 12, 0).
object(o8175, bench).
at(o8175, 71, -317, 0).
object(o8176, rock).
at(o8176, -389, -183, 0).
object(o8177, car).
at(o8177, -88, -263, 0).
object(o8178, truck).
at(o8178, 181, -163, 0).
object(o8179, person).
at(o8179, -12, 399, 0).
object(o8180, tree).
at(o8180, -183, -323, 0).
object(o8181, van).
at(o8181, -362, -219, 0).
object(o8182, bench).
at(o8182, 96, -281, 0).
object(o8183, rock).
at(o8183, 80, 155, 0).
object(o8184, car).
at(o8184, -55, -271, 0).
object(o8185, truck).
at(o8185, -285, 81, 0).
object(o8186, person).
at(o8186, -322, 54, 0).
object(o8187, tree).
at(o8187, 154, 368, 0).
object(o8188, van).
at(o8188, -16, -399, 0).
object(o8189, bench).
at(o8189, 140, -217, 0).
object(o8190, rock).
at(o8190, -31, -209, 0).
object(o8191, car).
at(o8191, -94, 306, 0).
object(o8192, truck).
at(o8192, 66, -108, 0).
object(o8193, person).
at(o8193, -15, 221, 0).
object(o8194, tree).
at(o8194, -332, -149, 0).
object(o8195, van).
at(o8195, -183, -239, 0).
object(o8196, bench).
at(o8196, 342, -134, 0).
object(o8197, rock).
at(o8197, -199, 211, 0).
object(o8198, car).
at(o8198, -298, 163, 0).
object(o8199, truck).
at(o8199, -371, 281, 0).
object(o8200, person).
at(o8200, -260, -381, 0).
object(o8201, tree).
at(o8201, -61, -98, 0).
object(o8202, van).
at(o8202, -47, -29, 0).
object(o8203, bench).
at(o8203, 274, 212, 0).
object(o8204, rock).
at(o8204, -223, -357, 0).
object(o8205, car).
at(o8205, -11, -301, 0).
object(o8206, truck).
at(o8206, 280, -130, 0).
object(o8207, person).
at(o8207, -162, 245, 0).
object(o8208, tree).
at(o8208, 186, -241, 0).
object(o8209, van).
at(o8209, 188, 132, 0).
object(o8210, bench).
at(o8210, 307, 7, 0).
object(o8211, rock).
at(o8211, 145, -41, 0).
object(o8212, car).
at(o8212, 362, 95, 0).
object(o8213, truck).
at(o8213, -239, -389, 0).
object(o8214, person).
at(o8214, 251, -284, 0).
object(o8215, tree).
at(o8215, -377, -264, 0).
object(o8216, van).
at(o8216, -151, -61, 0).
object(o8217, bench).
at(o8217, 398, 45, 0).
object(o8218, rock).
at(o8218, -392, -29, 0).
object(o8219, car).
at(o8219, -20, 343, 0).
object(o8220, truck).
at(o8220, 13, 284, 0).
object(o8221, person).
at(o8221, -66, 98, 0).
object(o8222, tree).
at(o8222, -378, -127, 0).
object(o8223, van).
at(o8223, 262, 34, 0).
object(o8224, bench).
at(o8224, -234, -115, 0).
object(o8225, rock).
at(o8225, 170, 86, 0).
object(o8226, car).
at(o8226, 230, 195, 0).
object(o8227, truck).
at(o8227, -360, -262, 0).
object(o8228, person).
at(o8228, 178, -205, 0).
object(o8229, tree).
at(o8229, 114, -147, 0).
object(o8230, van).
at(o8230, 169, 176, 0).
object(o8231, bench).
at(o8231, 281, 279, 0).
object(o8232, rock).
at(o8232, 296, 24, 0).
object(o8233, car).
at(o8233, -22, 155, 0).
object(o8234, truck).
at(o8234, 255, -397, 0).
object(o8235, person).
at(o8235, 198, -67, 0).
object(o8236, tree).
at(o8236, -173, -46, 0).
object(o8237, van).
at(o8237, 98, -329, 0).
object(o8238, bench).
at(o8238, -198, -354, 0).
object(o8239, rock).
at(o8239, -167, 378, 0).
object(o8240, car).
at(o8240, 51, 278, 0).
object(o8241, truck).
at(o8241, 37, -42, 0).
object(o8242, person).
at(o8242, -28, -327, 0).
object(o8243, tree).
at(o8243, 352, -8, 0).
object(o8244, van).
at(o8244, -209, 117, 0).
object(o8245, bench).
at(o8245, 43, 382, 0).
object(o8246, rock).
at(o8246, -222, 59, 0).
object(o8247, car).
at(o8247, 250, -291, 0).
object(o8248, truck).
at(o8248, -354, -7, 0).
object(o8249, person).
at(o8249, 206, -154, 0).
object(o8250, tree).
at(o8250, 333, -40, 0).
object(o8251, van).
at(o8251, 206, 233, 0).
object(o8252, bench).
at(o8252, 263, -350, 0).
object(o8253, rock).
at(o8253, 316, -68, 0).
object(o8254, car).
at(o8254, -308, -268, 0).
object(o8255, truck).
at(o8255, -358, 83, 0).
object(o8256, person).
at(o8256, -84, -196, 0).
object(o8257, tree).
at(o8257, 105, -304, 0).
object(o8258, van).
at(o8258, 62, 138, 0).
object(o8259, bench).
at(o8259, 187, 224, 0).
object(o8260, rock).
at(o8260, 226, -76, 0).
object(o8261, car).
at(o8261, -91, 20, 0).
object(o8262, truck).
at(o8262, 289, 184, 0).
object(o8263, person).
at(o8263, -124, 174, 0).
object(o8264, tree).
at(o8264, -396, 139, 0).
object(o8265, van).
at(o8265, 334, -201, 0).
object(o8266, bench).
at(o8266, 220, 279, 0).
object(o8267, rock).
at(o8267, 311, -100, 0).
object(o8268, car).
at(o8268, 291, -86, 0).
object(o8269, truck).
at(o8269, -119, 296, 0).
object(o8270, person).
at(o8270, -289, -116, 0).
object(o8271, tree).
at(o8271, 395, -121, 0).
object(o8272, van).
at(o8272, 100, -162, 0).
object(o8273, bench).
at(o8273, -361, 295, 0).
object(o8274, rock).
at(o8274, 21, 150, 0).
object(o8275, car).
at(o8275, 139, -113, 0).
object(o8276, truck).
at(o8276, -325, 346, 0).
object(o8277, person).
at(o8277, -183, 372, 0).
object(o8278, tree).
at(o8278, 66, -284, 0).
object(o8279, van).
at(o8279, -87, -322, 0).
object(o8280, bench).
at(o8280, -243, 222, 0).
object(o8281, rock).
at(o8281, -385, -353, 0).
object(o8282, car).
at(o8282, 105, -119, 0).
object(o8283, truck).
at(o8283, -234, -188, 0).
object(o8284, person).
at(o8284, -114, 167, 0).
object(o8285, tree).
at(o8285, -171, -230, 0).
object(o8286, van).
at(o8286, 195, 132, 0).
object(o8287, bench).
at(o8287, 56, -358, 0).
object(o8288, rock).
at(o8288, 259, -205, 0).
object(o8289, car).
at(o8289, 144, 60, 0).
object(o8290, truck).
at(o8290, 249, 344, 0).
object(o8291, person).
at(o8291, -58, -270, 0).
object(o8292, tree).
at(o8292, 83, 396, 0).
object(o8293, van).
at(o8293, -397, 231, 0).
object(o8294, bench).
at(o8294, -244, 382, 0).
object(o8295, rock).
at(o8295, -312, -209, 0).
object(o8296, car).
at(o8296, -47, 137, 0).
object(o8297, truck).
at(o8297, 42, -212, 0).
object(o8298, person).
at(o8298, 61, -34, 0).
object(o8299, tree).
at(o8299, 300, -117, 0).
object(o8300, van).
at(o8300, -196, -263, 0).
object(o8301, bench).
at(o8301, 238, 157, 0).
object(o8302, rock).
at(o8302, 79, 307, 0).
object(o8303, car).
at(o8303, -325, -347, 0).
object(o8304, truck).
at(o8304, -76, -138, 0).
object(o8305, person).
at(o8305, -225, -72, 0).
object(o8306, tree).
at(o8306, -81, 64, 0).
object(o8307, van).
at(o8307, 309, 117, 0).
object(o8308, bench).
at(o8308, -340, 81, 0).
object(o8309, rock).
at(o8309, -15, 292, 0).
object(o8310, car).
at(o8310, 35, -83, 0).
object(o8311, truck).
at(o8311, -87, -76, 0).
object(o8312, person).
at(o8312, 87, -240, 0).
object(o8313, tree).
at(o8313, 55, -233, 0).
object(o8314, van).
at(o8314, 328, -370, 0).
object(o8315, bench).
at(o8315, -362, 98, 0).
object(o8316, rock).
at(o8316, 58, -123, 0).
object(o8317, car).
at(o8317, 54, 373, 0).
object(o8318, truck).
at(o8318, 73, -318, 0).
object(o8319, person).
at(o8319, 337, -46, 0).
object(o8320, tree).
at(o8320, 269, -138, 0).
object(o8321, van).
at(o8321, -133, 392, 0).
object(o8322, bench).
at(o8322, 332, -278, 0).
object(o8323, rock).
at(o8323, 210, 28, 0).
object(o8324, car).
at(o8324, 25, -388, 0).
object(o8325, truck).
at(o8325, 224, -199, 0).
object(o8326, person).
at(o8326, 315, -279, 0).
object(o8327, tree).
at(o8327, 211, 94, 0).
object(o8328, van).
at(o8328, -323, 42, 0).
object(o8329, bench).
at(o8329, -368, -123, 0).
object(o8330, rock).
at(o8330, 2, -200, 0).
object(o8331, car).
at(o8331, 133, -195, 0).
object(o8332, truck).
at(o8332, -100, 98, 0).
object(o8333, person).
at(o8333, -195, 182, 0).
object(o8334, tree).
at(o8334, 7, 279, 0).
object(o8335, van).
at(o8335, -21, -1, 0).
object(o8336, bench).
at(o8336, -364, 219, 0).
object(o8337, rock).
at(o8337, 285, 111, 0).
object(o8338, car).
at(o8338, 154, -180, 0).
object(o8339, truck).
at(o8339, -63, 336, 0).
object(o8340, person).
at(o8340, 284, 141, 0).
object(o8341, tree).
at(o8341, -100, 119, 0).
object(o8342, van).
at(o8342, -341, -262, 0).
object(o8343, bench).
at(o8343, 376, -250, 0).
object(o8344, rock).
at(o8344, 9, 186, 0).
object(o8345, car).
at(o8345, 27, -20, 0).
object(o8346, truck).
at(o8346, -329, 76, 0).
object(o8347, person).
at(o8347, -69, 272, 0).
object(o8348, tree).
at(o8348, -353, 66, 0).
object(o8349, van).
at(o8349, -45, -337, 0).
object(o8350, bench).
at(o8350, -91, -103, 0).
object(o8351, rock).
at(o8351, -62, 316, 0).
object(o8352, car).
at(o8352, 60, -210, 0).
object(o8353, truck).
at(o8353, -154, -17, 0).
object(o8354, person).
at(o8354, 389, -339, 0).
object(o8355, tree).
at(o8355, -57, 221, 0).
object(o8356, van).
at(o8356, 159, -193, 0).
object(o8357, bench).
at(o8357, -31, -150, 0).
object(o8358, rock).
at(o8358, -302, 210, 0).
object(o8359, car).
at(o8359, 55, -137, 0).
object(o8360, truck).
at(o8360, 56, 95, 0).
object(o8361, person).
at(o8361, 362, 331, 0).
object(o8362, tree).
at(o8362, -340, 254, 0).
object(o8363, van).
at(o8363, 46, -153, 0).
object(o8364, bench).
at(o8364, -119, -348, 0).
object(o8365, rock).
at(o8365, -97, 357, 0).
object(o8366, car).
at(o8366, -312, -322, 0).
object(o8367, truck).
at(o8367, -276, 236, 0).
object(o8368, person).
at(o8368, 249, -261, 0).
object(o8369, tree).
at(o8369, -89, -213, 0).
object(o8370, van).
at(o8370, -191, 357, 0).
object(o8371, bench).
at(o8371, -19, 262, 0).
object(o8372, rock).
at(o8372, -108, -384, 0).
object(o8373, car).
at(o8373, -229, 243, 0).
object(o8374, truck).
at(o8374, 28, 137, 0).
object(o8375, person).
at(o8375, 53, -393, 0).
object(o8376, tree).
at(o8376, 366, -245, 0).
object(o8377, van).
at(o8377, -43, 115, 0).
object(o8378, bench).
at(o8378, -381, -218, 0).
object(o8379, rock).
at(o8379, -178, 267, 0).
object(o8380, car).
at(o8380, -357, -125, 0).
object(o8381, truck).
at(o8381, -118, -205, 0).
object(o8382, person).
at(o8382, -200, 66, 0).
object(o8383, tree).
at(o8383, -313, -5, 0).
object(o8384, van).
at(o8384, 400, 229, 0).
object(o8385, bench).
at(o8385, 179, -256, 0).
object(o8386, rock).
at(o8386, -47, 41, 0).
object(o8387, car).
at(o8387, -27, 26, 0).
object(o8388, truck).
at(o8388, 221, -115, 0).
object(o8389, person).
at(o8389, -321, -253, 0).
object(o8390, tree).
at(o8390, -297, -133, 0).
object(o8391, van).
at(o8391, 229, -388, 0).
object(o8392, bench).
at(o8392, -187, 177, 0).
object(o8393, rock).
at(o8393, 248, -334, 0).
object(o8394, car).
at(o8394, -258, 344, 0).
object(o8395, truck).
at(o8395, 178, -249, 0).
object(o8396, person).
at(o8396, 350, -67, 0).
object(o8397, tree).
at(o8397, -381, 311, 0).
object(o8398, van).
at(o8398, -157, 253, 0).
object(o8399, bench).
at(o8399, 233, 33, 0).
object(o8400, rock).
at(o8400, 297, 95, 0).
object(o8401, car).
at(o8401, -373, -22, 0).
object(o8402, truck).
at(o8402, -158, 43, 0).
object(o8403, person).
at(o8403, -322, -193, 0).
object(o8404, tree).
at(o8404, -263, -54, 0).
object(o8405, van).
at(o8405, 128, -117, 0).
object(o8406, bench).
at(o8406, 363, -385, 0).
object(o8407, rock).
at(o8407, 109, 2, 0).
object(o8408, car).
at(o8408, 290, -272, 0).
object(o8409, truck).
at(o8409, 216, 400, 0).
object(o8410, person).
at(o8410, 57, 388, 0).
object(o8411, tree).
at(o8411, 86, -197, 0).
object(o8412, van).
at(o8412, 57, 108, 0).
object(o8413, bench).
at(o8413, -146, -168, 0).
object(o8414, rock).
at(o8414, 119, -45, 0).
object(o8415, car).
at(o8415, -87, 399, 0).
object(o8416, truck).
at(o8416, 207, 196, 0).
object(o8417, person).
at(o8417, 247, 47, 0).
object(o8418, tree).
at(o8418, -115, -254, 0).
object(o8419, van).
at(o8419, -379, -152, 0).
object(o8420, bench).
at(o8420, 22, -314, 0).
object(o8421, rock).
at(o8421, 322, 254, 0).
object(o8422, car).
at(o8422, 266, 15, 0).
object(o8423, truck).
at(o8423, 172, -40, 0).
object(o8424, person).
at(o8424, -396, 291, 0).
object(o8425, tree).
at(o8425, 292, -192, 0).
object(o8426, van).
at(o8426, -309, 300, 0).
object(o8427, bench).
at(o8427, -360, 304, 0).
object(o8428, rock).
at(o8428, -284, -88, 0).
object(o8429, car).
at(o8429, 0, -45, 0).
object(o8430, truck).
at(o8430, -223, -176, 0).
object(o8431, person).
at(o8431, -353, -228, 0).
object(o8432, tree).
at(o8432, -316, 203, 0).
object(o8433, van).
at(o8433, -294, 343, 0).
object(o8434, bench).
at(o8434, 176, 291, 0).
object(o8435, rock).
at(o8435, -127, 349, 0).
object(o8436, car).
at(o8436, -19, -233, 0).
object(o8437, truck).
at(o8437, -248, -122, 0).
object(o8438, person).
at(o8438, 324, 89, 0).
object(o8439, tree).
at(o8439, -268, -10, 0).
object(o8440, van).
at(o8440, -61, -61, 0).
object(o8441, bench).
at(o8441, 184, 268, 0).
object(o8442, rock).
at(o8442, 160, -124, 0).
object(o8443, car).
at(o8443, 257, -217, 0).
object(o8444, truck).
at(o8444, 244, 30, 0).
object(o8445, person).
at(o8445, 26, -7, 0).
object(o8446, tree).
at(o8446, 79, -307, 0).
object(o8447, van).
at(o8447, 94, 114, 0).
object(o8448, bench).
at(o8448, -195, 187, 0).
object(o8449, rock).
at(o8449, -361, -1, 0).
object(o8450, car).
at(o8450, 268, -129, 0).
object(o8451, truck).
at(o8451, -115, -50, 0).
object(o8452, person).
at(o8452, 20, 266, 0).
object(o8453, tree).
at(o8453, 185, 310, 0).
object(o8454, van).
at(o8454, 140, 390, 0).
object(o8455, bench).
at(o8455, 23, -123, 0).
object(o8456, rock).
at(o8456, -271, 9, 0).
object(o8457, car).
at(o8457, 356, 28, 0).
object(o8458, truck).
at(o8458, -352, 83, 0).
object(o8459, person).
at(o8459, 336, -182, 0).
object(o8460, tree).
at(o8460, -229, 112, 0).
object(o8461, van).
at(o8461, 49, 59, 0).
object(o8462, bench).
at(o8462, 168, 164, 0).
object(o8463, rock).
at(o8463, 255, -159, 0).
object(o8464, car).
at(o8464, -398, -283, 0).
object(o8465, truck).
at(o8465, -378, 38, 0).
object(o8466, person).
at(o8466, -231, -118, 0).
object(o8467, tree).
at(o8467, 217, 239, 0).
object(o8468, van).
at(o8468, -16, 37, 0).
object(o8469, bench).
at(o8469, 182, -294, 0).
object(o8470, rock).
at(o8470, -193, 200, 0).
object(o8471, car).
at(o8471, 330, -192, 0).
object(o8472, truck).
at(o8472, 50, -55, 0).
object(o8473, person).
at(o8473, -18, 302, 0).
object(o8474, tree).
at(o8474, 235, 205, 0).
object(o8475, van).
at(o8475, -316, -344, 0).
object(o8476, bench).
at(o8476, -242, 104, 0).
object(o8477, rock).
at(o8477, 305, -40, 0).
object(o8478, car).
at(o8478, -389, -257, 0).
object(o8479, truck).
at(o8479, -323, 296, 0).
object(o8480, person).
at(o8480, 252, 383, 0).
object(o8481, tree).
at(o8481, 87, -6, 0).
object(o8482, van).
at(o8482, 55, -359, 0).
object(o8483, bench).
at(o8483, 135, -351, 0).
object(o8484, rock).
at(o8484, 166, -232, 0).
object(o8485, car).
at(o8485, 165, -98, 0).
object(o8486, truck).
at(o8486, -269, 95, 0).
object(o8487, person).
at(o8487, 372, 316, 0).
object(o8488, tree).
at(o8488, 366, 21, 0).
object(o8489, van).
at(o8489, -68, -250, 0).
object(o8490, bench).
at(o8490, -146, 103, 0).
object(o8491, rock).
at(o8491, 108, 168, 0).
object(o8492, car).
at(o8492, -277, 84, 0).
object(o8493, truck).
at(o8493, 169, 69, 0).
object(o8494, person).
at(o8494, -149, 51, 0).
object(o8495, tree).
at(o8495, -337, -206, 0).
object(o8496, van).
at(o8496, 361, 123, 0).
object(o8497, bench).
at(o8497, 274, -168, 0).
object(o8498, rock).
at(o8498, -197, -193, 0).
object(o8499, car).
at(o8499, 313, -61, 0).
object(o8500, truck).
at(o8500, -55, 86, 0).
object(o8501, person).
at(o8501, 329, -122, 0).
object(o8502, tree).
at(o8502, -282, 87, 0).
object(o8503, van).
at(o8503, -244, 306, 0).
object(o8504, bench).
at(o8504, -188, 53, 0).
object(o8505, rock).
at(o8505, -213, 220, 0).
object(o8506, car).
at(o8506, -365, -184, 0).
object(o8507, truck).
at(o8507, 238, -62, 0).
object(o8508, person).
at(o8508, -127, -49, 0).
object(o8509, tree).
at(o8509, -328, 29, 0).
object(o8510, van).
at(o8510, -72, 20, 0).
object(o8511, bench).
at(o8511, -113, 15, 0).
object(o8512, rock).
at(o8512, 157, 317, 0).
object(o8513, car).
at(o8513, -38, -376, 0).
object(o8514, truck).
at(o8514, -61, 251, 0).
object(o8515, person).
at(o8515, 216, 84, 0).
object(o8516, tree).
at(o8516, 202, -5, 0).
object(o8517, van).
at(o8517, -86, 30, 0).
object(o8518, bench).
at(o8518, -33, 196, 0).
object(o8519, rock).
at(o8519, -276, 398, 0).
object(o8520, car).
at(o8520, 102, -319, 0).
object(o8521, truck).
at(o8521, -214, 141, 0).
object(o8522, person).
at(o8522, 379, 96, 0).
object(o8523, tree).
at(o8523, -262, 107, 0).
object(o8524, van).
at(o8524, -319, 331, 0).
object(o8525, bench).
at(o8525, 369, -29, 0).
object(o8526, rock).
at(o8526, 203, 383, 0).
object(o8527, car).
at(o8527, -338, -181, 0).
object(o8528, truck).
at(o8528, -342, 23, 0).
object(o8529, person).
at(o8529, -216, 277, 0).
object(o8530, tree).
at(o8530, 288, 45, 0).
object(o8531, van).
at(o8531, 295, -201, 0).
object(o8532, bench).
at(o8532, 119, 144, 0).
object(o8533, rock).
at(o8533, -143, 384, 0).
object(o8534, car).
at(o8534, -156, -75, 0).
object(o8535, truck).
at(o8535, -106, -59, 0).
object(o8536, person).
at(o8536, -375, 216, 0).
object(o8537, tree).
at(o8537, -386, -150, 0).
object(o8538, van).
at(o8538, -324, 201, 0).
object(o8539, bench).
at(o8539, 28, -383, 0).
object(o8540, rock).
at(o8540, 107, 379, 0).
object(o8541, car).
at(o8541, 13, 265, 0).
object(o8542, truck).
at(o8542, -87, -242, 0).
object(o8543, person).
at(o8543, -225, -172, 0).
object(o8544, tree).
at(o8544, -345, -174, 0).
object(o8545, van).
at(o8545, -248, 13, 0).
object(o8546, bench).
at(o8546, -70, 181, 0).
object(o8547, rock).
at(o8547, -261, -343, 0).
object(o8548, car).
at(o8548, -153, 148, 0).
object(o8549, truck).
at(o8549, -323, -198, 0).
object(o8550, person).
at(o8550, -295, -196, 0).
object(o8551, tree).
at(o8551, 161, 286, 0).
object(o8552, van).
at(o8552, 286, 295, 0).
object(o8553, bench).
at(o8553, 152, 300, 0).
object(o8554, rock).
at(o8554, 185, -317, 0).
object(o8555, car).
at(o8555, 178, 163, 0).
object(o8556, truck).
at(o8556, 242, -253, 0).
object(o8557, person).
at(o8557, -136, 170, 0).
object(o8558, tree).
at(o8558, 155, -278, 0).
object(o8559, van).
at(o8559, -214, -265, 0).
object(o8560, bench).
at(o8560, -311, 305, 0).
object(o8561, rock).
at(o8561, 36, 295, 0).
object(o8562, car).
at(o8562, -144, -144, 0).
object(o8563, truck).
at(o8563, -256, -278, 0).
object(o8564, person).
at(o8564, 165, -365, 0).
object(o8565, tree).
at(o8565, 155, -244, 0).
object(o8566, van).
at(o8566, 208, -396, 0).
object(o8567, bench).
at(o8567, -90, 363, 0).
object(o8568, rock).
at(o8568, -234, 227, 0).
object(o8569, car).
at(o8569, 66, -148, 0).
object(o8570, truck).
at(o8570, -72, 132, 0).
object(o8571, person).
at(o8571, -358, -282, 0).
object(o8572, tree).
at(o8572, 278, -359, 0).
object(o8573, van).
at(o8573, -370, -84, 0).
object(o8574, bench).
at(o8574, -356, 397, 0).
object(o8575, rock).
at(o8575, -224, -281, 0).
object(o8576, car).
at(o8576, -103, -274, 0).
object(o8577, truck).
at(o8577, 188, -315, 0).
object(o8578, person).
at(o8578, -25, 27, 0).
object(o8579, tree).
at(o8579, 379, 285, 0).
object(o8580, van).
at(o8580, 280, 196, 0).
object(o8581, bench).
at(o8581, 285, -99, 0).
object(o8582, rock).
at(o8582, 315, 341, 0).
object(o8583, car).
at(o8583, 318, 192, 0).
object(o8584, truck).
at(o8584, -171, 30, 0).
object(o8585, person).
at(o8585, 6, 259, 0).
object(o8586, tree).
at(o8586, 145, 39, 0).
object(o8587, van).
at(o8587, -120, 131, 0).
object(o8588, bench).
at(o8588, -132, -160, 0).
object(o8589, rock).
at(o8589, -257, 91, 0).
object(o8590, car).
at(o8590, -365, -211, 0).
object(o8591, truck).
at(o8591, 205, 130, 0).
object(o8592, person).
at(o8592, -49, -297, 0).
object(o8593, tree).
at(o8593, -318, 232, 0).
object(o8594, van).
at(o8594, -108, -136, 0).
object(o8595, bench).
at(o8595, -95, 212, 0).
object(o8596, rock).
at(o8596, 97, -280, 0).
object(o8597, car).
at(o8597, 77, -162, 0).
object(o8598, truck).
at(o8598, 39, -55, 0).
object(o8599, person).
at(o8599, -263, -125, 0).
object(o8600, tree).
at(o8600, -134, -38, 0).
object(o8601, van).
at(o8601, 37, -327, 0).
object(o8602, bench).
at(o8602, 52, -262, 0).
object(o8603, rock).
at(o8603, 202, -206, 0).
object(o8604, car).
at(o8604, -121, -359, 0).
object(o8605, truck).
at(o8605, -206, -377, 0).
object(o8606, person).
at(o8606, 387, -324, 0).
object(o8607, tree).
at(o8607, 129, -255, 0).
object(o8608, van).
at(o8608, -153, 395, 0).
object(o8609, bench).
at(o8609, -27, -395, 0).
object(o8610, rock).
at(o8610, -144, -89, 0).
object(o8611, car).
at(o8611, 45, 362, 0).
object(o8612, truck).
at(o8612, -240, 395, 0).
object(o8613, person).
at(o8613, 94, -106, 0).
object(o8614, tree).
at(o8614, -378, -140, 0).
object(o8615, van).
at(o8615, -395, -326, 0).
object(o8616, bench).
at(o8616, 393, -119, 0).
object(o8617, rock).
at(o8617, 91, -57, 0).
object(o8618, car).
at(o8618, 234, 175, 0).
object(o8619, truck).
at(o8619, -59, 233, 0).
object(o8620, person).
at(o8620, -95, -346, 0).
object(o8621, tree).
at(o8621, -144, -136, 0).
object(o8622, van).
at(o8622, -46, 87, 0).
object(o8623, bench).
at(o8623, 225, -4, 0).
object(o8624, rock).
at(o8624, -325, 55, 0).
object(o8625, car).
at(o8625, 78, 186, 0).
object(o8626, truck).
at(o8626, 125, -18, 0).
object(o8627, person).
at(o8627, -164, -172, 0).
object(o8628, tree).
at(o8628, -22, -24, 0).
object(o8629, van).
at(o8629, 61, -257, 0).
object(o8630, bench).
at(o8630, -195, -98, 0).
object(o8631, rock).
at(o8631, -173, 277, 0).
object(o8632, car).
at(o8632, 214, -304, 0).
object(o8633, truck).
at(o8633, 146, 45, 0).
object(o8634, person).
at(o8634, 0, 362, 0).
object(o8635, tree).
at(o8635, 72, -324, 0).
object(o8636, van).
at(o8636, 294, -278, 0).
object(o8637, bench).
at(o8637, 392, -388, 0).
object(o8638, rock).
at(o8638, -336, 17, 0).
object(o8639, car).
at(o8639, 300, 22, 0).
object(o8640, truck).
at(o8640, -113, 367, 0).
object(o8641, person).
at(o8641, 388, -248, 0).
object(o8642, tree).
at(o8642, 216, -11, 0).
object(o8643, van).
at(o8643, -159, -193, 0).
object(o8644, bench).
at(o8644, 40, 352, 0).
object(o8645, rock).
at(o8645, -363, -359, 0).
object(o8646, car).
at(o8646, 210, 393, 0).
object(o8647, truck).
at(o8647, 221, -232, 0).
object(o8648, person).
at(o8648, 249, 93, 0).
object(o8649, tree).
at(o8649, 226, 392, 0).
object(o8650, van).
at(o8650, 381, 131, 0).
object(o8651, bench).
at(o8651, 314, 301, 0).
object(o8652, rock).
at(o8652, -109, 83, 0).
object(o8653, car).
at(o8653, 226, -121, 0).
object(o8654, truck).
at(o8654, 255, -303, 0).
object(o8655, person).
at(o8655, -308, -181, 0).
object(o8656, tree).
at(o8656, 74, -42, 0).
object(o8657, van).
at(o8657, 181, 352, 0).
object(o8658, bench).
at(o8658, 396, 311, 0).
object(o8659, rock).
at(o8659, 129, -47, 0).
object(o8660, car).
at(o8660, -18, -210, 0).
object(o8661, truck).
at(o8661, -315, 142, 0).
object(o8662, person).
at(o8662, 256, 2, 0).
object(o8663, tree).
at(o8663, -339, 251, 0).
object(o8664, van).
at(o8664, -357, -131, 0).
object(o8665, bench).
at(o8665, -162, -184, 0).
object(o8666, rock).
at(o8666, -23, -8, 0).
object(o8667, car).
at(o8667, 135, -172, 0).
object(o8668, truck).
at(o8668, -248, -4, 0).
object(o8669, person).
at(o8669, -167, 133, 0).
object(o8670, tree).
at(o8670, -55, 262, 0).
object(o8671, van).
at(o8671, 136, 122, 0).
object(o8672, bench).
at(o8672, 270, -291, 0).
object(o8673, rock).
at(o8673, 161, -399, 0).
object(o8674, car).
at(o8674, 364, 174, 0).
object(o8675, truck).
at(o8675, 77, 28, 0).
object(o8676, person).
at(o8676, -142, -301, 0).
object(o8677, tree).
at(o8677, 256, 124, 0).
object(o8678, van).
at(o8678, 338, -181, 0).
object(o8679, bench).
at(o8679, -381, 122, 0).
object(o8680, rock).
at(o8680, 4, -169, 0).
object(o8681, car).
at(o8681, 288, 105, 0).
object(o8682, truck).
at(o8682, 275, 183, 0).
object(o8683, person).
at(o8683, -10, 300, 0).
object(o8684, tree).
at(o8684, 107, -280, 0).
object(o8685, van).
at(o8685, 125, -183, 0).
object(o8686, bench).
at(o8686, -210, -242, 0).
object(o8687, rock).
at(o8687, -76, -378, 0).
object(o8688, car).
at(o8688, 149, -118, 0).
object(o8689, truck).
at(o8689, 65, 343, 0).
object(o8690, person).
at(o8690, 244, 285, 0).
object(o8691, tree).
at(o8691, -230, 242, 0).
object(o8692, van).
at(o8692, 28, -236, 0).
object(o8693, bench).
at(o8693, -298, -296, 0).
object(o8694, rock).
at(o8694, -367, 268, 0).
object(o8695, car).
at(o8695, -29, -85, 0).
object(o8696, truck).
at(o8696, 29, 59, 0).
object(o8697, person).
at(o8697, 399, 16, 0).
object(o8698, tree).
at(o8698, -236, -216, 0).
object(o8699, van).
at(o8699, 316, 280, 0).
object(o8700, bench).
at(o8700, 189, -53, 0).
object(o8701, rock).
at(o8701, 325, -348, 0).
object(o8702, car).
at(o8702, -167, 373, 0).
object(o8703, truck).
at(o8703, -77, -380, 0).
object(o8704, person).
at(o8704, 104, 65, 0).
object(o8705, tree).
at(o8705, -285, 177, 0).
object(o8706, van).
at(o8706, 180, -63, 0).
object(o8707, bench).
at(o8707, -338, 336, 0).
object(o8708, rock).
at(o8708, -73, 184, 0).
object(o8709, car).
at(o8709, -83, 34, 0).
object(o8710, truck).
at(o8710, -38, -215, 0).
object(o8711, person).
at(o8711, 306, -14, 0).
object(o8712, tree).
at(o8712, 61, 32, 0).
object(o8713, van).
at(o8713, 365, 67, 0).
object(o8714, bench).
at(o8714, -352, 349, 0).
object(o8715, rock).
at(o8715, -70, 64, 0).
object(o8716, car).
at(o8716, -120, 212, 0).
object(o8717, truck).
at(o8717, -328, 395, 0).
object(o8718, person).
at(o8718, 55, 211, 0).
object(o8719, tree).
at(o8719, 124, 191, 0).
object(o8720, van).
at(o8720, 381, 200, 0).
object(o8721, bench).
at(o8721, -223, 378, 0).
object(o8722, rock).
at(o8722, -150, 342, 0).
object(o8723, car).
at(o8723, -345, -194, 0).
object(o8724, truck).
at(o8724, -178, 265, 0).
object(o8725, person).
at(o8725, -91, -287, 0).
object(o8726, tree).
at(o8726, 191, -286, 0).
object(o8727, van).
at(o8727, 380, 58, 0).
object(o8728, bench).
at(o8728, -196, -31, 0).
object(o8729, rock).
at(o8729, -173, 47, 0).
object(o8730, car).
at(o8730, -333, -99, 0).
object(o8731, truck).
at(o8731, -311, -337, 0).
object(o8732, person).
at(o8732, -227, -109, 0).
object(o8733, tree).
at(o8733, 218, -185, 0).
object(o8734, van).
at(o8734, 194, 349, 0).
object(o8735, bench).
at(o8735, 313, 85, 0).
object(o8736, rock).
at(o8736, 14, 338, 0).
object(o8737, car).
at(o8737, 321, -219, 0).
object(o8738, truck).
at(o8738, -137, -236, 0).
object(o8739, person).
at(o8739, 397, -152, 0).
object(o8740, tree).
at(o8740, -146, -312, 0).
object(o8741, van).
at(o8741, 233, 386, 0).
object(o8742, bench).
at(o8742, -123, 378, 0).
object(o8743, rock).
at(o8743, 324, 264, 0).
object(o8744, car).
at(o8744, -189, 396, 0).
object(o8745, truck).
at(o8745, -345, -235, 0).
object(o8746, person).
at(o8746, -306, 93, 0).
object(o8747, tree).
at(o8747, 112, -76, 0).
object(o8748, van).
at(o8748, -290, -135, 0).
object(o8749, bench).
at(o8749, 34, 94, 0).
object(o8750, rock).
at(o8750, 126, -183, 0).
object(o8751, car).
at(o8751, 216, 275, 0).
object(o8752, truck).
at(o8752, 126, 200, 0).
object(o8753, person).
at(o8753, 57, 221, 0).
object(o8754, tree).
at(o8754, -135, 278, 0).
object(o8755, van).
at(o8755, -142, -315, 0).
object(o8756, bench).
at(o8756, -256, 130, 0).
object(o8757, rock).
at(o8757, 392, -233, 0).
object(o8758, car).
at(o8758, 385, 276, 0).
object(o8759, truck).
at(o8759, -89, 13, 0).
object(o8760, person).
at(o8760, 309, 296, 0).
object(o8761, tree).
at(o8761, -42, 359, 0).
object(o8762, van).
at(o8762, -29, 144, 0).
object(o8763, bench).
at(o8763, -134, 280, 0).
object(o8764, rock).
at(o8764, -274, 243, 0).
object(o8765, car).
at(o8765, -376, 345, 0).
object(o8766, truck).
at(o8766, 24, 4, 0).
object(o8767, person).
at(o8767, 16, -356, 0).
object(o8768, tree).
at(o8768, -52, 235, 0).
object(o8769, van).
at(o8769, 36, 277, 0).
object(o8770, bench).
at(o8770, -81, -313, 0).
object(o8771, rock).
at(o8771, 387, -119, 0).
object(o8772, car).
at(o8772, 95, -305, 0).
object(o8773, truck).
at(o8773, 345, -170, 0).
object(o8774, person).
at(o8774, -149, -247, 0).
object(o8775, tree).
at(o8775, -390, -236, 0).
object(o8776, van).
at(o8776, -121, -148, 0).
object(o8777, bench).
at(o8777, -12, -25, 0).
object(o8778, rock).
at(o8778, 126, 119, 0).
object(o8779, car).
at(o8779, -89, -354, 0).
object(o8780, truck).
at(o8780, 183, 385, 0).
object(o8781, person).
at(o8781, 278, 318, 0).
object(o8782, tree).
at(o8782, -8, 306, 0).
object(o8783, van).
at(o8783, -146, 111, 0).
object(o8784, bench).
at(o8784, -346, -32, 0).
object(o8785, rock).
at(o8785, 24, -163, 0).
object(o8786, car).
at(o8786, -17, -14, 0).
object(o8787, truck).
at(o8787, -55, -264, 0).
object(o8788, person).
at(o8788, -41, 183, 0).
object(o8789, tree).
at(o8789, -242, -85, 0).
object(o8790, van).
at(o8790, -178, 93, 0).
object(o8791, bench).
at(o8791, -118, -265, 0).
object(o8792, rock).
at(o8792, 150, -283, 0).
object(o8793, car).
at(o8793, -82, -188, 0).
object(o8794, truck).
at(o8794, 327, 24, 0).
object(o8795, person).
at(o8795, -305, -369, 0).
object(o8796, tree).
at(o8796, 245, -268, 0).
object(o8797, van).
at(o8797, -192, -369, 0).
object(o8798, bench).
at(o8798, -77, -372, 0).
object(o8799, rock).
at(o8799, 306, -319, 0).
object(o8800, car).
at(o8800, 63, 144, 0).
object(o8801, truck).
at(o8801, -268, -241, 0).
object(o8802, person).
at(o8802, 101, 143, 0).
object(o8803, tree).
at(o8803, -302, 180, 0).
object(o8804, van).
at(o8804, -25, -175, 0).
object(o8805, bench).
at(o8805, -328, -344, 0).
object(o8806, rock).
at(o8806, 340, -20, 0).
object(o8807, car).
at(o8807, 377, -226, 0).
object(o8808, truck).
at(o8808, 329, -279, 0).
object(o8809, person).
at(o8809, -306, 381, 0).
object(o8810, tree).
at(o8810, 134, 212, 0).
object(o8811, van).
at(o8811, 357, -122, 0).
object(o8812, bench).
at(o8812, 304, 225, 0).
object(o8813, rock).
at(o8813, 146, -217, 0).
object(o8814, car).
at(o8814, -212, -45, 0).
object(o8815, truck).
at(o8815, 392, -89, 0).
object(o8816, person).
at(o8816, -174, -188, 0).
object(o8817, tree).
at(o8817, 37, -333, 0).
object(o8818, van).
at(o8818, 391, 163, 0).
object(o8819, bench).
at(o8819, -123, -25, 0).
object(o8820, rock).
at(o8820, 345, 351, 0).
object(o8821, car).
at(o8821, 384, 245, 0).
object(o8822, truck).
at(o8822, -329, -355, 0).
object(o8823, person).
at(o8823, -370, -333, 0).
object(o8824, tree).
at(o8824, 188, 115, 0).
object(o8825, van).
at(o8825, -204, -247, 0).
object(o8826, bench).
at(o8826, -266, -36, 0).
object(o8827, rock).
at(o8827, -287, 371, 0).
object(o8828, car).
at(o8828, -375, -124, 0).
object(o8829, truck).
at(o8829, 301, 207, 0).
object(o8830, person).
at(o8830, -179, -378, 0).
object(o8831, tree).
at(o8831, 148, -168, 0).
object(o8832, van).
at(o8832, -356, -169, 0).
object(o8833, bench).
at(o8833, -248, 372, 0).
object(o8834, rock).
at(o8834, -3, 15, 0).
object(o8835, car).
at(o8835, -2, -110, 0).
object(o8836, truck).
at(o8836, 118, 317, 0).
object(o8837, person).
at(o8837, -306, -345, 0).
object(o8838, tree).
at(o8838, -179, 287, 0).
object(o8839, van).
at(o8839, -7, 242, 0).
object(o8840, bench).
at(o8840, -198, 1, 0).
object(o8841, rock).
at(o8841, -106, 161, 0).
object(o8842, car).
at(o8842, -82, 52, 0).
object(o8843, truck).
at(o8843, -374, 101, 0).
object(o8844, person).
at(o8844, 392, 100, 0).
object(o8845, tree).
at(o8845, -213, 80, 0).
object(o8846, van).
at(o8846, -215, 158, 0).
object(o8847, bench).
at(o8847, -345, 172, 0).
object(o8848, rock).
at(o8848, 132, -362, 0).
object(o8849, car).
at(o8849, 106, 183, 0).
object(o8850, truck).
at(o8850, 98, 260, 0).
object(o8851, person).
at(o8851, -36, 215, 0).
object(o8852, tree).
at(o8852, 223, -169, 0).
object(o8853, van).
at(o8853, 218, 132, 0).
object(o8854, bench).
at(o8854, 279, 306, 0).
object(o8855, rock).
at(o8855, 198, -25, 0).
object(o8856, car).
at(o8856, 114, -207, 0).
object(o8857, truck).
at(o8857, -47, 388, 0).
object(o8858, person).
at(o8858, 203, -271, 0).
object(o8859, tree).
at(o8859, 3, -400, 0).
object(o8860, van).
at(o8860, 309, 352, 0).
object(o8861, bench).
at(o8861, 246, -20, 0).
object(o8862, rock).
at(o8862, 210, 305, 0).
object(o8863, car).
at(o8863, 361, -44, 0).
object(o8864, truck).
at(o8864, -365, 323, 0).
object(o8865, person).
at(o8865, 348, 221, 0).
object(o8866, tree).
at(o8866, 352, -343, 0).
object(o8867, van).
at(o8867, -129, -185, 0).
object(o8868, bench).
at(o8868, -115, 395, 0).
object(o8869, rock).
at(o8869, -231, -38, 0).
object(o8870, car).
at(o8870, 182, 202, 0).
object(o8871, truck).
at(o8871, -262, 111, 0).
object(o8872, person).
at(o8872, 73, -288, 0).
object(o8873, tree).
at(o8873, -83, 68, 0).
object(o8874, van).
at(o8874, -380, 184, 0).
object(o8875, bench).
at(o8875, -237, 46, 0).
object(o8876, rock).
at(o8876, -74, -8, 0).
object(o8877, car).
at(o8877, -373, -389, 0).
object(o8878, truck).
at(o8878, -170, -86, 0).
object(o8879, person).
at(o8879, -105, -169, 0).
object(o8880, tree).
at(o8880, 68, -271, 0).
object(o8881, van).
at(o8881, 346, 245, 0).
object(o8882, bench).
at(o8882, -190, 348, 0).
object(o8883, rock).
at(o8883, 228, -53, 0).
object(o8884, car).
at(o8884, 59, -286, 0).
object(o8885, truck).
at(o8885, -198, -102, 0).
object(o8886, person).
at(o8886, 329, -169, 0).
object(o8887, tree).
at(o8887, 85, 397, 0).
object(o8888, van).
at(o8888, 219, 369, 0).
object(o8889, bench).
at(o8889, 400, -264, 0).
object(o8890, rock).
at(o8890, 313, 332, 0).
object(o8891, car).
at(o8891, -293, -54, 0).
object(o8892, truck).
at(o8892, -215, 167, 0).
object(o8893, person).
at(o8893, 363, -243, 0).
object(o8894, tree).
at(o8894, 368, -279, 0).
object(o8895, van).
at(o8895, -369, 300, 0).
object(o8896, bench).
at(o8896, -21, 212, 0).
object(o8897, rock).
at(o8897, -356, -325, 0).
object(o8898, car).
at(o8898, 125, 116, 0).
object(o8899, truck).
at(o8899, -154, 303, 0).
object(o8900, person).
at(o8900, -376, 239, 0).
object(o8901, tree).
at(o8901, 62, -37, 0).
object(o8902, van).
at(o8902, -379, -37, 0).
object(o8903, bench).
at(o8903, -118, 50, 0).
object(o8904, rock).
at(o8904, 227, -316, 0).
object(o8905, car).
at(o8905, -216, 305, 0).
object(o8906, truck).
at(o8906, -32, 400, 0).
object(o8907, person).
at(o8907, -291, -110, 0).
object(o8908, tree).
at(o8908, -299, -171, 0).
object(o8909, van).
at(o8909, -89, -123, 0).
object(o8910, bench).
at(o8910, 199, -168, 0).
object(o8911, rock).
at(o8911, -58, -246, 0).
object(o8912, car).
at(o8912, -19, -307, 0).
object(o8913, truck).
at(o8913, -390, -388, 0).
object(o8914, person).
at(o8914, 52, -43, 0).
object(o8915, tree).
at(o8915, -390, -381, 0).
object(o8916, van).
at(o8916, 44, 303, 0).
object(o8917, bench).
at(o8917, -17, 105, 0).
object(o8918, rock).
at(o8918, -25, 107, 0).
object(o8919, car).
at(o8919, -191, -322, 0).
object(o8920, truck).
at(o8920, 277, -272, 0).
object(o8921, person).
at(o8921, -295, -325, 0).
object(o8922, tree).
at(o8922, -353, -328, 0).
object(o8923, van).
at(o8923, -372, -205, 0).
object(o8924, bench).
at(o8924, -136, 94, 0).
object(o8925, rock).
at(o8925, 370, 52, 0).
object(o8926, car).
at(o8926, -357, -28, 0).
object(o8927, truck).
at(o8927, -109, -5, 0).
object(o8928, person).
at(o8928, 233, 66, 0).
object(o8929, tree).
at(o8929, -275, 215, 0).
object(o8930, van).
at(o8930, -246, -356, 0).
object(o8931, bench).
at(o8931, -1, -195, 0).
object(o8932, rock).
at(o8932, -119, 47, 0).
object(o8933, car).
at(o8933, 35, -334, 0).
object(o8934, truck).
at(o8934, -237, 152, 0).
object(o8935, person).
at(o8935, 44, -222, 0).
object(o8936, tree).
at(o8936, 369, -239, 0).
object(o8937, van).
at(o8937, 183, 20, 0).
object(o8938, bench).
at(o8938, 150, -141, 0).
object(o8939, rock).
at(o8939, 207, -73, 0).
object(o8940, car).
at(o8940, -311, 392, 0).
object(o8941, truck).
at(o8941, 106, -252, 0).
object(o8942, person).
at(o8942, 397, -100, 0).
object(o8943, tree).
at(o8943, 83, 97, 0).
object(o8944, van).
at(o8944, -52, -260, 0).
object(o8945, bench).
at(o8945, -292, -278, 0).
object(o8946, rock).
at(o8946, 247, 324, 0).
object(o8947, car).
at(o8947, 303, 218, 0).
object(o8948, truck).
at(o8948, -174, -341, 0).
object(o8949, person).
at(o8949, -95, -185, 0).
object(o8950, tree).
at(o8950, 358, 49, 0).
object(o8951, van).
at(o8951, 307, -251, 0).
object(o8952, bench).
at(o8952, -179, -175, 0).
object(o8953, rock).
at(o8953, -301, -298, 0).
object(o8954, car).
at(o8954, -116, 214, 0).
object(o8955, truck).
at(o8955, 312, 37, 0).
object(o8956, person).
at(o8956, 319, 138, 0).
object(o8957, tree).
at(o8957, 272, -283, 0).
object(o8958, van).
at(o8958, 168, -281, 0).
object(o8959, bench).
at(o8959, 53, 37, 0).
object(o8960, rock).
at(o8960, 2, -271, 0).
object(o8961, car).
at(o8961, -136, 385, 0).
object(o8962, truck).
at(o8962, -188, -183, 0).
object(o8963, person).
at(o8963, 194, -98, 0).
object(o8964, tree).
at(o8964, -190, 147, 0).
object(o8965, van).
at(o8965, 149, -218, 0).
object(o8966, bench).
at(o8966, 95, 124, 0).
object(o8967, rock).
at(o8967, -328, 214, 0).
object(o8968, car).
at(o8968, -220, 144, 0).
object(o8969, truck).
at(o8969, -364, 96, 0).
object(o8970, person).
at(o8970, 123, -199, 0).
object(o8971, tree).
at(o8971, -165, -236, 0).
object(o8972, van).
at(o8972, 101, -186, 0).
object(o8973, bench).
at(o8973, 287, 318, 0).
object(o8974, rock).
at(o8974, -77, -9, 0).
object(o8975, car).
at(o8975, 249, -15, 0).
object(o8976, truck).
at(o8976, -363, 163, 0).
object(o8977, person).
at(o8977, -28, -170, 0).
object(o8978, tree).
at(o8978, 282, 356, 0).
object(o8979, van).
at(o8979, 208, -9, 0).
object(o8980, bench).
at(o8980, -56, 329, 0).
object(o8981, rock).
at(o8981, -111, 340, 0).
object(o8982, car).
at(o8982, -288, 137, 0).
object(o8983, truck).
at(o8983, -390, 283, 0).
object(o8984, person).
at(o8984, -6, -167, 0).
object(o8985, tree).
at(o8985, 108, -226, 0).
object(o8986, van).
at(o8986, -305, 270, 0).
object(o8987, bench).
at(o8987, 224, 152, 0).
object(o8988, rock).
at(o8988, -155, -154, 0).
object(o8989, car).
at(o8989, -151, 396, 0).
object(o8990, truck).
at(o8990, -324, -262, 0).
object(o8991, person).
at(o8991, 247, -62, 0).
object(o8992, tree).
at(o8992, -344, -39, 0).
object(o8993, van).
at(o8993, -160, 78, 0).
object(o8994, bench).
at(o8994, -94, -66, 0).
object(o8995, rock).
at(o8995, 178, 394, 0).
object(o8996, car).
at(o8996, 151, 326, 0).
object(o8997, truck).
at(o8997, -346, -271, 0).
object(o8998, person).
at(o8998, -135, -159, 0).
object(o8999, tree).
at(o8999, 333, 40, 0).
object(o9000, van).
at(o9000, 343, -41, 0).
object(o9001, bench).
at(o9001, 19, 398, 0).
object(o9002, rock).
at(o9002, -98, -220, 0).
object(o9003, car).
at(o9003, 223, -75, 0).
object(o9004, truck).
at(o9004, -246, 356, 0).
object(o9005, person).
at(o9005, -242, 221, 0).
object(o9006, tree).
at(o9006, 95, 91, 0).
object(o9007, van).
at(o9007, 90, -20, 0).
object(o9008, bench).
at(o9008, -269, 215, 0).
object(o9009, rock).
at(o9009, -365, 259, 0).
object(o9010, car).
at(o9010, -356, 157, 0).
object(o9011, truck).
at(o9011, 362, -82, 0).
object(o9012, person).
at(o9012, -390, -286, 0).
object(o9013, tree).
at(o9013, 216, 18, 0).
object(o9014, van).
at(o9014, -353, -134, 0).
object(o9015, bench).
at(o9015, 341, 206, 0).
object(o9016, rock).
at(o9016, -195, -101, 0).
object(o9017, car).
at(o9017, -262, 204, 0).
object(o9018, truck).
at(o9018, 212, 64, 0).
object(o9019, person).
at(o9019, -4, -251, 0).
object(o9020, tree).
at(o9020, 42, -344, 0).
object(o9021, van).
at(o9021, 132, -96, 0).
object(o9022, bench).
at(o9022, 70, -129, 0).
object(o9023, rock).
at(o9023, -169, 369, 0).
object(o9024, car).
at(o9024, 170, 292, 0).
object(o9025, truck).
at(o9025, 336, 365, 0).
object(o9026, person).
at(o9026, -389, -11, 0).
object(o9027, tree).
at(o9027, 385, -215, 0).
object(o9028, van).
at(o9028, -284, -84, 0).
object(o9029, bench).
at(o9029, -396, -129, 0).
object(o9030, rock).
at(o9030, -252, 106, 0).
object(o9031, car).
at(o9031, 231, 170, 0).
object(o9032, truck).
at(o9032, -80, -168, 0).
object(o9033, person).
at(o9033, 131, 219, 0).
object(o9034, tree).
at(o9034, 368, -75, 0).
object(o9035, van).
at(o9035, 155, 344, 0).
object(o9036, bench).
at(o9036, -304, -283, 0).
object(o9037, rock).
at(o9037, 83, 139, 0).
object(o9038, car).
at(o9038, -235, -191, 0).
object(o9039, truck).
at(o9039, -185, 341, 0).
object(o9040, person).
at(o9040, -297, 310, 0).
object(o9041, tree).
at(o9041, -48, 199, 0).
object(o9042, van).
at(o9042, -16, 147, 0).
object(o9043, bench).
at(o9043, 309, 80, 0).
object(o9044, rock).
at(o9044, 33, -331, 0).
object(o9045, car).
at(o9045, -2, 289, 0).
object(o9046, truck).
at(o9046, 217, 40, 0).
object(o9047, person).
at(o9047, 71, 252, 0).
object(o9048, tree).
at(o9048, 356, -250, 0).
object(o9049, van).
at(o9049, 157, -300, 0).
object(o9050, bench).
at(o9050, -392, 40, 0).
object(o9051, rock).
at(o9051, -144, 221, 0).
object(o9052, car).
at(o9052, 129, -64, 0).
object(o9053, truck).
at(o9053, 94, 82, 0).
object(o9054, person).
at(o9054, -84, -293, 0).
object(o9055, tree).
at(o9055, 336, 238, 0).
object(o9056, van).
at(o9056, 141, -111, 0).
object(o9057, bench).
at(o9057, -324, 330, 0).
object(o9058, rock).
at(o9058, -378, 375, 0).
object(o9059, car).
at(o9059, -44, 138, 0).
object(o9060, truck).
at(o9060, -338, -207, 0).
object(o9061, person).
at(o9061, 6, -251, 0).
object(o9062, tree).
at(o9062, -200, 395, 0).
object(o9063, van).
at(o9063, -241, 371, 0).
object(o9064, bench).
at(o9064, -66, -375, 0).
object(o9065, rock).
at(o9065, -155, 266, 0).
object(o9066, car).
at(o9066, -329, 359, 0).
object(o9067, truck).
at(o9067, -102, 14, 0).
object(o9068, person).
at(o9068, 63, -353, 0).
object(o9069, tree).
at(o9069, 203, -335, 0).
object(o9070, van).
at(o9070, -89, -325, 0).
object(o9071, bench).
at(o9071, -112, 52, 0).
object(o9072, rock).
at(o9072, -25, -21, 0).
object(o9073, car).
at(o9073, -181, 204, 0).
object(o9074, truck).
at(o9074, -188, 172, 0).
object(o9075, person).
at(o9075, 259, 317, 0).
object(o9076, tree).
at(o9076, -174, -69, 0).
object(o9077, van).
at(o9077, 220, -66, 0).
object(o9078, bench).
at(o9078, -365, -152, 0).
object(o9079, rock).
at(o9079, -235, -24, 0).
object(o9080, car).
at(o9080, 291, -176, 0).
object(o9081, truck).
at(o9081, 29, 191, 0).
object(o9082, person).
at(o9082, 192, 72, 0).
object(o9083, tree).
at(o9083, 63, -379, 0).
object(o9084, van).
at(o9084, 56, 55, 0).
object(o9085, bench).
at(o9085, 213, 314, 0).
object(o9086, rock).
at(o9086, 128, -267, 0).
object(o9087, car).
at(o9087, 157, -202, 0).
object(o9088, truck).
at(o9088, -249, 277, 0).
object(o9089, person).
at(o9089, 230, -322, 0).
object(o9090, tree).
at(o9090, 170, -213, 0).
object(o9091, van).
at(o9091, -125, 282, 0).
object(o9092, bench).
at(o9092, 98, -91, 0).
object(o9093, rock).
at(o9093, 102, 288, 0).
object(o9094, car).
at(o9094, -69, 269, 0).
object(o9095, truck).
at(o9095, -321, -315, 0).
object(o9096, person).
at(o9096, 291, 146, 0).
object(o9097, tree).
at(o9097, -346, 218, 0).
object(o9098, van).
at(o9098, 38, 23, 0).
object(o9099, bench).
at(o9099, -373, 61, 0).
object(o9100, rock).
at(o9100, -187, -184, 0).
object(o9101, car).
at(o9101, 116, -1, 0).
object(o9102, truck).
at(o9102, 144, 55, 0).
object(o9103, person).
at(o9103, -226, -212, 0).
object(o9104, tree).
at(o9104, -74, 77, 0).
object(o9105, van).
at(o9105, -160, -132, 0).
object(o9106, bench).
at(o9106, -50, -140, 0).
object(o9107, rock).
at(o9107, -196, -237, 0).
object(o9108, car).
at(o9108, -121, -263, 0).
object(o9109, truck).
at(o9109, -325, 9, 0).
object(o9110, person).
at(o9110, 375, -114, 0).
object(o9111, tree).
at(o9111, 122, -41, 0).
object(o9112, van).
at(o9112, -306, -289, 0).
object(o9113, bench).
at(o9113, 201, 130, 0).
object(o9114, rock).
at(o9114, 109, 63, 0).
object(o9115, car).
at(o9115, 127, -319, 0).
object(o9116, truck).
at(o9116, -121, -298, 0).
object(o9117, person).
at(o9117, 284, 131, 0).
object(o9118, tree).
at(o9118, 334, 235, 0).
object(o9119, van).
at(o9119, -325, -380, 0).
object(o9120, bench).
at(o9120, 235, -178, 0).
object(o9121, rock).
at(o9121, -129, 55, 0).
object(o9122, car).
at(o9122, 221, -281, 0).
object(o9123, truck).
at(o9123, -289, 333, 0).
object(o9124, person).
at(o9124, -194, -222, 0).
object(o9125, tree).
at(o9125, -328, 158, 0).
object(o9126, van).
at(o9126, -393, 30, 0).
object(o9127, bench).
at(o9127, 27, -258, 0).
object(o9128, rock).
at(o9128, -217, -288, 0).
object(o9129, car).
at(o9129, 87, 114, 0).
object(o9130, truck).
at(o9130, -349, -27, 0).
object(o9131, person).
at(o9131, 41, 107, 0).
object(o9132, tree).
at(o9132, 13, -1, 0).
object(o9133, van).
at(o9133, 274, 141, 0).
object(o9134, bench).
at(o9134, -21, -291, 0).
object(o9135, rock).
at(o9135, -46, -49, 0).
object(o9136, car).
at(o9136, 252, 282, 0).
object(o9137, truck).
at(o9137, 142, 58, 0).
object(o9138, person).
at(o9138, -86, -81, 0).
object(o9139, tree).
at(o9139, -193, 190, 0).
object(o9140, van).
at(o9140, -271, 35, 0).
object(o9141, bench).
at(o9141, 108, -231, 0).
object(o9142, rock).
at(o9142, -38, -246, 0).
object(o9143, car).
at(o9143, 263, 75, 0).
object(o9144, truck).
at(o9144, -385, -41, 0).
object(o9145, person).
at(o9145, -380, -82, 0).
object(o9146, tree).
at(o9146, -243, 151, 0).
object(o9147, van).
at(o9147, -309, 178, 0).
object(o9148, bench).
at(o9148, 11, -60, 0).
object(o9149, rock).
at(o9149, -327, -67, 0).
object(o9150, car).
at(o9150, -7, -319, 0).
object(o9151, truck).
at(o9151, 143, -313, 0).
object(o9152, person).
at(o9152, -318, -94, 0).
object(o9153, tree).
at(o9153, -248, 270, 0).
object(o9154, van).
at(o9154, -13, 83, 0).
object(o9155, bench).
at(o9155, -295, 224, 0).
object(o9156, rock).
at(o9156, -34, -273, 0).
object(o9157, car).
at(o9157, -100, -40, 0).
object(o9158, truck).
at(o9158, -102, 32, 0).
object(o9159, person).
at(o9159, -49, 301, 0).
object(o9160, tree).
at(o9160, -10, -12, 0).
object(o9161, van).
at(o9161, 363, 146, 0).
object(o9162, bench).
at(o9162, -160, -354, 0).
object(o9163, rock).
at(o9163, 27, 97, 0).
object(o9164, car).
at(o9164, 106, -100, 0).
object(o9165, truck).
at(o9165, 17, -279, 0).
object(o9166, person).
at(o9166, 332, 183, 0).
object(o9167, tree).
at(o9167, 356, -43, 0).
object(o9168, van).
at(o9168, 226, 177, 0).
object(o9169, bench).
at(o9169, -245, -6, 0).
object(o9170, rock).
at(o9170, -335, 196, 0).
object(o9171, car).
at(o9171, -8, -50, 0).
object(o9172, truck).
at(o9172, 257, -359, 0).
object(o9173, person).
at(o9173, 247, 298, 0).
object(o9174, tree).
at(o9174, 334, -194, 0).
object(o9175, van).
at(o9175, -356, 226, 0).
object(o9176, bench).
at(o9176, -24, 227, 0).
object(o9177, rock).
at(o9177, -49, -259, 0).
object(o9178, car).
at(o9178, 69, -22, 0).
object(o9179, truck).
at(o9179, 6, -362, 0).
object(o9180, person).
at(o9180, -105, 301, 0).
object(o9181, tree).
at(o9181, 174, -114, 0).
object(o9182, van).
at(o9182, 66, 147, 0).
object(o9183, bench).
at(o9183, 113, -193, 0).
object(o9184, rock).
at(o9184, -58, -297, 0).
object(o9185, car).
at(o9185, -152, 179, 0).
object(o9186, truck).
at(o9186, 194, 93, 0).
object(o9187, person).
at(o9187, -265, 63, 0).
object(o9188, tree).
at(o9188, 273, -364, 0).
object(o9189, van).
at(o9189, 127, -113, 0).
object(o9190, bench).
at(o9190, 299, 325, 0).
object(o9191, rock).
at(o9191, 71, 43, 0).
object(o9192, car).
at(o9192, -25, -28, 0).
object(o9193, truck).
at(o9193, 388, -137, 0).
object(o9194, person).
at(o9194, 130, 221, 0).
object(o9195, tree).
at(o9195, 77, -264, 0).
object(o9196, van).
at(o9196, -292, 204, 0).
object(o9197, bench).
at(o9197, 0, 398, 0).
object(o9198, rock).
at(o9198, -242, -69, 0).
object(o9199, car).
at(o9199, -326, -158, 0).
object(o9200, truck).
at(o9200, 377, 127, 0).
object(o9201, person).
at(o9201, -316, 7, 0).
object(o9202, tree).
at(o9202, -240, -318, 0).
object(o9203, van).
at(o9203, 24, 32, 0).
object(o9204, bench).
at(o9204, -342, -313, 0).
object(o9205, rock).
at(o9205, 343, 293, 0).
object(o9206, car).
at(o9206, 277, -397, 0).
object(o9207, truck).
at(o9207, -81, -344, 0).
object(o9208, person).
at(o9208, -100, -281, 0).
object(o9209, tree).
at(o9209, -307, -385, 0).
object(o9210, van).
at(o9210, 321, 126, 0).
object(o9211, bench).
at(o9211, -68, 7, 0).
object(o9212, rock).
at(o9212, 21, 174, 0).
object(o9213, car).
at(o9213, 387, -60, 0).
object(o9214, truck).
at(o9214, -7, -340, 0).
object(o9215, person).
at(o9215, 156, 131, 0).
object(o9216, tree).
at(o9216, -342, 327, 0).
object(o9217, van).
at(o9217, -212, -263, 0).
object(o9218, bench).
at(o9218, -297, 84, 0).
object(o9219, rock).
at(o9219, 285, -273, 0).
object(o9220, car).
at(o9220, 135, -322, 0).
object(o9221, truck).
at(o9221, 99, 130, 0).
object(o9222, person).
at(o9222, 50, 25, 0).
object(o9223, tree).
at(o9223, -378, -69, 0).
object(o9224, van).
at(o9224, 223, -48, 0).
object(o9225, bench).
at(o9225, 101, 315, 0).
object(o9226, rock).
at(o9226, -250, 97, 0).
object(o9227, car).
at(o9227, 399, 257, 0).
object(o9228, truck).
at(o9228, -10, 389, 0).
object(o9229, person).
at(o9229, -180, 110, 0).
object(o9230, tree).
at(o9230, -287, -168, 0).
object(o9231, van).
at(o9231, 234, -339, 0).
object(o9232, bench).
at(o9232, -334, -79, 0).
object(o9233, rock).
at(o9233, -205, 262, 0).
object(o9234, car).
at(o9234, -369, 156, 0).
object(o9235, truck).
at(o9235, -170, -27, 0).
object(o9236, person).
at(o9236, 275, -357, 0).
object(o9237, tree).
at(o9237, 52, 287, 0).
object(o9238, van).
at(o9238, 371, -82, 0).
object(o9239, bench).
at(o9239, 307, -373, 0).
object(o9240, rock).
at(o9240, -374, -247, 0).
object(o9241, car).
at(o9241, 333, -262, 0).
object(o9242, truck).
at(o9242, -121, 361, 0).
object(o9243, person).
at(o9243, -136, -162, 0).
object(o9244, tree).
at(o9244, -83, -133, 0).
object(o9245, van).
at(o9245, 382, -248, 0).
object(o9246, bench).
at(o9246, 91, 194, 0).
object(o9247, rock).
at(o9247, -284, 23, 0).
object(o9248, car).
at(o9248, -13, 343, 0).
object(o9249, truck).
at(o9249, -66, 23, 0).
object(o9250, person).
at(o9250, -15, -46, 0).
object(o9251, tree).
at(o9251, -47, 45, 0).
object(o9252, van).
at(o9252, -369, 235, 0).
object(o9253, bench).
at(o9253, 230, 119, 0).
object(o9254, rock).
at(o9254, 184, -218, 0).
object(o9255, car).
at(o9255, 246, -141, 0).
object(o9256, truck).
at(o9256, -151, -326, 0).
object(o9257, person).
at(o9257, -42, -197, 0).
object(o9258, tree).
at(o9258, 305, -217, 0).
object(o9259, van).
at(o9259, -244, -262, 0).
object(o9260, bench).
at(o9260, -44, -334, 0).
object(o9261, rock).
at(o9261, 335, -208, 0).
object(o9262, car).
at(o9262, 144, 202, 0).
object(o9263, truck).
at(o9263, -95, 245, 0).
object(o9264, person).
at(o9264, -378, 94, 0).
object(o9265, tree).
at(o9265, 67, 294, 0).
object(o9266, van).
at(o9266, 302, 153, 0).
object(o9267, bench).
at(o9267, -51, 273, 0).
object(o9268, rock).
at(o9268, -348, 65, 0).
object(o9269, car).
at(o9269, -33, -145, 0).
object(o9270, truck).
at(o9270, -87, 113, 0).
object(o9271, person).
at(o9271, -204, 144, 0).
object(o9272, tree).
at(o9272, -344, 54, 0).
object(o9273, van).
at(o9273, 358, -223, 0).
object(o9274, bench).
at(o9274, 278, -14, 0).
object(o9275, rock).
at(o9275, 366, -9, 0).
object(o9276, car).
at(o9276, 239, -291, 0).
object(o9277, truck).
at(o9277, -234, -318, 0).
object(o9278, person).
at(o9278, -223, -194, 0).
object(o9279, tree).
at(o9279, 122, 71, 0).
object(o9280, van).
at(o9280, 214, -170, 0).
object(o9281, bench).
at(o9281, -193, 372, 0).
object(o9282, rock).
at(o9282, -386, -70, 0).
object(o9283, car).
at(o9283, -209, 197, 0).
object(o9284, truck).
at(o9284, -399, 397, 0).
object(o9285, person).
at(o9285, -41, -97, 0).
object(o9286, tree).
at(o9286, 323, -123, 0).
object(o9287, van).
at(o9287, 293, 282, 0).
object(o9288, bench).
at(o9288, -92, -44, 0).
object(o9289, rock).
at(o9289, 132, -398, 0).
object(o9290, car).
at(o9290, -351, -54, 0).
object(o9291, truck).
at(o9291, 301, 6, 0).
object(o9292, person).
at(o9292, 58, -72, 0).
object(o9293, tree).
at(o9293, -153, -63, 0).
object(o9294, van).
at(o9294, 183, -153, 0).
object(o9295, bench).
at(o9295, -2, -400, 0).
object(o9296, rock).
at(o9296, -250, -270, 0).
object(o9297, car).
at(o9297, 373, 125, 0).
object(o9298, truck).
at(o9298, 391, 61, 0).
object(o9299, person).
at(o9299, -339, -85, 0).
object(o9300, tree).
at(o9300, 103, -154, 0).
object(o9301, van).
at(o9301, 286, 199, 0).
object(o9302, bench).
at(o9302, -241, -261, 0).
object(o9303, rock).
at(o9303, 393, -353, 0).
object(o9304, car).
at(o9304, 123, -276, 0).
object(o9305, truck).
at(o9305, -194, 292, 0).
object(o9306, person).
at(o9306, 338, 257, 0).
object(o9307, tree).
at(o9307, 355, 239, 0).
object(o9308, van).
at(o9308, -400, 16, 0).
object(o9309, bench).
at(o9309, 69, -120, 0).
object(o9310, rock).
at(o9310, 271, -204, 0).
object(o9311, car).
at(o9311, -44, 108, 0).
object(o9312, truck).
at(o9312, 317, 212, 0).
object(o9313, person).
at(o9313, -15, -198, 0).
object(o9314, tree).
at(o9314, -119, 238, 0).
object(o9315, van).
at(o9315, -192, -312, 0).
object(o9316, bench).
at(o9316, -63, -342, 0).
object(o9317, rock).
at(o9317, 274, 315, 0).
object(o9318, car).
at(o9318, -200, -12, 0).
object(o9319, truck).
at(o9319, -60, -33, 0).
object(o9320, person).
at(o9320, -78, 27, 0).
object(o9321, tree).
at(o9321, 178, 320, 0).
object(o9322, van).
at(o9322, 97, -358, 0).
object(o9323, bench).
at(o9323, -90, -321, 0).
object(o9324, rock).
at(o9324, 150, -12, 0).
object(o9325, car).
at(o9325, -133, 144, 0).
object(o9326, truck).
at(o9326, -396, 296, 0).
object(o9327, person).
at(o9327, 189, 380, 0).
object(o9328, tree).
at(o9328, -65, -128, 0).
object(o9329, van).
at(o9329, -285, -230, 0).
object(o9330, bench).
at(o9330, 26, -225, 0).
object(o9331, rock).
at(o9331, -232, -77, 0).
object(o9332, car).
at(o9332, 348, -135, 0).
object(o9333, truck).
at(o9333, -5, -173, 0).
object(o9334, person).
at(o9334, -24, 55, 0).
object(o9335, tree).
at(o9335, -95, -217, 0).
object(o9336, van).
at(o9336, 180, -39, 0).
object(o9337, bench).
at(o9337, 167, 129, 0).
object(o9338, rock).
at(o9338, -122, 261, 0).
object(o9339, car).
at(o9339, -115, 277, 0).
object(o9340, truck).
at(o9340, 368, 305, 0).
object(o9341, person).
at(o9341, -41, 275, 0).
object(o9342, tree).
at(o9342, 89, 362, 0).
object(o9343, van).
at(o9343, 80, -151, 0).
object(o9344, bench).
at(o9344, -5, 200, 0).
object(o9345, rock).
at(o9345, 276, 104, 0).
object(o9346, car).
at(o9346, -216, 218, 0).
object(o9347, truck).
at(o9347, -216, 112, 0).
object(o9348, person).
at(o9348, -148, 154, 0).
object(o9349, tree).
at(o9349, -364, -227, 0).
object(o9350, van).
at(o9350, -361, 377, 0).
object(o9351, bench).
at(o9351, 391, 65, 0).
object(o9352, rock).
at(o9352, -123, 1, 0).
object(o9353, car).
at(o9353, 107, -149, 0).
object(o9354, truck).
at(o9354, 178, 292, 0).
object(o9355, person).
at(o9355, -67, 303, 0).
object(o9356, tree).
at(o9356, 67, -177, 0).
object(o9357, van).
at(o9357, 151, -253, 0).
object(o9358, bench).
at(o9358, 393, 49, 0).
object(o9359, rock).
at(o9359, -368, 114, 0).
object(o9360, car).
at(o9360, 243, -130, 0).
object(o9361, truck).
at(o9361, 168, 146, 0).
object(o9362, person).
at(o9362, -59, -55, 0).
object(o9363, tree).
at(o9363, -321, -63, 0).
object(o9364, van).
at(o9364, 122, 360, 0).
object(o9365, bench).
at(o9365, 299, -43, 0).
object(o9366, rock).
at(o9366, 377, -355, 0).
object(o9367, car).
at(o9367, 131, 188, 0).
object(o9368, truck).
at(o9368, -227, 198, 0).
object(o9369, person).
at(o9369, 48, -226, 0).
object(o9370, tree).
at(o9370, 377, 195, 0).
object(o9371, van).
at(o9371, 161, -66, 0).
object(o9372, bench).
at(o9372, 259, -175, 0).
object(o9373, rock).
at(o9373, 353, -321, 0).
object(o9374, car).
at(o9374, 393, 298, 0).
object(o9375, truck).
at(o9375, 7, 97, 0).
object(o9376, person).
at(o9376, 157, -72, 0).
object(o9377, tree).
at(o9377, -203, 212, 0).
object(o9378, van).
at(o9378, -304, -103, 0).
object(o9379, bench).
at(o9379, -75, -106, 0).
object(o9380, rock).
at(o9380, -329, -358, 0).
object(o9381, car).
at(o9381, 196, 340, 0).
object(o9382, truck).
at(o9382, -50, -113, 0).
object(o9383, person).
at(o9383, -271, -27, 0).
object(o9384, tree).
at(o9384, -400, 89, 0).
object(o9385, van).
at(o9385, -193, -91, 0).
object(o9386, bench).
at(o9386, 310, -350, 0).
object(o9387, rock).
at(o9387, 148, 85, 0).
object(o9388, car).
at(o9388, 111, -11, 0).
object(o9389, truck).
at(o9389, -124, 43, 0).
object(o9390, person).
at(o9390, -205, -339, 0).
object(o9391, tree).
at(o9391, -350, 56, 0).
object(o9392, van).
at(o9392, 325, 102, 0).
object(o9393, bench).
at(o9393, 24, 346, 0).
object(o9394, rock).
at(o9394, 41, -322, 0).
object(o9395, car).
at(o9395, 321, -394, 0).
object(o9396, truck).
at(o9396, 160, 168, 0).
object(o9397, person).
at(o9397, -393, -172, 0).
object(o9398, tree).
at(o9398, -95, 298, 0).
object(o9399, van).
at(o9399, -189, -301, 0).
object(o9400, bench).
at(o9400, -253, 285, 0).
object(o9401, rock).
at(o9401, -369, -150, 0).
object(o9402, car).
at(o9402, 79, 237, 0).
object(o9403, truck).
at(o9403, -38, 217, 0).
object(o9404, person).
at(o9404, -366, -27, 0).
object(o9405, tree).
at(o9405, 373, 388, 0).
object(o9406, van).
at(o9406, 208, 263, 0).
object(o9407, bench).
at(o9407, 312, 367, 0).
object(o9408, rock).
at(o9408, -314, -114, 0).
object(o9409, car).
at(o9409, -91, 182, 0).
object(o9410, truck).
at(o9410, -342, -374, 0).
object(o9411, person).
at(o9411, 185, -355, 0).
object(o9412, tree).
at(o9412, 196, -81, 0).
object(o9413, van).
at(o9413, -39, -92, 0).
object(o9414, bench).
at(o9414, 26, -367, 0).
object(o9415, rock).
at(o9415, -55, -200, 0).
object(o9416, car).
at(o9416, 93, -119, 0).
object(o9417, truck).
at(o9417, -117, 335, 0).
object(o9418, person).
at(o9418, -139, -375, 0).
object(o9419, tree).
at(o9419, 382, -132, 0).
object(o9420, van).
at(o9420, -29, -289, 0).
object(o9421, bench).
at(o9421, 355, -331, 0).
object(o9422, rock).
at(o9422, 158, 391, 0).
object(o9423, car).
at(o9423, -360, -222, 0).
object(o9424, truck).
at(o9424, 150, 184, 0).
object(o9425, person).
at(o9425, 86, -126, 0).
object(o9426, tree).
at(o9426, -158, 261, 0).
object(o9427, van).
at(o9427, 258, 7, 0).
object(o9428, bench).
at(o9428, -20, 213, 0).
object(o9429, rock).
at(o9429, 224, 221, 0).
object(o9430, car).
at(o9430, -80, -324, 0).
object(o9431, truck).
at(o9431, -181, -38, 0).
object(o9432, person).
at(o9432, 1, -73, 0).
object(o9433, tree).
at(o9433, -8, 183, 0).
object(o9434, van).
at(o9434, -194, 113, 0).
object(o9435, bench).
at(o9435, -131, -236, 0).
object(o9436, rock).
at(o9436, 137, -322, 0).
object(o9437, car).
at(o9437, 221, -243, 0).
object(o9438, truck).
at(o9438, -169, 96, 0).
object(o9439, person).
at(o9439, 109, -211, 0).
object(o9440, tree).
at(o9440, -202, 309, 0).
object(o9441, van).
at(o9441, 361, -49, 0).
object(o9442, bench).
at(o9442, -255, 42, 0).
object(o9443, rock).
at(o9443, 188, 354, 0).
object(o9444, car).
at(o9444, 396, 165, 0).
object(o9445, truck).
at(o9445, 15, 211, 0).
object(o9446, person).
at(o9446, -21, 18, 0).
object(o9447, tree).
at(o9447, -112, 215, 0).
object(o9448, van).
at(o9448, 124, -140, 0).
object(o9449, bench).
at(o9449, -177, -36, 0).
object(o9450, rock).
at(o9450, -240, -163, 0).
object(o9451, car).
at(o9451, 396, -247, 0).
object(o9452, truck).
at(o9452, 127, 195, 0).
object(o9453, person).
at(o9453, 328, 261, 0).
object(o9454, tree).
at(o9454, 220, -153, 0).
object(o9455, van).
at(o9455, 151, -376, 0).
object(o9456, bench).
at(o9456, 56, 327, 0).
object(o9457, rock).
at(o9457, 376, 209, 0).
object(o9458, car).
at(o9458, -320, -187, 0).
object(o9459, truck).
at(o9459, 85, 87, 0).
object(o9460, person).
at(o9460, 166, 20, 0).
object(o9461, tree).
at(o9461, 352, 16, 0).
object(o9462, van).
at(o9462, -141, 199, 0).
object(o9463, bench).
at(o9463, 188, -298, 0).
object(o9464, rock).
at(o9464, 26, -147, 0).
object(o9465, car).
at(o9465, 251, -27, 0).
object(o9466, truck).
at(o9466, -86, -91, 0).
object(o9467, person).
at(o9467, 384, 87, 0).
object(o9468, tree).
at(o9468, 376, -103, 0).
object(o9469, van).
at(o9469, 7, 175, 0).
object(o9470, bench).
at(o9470, -98, -3, 0).
object(o9471, rock).
at(o9471, -372, -48, 0).
object(o9472, car).
at(o9472, 248, 166, 0).
object(o9473, truck).
at(o9473, 172, 242, 0).
object(o9474, person).
at(o9474, 346, -278, 0).
object(o9475, tree).
at(o9475, 125, -44, 0).
object(o9476, van).
at(o9476, 270, -249, 0).
object(o9477, bench).
at(o9477, 275, -150, 0).
object(o9478, rock).
at(o9478, 377, -209, 0).
object(o9479, car).
at(o9479, 109, -389, 0).
object(o9480, truck).
at(o9480, 98, 213, 0).
object(o9481, person).
at(o9481, 192, 370, 0).
object(o9482, tree).
at(o9482, -184, 140, 0).
object(o9483, van).
at(o9483, 290, -39, 0).
object(o9484, bench).
at(o9484, 141, -100, 0).
object(o9485, rock).
at(o9485, -110, 11, 0).
object(o9486, car).
at(o9486, -245, 109, 0).
object(o9487, truck).
at(o9487, -129, 130, 0).
object(o9488, person).
at(o9488, 218, -57, 0).
object(o9489, tree).
at(o9489, -284, -107, 0).
object(o9490, van).
at(o9490, -234, 26, 0).
object(o9491, bench).
at(o9491, -360, 379, 0).
object(o9492, rock).
at(o9492, 336, -242, 0).
object(o9493, car).
at(o9493, 23, -149, 0).
object(o9494, truck).
at(o9494, 282, -119, 0).
object(o9495, person).
at(o9495, 384, 191, 0).
object(o9496, tree).
at(o9496, 24, 325, 0).
object(o9497, van).
at(o9497, -37, -133, 0).
object(o9498, bench).
at(o9498, 30, 29, 0).
object(o9499, rock).
at(o9499, 102, 129, 0).
object(o9500, car).
at(o9500, 77, 236, 0).
object(o9501, truck).
at(o9501, -139, -195, 0).
object(o9502, person).
at(o9502, 149, 42, 0).
object(o9503, tree).
at(o9503, -270, 394, 0).
object(o9504, van).
at(o9504, -339, 32, 0).
object(o9505, bench).
at(o9505, -323, 356, 0).
object(o9506, rock).
at(o9506, 193, 311, 0).
object(o9507, car).
at(o9507, 269, 212, 0).
object(o9508, truck).
at(o9508, -240, -329, 0).
object(o9509, person).
at(o9509, 42, -370, 0).
object(o9510, tree).
at(o9510, -374, -188, 0).
object(o9511, van).
at(o9511, 382, -5, 0).
object(o9512, bench).
at(o9512, 284, -263, 0).
object(o9513, rock).
at(o9513, -181, -400, 0).
object(o9514, car).
at(o9514, -282, 0, 0).
object(o9515, truck).
at(o9515, 322, 88, 0).
object(o9516, person).
at(o9516, -63, 80, 0).
object(o9517, tree).
at(o9517, -52, -389, 0).
object(o9518, van).
at(o9518, 62, 139, 0).
object(o9519, bench).
at(o9519, -20, 338, 0).
object(o9520, rock).
at(o9520, -184, 264, 0).
object(o9521, car).
at(o9521, 29, -340, 0).
object(o9522, truck).
at(o9522, 272, 305, 0).
object(o9523, person).
at(o9523, -378, 182, 0).
object(o9524, tree).
at(o9524, 82, -98, 0).
object(o9525, van).
at(o9525, -187, -353, 0).
object(o9526, bench).
at(o9526, -358, 324, 0).
object(o9527, rock).
at(o9527, -18, -37, 0).
object(o9528, car).
at(o9528, 225, -204, 0).
object(o9529, truck).
at(o9529, -51, -24, 0).
object(o9530, person).
at(o9530, 162, -376, 0).
object(o9531, tree).
at(o9531, 200, 305, 0).
object(o9532, van).
at(o9532, -138, 231, 0).
object(o9533, bench).
at(o9533, -66, 108, 0).
object(o9534, rock).
at(o9534, 32, 66, 0).
object(o9535, car).
at(o9535, -39, -4, 0).
object(o9536, truck).
at(o9536, 228, 77, 0).
object(o9537, person).
at(o9537, 183, -131, 0).
object(o9538, tree).
at(o9538, 332, 76, 0).
object(o9539, van).
at(o9539, -75, -167, 0).
object(o9540, bench).
at(o9540, 78, -236, 0).
object(o9541, rock).
at(o9541, 35, -32, 0).
object(o9542, car).
at(o9542, -393, 106, 0).
object(o9543, truck).
at(o9543, -302, 261, 0).
object(o9544, person).
at(o9544, 187, -46, 0).
object(o9545, tree).
at(o9545, -28, -289, 0).
object(o9546, van).
at(o9546, -36, -262, 0).
object(o9547, bench).
at(o9547, -180, -328, 0).
object(o9548, rock).
at(o9548, -377, -178, 0).
object(o9549, car).
at(o9549, -206, 106, 0).
object(o9550, truck).
at(o9550, -171, 252, 0).
object(o9551, person).
at(o9551, 366, -142, 0).
object(o9552, tree).
at(o9552, -9, 345, 0).
object(o9553, van).
at(o9553, 370, -198, 0).
object(o9554, bench).
at(o9554, 70, 197, 0).
object(o9555, rock).
at(o9555, -161, -33, 0).
object(o9556, car).
at(o9556, -103, 357, 0).
object(o9557, truck).
at(o9557, 39, -116, 0).
object(o9558, person).
at(o9558, 343, -29, 0).
object(o9559, tree).
at(o9559, -279, -358, 0).
object(o9560, van).
at(o9560, 80, 199, 0).
object(o9561, bench).
at(o9561, 395, 74, 0).
object(o9562, rock).
at(o9562, 102, -94, 0).
object(o9563, car).
at(o9563, -322, 251, 0).
object(o9564, truck).
at(o9564, -71, 197, 0).
object(o9565, person).
at(o9565, -132, -41, 0).
object(o9566, tree).
at(o9566, 246, 141, 0).
object(o9567, van).
at(o9567, -100, -236, 0).
object(o9568, bench).
at(o9568, -24, -148, 0).
object(o9569, rock).
at(o9569, 103, 285, 0).
object(o9570, car).
at(o9570, 383, -220, 0).
object(o9571, truck).
at(o9571, 184, 277, 0).
object(o9572, person).
at(o9572, -244, -286, 0).
object(o9573, tree).
at(o9573, 250, 80, 0).
object(o9574, van).
at(o9574, -236, -193, 0).
object(o9575, bench).
at(o9575, 324, -261, 0).
object(o9576, rock).
at(o9576, -392, 135, 0).
object(o9577, car).
at(o9577, 129, 347, 0).
object(o9578, truck).
at(o9578, 227, -182, 0).
object(o9579, person).
at(o9579, -353, -358, 0).
object(o9580, tree).
at(o9580, 38, 282, 0).
object(o9581, van).
at(o9581, 101, -340, 0).
object(o9582, bench).
at(o9582, -264, -142, 0).
object(o9583, rock).
at(o9583, -220, -56, 0).
object(o9584, car).
at(o9584, -337, -182, 0).
object(o9585, truck).
at(o9585, 166, 284, 0).
object(o9586, person).
at(o9586, -161, -267, 0).
object(o9587, tree).
at(o9587, 210, -382, 0).
object(o9588, van).
at(o9588, 123, -204, 0).
object(o9589, bench).
at(o9589, 236, 31, 0).
object(o9590, rock).
at(o9590, 74, 307, 0).
object(o9591, car).
at(o9591, -219, 264, 0).
object(o9592, truck).
at(o9592, 207, 6, 0).
object(o9593, person).
at(o9593, -251, 25, 0).
object(o9594, tree).
at(o9594, 242, 388, 0).
object(o9595, van).
at(o9595, -396, 287, 0).
object(o9596, bench).
at(o9596, 181, -357, 0).
object(o9597, rock).
at(o9597, 224, -232, 0).
object(o9598, car).
at(o9598, -159, -128, 0).
object(o9599, truck).
at(o9599, -161, -298, 0).
object(o9600, person).
at(o9600, -400, 229, 0).
object(o9601, tree).
at(o9601, -34, 248, 0).
object(o9602, van).
at(o9602, -248, -39, 0).
object(o9603, bench).
at(o9603, 277, -97, 0).
object(o9604, rock).
at(o9604, -194, 333, 0).
object(o9605, car).
at(o9605, 209, -26, 0).
object(o9606, truck).
at(o9606, 152, 216, 0).
object(o9607, person).
at(o9607, 313, -208, 0).
object(o9608, tree).
at(o9608, -168, 309, 0).
object(o9609, van).
at(o9609, 19, 26, 0).
object(o9610, bench).
at(o9610, -13, -365, 0).
object(o9611, rock).
at(o9611, -306, 82, 0).
object(o9612, car).
at(o9612, -340, 21, 0).
object(o9613, truck).
at(o9613, 293, 16, 0).
object(o9614, person).
at(o9614, -347, 167, 0).
object(o9615, tree).
at(o9615, 212, -221, 0).
object(o9616, van).
at(o9616, -360, 306, 0).
object(o9617, bench).
at(o9617, 231, -71, 0).
object(o9618, rock).
at(o9618, -107, 128, 0).
object(o9619, car).
at(o9619, -370, -80, 0).
object(o9620, truck).
at(o9620, -186, 297, 0).
object(o9621, person).
at(o9621, -311, -383, 0).
object(o9622, tree).
at(o9622, 153, -273, 0).
object(o9623, van).
at(o9623, -261, -378, 0).
object(o9624, bench).
at(o9624, 34, -273, 0).
object(o9625, rock).
at(o9625, -77, 321, 0).
object(o9626, car).
at(o9626, -188, 214, 0).
object(o9627, truck).
at(o9627, -157, -194, 0).
object(o9628, person).
at(o9628, 291, 40, 0).
object(o9629, tree).
at(o9629, 92, -63, 0).
object(o9630, van).
at(o9630, -130, 261, 0).
object(o9631, bench).
at(o9631, -241, -180, 0).
object(o9632, rock).
at(o9632, -47, -249, 0).
object(o9633, car).
at(o9633, 18, -174, 0).
object(o9634, truck).
at(o9634, -141, 139, 0).
object(o9635, person).
at(o9635, -157, -59, 0).
object(o9636, tree).
at(o9636, -353, 348, 0).
object(o9637, van).
at(o9637, 17, 221, 0).
object(o9638, bench).
at(o9638, -364, -202, 0).
object(o9639, rock).
at(o9639, 181, 26, 0).
object(o9640, car).
at(o9640, 340, -133, 0).
object(o9641, truck).
at(o9641, 194, -78, 0).
object(o9642, person).
at(o9642, 162, -34, 0).
object(o9643, tree).
at(o9643, -99, -182, 0).
object(o9644, van).
at(o9644, -160, 292, 0).
object(o9645, bench).
at(o9645, 157, -177, 0).
object(o9646, rock).
at(o9646, 196, -218, 0).
object(o9647, car).
at(o9647, -137, 38, 0).
object(o9648, truck).
at(o9648, -27, -200, 0).
object(o9649, person).
at(o9649, -62, 251, 0).
object(o9650, tree).
at(o9650, -237, -128, 0).
object(o9651, van).
at(o9651, -17, -96, 0).
object(o9652, bench).
at(o9652, 377, 356, 0).
object(o9653, rock).
at(o9653, -384, -339, 0).
object(o9654, car).
at(o9654, 248, 157, 0).
object(o9655, truck).
at(o9655, 220, 265, 0).
object(o9656, person).
at(o9656, -228, -142, 0).
object(o9657, tree).
at(o9657, -203, 78, 0).
object(o9658, van).
at(o9658, 338, 19, 0).
object(o9659, bench).
at(o9659, -191, 125, 0).
object(o9660, rock).
at(o9660, 365, -54, 0).
object(o9661, car).
at(o9661, -138, 220, 0).
object(o9662, truck).
at(o9662, 110, -47, 0).
object(o9663, person).
at(o9663, 205, -209, 0).
object(o9664, tree).
at(o9664, 321, -76, 0).
object(o9665, van).
at(o9665, 396, 207, 0).
object(o9666, bench).
at(o9666, -8, -88, 0).
object(o9667, rock).
at(o9667, 383, -233, 0).
object(o9668, car).
at(o9668, 329, 400, 0).
object(o9669, truck).
at(o9669, -273, -79, 0).
object(o9670, person).
at(o9670, 362, 114, 0).
object(o9671, tree).
at(o9671, -13, -255, 0).
object(o9672, van).
at(o9672, 110, 124, 0).
object(o9673, bench).
at(o9673, 189, 325, 0).
object(o9674, rock).
at(o9674, -228, 125, 0).
object(o9675, car).
at(o9675, 122, -126, 0).
object(o9676, truck).
at(o9676, 38, 200, 0).
object(o9677, person).
at(o9677, -144, 326, 0).
object(o9678, tree).
at(o9678, -388, -303, 0).
object(o9679, van).
at(o9679, -383, -193, 0).
object(o9680, bench).
at(o9680, -159, 69, 0).
object(o9681, rock).
at(o9681, -157, 278, 0).
object(o9682, car).
at(o9682, -366, -46, 0).
object(o9683, truck).
at(o9683, 318, 112, 0).
object(o9684, person).
at(o9684, 203, 302, 0).
object(o9685, tree).
at(o9685, 46, 7, 0).
object(o9686, van).
at(o9686, 157, -148, 0).
object(o9687, bench).
at(o9687, 232, -99, 0).
object(o9688, rock).
at(o9688, -150, 166, 0).
object(o9689, car).
at(o9689, -1, -314, 0).
object(o9690, truck).
at(o9690, 46, -355, 0).
object(o9691, person).
at(o9691, -40, 76, 0).
object(o9692, tree).
at(o9692, 269, 44, 0).
object(o9693, van).
at(o9693, -49, -86, 0).
object(o9694, bench).
at(o9694, -364, 56, 0).
object(o9695, rock).
at(o9695, -325, 264, 0).
object(o9696, car).
at(o9696, -310, -2, 0).
object(o9697, truck).
at(o9697, 360, -263, 0).
object(o9698, person).
at(o9698, 40, -302, 0).
object(o9699, tree).
at(o9699, 228, 373, 0).
object(o9700, van).
at(o9700, -274, 162, 0).
object(o9701, bench).
at(o9701, 139, 202, 0).
object(o9702, rock).
at(o9702, 133, 212, 0).
object(o9703, car).
at(o9703, 180, -40, 0).
object(o9704, truck).
at(o9704, 396, 48, 0).
object(o9705, person).
at(o9705, 141, 225, 0).
object(o9706, tree).
at(o9706, -244, 74, 0).
object(o9707, van).
at(o9707, 246, -193, 0).
object(o9708, bench).
at(o9708, -157, 97, 0).
object(o9709, rock).
at(o9709, 373, -292, 0).
object(o9710, car).
at(o9710, -318, 395, 0).
object(o9711, truck).
at(o9711, -251, 199, 0).
object(o9712, person).
at(o9712, -301, 104, 0).
object(o9713, tree).
at(o9713, 265, 80, 0).
object(o9714, van).
at(o9714, -76, -92, 0).
object(o9715, bench).
at(o9715, -203, 83, 0).
object(o9716, rock).
at(o9716, -101, 293, 0).
object(o9717, car).
at(o9717, 193, -398, 0).
object(o9718, truck).
at(o9718, 139, -369, 0).
object(o9719, person).
at(o9719, -35, -104, 0).
object(o9720, tree).
at(o9720, 36, -96, 0).
object(o9721, van).
at(o9721, -399, -226, 0).
object(o9722, bench).
at(o9722, -69, 99, 0).
object(o9723, rock).
at(o9723, 88, 39, 0).
object(o9724, car).
at(o9724, -386, -10, 0).
object(o9725, truck).
at(o9725, 151, 199, 0).
object(o9726, person).
at(o9726, 28, 65, 0).
object(o9727, tree).
at(o9727, -120, 400, 0).
object(o9728, van).
at(o9728, -112, -111, 0).
object(o9729, bench).
at(o9729, 375, 55, 0).
object(o9730, rock).
at(o9730, -10, 56, 0).
object(o9731, car).
at(o9731, 108, 337, 0).
object(o9732, truck).
at(o9732, -92, 361, 0).
object(o9733, person).
at(o9733, -198, -96, 0).
object(o9734, tree).
at(o9734, 238, -106, 0).
object(o9735, van).
at(o9735, -376, 103, 0).
object(o9736, bench).
at(o9736, -309, 376, 0).
object(o9737, rock).
at(o9737, -144, 111, 0).
object(o9738, car).
at(o9738, 40, 101, 0).
object(o9739, truck).
at(o9739, -309, 344, 0).
object(o9740, person).
at(o9740, 400, 335, 0).
object(o9741, tree).
at(o9741, -3, 67, 0).
object(o9742, van).
at(o9742, -177, -131, 0).
object(o9743, bench).
at(o9743, -118, 173, 0).
object(o9744, rock).
at(o9744, -343, 2, 0).
object(o9745, car).
at(o9745, -29, -384, 0).
object(o9746, truck).
at(o9746, -290, -18, 0).
object(o9747, person).
at(o9747, -319, 178, 0).
object(o9748, tree).
at(o9748, -102, -318, 0).
object(o9749, van).
at(o9749, -265, 275, 0).
object(o9750, bench).
at(o9750, -20, -293, 0).
object(o9751, rock).
at(o9751, 8, 173, 0).
object(o9752, car).
at(o9752, -316, -341, 0).
object(o9753, truck).
at(o9753, 376, 298, 0).
object(o9754, person).
at(o9754, 2, 161, 0).
object(o9755, tree).
at(o9755, 385, -188, 0).
object(o9756, van).
at(o9756, 220, -387, 0).
object(o9757, bench).
at(o9757, -198, 192, 0).
object(o9758, rock).
at(o9758, 188, 310, 0).
object(o9759, car).
at(o9759, -328, 294, 0).
object(o9760, truck).
at(o9760, -117, 154, 0).
object(o9761, person).
at(o9761, 235, -67, 0).
object(o9762, tree).
at(o9762, -183, -390, 0).
object(o9763, van).
at(o9763, -298, -394, 0).
object(o9764, bench).
at(o9764, 10, 98, 0).
object(o9765, rock).
at(o9765, 269, 76, 0).
object(o9766, car).
at(o9766, 168, -91, 0).
object(o9767, truck).
at(o9767, 141, -189, 0).
object(o9768, person).
at(o9768, -114, 182, 0).
object(o9769, tree).
at(o9769, 265, 74, 0).
object(o9770, van).
at(o9770, 41, 105, 0).
object(o9771, bench).
at(o9771, -319, -118, 0).
object(o9772, rock).
at(o9772, 357, -36, 0).
object(o9773, car).
at(o9773, -68, 270, 0).
object(o9774, truck).
at(o9774, -311, 395, 0).
object(o9775, person).
at(o9775, 395, 36, 0).
object(o9776, tree).
at(o9776, 314, -351, 0).
object(o9777, van).
at(o9777, 237, 89, 0).
object(o9778, bench).
at(o9778, 139, -379, 0).
object(o9779, rock).
at(o9779, -95, -146, 0).
object(o9780, car).
at(o9780, -366, -197, 0).
object(o9781, truck).
at(o9781, 289, -18, 0).
object(o9782, person).
at(o9782, 374, 81, 0).
object(o9783, tree).
at(o9783, -44, -233, 0).
object(o9784, van).
at(o9784, -158, -69, 0).
object(o9785, bench).
at(o9785, -56, 112, 0).
object(o9786, rock).
at(o9786, 349, -339, 0).
object(o9787, car).
at(o9787, 353, -71, 0).
object(o9788, truck).
at(o9788, 381, 352, 0).
object(o9789, person).
at(o9789, -51, -173, 0).
object(o9790, tree).
at(o9790, -195, 118, 0).
object(o9791, van).
at(o9791, 325, 113, 0).
object(o9792, bench).
at(o9792, 213, -174, 0).
object(o9793, rock).
at(o9793, -276, -335, 0).
object(o9794, car).
at(o9794, 68, -274, 0).
object(o9795, truck).
at(o9795, 127, 348, 0).
object(o9796, person).
at(o9796, -126, -262, 0).
object(o9797, tree).
at(o9797, -15, 115, 0).
object(o9798, van).
at(o9798, 349, -120, 0).
object(o9799, bench).
at(o9799, -297, -327, 0).
object(o9800, rock).
at(o9800, -48, 366, 0).
object(o9801, car).
at(o9801, 362, -72, 0).
object(o9802, truck).
at(o9802, 124, -153, 0).
object(o9803, person).
at(o9803, 228, 365, 0).
object(o9804, tree).
at(o9804, -270, 77, 0).
object(o9805, van).
at(o9805, -372, 159, 0).
object(o9806, bench).
at(o9806, -17, -374, 0).
object(o9807, rock).
at(o9807, 284, -162, 0).
object(o9808, car).
at(o9808, 247, -116, 0).
object(o9809, truck).
at(o9809, 369, -155, 0).
object(o9810, person).
at(o9810, -92, 241, 0).
object(o9811, tree).
at(o9811, -317, -169, 0).
object(o9812, van).
at(o9812, -226, 134, 0).
object(o9813, bench).
at(o9813, -325, -64, 0).
object(o9814, rock).
at(o9814, -359, -235, 0).
object(o9815, car).
at(o9815, -125, 374, 0).
object(o9816, truck).
at(o9816, 341, -164, 0).
object(o9817, person).
at(o9817, -37, -22, 0).
object(o9818, tree).
at(o9818, 243, -377, 0).
object(o9819, van).
at(o9819, -267, -215, 0).
object(o9820, bench).
at(o9820, -303, -89, 0).
object(o9821, rock).
at(o9821, 360, -88, 0).
object(o9822, car).
at(o9822, 216, 314, 0).
object(o9823, truck).
at(o9823, -335, 226, 0).
object(o9824, person).
at(o9824, -256, -350, 0).
object(o9825, tree).
at(o9825, 59, -79, 0).
object(o9826, van).
at(o9826, 51, 154, 0).
object(o9827, bench).
at(o9827, -313, -224, 0).
object(o9828, rock).
at(o9828, 21, 281, 0).
object(o9829, car).
at(o9829, 296, 308, 0).
object(o9830, truck).
at(o9830, 74, 375, 0).
object(o9831, person).
at(o9831, 19, 13, 0).
object(o9832, tree).
at(o9832, -182, 82, 0).
object(o9833, van).
at(o9833, -239, -171, 0).
object(o9834, bench).
at(o9834, 90, 254, 0).
object(o9835, rock).
at(o9835, 266, 303, 0).
object(o9836, car).
at(o9836, -267, -268, 0).
object(o9837, truck).
at(o9837, 343, 94, 0).
object(o9838, person).
at(o9838, 165, 80, 0).
object(o9839, tree).
at(o9839, 252, -57, 0).
object(o9840, van).
at(o9840, 120, 283, 0).
object(o9841, bench).
at(o9841, -379, 245, 0).
object(o9842, rock).
at(o9842, 79, -122, 0).
object(o9843, car).
at(o9843, -321, -350, 0).
object(o9844, truck).
at(o9844, -284, 164, 0).
object(o9845, person).
at(o9845, 40, 208, 0).
object(o9846, tree).
at(o9846, -21, -98, 0).
object(o9847, van).
at(o9847, 45, -289, 0).
object(o9848, bench).
at(o9848, 193, -288, 0).
object(o9849, rock).
at(o9849, -355, 123, 0).
object(o9850, car).
at(o9850, 71, -327, 0).
object(o9851, truck).
at(o9851, 104, -235, 0).
object(o9852, person).
at(o9852, 313, -358, 0).
object(o9853, tree).
at(o9853, -97, -84, 0).
object(o9854, van).
at(o9854, 209, -58, 0).
object(o9855, bench).
at(o9855, -391, -31, 0).
object(o9856, rock).
at(o9856, -269, -252, 0).
object(o9857, car).
at(o9857, 10, 14, 0).
object(o9858, truck).
at(o9858, 259, -384, 0).
object(o9859, person).
at(o9859, -286, -241, 0).
object(o9860, tree).
at(o9860, -77, -209, 0).
object(o9861, van).
at(o9861, -308, 332, 0).
object(o9862, bench).
at(o9862, 276, 40, 0).
object(o9863, rock).
at(o9863, -167, -183, 0).
object(o9864, car).
at(o9864, 202, -395, 0).
object(o9865, truck).
at(o9865, -178, 214, 0).
object(o9866, person).
at(o9866, -232, -114, 0).
object(o9867, tree).
at(o9867, 106, -374, 0).
object(o9868, van).
at(o9868, 189, 38, 0).
object(o9869, bench).
at(o9869, 332, 35, 0).
object(o9870, rock).
at(o9870, -373, -119, 0).
object(o9871, car).
at(o9871, 138, 80, 0).
object(o9872, truck).
at(o9872, 215, 78, 0).
object(o9873, person).
at(o9873, 200, -268, 0).
object(o9874, tree).
at(o9874, -18, 163, 0).
object(o9875, van).
at(o9875, 382, 160, 0).
object(o9876, bench).
at(o9876, 231, 135, 0).
object(o9877, rock).
at(o9877, -146, 50, 0).
object(o9878, car).
at(o9878, -322, -147, 0).
object(o9879, truck).
at(o9879, -200, -81, 0).
object(o9880, person).
at(o9880, 102, -394, 0).
object(o9881, tree).
at(o9881, -85, 135, 0).
object(o9882, van).
at(o9882, -394, -361, 0).
object(o9883, bench).
at(o9883, 9, 349, 0).
object(o9884, rock).
at(o9884, -190, -161, 0).
object(o9885, car).
at(o9885, 307, -298, 0).
object(o9886, truck).
at(o9886, 95, -198, 0).
object(o9887, person).
at(o9887, -324, -215, 0).
object(o9888, tree).
at(o9888, -391, 318, 0).
object(o9889, van).
at(o9889, 58, -380, 0).
object(o9890, bench).
at(o9890, 346, 256, 0).
object(o9891, rock).
at(o9891, 83, -23, 0).
object(o9892, car).
at(o9892, -163, 265, 0).
object(o9893, truck).
at(o9893, -137, -235, 0).
object(o9894, person).
at(o9894, -199, -29, 0).
object(o9895, tree).
at(o9895, -355, 238, 0).
object(o9896, van).
at(o9896, 1, -110, 0).
object(o9897, bench).
at(o9897, -272, -365, 0).
object(o9898, rock).
at(o9898, -45, -381, 0).
object(o9899, car).
at(o9899, 348, -56, 0).
object(o9900, truck).
at(o9900, 239, -314, 0).
object(o9901, person).
at(o9901, -71, 37, 0).
object(o9902, tree).
at(o9902, 114, -39, 0).
object(o9903, van).
at(o9903, -285, -299, 0).
object(o9904, bench).
at(o9904, -129, -382, 0).
object(o9905, rock).
at(o9905, 136, -255, 0).
object(o9906, car).
at(o9906, 99, 285, 0).
object(o9907, truck).
at(o9907, -399, 87, 0).
object(o9908, person).
at(o9908, 28, 19, 0).
object(o9909, tree).
at(o9909, -69, 59, 0).
object(o9910, van).
at(o9910, -205, 155, 0).
object(o9911, bench).
at(o9911, 146, 285, 0).
object(o9912, rock).
at(o9912, 266, 238, 0).
object(o9913, car).
at(o9913, 174, -22, 0).
object(o9914, truck).
at(o9914, -323, 53, 0).
object(o9915, person).
at(o9915, 258, -227, 0).
object(o9916, tree).
at(o9916, -79, 217, 0).
object(o9917, van).
at(o9917, 1, 292, 0).
object(o9918, bench).
at(o9918, -297, -255, 0).
object(o9919, rock).
at(o9919, 224, -147, 0).
object(o9920, car).
at(o9920, 144, -72, 0).
object(o9921, truck).
at(o9921, -162, -109, 0).
object(o9922, person).
at(o9922, -395, -129, 0).
object(o9923, tree).
at(o9923, -107, 144, 0).
object(o9924, van).
at(o9924, -351, 19, 0).
object(o9925, bench).
at(o9925, -299, 124, 0).
object(o9926, rock).
at(o9926, 80, 17, 0).
object(o9927, car).
at(o9927, 266, 111, 0).
object(o9928, truck).
at(o9928, 195, -353, 0).
object(o9929, person).
at(o9929, -13, 297, 0).
object(o9930, tree).
at(o9930, 47, 187, 0).
object(o9931, van).
at(o9931, -251, 122, 0).
object(o9932, bench).
at(o9932, -316, -57, 0).
object(o9933, rock).
at(o9933, 295, 19, 0).
object(o9934, car).
at(o9934, 113, 321, 0).
object(o9935, truck).
at(o9935, 322, 128, 0).
object(o9936, person).
at(o9936, -125, -22, 0).
object(o9937, tree).
at(o9937, 27, 120, 0).
object(o9938, van).
at(o9938, 297, 295, 0).
object(o9939, bench).
at(o9939, 278, 213, 0).
object(o9940, rock).
at(o9940, 346, 30, 0).
object(o9941, car).
at(o9941, -238, 205, 0).
object(o9942, truck).
at(o9942, 7, -181, 0).
object(o9943, person).
at(o9943, -42, 236, 0).
object(o9944, tree).
at(o9944, -180, 62, 0).
object(o9945, van).
at(o9945, -86, 322, 0).
object(o9946, bench).
at(o9946, 348, 321, 0).
object(o9947, rock).
at(o9947, -111, 326, 0).
object(o9948, car).
at(o9948, 55, -176, 0).
object(o9949, truck).
at(o9949, 333, -329, 0).
object(o9950, person).
at(o9950, -229, 205, 0).
object(o9951, tree).
at(o9951, -19, 211, 0).
object(o9952, van).
at(o9952, -348, -382, 0).
object(o9953, bench).
at(o9953, 136, 360, 0).
object(o9954, rock).
at(o9954, -50, 365, 0).
object(o9955, car).
at(o9955, 46, -186, 0).
object(o9956, truck).
at(o9956, 397, 310, 0).
object(o9957, person).
at(o9957, 197, -281, 0).
object(o9958, tree).
at(o9958, 232, 336, 0).
object(o9959, van).
at(o9959, -203, -40, 0).
object(o9960, bench).
at(o9960, 70, 385, 0).
object(o9961, rock).
at(o9961, -275, -211, 0).
object(o9962, car).
at(o9962, 365, 333, 0).
object(o9963, truck).
at(o9963, 348, 75, 0).
object(o9964, person).
at(o9964, -319, -340, 0).
object(o9965, tree).
at(o9965, 115, -23, 0).
object(o9966, van).
at(o9966, 165, -349, 0).
object(o9967, bench).
at(o9967, -320, -247, 0).
object(o9968, rock).
at(o9968, 263, 232, 0).
object(o9969, car).
at(o9969, 241, 387, 0).
object(o9970, truck).
at(o9970, 265, 158, 0).
object(o9971, person).
at(o9971, 157, -252, 0).
object(o9972, tree).
at(o9972, 198, -249, 0).
object(o9973, van).
at(o9973, 28, -128, 0).
object(o9974, bench).
at(o9974, -258, 286, 0).
object(o9975, rock).
at(o9975, -270, 295, 0).
object(o9976, car).
at(o9976, -348, -37, 0).
object(o9977, truck).
at(o9977, 130, -286, 0).
object(o9978, person).
at(o9978, -11, -183, 0).
object(o9979, tree).
at(o9979, 71, -272, 0).
object(o9980, van).
at(o9980, 98, -101, 0).
object(o9981, bench).
at(o9981, 251, -63, 0).
object(o9982, rock).
at(o9982, 385, 194, 0).
object(o9983, car).
at(o9983, -308, -215, 0).
object(o9984, truck).
at(o9984, -364, 218, 0).
object(o9985, person).
at(o9985, -83, -288, 0).
object(o9986, tree).
at(o9986, 195, 82, 0).
object(o9987, van).
at(o9987, -204, 274, 0).
object(o9988, bench).
at(o9988, -32, -192, 0).
object(o9989, rock).
at(o9989, -165, 90, 0).
object(o9990, car).
at(o9990, -226, -265, 0).
object(o9991, truck).
at(o9991, -386, 168, 0).
object(o9992, person).
at(o9992, 114, 198, 0).
object(o9993, tree).
at(o9993, 78, 113, 0).
object(o9994, van).
at(o9994, -300, 96, 0).
object(o9995, bench).
at(o9995, 282, 55, 0).
object(o9996, rock).
at(o9996, -197, 21, 0).
object(o9997, car).
at(o9997, -135, -215, 0).
object(o9998, truck).
at(o9998, -16, 12, 0).
object(o9999, person).
at(o9999, -21, 252, 0).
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
on(o100, bed100).
on(o105, bed105).
on(o110, bed110).
on(o115, bed115).
on(o120, bed120).
on(o125, bed125).
on(o130, bed130).
on(o135, bed135).
on(o140, bed140).
on(o145, bed145).
on(o150, bed150).
on(o155, bed155).
on(o160, bed160).
on(o165, bed165).
on(o170, bed170).
on(o175, bed175).
on(o180, bed180).
on(o185, bed185).
on(o190, bed190).
on(o195, bed195).
on(o200, bed200).
on(o205, bed205).
on(o210, bed210).
on(o215, bed215).
on(o220, bed220).
on(o225, bed225).
on(o230, bed230).
on(o235, bed235).
on(o240, bed240).
on(o245, bed245).
on(o250, bed250).
on(o255, bed255).
on(o260, bed260).
on(o265, bed265).
on(o270, bed270).
on(o275, bed275).
on(o280, bed280).
on(o285, bed285).
on(o290, bed290).
on(o295, bed295).
on(o300, bed300).
on(o305, bed305).
on(o310, bed310).
on(o315, bed315).
on(o320, bed320).
on(o325, bed325).
on(o330, bed330).
on(o335, bed335).
on(o340, bed340).
on(o345, bed345).
on(o350, bed350).
on(o355, bed355).
on(o360, bed360).
on(o365, bed365).
on(o370, bed370).
on(o375, bed375).
on(o380, bed380).
on(o385, bed385).
on(o390, bed390).
on(o395, bed395).
on(o400, bed400).
on(o405, bed405).
on(o410, bed410).
on(o415, bed415).
on(o420, bed420).
on(o425, bed425).
on(o430, bed430).
on(o435, bed435).
on(o440, bed440).
on(o445, bed445).
on(o450, bed450).
on(o455, bed455).
on(o460, bed460).
on(o465, bed465).
on(o470, bed470).
on(o475, bed475).
on(o480, bed480).
on(o485, bed485).
on(o490, bed490).
on(o495, bed495).
on(o500, bed500).
on(o505, bed505).
on(o510, bed510).
on(o515, bed515).
on(o520, bed520).
on(o525, bed525).
on(o530, bed530).
on(o535, bed535).
on(o540, bed540).
on(o545, bed545).
on(o550, bed550).
on(o555, bed555).
on(o560, bed560).
on(o565, bed565).
on(o570, bed570).
on(o575, bed575).
on(o580, bed580).
on(o585, bed585).
on(o590, bed590).
on(o595, bed595).
on(o600, bed600).
on(o605, bed605).
on(o610, bed610).
on(o615, bed615).
on(o620, bed620).
on(o625, bed625).
on(o630, bed630).
on(o635, bed635).
on(o640, bed640).
on(o645, bed645).
on(o650, bed650).
on(o655, bed655).
on(o660, bed660).
on(o665, bed665).
on(o670, bed670).
on(o675, bed675).
on(o680, bed680).
on(o685, bed685).
on(o690, bed690).
on(o695, bed695).
on(o700, bed700).
on(o705, bed705).
on(o710, bed710).
on(o715, bed715).
on(o720, bed720).
on(o725, bed725).
on(o730, bed730).
on(o735, bed735).
on(o740, bed740).
on(o745, bed745).
on(o750, bed750).
on(o755, bed755).
on(o760, bed760).
on(o765, bed765).
on(o770, bed770).
on(o775, bed775).
on(o780, bed780).
on(o785, bed785).
on(o790, bed790).
on(o795, bed795).
on(o800, bed800).
on(o805, bed805).
on(o810, bed810).
on(o815, bed815).
on(o820, bed820).
on(o825, bed825).
on(o830, bed830).
on(o835, bed835).
on(o840, bed840).
on(o845, bed845).
on(o850, bed850).
on(o855, bed855).
on(o860, bed860).
on(o865, bed865).
on(o870, bed870).
on(o875, bed875).
on(o880, bed880).
on(o885, bed885).
on(o890, bed890).
on(o895, bed895).
on(o900, bed900).
on(o905, bed905).
on(o910, bed910).
on(o915, bed915).
on(o920, bed920).
on(o925, bed925).
on(o930, bed930).
on(o935, bed935).
on(o940, bed940).
on(o945, bed945).
on(o950, bed950).
on(o955, bed955).
on(o960, bed960).
on(o965, bed965).
on(o970, bed970).
on(o975, bed975).
on(o980, bed980).
on(o985, bed985).
on(o990, bed990).
on(o995, bed995).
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

