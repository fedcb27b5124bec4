% Spraying: at bed1's approach point after spraying it; bed2 is next and clear now.
% expect: move_to(bed2_ap)
drone(drone).
airborne.
hands_free.
at_waypoint(bed1_ap).
sprayed(bed1).
waypoint(bed1_ap, approach).
serves(bed1_ap, bed1).
waypoint(bed2_ap, approach).
serves(bed2_ap, bed2).
object(bed1, bed).
object(bed2, bed).
now(300).
param(belief_max_age_ds, 300).
surroundings_seen(bed1, 300).
surroundings_seen(bed2, 300).
segment(drone, bed2_ap, 100).
clear(drone, bed2_ap).
% routes: the planner's A* over the legs (route_hop/3, no_route/1)
route_hop(bed2_ap, bed2_ap, 100).
?- choose_action(A, drone, spray_beds([bed1, bed2])).
