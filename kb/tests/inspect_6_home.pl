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
?- choose_action(A, drone, inspect(obj1)).
