% Delivery: at the pickup point, the package is seen 3 m east of it, out of the winch's
% reach: hop above where it is seen (at the drone's height).
% expect: move_to(point(-670, 0, 30))
drone(drone).
waypoint(pad, pad).
serves(pad, helipad).
position(pad, 0, 0, 100).
waypoint(pickup, pickup).
serves(pickup, package1).
position(pickup, -700, 0, 30).
waypoint(dropoff, dropoff).
serves(dropoff, truck1).
position(dropoff, -700, -600, 60).
object(package1, package).
object(truck1, truck).
param(pickup_reach_dm, 15).
param(pickup_max_height_dm, 30).
param(drone_radius_dm, 4).
param(segment_margin_dm, 4).
param(cruise_alt_dm, 100).
% a route leads on to the drop-off (by w_wd2)
route_hop(dropoff, w_wd2, 1100).
segment(drone, pad, 700).
clear(drone, pad).
airborne.
hands_free.
at_waypoint(pickup).
visited(pickup).
drone_at(-700, 0, 30).
position(package1, -670, 0, 2).
top(package1, 4).
% routes: the planner's A* over the legs (route_hop/3, no_route/1)
route_hop(pad, pad, 700).
?- choose_action(A, drone, deliver(package1, truck1)).
