% Delivery: airborne with the package, and the planner found no route to the drop-off (every
% way there avoided or blocked): the delivery is infeasible, reported at once.
% expect: report(infeasible(deliver(package1, truck1), unreachable(dropoff)))
drone(drone).
drone_at(-500, -200, 100).
airborne.
holding(package1).
picked(package1).
waypoint(pad, pad).
waypoint(dropoff, dropoff).
serves(dropoff, truck1).
object(package1, package).
object(truck1, truck).
segment(drone, pad, 540).
clear(drone, pad).
% routes: the planner's A* over the legs (route_hop/3, no_route/1)
route_hop(pad, pad, 540).
no_route(dropoff).
?- choose_action(A, drone, deliver(package1, truck1)).
