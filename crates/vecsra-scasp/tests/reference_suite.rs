//! The reference s(CASP)'s own test suite, run on our engine and counted (issue 14, item 5).
//!
//! Programs: every `*.pl` under the vendored `test/{all,le,min,small}_programs` folders,
//! **unique by content** (byte-identical files count once, under the first path in the
//! order all_programs, le_programs, min_programs, small_programs, then sorted). Programs
//! that the reference does not answer are left out when listed under "Suite: reference
//! gives no answer within 60 s" in `tests/conformance/KNOWN_DIFFERENCES.md` (so that this test
//! does not wait a minute for each); any other program whose reference run passes the
//! 60 s guard fails the test with a request to list it.
//!
//! Both engines run as the command line does, `-s0 FILE` in the program's folder (with
//! `--dcc` for the programs of a `dcc/` folder, which are written for it): ours is
//! the built binary, the reference a saved state of `prolog/scasp/main.pl` built once per
//! run in a temporary folder. Their outputs are read into answers (the `% Model` block and
//! the `% Bindings` block of each `Answer N`).
//!
//! Expected answer:
//! - where the program has a `.pass` file, the model count and the first model come from
//!   it, printed by the reference's own model printer (`reference_suite/pass_models.pl`);
//!   the first bindings (which a `.pass` does not store) come from the reference's run;
//! - otherwise all three come from the reference's run.
//!
//! A program **agrees** when the model count and the first answer's bindings are equal
//! (bindings compared line by line, exactly as printed, constraints included; a run that
//! passes the guard is a disagreement). As a stricter second figure, which is printed but
//! not enforced, the test also compares the first models: a model is the multiset of its
//! literals as printed (split at top-level commas, so the column layout does not matter),
//! with every variable name replaced by `_` (the `.pass` models were named together with
//! their trees, so their variables are named differently from the command line's, where
//! singletons print as `_`) and rationals written `N/D` (plain SWI-Prolog prints the
//! `.pass` models' rationals as `NrD`).
//!
//! Enforcement: the test prints agree/total per folder and fails when agreement is below
//! 95%, when a program that is not listed under "Suite: differences" in `KNOWN_DIFFERENCES.md`
//! disagrees, or when a listed one now agrees (the list must stay honest).
//!
//! Needs the vendored suite (`../shared/vendor/scasp` beside the workspace, or
//! `VECSRA_SCASP_VENDOR`) and `swipl` (`VECSRA_SWIPL`): without them it is skipped with a
//! printed reason, except with `CI=true`, where that is a failure.

mod common;

use common::{run_guarded, swipl, vendor_dir};
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::Mutex;
use std::time::Duration;

/// Hang guard of one reference run: the reference's own limit for a suite program.
const GUARD: Duration = Duration::from_secs(60);

/// Hang guard of one run of ours: a debug build on a loaded host is several times slower
/// than a release build (bec_tap_03_two_models: about 14 s of CPU in a debug build), and
/// the guard only turns a hang into a failure.
const OUR_GUARD: Duration = Duration::from_secs(300);

/// Skips (prints why) outside CI; fails in CI.
fn unavailable(why: &str) {
    common::unavailable("reference_suite", why)
}

const FOLDERS: [&str; 4] = [
    "all_programs",
    "le_programs",
    "min_programs",
    "small_programs",
];

#[derive(Clone, Debug, Default, PartialEq, Eq)]
struct Answer {
    /// Literals, variables anonymized, sorted.
    model: Vec<String>,
    bindings: Vec<String>,
}

/// Splits `s` at commas outside brackets and quotes.
fn split_top(s: &str) -> Vec<String> {
    let (mut out, mut cur, mut depth, mut quote) = (Vec::new(), String::new(), 0i32, None);
    let mut chars = s.chars().peekable();
    while let Some(c) = chars.next() {
        if let Some(q) = quote {
            cur.push(c);
            if c == '\\' {
                if let Some(n) = chars.next() {
                    cur.push(n);
                }
            } else if c == q {
                quote = None;
            }
            continue;
        }
        match c {
            '\'' | '"' | '`' => {
                quote = Some(c);
                cur.push(c);
            }
            '(' | '[' | '{' => {
                depth += 1;
                cur.push(c);
            }
            ')' | ']' | '}' => {
                depth -= 1;
                cur.push(c);
            }
            ',' if depth == 0 => out.push(std::mem::take(&mut cur)),
            c => cur.push(c),
        }
    }
    out.push(cur);
    out.into_iter()
        .map(|x| x.split_whitespace().collect::<Vec<_>>().join(" "))
        .filter(|x| !x.is_empty())
        .collect()
}

