//! Program slicing (docs/architecture.md, "A decision, step by step", step 3).
//!
//! **Rule slice.** From the knowledge base's predicate dependency graph (read with the
//! engine's reader, docs/scasp-engine.md §1.1) the slice keeps the clauses of every predicate
//! reached from the query predicate `choose_action/3`, plus everything the NMR check reaches
//! (docs/scasp-engine.md §2.4–2.5): the bodies of all global constraints (denials) and of every
//! rule that may lie on an odd loop over negation, plus both halves of every `p`/`-p` pair
//! (the engine adds a denial `:- p, -p` for each pair). Directives (`#pred`, `#show`,
//! `#abducible`, ...) are always kept. The slice depends only on the rules, so it is computed
//! once per knowledge base ([`RuleSlice::cached`]).
//!
//! Odd loops are found conservatively (the `--complete-olon` variant of docs/scasp-engine.md §2.4: Tarjan SCCs
//! plus parity labelling): a rule counts as a possible OLON rule when its head and one of its
//! body predicates share a strongly connected component that holds a cycle with an odd
//! number of negated arcs. That is a superset of the oracle's DFS result, so every check the
//! full program has is present in the slice.
//!
//! **Fact slice.** Each fact is first classified by use ([`RuleSlice::fact_uses`],
//! [`FactUse`]): it is matched against every literal of its predicate in the kept clauses
//! (the *sites*), constants equal and repeated variables equal, and where it matches, the
//! other positive literals of rule-less (fact) predicates in the same conjunction must each
//! have a matching fact under the bindings it makes (the *joins*). A predicate is
//! *protected* when it is reachable from a literal under `not` (or inside
//! `findall`/`forall`), from a constraint body or a possible OLON rule; every literal in a
//! protected context is a protected site. A fact usable at a protected site is always sent;
//! a fact usable only at positive sites is sliced spatially ([`FactSlicer`]: dropped only
//! when it names objects and none of them is relevant: within the radius of the drone,
//! named in the goal, held, or linked to a relevant object by a derived relation or a
//! waypoint); a fact usable nowhere is never sent. Facts of both halves of a classical pair
//! are always sent (the engine's `:- p, -p` denial reads them all), and a kept body with a
//! variable goal or `call/N` turns the analysis off (protected predicates keep every fact).
//!
//! Why it is sound: a fact that fails every site's pattern or joins takes part in no
//! instance of any kept conjunction, so it changes no derivation, no negation and no
//! constraint; dropping it changes no answer. Dropping positive-only facts can only remove
//! answers (positive derivations are monotone in the facts), so when a sliced query finds no
//! action the agent widens the radius and finally sends everything ([`SliceLevel`]); the
//! differential check (`vecsra-cli run --check-slices`) compares every sliced decision with
//! the full program. The analysis makes the sliced program independent of objects no rule
//! can use: 10,000 far debris objects add no fact to a delivery decision.

use std::collections::{BTreeSet, HashMap};
use std::sync::{Arc, Mutex, OnceLock};

use rustc_hash::{FxHashMap, FxHashSet};
use vecsra_scasp::syntax::Term;

use crate::env::{Observation, Relation};
use crate::facts::FactSet;
use crate::kb::KnowledgeBase;

pub mod goal;

/// A predicate: name (with a leading `-` for classical negation) and arity.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct PredKey {
    /// Name; `-p` for the classical negation of `p`.
    pub name: String,
    /// Number of arguments.
    pub arity: usize,
}

impl PredKey {
    /// The predicate indicator text, e.g. `segment/3` or `-holds/1`.
    pub fn indicator(&self) -> String {
        format!("{}/{}", self.name, self.arity)
    }

    /// The other half of a `p`/`-p` pair.
    pub fn complement(&self) -> PredKey {
        let name = match self.name.strip_prefix('-') {
            Some(n) => n.to_string(),
            None => format!("-{}", self.name),
        };
        PredKey {
            name,
            arity: self.arity,
        }
    }

    /// Parses `name/arity`.
    pub fn parse(indicator: &str) -> Option<PredKey> {
        let (n, a) = indicator.rsplit_once('/')?;
        Some(PredKey {
            name: n.to_string(),
            arity: a.parse().ok()?,
        })
    }
}

/// The head of a rule or fact (`None` for denials, directives and queries).
pub fn clause_head(t: &Term) -> Option<&Term> {
    if t.is_functor(":-", 2) {
        Some(&t.args()[0])
    } else if t.is_functor(":-", 1) || t.is_functor("?-", 1) || t.is_functor("#", 1) {
        None
    } else {
        Some(t)
    }
}

/// The predicate of a literal (`-p(X)` is `-p/1`); `None` for non-callable terms.
pub fn literal_key(t: &Term) -> Option<PredKey> {
    if t.is_functor("-", 1) && t.args()[0].is_callable() {
        let inner = &t.args()[0];
        return Some(PredKey {
            name: format!("-{}", inner.name()?),
            arity: inner.arity(),
        });
    }
    Some(PredKey {
        name: t.name()?.to_string(),
        arity: t.arity(),
    })
}

/// Calls `f(key, negated)` for each literal of a body. `negated` is true under `not`/`\+`
/// and inside `findall`/`forall` (whose results are not monotone in the facts).
fn body_literals(t: &Term, neg: bool, f: &mut impl FnMut(PredKey, bool)) {
    match t {
        Term::Compound(n, a) if a.len() == 2 && matches!(&**n, "," | ";" | "->" | "*->") => {
            body_literals(&a[0], neg, f);
            body_literals(&a[1], neg, f);
        }
        Term::Compound(n, a) if a.len() == 1 && matches!(&**n, "not" | "\\+") => {
            body_literals(&a[0], true, f);
        }
        Term::Compound(n, a) if a.len() == 3 && &**n == "findall" => {
            body_literals(&a[1], true, f);
        }
        Term::Compound(n, a) if a.len() == 2 && &**n == "forall" => {
            body_literals(&a[1], true, f);
        }
        Term::Var(_) | Term::Num(_) | Term::Str(_) => {}
        t => {
            if let Some(k) = literal_key(t) {
                f(k, neg);
            }
        }
    }
}

