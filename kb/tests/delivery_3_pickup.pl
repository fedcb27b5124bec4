% Delivery: at the pickup point with free hands.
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
?- choose_action(A, drone, deliver(package1, truck1)).
