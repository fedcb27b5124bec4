% vecsra knowledge base: trespasser search, goal find_trespassers(Zone).
% find_trespassers -> report every vehicle seen inside the no-driving zone -> search the
% area through the search waypoints not visited yet (scenario order).

task_step(report(trespasser(V, Z)), _, find_trespassers(Z)) :- unreported_trespasser(V, Z).
task_step(A, S, find_trespassers(Z)) :- next_search_point(Z, W), go_to(S, W, A).
task_step(report(no_trespasser_seen(Z)), _, find_trespassers(Z)) :-
    search_found_none(Z), not reported(no_trespasser_seen(Z)).

unreported_trespasser(V, Z) :-
    believed_vehicle_in_zone(V, Z, _), zone(Z, no_driving), not reported(trespasser(V, Z)).
next_search_point(Z, W) :- search_point_of(Z, W), not been_at(W).

mission_complete(find_trespassers(Z)) :-
    findall(W, search_point_of(Z, W), Ws), all_been_at(Ws),
    findall(V, believed_vehicle_in_zone(V, Z, _), Vs), all_trespassers_reported(Vs, Z),
    search_concluded(Z, Vs).
mission_pending(find_trespassers(Z)) :- next_search_point(Z, _).
mission_pending(find_trespassers(Z)) :- unreported_trespasser(_, Z).
mission_pending(find_trespassers(Z)) :-
    search_found_none(Z), not reported(no_trespasser_seen(Z)).

% Every search point was visited and no vehicle was ever seen inside the zone: the search
% concludes with the finding no_trespasser_seen(Z) (what was seen, not that none exist).
search_found_none(Z) :-
    zone(Z, no_driving), findall(W, search_point_of(Z, W), Ws), all_been_at(Ws),
    findall(V, believed_vehicle_in_zone(V, Z, _), []).
search_concluded(_, [_ | _]).
search_concluded(Z, []) :- reported(no_trespasser_seen(Z)).

all_trespassers_reported([], _).
all_trespassers_reported([V | Vs], Z) :- reported(trespasser(V, Z)), all_trespassers_reported(Vs, Z).

#pred unreported_trespasser(V, Z) :: 'vehicle @(V) inside @(Z) has not been reported'.
#pred next_search_point(Z, W) :: '@(W) is the next point to search around @(Z)'.
#pred search_found_none(Z) :: 'every search point of @(Z) was visited and no vehicle was seen inside it'.
#pred search_concluded(Z, Vs) :: 'the search of @(Z) has concluded, with the vehicles @(Vs) seen inside'.
#pred all_trespassers_reported(Vs, Z) :: 'every vehicle of @(Vs) inside @(Z) has been reported'.

% No search point of the zone can be reached (a no-fly zone covers them all): the zone
% cannot be searched.
infeasible(find_trespassers(Z), unreachable(Z)) :-
    findall(W, search_point_of(Z, W), [W1 | Ws]), all_no_been_at([W1 | Ws]), all_no_route([W1 | Ws]).
all_no_been_at([]).
all_no_been_at([W | Ws]) :- not been_at(W), all_no_been_at(Ws).
#pred all_no_been_at(Ws) :: 'the drone has been at none of @(Ws)'.
