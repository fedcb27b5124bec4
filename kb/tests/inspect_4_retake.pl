% Inspection: at the near standoff, its photo also fell short (78 < 80) though its view
% lacked nothing: retake from a new viewpoint, closer on the same (south) side.
% expect: move_to(point(700, 570, 27))
drone(drone).
airborne.
hands_free.
at_waypoint(obj1_near).
visited(obj1_far).
visited(obj1_near).
photo(obj1, 1, box, 62).
photo_at(obj1, 1, obj1_far).
photo(obj1, 2, suitcase, 78).
photo_at(obj1, 2, obj1_near).
param(photo_threshold, 80).
param(camera_range_dm, 1500).
waypoint(obj1_far, standoff_far).
serves(obj1_far, obj1).
waypoint(obj1_near, standoff_near).
serves(obj1_near, obj1).
object(obj1, unknown).
drone_at(680, 520, 40).
position(obj1, 700, 600, 6).
top(obj1, 12).
distance(obj1, 89).
segment(drone, obj1_far, 200).
clear(drone, obj1_far).
% routes: the planner's A* over the legs (route_hop/3, no_route/1)
route_hop(obj1_far, obj1_far, 200).
?- choose_action(A, drone, inspect(obj1)).
