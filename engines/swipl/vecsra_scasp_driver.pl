/*  vecsra_scasp_driver.pl -- the reference s(CASP) behind vecsra's JSON-lines protocol

    Run:  swipl [-p library=SCASP_PROLOG_DIR] engines/swipl/vecsra_scasp_driver.pl
          ... --check   (exit 0 when library(scasp) loads and answers a trivial query,
                         3 when it is not found, 4 when it does not answer)

    vecsra embeds this file in its binaries and starts it for `--engine swipl`
    (crates/vecsra-core/src/reasoner/pipe.rs, EngineCommand::swipl).

    It reads one JSON object per line on stdin and answers one JSON object per line on stdout,
    speaking the same protocol as `vecsra-scasp --server` (crates/vecsra-scasp/src/server):
    ops `load`, `facts`, `query`, `ping`, `stats`, `shutdown`; every response echoes the
    request's `id` and carries `"ok":true` plus a body, or `"ok":false` and an `error` object
    with `kind` and `message`.  Nothing a client sends stops the loop except `shutdown` and the
    end of its input.

    The program of a `load` lives in its own module, which imports library(scasp), so the
    usual s(CASP) syntax (classical negation, `:-` denials, `#pred`, `#show`, `#abducible`)
    goes through the pack's own term expansion.  Predicates named in `dynamic` (and their
    classical negations) are declared dynamic, as `:- scasp_dynamic P as shared` does; `facts` replaces their clauses with scasp_retractall/1 and
    scasp_assert/1.  `query` runs scasp/2 under call_with_time_limit/2 and limit/2 and keeps
    the answers found before a timeout.

    Differences from the bundled server, by design of the pack's Prolog API:
    - `tree` is the compact form of the library's justification tree (its literals, with
      the same marks), which can differ in detail from the bundled engine's tree;
    - `max_steps`, `forall`, `nmr`, `human` and `cancel` are not supported and say so.
*/

:- module(vecsra_scasp_driver, []).

:- use_module(library(http/json)).
:- use_module(library(time)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).

:- dynamic program/3.          % program(Name, Module, Dynamic)
:- dynamic answer_found/1.     % answers of the running query, in order
:- dynamic collecting/0.       % load diagnostics are being collected
:- dynamic diagnostic/1.
:- dynamic counter/2.

:- initialization(main, main).

main :-
    current_prolog_flag(argv, Argv),
    (   memberchk('--check', Argv)
    ->  check_and_halt
    ;   true
    ),
    (   scasp_available
    ->  use_module(library(scasp))
    ;   missing_message(Msg2),
        format(user_error, "vecsra_scasp_driver: warning: ~w~n", [Msg2])
    ),
    set_stream(user_input, encoding(utf8)),
    set_stream(user_output, encoding(utf8)),
    serve.

%   check_and_halt: the `--check` probe.  Exit 0 when library(scasp) loads and answers a
%   trivial program (`probe_ok(1).  ?- probe_ok(X).` gives X = 1), 3 when the library is
%   not found, 4 when it is found but does not answer as it should.

check_and_halt :-
    (   scasp_available
    ->  (   catch(check_query, E, (print_message(error, E), fail))
        ->  format(user_error, "vecsra_scasp_driver: library(scasp) answers~n", []),
            halt(0)
        ;   format(user_error,
                   "vecsra_scasp_driver: library(scasp) loads but does not answer ?- probe_ok(X).~n",
                   []),
            halt(4)
        )
    ;   missing_message(Msg),
        format(user_error, "vecsra_scasp_driver: ~w~n", [Msg]),
        halt(3)
    ).

check_query :-
    use_module(library(scasp)),
    Module = vecsra_driver_check,
    Module:use_module(library(scasp)),
    Module:dynamic(probe_ok/1),
    assertz(Module:probe_ok(1)),
    findall(X, scasp_dyncall:scasp(Module:probe_ok(X), []), Xs),
    Xs == [1].

