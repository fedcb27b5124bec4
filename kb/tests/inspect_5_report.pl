% Inspection: the near photo is confident (91 >= 80): report its class, not the far one's.
% expect: report(class(obj1,suitcase))
drone(drone).
airborne.
hands_free.
at_waypoint(obj1_near).
photo(obj1, 1, box, 62).
photo_at(obj1, 1, obj1_far).
photo(obj1, 2, suitcase, 91).
photo_at(obj1, 2, obj1_near).
param(photo_threshold, 80).
param(camera_range_dm, 1500).
waypoint(pad, pad).
waypoint(obj1_far, standoff_far).
serves(obj1_far, obj1).
waypoint(obj1_near, standoff_near).
serves(obj1_near, obj1).
object(obj1, unknown).
?- choose_action(A, drone, inspect(obj1)).
