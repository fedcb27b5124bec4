//! The in-process reasoner backend, over the engine library API (`vecsra_scasp::api`,
//! docs/scasp-engine.md §6.7), for benches and for comparing against the pipe backend: the same
//! programs, facts and queries without a child process or JSON.
//!
//! Facts change with `Program::edit_facts_in_place`: one new program version per change,
//! with only the facts that changed (deltas with the checksum they leave, as over a pipe),
//! made from the current version in place (the reasoner holds the only handle between
//! queries). The answer's
//! text bindings and its typed compact justification tree come straight from the engine's
//! [`vecsra_scasp::api::Answer`] (`bindings_text`, `tree`), with the pipe backend's
//! options: what a pipe would carry, without encoding it.

use std::collections::HashMap;
use std::sync::Arc;

use vecsra_scasp::api::{self, Engine, EngineOptions, ForallAlgo, Program, QueryLimits, TreeMode};

use super::{Answer, LoadInfo, ProgramSpec, QueryOptions, QueryResult, QueryStatus, Reasoner};
use crate::error::CoreError;

/// The engine library in this process.
pub struct InProcReasoner {
    /// The engine's options besides the forall algorithm, which each load sets.
    opts: EngineOptions,
    programs: HashMap<String, Arc<Program>>,
    sent: super::SentFacts,
}

impl Default for InProcReasoner {
    fn default() -> Self {
        InProcReasoner::new()
    }
}

impl InProcReasoner {
    /// A reasoner with the engine's default options.
    pub fn new() -> InProcReasoner {
        InProcReasoner {
            opts: EngineOptions::default(),
            programs: HashMap::new(),
            sent: Default::default(),
        }
    }

    fn program(&self, name: &str) -> Result<&Arc<Program>, CoreError> {
        self.programs.get(name).ok_or_else(|| CoreError::InProcess {
            message: format!("no program named `{name}` is loaded"),
        })
    }
}

fn api_err(e: api::ApiError) -> CoreError {
    CoreError::InProcess {
        message: e.to_string(),
    }
}

impl Reasoner for InProcReasoner {
    fn backend(&self) -> String {
        "inproc".into()
    }

    fn load(&mut self, program: &ProgramSpec) -> Result<LoadInfo, CoreError> {
        let dynamic: Vec<&str> = program.dynamic.iter().map(String::as_str).collect();
        let t = std::time::Instant::now();
        let engine = Engine::new(EngineOptions {
            forall: match program.forall {
                super::Forall::All => ForallAlgo::All,
                super::Forall::Prev => ForallAlgo::Prev,
            },
            ..self.opts.clone()
        });
        let prog = engine
            .load_str(&program.name, &program.text, &dynamic)
            .map_err(api_err)?;
        let info = LoadInfo {
            warnings: prog.warnings.iter().map(|d| d.to_string()).collect(),
            compile_ms: super::ms(t.elapsed()),
        };
        self.sent.loaded(
            &program.name,
            &super::proto::LoadResp {
                version: prog.version(),
                checksum: Some(super::proto::Checksum(prog.checksum())),
                ..Default::default()
            },
        );
        self.programs.insert(program.name.clone(), prog);
        Ok(info)
    }

    fn replace_facts(
        &mut self,
        program: &str,
        facts: &[(String, String)],
    ) -> Result<usize, CoreError> {
        self.program(program)?;
        let change = self.sent.change(program, facts);
        let n = change.changed.len();
        if n > 0 {
            // one new program version for the whole change: the changed facts only, as
            // over a pipe, made in place from the current version (nothing else holds it)
            let replace: Vec<String> = change.replace.iter().map(|p| p.to_string()).collect();
            fn opt(s: &str) -> Option<&str> {
                (!s.is_empty()).then_some(s)
            }
            let Some(prog) = self.programs.get_mut(program) else {
                return Err(CoreError::InProcess {
                    message: format!("no program named `{program}` is loaded"),
                });
            };
            Program::edit_facts_in_place(
                prog,
                &replace,
                (!replace.is_empty()).then_some(change.text.as_str()),
                opt(&change.remove),
                opt(&change.add),
                change.is_delta().then_some(change.checksum.0),
            )
            .map_err(api_err)?;
            let resp = super::proto::FactsResp {
                facts: 0,
                version: prog.version(),
                checksum: Some(super::proto::Checksum(prog.checksum())),
            };
            self.sent.record(change, &resp);
        }
        Ok(n)
    }

    fn query(
        &mut self,
        program: &str,
        query: &str,
        opts: &QueryOptions,
    ) -> Result<QueryResult, CoreError> {
        let prog = self.program(program)?.clone();
        let t = std::time::Instant::now();
        let mut answers = prog
            .session()
            .query(
                query,
                QueryLimits {
                    max_answers: Some(1),
                    timeout: Some(opts.timeout),
                    ..QueryLimits::default()
                },
            )
            .map_err(api_err)?;
        let t_solve = std::time::Instant::now();
        let first = answers.next();
        let solve_ms = super::ms(t_solve.elapsed());
        // the engine's status is the protocol's (`QueryStatus` is `vecsra_scasp::Status`);
        // a search that stops after its first answer is complete
        let status = match &first {
            Some(Err(s)) => *s,
            _ => answers.status().unwrap_or(QueryStatus::Complete),
        };
        let steps = answers.steps();
        let answer = match first {
            Some(Ok(a)) => Some(Answer {
                // the pipe backend's options: `text` bindings named with the tree, and the
                // compact default (`mid`) tree
                bindings: a.bindings_text(true),
                tree: a.tree(TreeMode::Mid).map(|mut t| {
                    if opts.tree == super::TreeNeed::Reason {
                        super::cut_tree(&mut t, super::REASON_DEPTH);
                    }
                    t
                }),
                human: opts.human.then(|| a.human_text(Some(TreeMode::Mid))),
                steps: Some(steps),
            }),
            _ => None,
        };
        Ok(QueryResult {
            status,
            answer,
            engine_ms: super::ms(t.elapsed()),
            solve_ms: Some(solve_ms),
        })
    }

    fn restart(&mut self) -> Result<(), CoreError> {
        // Nothing to restart: programs live in this process.
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn facts_then_query() {
        let mut r = InProcReasoner::new();
        r.load(&ProgramSpec::new(
            "k",
            "choose_action(A, S, G) :- at(S, A), not blocked(A).\nblocked(x).\n",
            &["at/2"],
        ))
        .unwrap();
        let facts = vec![("at/2".to_string(), "at(d, x).\nat(d, w1).\n".to_string())];
        let mut decide = || {
            r.decide(
                "k",
                &facts,
                "choose_action(A, d, g)",
                &QueryOptions::default(),
            )
            .unwrap()
        };
        let d = decide();
        assert_eq!(d.timings.preds_sent, 1);
        let a = d.result.answer.unwrap();
        assert_eq!(a.bindings["A"], "w1");
        assert!(a.tree.is_some());
        // Unchanged facts are not sent again.
        assert_eq!(decide().timings.preds_sent, 0);
    }
}
