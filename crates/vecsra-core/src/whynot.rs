//! Why not: why a decision did not choose a given action (`vecsra-cli explain --why-not`).
//!
//! The decision pattern is `choose_action(A, S, G) :- suggest(A, S, G), legal_action(A, S).`
//! (kb/agent.pl), so an action that was not chosen was not suggested, not legal, or both, or
//! it was both and an earlier answer came first. For each of the two that fails, every rule
//! whose head matches the action is taken apart condition by condition on the decision's own
//! program (its rules and facts, as `--dump-programs` writes them):
//! 1. the longest prefix of the rule's body that holds is found (its first solution binds
//!    the rule's variables, e.g. the waypoint the drone is at);
//! 2. every later condition is tried on its own after that prefix; each that fails is a
//!    *defeating condition* (all of them are listed, not only the first);
//! 3. each defeating condition is explained by the engine's proof of its negation (the dual
//!    of a positive literal, or the proof of the literal a `not` denies), rendered in the
//!    knowledge base's `#pred` sentences.
//!
//! The analysis runs on extra rules appended to the decision's program, one per prefix and
//! condition (`whynot__p_R_K`, `whynot__n_R_J`), so every answer comes from the same engine,
//! facts and constraints as the decision. Sentences that begin with "assuming" are the
//! knowledge base's assumptions under partial observation; every one met in the
//! explanations is listed once.

use std::collections::BTreeSet;
use std::time::Duration;

use serde::Serialize;
use vecsra_scasp::api::{Engine, EngineOptions, Program, QueryLimits};
use vecsra_scasp::syntax::{ReadClause, Term, VarId, arg_to_string, read_clauses, read_term};

use crate::error::CoreError;

/// What `why_not` found.
#[derive(Clone, Debug, Serialize)]
pub struct WhyNot {
    /// The action asked about, as written canonically.
    pub action: String,
    /// The action the decision chose, if any.
    pub chosen: Option<String>,
    /// The verdict in one line.
    pub summary: String,
    /// Whether the action is suggested now (`suggest/3`).
    pub suggested: bool,
    /// Whether the action is legal now (`legal_action/2`).
    pub legal: bool,
    /// The rules of the predicates that fail, with their defeating conditions.
    pub rules: Vec<RuleCheck>,
    /// The assumptions (sentences beginning with "assuming") met in the explanations.
    pub assumptions: Vec<String>,
}

/// One rule of `suggest/3` or `legal_action/2` whose head matches the action.
#[derive(Clone, Debug, Serialize)]
pub struct RuleCheck {
    /// `suggest/3` or `legal_action/2`.
    pub predicate: String,
    /// The rule as written.
    pub rule: String,
    /// The bindings its holding prefix made (`W = bed1_ap`), in the rule's variable order.
    pub bindings: Vec<String>,
    /// The conditions that fail after that prefix.
    pub defeats: Vec<Defeat>,
}

/// A condition that fails.
#[derive(Clone, Debug, Serialize)]
pub struct Defeat {
    /// The condition with the prefix's bindings.
    pub condition: String,
    /// Why it fails: the proof of its negation, one sentence a line, indented by depth
    /// (empty for a built-in comparison, which is its own reason).
    pub because: Vec<String>,
    /// When the engine has no proof of the negation (a condition built on findall/3 has no
    /// dual): the condition's own rules, taken apart the same way (at most
    /// [`MAX_DEPTH`] levels deep).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub rules: Vec<RuleCheck>,
}

/// The lines of one reason the text rendering shows.
const RENDER_LINES: usize = 24;

/// How deep conditions without a negative proof are taken apart.
pub const MAX_DEPTH: usize = 3;

/// The limits of each analysis query.
const MAX_RULES: usize = 64;

struct Analyzer {
    program_text: String,
    extra: String,
    limits: QueryLimits,
    engine: Engine,
    /// The analysis rules added, by their text (a rule is added once).
    names: std::collections::HashMap<String, String>,
    /// The program with `extra`, loaded (dropped when a rule is added).
    loaded: std::cell::RefCell<Option<std::sync::Arc<Program>>>,
}

fn err(message: impl Into<String>) -> CoreError {
    CoreError::InProcess {
        message: message.into(),
    }
}