/// Rule slices by (knowledge-base text hash, query predicate, goal query of a goal-directed
/// slice).
type SliceCache = HashMap<(u64, PredKey, Option<String>), Arc<RuleSlice>>;

/// The rule slice of a knowledge base for one query predicate.
#[derive(Clone, Debug)]
pub struct RuleSlice {
    /// Indices of the kept clauses in [`KnowledgeBase::clauses`], in source order.
    pub keep: Vec<usize>,
    /// The kept program text (what the engine loads).
    pub text: String,
    /// Every predicate the slice reaches.
    pub reached: BTreeSet<PredKey>,
    /// Predicates whose facts must never be dropped by the fact slice.
    pub protected: BTreeSet<PredKey>,
    /// Clauses of the whole knowledge base.
    pub total_clauses: usize,
    /// Where the facts of each predicate (`name/arity`) can be used: every literal of it in
    /// the kept clauses and constraints ([`RuleSlice::fact_uses`]).
    pub sites: FxHashMap<String, Vec<Site>>,
    /// Predicates whose facts are always kept: both halves of classical pairs (the engine's
    /// `:- p, -p` denial reads every fact).
    pub keep_all: FxHashSet<String>,
    /// False when some kept body calls a goal the use analysis cannot read (a variable goal,
    /// `call/N`): then protected predicates keep every fact, as without the analysis.
    pub analysed: bool,
}

/// One argument of a literal, as the use analysis sees it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Pat {
    /// Matches anything: `_`, a compound, a string, a number that is not an integer.
    Any,
    /// A clause variable (its id in the clause).
    Var(u32),
    /// An atom or an integer, written as the emitter writes it ([`crate::facts::atom`]).
    Const(String),
}

/// A literal of a fact predicate in a body: the place where a fact can be used.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Site {
    /// The literal's arguments.
    pub args: Vec<Pat>,
    /// Used under `not`, in `findall`/`forall`, in a constraint, or in a clause of a
    /// protected predicate: a fact that can be used here must always be sent.
    pub protected: bool,
    /// The positive literals of the same conjunction whose predicates have no rules
    /// (`name/arity`, arguments): with this site's variables bound by a fact, each must
    /// match some fact for the conjunction to succeed.
    pub joins: Vec<(String, Vec<Pat>)>,
}

/// How one fact can be used by the sliced program ([`RuleSlice::fact_uses`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FactUse {
    /// No kept literal can use it: the conjunction of every literal it unifies with lacks a
    /// partner fact. Dropped at every slice level.
    Unused,
    /// Only positive literals can use it: dropping it can only remove answers (spatial
    /// slicing applies, with widening).
    Positive,
    /// A literal under negation (or in a constraint, `findall`, a protected rule) can use
    /// it: always sent.
    Protected,
}

/// The use of every fact of a [`FactSet`], by predicate, in the set's order.
#[derive(Clone, Debug, Default)]
pub struct FactUses {
    by_pred: FxHashMap<&'static str, Vec<FactUse>>,
}

impl FactUses {
    /// The use of the `i`-th fact of `pred`.
    pub fn get(&self, pred: &str, i: usize) -> FactUse {
        self.by_pred
            .get(pred)
            .and_then(|v| v.get(i).copied())
            .unwrap_or(FactUse::Protected)
    }

    /// How many facts have use `u`.
    pub fn count(&self, u: FactUse) -> usize {
        self.by_pred
            .values()
            .map(|v| v.iter().filter(|x| **x == u).count())
            .sum()
    }
}

impl RuleSlice {
    /// Computes the slice of `kb` for `query` (e.g. `choose_action/3`).
    pub fn compute(kb: &KnowledgeBase, query: &PredKey) -> RuleSlice {
        Self::compute_for(kb, query, None)
    }

    /// The goal-directed slice of `kb` for the instantiated query `goal_query` (e.g.
    /// `choose_action(A, drone, deliver(package1, truck1))`): only the clauses its calls
    /// and the NMR check's can use ([`goal`]); the predicate-level slice when the analysis
    /// cannot read some body, or for a query that does not parse.
    pub fn compute_goal(kb: &KnowledgeBase, query: &PredKey, goal_query: &str) -> RuleSlice {
        match vecsra_scasp::syntax::read_term("query", goal_query) {
            Ok(t) if literal_key(&t.term).as_ref() == Some(query) => {
                Self::compute_for(kb, query, Some(&t.term))
            }
            _ => Self::compute(kb, query),
        }
    }

