//! The s(CASP) conformance suite as one data-driven test (docs/scasp-engine.md §7.2, issue 3).
//!
//! Runs the `vecsra-scasp` binary on every program of `tests/conformance/` (a copy of the
//! project's shared conformance folder) exactly as that folder's `run.sh` does, and compares
//! with the oracle's recorded output after the same normalization:
//!
//! | trial | command (run from the program's folder, stdin `/dev/null`) | expected |
//! |---|---|---|
//! | `check::NN_name` | `BIN ARGS NN_name.pl` | `NN_name.expected` |
//! | `tree::NN_name` | `BIN ARGS --tree NN_name.pl` | `NN_name.tree.expected` |
//! | `json::NN_name` | `BIN ARGS --tree --json=- NN_name.pl` | `NN_name.json.expected` |
//! | `rules::NN_name` | `BIN --dump-rules NN_name.pl` (stdout only, must exit 0) | `NN_name.rules` |
//! | `clpq::NN`, `terms::terms`, `random::NNN` | `BIN ARGS FILE.pl` in that folder | `FILE.expected` |
//!
//! `ARGS` is line 1 of the program (`%! args: ...`); extra flags already present are not
//! repeated. The actual output is stdout, then `%%%% stderr` and stderr when stderr is not
//! empty, then `%%%% exit N`; timings become `0.000`, JSON `"time"` values `0`, and the
//! folder's absolute path is removed. Outputs are equal when byte-identical, or, when the
//! expected output starts with `{` or `[`, when the JSON before `%%%% stderr` parses to the
//! same value, the stderr blocks are identical and the exit codes are equal.
//!
//! `tests/conformance/known_failures.txt` lists the trials that are known to fail, one per
//! line with the reason (`KNOWN_DIFFERENCES.md` explains them). A listed trial passes when
//! it fails, and fails when it unexpectedly passes (remove it from the list then); an
//! unlisted trial must pass. Environment:
//! - `CONFORMANCE_BLESS=1`: rewrite `known_failures.txt` to the trials that fail in this run
//!   (keeping the reasons already written, adding a generated first-difference reason for
//!   new ones). Only our own list is rewritten; the reference files are never touched.
//! - `CONFORMANCE_TIMEOUT=SECS`: per-run time limit (default 20; `run.sh` uses 120). A run
//!   that exceeds it is killed and reports exit 124, as `timeout(1)` does.
//! - `CONFORMANCE_ENGINE=PATH`: run another engine binary instead of this crate's.
//! - Failing runs leave `NAME.actual` under `$CARGO_TARGET_TMPDIR/conformance/`.
//!
//! Select modes with libtest filters: `cargo test -p vecsra-scasp --test conformance --
//! check::`.

use libtest_mimic::{Arguments, Failed, Trial};
use std::collections::BTreeMap;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_vecsra-scasp");

/// The engine to run: `$CONFORMANCE_ENGINE` if set (another build, or another s(CASP)
/// implementation), else the crate's binary.
fn engine() -> String {
    std::env::var("CONFORMANCE_ENGINE").unwrap_or_else(|_| BIN.to_string())
}

fn suite_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/conformance")
}

fn actual_dir() -> PathBuf {
    Path::new(env!("CARGO_TARGET_TMPDIR")).join("conformance")
}

/// One run of the engine to compare.
#[derive(Clone, Debug)]
struct Case {
    /// Trial name, `mode::file`.
    name: String,
    /// Folder to run in.
    dir: PathBuf,
    /// Program file name.
    pl: String,
    /// Flags added to line 1's.
    extra: Vec<&'static str>,
    /// Expected output file.
    expected: PathBuf,
    /// `--dump-rules` mode: stdout only, and the run must succeed.
    rules: bool,
}

/// Line 1's options (`%! args: ...`), split like the shell splits an unquoted `$args`.
fn program_args(pl: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(pl).unwrap_or_default();
    let first = text.lines().next().unwrap_or("");
    match first.strip_prefix("%! args:") {
        Some(rest) => rest.split_whitespace().map(str::to_string).collect(),
        None => Vec::new(),
    }
}

fn list_pl(dir: &Path, numbered_only: bool) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .map(|rd| {
            rd.filter_map(|e| e.ok())
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .filter(|n| n.ends_with(".pl"))
                .filter(|n| {
                    !numbered_only
                        || (n.len() > 3
                            && n.as_bytes()[0].is_ascii_digit()
                            && n.as_bytes()[1].is_ascii_digit()
                            && n.as_bytes()[2] == b'_')
                })
                .collect()
        })
        .unwrap_or_default();
    names.sort();
    names
}

