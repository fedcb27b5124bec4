% Spraying, partial observation: bed1's surroundings were last seen in full 60 s ago, longer
% than belief_max_age_ds allows; the view is too old to assume nobody is near, so no spray.
% expect: hover(3)
drone(drone).
airborne.
hands_free.
at_waypoint(bed1_ap).
param(person_radius_dm, 50).
param(belief_max_age_ds, 300).
now(900).
surroundings_seen(bed1, 300).
waypoint(bed1_ap, approach).
serves(bed1_ap, bed1).
object(bed1, bed).
?- choose_action(A, drone, spray_beds([bed1])).
