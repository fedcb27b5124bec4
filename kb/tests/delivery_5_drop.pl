% Delivery: holding the package above the truck at the drop-off point, the truck seen below
% and at rest.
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
object(truck1, truck).
drone_at(-700, -600, 60).
position(truck1, -700, -600, 13).
top(truck1, 26).
near(truck1).
?- choose_action(A, drone, deliver(package1, truck1)).
