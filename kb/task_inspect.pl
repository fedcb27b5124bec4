% vecsra knowledge base: object inspection, goal inspect(Object).
% inspect -> photograph (far standoff first, then closer) until a photo reaches the
% threshold -> report the class of the confident photo.

task_step(report(class(O, C)), _, inspect(O)) :- confident_class(O, C), not reported(class(O, C)).
task_step(A, S, inspect(O)) :- not has_confident_photo(O), photo_step(A, S, O).

confident_class(O, C) :- photo(O, _, C, P), threshold(T), P >= T.
has_confident_photo(O) :- confident_class(O, _).

% At the spot to photograph from: take the photo; otherwise fly there.
photo_step(photo(O), _, O) :- photo_spot(O, W), at_waypoint(W).
photo_step(A, S, O) :- photo_spot(O, W), go_to(S, W, A).

% The spot: the far standoff while no photo was taken from it; then the near standoff
% (closer), where photos are retaken until one is confident; the far one again when the
% object has no near standoff.
photo_spot(O, W) :- standoff_of(O, standoff_far, W), not photographed_from(O, W).
photo_spot(O, W) :- standoff_of(O, standoff_near, W), not fresh_far_spot(O).
photo_spot(O, W) :- standoff_of(O, standoff_far, W), not has_near_spot(O).

fresh_far_spot(O) :- standoff_of(O, standoff_far, W), not photographed_from(O, W).
has_near_spot(O) :- standoff_of(O, standoff_near, _).
photographed_from(O, W) :- photo_at(O, _, W).

mission_complete(inspect(O)) :- confident_class(O, C), reported(class(O, C)).

#pred confident_class(O, C) :: 'a photo shows @(O) is a @(C) with enough confidence'.
#pred has_confident_photo(O) :: 'some photo of @(O) is confident'.
#pred photo_step(A, S, O) :: '@(A) is the next step to photograph @(O)'.
#pred photo_spot(O, W) :: '@(O) is to be photographed from @(W)'.
#pred fresh_far_spot(O) :: 'no photo of @(O) was taken from its far standoff yet'.
#pred has_near_spot(O) :: '@(O) has a near standoff point'.
#pred photographed_from(O, W) :: '@(O) was photographed from @(W)'.