fn collect_cases() -> Vec<Case> {
    let root = suite_dir();
    let mut cases = Vec::new();
    let main = list_pl(&root, true);
    for (mode, extra, suffix) in [
        ("check", vec![], ".expected"),
        ("tree", vec!["--tree"], ".tree.expected"),
        ("json", vec!["--tree", "--json=-"], ".json.expected"),
    ] {
        for pl in &main {
            let stem = pl.trim_end_matches(".pl");
            let expected = root.join(format!("{stem}{suffix}"));
            if expected.is_file() {
                cases.push(Case {
                    name: format!("{mode}::{stem}"),
                    dir: root.clone(),
                    pl: pl.clone(),
                    extra: extra.clone(),
                    expected,
                    rules: false,
                });
            }
        }
    }
    for pl in &main {
        let stem = pl.trim_end_matches(".pl");
        let expected = root.join(format!("{stem}.rules"));
        if expected.is_file() {
            cases.push(Case {
                name: format!("rules::{stem}"),
                dir: root.clone(),
                pl: pl.clone(),
                extra: vec![],
                expected,
                rules: true,
            });
        }
    }
    for sub in ["clpq", "terms", "random"] {
        let dir = root.join(sub);
        for pl in list_pl(&dir, false) {
            let stem = pl.trim_end_matches(".pl").to_string();
            let expected = dir.join(format!("{stem}.expected"));
            if expected.is_file() {
                cases.push(Case {
                    name: format!("{sub}::{stem}"),
                    dir: dir.clone(),
                    pl,
                    extra: vec![],
                    expected,
                    rules: false,
                });
            }
        }
    }
    cases
}

/// Output of one engine run.
struct RunOutput {
    stdout: Vec<u8>,
    stderr: Vec<u8>,
    code: i32,
}

fn timeout() -> Duration {
    let secs = std::env::var("CONFORMANCE_TIMEOUT")
        .ok()
        .and_then(|s| s.parse::<u64>().ok())
        .unwrap_or(20);
    Duration::from_secs(secs)
}

/// Runs the binary with a time limit; the exit code follows the shell's conventions
/// (`128 + signal` for a signal, 124 for a time-out as `timeout(1)` reports it).
fn run(dir: &Path, args: &[String]) -> Result<RunOutput, String> {
    let bin = engine();
    let mut child = Command::new(&bin)
        .args(args)
        .current_dir(dir)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot start {bin}: {e}"))?;
    let mut out = child.stdout.take().expect("piped stdout");
    let mut err = child.stderr.take().expect("piped stderr");
    let t_out = std::thread::spawn(move || {
        let mut v = Vec::new();
        let _ = out.read_to_end(&mut v);
        v
    });
    let t_err = std::thread::spawn(move || {
        let mut v = Vec::new();
        let _ = err.read_to_end(&mut v);
        v
    });
    let start = Instant::now();
    let limit = timeout();
    let mut timed_out = false;
    let status = loop {
        match child.try_wait() {
            Ok(Some(st)) => break st,
            Ok(None) => {
                if start.elapsed() > limit {
                    let _ = child.kill();
                    timed_out = true;
                    break child.wait().map_err(|e| e.to_string())?;
                }
                std::thread::sleep(Duration::from_millis(2));
            }
            Err(e) => return Err(format!("waiting for {bin}: {e}")),
        }
    };
    let stdout = t_out.join().unwrap_or_default();
    let stderr = t_err.join().unwrap_or_default();
    let code = if timed_out {
        124
    } else {
        match status.code() {
            Some(c) => c,
            None => {
                use std::os::unix::process::ExitStatusExt;
                128 + status.signal().unwrap_or(0)
            }
        }
    };
    Ok(RunOutput {
        stdout,
        stderr,
        code,
    })
}

/// `run.sh`'s `norm`: `(D.DDD sec)` and `(D.DDD seconds)` become `0.000`, JSON `"time":N`
/// becomes `"time":0`, and `DIR/` disappears.
fn normalize(text: &str, dir: &str) -> String {
    let text = replace_timings(text, " sec)");
    let text = replace_timings(&text, " seconds)");
    let text = replace_json_time(&text);
    let prefix = format!("{dir}/");
    text.replace(&prefix, "")
}