scasp_available :-
    catch(exists_source(library(scasp)), _, fail).

missing_message('library(scasp) is not found: give its prolog/ directory with -p library=DIR (vecsra: VECSRA_SCASP_LIB or --scasp-lib), or install the pack with: swipl pack install scasp').

%   serve: the request loop.

serve :-
    read_line_to_string(user_input, Line),
    (   Line == end_of_file
    ->  true
    ;   split_string(Line, "", " \t\r", [Trimmed]),
        (   Trimmed == ""
        ->  serve
        ;   handle_line(Trimmed, Continue),
            (   Continue == stop -> true ; serve )
        )
    ).

handle_line(Line, Continue) :-
    (   catch(atom_json_dict(Line, Req, [value_string_as(string)]), E, (bad_json(E), fail))
    ->  (   is_dict(Req)
        ->  Id = Req.get(id, null),
            catch(dispatch(Req, Id, Continue),
                  Err,
                  ( internal_error(Id, Err), Continue = go ))
        ;   reply_error(null, bad_request, "a request must be a JSON object"),
            Continue = go
        )
    ;   Continue = go
    ).

bad_json(E) :-
    message_to_codes_safe(E, Msg),
    format(string(S), "the line is not valid JSON: ~s", [Msg]),
    reply_error(null, bad_request, S).

internal_error(Id, E) :-
    message_to_codes_safe(E, Msg),
    format(string(S), "~s", [Msg]),
    reply_error(Id, internal_error, S).

message_to_codes_safe(E, Codes) :-
    (   catch(message_to_codes(E, _, Codes0), _, fail)
    ->  Codes = Codes0
    ;   format(codes(Codes), "~q", [E])
    ).

message_to_codes(E, _, Codes) :-
    message_to_codes(E, Codes).
message_to_codes(E, Codes) :-
    '$messages':translate_message(E, Lines, []),
    with_output_to(codes(Codes), print_message_lines(current_output, '', Lines)).

dispatch(Req, Id, Continue) :-
    (   get_dict(op, Req, Op0)
    ->  atom_string(Op, Op0),
        op_request(Op, Req, Id, Continue)
    ;   reply_error(Id, bad_request, "missing field `op`"),
        Continue = go
    ).

op_request(ping, _, Id, go) :- !,
    reply(Id, _{pong:true, busy:null}).
op_request(shutdown, _, Id, stop) :- !,
    reply(Id, _{bye:true}).
op_request(stats, _, Id, go) :- !,
    findall(_{name:N, dynamic:Ds}, (program(N0, _, Ds0), atom_string(N0, N),
                                   maplist(pi_string, Ds0, Ds)), Ps),
    reply(Id, _{programs:Ps, engine:"swipl-scasp"}).
op_request(load, Req, Id, go) :- !,
    (   require_scasp(Id)
    ->  do_load(Req, Id)
    ;   true
    ).
op_request(facts, Req, Id, go) :- !,
    (   require_scasp(Id)
    ->  do_facts(Req, Id)
    ;   true
    ).
op_request(query, Req, Id, go) :- !,
    (   require_scasp(Id)
    ->  do_query(Req, Id)
    ;   true
    ).
op_request(cancel, _, Id, go) :- !,
    reply_error(Id, unsupported, "cancel is not supported by the SWI-Prolog driver; use timeout_ms").
op_request(Op, _, Id, go) :-
    format(string(S), "unknown op `~w` (expected load, facts, query, ping, stats or shutdown)", [Op]),
    reply_error(Id, unknown_op, S).

require_scasp(Id) :-
    (   scasp_available
    ->  true
    ;   missing_message(Msg),
        atom_string(Msg, S),
        reply_error(Id, scasp_missing, S),
        fail
    ).

pi_string(N/A, S) :- format(string(S), "~w/~w", [N, A]).

%   load

