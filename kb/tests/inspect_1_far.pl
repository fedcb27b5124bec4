% Inspection: airborne at the pad; nothing photographed yet. The far standoff is hidden
% behind the tower, so the first hop is w_e.
% expect: move_to(w_e)
drone(drone).
airborne.
hands_free.
at_waypoint(pad).
param(photo_threshold, 80).
param(camera_range_dm, 1500).
waypoint(pad, pad).
waypoint(w_e, transit).
waypoint(obj1_far, standoff_far).
serves(obj1_far, obj1).
waypoint(obj1_near, standoff_near).
serves(obj1_near, obj1).
object(obj1, unknown).
segment(drone, obj1_far, 695).
blocked(drone, obj1_far, tower).
segment(drone, w_e, 500).
clear(drone, w_e).
segment(w_e, obj1_far, 364).
segment(obj1_far, w_e, 364).
clear(w_e, obj1_far).
clear(obj1_far, w_e).
% routes: the planner's A* over the legs (route_hop/3, no_route/1)
route_hop(obj1_far, w_e, 864).
?- choose_action(A, drone, inspect(obj1)).
