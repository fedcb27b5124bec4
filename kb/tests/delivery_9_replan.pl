% Delivery, replanning: the move from w_wd1 to w_wd2 collided (the drone holds near w_wd1's
% leg); w_wd1 -> w_wd2 and the direct line to w_wd2 are avoided although the shape cast calls
% them clear, so the route goes through w_alt.
% expect: move_to(w_alt)
drone(drone).
airborne.
holding(package1).
picked(package1).
visited(w_wd1).
failed(move_to(w_wd2), collision).
failed_leg(w_wd1, w_wd2, collision).
last_action(move_to(w_wd2)).
last_result(failed(collision)).
waypoint(pad, pad).
waypoint(w_wd1, transit).
waypoint(w_wd2, transit).
waypoint(w_alt, transit).
waypoint(dropoff, dropoff).
serves(dropoff, truck1).
segment(drone, dropoff, 600).
clear(drone, dropoff).
crosses_no_fly(drone, dropoff, nfz1).
segment(drone, w_wd1, 100).
clear(drone, w_wd1).
segment(drone, w_wd2, 300).
clear(drone, w_wd2).
segment(drone, w_alt, 300).
clear(drone, w_alt).
segment(w_wd1, w_wd2, 400).
segment(w_wd2, w_wd1, 400).
clear(w_wd1, w_wd2).
clear(w_wd2, w_wd1).
segment(w_alt, dropoff, 300).
segment(dropoff, w_alt, 300).
clear(w_alt, dropoff).
clear(dropoff, w_alt).
segment(w_wd2, dropoff, 300).
segment(dropoff, w_wd2, 300).
clear(w_wd2, dropoff).
clear(dropoff, w_wd2).
% routes: the planner's A* over the legs (route_hop/3, no_route/1)
route_hop(dropoff, w_alt, 600).
?- choose_action(A, drone, deliver(package1, truck1)).