/// Replaces each variable name (outside quotes) by `_`.
fn anonymize(lit: &str) -> String {
    let mut out = String::new();
    let mut chars = lit.chars().peekable();
    let mut quote = None;
    let mut prev_ident = false;
    while let Some(c) = chars.next() {
        if let Some(q) = quote {
            out.push(c);
            if c == '\\' {
                if let Some(n) = chars.next() {
                    out.push(n);
                }
            } else if c == q {
                quote = None;
            }
            continue;
        }
        if c == '\'' || c == '"' {
            quote = Some(c);
            out.push(c);
            prev_ident = false;
            continue;
        }
        let ident = c.is_alphanumeric() || c == '_';
        if ident && !prev_ident && (c.is_uppercase() || c == '_') {
            while chars
                .peek()
                .is_some_and(|n| n.is_alphanumeric() || *n == '_')
            {
                chars.next();
            }
            out.push('_');
            prev_ident = true;
            continue;
        }
        out.push(c);
        prev_ident = ident;
    }
    out
}

/// `7r12` → `7/12` (digits, `r`, digits, not inside a name).
fn rationals(lit: &str) -> String {
    let b: Vec<char> = lit.chars().collect();
    let mut out = String::new();
    for (i, &c) in b.iter().enumerate() {
        if c == 'r'
            && i > 0
            && b[i - 1].is_ascii_digit()
            && b.get(i + 1).is_some_and(|n| n.is_ascii_digit())
        {
            // the digits before must start the number (not the tail of a name)
            let mut j = i;
            while j > 0 && b[j - 1].is_ascii_digit() {
                j -= 1;
            }
            if j == 0 || !(b[j - 1].is_alphanumeric() || b[j - 1] == '_') {
                out.push('/');
                continue;
            }
        }
        out.push(c);
    }
    out
}

fn model_of(block: &str) -> Vec<String> {
    let t = block.trim();
    let t = t.strip_prefix('{').unwrap_or(t);
    let t = t.strip_suffix('}').unwrap_or(t);
    let mut lits: Vec<String> = split_top(t)
        .iter()
        .map(|l| rationals(&anonymize(l)))
        .collect();
    lits.sort();
    lits
}

/// The answers of a command-line run (ours or the reference's).
fn parse_answers(out: &str) -> Vec<Answer> {
    let mut answers: Vec<Answer> = Vec::new();
    let mut lines = out.lines().peekable();
    while let Some(l) = lines.next() {
        if l.starts_with('%') && l.contains(" Answer ") && l.contains(" sec)") {
            answers.push(Answer::default());
        } else if l == "% Model" {
            let mut block = String::new();
            for m in lines.by_ref() {
                block.push_str(m);
                block.push('\n');
                if m.trim_end() == "}" || m.trim_end().ends_with('}') && m.starts_with('{') {
                    break;
                }
            }
            if let Some(a) = answers.last_mut() {
                a.model = model_of(&block);
            }
        } else if l == "% Bindings" {
            let mut bs = Vec::new();
            while let Some(b) = lines.peek() {
                if b.trim().is_empty() || b.starts_with('%') {
                    break;
                }
                bs.push(b.trim_end().trim_end_matches(',').to_string());
                lines.next();
            }
            if let Some(a) = answers.last_mut() {
                a.bindings = bs;
            }
        }
    }
    answers
}

/// Models of `.pass` files as printed by `pass_models.pl`: file → models.
fn parse_pass_output(out: &str) -> BTreeMap<String, Vec<Vec<String>>> {
    let mut res: BTreeMap<String, Vec<Vec<String>>> = BTreeMap::new();
    let mut cur: Option<String> = None;
    let mut lines = out.lines();
    while let Some(l) = lines.next() {
        if let Some(f) = l.strip_prefix("=== ") {
            cur = Some(f.to_string());
            res.entry(f.to_string()).or_default();
        } else if l == "old format" {
            if let Some(c) = &cur {
                res.remove(c);
            }
        } else if l == "% Model" {
            let mut block = String::new();
            for m in lines.by_ref() {
                block.push_str(m);
                block.push('\n');
                if m.trim_end().ends_with('}') && (m.starts_with('}') || m.starts_with('{')) {
                    break;
                }
            }
            if let Some(c) = &cur {
                res.entry(c.clone()).or_default().push(model_of(&block));
            }
        }
    }
    res
}