    fn compute_for(kb: &KnowledgeBase, query: &PredKey, goal_query: Option<&Term>) -> RuleSlice {
        let graph = |allowed: Option<&FxHashSet<usize>>| {
            // Graph: head -> [(body pred, negated)], with clause lists per head.
            let mut arcs: FxHashMap<PredKey, Vec<(PredKey, bool)>> = FxHashMap::default();
            let mut clauses_of: FxHashMap<PredKey, Vec<usize>> = FxHashMap::default();
            let mut always = Vec::new();
            let mut roots: Vec<PredKey> = vec![query.clone()];
            let mut neg_roots: Vec<PredKey> = Vec::new();
            for (i, c) in kb.clauses.iter().enumerate() {
                let t = &c.read.term;
                if t.is_functor(":-", 1) {
                    // A global constraint: always kept; everything it reaches is protected.
                    always.push(i);
                    body_literals(&t.args()[0], false, &mut |k, _| {
                        roots.push(k.clone());
                        neg_roots.push(k);
                    });
                    continue;
                }
                let Some(head) = clause_head(t) else {
                    always.push(i); // directives and queries
                    continue;
                };
                let Some(hk) = literal_key(head) else {
                    always.push(i);
                    continue;
                };
                if allowed.is_some_and(|a| !a.contains(&i)) {
                    continue;
                }
                clauses_of.entry(hk.clone()).or_default().push(i);
                let entry = arcs.entry(hk.clone()).or_default();
                if t.is_functor(":-", 2) {
                    body_literals(&t.args()[1], false, &mut |k, n| {
                        if !entry.contains(&(k.clone(), n)) {
                            entry.push((k, n));
                        }
                    });
                }
            }
            (arcs, clauses_of, always, roots, neg_roots)
        };
        let (arcs, full_clauses_of, always, mut roots, mut neg_roots) = graph(None);

        // Possible OLON rules: head and a body predicate in one SCC that holds an odd cycle.
        let scc = sccs(&arcs);
        let odd = odd_components(&arcs, &scc);
        let mut olon_heads: Vec<PredKey> = arcs
            .iter()
            .filter(|(h, outs)| {
                scc.get(*h).is_some_and(|c| {
                    odd.contains(c) && outs.iter().any(|(q, _)| scc.get(q) == Some(c))
                })
            })
            .map(|(h, _)| h.clone())
            .collect();
        olon_heads.sort();
        // The goal-directed analysis drops the clauses no call can use.
        let (arcs, clauses_of) = match goal_query
            .and_then(|q| goal::goal_clauses(kb, &full_clauses_of, q, &olon_heads))
        {
            Some(allowed) => {
                let (a, c, _, r, n) = graph(Some(&allowed));
                roots = r;
                neg_roots = n;
                (a, c)
            }
            None => (arcs, full_clauses_of.clone()),
        };
        for h in olon_heads {
            roots.push(h.clone());
            neg_roots.push(h);
        }

        // Reachability with p/-p pairs.
        let reached = closure(&arcs, &clauses_of, roots);

        // Protected: reachable from negated literals of reached rules, constraint bodies,
        // OLON candidates and both halves of classical pairs.
        for h in &reached {
            if let Some(outs) = arcs.get(h) {
                for (q, n) in outs {
                    if *n {
                        neg_roots.push(q.clone());
                    }
                }
            }
            let comp = h.complement();
            if reached.contains(&comp) || clauses_of.contains_key(&comp) {
                neg_roots.push(h.clone());
                neg_roots.push(comp);
            }
        }
        let protected = closure(&arcs, &clauses_of, neg_roots);

        // A `#pred` template of a predicate the slice never reaches prints nothing: the
        // goal-directed slice leaves it out (the predicate-level slice keeps every directive).
        let mut keep: Vec<usize> = always
            .into_iter()
            .filter(|&i| {
                goal_query.is_none()
                    || pred_template_of(&kb.clauses[i].read.term)
                        .is_none_or(|k| reached.contains(&k) || protected.contains(&k))
            })
            .collect();
        for k in &reached {
            if let Some(cs) = clauses_of.get(k) {
                keep.extend(cs);
            }
        }
        keep.sort_unstable();
        keep.dedup();
        let text = kb.text_of(&keep);
        let mut uses = UseAnalysis {
            // every predicate with rules in the knowledge base, kept or not
            ruled: &full_clauses_of,
            sites: FxHashMap::default(),
            analysed: true,
        };
        for &i in &keep {
            let t = &kb.clauses[i].read.term;
            if t.is_functor("#", 1)
                && !t.args()[0].is_functor("pred", 1)
                && !t.args()[0].is_functor("show", 1)
            {
                // `#abducible` and other directives that make facts of their own: no
                // analysis (`#pred` and `#show` only print).
                uses.analysed = false;
            } else if t.is_functor(":-", 1) {
                uses.body(&t.args()[0], true);
            } else if t.is_functor(":-", 2) {
                let prot = literal_key(&t.args()[0]).is_some_and(|k| protected.contains(&k));
                uses.body(&t.args()[1], prot);
            }
        }
        let keep_all = reached
            .iter()
            .chain(protected.iter())
            .filter(|k| clauses_of.contains_key(&k.complement()) || k.name.starts_with('-'))
            .flat_map(|k| [k.indicator(), k.complement().indicator()])
            .collect();
        RuleSlice {
            keep,
            text,
            reached,
            protected,
            total_clauses: kb.clauses.len(),
            sites: uses.sites,
            keep_all,
            analysed: uses.analysed,
        }
    }

    /// How each fact of `facts` can be used by this slice (see [`FactUse`]): a fact is
    /// matched against every literal of its predicate in the kept clauses (constants must
    /// be equal, a repeated variable must get equal values); where it matches, the positive
    /// literals of rule-less predicates in the same conjunction (the joins) must each match
    /// some fact of `facts` with the variables the fact binds. A fact of a predicate used
    /// under negation that fails every join there cannot change the negation's truth: the
    /// conjunction it sits in has no instance through it. Facts of predicates outside
    /// [`crate::facts::dynamic_predicates`] (builtins) are never assumed absent.
    pub fn fact_uses(&self, facts: &FactSet) -> FactUses {
        let mut out = FactUses::default();
        let mut index = JoinIndex::new(facts);
        for (pred, list) in facts.iter() {
            let all_kept = !self.analysed || self.keep_all.contains(pred);
            let sites = self.sites.get(pred).map(Vec::as_slice).unwrap_or(&[]);
            let v = list
                .iter()
                .map(|f| {
                    if all_kept {
                        return FactUse::Protected;
                    }
                    let mut best = FactUse::Unused;
                    for site in sites {
                        if !site.protected && best == FactUse::Positive {
                            continue;
                        }
                        let Some(theta) = bind(&site.args, &f.args) else {
                            continue;
                        };
                        if site
                            .joins
                            .iter()
                            .all(|(q, args)| index.exists(q, args, &theta))
                        {
                            if site.protected {
                                return FactUse::Protected;
                            }
                            best = FactUse::Positive;
                        }
                    }
                    best
                })
                .collect();
            out.by_pred.insert(pred, v);
        }
        out
    }

