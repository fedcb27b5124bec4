% Delivery: holding the package at the pickup. The straight line to the drop-off is clear of
% obstacles but crosses the no-fly zone nfz1, and so does w_wd1 -> dropoff; the route is the
% three legs pickup -> w_wd1 -> w_wd2 -> dropoff.
% expect: move_to(w_wd1)
drone(drone).
airborne.
holding(package1).
at_waypoint(pickup).
picked(package1).
waypoint(pad, pad).
waypoint(w_wd1, transit).
waypoint(w_wd2, transit).
waypoint(pickup, pickup).
serves(pickup, package1).
waypoint(dropoff, dropoff).
serves(dropoff, truck1).
object(package1, package).
segment(drone, dropoff, 600).
clear(drone, dropoff).
crosses_no_fly(drone, dropoff, nfz1).
segment(drone, w_wd1, 330).
clear(drone, w_wd1).
segment(drone, w_wd2, 640).
clear(drone, w_wd2).
crosses_no_fly(drone, w_wd2, nfz1).
segment(w_wd1, dropoff, 540).
clear(w_wd1, dropoff).
crosses_no_fly(w_wd1, dropoff, nfz1).
segment(w_wd1, w_wd2, 400).
segment(w_wd2, w_wd1, 400).
clear(w_wd1, w_wd2).
clear(w_wd2, w_wd1).
segment(w_wd2, dropoff, 300).
segment(dropoff, w_wd2, 300).
clear(w_wd2, dropoff).
clear(dropoff, w_wd2).
zone(nfz1, no_fly).
% routes: the planner's A* over the legs (route_hop/3, no_route/1)
route_hop(dropoff, w_wd1, 1030).
?- choose_action(A, drone, deliver(package1, truck1)).
