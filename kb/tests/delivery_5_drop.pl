% Delivery: holding the package above the truck at the drop-off point.
% expect: drop(package1)
drone(drone).
airborne.
holding(package1).
at_waypoint(dropoff).
picked(package1).
waypoint(pad, pad).
waypoint(pickup, pickup).
serves(pickup, package1).
waypoint(dropoff, dropoff).
serves(dropoff, truck1).
object(package1, package).
?- choose_action(A, drone, deliver(package1, truck1)).
