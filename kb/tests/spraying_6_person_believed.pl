% Spraying, partial observation: the gardener was seen near bed1 long ago and is out of view
% now; bed1's surroundings were not seen in full since, so the gardener is not assumed gone:
% bed1 is skipped and bed2 (in full view now) is sprayed.
% expect: spray(bed2)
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
?- choose_action(A, drone, spray_beds([bed1, bed2])).