/// Why `action` was not chosen by the decision whose program (rules and facts, no query) is
/// `program` and whose query is `query` (`choose_action(A, S, G)` with S and G bound).
///
/// # Errors
/// [`CoreError::BadAction`] when `action` is not a term; [`CoreError::InProcess`] when the
/// program does not load or a query fails in the engine (a timeout included).
pub fn why_not(
    program: &str,
    query: &str,
    action: &str,
    chosen: Option<&str>,
    timeout: Duration,
) -> Result<WhyNot, CoreError> {
    let action_term = read_term("--why-not", action).map_err(|d| CoreError::BadAction {
        action: action.to_string(),
        message: d.to_string(),
    })?;
    if !action_term.term.is_callable() {
        return Err(CoreError::BadAction {
            action: action.to_string(),
            message: "an action is an atom or a compound term".into(),
        });
    }
    let action_text = show(&action_term, &action_term.term);
    let q = read_term("query", query).map_err(|d| err(format!("the decision's query: {d}")))?;
    let [_, state, goal] = q.term.args() else {
        return Err(err(format!(
            "the decision's query `{query}` is not choose_action/3"
        )));
    };
    let state = show(&q, state);
    let goal = show(&q, goal);
    let chosen_text = chosen
        .and_then(|c| read_term("chosen", c).ok())
        .map(|c| show(&c, &c.term));
    let mut an = Analyzer {
        program_text: program.to_string(),
        extra: String::new(),
        limits: QueryLimits {
            max_answers: Some(1),
            timeout: Some(timeout),
            ..QueryLimits::default()
        },
        engine: Engine::new(EngineOptions {
            // the agent's algorithm (vecsra_proto::Forall)
            forall: vecsra_scasp::api::ForallAlgo::Prev,
            ..EngineOptions::default()
        }),
        names: std::collections::HashMap::new(),
        loaded: std::cell::RefCell::new(None),
    };
    let suggested = an.holds(&format!("suggest({action_text}, {state}, {goal})"))?;
    let legal = an.holds(&format!("legal_action({action_text}, {state})"))?;
    let mut rules = Vec::new();
    let clauses = read_clauses("program", program).0;
    if !suggested {
        rules.extend(an.rules(&clauses, ("suggest", 3), &[&action_text, &state, &goal], 0)?);
    }
    if !legal {
        rules.extend(an.rules(&clauses, ("legal_action", 2), &[&action_text, &state], 0)?);
    }
    let is_chosen = chosen_text.as_deref() == Some(action_text.as_str());
    let summary = match (is_chosen, suggested, legal) {
        (true, _, _) => format!("{action_text} was chosen at this decision"),
        (false, true, true) => format!(
            "{action_text} was suggested and legal, but an earlier answer came first: {}",
            chosen_text.as_deref().unwrap_or("(none)")
        ),
        (false, true, false) => format!("{action_text} was suggested but is not legal now"),
        (false, false, true) => format!("{action_text} is legal but was not suggested"),
        (false, false, false) => {
            format!("{action_text} was neither suggested nor legal now")
        }
    };
    let mut seen = BTreeSet::new();
    let assumptions = rules
        .iter()
        .flat_map(|r| r.defeats.iter())
        .flat_map(|d| d.because.iter())
        .map(|l| {
            l.trim()
                .trim_end_matches([',', '.'])
                .trim_end_matches(", and")
        })
        .filter(|l| l.starts_with("assuming"))
        .filter(|l| seen.insert(l.to_string()))
        .map(str::to_string)
        .collect();
    Ok(WhyNot {
        action: action_text,
        chosen: chosen_text,
        summary,
        suggested,
        legal,
        rules: if is_chosen { Vec::new() } else { rules },
        assumptions,
    })
}

impl Analyzer {
    fn load(&self) -> Result<std::sync::Arc<Program>, CoreError> {
        if let Some(p) = self.loaded.borrow().as_ref() {
            return Ok(p.clone());
        }
        let text = format!("{}\n{}", self.program_text, self.extra);
        let p = self
            .engine
            .load_str("whynot", &text, &[])
            .map_err(|e| err(format!("the decision's program: {e}")))?;
        *self.loaded.borrow_mut() = Some(p.clone());
        Ok(p)
    }

