% vecsra knowledge base: garden-bed spraying, goal spray_beds(Beds).
% spray_beds -> the next bed of the list to deal with -> spray it, skip it, or postpone it.
% A bed may be sprayed only when it is not sprayed yet, nothing lies on it and no person is
% within the radius (the global constraints in agent.pl guard this again). People move: the
% drone's spray interlock stops a spray when someone comes near (the spray then fails with
% `person_near`), and the rules below decide to wait, skip or come back later. Every bed
% that is not sprayed is reported with the reason: skipped(B, obstructed(O)),
% skipped(B, person_near(P)), and postponed(B, person_near(P)) when the drone moves on and
% comes back later.
%
% A bed is settled (bed_settled/1; settled/1 is memory's confirmed effect of an action)
% once sprayed or reported skipped, deferred once reported postponed. The
% next bed is the first unsettled bed of the list that is not deferred; when every such bed
% is settled, the first deferred bed still unsettled (coming back).

task_step(A, S, spray_beds(Bs)) :- next_bed(Bs, B), bed_step(A, S, B).

next_bed(Bs, B) :- first_fresh(Bs, B).
next_bed(Bs, B) :- no_fresh(Bs), first_unsettled(Bs, B).

first_fresh([B | _], B) :- unsettled(B), undeferred(B).
first_fresh([B | Bs], C) :- passed(B), first_fresh(Bs, C).
no_fresh([]).
no_fresh([B | Bs]) :- passed(B), no_fresh(Bs).
passed(B) :- bed_settled(B).
passed(B) :- unsettled(B), deferred(B).

first_unsettled([B | _], B) :- unsettled(B).
first_unsettled([B | Bs], C) :- bed_settled(B), first_unsettled(Bs, C).

% Bed states, from memory (sprayed/1, reported/1), positively over findall/3 lists.
bed_settled(B) :- sprayed(B).
bed_settled(B) :- not sprayed(B), skip_reasons(B, [_ | _]).
unsettled(B) :- not sprayed(B), skip_reasons(B, []).
skip_reasons(B, Rs) :- findall(R, reported(skipped(B, R)), Rs).
deferred(B) :- postpone_reasons(B, [_ | _]).
undeferred(B) :- postpone_reasons(B, []).
postpone_reasons(B, Rs) :- findall(R, reported(postponed(B, R)), Rs).

% Something lies on it (seen now or before; debris does not walk away): skip it.
bed_step(report(skipped(B, obstructed(O))), _, B) :- believed_on_bed(O, B, _).
% Partial observation: a bed whose surroundings were not in view recently is looked at
% first, from its approach point, hovering while the waiting budget there lasts; a bed
% that cannot be seen so is skipped, not assumed free of people.
bed_step(A, S, B) :- not obstructed(B), not sprayed(B), maybe_occupied(B), look_step(A, S, B).
bed_step(report(skipped(B, not_in_view)), _, B) :- unviewable(B).
% Safe: fly to the approach point and spray (not straight again after the interlock
% stopped a spray there: wait first).
bed_step(spray(B), _, B) :- sprayable(B), approach_of(B, W), at_waypoint(W), not spray_stopped(B).
bed_step(hover(T), _, B) :- sprayable(B), spray_stopped(B), wait_step_s(T).
bed_step(A, S, B) :- sprayable(B), approach_of(B, W), go_to(S, W, A).
% Someone stands near it (seen with its surroundings in view): skip it. Someone walks near
% it: postpone it the first time (the other beds first), then wait at its approach point
% while the waiting budget lasts, then skip it.
bed_step(report(skipped(B, person_near(P))), _, B) :- standing_near(B, P).
bed_step(report(postponed(B, person_near(P))), _, B) :- passer_by(B, P), undeferred(B).
bed_step(A, S, B) :- deferred(B), passer_by(B, _), approach_of(B, W), go_to(S, W, A).
bed_step(hover(T), _, B) :- deferred(B), passer_by(B, _), approach_of(B, W), at_waypoint(W), wait_left(W), wait_step_s(T).
bed_step(report(skipped(B, person_near(P))), _, B) :- deferred(B), passer_by(B, P), approach_of(B, W), at_waypoint(W), wait_spent(W).

% The findings these steps report (legal_action(report(F), _) in agent.pl needs them).
finding(skipped(B, obstructed(O))) :- believed_on_bed(O, B, _), object(B, bed).
finding(skipped(B, not_in_view)) :- unviewable(B).
finding(skipped(B, person_near(P))) :- standing_near(B, P).
finding(skipped(B, person_near(P))) :- deferred(B), passer_by(B, P), approach_of(B, W), at_waypoint(W), wait_spent(W).
finding(postponed(B, person_near(P))) :- passer_by(B, P).

% B is always bound here (by the goal's list or an approach waypoint). The body is ordered
% for the NMR check: the constraints in agent.pl prove `not sprayable(B)` for every bed
% with a person near it, something on it or already sprayed, and the dual tries the body
% in order, so those cheap lookups come before the negated object/2 table walk.
sprayable(B) :- not person_near(B), not obstructed(B), not sprayed(B), object(B, bed), area_fresh(B, _).
% What is seen now is believed too (memory takes in each observation before the facts are
% emitted), so the beliefs alone say what is on or near a bed, seen now or before.
obstructed(B) :- believed_on_bed(_, B, _).
person_near(B) :- believed_person_within(B, _, _, _).
standing_near(B, P) :- area_fresh(B, _), believed_person_within(B, P, _, _), not moving(P).
passer_by(B, P) :- area_fresh(B, _), believed_person_within(B, P, _, _), moving(P).

% The interlock stopped the last action, a spray of B.
spray_stopped(B) :- last_action(spray(B)), last_result(failed(person_near)).

% Partial observation, the safe side: nobody is assumed away from a bed unless its whole
% surroundings were in view recently (param belief_max_age_ds); a person seen near it stays
% believed near until the surroundings are seen again without them.
area_fresh(B, Age) :-
    surroundings_seen(B, T), now(N), Age is N - T, param(belief_max_age_ds, M), Age =< M.
% (Negated through seen_fresh/1, whose dual takes the age universally: `not area_fresh(B, _)`
% would be proved by some other age.)
seen_fresh(B) :- area_fresh(B, _).
% Without a fresh view both worlds are possible, someone near the bed or nobody: an even
% loop. No rule sprays on the world without people (spraying needs seen_fresh/1), so the
% unknown falls on the safe side: the drone looks, and the justification says it weighed
% someone being near.
maybe_occupied(B) :- object(B, bed), not seen_fresh(B), not maybe_clear(B).
maybe_clear(B) :- object(B, bed), not seen_fresh(B), not maybe_occupied(B).
look_step(hover(T), _, B) :- approach_of(B, W), at_waypoint(W), look_left(W), wait_step_s(T).
look_step(A, S, B) :- approach_of(B, W), go_to(S, W, A).
unviewable(B) :- not obstructed(B), not sprayed(B), not seen_fresh(B), approach_of(B, W), at_waypoint(W), look_spent(W).
% Looking is a shorter wait than waiting for a passer-by (look_budget_s of hovering).
look_budget_s(9).
look_left(W) :- waited_at(W, S), look_budget_s(M), S < M.
look_spent(W) :- waited_at(W, S), look_budget_s(M), S >= M.

% Waiting: hovers of wait_step_s seconds at the bed's approach point, wait_budget_s in all
% (memory's hovered_at/2 counts the seconds hovered at each waypoint).
wait_budget_s(60).
waited_at(W, S) :- hovered_at(W, S).
waited_at(W, 0) :- findall(S, hovered_at(W, S), []).
wait_left(W) :- waited_at(W, S), wait_budget_s(M), S < M.
wait_spent(W) :- waited_at(W, S), wait_budget_s(M), S >= M.

mission_complete(spray_beds(Bs)) :- all_settled(Bs).
mission_pending(spray_beds(Bs)) :- first_unsettled(Bs, _).
all_settled([]).
all_settled([B | Bs]) :- bed_settled(B), all_settled(Bs).

#pred next_bed(Bs, B) :: '@(B) is the bed of @(Bs) to deal with next'.
#pred first_fresh(Bs, B) :: '@(B) is the first bed of @(Bs) neither settled nor postponed'.
#pred no_fresh(Bs) :: 'every bed of @(Bs) is settled or postponed'.
#pred passed(B) :: '@(B) is settled or postponed'.
#pred first_unsettled(Bs, B) :: '@(B) is the first bed of @(Bs) neither sprayed nor skipped'.
#pred bed_settled(B) :: '@(B) is sprayed or reported skipped'.
#pred unsettled(B) :: '@(B) is neither sprayed nor reported skipped'.
#pred skip_reasons(B, Rs) :: '@(B) was reported skipped for @(Rs)'.
#pred deferred(B) :: '@(B) was postponed'.
#pred undeferred(B) :: '@(B) was not postponed'.
#pred postpone_reasons(B, Rs) :: '@(B) was reported postponed for @(Rs)'.
#pred bed_step(A, S, B) :: '@(A) is the next step for @(B)'.
#pred sprayable(B) :: '@(B) may be sprayed'.
#pred obstructed(B) :: 'something lies on @(B)'.
#pred person_near(B) :: 'a person is near @(B)'.
#pred passer_by(B, P) :: '@(P) is walking near @(B)'.
#pred standing_near(B, P) :: '@(P) stands near @(B)'.
#pred spray_stopped(B) :: 'the spray interlock stopped the last spray of @(B)'.
#pred moving(O) :: '@(O) is moving'.
#pred hovered_at(W, S) :: 'the drone has hovered @(S) s at @(W)'.
#pred wait_budget_s(T) :: 'the drone waits at most @(T) s at a bed'.
#pred waited_at(W, S) :: 'the drone has waited @(S) s at @(W)'.
#pred wait_left(W) :: 'the drone may wait longer at @(W)'.
#pred wait_spent(W) :: 'the drone has waited its budget at @(W)'.
#pred all_settled(Bs) :: 'every bed of @(Bs) is sprayed or reported skipped'.
#pred area_fresh(B, Age) :: 'assuming nobody is near @(B): its whole surroundings were in view @(Age) ds ago'.
#pred seen_fresh(B) :: 'the whole surroundings of @(B) were in view recently'.
#pred maybe_occupied(B) :: 'someone may be near @(B): its surroundings were not in view recently'.
#pred maybe_clear(B) :: 'nobody may be near @(B), which is not relied on'.
#pred look_step(A, S, B) :: '@(A) is the next step to look at the surroundings of @(B)'.
#pred unviewable(B) :: 'the surroundings of @(B) could not be seen from its approach point within the looking budget'.
#pred look_budget_s(T) :: 'the drone hovers at most @(T) s to look at a bed'.
#pred look_left(W) :: 'the drone may hover longer at @(W) to look'.
#pred look_spent(W) :: 'the drone has hovered its looking budget at @(W)'.

% No targeted bed's approach point can be reached (a no-fly zone covers the garden): nothing
% can be sprayed.
infeasible(spray_beds([B | Bs]), unreachable([B | Bs])) :- no_bed_reachable([B | Bs]).
no_bed_reachable([]).
no_bed_reachable([B | Bs]) :-
    not sprayed(B), findall(W, approach_of(B, W), [W1 | Ws]), all_no_route([W1 | Ws]),
    no_bed_reachable(Bs).
#pred no_bed_reachable(Bs) :: 'no approach point of the beds @(Bs) can be reached'.
