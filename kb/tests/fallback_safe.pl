% Fallback: inspecting an object with no standoff and no photo yet, nothing is suggested;
% a photo would be legal (in camera range), but the fallback only takes safe actions: home.
% expect: move_to(pad)
drone(drone).
airborne.
hands_free.
drone_at(300, 0, 100).
waypoint(pad, pad).
serves(pad, helipad).
object(obj9, unknown).
distance(obj9, 100).
position(obj9, 350, 0, 5).
top(obj9, 10).
param(photo_threshold, 80).
param(camera_range_dm, 1500).
segment(drone, pad, 300).
clear(drone, pad).
% routes: the planner's A* over the legs (route_hop/3, no_route/1)
route_hop(pad, pad, 300).
?- choose_action(A, drone, inspect(obj9)).
