% Inspection: the far photo was not confident enough (62 < 80): retake from closer.
% expect: move_to(obj1_near)
drone(drone).
airborne.
hands_free.
at_waypoint(obj1_far).
visited(obj1_far).
photo(obj1, 1, box, 62).
photo_at(obj1, 1, obj1_far).
param(photo_threshold, 80).
param(camera_range_dm, 1500).
waypoint(obj1_far, standoff_far).
serves(obj1_far, obj1).
waypoint(obj1_near, standoff_near).
serves(obj1_near, obj1).
object(obj1, unknown).
distance(obj1, 280).
segment(drone, obj1_near, 200).
clear(drone, obj1_near).
% routes: the planner's A* over the legs (route_hop/3, no_route/1)
route_hop(obj1_near, obj1_near, 200).
?- choose_action(A, drone, inspect(obj1)).
