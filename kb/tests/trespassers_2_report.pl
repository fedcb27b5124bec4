% Trespassers: a car is inside the no-driving zone: report it before searching on.
% expect: report(trespasser(car_intruder,ndz1))
drone(drone).
airborne.
hands_free.
at_waypoint(s2).
visited(s1).
visited(s2).
waypoint(pad, pad).
waypoint(s1, search).
serves(s1, ndz1).
waypoint(s2, search).
serves(s2, ndz1).
waypoint(s3, search).
serves(s3, ndz1).
zone(ndz1, no_driving).
object(car_intruder, vehicle).
object(car_loop, vehicle).
vehicle_in_zone(car_intruder, ndz1).
believed_vehicle_in_zone(car_intruder, ndz1, 350).
segment(drone, s3, 300).
clear(drone, s3).
% routes: the planner's A* over the legs (route_hop/3, no_route/1)
route_hop(s3, s3, 300).
?- choose_action(A, drone, find_trespassers(ndz1)).
