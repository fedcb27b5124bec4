% vecsra knowledge base: the decision pattern, the mission layers, what is legal, and the
% global safety constraints. Facts are described in docs/kb.md. Plain s(CASP) 1.1.4: no
% member/2, no ==, =:=, @<, ;, ->, \+ or !.
%
% Query, each decision:   ?- choose_action(A, State, Goal).
%   State is the drone's id (the start node of the segments from the drone's position);
%   Goal is the scenario's goal term. The first answer's A is the action.

% ------------------------------------------------------------------ the paper's pattern
% A suggested step that is legal; otherwise only a safe action (go home, land, hold): the
% fallback never takes a task action (photo, spray, pickup, drop, report).
choose_action(A, S, G) :- suggest(A, S, G), legal_action(A, S).
choose_action(A, S, _) :- safe_action(A, S).

% Safe actions, in order: the way home and the landing there; otherwise hold position.
safe_action(A, S) :- airborne, return_step(A, S), legal_action(A, S).
safe_action(hover(T), _) :- airborne, hold_time(T).

% A hold (the safe fallback's, and any task's wait) is one hover step.
hold_time(T) :- wait_step_s(T).

% ------------------------------------------------------------------ mission layers
% Landed with the mission complete: stop. Landed with work pending: take off. In the air:
% the next step of the task; once the task is complete, fly home and land.
% Each task defines mission_complete(G) and mission_pending(G) positively (no negation over
% an existential variable of a joined body: such negations make constructive negation
% enumerate whole fact tables; lists from findall/3 are walked instead).
%
% Infeasibility is an answer: when the task derives infeasible(G, Why) (an unreachable
% target, an object not found within the search budget, a retry budget spent, a confidence
% not reached), the drone reports infeasible(G, Why), stops the task, flies home, lands and
% answers infeasible(Why), which ends the run. Once reported, no task step is suggested.
suggest(done, _, G) :- landed, mission_complete(G).
suggest(infeasible(Why), _, G) :- landed, given_up(G, Why).
suggest(report(infeasible(G, Why)), _, G) :- landed, infeasible(G, Why), not given_up_goal(G).
suggest(takeoff(Alt), _, G) :- landed, mission_pending(G), cruise_alt(Alt), not given_up_goal(G).
suggest(A, S, G) :- airborne, task_step(A, S, G), not given_up_goal(G).
suggest(report(infeasible(G, Why)), _, G) :- airborne, infeasible(G, Why), not given_up_goal(G).
suggest(A, S, G) :- airborne, mission_complete(G), return_step(A, S).
suggest(A, S, G) :- airborne, given_up_goal(G), return_step(A, S).

given_up(G, Why) :- reported(infeasible(G, Why)).
given_up_goal(G) :- given_up(G, _).

% Going home: the pad waypoint, then land on the pad below it.
return_step(land, _) :- at_home.
return_step(move_to(H), S) :- home(P), not at_waypoint(P), next_hop(S, P, H).

home(W) :- waypoint(W, pad).
at_home :- home(W), at_waypoint(W).

cruise_alt(A) :- param(cruise_alt_dm, A).
threshold(T) :- param(photo_threshold, T).

% ------------------------------------------------------------------ legal actions
% What is physically possible and allowed now. The clause order is also the order of the
% fallback (second choose_action rule) when no suggested step is legal.
legal_action(takeoff(Alt), _) :- landed, cruise_alt(Alt).
legal_action(report(F), _) :- finding(F), not reported(F).
legal_action(photo(O), _) :- airborne, object(O, _), in_camera_range(O).
legal_action(spray(B), _) :- airborne, at_waypoint(W), approach_of(B, W), sprayable(B).
legal_action(pickup(P), _) :- airborne, hands_free, object(P, package), not dropped(P), in_pickup_reach(P).
legal_action(drop(P), _) :- airborne, holding(P).
legal_action(move_to(W), S) :- airborne, waypoint(W, _), flyable(S, W).
legal_action(move_to(point(X, Y, Z)), _) :- airborne, local_hop(X, Y, Z).
legal_action(land, _) :- airborne, at_home.
legal_action(hover(T), _) :- airborne, hold_time(T).
legal_action(infeasible(_), _) :- landed.
legal_action(done, _) :- landed.