    /// Whether `goal` has an answer.
    fn holds(&self, goal: &str) -> Result<bool, CoreError> {
        Ok(self.first(goal, &[], false)?.is_some())
    }

    /// The first answer to `goal`: the bindings of the analysis variables `WhyNotV0..` (one
    /// per name of `names`, the clause's own names), and its human justification when
    /// `human`, with the analysis variables called by the clause's names.
    fn first(
        &self,
        goal: &str,
        names: &[String],
        human: bool,
    ) -> Result<Option<(Vec<String>, String)>, CoreError> {
        let prog = self.load()?;
        let mut answers = prog
            .session()
            .query(goal, self.limits.clone())
            .map_err(|e| err(format!("`{goal}`: {e}")))?;
        match answers.next() {
            Some(Ok(a)) => {
                let b = (0..names.len())
                    .map(|i| a.binding_text(&format!("WhyNotV{i}")))
                    .collect();
                let mut h = if human {
                    a.human_text(Some(vecsra_scasp::api::TreeMode::Mid))
                } else {
                    String::new()
                };
                // Longest first, so that WhyNotV1 does not rename the start of WhyNotV12.
                for (i, n) in names.iter().enumerate().rev() {
                    let n = if n.starts_with("_WhyNotA") {
                        "anything"
                    } else {
                        n
                    };
                    h = h.replace(&format!("WhyNotV{i}"), n);
                }
                Ok(Some((b, h)))
            }
            Some(Err(s)) if s != vecsra_scasp::api::Status::Complete => {
                Err(err(format!("`{goal}`: the engine stopped ({s:?})")))
            }
            _ => Ok(None),
        }
    }

    /// Adds a rule to the analysis program; returns its name.
    fn add(&mut self, kind: &str, head_args: &str, body: &str) -> String {
        let key = format!("{kind}({head_args}) :- {body}");
        if let Some(n) = self.names.get(&key) {
            return n.clone();
        }
        let name = format!("whynot__{kind}_{}", self.names.len() + 1);
        if body.is_empty() {
            self.extra.push_str(&format!("{name}({head_args}).\n"));
        } else {
            self.extra
                .push_str(&format!("{name}({head_args}) :- {body}.\n"));
        }
        self.names.insert(key, name.clone());
        *self.loaded.borrow_mut() = None;
        name
    }

    /// Adds every analysis rule a clause may need at once (so the program is loaded once
    /// for it): the head, each prefix, and each condition after each prefix, alone and
    /// negated.
    fn prepare(&mut self, c: &ReadClause, all_args: &str, body: &[&Term], lits: &[String]) {
        self.add("h", all_args, "");
        for k in 0..lits.len() {
            self.add("p", all_args, &lits[..=k].join(", "));
        }
        for k in 0..=lits.len() {
            let prefix = lits[..k].join(", ");
            for j in k..lits.len() {
                let with = |x: &str| {
                    if prefix.is_empty() {
                        x.to_string()
                    } else {
                        format!("{prefix}, {x}")
                    }
                };
                self.add("d", all_args, &with(&lits[j]));
                if let Some(neg) = negation(c, body[j]) {
                    self.add("n", all_args, &with(&neg));
                }
            }
        }
    }

