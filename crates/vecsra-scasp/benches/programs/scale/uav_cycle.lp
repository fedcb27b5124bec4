% The rules of ../uav_cycle.pl written for clingo (grounding ASP), for comparison; the facts come
% from `cargo run --example scale_world -- BEDS OBJECTS clingo` (see README.md).
obstructed(B) :- on(O, B), object(O, rock).
obstructed(B) :- on(O, B), object(O, car).
person_near(B) :- bed(B), at(B, X2, Y2, _), object(P, person), at(P, X1, Y1, _), person_radius(R), (X1-X2)*(X1-X2)+(Y1-Y2)*(Y1-Y2) < R*R.
in_range(B) :- bed(B), drone_at(X, Y, _), at(B, X2, Y2, _), spray_range(R), (X-X2)*(X-X2)+(Y-Y2)*(Y-Y2) < R*R.
needs_spray(B) :- target(B), not sprayed(B).
sprayable(B) :- needs_spray(B), not obstructed(B), not person_near(B).
pending :- sprayable(_).
done(goal(spray_all)) :- not pending.
legal_action(spray(B), s0) :- bed(B), in_range(B), sprayable(B).
legal_action(move_to(B), s0) :- bed(B), is_landed(false), battery(L), L > 20, not obstructed(B).
legal_action(land, s0) :- is_landed(false).
legal_action(takeoff, s0) :- is_landed(true), battery(L), L > 20.
suggest(spray(B), s0, goal(spray_all)) :- sprayable(B), in_range(B).
suggest(move_to(B), s0, goal(spray_all)) :- sprayable(B), not in_range(B).
suggest(land, s0, G) :- done(G), G = goal(spray_all).
choose_action(A, S, G) :- suggest(A, S, G), legal_action(A, S).
choose_action(A, S, goal(spray_all)) :- legal_action(A, S).
#show choose_action/3.