/// Program paths (relative to `test/`) listed under a `### Suite: ` section whose title
/// starts with `section`: lines `- \`PATH\` ...`.
fn listed(md: &str, section: &str) -> BTreeSet<String> {
    let mut on = false;
    let mut res = BTreeSet::new();
    for l in md.lines() {
        if l.starts_with('#') {
            on = l
                .strip_prefix("### Suite: ")
                .is_some_and(|t| t.starts_with(section));
            continue;
        }
        if on
            && let Some(rest) = l.strip_prefix("- `")
            && let Some(end) = rest.find('`')
        {
            res.insert(rest[..end].to_string());
        }
    }
    res
}

fn programs(test_dir: &Path) -> Vec<String> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        let Ok(rd) = std::fs::read_dir(dir) else {
            return;
        };
        let mut es: Vec<PathBuf> = rd.flatten().map(|e| e.path()).collect();
        es.sort();
        for p in es {
            if p.is_dir() {
                walk(&p, out);
            } else if p.extension().is_some_and(|e| e == "pl") {
                out.push(p);
            }
        }
    }
    let mut seen = BTreeSet::new();
    let mut res = Vec::new();
    for f in FOLDERS {
        let mut ps = Vec::new();
        walk(&test_dir.join(f), &mut ps);
        for p in ps {
            let bytes = std::fs::read(&p).expect("read program");
            if seen.insert(bytes) {
                let rel = p.strip_prefix(test_dir).expect("under test/");
                res.push(rel.to_string_lossy().into_owned());
            }
        }
    }
    res
}

fn show(a: Option<&Answer>) -> String {
    match a {
        None => "no answer".into(),
        Some(a) => format!("model {:?} bindings {:?}", a.model, a.bindings),
    }
}

