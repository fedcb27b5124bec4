% vecsra knowledge base: object inspection, goal inspect(Object).
% inspect -> photograph (far standoff first, then closer) until a photo reaches the
% threshold -> report the class of the confident photo.
%
% Adaptive confidence: each photo says what its view lacked (photo_lacks/3: too_far,
% oblique, occluded). Once the standoffs are used, each retake is taken from a new
% viewpoint round the object (a local hop), chosen by what the last photo lacked: closer
% when it was too far, another side when the angle was oblique, higher when it was
% occluded. Past the photo budget, or with no viewpoint left, the drone reports
% unidentified(O, BestConfidence) instead of looping; the goal is then infeasible.

task_step(report(class(O, C)), _, inspect(O)) :- confident_class(O, C), not reported(class(O, C)).
task_step(report(unidentified(O, B)), _, inspect(O)) :-
    no_confident_photo(O), out_of_views(O), best_confidence(O, B), not reported(unidentified(O, B)).
task_step(A, S, inspect(O)) :- no_confident_photo(O), photo_step(A, S, O).

confident_class(O, C) :- photo(O, _, C, P), threshold(T), P >= T.
no_confident_photo(O) :- threshold(T), findall(P, photo(O, _, _, P), Ps), all_below(Ps, T).

% At the spot to photograph from: take the photo; otherwise fly there. Once the standoffs
% are used: take the photo at a retake viewpoint just reached, or hop to the next one.
% A target that moves is waited for (a bounded number of holds) before the photo is taken.
photo_step(hover(T), _, O) :- moving(O), hold_time(T), wait_budget(B), within_budget(hover(T), B).
photo_step(photo(O), _, O) :- photo_spot(O, W), at_waypoint(W), not moving(O).
photo_step(A, S, O) :- photo_spot(O, W), go_to(S, W, A).
photo_step(photo(O), _, O) :- standoffs_used(O), photos_left(O), at_retake_view(O), not moving(O).
photo_step(move_to(P), _, O) :- standoffs_used(O), photos_left(O), next_view(O, P).

% The spot: the far standoff while no photo was taken from it; then the near standoff
% (closer). With only one of the two standoffs, photos are taken there. Each standoff is
% used once; retakes go to new viewpoints.
photo_spot(O, W) :- standoff_of(O, standoff_far, W), not_photographed_from(O, W).
photo_spot(O, W) :- standoff_of(O, standoff_near, W), far_spot_used(O), not_photographed_from(O, W).
photo_spot(O, W) :- standoff_of(O, standoff_near, W), no_standoff(O, standoff_far), not_photographed_from(O, W).
photo_spot(O, W) :- standoff_of(O, standoff_far, W), no_standoff(O, standoff_near), not_photographed_from(O, W).

far_spot_used(O) :- standoff_of(O, standoff_far, W), photographed_from(O, W).
no_standoff(O, Role) :- findall(W, standoff_of(O, Role, W), []).
photographed_from(O, W) :- photo_at(O, _, W).

% Every standoff of O was photographed from (with none, O has been photographed at all).
standoffs_used(O) :- photo_count(O, N), N > 0, findall(W, standoff_of(O, _, W), Ws), all_photographed_from(O, Ws).
all_photographed_from(_, []).
all_photographed_from(O, [W | Ws]) :- photographed_from(O, W), all_photographed_from(O, Ws).

photo_count(O, N) :- findall(P, photo(O, _, _, P), Ps), list_length(Ps, N).
photos_left(O) :- photo_count(O, N), photo_budget(B), N < B.
photo_budget(6).

best_confidence(O, B) :- findall(P, photo(O, _, _, P), Ps), max_of(Ps, B).

% The last photo lacked L.
last_lack(O, L) :- photo_count(O, N), photo_lacks(O, N, L).

% The drone just reached a retake viewpoint of O (and took no photo since: the last
% action was the hop).
at_retake_view(O) :- last_action(move_to(P)), last_result(done), view_of(O, _, P).

% Viewpoints round O: on each side (east, north, west, south) at 5 m and 1.5 m above its
% top (side), at 3 m (close), or at 5 m and 4 m above its top (high). Points come from the
% object's perceived position and top.
view_of(O, K, P) :- ring(DX, DY), view_point_of(O, K, DX, DY, P).
% (Retakes follow a photo: joining photo/4 keeps the slicer from sending every object's
% position for the findall in out_of_views/1.)
view_point(O, DX, DY, D, H, point(X, Y, Z)) :-
    photo(O, 1, _, _), position(O, OX, OY, _), top(O, T), X is OX + DX * D, Y is OY + DY * D, Z is T + H.
ring(1, 0).
ring(0, 1).
ring(-1, 0).
ring(0, -1).

% The next viewpoint: not tried yet, a legal hop, of the kind the last photo asks for
% (taken from where the drone is now): too far, closer on the same side; oblique, another
% side; occluded, higher on the same side, else another side; lacking nothing (noise),
% closer on the same side; then any viewpoint left.
next_view(O, P) :- last_lack(O, too_far), drone_side(O, DX, DY), open_view(O, close, DX, DY, P).
next_view(O, P) :- last_lack(O, oblique), drone_side(O, SX, SY), ring(DX, DY), other_side(SX, SY, DX, DY), open_view(O, side, DX, DY, P).
next_view(O, P) :- last_lack(O, occluded), drone_side(O, DX, DY), open_view(O, high, DX, DY, P).
next_view(O, P) :- last_lack(O, occluded), drone_side(O, SX, SY), ring(DX, DY), other_side(SX, SY, DX, DY), open_view(O, side, DX, DY, P).
next_view(O, P) :- last_lacked_nothing(O), drone_side(O, DX, DY), open_view(O, close, DX, DY, P).
next_view(O, P) :- ring(DX, DY), open_view(O, _, DX, DY, P).
open_view(O, K, P) :- ring(DX, DY), open_view(O, K, DX, DY, P).
open_view(O, K, DX, DY, point(X, Y, Z)) :-
    view_point_of(O, K, DX, DY, point(X, Y, Z)), not tried_once(move_to(point(X, Y, Z))), local_hop(X, Y, Z).

