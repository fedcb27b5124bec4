% Delivery: airborne at the pad; the direct line to the pickup is blocked by west_block,
% so the first hop is w_wd1 (the two-leg detour).
% expect: move_to(w_wd1)
drone(drone).
drone_at(0, 0, 100).
airborne.
hands_free.
at_waypoint(pad).
param(cruise_alt_dm, 100).
waypoint(pad, pad).
waypoint(w_n, transit).
waypoint(w_wd1, transit).
waypoint(pickup, pickup).
serves(pickup, package1).
waypoint(dropoff, dropoff).
serves(dropoff, truck1).
object(package1, package).
segment(drone, pad, 0).
clear(drone, pad).
segment(drone, pickup, 700).
blocked(drone, pickup, west_block).
segment(drone, w_n, 500).
clear(drone, w_n).
segment(drone, w_wd1, 430).
clear(drone, w_wd1).
segment(w_n, pickup, 860).
segment(pickup, w_n, 860).
clear(w_n, pickup).
clear(pickup, w_n).
segment(w_wd1, pickup, 330).
segment(pickup, w_wd1, 330).
clear(w_wd1, pickup).
clear(pickup, w_wd1).
% a route leads on to the drop-off (by w_wd2)
route_hop(dropoff, w_wd2, 1100).
% routes: the planner's A* over the legs (route_hop/3, no_route/1)
route_hop(pickup, w_wd1, 760).
?- choose_action(A, drone, deliver(package1, truck1)).
