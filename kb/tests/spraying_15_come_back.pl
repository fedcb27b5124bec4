% Spraying: bed1 was postponed for a walker who has gone; bed2 and bed3 are reported
% skipped and the drone is at bed3's approach point: it comes back to bed1.
% expect: move_to(bed1_ap)
drone(drone).
airborne.
hands_free.
param(person_radius_dm, 50).
waypoint(pad, pad).
waypoint(w_garden, transit).
waypoint(bed1_ap, approach).
serves(bed1_ap, bed1).
waypoint(bed2_ap, approach).
serves(bed2_ap, bed2).
waypoint(bed3_ap, approach).
serves(bed3_ap, bed3).
object(bed1, bed).
object(bed2, bed).
object(bed3, bed).
object(rock_bed, debris).
object(gardener, person).
object(walker, person).
on_bed(rock_bed, bed2).
person_within(bed3, gardener, 25).
at_waypoint(bed3_ap).
reported(postponed(bed1, person_near(walker))).
reported(skipped(bed2, obstructed(rock_bed))).
reported(skipped(bed3, person_near(gardener))).
segment(drone, bed1_ap, 200).
clear(drone, bed1_ap).
last_action(report(skipped(bed3, person_near(gardener)))).
last_result(done).
believed_on_bed(rock_bed, bed2, 200).
believed_person_within(bed3, gardener, 25, 200).
now(200).
param(belief_max_age_ds, 300).
surroundings_seen(bed1, 200).
surroundings_seen(bed2, 200).
surroundings_seen(bed3, 200).
% routes: the planner's A* over the legs (route_hop/3, no_route/1)
route_hop(bed1_ap, bed1_ap, 200).
?- choose_action(A, drone, spray_beds([bed1, bed2, bed3])).