do_load(Req, Id) :-
    program_name(Req, Name),
    (   get_dict(text, Req, Text)
    ->  true
    ;   get_dict(files, Req, Files)
    ->  maplist(read_file_text, Files, Texts),
        atomic_list_concat(Texts, '\n', Text)
    ;   reply_error(Id, bad_request, "load needs `text` or `files`"),
        fail
    ),
    !,
    (   get_dict(dynamic, Req, DynStrs) -> true ; DynStrs = [] ),
    (   maplist(parse_pi, DynStrs, Dynamic)
    ->  load_program(Name, Text, Dynamic, Id)
    ;   reply_error(Id, bad_request, "`dynamic` must list predicates as \"name/arity\"")
    ).
do_load(_, _).

read_file_text(File, Text) :-
    read_file_to_string(File, Text, [encoding(utf8)]).

parse_pi(S, Name/Arity) :-
    string(S),
    split_string(S, "/", "", Parts),
    append(NameParts, [AS], Parts),
    NameParts \== [],
    atomic_list_concat(NameParts, '/', Name),
    number_string(Arity, AS),
    integer(Arity), Arity >= 0.

program_name(Req, Name) :-
    (   get_dict(name, Req, N0) -> atom_string(Name, N0) ; Name = kb ).

load_program(Name, Text, Dynamic, Id) :-
    atom_concat('vecsra_prog_', Name, Module),
    (   program(Name, Old, _)
    ->  retractall(program(Name, _, _)),
        catch(in_module_clear(Old), _, true)
    ;   true
    ),
    tmp_file_stream(text, File, Out),
    set_stream(Out, encoding(utf8)),
    write(Out, Text),
    close(Out),
    retractall(diagnostic(_)),
    assertz(collecting),
    get_time(T0),
    catch(( Module:use_module(library(scasp)),
            forall(member(PI, Dynamic), declare_dynamic(Module, PI)),
            load_files(Module:File, [silent(true)])
          ),
          E,
          assertz(diagnostic(E))),
    get_time(T1),
    retractall(collecting),
    delete_file(File),
    findall(D, diagnostic(D), Ds),
    (   Ds == []
    ->  assertz(program(Name, Module, Dynamic)),
        Ms is (T1 - T0) * 1000,
        atom_string(Name, NameS),
        reply(Id, _{name:NameS, warnings:[], stats:_{compile_ms:Ms}})
    ;   maplist(diagnostic_json(File), Ds, Diags),
        reply(Id, _{ok:false, error:_{kind:"load_error",
                                      message:"the program did not load",
                                      diagnostics:Diags}})
    ).

%   declare_dynamic(+Module, +Name/Arity): Name/Arity and its classical negation -Name/Arity
%   become dynamic in Module, as the library's `:- scasp_dynamic Name/Arity as shared`
%   directive makes them (its scasp_dynamic/1 predicate cannot take the `as shared` form).
declare_dynamic(Module, Name/Arity) :-
    atom_concat(-, Name, NName),
    dynamic([Module:Name/Arity, Module:NName/Arity]).

in_module_clear(Module) :-
    forall(( current_predicate(Module:P), P = N/A, functor(H, N, A),
             \+ predicate_property(Module:H, imported_from(_)) ),
           catch(abolish(Module:N/A), _, true)).

%   In an s(CASP) source a `:- Body` statement is a global constraint (the library's file
%   reader reads it so).  Loaded into a module, SWI-Prolog would run it as a directive
%   instead, so in the modules of loaded programs it becomes the library's constraint
%   clause `(-) :- Body`, as the library's own expansion makes of `false :- Body`.  The
%   library's directives (`:- pred`, `:- show`, `:- abducible`, `:- prolog`) and the Prolog
%   declarations a program may hold stay directives.

:- multifile user:term_expansion/2.
user:term_expansion((:- Body), ((-) :- Body)) :-
    prolog_load_context(module, M),
    atom_concat(vecsra_prog_, _, M),
    \+ prolog_directive(Body).