    /// Every rule of `pred` whose head matches `args`, taken apart.
    fn rules(
        &mut self,
        clauses: &[ReadClause],
        pred: (&str, usize),
        args: &[&str],
        depth: usize,
    ) -> Result<Vec<RuleCheck>, CoreError> {
        let mut out = Vec::new();
        for c in clauses {
            let (head, body) = match &c.term {
                Term::Compound(op, hb) if &**op == ":-" && hb.len() == 2 => (&hb[0], conj(&hb[1])),
                t => (t, Vec::new()),
            };
            if !head.is_functor(pred.0, pred.1) {
                continue;
            }
            if out.len() >= MAX_RULES {
                break;
            }
            let vars = clause_vars(c);
            let head_args: Vec<String> = head.args().iter().map(|a| show(c, a)).collect();
            let var_args: Vec<String> = vars.iter().map(|v| var_name(c, *v)).collect();
            let all_args = head_args
                .iter()
                .chain(var_args.iter())
                .cloned()
                .collect::<Vec<_>>()
                .join(", ");
            let call = |name: &str| {
                let mut a: Vec<String> = args.iter().map(|s| s.to_string()).collect();
                a.extend((0..vars.len()).map(|i| format!("WhyNotV{i}")));
                format!("{name}({})", a.join(", "))
            };
            let lits: Vec<String> = body.iter().map(|l| show(c, l)).collect();
            self.prepare(c, &all_args, &body, &lits);
            // Does the head match at all?
            let name = self.add("h", &all_args, "");
            if !self.holds(&call(&name))? {
                continue;
            }
            // The longest prefix that holds, and its bindings.
            let mut k = 0;
            let mut bound: Vec<String> = Vec::new();
            let first = self.first(&call(&name), &var_args, false)?;
            if let Some((b, _)) = first {
                bound = b;
            }
            while k < lits.len() {
                let name = self.add("p", &all_args, &lits[..=k].join(", "));
                match self.first(&call(&name), &var_args, false)? {
                    Some((b, _)) => {
                        bound = b;
                        k += 1;
                    }
                    None => break,
                }
            }
            // A variable is bound when its binding is a term of its own, not a variable (with
            // or without constraints).
            let is_bound = |b: &String| {
                !b.contains("WhyNotV")
                    && !b.starts_with('_')
                    && !b.contains(" | {")
                    && !b.starts_with(|c: char| c.is_ascii_uppercase())
            };
            let binding_of = |v: VarId| {
                vars.iter()
                    .position(|x| *x == v)
                    .and_then(|i| bound.get(i))
                    .filter(|b| is_bound(b))
            };
            let subst = |t: &Term| -> String {
                arg_to_string(t, &|v| {
                    binding_of(v).cloned().unwrap_or_else(|| var_name(c, v))
                })
            };
            let bindings = vars
                .iter()
                .enumerate()
                .filter_map(|(i, v)| {
                    let n = var_name(c, *v);
                    let b = bound.get(i)?;
                    (!n.starts_with('_') && is_bound(b)).then(|| format!("{n} = {b}"))
                })
                .collect();
            let mut defeats = Vec::new();
            let prefix = lits[..k].join(", ");
            for (j, lit) in body.iter().enumerate().skip(k) {
                // A later condition that needs a variable only the failing ones would bind
                // depends on them: it is not a defeat of its own.
                if j > k
                    && lit
                        .vars()
                        .iter()
                        .any(|v| binding_of(*v).is_none() && c.var_name(*v) != "_")
                {
                    continue;
                }
                let with = |x: &str| {
                    if prefix.is_empty() {
                        x.to_string()
                    } else {
                        format!("{prefix}, {x}")
                    }
                };
                let name = self.add("d", &all_args, &with(&lits[j]));
                if self.holds(&call(&name))? {
                    continue;
                }
                let because = match negation(c, lit) {
                    Some(neg) => {
                        let name = self.add("n", &all_args, &with(&neg));
                        match self.first(&call(&name), &var_args, true)? {
                            Some((_, human)) => last_child(&human),
                            None => Vec::new(),
                        }
                    }
                    None => Vec::new(),
                };
                let condition = subst(lit);
                let mut nested = Vec::new();
                if because.is_empty()
                    && depth + 1 < MAX_DEPTH
                    && let Some((name, args)) = user_literal(&condition)
                {
                    let refs: Vec<&str> = args.iter().map(String::as_str).collect();
                    nested = self.rules(clauses, (&name, args.len()), &refs, depth + 1)?;
                }
                defeats.push(Defeat {
                    condition,
                    because,
                    rules: nested,
                });
            }
            out.push(RuleCheck {
                predicate: format!("{}/{}", pred.0, pred.1),
                rule: rule_text(c, head, &lits),
                bindings,
                defeats,
            });
        }
        Ok(out)
    }
}

