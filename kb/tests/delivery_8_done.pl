% Delivery: complete and landed.
% expect: done
drone(drone).
landed.
hands_free.
dropped(package1).
rests_on(package1, truck1).
param(cruise_alt_dm, 100).
waypoint(pad, pad).
?- choose_action(A, drone, deliver(package1, truck1)).