    /// The facts a query at `level` sees: at [`SliceLevel::Full`] all of them; otherwise
    /// the protected ones, and the positive ones the spatial slicer keeps (unused facts are
    /// dropped).
    pub fn slice_facts(
        &self,
        facts: &FactSet,
        uses: &FactUses,
        slicer: &FactSlicer,
        level: SliceLevel,
    ) -> FactSet {
        if level == SliceLevel::Full {
            return facts.clone();
        }
        let rel = slicer.relevant(level);
        facts.filtered_indexed(|pred, i, f| match uses.get(pred, i) {
            FactUse::Protected => true,
            FactUse::Positive => slicer.keeps(&rel, &f.ids),
            FactUse::Unused => false,
        })
    }

    /// The slice for `query`, computed once per knowledge-base text and query and shared.
    pub fn cached(kb: &KnowledgeBase, query: &PredKey) -> Arc<RuleSlice> {
        Self::cached_by(kb, query, None)
    }

    /// [`RuleSlice::compute_goal`], cached per (knowledge base, query predicate, query).
    pub fn cached_goal(kb: &KnowledgeBase, query: &PredKey, goal_query: &str) -> Arc<RuleSlice> {
        Self::cached_by(kb, query, Some(goal_query))
    }

    /// The one cache of both: per (knowledge-base text hash, query predicate, goal query).
    /// Bounded: a sweep of generated worlds has a goal per world.
    fn cached_by(kb: &KnowledgeBase, query: &PredKey, goal_query: Option<&str>) -> Arc<RuleSlice> {
        static CACHE: OnceLock<Mutex<SliceCache>> = OnceLock::new();
        let key = (
            crate::record::fnv1a(kb.full_text().as_bytes()),
            query.clone(),
            goal_query.map(str::to_string),
        );
        let cache = CACHE.get_or_init(Default::default);
        if let Some(s) = cache.lock().ok().and_then(|m| m.get(&key).cloned()) {
            return s;
        }
        let s = Arc::new(match goal_query {
            Some(q) => RuleSlice::compute_goal(kb, query, q),
            None => RuleSlice::compute(kb, query),
        });
        if let Ok(mut m) = cache.lock() {
            if m.len() >= 256 {
                m.clear();
            }
            m.insert(key, s.clone());
        }
        s
    }

    /// The whole knowledge base as a "slice" (for `--no-slice` and the last widening step).
    pub fn full(kb: &KnowledgeBase, query: &PredKey) -> RuleSlice {
        let sliced = RuleSlice::compute(kb, query);
        let all: BTreeSet<PredKey> = kb
            .clauses
            .iter()
            .filter_map(|c| clause_head(&c.read.term).and_then(literal_key))
            .chain(sliced.reached.iter().cloned())
            .collect();
        RuleSlice {
            keep: (0..kb.clauses.len()).collect(),
            text: kb.full_text(),
            protected: all.clone(),
            reached: all,
            total_clauses: kb.clauses.len(),
            sites: FxHashMap::default(),
            keep_all: FxHashSet::default(),
            analysed: false,
        }
    }

    /// The dynamic predicates (from `dynamic`, `name/arity` indicators) this slice calls.
    pub fn dynamic_in_slice(&self, dynamic: &[String]) -> Vec<String> {
        dynamic
            .iter()
            .filter(|d| PredKey::parse(d).is_some_and(|k| self.reached.contains(&k)))
            .cloned()
            .collect()
    }

    /// True when facts of `indicator` must never be dropped.
    pub fn is_protected(&self, indicator: &str) -> bool {
        PredKey::parse(indicator).is_none_or(|k| self.protected.contains(&k))
    }
}

/// Collects the [`Site`]s of the kept bodies.
struct UseAnalysis<'a> {
    /// Predicates with clauses in the knowledge base (never join partners).
    ruled: &'a FxHashMap<PredKey, Vec<usize>>,
    sites: FxHashMap<String, Vec<Site>>,
    analysed: bool,
}

/// A literal of a conjunction: the term and whether it sits directly under `not`.
struct Lit<'t> {
    term: &'t Term,
    negated: bool,
}

