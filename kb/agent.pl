% vecsra knowledge base: the decision pattern, the mission layers, what is legal, and the
% global safety constraints. Facts are described in docs/kb.md. Plain s(CASP) 1.1.4: no
% member/2, no ==, =:=, @<, ;, ->, \+ or !.
%
% Query, each decision:   ?- choose_action(A, State, Goal).
%   State is the drone's id (the start node of the segments from the drone's position);
%   Goal is the scenario's goal term. The first answer's A is the action.

% ------------------------------------------------------------------ the paper's pattern
% A suggested step that is legal; otherwise any legal action.
choose_action(A, S, G) :- suggest(A, S, G), legal_action(A, S).
choose_action(A, S, _) :- legal_action(A, S).

% ------------------------------------------------------------------ mission layers
% Landed with the mission complete: stop. Landed with work pending: take off. In the air:
% the next step of the task; once the task is complete, fly home and land.
% Each task defines mission_complete(G) and mission_pending(G) positively (no negation over
% an existential variable of a joined body: such negations make constructive negation
% enumerate whole fact tables; lists from findall/3 are walked instead).
suggest(done, _, G) :- landed, mission_complete(G).
suggest(takeoff(Alt), _, G) :- landed, mission_pending(G), cruise_alt(Alt).
suggest(A, S, G) :- airborne, task_step(A, S, G).
suggest(A, S, G) :- airborne, mission_complete(G), return_step(A, S).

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
legal_action(pickup(P), _) :- airborne, hands_free, at_waypoint(W), pickup_of(P, W), object(P, package), not dropped(P).
legal_action(drop(P), _) :- airborne, holding(P).
legal_action(move_to(W), S) :- airborne, waypoint(W, _), flyable(S, W).
legal_action(land, _) :- airborne, at_home.
legal_action(hover(T), _) :- airborne, wait_step_s(T).
legal_action(done, _) :- landed.

in_camera_range(O) :- distance(O, D), param(camera_range_dm, R), D =< R.

% Waiting in the air is a hover of a few seconds at a time (the tasks decide when to wait).
wait_step_s(3).

% Findings are reported only when established (see the task files).
finding(class(O, C)) :- confident_class(O, C).
finding(damaged(B)) :- building_checked(B), verdict(B, damaged(B)).
finding(safe(B)) :- building_checked(B), verdict(B, safe(B)).
finding(trespasser(V, Z)) :- believed_vehicle_in_zone(V, Z, _), zone(Z, no_driving).
finding(no_trespasser_seen(Z)) :- search_found_none(Z).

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