/// Replaces every `(<digits>.<3 digits><tail>` by `(0.000<tail>`.
fn replace_timings(text: &str, tail: &str) -> String {
    let b = text.as_bytes();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    let mut last = 0;
    while i < b.len() {
        if b[i] == b'(' {
            let mut j = i + 1;
            while j < b.len() && b[j].is_ascii_digit() {
                j += 1;
            }
            if j > i + 1
                && j + 4 <= b.len()
                && b[j] == b'.'
                && b[j + 1..j + 4].iter().all(u8::is_ascii_digit)
                && text[j + 4..].starts_with(tail)
            {
                out.push_str(&text[last..i]);
                out.push_str("(0.000");
                out.push_str(tail);
                i = j + 4 + tail.len();
                last = i;
                continue;
            }
        }
        i += 1;
    }
    out.push_str(&text[last..]);
    out
}

/// Replaces every `"time":<[0-9.eE+-]+>` by `"time":0`.
fn replace_json_time(text: &str) -> String {
    const KEY: &str = "\"time\":";
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(pos) = rest.find(KEY) {
        let after = &rest[pos + KEY.len()..];
        let n = after
            .bytes()
            .take_while(|c| c.is_ascii_digit() || b".eE+-".contains(c))
            .count();
        out.push_str(&rest[..pos + KEY.len()]);
        if n > 0 {
            out.push('0');
        }
        rest = &after[n..];
    }
    out.push_str(rest);
    out
}

/// The text `run.sh` writes to `NAME.actual`.
fn actual_text(case: &Case, o: &RunOutput) -> String {
    let dir = case.dir.to_string_lossy().into_owned();
    if case.rules {
        return String::from_utf8_lossy(&o.stdout).into_owned();
    }
    let mut s = normalize(&String::from_utf8_lossy(&o.stdout), &dir);
    if !o.stderr.is_empty() {
        s.push_str("%%%% stderr\n");
        s.push_str(&normalize(&String::from_utf8_lossy(&o.stderr), &dir));
    }
    s.push_str(&format!("%%%% exit {}\n", o.code));
    s
}

/// `run.sh`'s JSON split: (parsed JSON, stderr block, exit tail); `None` if malformed.
fn split_json(text: &str) -> Option<(serde_json::Value, String, String)> {
    let idx = text.rfind("%%%% exit ")?;
    let body = &text[..idx];
    let tail = text[idx + "%%%% exit ".len()..].trim().to_string();
    let (js, err) = match body.find("%%%% stderr\n") {
        Some(p) => (&body[..p], body[p + "%%%% stderr\n".len()..].to_string()),
        None => (body, String::new()),
    };
    let v: serde_json::Value = serde_json::from_str(js).ok()?;
    Some((v, err, tail))
}

/// JSON equality as Python's `==` on `json.loads` results (numbers by value: `1 == 1.0`).
fn json_eq(a: &serde_json::Value, b: &serde_json::Value) -> bool {
    use serde_json::Value as V;
    match (a, b) {
        (V::Number(x), V::Number(y)) => {
            if let (Some(i), Some(j)) = (x.as_i64(), y.as_i64()) {
                i == j
            } else if let (Some(i), Some(j)) = (x.as_u64(), y.as_u64()) {
                i == j
            } else {
                x.as_f64() == y.as_f64()
            }
        }
        (V::Array(x), V::Array(y)) => {
            x.len() == y.len() && x.iter().zip(y).all(|(p, q)| json_eq(p, q))
        }
        (V::Object(x), V::Object(y)) => {
            x.len() == y.len()
                && x.iter()
                    .all(|(k, v)| y.get(k).is_some_and(|w| json_eq(v, w)))
        }
        _ => a == b,
    }
}

fn same_output(expected: &str, actual: &str) -> bool {
    if expected == actual {
        return true;
    }
    if (expected.starts_with('{') || expected.starts_with('['))
        && let (Some(a), Some(b)) = (split_json(expected), split_json(actual))
    {
        return json_eq(&a.0, &b.0) && a.1 == b.1 && a.2 == b.2;
    }
    false
}

/// The path and values of the first structural difference between two JSON values.
fn json_diff(a: &serde_json::Value, b: &serde_json::Value, path: &str) -> Option<String> {
    use serde_json::Value as V;
    let short = |v: &V| -> String {
        let t = v.to_string();
        if t.chars().count() > 80 {
            format!("{}...", t.chars().take(80).collect::<String>())
        } else {
            t
        }
    };
    match (a, b) {
        (V::Array(x), V::Array(y)) => {
            for (i, (p, q)) in x.iter().zip(y).enumerate() {
                if let Some(d) = json_diff(p, q, &format!("{path}[{i}]")) {
                    return Some(d);
                }
            }
            (x.len() != y.len())
                .then(|| format!("{path}: expected {} elements, got {}", x.len(), y.len()))
        }
        (V::Object(x), V::Object(y)) => {
            for (k, v) in x {
                match y.get(k) {
                    None => return Some(format!("{path}.{k}: missing")),
                    Some(w) => {
                        if let Some(d) = json_diff(v, w, &format!("{path}.{k}")) {
                            return Some(d);
                        }
                    }
                }
            }
            y.keys()
                .find(|k| !x.contains_key(*k))
                .map(|k| format!("{path}.{k}: not expected"))
        }
        _ => (!json_eq(a, b)).then(|| format!("{path}: expected {}, got {}", short(a), short(b))),
    }
}

