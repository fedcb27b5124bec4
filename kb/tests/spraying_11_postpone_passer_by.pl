% Spraying: the interlock stopped the spray of bed1 because a walker came near, and the
% walker is within the radius now and moving: the drone postpones bed1 (reports it) to deal
% with the other beds first and come back later.
% expect: report(postponed(bed1, person_near(walker)))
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
person_within(bed1, walker, 42).
moving(walker).
failed(spray(bed1), person_near).
last_action(spray(bed1)).
last_result(failed(person_near)).
believed_on_bed(rock_bed, bed2, 200).
believed_person_within(bed3, gardener, 25, 200).
believed_person_within(bed1, walker, 42, 200).
now(200).
param(belief_max_age_ds, 300).
surroundings_seen(bed1, 200).
surroundings_seen(bed2, 200).
surroundings_seen(bed3, 200).
?- choose_action(A, drone, spray_beds([bed1, bed2, bed3])).
