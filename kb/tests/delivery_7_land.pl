% Delivery: complete and above the pad.
% expect: land
drone(drone).
airborne.
hands_free.
at_waypoint(pad).
dropped(package1).
waypoint(pad, pad).
?- choose_action(A, drone, deliver(package1, truck1)).