/// A positive literal's predicate name and argument texts (`None` for `not`, built-ins and
/// non-callables).
fn user_literal(text: &str) -> Option<(String, Vec<String>)> {
    let c = read_term("condition", text).ok()?;
    let name = c.term.name()?.to_string();
    if name == "not" || negation(&c, &c.term).is_none() {
        return None;
    }
    let args = c.term.args().iter().map(|a| show(&c, a)).collect();
    Some((name, args))
}

/// The conjuncts of a body.
fn conj(t: &Term) -> Vec<&Term> {
    match t {
        Term::Compound(op, a) if &**op == "," && a.len() == 2 => {
            let mut v = conj(&a[0]);
            v.extend(conj(&a[1]));
            v
        }
        t => vec![t],
    }
}

/// The literal that proves `lit` false: `X` for `not X`, `not X` for a user literal, none for
/// a built-in (its failure is its own reason).
fn negation(c: &ReadClause, lit: &Term) -> Option<String> {
    const BUILTINS: [&str; 16] = [
        "=", "\\=", "==", "\\==", "<", ">", "=<", ">=", "=:=", "=\\=", "is", "findall", "#=", "#<",
        "#>", "#\\=",
    ];
    match lit {
        Term::Compound(op, a) if &**op == "not" && a.len() == 1 => Some(show(c, &a[0])),
        Term::Compound(op, _) | Term::Atom(op) if BUILTINS.contains(&&**op) => None,
        Term::Compound(..) | Term::Atom(_) => Some(format!("not {}", show(c, lit))),
        _ => None,
    }
}

/// The distinct variables of a clause, in order of first occurrence.
fn clause_vars(c: &ReadClause) -> Vec<VarId> {
    let mut v = Vec::new();
    c.term.for_each_var(&mut |x| {
        if !v.contains(&x) {
            v.push(x);
        }
    });
    v
}

fn var_name(c: &ReadClause, v: VarId) -> String {
    match c.var_name(v) {
        "_" => format!("_WhyNotA{}", v.0),
        n => n.to_string(),
    }
}

fn show(c: &ReadClause, t: &Term) -> String {
    arg_to_string(t, &|v| var_name(c, v))
}

fn rule_text(c: &ReadClause, head: &Term, lits: &[String]) -> String {
    let h = arg_to_string(head, &|v| match c.var_name(v) {
        "_" => "_".into(),
        n => n.to_string(),
    });
    if lits.is_empty() {
        format!("{h}.")
    } else {
        format!("{h} :- {}.", lits.join(", ")).replace("_WhyNotA", "_")
    }
}

/// The last justification of the analysis rule's body (the negated condition's proof), from
/// the `--human` text: the block of the last line one level below the root, re-indented.
fn last_child(human: &str) -> Vec<String> {
    let just: Vec<&str> = human
        .lines()
        .skip_while(|l| !l.starts_with("% Justification"))
        .skip(1)
        .take_while(|l| !l.trim().is_empty())
        .collect();
    let indent = |l: &str| l.len() - l.trim_start().len();
    let Some(root) = just.first().map(|l| indent(l)) else {
        return Vec::new();
    };
    // The root's own block ends where the next root-level entry (the global constraints)
    // begins.
    let end = just
        .iter()
        .skip(1)
        .position(|l| indent(l) <= root)
        .map_or(just.len(), |i| i + 1);
    let block = &just[..end];
    let Some(child) = block.iter().skip(1).map(|l| indent(l)).min() else {
        return Vec::new();
    };
    let Some(start) = block.iter().rposition(|l| indent(l) == child) else {
        return Vec::new();
    };
    block[start..]
        .iter()
        .map(|l| {
            let depth = (indent(l) - child) / 3;
            let t = l.trim().trim_end_matches('.');
            format!("{}{}", "  ".repeat(depth), t)
        })
        .collect()
}

impl WhyNot {
    /// The answer as text: the verdict, then every rule with its defeating conditions and
    /// their reasons, then the assumptions.
    pub fn render(&self) -> String {
        let mut s = format!("Why not {}? {}.\n", self.action, self.summary);
        for r in &self.rules {
            s.push('\n');
            render_rule(&mut s, r, "");
        }
        if !self.assumptions.is_empty() {
            s.push_str("\nAssumptions made:\n");
            for a in &self.assumptions {
                s.push_str(&format!("  - {a}\n"));
            }
        }
        s
    }
}

