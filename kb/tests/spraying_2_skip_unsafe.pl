% Spraying: bed1 is sprayed; bed2 has a rock on it and the gardener stands near bed3, so no
% bed may be sprayed: both were reported skipped, and even at bed3's approach point the drone
% does not spray, it flies home.
% expect: move_to(w_garden)
drone(drone).
airborne.
hands_free.
at_waypoint(bed3_ap).
sprayed(bed1).
reported(skipped(bed2, obstructed(rock_bed))).
reported(skipped(bed3, person_near(gardener))).
param(person_radius_dm, 50).
waypoint(pad, pad).
waypoint(w_garden, transit).
waypoint(bed1_ap, approach).
serves(bed1_ap, bed1).
waypoint(bed2_ap, approach).
serves(bed2_ap, bed2).
waypoint(bed3_ap, approach).
serves(bed3_ap, bed3).
object(bed1, bed).
object(bed2, bed).
object(bed3, bed).
object(rock_bed, debris).
object(gardener, person).
on_bed(rock_bed, bed2).
person_within(bed3, gardener, 25).
believed_on_bed(rock_bed, bed2, 200).
believed_person_within(bed3, gardener, 25, 200).
now(200).
param(belief_max_age_ds, 300).
surroundings_seen(bed1, 200).
segment(drone, pad, 760).
blocked(drone, pad, library).
segment(drone, w_garden, 230).
clear(drone, w_garden).
segment(w_garden, pad, 560).
segment(pad, w_garden, 560).
blocked(w_garden, pad, library).
blocked(pad, w_garden, library).
waypoint(w_n, transit).
segment(w_garden, w_n, 250).
segment(w_n, w_garden, 250).
clear(w_garden, w_n).
clear(w_n, w_garden).
segment(w_n, pad, 500).
segment(pad, w_n, 500).
clear(w_n, pad).
clear(pad, w_n).
% routes: the planner's A* over the legs (route_hop/3, no_route/1)
route_hop(pad, w_garden, 980).
?- choose_action(A, drone, spray_beds([bed1, bed2, bed3])).
