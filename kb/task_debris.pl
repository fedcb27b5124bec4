% vecsra knowledge base: building debris detection, goal check_debris(Buildings).
% check_debris -> for each building in order: circle it (viewpoints in scenario order),
% photographing it from each side -> report damaged(B) if debris lies on it, else safe(B).

task_step(A, S, check_debris(Bs)) :- first_unreported(Bs, B), building_step(A, S, B).

first_unreported([B | _], B) :- not building_reported(B).
first_unreported([B | Bs], C) :- building_reported(B), first_unreported(Bs, C).

building_reported(B) :- reported(damaged(B)).
building_reported(B) :- reported(safe(B)).

building_step(photo(B), _, B) :- at_waypoint(W), viewpoint_of(B, W), not_photographed_from(B, W).
building_step(A, S, B) :- next_side(B, W), go_to(S, W, A).
building_step(report(F), _, B) :- building_checked(B), verdict(B, F).

% The sides of B are its viewpoints in scenario order; the next side is the first one not
% photographed from yet.
sides_of(B, Ws) :- findall(W, viewpoint_of(B, W), Ws).
next_side(B, W) :- sides_of(B, Ws), first_pending_side(Ws, B, W).
first_pending_side([W | _], B, W) :- not_photographed_from(B, W).
first_pending_side([W | Ws], B, X) :- side_done(B, W), first_pending_side(Ws, B, X).
side_done(B, W) :- photo_at(B, _, W).
building_checked(B) :- sides_of(B, [W | Ws]), all_sides_done([W | Ws], B).
all_sides_done([], _).
all_sides_done([W | Ws], B) :- side_done(B, W), all_sides_done(Ws, B).

% Damage evidence: a debris object on the roof, or a confident photo of damage.
verdict(B, damaged(B)) :- damage_evidence(B, [_ | _]).
verdict(B, safe(B)) :- damage_evidence(B, []), assumed_intact(B).
damage_evidence(B, Es) :- findall(E, evidence(B, E), Es).
evidence(B, O) :- believed_on_roof(O, B, _), object(O, debris).
% No evidence is not proof: B counts as intact only once it was looked at from every
% viewpoint round it (circling), and the explanation says so.
assumed_intact(B) :- building_checked(B).
evidence(B, photo(N)) :- photo(B, N, damaged_building, P), threshold(T), P >= T.

mission_complete(check_debris(Bs)) :- all_reported(Bs).
mission_pending(check_debris(Bs)) :- first_unreported(Bs, _).
all_reported([]).
all_reported([B | Bs]) :- building_reported(B), all_reported(Bs).

#pred first_unreported(Bs, B) :: '@(B) is the first building of @(Bs) not yet reported'.
#pred building_reported(B) :: 'the state of @(B) has been reported'.
#pred building_step(A, S, B) :: '@(A) is the next step to check @(B)'.
% A building none of whose viewpoints can be reached (a no-fly zone covers them all) cannot
% be checked: the goal is infeasible, and the answer names the building.
infeasible(check_debris(Bs), unreachable(B)) :- unreachable_building(Bs, B).
unreachable_building([B | _], B) :-
    sides_of(B, [W | Ws]), all_no_route([W | Ws]), not building_reported(B).
unreachable_building([_ | Bs], B) :- unreachable_building(Bs, B).

#pred unreachable_building(Bs, B) :: 'no viewpoint of @(B), one of @(Bs), can be reached'.
#pred sides_of(B, Ws) :: 'the viewpoints around @(B) are @(Ws)'.
#pred next_side(B, W) :: '@(B) is still to be photographed from @(W)'.
#pred first_pending_side(Ws, B, W) :: '@(W) is the first of @(Ws) from which @(B) is not photographed'.
#pred side_done(B, W) :: '@(B) was photographed from @(W)'.
#pred building_checked(B) :: '@(B) was photographed from every side'.
#pred all_sides_done(Ws, B) :: '@(B) was photographed from each of @(Ws)'.
#pred verdict(B, F) :: 'the finding for @(B) is @(F)'.
#pred damage_evidence(B, Es) :: 'the evidence of damage to @(B) is @(Es)'.
#pred evidence(B, E) :: '@(E) shows damage to @(B)'.
#pred assumed_intact(B) :: 'assuming @(B) is intact: no debris was seen on it from any of its viewpoints'.
#pred all_reported(Bs) :: 'every building of @(Bs) has been reported'.
