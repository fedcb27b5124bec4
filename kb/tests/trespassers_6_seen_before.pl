% Trespassers, partial observation: the intruder was seen inside the zone from s1 and is out
% of view from s2 now (no vehicle_in_zone/2 this decision): the belief is reported.
% expect: report(trespasser(car_intruder,ndz1))
drone(drone).
airborne.
hands_free.
at_waypoint(s2).
visited(s1).
waypoint(pad, pad).
waypoint(s1, search).
serves(s1, ndz1).
waypoint(s2, search).
serves(s2, ndz1).
zone(ndz1, no_driving).
object(car_intruder, vehicle).
believed_vehicle_in_zone(car_intruder, ndz1, 120).
segment(drone, pad, 630).
clear(drone, pad).
% routes: the planner's A* over the legs (route_hop/3, no_route/1)
route_hop(pad, pad, 630).
?- choose_action(A, drone, find_trespassers(ndz1)).
