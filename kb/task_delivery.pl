% vecsra knowledge base: package delivery, goal deliver(Package, Receiver).
% deliver -> retrieve (move to the pickup, pick up) -> hand over (move to the drop-off, drop).

task_step(A, S, deliver(P, R)) :- holding(P), hand_over_step(A, S, P, R).
task_step(A, S, deliver(P, _)) :- hands_free, not dropped(P), retrieve_step(A, S, P).

% Retrieve: at the pickup point of P, pick it up; otherwise fly toward it.
retrieve_step(pickup(P), _, P) :- pickup_of(P, W), at_waypoint(W).
retrieve_step(A, S, P) :- pickup_of(P, W), go_to(S, W, A).

% Hand over: at the drop-off point of the receiver, drop; otherwise fly toward it.
hand_over_step(drop(P), _, P, R) :- dropoff_of(R, W), at_waypoint(W).
hand_over_step(A, S, _, R) :- dropoff_of(R, W), go_to(S, W, A).

mission_complete(deliver(P, _)) :- dropped(P), hands_free.
mission_pending(deliver(P, _)) :- not dropped(P).
mission_pending(deliver(P, _)) :- holding(P).

#pred retrieve_step(A, S, P) :: '@(A) is the next step to retrieve @(P)'.
#pred hand_over_step(A, S, P, R) :: '@(A) is the next step to hand @(P) over to @(R)'.
