% Delivery: reported infeasible and landed on the pad: the run ends with the reason.
% expect: infeasible(receiver_left(truck1))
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
landed.
holding(package1).
at_waypoint(pad).
reported(infeasible(deliver(package1, truck1), receiver_left(truck1))).
?- choose_action(A, drone, deliver(package1, truck1)).
