% Debris, partial observation: nothing seen on b2 from the two sides photographed so far; a
% third side is pending, so no verdict yet (safe is assumed only after the whole circle).
% expect: move_to(b2_w)
drone(drone).
airborne.
hands_free.
at_waypoint(b2_s).
photo(b2, 1, intact_building, 93).
photo_at(b2, 1, b2_n).
photo(b2, 2, intact_building, 90).
photo_at(b2, 2, b2_s).
param(photo_threshold, 80).
waypoint(b2_n, viewpoint).
serves(b2_n, b2).
waypoint(b2_s, viewpoint).
serves(b2_s, b2).
waypoint(b2_w, viewpoint).
serves(b2_w, b2).
object(b2, building).
segment(drone, b2_w, 200).
clear(drone, b2_w).
% routes: the planner's A* over the legs (route_hop/3, no_route/1)
route_hop(b2_w, b2_w, 200).
?- choose_action(A, drone, check_debris([b2])).
