% Inspection: at the far standoff, the object is moving: hold before the photo.
% expect: hover(3)
drone(drone).
airborne.
hands_free.
at_waypoint(obj1_far).
visited(obj1_far).
param(photo_threshold, 80).
param(camera_range_dm, 1500).
waypoint(obj1_far, standoff_far).
serves(obj1_far, obj1).
waypoint(obj1_near, standoff_near).
serves(obj1_near, obj1).
object(obj1, unknown).
distance(obj1, 285).
moving(obj1).
?- choose_action(A, drone, inspect(obj1)).
