% Debris, partial observation: the rock on b2's roof was seen once, from b2_w, and is out of
% view from b2_s now (no on_roof/2 this decision). Every side is photographed: the belief
% makes the verdict damaged, although no photo showed damage.
% expect: report(damaged(b2))
drone(drone).
airborne.
hands_free.
at_waypoint(b2_s).
photo(b2, 1, intact_building, 93).
photo_at(b2, 1, b2_n).
photo(b2, 2, intact_building, 90).
photo_at(b2, 2, b2_s).
photo(b2, 3, intact_building, 88).
photo_at(b2, 3, b2_w).
param(photo_threshold, 80).
waypoint(b2_n, viewpoint).
serves(b2_n, b2).
waypoint(b2_s, viewpoint).
serves(b2_s, b2).
waypoint(b2_w, viewpoint).
serves(b2_w, b2).
object(b2, building).
object(rock2, debris).
believed_on_roof(rock2, b2, 450).
?- choose_action(A, drone, check_debris([b2])).