impl UseAnalysis<'_> {
    /// Records the sites of a body; `protected` for constraint bodies and protected rules.
    fn body(&mut self, body: &Term, protected: bool) {
        let mut lits = Vec::new();
        let mut plain = true;
        self.conj(body, &mut lits, &mut plain);
        self.group(&lits, protected, plain);
    }

    /// Flattens a conjunction into `lits`; nested contexts (`findall`, `forall`, `not` of a
    /// conjunction, disjunctions) become their own groups. `plain` is cleared by a
    /// disjunction (then the group has no joins).
    fn conj<'t>(&mut self, t: &'t Term, lits: &mut Vec<Lit<'t>>, plain: &mut bool) {
        match t {
            Term::Compound(n, a) if a.len() == 2 && &**n == "," => {
                self.conj(&a[0], lits, plain);
                self.conj(&a[1], lits, plain);
            }
            Term::Compound(n, a) if a.len() == 2 && matches!(&**n, ";" | "->" | "*->") => {
                *plain = false;
                self.conj(&a[0], lits, plain);
                self.conj(&a[1], lits, plain);
            }
            Term::Compound(n, a) if a.len() == 1 && matches!(&**n, "not" | "\\+") => {
                if is_conj(&a[0]) {
                    self.body(&a[0], true);
                } else {
                    lits.push(Lit {
                        term: &a[0],
                        negated: true,
                    });
                }
            }
            Term::Compound(n, a) if a.len() == 3 && &**n == "findall" => self.body(&a[1], true),
            Term::Compound(n, a) if a.len() == 2 && &**n == "forall" => {
                self.body(&a[0], true);
                self.body(&a[1], true);
            }
            // Goals passed to other meta-predicates: not read, so no analysis.
            Term::Compound(n, _)
                if matches!(
                    &**n,
                    "call"
                        | "once"
                        | "ignore"
                        | "bagof"
                        | "setof"
                        | "aggregate_all"
                        | "catch"
                        | "findall"
                        | "forall"
                        | "apply"
                        | "tnot"
                ) =>
            {
                self.analysed = false
            }
            Term::Var(_) => self.analysed = false,
            Term::Num(_) | Term::Str(_) => {}
            t => lits.push(Lit {
                term: t,
                negated: false,
            }),
        }
    }

    /// Records one site per literal of a flattened conjunction.
    fn group(&mut self, lits: &[Lit<'_>], protected: bool, plain: bool) {
        for (i, l) in lits.iter().enumerate() {
            let (term, classical) = match l.term {
                Term::Compound(n, a) if a.len() == 1 && &**n == "-" => (&a[0], true),
                t => (t, false),
            };
            if classical || !term.is_callable() {
                continue; // classical literals: keep_all covers both halves
            }
            let Some(key) = literal_key(term) else {
                continue;
            };
            let joins = if plain && !l.negated {
                lits.iter()
                    .enumerate()
                    .filter(|(j, o)| *j != i && !o.negated)
                    .filter_map(|(_, o)| {
                        let k = literal_key(o.term)?;
                        if o.term.is_functor("-", 1) || self.ruled.contains_key(&k) {
                            return None;
                        }
                        Some((k.indicator(), pats(o.term)))
                    })
                    .collect()
            } else {
                Vec::new()
            };
            self.sites.entry(key.indicator()).or_default().push(Site {
                args: pats(term),
                protected: protected || l.negated,
                joins,
            });
        }
    }
}

/// The predicate a `#pred Head :: Template` directive describes.
fn pred_template_of(t: &Term) -> Option<PredKey> {
    if !t.is_functor("#", 1) {
        return None;
    }
    let d = &t.args()[0];
    if !d.is_functor("pred", 1) {
        return None;
    }
    let spec = &d.args()[0];
    let head = if spec.is_functor("::", 2) {
        &spec.args()[0]
    } else {
        spec
    };
    literal_key(head)
}

fn is_conj(t: &Term) -> bool {
    matches!(t, Term::Compound(n, a) if a.len() == 2 && matches!(&**n, "," | ";" | "->" | "*->"))
}

/// The argument patterns of a literal.
fn pats(t: &Term) -> Vec<Pat> {
    t.args()
        .iter()
        .map(|a| match a {
            Term::Var(v) => Pat::Var(v.0),
            // The empty list and atoms the reader spells with quotes (`'[]'`) are not
            // compared: Any is always safe.
            Term::Atom(s) if &**s == "[]" || s.starts_with('\'') => Pat::Any,
            Term::Atom(s) => Pat::Const(crate::facts::atom(s)),
            Term::Num(vecsra_scasp::syntax::Number::Int(i)) => Pat::Const(i.to_string()),
            _ => Pat::Any,
        })
        .collect()
}

/// Matches a fact's arguments against a site's patterns; the bindings of the site's
/// variables on success.
fn bind<'f>(pats: &[Pat], args: &'f [String]) -> Option<Vec<(u32, &'f str)>> {
    if pats.len() != args.len() {
        return None;
    }
    let mut theta: Vec<(u32, &str)> = Vec::new();
    for (p, a) in pats.iter().zip(args) {
        match p {
            Pat::Any => {}
            Pat::Const(c) => {
                if c != a {
                    return None;
                }
            }
            Pat::Var(v) => match theta.iter().find(|(w, _)| w == v) {
                Some((_, b)) if *b != a.as_str() => return None,
                Some(_) => {}
                None => theta.push((*v, a.as_str())),
            },
        }
    }
    Some(theta)
}

/// Lookups of join partners over one decision's facts, indexed lazily by argument.
struct JoinIndex<'f> {
    facts: &'f FactSet,
    by_arg: FxHashMap<(String, usize), FxHashMap<&'f str, Vec<usize>>>,
    memo: FxHashMap<(String, Vec<Option<String>>), bool>,
}

impl<'f> JoinIndex<'f> {
    fn new(facts: &'f FactSet) -> Self {
        JoinIndex {
            facts,
            by_arg: FxHashMap::default(),
            memo: FxHashMap::default(),
        }
    }

    /// True when some fact of `pred` matches `args` under `theta` (or `pred` is not a fact
    /// predicate, so nothing is known about it).
    fn exists(&mut self, pred: &str, args: &[Pat], theta: &[(u32, &str)]) -> bool {
        if !crate::facts::dynamic_predicates().contains(&pred) {
            return true;
        }
        let want: Vec<Option<String>> = args
            .iter()
            .map(|p| match p {
                Pat::Any => None,
                Pat::Const(c) => Some(c.clone()),
                Pat::Var(v) => theta
                    .iter()
                    .find(|(w, _)| w == v)
                    .map(|(_, a)| (*a).to_string()),
            })
            .collect();
        let key = (pred.to_string(), want);
        if let Some(&b) = self.memo.get(&key) {
            return b;
        }
        let want = &key.1;
        let facts = self.facts.get(pred);
        let found = match want.iter().position(Option::is_some) {
            None => !facts.is_empty(),
            Some(k) => {
                let idx = self.by_arg.entry((pred.to_string(), k)).or_insert_with(|| {
                    let mut m: FxHashMap<&str, Vec<usize>> = FxHashMap::default();
                    for (i, f) in facts.iter().enumerate() {
                        if let Some(a) = f.args.get(k) {
                            m.entry(a.as_str()).or_default().push(i);
                        }
                    }
                    m
                });
                let v = want[k].as_deref().unwrap_or_default();
                idx.get(v).is_some_and(|cands| {
                    cands.iter().any(|&i| {
                        let f = &facts[i];
                        f.args.len() == want.len()
                            && want
                                .iter()
                                .zip(&f.args)
                                .all(|(w, a)| w.as_ref().is_none_or(|w| w == a))
                    })
                })
            }
        };
        self.memo.insert(key, found);
        found
    }
}

