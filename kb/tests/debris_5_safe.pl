% Debris: every side of b2 photographed intact and nothing on its roof (the debris on the
% street is not on b2): report it safe.
% expect: report(safe(b2))
drone(drone).
airborne.
hands_free.
at_waypoint(b2_s).
photo_at(b1, 1, b1_n).
reported(damaged(b1)).
photo(b2, 1, intact_building, 93).
photo_at(b2, 1, b2_n).
photo(b2, 2, intact_building, 90).
photo_at(b2, 2, b2_s).
param(photo_threshold, 80).
waypoint(b1_n, viewpoint).
serves(b1_n, b1).
waypoint(b2_n, viewpoint).
serves(b2_n, b2).
waypoint(b2_s, viewpoint).
serves(b2_s, b2).
object(b1, building).
object(b2, building).
object(rock1, debris).
object(rubble_street, debris).
on_roof(rock1, b1).
believed_on_roof(rock1, b1, 700).
?- choose_action(A, drone, check_debris([b1, b2])).
