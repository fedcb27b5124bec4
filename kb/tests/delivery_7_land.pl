% Delivery: complete and above the pad.
% expect: land
drone(drone).
airborne.
hands_free.
at_waypoint(pad).
dropped(package1).
rests_on(package1, truck1).
waypoint(pad, pad).
?- choose_action(A, drone, deliver(package1, truck1)).
