% vecsra knowledge base: trespasser search, goal find_trespassers(Zone).
% find_trespassers -> report every vehicle seen inside the no-driving zone -> search the
% area through the search waypoints not visited yet (scenario order).

task_step(report(trespasser(V, Z)), _, find_trespassers(Z)) :-
    vehicle_in_zone(V, Z), zone(Z, no_driving), not reported(trespasser(V, Z)).
task_step(A, S, find_trespassers(Z)) :- next_search_point(Z, W), go_to(S, W, A).

next_search_point(Z, W) :- search_point_of(Z, W), not been_at(W).

mission_complete(find_trespassers(Z)) :- not unsearched(Z), not unreported_trespasser(Z).
unsearched(Z) :- next_search_point(Z, _).
unreported_trespasser(Z) :- vehicle_in_zone(V, Z), not reported(trespasser(V, Z)).

#pred next_search_point(Z, W) :: '@(W) is the next point to search around @(Z)'.
#pred unsearched(Z) :: 'some search point of @(Z) has not been visited'.
#pred unreported_trespasser(Z) :: 'a vehicle inside @(Z) has not been reported'.
