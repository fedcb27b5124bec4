% Inspection: reported unidentified: the goal is infeasible; report that (then home).
% expect: report(infeasible(inspect(obj1), unidentified(obj1, 78)))
drone(drone).
airborne.
hands_free.
param(photo_threshold, 80).
param(camera_range_dm, 1500).
waypoint(obj1_far, standoff_far).
serves(obj1_far, obj1).
waypoint(obj1_near, standoff_near).
serves(obj1_near, obj1).
object(obj1, unknown).
distance(obj1, 89).
position(obj1, 700, 600, 6).
top(obj1, 12).
photo(obj1, 1, box, 54).
photo_at(obj1, 1, obj1_far).
photo_lacks(obj1, 1, too_far).
photo(obj1, 2, suitcase, 78).
photo_at(obj1, 2, obj1_near).
photo(obj1, 3, suitcase, 70).
photo_at(obj1, 3, drone).
photo(obj1, 4, bag, 40).
photo_at(obj1, 4, drone).
photo(obj1, 5, suitcase, 75).
photo_at(obj1, 5, drone).
photo(obj1, 6, suitcase, 77).
photo_at(obj1, 6, drone).
reported(unidentified(obj1, 78)).
drone_at(700, 570, 27).
?- choose_action(A, drone, inspect(obj1)).