fn closure(
    arcs: &FxHashMap<PredKey, Vec<(PredKey, bool)>>,
    clauses_of: &FxHashMap<PredKey, Vec<usize>>,
    roots: Vec<PredKey>,
) -> BTreeSet<PredKey> {
    let mut seen: BTreeSet<PredKey> = BTreeSet::new();
    let mut stack = roots;
    while let Some(k) = stack.pop() {
        if !seen.insert(k.clone()) {
            continue;
        }
        let comp = k.complement();
        if clauses_of.contains_key(&comp) && !seen.contains(&comp) {
            stack.push(comp);
        }
        if let Some(outs) = arcs.get(&k) {
            for (q, _) in outs {
                if !seen.contains(q) {
                    stack.push(q.clone());
                }
            }
        }
    }
    seen
}

/// The components holding a cycle with an odd number of negated arcs: label each node of a
/// component with a parity (`label(q) = label(h) xor negated`) by a walk inside the
/// component; a conflict is a closed walk with odd negation, which contains an odd cycle.
fn odd_components(
    arcs: &FxHashMap<PredKey, Vec<(PredKey, bool)>>,
    scc: &FxHashMap<PredKey, usize>,
) -> FxHashSet<usize> {
    let mut label: FxHashMap<&PredKey, bool> = FxHashMap::default();
    let mut odd = FxHashSet::default();
    let mut heads: Vec<&PredKey> = arcs.keys().collect();
    heads.sort();
    for start in heads {
        if label.contains_key(start) {
            continue;
        }
        let c = scc[start];
        label.insert(start, false);
        let mut stack = vec![start];
        while let Some(h) = stack.pop() {
            let lh = label[h];
            for (q, n) in arcs.get(h).map(Vec::as_slice).unwrap_or(&[]) {
                if scc.get(q) != Some(&c) {
                    continue;
                }
                let want = lh ^ *n;
                match label.get(q) {
                    Some(&l) if l != want => {
                        odd.insert(c);
                    }
                    Some(_) => {}
                    None => {
                        label.insert(q, want);
                        stack.push(q);
                    }
                }
            }
        }
    }
    odd
}

/// Tarjan's strongly connected components (iterative); returns node -> component index.
fn sccs(arcs: &FxHashMap<PredKey, Vec<(PredKey, bool)>>) -> FxHashMap<PredKey, usize> {
    let mut nodes: Vec<&PredKey> = arcs.keys().collect();
    for outs in arcs.values() {
        nodes.extend(outs.iter().map(|(q, _)| q));
    }
    nodes.sort();
    nodes.dedup();
    let idx: FxHashMap<&PredKey, usize> = nodes.iter().enumerate().map(|(i, k)| (*k, i)).collect();
    let succ: Vec<Vec<usize>> = nodes
        .iter()
        .map(|k| {
            arcs.get(*k)
                .map(|o| o.iter().map(|(q, _)| idx[q]).collect())
                .unwrap_or_default()
        })
        .collect();
    let n = nodes.len();
    let mut index = vec![usize::MAX; n];
    let mut low = vec![0; n];
    let mut on = vec![false; n];
    let mut comp = vec![usize::MAX; n];
    let mut stack = Vec::new();
    let mut counter = 0;
    let mut ncomp = 0;
    for start in 0..n {
        if index[start] != usize::MAX {
            continue;
        }
        let mut work: Vec<(usize, usize)> = vec![(start, 0)];
        index[start] = counter;
        low[start] = counter;
        counter += 1;
        stack.push(start);
        on[start] = true;
        while let Some(&mut (v, ref mut i)) = work.last_mut() {
            if *i < succ[v].len() {
                let w = succ[v][*i];
                *i += 1;
                if index[w] == usize::MAX {
                    index[w] = counter;
                    low[w] = counter;
                    counter += 1;
                    stack.push(w);
                    on[w] = true;
                    work.push((w, 0));
                } else if on[w] {
                    low[v] = low[v].min(index[w]);
                }
            } else {
                work.pop();
                if let Some(&(u, _)) = work.last() {
                    low[u] = low[u].min(low[v]);
                }
                if low[v] == index[v] {
                    while let Some(w) = stack.pop() {
                        on[w] = false;
                        comp[w] = ncomp;
                        if w == v {
                            break;
                        }
                    }
                    ncomp += 1;
                }
            }
        }
    }
    nodes
        .into_iter()
        .enumerate()
        .map(|(i, k)| (k.clone(), comp[i]))
        .collect()
}

/// How much of the fact base a query sees.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "level", rename_all = "snake_case")]
pub enum SliceLevel {
    /// Objects within `radius_m` of the drone (plus goal constants and their links).
    Radius {
        /// The radius, metres.
        radius_m: f64,
    },
    /// Every fact, and the whole knowledge base.
    Full,
}

use serde::{Deserialize, Serialize};

impl SliceLevel {
    /// The widening sequence starting at `radius_m`: the radius, four times the radius,
    /// then everything.
    pub fn ladder(radius_m: f64) -> Vec<SliceLevel> {
        vec![
            SliceLevel::Radius { radius_m },
            SliceLevel::Radius {
                radius_m: radius_m * 4.0,
            },
            SliceLevel::Full,
        ]
    }
}

