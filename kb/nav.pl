% vecsra knowledge base: navigation. The legs from the drone and their clearance come from
% the world (clear/2, blocked/3, crosses_no_fly/3); routes come from the agent's planner:
% A* over the roadmap built from the mission's map (its nodes are the mission's waypoints and
% generated points round the inflated footprints and no-fly zones, its edges the legs clear
% of them and of what the drone sees), which avoids the legs that failed before, for each
% task-relevant target T either route_hop(T, H, Cost), the first hop H of the cheapest
% route (length plus height change, dm), or no_route(T). The KB keeps the last word: it
% flies the hop only when the leg to it is flyable now. After each hop the next decision
% plans again from where the drone is, so a segment that becomes blocked, or a move that
% failed, changes the route at once.

% flyable(A, B): the straight flight from A to B is clear of obstacles, outside every no-fly
% zone, and not a leg that failed before. The permission is its own predicate so that the
% global constraint in agent.pl can guard it directly: the NMR check then proves
% `not allowed_leg(a, b)` for each segment through a no-fly zone from the small
% crosses_no_fly/3 table, instead of `not flyable(a, b)`, whose dual first proves
% `not clear(a, b)` by walking the whole clear/2 table (94% of every decision's steps).
flyable(A, B) :- clear(A, B), allowed_leg(A, B).
allowed_leg(A, B) :- not crosses_restricted(A, B), not avoided(A, B).

crosses_restricted(A, B) :- crosses_no_fly(A, B, _).

% A leg on which a move collided, was refused as blocked, or timed out is avoided, in both
% directions; from the drone's position, the target of a move that just failed is avoided
% too (the drone may be stopped in the middle of that leg).
avoided(A, B) :- failed_leg(A, B, R), leg_failure(R).
avoided(A, B) :- failed_leg(B, A, R), leg_failure(R).
avoided(D, W) :- failed_leg(A, W, R), leg_failure(R), at_waypoint(A), drone(D).
avoided(D, W) :- failed_leg(W, A, R), leg_failure(R), at_waypoint(A), drone(D).
avoided(D, W) :- last_result(failed(R)), leg_failure(R), last_action(move_to(W)), drone(D).
% (avoided/2 is only used under `not`: each body starts with the memory table that is
% usually empty, so the dual fails it at once instead of first enumerating the drone and
% its waypoint.)

leg_failure(collision).
leg_failure(blocked).
leg_failure(timeout).

% next_hop(S, T, H): the first waypoint H to fly to from the drone S on the way to waypoint
% T: the first hop of the shortest route to T, when the flight to it is allowed now.
next_hop(S, T, H) :- drone(S), route_hop(T, H, _), flyable(S, H).

% route_known(W): the drone is at W, or some route leads from it to W.
route_known(W) :- at_waypoint(W).
route_known(W) :- route_hop(W, _, _).

% all_no_route(Ws): no route leads from the drone to any waypoint of the list (each task
% uses it for the points it cannot do without: when a no-fly zone or the map closes them all,
% the task is infeasible, an answer instead of a search that cannot end).
all_no_route([]).
all_no_route([W | Ws]) :- no_route(W), all_no_route(Ws).

% go_to(S, T, A): the action that brings the drone from S closer to waypoint T
% (T itself must not be the waypoint the drone is at).
go_to(S, T, move_to(H)) :- not at_waypoint(T), next_hop(S, T, H).

#pred flyable(A, B) :: 'the flight from @(A) to @(B) is clear and outside every no-fly zone'.
#pred clear(A, B) :: 'nothing blocks the straight flight from @(A) to @(B)'.
#pred blocked(A, B, O) :: '@(O) blocks the straight flight from @(A) to @(B)'.
#pred allowed_leg(A, B) :: 'the flight from @(A) to @(B) is allowed: outside every no-fly zone and not avoided'.
#pred crosses_restricted(A, B) :: 'the flight from @(A) to @(B) crosses a no-fly zone'.
#pred crosses_no_fly(A, B, Z) :: 'the flight from @(A) to @(B) crosses the no-fly zone @(Z)'.
#pred avoided(A, B) :: 'the flight from @(A) to @(B) failed before and is avoided'.
#pred failed_leg(A, B, R) :: 'a flight from @(A) to @(B) failed (@(R))'.
#pred leg_failure(R) :: 'a @(R) makes a leg avoided'.
#pred next_hop(S, T, H) :: 'from @(S) the way to @(T) goes first to @(H)'.
#pred route_hop(T, H, C) :: 'the shortest route to @(T) goes first to @(H) (cost @(C) dm)'.
#pred no_route(T) :: 'no route leads from the drone to @(T)'.
#pred route_known(W) :: 'a route leads to @(W)'.
#pred all_no_route(Ws) :: 'no route leads from the drone to any of @(Ws)'.
#pred go_to(S, T, A) :: '@(A) brings the drone from @(S) toward @(T)'.
#pred segment(A, B, L) :: 'the segment from @(A) to @(B) is @(L) dm long'.
#pred last_action(A) :: 'the last action was @(A)'.
#pred last_result(R) :: 'the last action ended with @(R)'.