in_camera_range(O) :- distance(O, D), param(camera_range_dm, R), D =< R.

% Waiting in the air is a hover of a few seconds at a time (the tasks decide when to wait).
wait_step_s(3).
% ------------------------------------------------------------------ local hops
% A local hop: a straight move to a point (dm) at most hop_max away horizontally, at least
% min_hop_alt above the ground, whose leg (inflated by the drone's radius and the segment
% margin) misses every no-fly zone, and not a hop that collided, was blocked or timed out
% before. Obstacles on the leg are the drone's own check: the simulator refuses a blocked
% move (failed(move_to(point(X, Y, Z)), blocked)), and the kb then tries another point. Hops
% serve recovery: a package seen off its pickup point, a receiver that moved, a retake
% viewpoint; their points come from perceived positions, never from a known answer.
local_hop(X, Y, Z) :-
    drone_at(X0, Y0, _), hop_max(M), min_hop_alt(H), Z >= H,
    DX is X - X0, DY is Y - Y0, D2 is DX * DX + DY * DY, M2 is M * M, D2 =< M2,
    not hop_failed(point(X, Y, Z)),
    hop_clear_of_no_fly(X0, Y0, X, Y).

hop_max(200).
min_hop_alt(15).

hop_failed(P) :- failed(move_to(P), R), leg_failure(R).

% hop_clear_of_no_fly(X0, Y0, X1, Y1): the leg misses every no-fly zone's rectangle grown by
% the drone's radius and the segment margin (the separating-axis test for a segment and a
% box: both ends beyond one side, or all four corners strictly on one side of the line).
hop_clear_of_no_fly(X0, Y0, X1, Y1) :-
    findall(b(A, B, C, D), no_fly_rect(A, B, C, D), Bs),
    leg_misses_all(Bs, X0, Y0, X1, Y1).

no_fly_rect(A, B, C, D) :-
    zone(Z, no_fly), zone_box(Z, A0, B0, C0, D0, _), hop_margin(M),
    A is A0 - M, B is B0 - M, C is C0 + M, D is D0 + M.

hop_margin(M) :- param(drone_radius_dm, R), param(segment_margin_dm, G), M is R + G.

leg_misses_all([], _, _, _, _).
leg_misses_all([R | Rs], X0, Y0, X1, Y1) :-
    leg_misses(R, X0, Y0, X1, Y1), leg_misses_all(Rs, X0, Y0, X1, Y1).

leg_misses(b(A, _, _, _), X0, _, X1, _) :- X0 < A, X1 < A.
leg_misses(b(_, _, C, _), X0, _, X1, _) :- X0 > C, X1 > C.
leg_misses(b(_, B, _, _), _, Y0, _, Y1) :- Y0 < B, Y1 < B.
leg_misses(b(_, _, _, D), _, Y0, _, Y1) :- Y0 > D, Y1 > D.
leg_misses(b(A, B, C, D), X0, Y0, X1, Y1) :-
    side_of(X0, Y0, X1, Y1, A, B, S1), S1 > 0, side_of(X0, Y0, X1, Y1, A, D, S2), S2 > 0,
    side_of(X0, Y0, X1, Y1, C, B, S3), S3 > 0, side_of(X0, Y0, X1, Y1, C, D, S4), S4 > 0.
leg_misses(b(A, B, C, D), X0, Y0, X1, Y1) :-
    side_of(X0, Y0, X1, Y1, A, B, S1), S1 < 0, side_of(X0, Y0, X1, Y1, A, D, S2), S2 < 0,
    side_of(X0, Y0, X1, Y1, C, B, S3), S3 < 0, side_of(X0, Y0, X1, Y1, C, D, S4), S4 < 0.

side_of(X0, Y0, X1, Y1, PX, PY, S) :- S is (X1 - X0) * (PY - Y0) - (Y1 - Y0) * (PX - X0).

% horizontal_within(X0, Y0, X1, Y1, R): the two points are at most R apart horizontally.
horizontal_within(X0, Y0, X1, Y1, R) :-
    DX is X1 - X0, DY is Y1 - Y0, D2 is DX * DX + DY * DY, R2 is R * R, D2 =< R2.

