% Debris: at the first viewpoint of b1, not photographed from here yet.
% expect: photo(b1)
drone(drone).
airborne.
hands_free.
at_waypoint(b1_n).
param(photo_threshold, 80).
param(camera_range_dm, 1500).
waypoint(b1_n, viewpoint).
serves(b1_n, b1).
waypoint(b1_e, viewpoint).
serves(b1_e, b1).
object(b1, building).
object(b2, building).
distance(b1, 80).
?- choose_action(A, drone, check_debris([b1, b2])).
