% Delivery: dropped; fly home. The direct line home is blocked; w_wd2 is the way.
% expect: move_to(w_wd2)
drone(drone).
airborne.
hands_free.
at_waypoint(dropoff).
picked(package1).
dropped(package1).
rests_on(package1, truck1).
waypoint(pad, pad).
waypoint(w_wd2, transit).
waypoint(dropoff, dropoff).
serves(dropoff, truck1).
segment(drone, pad, 920).
blocked(drone, pad, west_block).
segment(drone, w_wd2, 300).
clear(drone, w_wd2).
segment(w_wd2, pad, 690).
segment(pad, w_wd2, 690).
clear(w_wd2, pad).
clear(pad, w_wd2).
% routes: the planner's A* over the legs (route_hop/3, no_route/1)
route_hop(pad, w_wd2, 990).
?- choose_action(A, drone, deliver(package1, truck1)).