% ------------------------------------------------------------------ retries and budgets
% How often an action was tried (tries/2 from memory; 0 when never), and whether another
% try is within its budget. An exhausted budget is a reason (infeasible/2), not a loop.
tried(A, N) :- tries(A, N).
tried(A, 0) :- not tried_once(A).
tried_once(A) :- tries(A, _).

within_budget(A, B) :- tried(A, N), N < B.
budget_spent(A, B) :- tries(A, N), N >= B.

% Any goal: a task action that failed on its last try, retry_budget tries in all.
infeasible(_, retries_spent(A)) :-
    last_result(failed(_)), last_action(A), task_action(A), retry_budget(B), budget_spent(A, B).

retry_budget(3).

task_action(photo(_)).
task_action(spray(_)).
task_action(pickup(_)).
task_action(drop(_)).
task_action(report(_)).

% Findings are reported only when established (see the task files).
finding(class(O, C)) :- confident_class(O, C).
finding(damaged(B)) :- building_checked(B), verdict(B, damaged(B)).
finding(safe(B)) :- building_checked(B), verdict(B, safe(B)).
finding(trespasser(V, Z)) :- believed_vehicle_in_zone(V, Z, _), zone(Z, no_driving).
finding(no_trespasser_seen(Z)) :- search_found_none(Z).
finding(unidentified(O, B)) :- no_confident_photo(O), out_of_views(O), best_confidence(O, B).
finding(infeasible(G, Why)) :- infeasible(G, Why).

% ------------------------------------------------------------------ waypoint roles
approach_of(B, W) :- waypoint(W, approach), serves(W, B).
pickup_of(P, W) :- waypoint(W, pickup), serves(W, P).
dropoff_of(R, W) :- waypoint(W, dropoff), serves(W, R).
viewpoint_of(B, W) :- waypoint(W, viewpoint), serves(W, B).
search_point_of(Z, W) :- waypoint(W, search), serves(W, Z).
standoff_of(O, Role, W) :- waypoint(W, Role), serves(W, O).

% Photographs by place. not_photographed_from(O, W) is tested positively: W is none of the
% places O was photographed from. (`not photographed_from(O, W)` negates photo_at/3 over
% the existential photo number; proving it false made the engine walk the photo table once
% per photo: 56,000 steps for one failing next_side/2 of the debris task with four photos.)
photo_places(O, Ws) :- findall(W, photo_at(O, _, W), Ws).
not_photographed_from(O, W) :- photo_places(O, Ws), not_in_list(W, Ws).

been_at(W) :- visited(W).
been_at(W) :- at_waypoint(W).

% ------------------------------------------------------------------ list helpers
list_length([], 0).
list_length([_ | T], N) :- list_length(T, M), N is M + 1.

max_of([X], X).
max_of([X, Y | T], M) :- max_of([Y | T], M1), bigger(X, M1, M).
bigger(X, Y, X) :- X >= Y.
bigger(X, Y, Y) :- X < Y.

in_list(X, [X | _]).
in_list(X, [_ | T]) :- in_list(X, T).

% not_in_list(X, L): the ground X is none of the ground elements of L (positively, with
% disequality: cheaper than `not in_list(X, L)` and never constructive).
not_in_list(_, []).
not_in_list(X, [Y | T]) :- X \= Y, not_in_list(X, T).

all_been_at([]).
all_been_at([W | Ws]) :- been_at(W), all_been_at(Ws).

all_below([], _).
all_below([P | Ps], T) :- P < T, all_below(Ps, T).

% ------------------------------------------------------------------ global constraints
% Redundant guards on the derived safety predicates: a model in which one of them is
% violated has no action at all, so the agent holds a safe state instead of acting.
% A bed with a person near it, debris on it, or already sprayed is never sprayable.
:- person_within(B, _, _), sprayable(B).
:- on_bed(_, B), sprayable(B).
:- sprayed(B), sprayable(B).
% A leg from the drone through a no-fly zone is never allowed (flyable/2 requires
% allowed_leg/2; every move_to starts at the drone, so this guards every flight flown;
% checking the legs from the drone only keeps the NMR check small).
:- drone(D), crosses_no_fly(D, B, _), allowed_leg(D, B).
% The drone never holds a package and has free hands at once.
:- holding(_), hands_free.
% A building is never reported both damaged and safe.
:- reported(damaged(B)), reported(safe(B)).

