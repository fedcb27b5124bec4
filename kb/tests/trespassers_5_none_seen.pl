% Trespassers, partial observation: every search point visited and no vehicle ever seen
% inside the zone (car_parked was seen, outside it): the search concludes with what was seen.
% expect: report(no_trespasser_seen(ndz1))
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
zone(ndz1, no_driving).
object(car_parked, vehicle).
seen(car_parked, 300).
segment(drone, pad, 630).
clear(drone, pad).
% routes: the planner's A* over the legs (route_hop/3, no_route/1)
route_hop(pad, pad, 630).
?- choose_action(A, drone, find_trespassers(ndz1)).
