% Delivery: at the pickup point with free hands, the package seen right below.
% expect: pickup(package1)
drone(drone).
airborne.
hands_free.
at_waypoint(pickup).
visited(pad).
visited(w_wd1).
waypoint(pad, pad).
waypoint(pickup, pickup).
serves(pickup, package1).
waypoint(dropoff, dropoff).
serves(dropoff, truck1).
object(package1, package).
drone_at(-700, 0, 30).
position(package1, -700, 0, 2).
top(package1, 4).
param(pickup_reach_dm, 15).
param(pickup_max_height_dm, 30).
param(drone_radius_dm, 4).
% a route leads on to the drop-off (by w_wd2)
route_hop(dropoff, w_wd2, 1100).
?- choose_action(A, drone, deliver(package1, truck1)).
