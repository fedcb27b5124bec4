% vecsra knowledge base: trespasser search, goal find_trespassers(Zone).
% find_trespassers -> report every vehicle seen inside the no-driving zone -> search the
% area through the search waypoints not visited yet (scenario order).

task_step(report(trespasser(V, Z)), _, find_trespassers(Z)) :- unreported_trespasser(V, Z).
task_step(A, S, find_trespassers(Z)) :- next_search_point(Z, W), go_to(S, W, A).

unreported_trespasser(V, Z) :-
    vehicle_in_zone(V, Z), zone(Z, no_driving), not reported(trespasser(V, Z)).
next_search_point(Z, W) :- search_point_of(Z, W), not been_at(W).

mission_complete(find_trespassers(Z)) :-
    findall(W, search_point_of(Z, W), Ws), all_been_at(Ws),
    findall(V, vehicle_in_zone(V, Z), Vs), all_trespassers_reported(Vs, Z).
mission_pending(find_trespassers(Z)) :- next_search_point(Z, _).
mission_pending(find_trespassers(Z)) :- unreported_trespasser(_, Z).

all_trespassers_reported([], _).
all_trespassers_reported([V | Vs], Z) :- reported(trespasser(V, Z)), all_trespassers_reported(Vs, Z).

#pred unreported_trespasser(V, Z) :: 'vehicle @(V) inside @(Z) has not been reported'.
#pred next_search_point(Z, W) :: '@(W) is the next point to search around @(Z)'.
#pred all_trespassers_reported(Vs, Z) :: 'every vehicle of @(Vs) inside @(Z) has been reported'.