view_point_of(O, close, DX, DY, P) :- view_point(O, DX, DY, 30, 15, P).
view_point_of(O, side, DX, DY, P) :- view_point(O, DX, DY, 50, 15, P).
view_point_of(O, high, DX, DY, P) :- view_point(O, DX, DY, 50, 40, P).

last_lacked_nothing(O) :- photo_count(O, N), findall(L, photo_lacks(O, N, L), []).

% The side of O the drone is on: the ring direction nearest to the drone's bearing.
drone_side(O, S, 0) :- drone_at(X, Y, _), position(O, OX, OY, _), DX is X - OX, DY is Y - OY, AX is abs(DX), AY is abs(DY), AX >= AY, sign_of(DX, S).
drone_side(O, 0, S) :- drone_at(X, Y, _), position(O, OX, OY, _), DX is X - OX, DY is Y - OY, AX is abs(DX), AY is abs(DY), AX < AY, sign_of(DY, S).
sign_of(V, 1) :- V >= 0.
sign_of(V, -1) :- V < 0.
other_side(SX, _, DX, _) :- SX \= DX.
other_side(SX, SY, SX, DY) :- SY \= DY.

% No retake is left: the photo budget is spent, or every viewpoint was tried.
out_of_views(O) :- photo_count(O, N), photo_budget(B), N >= B.
out_of_views(O) :- standoffs_used(O), findall(P, open_view(O, _, P), []).

infeasible(inspect(O), unidentified(O, B)) :- reported(unidentified(O, B)).
% No standoff of the object can be reached (a no-fly zone covers them all): no photo can be
% taken.
infeasible(inspect(O), unreachable(O)) :-
    no_confident_photo(O), findall(W, standoff_of(O, _, W), [W1 | Ws]), all_no_route([W1 | Ws]).
infeasible(inspect(O), target_moving(O)) :- no_confident_photo(O), moving(O), hold_time(T), wait_budget(B), budget_spent(hover(T), B).

mission_complete(inspect(O)) :- confident_class(O, C), reported(class(O, C)).
mission_pending(inspect(O)) :- no_confident_photo(O).
mission_pending(inspect(O)) :- confident_class(O, C), not reported(class(O, C)).

#pred confident_class(O, C) :: 'a photo shows @(O) is a @(C) with enough confidence'.
#pred no_confident_photo(O) :: 'no photo of @(O) is confident enough'.
#pred photo_step(A, S, O) :: '@(A) is the next step to photograph @(O)'.
#pred photo_spot(O, W) :: '@(O) is to be photographed from @(W)'.
#pred far_spot_used(O) :: '@(O) was photographed from its far standoff'.
#pred no_standoff(O, R) :: '@(O) has no @(R) point'.
#pred photographed_from(O, W) :: '@(O) was photographed from @(W)'.
#pred standoffs_used(O) :: '@(O) was photographed from each of its standoffs'.
#pred all_photographed_from(O, Ws) :: '@(O) was photographed from each of @(Ws)'.
#pred photo_count(O, N) :: '@(N) photos of @(O) were taken'.
#pred photos_left(O) :: 'the photo budget of @(O) is not spent'.
#pred photo_budget(B) :: 'an object is photographed at most @(B) times'.
#pred best_confidence(O, B) :: 'the best photo of @(O) had confidence @(B)'.
#pred last_lack(O, L) :: 'the last photo of @(O) lacked a good view (@(L))'.
#pred at_retake_view(O) :: 'the drone has just reached a retake viewpoint of @(O)'.
#pred view_of(O, K, P) :: '@(P) is a @(K) viewpoint of @(O)'.
#pred view_point(O, DX, DY, D, H, P) :: '@(P) is @(D) dm from @(O) toward (@(DX), @(DY)), @(H) dm above its top'.
#pred ring(DX, DY) :: '(@(DX), @(DY)) is a side to look from'.
#pred next_view(O, P) :: '@(P) is the next viewpoint to photograph @(O) from'.
#pred open_view(O, K, DX, DY, P) :: '@(P) is a @(K) viewpoint of @(O) toward (@(DX), @(DY)), not tried yet and a local hop away'.
#pred view_point_of(O, K, DX, DY, P) :: '@(P) is the @(K) viewpoint of @(O) toward (@(DX), @(DY))'.
#pred last_lacked_nothing(O) :: 'the last photo of @(O) lacked nothing: its doubt was noise'.
#pred drone_side(O, DX, DY) :: 'the drone is on the (@(DX), @(DY)) side of @(O)'.
#pred sign_of(V, S) :: 'the sign of @(V) is @(S)'.
#pred other_side(SX, SY, DX, DY) :: '(@(DX), @(DY)) is another side than (@(SX), @(SY))'.
#pred open_view(O, K, P) :: '@(P) is a @(K) viewpoint of @(O) not tried yet and a local hop away'.
#pred out_of_views(O) :: 'no retake of @(O) is left'.