prolog_directive(Body) :-
    callable(Body),
    functor(Body, Name, Arity),
    memberchk(Name/Arity, [ pred/1, show/1, abducible/1, prolog/1, (dynamic)/1,
                            (discontiguous)/1, use_module/1, use_module/2, ensure_loaded/1,
                            (scasp_dynamic)/1, (table)/1, set_prolog_flag/2, op/3,
                            include/1, (initialization)/1, module/2 ]).

:- multifile user:message_hook/3.
user:message_hook(Term, error, _) :-
    collecting,
    assertz(diagnostic(Term)).

diagnostic_json(_, error(syntax_error(What), Ctx), J) :-
    !,
    syntax_position(Ctx, Line, Col),
    format(string(M), "Syntax error: ~w", [What]),
    J = _{kind:"syntax_error", line:Line, column:Col, message:M}.
diagnostic_json(_, E, _{kind:"load_error", message:M}) :-
    message_to_codes_safe(E, Codes),
    string_codes(M, Codes).

syntax_position(file(_, Line, LinePos, _), Line, Col) :- !, Col is LinePos + 1.
syntax_position(stream(_, Line, LinePos, _), Line, Col) :- !, Col is LinePos + 1.
syntax_position(_, null, null).

%   facts

do_facts(Req, Id) :-
    program_name(Req, Name),
    (   program(Name, Module, Dynamic)
    ->  (   get_dict(replace, Req, Rs) -> true ; Rs = [] ),
        (   maplist(parse_pi, Rs, Replace)
        ->  (   member(PI, Replace), \+ memberchk(PI, Dynamic)
            ->  format(string(S), "predicate ~w was not declared dynamic at load", [PI]),
                reply_error(Id, not_dynamic, S)
            ;   forall(member(N/A, Replace),
                       ( functor(H, N, A), Module:scasp_retractall(H) )),
                (   get_dict(text, Req, Text) -> true ; Text = "" ),
                catch(( read_clauses(Module, Text, Clauses),
                        forall(member(C, Clauses), Module:scasp_assert(C)),
                        length(Clauses, Count),
                        flag(vecsra_fact_version, V0, V0 + 1),
                        V is V0 + 1,
                        reply(Id, _{facts:Count, version:V}) ),
                      E,
                      ( message_to_codes_safe(E, Codes),
                        string_codes(M, Codes),
                        reply_error(Id, syntax_error, M) ))
            )
        ;   reply_error(Id, bad_request, "`replace` must list predicates as \"name/arity\"")
        )
    ;   format(string(S), "no program named `~w` is loaded", [Name]),
        reply_error(Id, no_program, S)
    ).

read_clauses(Module, Text, Clauses) :-
    setup_call_cleanup(
        open_string(Text, In),
        read_all(In, Module, Clauses),
        close(In)).

read_all(In, Module, Clauses) :-
    read_term(In, T, [module(Module)]),
    (   T == end_of_file
    ->  Clauses = []
    ;   Clauses = [T|Rest],
        read_all(In, Module, Rest)
    ).

%   query

do_query(Req, Id) :-
    program_name(Req, Name),
    (   program(Name, Module, _)
    ->  (   get_dict(query, Req, QText)
        ->  run_query(Module, QText, Req, Id)
        ;   reply_error(Id, bad_request, "query needs `query`")
        )
    ;   format(string(S), "no program named `~w` is loaded", [Name]),
        reply_error(Id, no_program, S)
    ).