#[test]
fn reference_suite_agreement() {
    let vendor = vendor_dir();
    let test_dir = vendor.join("test");
    if !test_dir.join("all_programs").is_dir() {
        return unavailable(&format!("no vendored suite at {}", test_dir.display()));
    }
    let swipl = swipl();
    if !common::swipl_runs(&swipl) {
        return unavailable(&format!("`{swipl}` does not run (set VECSRA_SWIPL)"));
    }
    let tmp = std::env::temp_dir().join(format!("vecsra-reference-suite-{}", std::process::id()));
    std::fs::create_dir_all(&tmp).expect("temp dir");
    let state = tmp.join("scasp");
    let built = Command::new(&swipl)
        .args(["--no-pce", "-O", "-o"])
        .arg(&state)
        .arg("-c")
        .arg(vendor.join("prolog/scasp/main.pl"))
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .expect("run swipl");
    assert!(built.success(), "cannot build the reference's saved state");

    let known_path =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/conformance/KNOWN_DIFFERENCES.md");
    let known = std::fs::read_to_string(&known_path).expect("KNOWN_DIFFERENCES.md");
    let no_ref = listed(&known, "reference gives no answer");
    let differs = listed(&known, "differences");

    let all = programs(&test_dir);
    let progs: Vec<String> = all
        .iter()
        .filter(|p| !no_ref.contains(*p))
        .cloned()
        .collect();

    // expected models of the programs with a `.pass` file, in one swipl run
    let pass_of = |p: &str| test_dir.join(p).with_extension("pass");
    let with_pass: Vec<&String> = progs.iter().filter(|p| pass_of(p).is_file()).collect();
    let mut cmd = Command::new(&swipl);
    cmd.arg("-p")
        .arg(format!("library={}", vendor.join("prolog").display()))
        .arg(Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/reference_suite/pass_models.pl"))
        .args(with_pass.iter().map(|p| pass_of(p)));
    let pass_out = run_guarded(cmd, GUARD);
    let pass_models = parse_pass_output(&pass_out.stdout);

    // both engines on every program, on two threads
    // Ok(true): agrees, first models identical too; Ok(false): agrees, first models differ
    let results: Mutex<BTreeMap<String, Result<bool, String>>> = Mutex::new(BTreeMap::new());
    let next = Mutex::new(0usize);
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| {
                loop {
                    let i = {
                        let mut n = next.lock().unwrap();
                        *n += 1;
                        *n - 1
                    };
                    let Some(p) = progs.get(i) else { break };
                    let file = test_dir.join(p);
                    let dir = file.parent().expect("folder").to_path_buf();
                    let name = file.file_name().expect("name").to_owned();
                    let mut r = Command::new(&state);
                    let mut o = Command::new(env!("CARGO_BIN_EXE_vecsra-scasp"));
                    if p.contains("/dcc/") {
                        // the suite's dcc programs are meant for `--dcc`
                        r.arg("--dcc");
                        o.arg("--dcc");
                    }
                    r.arg("-s0").arg(&name).current_dir(&dir);
                    o.arg("-s0").arg(&name).current_dir(&dir);
                    let verdict = (|| {
                        let ref_out = run_guarded(r, GUARD);
                        if ref_out.code.is_none() {
                            return Err("REFERENCE gave no answer within 60 s: list it under \
                                        \"Suite: reference gives no answer within 60 s\""
                                .to_string());
                        }
                        let ours = run_guarded(o, OUR_GUARD);
                        if ours.code.is_none() {
                            return Err(format!("ours: no answer within {} s", OUR_GUARD.as_secs()));
                        }
                        let ref_answers = parse_answers(&ref_out.stdout);
                        let our_answers = parse_answers(&ours.stdout);
                        let key = pass_of(p).to_string_lossy().into_owned();
                        let (count, first_model) = match pass_models.get(&key) {
                            Some(ms) => (ms.len(), ms.first().cloned()),
                            None => (
                                ref_answers.len(),
                                ref_answers.first().map(|a| a.model.clone()),
                            ),
                        };
                        let expected_first = first_model.map(|model| Answer {
                            model,
                            bindings: ref_answers
                                .first()
                                .map(|a| a.bindings.clone())
                                .unwrap_or_default(),
                        });
                        if our_answers.len() != count {
                            return Err(format!(
                                "{} models, expected {count}",
                                our_answers.len()
                            ));
                        }
                        let our_b = our_answers.first().map(|a| &a.bindings);
                        let exp_b = expected_first.as_ref().map(|a| &a.bindings);
                        if our_b != exp_b {
                            return Err(format!(
                                "first bindings differ:\n    ours:     {}\n    expected: {}",
                                show(our_answers.first()),
                                show(expected_first.as_ref())
                            ));
                        }
                        let same_model = our_answers.first().map(|a| &a.model)
                            == expected_first.as_ref().map(|a| &a.model);
                        if !same_model {
                            println!(
                                "MODEL DIFFERS {p} (count and bindings agree):\n    ours:     {}\n    expected: {}",
                                show(our_answers.first()),
                                show(expected_first.as_ref())
                            );
                        }
                        Ok(same_model)
                    })();
                    results.lock().unwrap().insert(p.clone(), verdict);
                }
            });
        }
    });
    let results = results.into_inner().unwrap();

    let mut per_folder: BTreeMap<&str, (usize, usize)> = BTreeMap::new();
    let mut problems = Vec::new();
    let mut agree = 0;
    let mut same_models = 0;
    for (p, v) in &results {
        let folder = p.split('/').next().unwrap_or("");
        let e = per_folder.entry(folder).or_default();
        e.1 += 1;
        match v {
            Ok(same) => {
                e.0 += 1;
                agree += 1;
                same_models += usize::from(*same);
                if differs.contains(p) {
                    problems.push(format!(
                        "{p}: agrees now; remove it from KNOWN_DIFFERENCES.md"
                    ));
                }
            }
            Err(why) => {
                println!("DIFFERS {p}: {why}");
                if !differs.contains(p) {
                    problems.push(format!("{p}: not in KNOWN_DIFFERENCES.md: {why}"));
                }
            }
        }
    }
    for p in &differs {
        if !all.contains(p) {
            problems.push(format!("{p}: listed but not a unique suite program"));
        }
    }
    for (f, (a, t)) in &per_folder {
        println!("reference suite {f}: {a} / {t} agree");
    }
    let total = results.len();
    println!(
        "reference suite: {agree} / {total} unique programs agree ({} unique, {} left out: the \
         reference gives no answer within 60 s)",
        all.len(),
        all.len() - total
    );
    println!("reference suite, stricter: {same_models} / {total} also have the same first model");
    let _ = std::fs::remove_dir_all(&tmp);
    assert!(
        agree * 100 >= total * 95,
        "agreement {agree}/{total} is below 95%"
    );
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}
