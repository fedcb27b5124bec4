% Debris: b1 is reported; b2 is next, and its first viewpoint is directly reachable.
% expect: move_to(b2_n)
drone(drone).
airborne.
hands_free.
at_waypoint(b1_e).
photo(b1, 1, damaged_building, 90).
photo_at(b1, 1, b1_n).
photo_at(b1, 2, b1_e).
reported(damaged(b1)).
param(photo_threshold, 80).
waypoint(b1_n, viewpoint).
serves(b1_n, b1).
waypoint(b1_e, viewpoint).
serves(b1_e, b1).
waypoint(b2_n, viewpoint).
serves(b2_n, b2).
waypoint(b2_s, viewpoint).
serves(b2_s, b2).
object(b1, building).
object(b2, building).
object(rock1, debris).
on_roof(rock1, b1).
believed_on_roof(rock1, b1, 400).
segment(drone, b2_n, 400).
clear(drone, b2_n).
segment(drone, b2_s, 600).
clear(drone, b2_s).
% routes: the planner's A* over the legs (route_hop/3, no_route/1)
route_hop(b2_n, b2_n, 400).
route_hop(b2_s, b2_s, 600).
?- choose_action(A, drone, check_debris([b1, b2])).