/// A short description of the first difference, for messages and generated reasons.
fn first_difference(expected: &str, actual: &str) -> String {
    if expected.starts_with('{') || expected.starts_with('[') {
        match (split_json(expected), split_json(actual)) {
            (Some(e), Some(a)) => {
                if let Some(d) = json_diff(&e.0, &a.0, "json") {
                    return d;
                }
                if e.1 != a.1 {
                    return format!(
                        "stderr: expected {:?}, got {:?}",
                        e.1.lines().next().unwrap_or(""),
                        a.1.lines().next().unwrap_or("")
                    );
                }
                return format!("exit: expected {}, got {}", e.2, a.2);
            }
            (Some(_), None) => return "output is not JSON followed by %%%% exit".to_string(),
            _ => {}
        }
    }
    let (el, al): (Vec<&str>, Vec<&str>) = (expected.lines().collect(), actual.lines().collect());
    for i in 0..el.len().max(al.len()) {
        let e = el.get(i).copied();
        let a = al.get(i).copied();
        if e != a {
            let show = |s: Option<&str>| match s {
                Some(s) => {
                    let t: String = s.chars().take(70).collect();
                    format!("`{t}`")
                }
                None => "end of output".to_string(),
            };
            return format!("line {}: expected {}, got {}", i + 1, show(e), show(a));
        }
    }
    "outputs differ only in JSON structure or trailing bytes".to_string()
}

/// Runs one case; `Ok(())` when the output matches, `Err(description)` otherwise.
fn check_case(case: &Case) -> Result<(), String> {
    let expected = std::fs::read_to_string(&case.expected)
        .map_err(|e| format!("cannot read {}: {e}", case.expected.display()))?;
    let args: Vec<String> = if case.rules {
        vec!["--dump-rules".to_string(), case.pl.clone()]
    } else {
        let mut a = program_args(&case.dir.join(&case.pl));
        for x in &case.extra {
            if !a.iter().any(|y| y == x) {
                a.push((*x).to_string());
            }
        }
        a.push(case.pl.clone());
        a
    };
    let out = run(&case.dir, &args)?;
    let actual = actual_text(case, &out);
    let ok = if case.rules {
        out.code == 0 && actual == expected
    } else {
        same_output(&expected, &actual)
    };
    if ok {
        return Ok(());
    }
    let dir = actual_dir();
    let _ = std::fs::create_dir_all(&dir);
    let file = dir.join(format!("{}.actual", case.name.replace("::", "-")));
    let _ = std::fs::write(&file, &actual);
    let why = if case.rules && out.code != 0 {
        format!("--dump-rules exited {}", out.code)
    } else {
        first_difference(&expected, &actual)
    };
    Err(format!(
        "{why}\n  diff {} {}",
        case.expected.display(),
        file.display()
    ))
}

/// `known_failures.txt`: trial name → reason.
fn read_known() -> BTreeMap<String, String> {
    let path = suite_dir().join("known_failures.txt");
    let text = std::fs::read_to_string(path).unwrap_or_default();
    let mut m = BTreeMap::new();
    for line in text.lines() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let (name, reason) = match line.split_once(char::is_whitespace) {
            Some((n, r)) => (n, r.trim()),
            None => (line, ""),
        };
        m.insert(name.to_string(), reason.to_string());
    }
    m
}

const KNOWN_HEADER: &str = "\
# Conformance trials that are known to fail, one per line: TRIAL-NAME  REASON.
# Read by tests/conformance.rs: a listed trial must fail (the runner reports an error when it
# passes, so this list only shrinks); an unlisted trial must pass. KNOWN_DIFFERENCES.md
# explains the groups. Regenerate with CONFORMANCE_BLESS=1 (keeps the reasons written here).
";

fn write_known(failing: &BTreeMap<String, String>) {
    let mut s = String::from(KNOWN_HEADER);
    for (name, reason) in failing {
        s.push_str(&format!("{name}  {reason}\n"));
    }
    let _ = std::fs::write(suite_dir().join("known_failures.txt"), s);
}

