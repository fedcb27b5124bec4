% Spraying, partial observation: at bed1's approach point, but bed1's surroundings have never
% been in view in full (someone or something hides part of them). Nobody is assumed away:
% bed1 is not sprayable; the drone holds and looks.
% expect: hover(3)
drone(drone).
airborne.
hands_free.
at_waypoint(bed1_ap).
param(person_radius_dm, 50).
param(belief_max_age_ds, 300).
now(250).
waypoint(bed1_ap, approach).
serves(bed1_ap, bed1).
object(bed1, bed).
?- choose_action(A, drone, spray_beds([bed1])).