% ------------------------------------------------------------------ explanations
#pred safe_action(A, S) :: '@(A) is a safe action for @(S) (going home, landing or holding)'.
#pred hold_time(T) :: 'a hold lasts @(T) s'.
#pred given_up(G, Why) :: 'the goal @(G) was reported infeasible: @(Why)'.
#pred given_up_goal(G) :: 'the goal @(G) was given up as infeasible'.
#pred infeasible(G, Why) :: 'no correct plan reaches @(G): @(Why)'.
#pred local_hop(X, Y, Z) :: 'a short hop to (@(X), @(Y), @(Z)) dm is allowed'.
#pred hop_max(M) :: 'a local hop is at most @(M) dm long'.
#pred min_hop_alt(H) :: 'a local hop ends at least @(H) dm above the ground'.
#pred hop_failed(P) :: 'a hop to @(P) failed before'.
#pred hop_clear_of_no_fly(X0, Y0, X1, Y1) :: 'the hop from (@(X0), @(Y0)) to (@(X1), @(Y1)) misses every no-fly zone'.
#pred no_fly_rect(A, B, C, D) :: 'a no-fly zone covers (@(A), @(B)) to (@(C), @(D)) dm with the margin'.
#pred hop_margin(M) :: 'hops keep @(M) dm from no-fly zones'.
#pred leg_misses_all(Rs, X0, Y0, X1, Y1) :: 'the leg from (@(X0), @(Y0)) to (@(X1), @(Y1)) misses every one of @(Rs)'.
#pred leg_misses(R, X0, Y0, X1, Y1) :: 'the leg from (@(X0), @(Y0)) to (@(X1), @(Y1)) misses @(R)'.
#pred side_of(X0, Y0, X1, Y1, PX, PY, S) :: '(@(PX), @(PY)) is on side @(S) of the line through (@(X0), @(Y0)) and (@(X1), @(Y1))'.
#pred horizontal_within(X0, Y0, X1, Y1, R) :: '(@(X0), @(Y0)) and (@(X1), @(Y1)) are within @(R) dm horizontally'.
#pred retry_budget(B) :: 'a task action is tried at most @(B) times'.
#pred task_action(A) :: '@(A) is a task action'.
#pred tries(A, N) :: '@(A) was tried @(N) times'.
#pred tried(A, N) :: '@(A) was tried @(N) times'.
#pred tried_once(A) :: '@(A) was tried before'.
#pred within_budget(A, B) :: '@(A) may be tried again (budget @(B))'.
#pred budget_spent(A, B) :: 'the budget of @(B) tries of @(A) is spent'.
#pred settled(A) :: 'the effect of @(A) was confirmed by what the drone perceived next'.
#pred failed(A, Why) :: '@(A) failed (@(Why))'.
#pred rests_on(P, On) :: 'dropped @(P) came to rest on @(On)'.
#pred photo_lacks(O, N, L) :: 'photo @(N) of @(O) lacked a good view (@(L))'.
#pred drone_at(X, Y, Z) :: 'the drone is at (@(X), @(Y), @(Z)) dm'.
#pred position(O, X, Y, Z) :: '@(O) is seen at (@(X), @(Y), @(Z)) dm'.
#pred top(O, Z) :: 'the top of @(O) is @(Z) dm above the ground'.
#pred moving(O) :: '@(O) is moving'.
#pred near(O) :: '@(O) is near the drone'.
#pred list_length(L, N) :: '@(L) has @(N) elements'.
#pred max_of(L, M) :: 'the largest of @(L) is @(M)'.
#pred bigger(X, Y, M) :: 'the larger of @(X) and @(Y) is @(M)'.
#pred choose_action(A, S, G) :: '@(S) chooses @(A) for the goal @(G)'.
#pred suggest(A, S, G) :: '@(A) is the next step toward @(G)'.
#pred legal_action(A, S) :: '@(A) is possible and allowed for @(S) now'.
#pred task_step(A, S, G) :: '@(A) is the next step of the task @(G)'.
#pred return_step(A, S) :: '@(A) brings the drone home'.
#pred mission_complete(G) :: 'the mission @(G) is complete'.
#pred mission_pending(G) :: 'work remains for the mission @(G)'.
#pred in_list(X, L) :: '@(X) is in @(L)'.
#pred not_in_list(X, L) :: '@(X) is not in @(L)'.
#pred all_been_at(Ws) :: 'the drone has been at every one of @(Ws)'.
#pred all_below(Ps, T) :: 'every one of @(Ps) is below @(T)'.
#pred landed :: 'the drone is on the ground'.
#pred airborne :: 'the drone is flying'.
#pred at_waypoint(W) :: 'the drone is at waypoint @(W)'.
#pred at_home :: 'the drone is above its landing pad'.
#pred home(W) :: '@(W) is the waypoint above the landing pad'.
#pred cruise_alt(A) :: 'the cruise altitude is @(A) dm'.
#pred threshold(T) :: 'a photo needs confidence @(T) to be trusted'.
#pred param(N, V) :: 'the mission parameter @(N) is @(V)'.
#pred waypoint(W, R) :: 'waypoint @(W) has the role @(R)'.
#pred serves(W, T) :: 'waypoint @(W) serves @(T)'.
#pred object(O, K) :: '@(O) is of kind @(K)'.
#pred holding(P) :: 'the drone carries @(P)'.
#pred hands_free :: 'the drone carries nothing'.
#pred distance(O, D) :: '@(O) is @(D) dm from the drone'.
#pred in_camera_range(O) :: '@(O) is within camera range'.
#pred wait_step_s(T) :: 'the drone waits @(T) s at a time'.
#pred finding(F) :: '@(F) is an established finding'.
#pred reported(F) :: '@(F) has been reported'.
#pred visited(W) :: 'the drone has been at @(W)'.
#pred photo_places(O, Ws) :: '@(O) was photographed from @(Ws)'.
#pred not_photographed_from(O, W) :: '@(O) was not photographed from @(W) yet'.
#pred been_at(W) :: 'the drone has been at @(W)'.
#pred sprayed(B) :: '@(B) has been sprayed'.
#pred picked(P) :: 'package @(P) has been picked up'.
#pred dropped(P) :: 'package @(P) has been dropped'.
#pred on_bed(O, B) :: '@(O) lies on @(B)'.
#pred on_roof(O, B) :: '@(O) lies on the roof of @(B)'.
#pred person_within(B, P, D) :: '@(P) is @(D) dm from @(B), within the safety radius'.
#pred vehicle_in_zone(V, Z) :: 'vehicle @(V) is inside zone @(Z)'.
#pred zone(Z, K) :: 'zone @(Z) is of kind @(K)'.
#pred photo(O, N, C, P) :: 'photo @(N) of @(O) showed @(C) with confidence @(P)'.
#pred photo_at(O, N, W) :: 'photo @(N) of @(O) was taken at @(W)'.
#pred approach_of(B, W) :: '@(W) is the approach point of @(B)'.
#pred pickup_of(P, W) :: '@(W) is where @(P) is picked up'.
#pred dropoff_of(R, W) :: '@(W) is the drop-off point at @(R)'.
#pred viewpoint_of(B, W) :: '@(W) is a viewpoint on @(B)'.
#pred search_point_of(Z, W) :: '@(W) is a search point of @(Z)'.
#pred standoff_of(O, R, W) :: '@(W) is the @(R) point for @(O)'.
#pred now(T) :: 'the time is @(T) ds'.
#pred seen(O, T) :: '@(O) was last seen at @(T) ds'.
#pred believed_at(O, P, T) :: '@(O) was at @(P) when last seen, at @(T) ds'.
#pred believed_on_roof(O, B, T) :: '@(O) lay on the roof of @(B) when last seen, at @(T) ds'.
#pred believed_on_bed(O, B, T) :: '@(O) lay on @(B) when last seen, at @(T) ds'.
#pred believed_person_within(B, P, D, T) :: '@(P) was @(D) dm from @(B) when last seen, at @(T) ds'.
#pred believed_vehicle_in_zone(V, Z, T) :: 'vehicle @(V) was inside @(Z) when last seen, at @(T) ds'.
#pred surroundings_seen(B, T) :: 'the whole surroundings of @(B) were last in view at @(T) ds'.