run_query(Module, QText0, Req, Id) :-
    strip_query(QText0, QText),
    (   catch(term_string(Q, QText, [module(Module), variable_names(Bs)]), E, true)
    ->  true
    ;   E = error(syntax_error(empty_query), _)
    ),
    (   nonvar(E)
    ->  message_to_codes_safe(E, Codes), string_codes(M, Codes),
        reply_error(Id, syntax_error, M)
    ;   (   get_dict(max_answers, Req, Max0) -> true ; Max0 = 1 ),
        (   Max0 =:= 0 -> Max = inf ; Max = Max0 ),
        (   get_dict(timeout_ms, Req, TMs), number(TMs) -> Secs is TMs / 1000 ; Secs = inf ),
        (   get_dict(tree, Req, TreeOpt), TreeOpt \== false -> WantTree = true ; WantTree = false ),
        retractall(answer_found(_)),
        get_time(T0),
        catch(( collect_answers(Module, Q, Bs, Max, Secs, WantTree, T0), Status = "complete" ),
              Err,
              query_error(Err, Status)),
        get_time(T1),
        Ms is (T1 - T0) * 1000,
        findall(A, retract(answer_found(A)), Answers),
        (   Status = error(Kind, Msg)
        ->  reply_error(Id, Kind, Msg)
        ;   reply(Id, _{status:Status, answers:Answers, ms:Ms})
        )
    ).

query_error(time_limit_exceeded, "timeout") :- !.
query_error(E, error("query_error", Msg)) :-
    message_to_codes_safe(E, Codes),
    string_codes(Msg, Codes).

strip_query(S0, S) :-
    split_string(S0, "", " \t\r\n", [S1]),
    (   sub_string(S1, 0, 2, _, "?-") -> sub_string(S1, 2, _, 0, S2) ; S2 = S1 ),
    split_string(S2, "", " \t\r\n", [S3]),
    (   sub_string(S3, B, 1, 0, "."), B > 0 -> sub_string(S3, 0, B, 1, S) ; S = S3 ).

collect_answers(Module, Q, Bs, Max, Secs, WantTree, T0) :-
    (   Secs == inf
    ->  collect(Module, Q, Bs, Max, WantTree, T0)
    ;   call_with_time_limit(Secs, collect(Module, Q, Bs, Max, WantTree, T0))
    ).

collect(Module, Q, Bs, Max, WantTree, T0) :-
    flag(vecsra_answer_n, _, 0),
    (   WantTree == true
    ->  Opts = [model(Model), tree(Tree)]
    ;   Opts = [model(Model)]
    ),
    Goal = scasp_dyncall:scasp(Module:Q, [source(false)|Opts]),
    forall(limit_answers(Max, Goal),
           ( flag(vecsra_answer_n, N0, N0 + 1), N is N0 + 1,
             get_time(T), Ms is (T - T0) * 1000,
             answer_json(N, Bs, Model, WantTree, Tree, Ms, J),
             assertz(answer_found(J)) )).

limit_answers(inf, Goal) :- !, call(Goal).
limit_answers(Max, Goal) :- limit(Max, Goal).

answer_json(N, Bs, Model, WantTree, Tree, Ms, J) :-
    include(bound_binding, Bs, Bound),
    foldl(binding_json, Bound, _{}, Bindings),
    foldl(binding_text, Bound, _{}, Texts),
    maplist(model_json, Model, ModelJ),
    J0 = _{n:N, bindings:Bindings, text:Texts, constraints:_{}, model:ModelJ, ms:Ms},
    (   WantTree == true
    ->  tree_compact(Tree, TreeJ),
        J = J0.put(tree, TreeJ)
    ;   J = J0
    ).

%   tree_compact(+Tree, -Json): the library's justification tree (Node-Children, with the
%   source origins removed) as the bundled server's compact form `[text, marks, children]`
%   (docs/protocol.md): marks "c" for a literal proved by the CHS (coinductive success),
%   "p" for one proved earlier, "a" for an assumption; `not G` for a negated literal.  The
%   NMR check node is left out, as the bundled server's default (mid) tree leaves it out.

