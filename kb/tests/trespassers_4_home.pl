% Trespassers: every search point visited and the trespasser reported: fly home.
% expect: move_to(pad)
drone(drone).
airborne.
hands_free.
at_waypoint(s2).
visited(s1).
visited(s2).
reported(trespasser(car_intruder, ndz1)).
waypoint(pad, pad).
waypoint(s1, search).
serves(s1, ndz1).
waypoint(s2, search).
serves(s2, ndz1).
zone(ndz1, no_driving).
object(car_intruder, vehicle).
vehicle_in_zone(car_intruder, ndz1).
believed_vehicle_in_zone(car_intruder, ndz1, 350).
segment(drone, pad, 630).
clear(drone, pad).
% routes: the planner's A* over the legs (route_hop/3, no_route/1)
route_hop(pad, pad, 630).
?- choose_action(A, drone, find_trespassers(ndz1)).
