% Spraying: bed1 is sprayed; bed2 has a rock on it: the drone reports it skipped, with the
% reason, before anything else.
% expect: report(skipped(bed2, obstructed(rock_bed)))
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
at_waypoint(bed1_ap).
sprayed(bed1).
believed_on_bed(rock_bed, bed2, 200).
believed_person_within(bed3, gardener, 25, 200).
now(200).
param(belief_max_age_ds, 300).
surroundings_seen(bed1, 200).
surroundings_seen(bed2, 200).
surroundings_seen(bed3, 200).
?- choose_action(A, drone, spray_beds([bed1, bed2, bed3])).
