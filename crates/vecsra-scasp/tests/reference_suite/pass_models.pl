% Prints the models of s(CASP) `.pass` files (the reference test suite's expected
% results, `Trees-Models` as `test_scasp.pl` saves them) with the reference's own model
% printer, for `tests/reference_suite.rs`. Usage:
%   swipl -p library=VENDOR/prolog pass_models.pl FILE.pass...
% Output per file: `=== FILE`, `models N`, then each model after a `% Model` line (or
% `old format` for a file that holds only trees).

:- use_module(library(scasp/ops)).
:- use_module(library(scasp/output)).
:- use_module(library(scasp/model)).
:- initialization(main, main).
main :-
    current_prolog_flag(argv, Files),
    maplist(show, Files).
show(F) :-
    format("=== ~w~n", [F]),
    setup_call_cleanup(open(F, read, In),
                       read_term(In, T, [module(scasp_ops)]),
                       close(In)),
    (   T = _Stacks-Models, is_list(Models)
    ->  length(Models, N),
        format("models ~d~n", [N]),
        forall(member(M, Models),
               ( format("% Model~n"),
                 print_model(M, [as_comment(false)]),
                 nl ))
    ;   format("old format~n")
    ).