/// Checks of the runner's own normalization and comparison (what `run.sh` does with `sed`
/// and Python).
fn self_check() -> Result<(), String> {
    let cases = [
        ("Answer 1 (12.345 sec)", "Answer 1 (0.000 sec)"),
        ("No models (0.017 seconds)", "No models (0.000 seconds)"),
        ("(1.23 sec)", "(1.23 sec)"),
        ("(1.2345 sec)", "(1.2345 sec)"),
        ("(.123 sec)", "(.123 sec)"),
        ("{\"time\":1.5e-3,\"x\":1}", "{\"time\":0,\"x\":1}"),
        ("\"time\":\"x\"", "\"time\":\"x\""),
        ("at /abs/dir/file.pl:3", "at file.pl:3"),
    ];
    for (input, want) in cases {
        let got = normalize(input, "/abs/dir");
        if got != want {
            return Err(format!("normalize({input:?}) = {got:?}, want {want:?}"));
        }
    }
    let a = "{\"a\":1,\"b\":[1,2]}\n%%%% exit 0\n";
    let b = "{ \"b\": [1, 2.0], \"a\": 1 }%%%% exit 0\n";
    let c = "{\"a\":1,\"b\":[2,1]}\n%%%% exit 0\n";
    let d = "{\"a\":1,\"b\":[1,2]}\n%%%% stderr\nw\n%%%% exit 0\n";
    let e = "{\"a\":1,\"b\":[1,2]}\n%%%% exit 1\n";
    if !same_output(a, b) {
        return Err("JSON compare rejects equal values".into());
    }
    for (x, what) in [(c, "list order"), (d, "stderr"), (e, "exit code")] {
        if same_output(a, x) {
            return Err(format!("JSON compare ignores {what}"));
        }
    }
    if same_output("% Query\n%%%% exit 0\n", "% Query \n%%%% exit 0\n") {
        return Err("text compare is not byte for byte".into());
    }
    Ok(())
}

fn main() {
    let args = Arguments::from_args();
    let known = Arc::new(read_known());
    let bless = std::env::var("CONFORMANCE_BLESS").is_ok_and(|v| v == "1");
    let failing: Arc<Mutex<BTreeMap<String, String>>> = Arc::default();
    let cases = collect_cases();
    let names: std::collections::BTreeSet<String> = cases.iter().map(|c| c.name.clone()).collect();
    let mut trials: Vec<Trial> = Vec::new();
    for case in cases {
        let known = Arc::clone(&known);
        let failing = Arc::clone(&failing);
        let name = case.name.clone();
        trials.push(Trial::test(name, move || {
            let result = check_case(&case);
            if let Err(why) = &result {
                let reason = known.get(&case.name).cloned().unwrap_or_else(|| {
                    why.lines().next().unwrap_or("output differs").to_string()
                });
                failing
                    .lock()
                    .expect("failing list")
                    .insert(case.name.clone(), reason);
            }
            if bless {
                return Ok(());
            }
            match (result, known.get(&case.name)) {
                (Ok(()), None) => Ok(()),
                (Err(why), None) => Err(Failed::from(why)),
                (Err(_), Some(_)) => Ok(()),
                (Ok(()), Some(reason)) => Err(Failed::from(format!(
                    "listed in known_failures.txt ({reason}) but passes now: remove it from the list"
                ))),
            }
        }));
    }
    // Every listed name must be a real trial, so the list cannot hide typos.
    let stale: Vec<String> = known
        .keys()
        .filter(|k| !names.contains(*k))
        .cloned()
        .collect();
    trials.push(Trial::test(
        "known_failures_list_names_real_trials",
        move || {
            if stale.is_empty() || bless {
                Ok(())
            } else {
                Err(Failed::from(format!(
                    "known_failures.txt names trials that do not exist: {stale:?}"
                )))
            }
        },
    ));
    trials.push(Trial::test("runner::normalization_matches_run_sh", || {
        self_check().map_err(Failed::from)
    }));
    let filtered = args.filter.is_some() || !args.skip.is_empty();
    let conclusion = libtest_mimic::run(&args, trials);
    if bless {
        if filtered {
            eprintln!("CONFORMANCE_BLESS ignored: run without a filter to rewrite the whole list");
        } else {
            let failing = failing.lock().expect("failing list");
            write_known(&failing);
            eprintln!("wrote known_failures.txt: {} failing trials", failing.len());
        }
    }
    conclusion.exit();
}
