% Inspection: both standoffs used; the near photo (78) was taken from the south-south-west
% at a poor angle (oblique): retake from another side, the first other side round the ring
% (east, at 5 m and 1.5 m above the top).
% expect: move_to(point(750, 600, 27))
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
photo_lacks(obj1, 2, oblique).
at_waypoint(obj1_near).
visited(obj1_far).
visited(obj1_near).
drone_at(680, 520, 40).
?- choose_action(A, drone, inspect(obj1)).