fn render_rule(s: &mut String, r: &RuleCheck, pad: &str) {
    s.push_str(&format!(
        "{pad}{} does not hold by the rule\n{pad}    {}\n",
        r.predicate, r.rule
    ));
    if !r.bindings.is_empty() {
        s.push_str(&format!("{pad}  with {}:\n", r.bindings.join(", ")));
    }
    if r.defeats.is_empty() {
        s.push_str(&format!(
            "{pad}  every condition holds on its own; together the global constraints reject them\n"
        ));
    }
    for d in &r.defeats {
        s.push_str(&format!("{pad}  - fails: {}\n", d.condition));
        for l in d.because.iter().take(RENDER_LINES) {
            s.push_str(&format!("{pad}      {l}\n"));
        }
        if d.because.len() > RENDER_LINES {
            s.push_str(&format!(
                "{pad}      ... ({} more lines; --json gives them all)\n",
                d.because.len() - RENDER_LINES
            ));
        }
        if d.because.is_empty() && d.rules.is_empty() {
            s.push_str(&format!(
                "{pad}      (no rule of it applies, or it is a built-in test that fails)\n"
            ));
        }
        let deeper = format!("{pad}      ");
        for n in &d.rules {
            render_rule(s, n, &deeper);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const KB: &str = "
#pred sprayable(B) :: '@(B) can be sprayed'.
#pred rock_on(R, B) :: 'the rock @(R) lies on @(B)'.
#pred at_waypoint(W) :: 'the drone is at @(W)'.
choose_action(A, S, G) :- suggest(A, S, G), legal_action(A, S).
suggest(spray(B), _, G) :- target(G, B).
suggest(move_to(pad), _, _).
legal_action(spray(B), _) :- airborne, at_waypoint(W), approach_of(B, W), sprayable(B).
legal_action(move_to(W), _) :- airborne, waypoint(W).
sprayable(B) :- bed(B), not has_rock(B).
has_rock(B) :- rock_on(_, B).
target(g, bed1). target(g, bed2).
bed(bed1). bed(bed2).
rock_on(rock7, bed2).
approach_of(bed1, ap1). approach_of(bed2, ap2).
airborne. at_waypoint(ap1). waypoint(pad).
";

    fn ask(action: &str) -> WhyNot {
        why_not(
            KB,
            "choose_action(A, drone, g)",
            action,
            Some("spray(bed1)"),
            Duration::from_secs(5),
        )
        .unwrap()
    }

    #[test]
    fn every_defeating_condition_is_named_with_its_reason() {
        let w = ask("spray(bed2)");
        assert!(w.suggested && !w.legal, "{w:?}");
        let r = w
            .rules
            .iter()
            .find(|r| r.predicate == "legal_action/2")
            .expect("the spray rule");
        let conds: Vec<&str> = r.defeats.iter().map(|d| d.condition.as_str()).collect();
        assert_eq!(
            conds,
            ["approach_of(bed2,ap1)", "sprayable(bed2)"],
            "{w:#?}"
        );
        let why = r.defeats[1].because.join("\n");
        assert!(why.contains("rock7"), "{why}");
        assert!(r.bindings.contains(&"W = ap1".to_string()), "{r:?}");
        assert!(w.render().contains("rock7"));
    }

    #[test]
    fn the_chosen_action_says_so_and_a_legal_unsuggested_one_says_why() {
        let w = ask("spray(bed1)");
        assert!(w.summary.contains("was chosen"), "{w:?}");
        assert!(w.rules.is_empty());
        let w = ask("move_to(pad)");
        assert!(w.suggested && w.legal, "{w:?}");
        assert!(w.summary.contains("earlier answer"), "{w:?}");
        let w = ask("photo(x)");
        assert!(!w.suggested && !w.legal, "{w:?}");
    }

    #[test]
    fn a_bad_action_is_a_typed_error() {
        let e = why_not(
            KB,
            "choose_action(A, drone, g)",
            "spray(",
            None,
            Duration::from_secs(5),
        )
        .unwrap_err();
        assert!(matches!(e, CoreError::BadAction { .. }), "{e}");
    }
}