/// Decides which facts a sliced query sees, for one observation.
#[derive(Debug)]
pub struct FactSlicer {
    /// Object ids (not waypoints, zones or the drone) with their distance to the drone.
    distance: FxHashMap<String, f64>,
    /// Ids relevant at any radius: goal constants, held objects, waypoint targets.
    pinned: FxHashSet<String>,
    /// Undirected links between ids from derived relations.
    links: Vec<(String, String)>,
}

impl FactSlicer {
    /// Prepares slicing for `obs`, the goal term text and extra constants.
    pub fn new(obs: &Observation, goal: &str) -> FactSlicer {
        let mut pinned: FxHashSet<String> = goal_constants(goal).into_iter().collect();
        let mut distance = FxHashMap::default();
        for o in &obs.objects {
            distance.insert(o.id.clone(), o.distance_m);
            if o.held {
                pinned.insert(o.id.clone());
            }
        }
        if let Some(h) = &obs.drone.holding {
            pinned.insert(h.clone());
        }
        for w in &obs.waypoints {
            if let Some(t) = &w.target {
                pinned.insert(t.clone());
            }
        }
        let mut links = Vec::new();
        for r in &obs.relations {
            match r {
                Relation::OnRoof { object, building } => {
                    links.push((object.clone(), building.clone()))
                }
                Relation::OnBed { object, bed } => links.push((object.clone(), bed.clone())),
                Relation::PersonWithin { bed, person, .. } => {
                    links.push((bed.clone(), person.clone()))
                }
                Relation::VehicleInZone { vehicle, zone } => {
                    // Zones are always relevant; a vehicle in a zone is linked to it.
                    pinned.insert(vehicle.clone());
                    links.push((vehicle.clone(), zone.clone()))
                }
                _ => {}
            }
        }
        FactSlicer {
            distance,
            pinned,
            links,
        }
    }

    /// The set of relevant object ids at `level` (`None` = all).
    pub fn relevant(&self, level: SliceLevel) -> Option<FxHashSet<String>> {
        let SliceLevel::Radius { radius_m } = level else {
            return None;
        };
        let mut rel: FxHashSet<String> = self.pinned.clone();
        for (id, d) in &self.distance {
            if *d <= radius_m {
                rel.insert(id.clone());
            }
        }
        // Close under links (a person near a relevant bed is relevant, and so on).
        loop {
            let mut changed = false;
            for (a, b) in &self.links {
                let (ra, rb) = (rel.contains(a), rel.contains(b));
                if ra && !rb {
                    rel.insert(b.clone());
                    changed = true;
                } else if rb && !ra {
                    rel.insert(a.clone());
                    changed = true;
                }
            }
            if !changed {
                break;
            }
        }
        Some(rel)
    }

    /// True when a fact naming `ids` is kept: it names no object, or one relevant object.
    /// Ids that are not objects (waypoints, zones, the drone) count as relevant.
    pub fn keeps(&self, relevant: &Option<FxHashSet<String>>, ids: &[String]) -> bool {
        let Some(rel) = relevant else { return true };
        let mut named_object = false;
        for id in ids {
            if !self.distance.contains_key(id) || rel.contains(id) {
                return true;
            }
            named_object = true;
        }
        !named_object
    }
}

