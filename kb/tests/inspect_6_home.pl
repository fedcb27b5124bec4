% Inspection: reported; go home (directly, the line is clear).
% expect: move_to(pad)
drone(drone).
airborne.
hands_free.
at_waypoint(obj1_near).
photo(obj1, 1, suitcase, 91).
photo_at(obj1, 1, obj1_near).
reported(class(obj1, suitcase)).
param(photo_threshold, 80).
waypoint(pad, pad).
waypoint(obj1_near, standoff_near).
serves(obj1_near, obj1).
segment(drone, pad, 860).
clear(drone, pad).
% routes: the planner's A* over the legs (route_hop/3, no_route/1)
route_hop(pad, pad, 860).
?- choose_action(A, drone, inspect(obj1)).
