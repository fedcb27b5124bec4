//! End-to-end tests of `vecsra-cli sweep` and `sweep merge` through the built binary: the
//! JSON-lines shape, the same lines whatever `--jobs`, shards merged back into the unsharded
//! sweep, errors for bad flags and files (exit 2), failing runs counted (exit 1), and the
//! cluster examples of `docs/examples/` run as written (docs/sweeps.md).

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use common::workspace_bin;
use serde_json::Value;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn cli(args: &[&str]) -> Output {
    Command::new(workspace_bin("vecsra-cli"))
        .args(args)
        .current_dir(root())
        .output()
        .expect("vecsra-cli runs")
}

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("vecsra-sweep-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// The lines as JSON, with the timing fields (the only ones that may differ) taken out.
fn without_timing(jsonl: &str) -> Vec<Value> {
    jsonl
        .lines()
        .map(|l| {
            let mut v: Value = serde_json::from_str(l).unwrap_or_else(|e| panic!("{e}: {l}"));
            let o = v.as_object_mut().expect("an object per line");
            assert!(
                o.remove("reasoning_ms_p50").is_some() || o.remove("timing").is_some(),
                "no timing field in {l}"
            );
            v
        })
        .collect()
}

fn sweep(args: &[&str]) -> (i32, String, String) {
    let mut all = vec!["sweep"];
    all.extend_from_slice(args);
    let out = cli(&all);
    (
        out.status.code().unwrap_or(-1),
        text(&out.stdout),
        text(&out.stderr),
    )
}

#[test]
fn sweep_lines_are_one_per_run_in_seed_order_then_the_summary() {
    let (code, stdout, stderr) =
        sweep(&["--scenario", "spraying", "--seeds", "3..5", "--jobs", "2"]);
    assert_eq!(code, 0, "{stderr}");
    assert!(stderr.contains("3 runs, 3 succeeded"), "{stderr}");
    assert!(
        !stderr.contains("eta") && !stderr.contains('\r'),
        "no progress bar when stderr is not a terminal: {stderr:?}"
    );
    let lines: Vec<Value> = stdout
        .lines()
        .map(|l| serde_json::from_str(l).expect("JSON line"))
        .collect();
    assert_eq!(lines.len(), 4, "{stdout}");
    for (i, run) in lines[..3].iter().enumerate() {
        assert_eq!(run["kind"], "run");
        assert_eq!(run["seed"], 3 + i as u64);
        assert_eq!(run["success"], true);
        assert_eq!(run["end"], "complete");
        for key in [
            "world_digest",
            "end_detail",
            "decisions",
            "actions",
            "sim_time_s",
            "violations",
            "violation_kinds",
            "reports",
            "actions_digest",
            "path_length_m",
            "path_cm",
            "reasoning_ms_p50",
        ] {
            assert!(run.get(key).is_some(), "run line lacks `{key}`: {run}");
        }
        assert_eq!(run["world_digest"].as_str().map(str::len), Some(16));
        assert_eq!(run["path_cm"].as_array().map(Vec::len), Some(33));
        assert!(run["decisions"].as_u64() > Some(0));
        assert!(run["path_length_m"].as_f64() > Some(10.0), "{run}");
    }
    let s = &lines[3];
    assert_eq!(s["kind"], "summary");
    assert_eq!(s["scenario"], "spraying");
    assert_eq!(s["seeds"], "3..5");
    assert_eq!(s["shard"], Value::Null);
    for (key, want) in [
        ("runs", 3),
        ("successes", 3),
        ("violations", 0),
        ("infeasible", 0),
    ] {
        assert_eq!(s[key], want, "{key}: {s}");
    }
    for key in [
        "distinct_trajectories",
        "distinct_action_sequences",
        "distinct_paths",
    ] {
        let n = s[key].as_u64().unwrap_or(0);
        assert!((1..=3).contains(&n), "{key}: {s}");
    }
    assert_eq!(s["failing_seeds"], serde_json::json!([]));
    assert!(s["timing"]["wall_s"].as_f64() > Some(0.0));
}

#[test]
fn the_lines_do_not_depend_on_jobs_and_merged_shards_are_the_unsharded_sweep() {
    let dir = tmp("shards");
    let out = |name: &str| dir.join(name).display().to_string();
    let base = ["--scenario", "trespassers", "--seeds", "1..5"];
    let run = |extra: &[&str]| {
        let mut args = base.to_vec();
        args.extend_from_slice(extra);
        let (code, stdout, stderr) = sweep(&args);
        assert_eq!(code, 0, "{args:?}: {stderr}");
        assert!(stdout.is_empty(), "--out: nothing on stdout: {stdout}");
    };
    run(&["--jobs", "1", "--out", &out("j1.jsonl")]);
    run(&["--jobs", "2", "--out", &out("j2.jsonl")]);
    run(&["--jobs", "2", "--shard", "0/2", "--out", &out("s0.jsonl")]);
    run(&["--jobs", "1", "--shard", "1/2", "--out", &out("s1.jsonl")]);
    let read = |name: &str| std::fs::read_to_string(dir.join(name)).expect("output");
    let j1 = without_timing(&read("j1.jsonl"));
    assert_eq!(j1.len(), 6);
    assert_eq!(
        j1,
        without_timing(&read("j2.jsonl")),
        "--jobs 1 and --jobs 2 differ"
    );
    let s0 = read("s0.jsonl");
    assert_eq!(s0.lines().count(), 4, "seeds 1, 3, 5 and the summary: {s0}");
    assert!(
        s0.lines()
            .last()
            .is_some_and(|l| l.contains(r#""shard":"0/2""#))
    );
    // Merged (in any order), the shards are the unsharded sweep, lines and summary.
    let (code, stdout, stderr) = sweep(&["merge", &out("s1.jsonl"), &out("s0.jsonl")]);
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(without_timing(&stdout), j1);
    // --json: the summary alone on stdout, the lines in --out.
    let (code, stdout, _) = sweep(&[
        "merge",
        &out("s0.jsonl"),
        &out("s1.jsonl"),
        "--json",
        "--out",
        &out("merged.jsonl"),
    ]);
    assert_eq!(code, 0);
    assert_eq!(stdout.lines().count(), 1, "{stdout}");
    assert_eq!(without_timing(&stdout)[0], j1[5]);
    assert_eq!(without_timing(&read("merged.jsonl")), j1);
    // A missing shard, a repeated one, and a shard of another sweep are refused.
    let (code, _, stderr) = sweep(&["merge", &out("s0.jsonl")]);
    assert_eq!(code, 2);
    assert!(stderr.contains("shard 1/2 is missing"), "{stderr}");
    let (code, _, stderr) = sweep(&[
        "merge",
        &out("s0.jsonl"),
        &out("s0.jsonl"),
        &out("s1.jsonl"),
    ]);
    assert_eq!(code, 2);
    assert!(stderr.contains("overlapping"), "{stderr}");
    let (code, _, stderr) = sweep(&["merge", &out("s0.jsonl"), &out("j1.jsonl")]);
    assert_eq!(code, 2);
    assert!(stderr.contains("field `shard`"), "{stderr}");
    // --out naming an input is refused before anything is written.
    let (code, _, stderr) = sweep(&[
        "merge",
        &out("s0.jsonl"),
        &out("s1.jsonl"),
        "--out",
        &out("s0.jsonl"),
    ]);
    assert_eq!(code, 2);
    assert!(stderr.contains("is also one of the files"), "{stderr}");
    assert_eq!(read("s0.jsonl"), s0);
    // A bad line: the file, the line and the field.
    let bad = dir.join("bad.jsonl");
    std::fs::write(&bad, s0.replacen(r#""seed":3"#, r#""seed":-3"#, 1)).expect("write");
    let (code, _, stderr) = sweep(&["merge", &bad.display().to_string(), &out("s1.jsonl")]);
    assert_eq!(code, 2);
    assert!(
        stderr.contains(&format!("{}:2: field `seed`", bad.display())),
        "{stderr}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_flags_are_errors_that_name_the_flag() {
    for (args, says) in [
        (vec!["--seeds", "5..3"], "--seeds 5..3:"),
        (vec!["--seeds", "x..y"], "--seeds x..y:"),
        (
            vec!["--seeds", "1..99999999999999999999"],
            "--seeds 1..99999999999999999999:",
        ),
        (vec!["--seeds", "1..4", "--shard", "3/2"], "--shard 3/2:"),
        (vec!["--seeds", "1..4", "--shard", "0/0"], "--shard 0/0:"),
        (vec!["--seeds", "1..4", "--jobs", "0"], "--jobs 0:"),
        (
            vec!["--seeds", "1..4", "--engine", "bundled,swipl"],
            "--engine",
        ),
    ] {
        let mut all = vec!["--scenario", "inspection"];
        all.extend(args.iter().copied());
        let (code, stdout, stderr) = sweep(&all);
        assert_eq!(code, 2, "{all:?}: {stderr}");
        assert!(stderr.contains(says), "{all:?}: {stderr}");
        assert!(stdout.is_empty(), "{all:?}: {stdout}");
    }
    let (code, _, stderr) = sweep(&["--scenario", "no_such_mission", "--seeds", "1..2"]);
    assert_eq!(code, 2);
    assert!(stderr.contains("--scenario no_such_mission"), "{stderr}");
    let (code, _, stderr) = sweep(&["merge", "/nonexistent/shard.jsonl"]);
    assert_eq!(code, 2);
    assert!(
        stderr.contains("/nonexistent/shard.jsonl: cannot read"),
        "{stderr}"
    );
}

#[test]
fn a_mission_that_cannot_succeed_is_counted_in_failing_seeds() {
    let (code, stdout, stderr) = sweep(&[
        "--scenario",
        "tests/challenges/unreachable_target.toml",
        "--seeds",
        "7..8",
        "--json",
    ]);
    assert_eq!(code, 1, "{stderr}");
    let lines: Vec<&str> = stdout.lines().collect();
    assert_eq!(
        lines.len(),
        1,
        "--json without --out: the summary alone: {stdout}"
    );
    let s: Value = serde_json::from_str(lines[0]).expect("summary");
    assert_eq!(s["runs"], 2);
    assert_eq!(s["successes"], 0);
    assert_eq!(s["infeasible"], 2);
    assert_eq!(s["end_reasons"]["infeasible"], 2);
    let failing = s["failing_seeds"].as_array().expect("failing_seeds");
    assert_eq!(failing.len(), 2);
    for (f, seed) in failing.iter().zip([7, 8]) {
        assert_eq!(f["seed"], seed);
        assert_eq!(f["end"], "infeasible");
        assert!(
            f["end_detail"]
                .as_str()
                .is_some_and(|d| d.starts_with("infeasible"))
        );
    }
    assert!(stderr.contains("seed 7: infeasible"), "{stderr}");
}

// ------------------------------------------------------------------ docs/examples

/// `bash`/`sh` with the workspace binary first on `PATH`.
fn shell(program: &str, script: &Path, dir: &Path, env: &[(&str, &str)]) -> Output {
    let bin = workspace_bin("vecsra-cli");
    let bin_dir = bin.parent().expect("bin dir");
    let path = format!(
        "{}:{}",
        bin_dir.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let mut c = Command::new(program);
    c.arg(script).current_dir(dir).env("PATH", path);
    for (k, v) in env {
        c.env(k, v);
    }
    c.output().expect("the shell runs")
}

/// The summary a merge step wrote, with the lines it wrote beside it.
fn merged(dir: &Path) -> Value {
    let lines = std::fs::read_to_string(dir.join("sweep.jsonl")).expect("sweep.jsonl");
    let summary = std::fs::read_to_string(dir.join("summary.json")).expect("summary.json");
    assert_eq!(lines.lines().last(), Some(summary.trim_end()));
    serde_json::from_str(&summary).expect("summary JSON")
}

#[test]
fn the_slurm_example_runs_as_written() {
    let examples = root().join("docs/examples");
    let sbatch = std::fs::read_to_string(examples.join("sweep.sbatch")).expect("sweep.sbatch");
    // The array is 0..N-1 and the script takes N from Slurm's array size.
    let array = sbatch
        .lines()
        .find_map(|l| l.strip_prefix("#SBATCH --array=0-"))
        .expect("an #SBATCH --array=0-(N-1) line");
    assert!(array.trim().parse::<u32>().is_ok(), "{array}");
    assert!(sbatch.contains("--shard \"$SLURM_ARRAY_TASK_ID/$SHARDS\""));
    let dir = tmp("slurm");
    let out = dir.join("out").display().to_string();
    for task in ["0", "1"] {
        let o = shell(
            "bash",
            &examples.join("sweep.sbatch"),
            &dir,
            &[
                ("SLURM_ARRAY_TASK_ID", task),
                ("SLURM_ARRAY_TASK_COUNT", "2"),
                ("SLURM_CPUS_PER_TASK", "1"),
                ("SCENARIO", "inspection"),
                ("SEEDS", "1..3"),
                ("SWEEP_DIR", &out),
            ],
        );
        assert!(o.status.success(), "task {task}: {}", text(&o.stderr));
    }
    let o = shell(
        "bash",
        &examples.join("sweep-merge.sbatch"),
        &dir,
        &[("SWEEP_DIR", &out)],
    );
    assert!(o.status.success(), "merge: {}", text(&o.stderr));
    let s = merged(&dir.join("out"));
    assert_eq!(
        (s["runs"].as_u64(), s["seeds"].as_str()),
        (Some(3), Some("1..3"))
    );
    assert_eq!(s["shard"], Value::Null);
    let _ = std::fs::remove_dir_all(&dir);
}

/// The script of a Job's container (`args: - |` block) and its `env` values.
fn job_script(yaml: &str) -> (String, Vec<(String, String)>) {
    let lines: Vec<&str> = yaml.lines().collect();
    let start = lines
        .iter()
        .position(|l| l.trim() == "- |")
        .expect("an `args: - |` block");
    let indent = |l: &str| l.len() - l.trim_start().len();
    let block_indent = indent(lines[start]);
    let mut script = String::new();
    let mut body_indent = None;
    for l in &lines[start + 1..] {
        if !l.trim().is_empty() && indent(l) <= block_indent {
            break;
        }
        let i = *body_indent.get_or_insert(indent(l));
        script.push_str(l.get(i..).unwrap_or(""));
        script.push('\n');
    }
    let mut env = Vec::new();
    for w in lines.windows(2) {
        if let (Some(name), Some(value)) = (
            w[0].trim().strip_prefix("- name: "),
            w[1].trim().strip_prefix("value: "),
        ) {
            env.push((name.to_string(), value.trim_matches('"').to_string()));
        }
    }
    (script, env)
}

#[test]
fn the_kubernetes_example_runs_as_written() {
    let examples = root().join("docs/examples");
    let job = std::fs::read_to_string(examples.join("sweep-job.yaml")).expect("sweep-job.yaml");
    assert!(job.contains("completionMode: Indexed"));
    let completions = job
        .lines()
        .find_map(|l| l.trim().strip_prefix("completions: "))
        .expect("completions");
    let (script, env) = job_script(&job);
    let value = |k: &str| {
        env.iter()
            .find(|(n, _)| n == k)
            .map(|(_, v)| v.clone())
            .unwrap_or_else(|| panic!("no env {k}"))
    };
    assert_eq!(
        value("SHARDS"),
        completions,
        "one shard per completion index"
    );
    assert!(script.contains("$JOB_COMPLETION_INDEX/$SHARDS"), "{script}");
    let dir = tmp("k8s");
    let out = dir.join("out");
    std::fs::create_dir_all(&out).expect("out");
    let out = out.display().to_string();
    let script_file = dir.join("job.sh");
    std::fs::write(&script_file, &script).expect("script");
    // The Job's own values, but for a tiny seed range, two shards and the output directory.
    let mut vars: Vec<(String, String)> = env
        .iter()
        .filter(|(k, _)| !matches!(k.as_str(), "SEEDS" | "SHARDS" | "SWEEP_DIR"))
        .cloned()
        .collect();
    vars.extend([
        ("SEEDS".into(), "2..4".into()),
        ("SHARDS".into(), "2".into()),
        ("SWEEP_DIR".into(), out.clone()),
    ]);
    for index in ["0", "1"] {
        let mut all: Vec<(&str, &str)> =
            vars.iter().map(|(k, v)| (k.as_str(), v.as_str())).collect();
        all.push(("JOB_COMPLETION_INDEX", index));
        let o = shell("sh", &script_file, &dir, &all);
        assert!(o.status.success(), "index {index}: {}", text(&o.stderr));
    }
    let merge = std::fs::read_to_string(examples.join("sweep-merge-job.yaml")).expect("merge job");
    let (script, _) = job_script(&merge);
    std::fs::write(&script_file, &script).expect("script");
    let o = shell("sh", &script_file, &dir, &[("SWEEP_DIR", &out)]);
    assert!(o.status.success(), "merge: {}", text(&o.stderr));
    let s = merged(&dir.join("out"));
    assert_eq!(s["scenario"].as_str(), Some(value("SCENARIO").as_str()));
    assert_eq!(
        (s["runs"].as_u64(), s["seeds"].as_str()),
        (Some(3), Some("2..4"))
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// The short sweep CI flies (issue 17): seeds 1..20 of every bundled mission and procedural
/// worlds 1..10 of every task, each run correct (the bundled ones succeed; a procedural world
/// succeeds when feasible and ends `infeasible` otherwise), no violation, and the drawn worlds
/// fly more than one way. `docs/benchmarks.md` has the long sweeps.
#[test]
fn a_short_sweep_of_every_task_is_correct() {
    for task in [
        "inspection",
        "debris",
        "trespassers",
        "spraying",
        "delivery",
    ] {
        for (flag, seeds) in [("--scenario", "1..20"), ("--procedural", "1..10")] {
            let (code, out, err) = sweep(&[flag, task, "--seeds", seeds, "--jobs", "2", "--json"]);
            let s: Value = serde_json::from_str(&out).unwrap_or_else(|e| panic!("{e}: {err}"));
            assert_eq!(code, 0, "{flag} {task}: {s}");
            assert_eq!(
                s["failing_seeds"],
                serde_json::json!([]),
                "{flag} {task}: {s}"
            );
            assert_eq!(s["violations"], 0, "{flag} {task}: {s}");
            if flag == "--scenario" {
                assert_eq!(s["successes"], 20, "{task}: {s}");
            } else {
                assert_eq!(s["feasible_successes"], s["feasible_runs"], "{task}: {s}");
                assert_eq!(
                    s["infeasible_correct"], s["infeasible_worlds"],
                    "{task}: {s}"
                );
            }
            assert!(
                s["distinct_trajectories"].as_u64().unwrap() > 1,
                "{flag} {task}: every world flown alike: {s}"
            );
        }
    }
}
