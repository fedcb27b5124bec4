% Delivery, start: landed on the pad, nothing done yet.
% expect: takeoff(100)
drone(drone).
drone_at(0, 0, 2).
landed.
hands_free.
param(cruise_alt_dm, 100).
param(camera_range_dm, 1500).
waypoint(pad, pad).
serves(pad, helipad).
waypoint(pickup, pickup).
serves(pickup, package1).
waypoint(dropoff, dropoff).
serves(dropoff, truck1).
object(package1, package).
object(truck1, truck).
% a route leads on to the drop-off (by w_wd2)
route_hop(dropoff, w_wd2, 1100).
?- choose_action(A, drone, deliver(package1, truck1)).
