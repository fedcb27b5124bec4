% vecsra knowledge base: package delivery, goal deliver(Package, Receiver).
% deliver -> retrieve (move to the pickup, pick up) -> hand over (move to the drop-off, drop).
%
% Effects are checked against perception: the package is picked up where it is seen (a
% local hop above it when it lies off its pickup point, a search round the pickup point
% when it is not seen), the receiver must be seen in reach before the drop, and the
% delivery is complete only when the package came to rest on the receiver (rests_on/2).
% What cannot be done is an answer (infeasible/2), not a loop.

task_step(A, S, deliver(P, R)) :- holding(P), hand_over_step(A, S, P, R).
task_step(A, S, deliver(P, R)) :- hands_free, not dropped(P), retrieve_step(A, S, P), target_reachable(R).

% Retrieve: with the package in reach, pick it up (within the retry budget); at the pickup
% point (or after a hop) with the package seen elsewhere near, hop above it; not seen
% there, search round the pickup point; otherwise fly toward the pickup point.
retrieve_step(pickup(P), _, P) :- in_pickup_reach(P), retry_budget(B), within_budget(pickup(P), B).
retrieve_step(move_to(point(X, Y, Z)), _, P) :-
    at_pickup_area(P), seen_off_reach(P), position(P, X, Y, _), drone_at(_, _, Z).
retrieve_step(move_to(Q), _, P) :- at_pickup_area(P), not seen(P), search_point(P, Q), not tried_once(move_to(Q)).
retrieve_step(A, S, P) :- pickup_of(P, W), go_to(S, W, A).

% The drone is at the pickup point, or at a point it hopped to from there.
at_pickup_area(P) :- pickup_of(P, W), at_waypoint(W).
at_pickup_area(P) :- pickup_of(P, W), visited(W), last_action(move_to(point(_, _, _))), not at_any_waypoint.
at_any_waypoint :- at_waypoint(_).

