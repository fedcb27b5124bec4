% Trespassers: the first search point s1 is hidden behind the south block; go round by w_sw.
% expect: move_to(w_sw)
drone(drone).
airborne.
hands_free.
at_waypoint(pad).
waypoint(pad, pad).
waypoint(w_sw, transit).
waypoint(s1, search).
serves(s1, ndz1).
waypoint(s2, search).
serves(s2, ndz1).
zone(ndz1, no_driving).
object(car_intruder, vehicle).
segment(drone, s1, 610).
blocked(drone, s1, south_block).
segment(drone, s2, 630).
clear(drone, s2).
segment(drone, w_sw, 320).
clear(drone, w_sw).
segment(w_sw, s1, 450).
segment(s1, w_sw, 450).
clear(w_sw, s1).
clear(s1, w_sw).
% routes: the planner's A* over the legs (route_hop/3, no_route/1)
route_hop(s1, w_sw, 770).
route_hop(s2, s2, 630).
?- choose_action(A, drone, find_trespassers(ndz1)).
