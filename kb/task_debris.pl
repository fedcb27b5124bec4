% vecsra knowledge base: building debris detection, goal check_debris(Buildings).
% check_debris -> for each building in order: circle it (viewpoints in scenario order),
% photographing it from each side -> report damaged(B) if debris lies on it, else safe(B).

task_step(A, S, check_debris(Bs)) :- first_unreported(Bs, B), building_step(A, S, B).

first_unreported([B | _], B) :- not building_reported(B).
first_unreported([B | Bs], C) :- building_reported(B), first_unreported(Bs, C).

building_reported(B) :- reported(damaged(B)).
building_reported(B) :- reported(safe(B)).

building_step(photo(B), _, B) :- at_waypoint(W), viewpoint_of(B, W), not side_done(B, W).
building_step(A, S, B) :- next_side(B, W), go_to(S, W, A).
building_step(report(F), _, B) :- building_checked(B), verdict(B, F).

% The next side: the first viewpoint of B (scenario order) not photographed from yet.
next_side(B, W) :- viewpoint_of(B, W), not side_done(B, W).
side_done(B, W) :- photo_at(B, _, W).
building_checked(B) :- viewpoint_of(B, _), not side_pending(B).
side_pending(B) :- next_side(B, _).

verdict(B, damaged(B)) :- debris_on(B).
verdict(B, safe(B)) :- not debris_on(B).

% Debris on a building: a debris object on its roof, or a confident photo of damage.
debris_on(B) :- on_roof(O, B), object(O, debris).
debris_on(B) :- photo(B, _, damaged_building, P), threshold(T), P >= T.

mission_complete(check_debris(Bs)) :- all_reported(Bs).
all_reported([]).
all_reported([B | Bs]) :- building_reported(B), all_reported(Bs).

#pred first_unreported(Bs, B) :: '@(B) is the first building of @(Bs) not yet reported'.
#pred building_reported(B) :: 'the state of @(B) has been reported'.
#pred building_step(A, S, B) :: '@(A) is the next step to check @(B)'.
#pred next_side(B, W) :: '@(B) is still to be photographed from @(W)'.
#pred side_done(B, W) :: '@(B) was photographed from @(W)'.
#pred side_pending(B) :: 'some side of @(B) is not photographed yet'.
#pred building_checked(B) :: '@(B) was photographed from every side'.
#pred verdict(B, F) :: 'the finding for @(B) is @(F)'.
#pred debris_on(B) :: 'there is debris on @(B)'.
#pred all_reported(Bs) :: 'every building of @(Bs) has been reported'.