% (Joined with the package's object fact, so that the slicer keeps only packages'
% positions for `not seen(P)`, not every object's.)
seen(P) :- object(P, package), position(P, _, _, _).
% Seen out of the winch's reach (positively: horizontally beyond it, or the drone's
% underside outside the height band above the package's top).
seen_off_reach(P) :-
    drone_at(X, Y, _), position(P, PX, PY, _), param(pickup_reach_dm, R0), R is R0 - 2,
    horizontal_beyond(X, Y, PX, PY, R).
seen_off_reach(P) :-
    drone_at(_, _, Z), position(P, _, _, _), top(P, T), param(drone_radius_dm, DR),
    param(pickup_max_height_dm, HM), V is Z - DR - T, outside_band(V, 0, HM).

horizontal_beyond(X0, Y0, X1, Y1, R) :-
    DX is X1 - X0, DY is Y1 - Y0, D2 is DX * DX + DY * DY, R2 is R * R, D2 > R2.
outside_band(V, Lo, _) :- V < Lo.
outside_band(V, _, Hi) :- V > Hi.

% In reach of the winch: horizontally within pickup_reach (less 2 dm for rounding) of the
% package's perceived centre, and the drone's underside 0 to pickup_max_height above its top.
in_pickup_reach(P) :-
    drone_at(X, Y, Z), position(P, PX, PY, _), top(P, T),
    param(pickup_reach_dm, R0), R is R0 - 2, horizontal_within(X, Y, PX, PY, R),
    param(drone_radius_dm, DR), param(pickup_max_height_dm, HM),
    V is Z - DR - T, V >= 0, V =< HM.

% Search points round the pickup point (4 m to each side, at the pickup point's height),
% tried in order; the package not seen after all of them is not found.
search_point(P, point(X, Y, Z)) :-
    waypoint(W, pickup), serves(W, P), position(W, X0, Y0, Z), search_offset(DX, DY),
    X is X0 + DX, Y is Y0 + DY.
search_offset(40, 0).
search_offset(0, 40).
search_offset(-40, 0).
search_offset(0, -40).
searched_all(P) :- findall(Q, open_search_point(P, Q), []).
open_search_point(P, Q) :- search_point(P, Q), not tried_once(move_to(Q)).

% Hand over: the receiver seen in reach and at rest, drop; in reach but moving, wait for it
% (a bounded number of holds); at the drop-off (or after a hop) with the receiver seen at
% rest elsewhere within a hop, hop above it; otherwise fly toward the drop-off point.
hand_over_step(drop(P), _, P, R) :- receiver_in_reach(R), not moving(R), retry_budget(B), within_budget(drop(P), B).
hand_over_step(hover(T), _, _, R) :- receiver_in_reach(R), moving(R), hold_time(T), wait_budget(B), within_budget(hover(T), B).
hand_over_step(hover(T), _, _, R) :- at_dropoff_area(R), moving(R), hold_time(T), wait_budget(B), within_budget(hover(T), B).
hand_over_step(move_to(point(X, Y, Z)), _, _, R) :-
    at_dropoff_area(R), receiver_off_reach(R), not moving(R), receiver_hop(R, X, Y, Z).
hand_over_step(A, S, _, R) :- dropoff_of(R, W), go_to(S, W, A).

at_dropoff_area(R) :- dropoff_of(R, W), at_waypoint(W).
at_dropoff_area(R) :- dropoff_of(R, W), visited(W), last_action(move_to(point(_, _, _))), not at_any_waypoint.

% In reach: the receiver is near the drone (near/1) and the drone is above its top.
receiver_in_reach(R) :- near(R), drone_at(X, Y, Z), position(R, RX, RY, _), top(R, T), Z > T, horizontal_within(X, Y, RX, RY, 20).
% Not in reach (positively): not near, or not below the drone.
receiver_off_reach(R) :- dropoff_of(R, _), not near(R).
receiver_off_reach(R) :- near(R), drone_at(X, Y, _), position(R, RX, RY, _), horizontal_beyond(X, Y, RX, RY, 20).
receiver_off_reach(R) :- near(R), drone_at(_, _, Z), top(R, T), Z =< T.

% Above the receiver's perceived centre, 3.4 m over its top (the drop-off's own clearance
% over a truck), when that is a local hop from here.
receiver_hop(R, X, Y, Z) :- serves(_, R), position(R, X, Y, _), top(R, T), Z is T + 34, local_hop(X, Y, Z).

wait_budget(5).

% Some route leads to the receiver's drop-off point (or the drone is there).
target_reachable(R) :- dropoff_of(R, W), route_known(W).

% Why a delivery cannot be done.
infeasible(deliver(P, R), unreachable(W)) :- not dropped(P), dropoff_of(R, W), no_leg_into(W).
infeasible(deliver(P, _), not_found(P)) :- hands_free, not dropped(P), at_pickup_area(P), not seen(P), searched_all(P).
infeasible(deliver(P, _), unreachable(P)) :- hands_free, not dropped(P), at_pickup_area(P), seen_off_reach(P), hop_to_package_failed(P).
infeasible(deliver(P, R), receiver_left(R)) :- holding(P), at_dropoff_area(R), receiver_off_reach(R), not moving(R), no_receiver_hop(R).
infeasible(deliver(P, R), receiver_moving(R)) :- holding(P), moving(R), hold_time(T), wait_budget(B), budget_spent(hover(T), B).
infeasible(deliver(P, R), no_route(W)) :- airborne, holding(P), dropoff_of(R, W), not at_waypoint(W), not at_dropoff_area(R), no_route(W).
infeasible(deliver(P, _), no_route(W)) :- airborne, hands_free, not dropped(P), pickup_of(P, W), not at_waypoint(W), not at_pickup_area(P), no_route(W).
infeasible(deliver(P, R), missed(R, On)) :- dropped(P), rests_on(P, On), On \= R.

no_leg_into(W) :- no_route(W).
no_receiver_hop(R) :- findall(X, receiver_hop(R, X, _, _), []).
hop_to_package_failed(P) :- position(P, X, Y, _), drone_at(_, _, Z), hop_failed(point(X, Y, Z)).

mission_complete(deliver(P, R)) :- dropped(P), hands_free, rests_on(P, R).
mission_pending(deliver(P, _)) :- not dropped(P).
mission_pending(deliver(P, _)) :- holding(P).

#pred retrieve_step(A, S, P) :: '@(A) is the next step to retrieve @(P)'.
#pred hand_over_step(A, S, P, R) :: '@(A) is the next step to hand @(P) over to @(R)'.
#pred at_pickup_area(P) :: 'the drone is at the pickup point of @(P), or hopped from it'.
#pred at_any_waypoint :: 'the drone is at a waypoint'.
#pred seen(P) :: '@(P) is seen'.
#pred seen_off_reach(P) :: '@(P) is seen, but not within reach of the winch'.
#pred horizontal_beyond(X0, Y0, X1, Y1, R) :: '(@(X0), @(Y0)) and (@(X1), @(Y1)) are more than @(R) dm apart horizontally'.
#pred outside_band(V, Lo, Hi) :: '@(V) is outside @(Lo) to @(Hi)'.
#pred receiver_off_reach(R) :: '@(R) is not right below the drone'.
#pred in_pickup_reach(P) :: '@(P) is within reach of the winch'.
#pred search_point(P, Q) :: '@(Q) is a point to search for @(P)'.
#pred search_offset(DX, DY) :: 'search @(DX), @(DY) dm from the pickup point'.
#pred searched_all(P) :: 'every search point for @(P) was tried'.
#pred open_search_point(P, Q) :: '@(Q) is a search point for @(P) not tried yet'.
#pred at_dropoff_area(R) :: 'the drone is at the drop-off point of @(R), or hopped from it'.
#pred receiver_in_reach(R) :: '@(R) is seen right below the drone'.
#pred receiver_hop(R, X, Y, Z) :: '(@(X), @(Y), @(Z)) dm above @(R) is a local hop away'.
#pred wait_budget(B) :: 'the drone waits at most @(B) times for a moving receiver'.
#pred target_reachable(R) :: 'a route leads to the drop-off point of @(R)'.
#pred no_leg_into(W) :: 'no allowed flight leads into @(W)'.
#pred no_receiver_hop(R) :: 'no local hop leads above @(R)'.
#pred hop_to_package_failed(P) :: 'the hop above @(P) failed'.