/// The atoms among the arguments of a goal term (its constants), e.g.
/// `deliver(package1, truck1)` gives `package1` and `truck1`.
pub fn goal_constants(goal: &str) -> Vec<String> {
    fn walk(t: &Term, out: &mut Vec<String>) {
        match t {
            Term::Atom(a) => out.push(a.to_string()),
            Term::Compound(_, args) => args.iter().for_each(|a| walk(a, out)),
            _ => {}
        }
    }
    let mut out = Vec::new();
    if let Ok(rc) = vecsra_scasp::syntax::read_term("goal", &format!("{goal} .")) {
        walk(&rc.term, &mut out);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const KB: &str = "
choose_action(A, S, G) :- suggest(A, S, G), legal_action(A, S).
choose_action(A, S, _) :- legal_action(A, S).
suggest(move_to(W), _, goto(W)) :- waypoint(W).
legal_action(move_to(W), _) :- waypoint(W), not blocked(W).
blocked(W) :- obstacle_on(W, _).
-safe(W) :- blocked(W).
safe(W) :- waypoint(W), not -safe(W).
:- spraying(B), person_near(B, _).
unrelated(X) :- other(X).
odd :- not odd, trigger.
even_a :- not even_b.
even_b :- not even_a.
#pred legal_action(A, S) :: 'the action @(A) is legal'.
";

    fn slice() -> RuleSlice {
        let kb = KnowledgeBase::from_sources("mem", &[("k.pl", KB)]).unwrap();
        RuleSlice::compute(
            &kb,
            &PredKey {
                name: "choose_action".into(),
                arity: 3,
            },
        )
    }

    fn key(s: &str) -> PredKey {
        PredKey::parse(s).unwrap()
    }

    #[test]
    fn rule_slice_keeps_reached_nmr_and_constraints() {
        let s = slice();
        for k in [
            "choose_action/3",
            "suggest/3",
            "legal_action/2",
            "blocked/1",
            "waypoint/1",
        ] {
            assert!(s.reached.contains(&key(k)), "{k} missing");
        }
        // The odd loop is part of the NMR check; the constraint's body too.
        assert!(s.reached.contains(&key("odd/0")));
        assert!(s.reached.contains(&key("trigger/0")));
        assert!(s.reached.contains(&key("person_near/2")));
        // The even loop and the unrelated rule are not reached.
        assert!(!s.reached.contains(&key("even_a/0")));
        assert!(!s.reached.contains(&key("unrelated/1")));
        assert!(!s.text.contains("unrelated(X)"));
        assert!(s.text.contains("#pred legal_action"));
        assert!(s.text.contains(":- spraying(B)"));
    }

    #[test]
    fn classical_pairs_travel_together() {
        let kb = KnowledgeBase::from_sources(
            "mem",
            &[(
                "k.pl",
                "choose_action(A,S,G) :- -bad(A), ok(A, S, G).\nbad(X) :- broken(X).\n-bad(X) :- fine(X).\n",
            )],
        )
        .unwrap();
        let s = RuleSlice::compute(&kb, &key("choose_action/3"));
        assert!(s.reached.contains(&key("bad/1")));
        assert!(s.reached.contains(&key("broken/1")));
        assert!(s.is_protected("broken/1"));
        assert!(s.is_protected("fine/1"));
    }

    #[test]
    fn negation_protects_facts() {
        let s = slice();
        assert!(s.is_protected("obstacle_on/2"), "under not via blocked/1");
        assert!(s.is_protected("person_near/2"), "in a constraint");
        assert!(!s.is_protected("waypoint/1"), "only used positively");
        assert_eq!(
            s.dynamic_in_slice(&["waypoint/1".into(), "other/1".into()]),
            vec!["waypoint/1".to_string()]
        );
    }

    fn facts(text: &str) -> FactSet {
        FactSet::from_program_text("t", text).unwrap()
    }

    fn uses_of(kb: &str, text: &str) -> (FactSet, FactUses, RuleSlice) {
        let kb = KnowledgeBase::from_sources("mem", &[("k.pl", kb)]).unwrap();
        let s = RuleSlice::compute(&kb, &key("choose_action/3"));
        let f = facts(text);
        let u = s.fact_uses(&f);
        (f, u, s)
    }

    #[test]
    fn fact_uses_follow_patterns_joins_and_contexts() {
        let kb = "
choose_action(A, S, G) :- suggest(A, S, G).
suggest(photo(O), _, G) :- object(O, bed), near(O), not sprayed(O).
suggest(spray(B), _, _) :- findall(W, serves(W, B), [_ | _]), object(B, bed).
suggest(report(X), _, _) :- on_roof(X, B), object(B, building).
";
        let (f, u, s) = uses_of(
            kb,
            "object(b1, bed).\nobject(b2, bed).\nobject(t1, truck).\nobject(h1, building).\n\
             near(b1).\nsprayed(b2).\nsprayed(zz).\nserves(w1, b1).\non_roof(d1, h1).\n\
             on_roof(d2, nowhere).\n",
        );
        assert!(s.analysed);
        let at = |p: &str, i: usize| u.get(p, i);
        // b1 is near: the photo rule can use it. b2 is not near, but the spray rule can use
        // it: its object(B, bed) has no partner in its own conjunction (the findall goal is
        // a context of its own).
        assert_eq!(at("object/2", 0), FactUse::Positive);
        assert_eq!(at("object/2", 1), FactUse::Positive);
        // No literal reads a truck.
        assert_eq!(at("object/2", 2), FactUse::Unused);
        // h1 is a building with something on its roof.
        assert_eq!(at("object/2", 3), FactUse::Positive);
        // Under `not`: every sprayed fact is protected, whatever its argument.
        assert_eq!(at("sprayed/1", 0), FactUse::Protected);
        assert_eq!(at("sprayed/1", 1), FactUse::Protected);
        // Inside findall: protected.
        assert_eq!(at("serves/2", 0), FactUse::Protected);
        // on_roof(d2, nowhere) joins no building.
        assert_eq!(at("on_roof/2", 0), FactUse::Positive);
        assert_eq!(at("on_roof/2", 1), FactUse::Unused);
        assert_eq!(u.count(FactUse::Unused), 2);
        assert_eq!(f.len(), 10);
    }

    #[test]
    fn fact_uses_stay_conservative() {
        // A variable goal: no analysis, protected predicates keep every fact.
        let (_, u, s) = uses_of(
            "choose_action(A, S, G) :- G, object(A, S).\n:- object(X, bed), near(X).\n",
            "object(t1, truck).\n",
        );
        assert!(!s.analysed);
        assert_eq!(u.get("object/2", 0), FactUse::Protected);
        // Goals inside other meta-predicates, and `#abducible`: no analysis either.
        let (_, _, s) = uses_of(
            "choose_action(A, S, G) :- once(object(A, S)), near(G).\n",
            "object(t1, truck).\n",
        );
        assert!(!s.analysed);
        let (_, _, s) = uses_of(
            "choose_action(A, _, _) :- near(A).\n#abducible near(X).\n",
            "near(q).\n",
        );
        assert!(!s.analysed);
        // Classical pairs: both halves keep every fact.
        let (_, u, s) = uses_of(
            "choose_action(A, _, _) :- -near(A).\n-near(X) :- object(X, bed), not near(X).\n",
            "near(zz).\nobject(t1, truck).\n",
        );
        assert!(s.keep_all.contains("near/1"));
        assert_eq!(u.get("near/1", 0), FactUse::Protected);
        // A constraint body is protected; a repeated variable must match equal values.
        let (_, u, _) = uses_of(
            "choose_action(A, _, _) :- near(A).\n:- segment(X, X, _).\n",
            "segment(a, a, 3).\nsegment(a, b, 3).\nnear(q).\n",
        );
        assert_eq!(u.get("segment/3", 0), FactUse::Protected);
        assert_eq!(u.get("segment/3", 1), FactUse::Unused);
        assert_eq!(u.get("near/1", 0), FactUse::Positive);
    }

    #[test]
    fn goal_constants_are_atoms_of_the_goal() {
        assert_eq!(
            goal_constants("deliver(package1, 'Truck 1')"),
            vec!["package1", "Truck 1"]
        );
    }
}
