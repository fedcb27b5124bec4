% vecsra knowledge base: garden-bed spraying, goal spray_beds(Beds).
% spray_beds -> the first bed of the list that may be sprayed -> fly to its approach point
% -> spray. A bed may be sprayed only when it is not sprayed yet, nothing lies on it and no
% person is within the radius (the global constraints in agent.pl guard this again).

task_step(A, S, spray_beds(Bs)) :- first_sprayable(Bs, B), bed_step(A, S, B).
task_step(A, S, spray_beds(Bs)) :- first_to_look(Bs, B), look_step(A, S, B).

first_sprayable([B | _], B) :- sprayable(B).
first_sprayable([B | Bs], C) :- not sprayable(B), first_sprayable(Bs, C).

bed_step(spray(B), _, B) :- approach_of(B, W), at_waypoint(W).
bed_step(A, S, B) :- approach_of(B, W), go_to(S, W, A).

% B is always bound here (by the goal's list or an approach waypoint). The body is ordered
% for the NMR check: the constraints in agent.pl prove `not sprayable(B)` for every bed
% with a person near it, something on it or already sprayed, and the dual tries the body
% in order, so those cheap lookups come before the negated object/2 table walk.
sprayable(B) :- not person_near(B), not obstructed(B), not sprayed(B), object(B, bed), area_fresh(B, _).
% What is seen now is believed too (memory takes in each observation before the facts are
% emitted), so the beliefs alone say what is on or near a bed, seen now or before.
obstructed(B) :- believed_on_bed(_, B, _).
person_near(B) :- believed_person_within(B, _, _, _).

% Partial observation, the safe side: nobody is assumed away from a bed unless its whole
% surroundings were in view recently (param belief_max_age_ds); a person seen near it stays
% believed near until the surroundings are seen again without them. A bed that would be
% sprayable but was not seen so is looked at first (from its approach point).
area_fresh(B, Age) :-
    surroundings_seen(B, T), now(N), Age is N - T, param(belief_max_age_ds, M), Age =< M.
unseen_candidate(B) :-
    not person_near(B), not obstructed(B), not sprayed(B), object(B, bed), not area_fresh(B, _).
first_to_look([B | _], B) :- unseen_candidate(B).
first_to_look([B | Bs], C) :- not unseen_candidate(B), first_to_look(Bs, C).
look_step(hover(2), _, B) :- approach_of(B, W), at_waypoint(W).
look_step(A, S, B) :- approach_of(B, W), go_to(S, W, A).
none_to_look([]).
none_to_look([B | Bs]) :- not unseen_candidate(B), none_to_look(Bs).

mission_complete(spray_beds(Bs)) :- none_sprayable(Bs), none_to_look(Bs).
mission_pending(spray_beds(Bs)) :- first_sprayable(Bs, _).
mission_pending(spray_beds(Bs)) :- first_to_look(Bs, _).
none_sprayable([]).
none_sprayable([B | Bs]) :- not sprayable(B), none_sprayable(Bs).

#pred first_sprayable(Bs, B) :: '@(B) is the first bed of @(Bs) that may be sprayed'.
#pred bed_step(A, S, B) :: '@(A) is the next step to spray @(B)'.
#pred sprayable(B) :: '@(B) may be sprayed'.
#pred obstructed(B) :: 'something lies on @(B)'.
#pred person_near(B) :: 'a person is near @(B)'.
#pred area_fresh(B, Age) :: 'assuming nobody is near @(B): its whole surroundings were in view @(Age) ds ago'.
#pred unseen_candidate(B) :: '@(B) may be sprayable but its surroundings were not in view recently'.
#pred first_to_look(Bs, B) :: '@(B) is the first bed of @(Bs) to look at before spraying'.
#pred look_step(A, S, B) :: '@(A) is the next step to look at the surroundings of @(B)'.
#pred none_to_look(Bs) :: 'no bed of @(Bs) is waiting to be looked at'.
#pred none_sprayable(Bs) :: 'no bed of @(Bs) may be sprayed'.
