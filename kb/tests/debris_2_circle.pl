% Debris: b1 photographed from its north side; the next side is east.
% expect: move_to(b1_e)
drone(drone).
airborne.
hands_free.
at_waypoint(b1_n).
photo(b1, 1, damaged_building, 90).
photo_at(b1, 1, b1_n).
param(photo_threshold, 80).
param(camera_range_dm, 1500).
waypoint(b1_n, viewpoint).
serves(b1_n, b1).
side(b1_n, n).
waypoint(b1_e, viewpoint).
serves(b1_e, b1).
side(b1_e, e).
waypoint(b1_s, viewpoint).
serves(b1_s, b1).
side(b1_s, s).
object(b1, building).
segment(drone, b1_e, 198).
clear(drone, b1_e).
segment(drone, b1_s, 280).
blocked(drone, b1_s, b1).
% routes: the planner's A* over the legs (route_hop/3, no_route/1)
route_hop(b1_e, b1_e, 198).
?- choose_action(A, drone, check_debris([b1, b2])).
