% Spraying, partial observation: the gardener was seen near bed1 long ago and is out of view
% now; bed1's surroundings were not seen in full since, so the gardener is not assumed gone
% and bed1 is not sprayed on that old view, nor passed over: bed1 comes first in the list, so
% the drone flies back to its approach point to look (bed2, in full view now, waits its turn).
% expect: move_to(bed1_ap)
drone(drone).
airborne.
hands_free.
at_waypoint(bed2_ap).
param(person_radius_dm, 50).
param(belief_max_age_ds, 300).
now(2000).
believed_person_within(bed1, gardener, 20, 100).
surroundings_seen(bed2, 2000).
waypoint(bed1_ap, approach).
serves(bed1_ap, bed1).
waypoint(bed2_ap, approach).
serves(bed2_ap, bed2).
object(bed1, bed).
object(bed2, bed).
object(gardener, person).
segment(drone, bed1_ap, 200).
clear(drone, bed1_ap).
% routes: the planner's A* over the legs (route_hop/3, no_route/1)
route_hop(bed1_ap, bed1_ap, 200).
?- choose_action(A, drone, spray_beds([bed1, bed2])).
