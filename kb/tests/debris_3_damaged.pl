% Debris: every side of b1 photographed and a rock lies on its roof: report it damaged.
% expect: report(damaged(b1))
drone(drone).
airborne.
hands_free.
at_waypoint(b1_e).
photo(b1, 1, damaged_building, 90).
photo_at(b1, 1, b1_n).
photo(b1, 2, damaged_building, 88).
photo_at(b1, 2, b1_e).
param(photo_threshold, 80).
waypoint(b1_n, viewpoint).
serves(b1_n, b1).
waypoint(b1_e, viewpoint).
serves(b1_e, b1).
waypoint(b2_n, viewpoint).
serves(b2_n, b2).
object(b1, building).
object(b2, building).
object(rock1, debris).
on_roof(rock1, b1).
believed_on_roof(rock1, b1, 400).
?- choose_action(A, drone, check_debris([b1, b2])).