tree_compact(Tree0, Json) :-
    copy_term(Tree0, Tree, _Constraints),       % plain variables: constraints are not shown
    \+ \+ ( numbervars(Tree, 0, _, [singletons(true)]),
            tree_compact_(Tree, Json0),
            nb_setval(vecsra_tree, Json0) ),
    nb_getval(vecsra_tree, Json),
    nb_setval(vecsra_tree, []).

tree_compact_(Node-Children, [Text, Mark, Kids]) :- !,
    node_text(Node, Text, Mark),
    exclude(nmr_check_node, Children, Cs),
    maplist(tree_compact_, Cs, Kids).
tree_compact_(Node, J) :-
    tree_compact_(Node-[], J).

nmr_check_node(o_nmr_check-_).
nmr_check_node(o_nmr_check).

node_text(goal_origin(G, _), T, M) :- !, node_text(G, T, M).
node_text(chs(G), T, "c") :- !, goal_text(G, T).
node_text(proved(G), T, "p") :- !, goal_text(G, T).
node_text(assume(G), T, "a") :- !, goal_text(G, T).
node_text(G, T, "") :- goal_text(G, T).

goal_text(not(G), T) :- !,
    goal_text(G, T0),
    string_concat("not ", T0, T).
goal_text(G, T) :-
    format(string(T), "~W", [G, [quoted(true), portray(true), numbervars(true), max_depth(0)]]).

bound_binding(_Name = V) :- nonvar(V).

binding_json(Name = V, D0, D) :-
    term_json(V, J),
    D = D0.put(Name, J).

binding_text(Name = V, D0, D) :-
    format(string(S), "~W", [V, [quoted(true), portray(true), max_depth(0)]]),
    D = D0.put(Name, S).

%   model items as the bundled server writes them: {"truth":T, "value":Term}, T being true
%   for p, false for -p, "unlikely" for not p and "likely" for not -p.

model_json(not(-(G)), _{truth:"likely", value:J}) :- !, term_json(G, J).
model_json(not(G), _{truth:"unlikely", value:J}) :- !, term_json(G, J).
model_json(-(G), _{truth:false, value:J}) :- callable(G), !, term_json(G, J).
model_json(G, _{truth:true, value:J}) :- term_json(G, J).

%   typed JSON terms, as the bundled server writes them

term_json(V, _{type:"var"}) :- var(V), !.
term_json(L, J) :- is_list(L), !, maplist(term_json, L, J).
term_json(A, _{type:"atom", value:S}) :- atom(A), !, atom_string(A, S).
term_json(I, _{type:"int", value:I}) :- integer(I), abs(I) =< 9007199254740992, !.
term_json(I, _{type:"int", value:S}) :- integer(I), !, number_string(I, S).
term_json(R, _{type:"rational", numerator:Nu, denominator:De}) :-
    rational(R, Nu, De), \+ integer(R), !.
term_json(F, _{type:"number", value:F}) :- float(F), !.
term_json(S, _{type:"string", value:S}) :- string(S), !.
term_json(T, _{type:"compound", functor:FS, args:Args}) :-
    compound(T), !,
    compound_name_arguments(T, F, As),
    atom_string(F, FS),
    maplist(term_json, As, Args).
term_json(T, _{type:"string", value:S}) :-
    format(string(S), "~q", [T]).

%   replies

reply(Id, Body) :-
    (   get_dict(ok, Body, false)
    ->  del_dict(ok, Body, _, B1),
        Out = B1.put(_{id:Id, ok:false})
    ;   Out = Body.put(_{id:Id, ok:true})
    ),
    emit(Out).

reply_error(Id, Kind, Message) :-
    atom_string(Kind, KindS),
    emit(_{id:Id, ok:false, error:_{kind:KindS, message:Message}}).

emit(Dict) :-
    with_output_to(string(S), json_write_dict(current_output, Dict, [width(0)])),
    split_string(S, "\n", "", Parts),
    atomic_list_concat(Parts, ' ', Line),
    format(user_output, "~w~n", [Line]),
    flush_output(user_output).
