//! The engine against the reference s(CASP) and clingo, side by side: CPU time (user + sys
//! of the child process, from `wait4`) of whole runs on the bench programs
//! (`../shared/bench/scasp/`) and on the scaled `uav_cycle` worlds of its `scale/`
//! generator, with the ratios; writes the section "Engine against the reference and
//! clingo" of `docs/benchmarks.md` (between its markers, so `vecsra-cli benchmarks` keeps it).
//!
//! ```text
//! cargo build --release -p vecsra-scasp
//! cargo run --release -p vecsra-scasp --example bench_engine -- [--out docs/benchmarks.md|-]
//!     [--bench DIR] [--scasp-lib DIR] [--swipl PATH] [--clingo CMD] [--engine PATH]
//!     [--timeout SECS] [--scale-timeout SECS] [--runs N] [--sizes 100x1000,1000x10000] [--skip-reference]
//!     [--skip-clingo] [--skip-scale]
//! ```
//!
//! Every run is bounded by `--timeout` CPU seconds (default 60 s; `--scale-timeout`, default
//! 60 s, for the scaled worlds; a run past it, or past three times it on the wall clock, is
//! killed and shown as `> T s`); the figure of a row is the minimum over `--runs` runs (default 1). A missing
//! tool (swipl, clingo, python3, the bench folder) gives a row that says so, never a panic.
//! clingo is run as `clingo FILE 0` (ground and solve, all answers); when `--clingo` is not
//! given, a `clingo` on `PATH` is used, else `python3 -m clingo` (the `clingo` package of
//! PyPI), whose own "CPU Time" (without the Python start-up) is shown next to the process
//! time.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use anyhow::{Context as _, bail};

const BEGIN: &str = "<!-- engine-bench:begin -->";
const END: &str = "<!-- engine-bench:end -->";

struct Opts {
    out: String,
    bench: PathBuf,
    scasp_lib: PathBuf,
    swipl: String,
    clingo: Option<Vec<String>>,
    engine: PathBuf,
    timeout: Duration,
    scale_timeout: Duration,
    runs: usize,
    sizes: Vec<(u32, u32)>,
    reference: bool,
    use_clingo: bool,
    scale: bool,
}

/// What one run cost.
#[derive(Clone, Debug)]
enum Cost {
    /// CPU seconds (user + sys), and the program's own figure when it prints one.
    Done { cpu: f64, own: Option<f64> },
    /// Killed at the timeout.
    Timeout(f64),
    /// Could not run, or exited with an error.
    Failed(String),
}

impl Cost {
    fn secs(&self) -> Option<f64> {
        match self {
            Cost::Done { cpu, .. } => Some(*cpu),
            _ => None,
        }
    }
    fn text(&self) -> String {
        match self {
            Cost::Done { cpu, own: None } => secs(*cpu),
            Cost::Done { cpu, own: Some(o) } => format!("{} ({} own)", secs(*cpu), secs(*o)),
            Cost::Timeout(t) => format!("> {t:.0} s"),
            Cost::Failed(why) => format!("— ({why})"),
        }
    }
}

fn secs(s: f64) -> String {
    if s < 0.01 {
        format!("{:.2} ms", s * 1e3)
    } else if s < 10.0 {
        format!("{s:.3} s")
    } else {
        format!("{s:.1} s")
    }
}

/// `a / b` as "N×", or "—" when either is missing (a timeout of `a` gives "> N×").
fn ratio(a: &Cost, b: &Cost) -> String {
    match (a, b.secs()) {
        (Cost::Done { cpu, .. }, Some(y)) if y > 0.0 => format!("{:.1}×", cpu / y),
        (Cost::Timeout(t), Some(y)) if y > 0.0 => format!("> {:.0}×", t / y),
        _ => "—".into(),
    }
}

/// Runs `cmd` with stdin from /dev/null and stdout captured to a file, at most `timeout`;
/// the CPU time of the child from `wait4`.
fn run_once(cmd: &[String], timeout: Duration, out_file: &Path) -> Cost {
    let Some((prog, args)) = cmd.split_first() else {
        return Cost::Failed("empty command".into());
    };
    let out = match std::fs::File::create(out_file) {
        Ok(f) => f,
        Err(e) => return Cost::Failed(format!("{}: {e}", out_file.display())),
    };
    let child = Command::new(prog)
        .args(args)
        .stdin(Stdio::null())
        .stdout(out)
        .stderr(Stdio::null())
        .spawn();
    let child = match child {
        Ok(c) => c,
        Err(e) => return Cost::Failed(format!("{prog}: {e}")),
    };
    let pid = child.id() as libc::pid_t;
    let start = Instant::now();
    loop {
        let mut status: libc::c_int = 0;
        // SAFETY: an all-zero rusage is a valid value of the plain C struct.
        let mut ru: libc::rusage = unsafe { std::mem::zeroed() };
        // SAFETY: `pid` is our own child, not yet reaped (std's `Child` never waits on it
        // here: it is dropped without `wait`); status and ru are valid out-pointers.
        let r = unsafe { libc::wait4(pid, &mut status, libc::WNOHANG, &mut ru) };
        if r == pid {
            let cpu = tv(ru.ru_utime) + tv(ru.ru_stime);
            if libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0 {
                return Cost::Done { cpu, own: None };
            }
            return Cost::Failed(if libc::WIFEXITED(status) {
                format!("exit {}", libc::WEXITSTATUS(status))
            } else {
                format!("signal {}", libc::WTERMSIG(status))
            });
        }
        if r < 0 {
            return Cost::Failed(format!("wait4: {}", std::io::Error::last_os_error()));
        }
        // the bound is on the child's CPU time (the machine may be shared), with a
        // wall-clock safety net of three times the bound
        if proc_cpu(pid).unwrap_or_else(|| start.elapsed().as_secs_f64()) > timeout.as_secs_f64()
            || start.elapsed() > timeout * 3
        {
            // SAFETY: signalling our own unreaped child.
            unsafe { libc::kill(pid, libc::SIGKILL) };
            // SAFETY: as above; blocks until the killed child is reaped.
            unsafe { libc::wait4(pid, &mut status, 0, &mut ru) };
            return Cost::Timeout(timeout.as_secs_f64());
        }
        std::thread::sleep(Duration::from_millis(2));
    }
}

/// User + system CPU seconds of running process `pid` so far (`/proc/PID/stat`), if known.
fn proc_cpu(pid: libc::pid_t) -> Option<f64> {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    // fields after the command name (which is in parentheses and may hold spaces)
    let rest = stat.rsplit_once(')')?.1;
    let f: Vec<&str> = rest.split_whitespace().collect();
    let (u, s): (f64, f64) = (f.get(11)?.parse().ok()?, f.get(12)?.parse().ok()?);
    // SAFETY: sysconf has no preconditions.
    let hz = unsafe { libc::sysconf(libc::_SC_CLK_TCK) };
    (hz > 0).then(|| (u + s) / hz as f64)
}

fn tv(t: libc::timeval) -> f64 {
    t.tv_sec as f64 + t.tv_usec as f64 * 1e-6
}

/// The minimum over `runs` runs (a failure or timeout ends the series).
/// With `expect`, a run whose output does not contain it counts as failed ("no answer").
fn measure(cmd: &[String], o: &Opts, timeout: Duration, tmp: &Path, expect: Option<&str>) -> Cost {
    let out = tmp.join("stdout.txt");
    let mut best: Option<Cost> = None;
    for _ in 0..o.runs.max(1) {
        let mut c = run_once(cmd, timeout, &out);
        if let Cost::Done { own, .. } = &mut c {
            *own = clingo_cpu(&out);
            if let Some(e) = expect
                && !std::fs::read_to_string(&out).is_ok_and(|t| t.contains(e))
            {
                c = Cost::Failed("no answer".into());
            }
        }
        match (&best, &c) {
            (_, Cost::Timeout(_) | Cost::Failed(_)) => return c,
            (Some(b), _) if b.secs() <= c.secs() => {}
            _ => best = Some(c),
        }
    }
    best.unwrap_or_else(|| Cost::Failed("no run".into()))
}

/// clingo's own "CPU Time : 0.084s" line, when the output has one.
fn clingo_cpu(out: &Path) -> Option<f64> {
    let text = std::fs::read_to_string(out).ok()?;
    let line = text.lines().find(|l| l.starts_with("CPU Time"))?;
    line.split(':')
        .nth(1)?
        .trim()
        .trim_end_matches('s')
        .parse()
        .ok()
}

fn tool_ok(cmd: &[String], arg: &str) -> bool {
    cmd.split_first().is_some_and(|(p, a)| {
        Command::new(p)
            .args(a)
            .arg(arg)
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .status()
            .is_ok_and(|s| s.success())
    })
}

fn parse_args() -> anyhow::Result<Opts> {
    let exe = std::env::current_exe().context("cannot find this program's path")?;
    // target/release/examples/bench_engine -> target/release/vecsra-scasp
    let engine = exe
        .parent()
        .and_then(Path::parent)
        .map(|d| d.join("vecsra-scasp"))
        .unwrap_or_else(|| PathBuf::from("vecsra-scasp"));
    let mut o = Opts {
        out: "docs/benchmarks.md".into(),
        bench: PathBuf::from("../shared/bench/scasp"),
        scasp_lib: PathBuf::from("../shared/vendor/scasp/prolog"),
        swipl: "swipl".into(),
        clingo: None,
        engine,
        timeout: Duration::from_secs(60),
        scale_timeout: Duration::from_secs(60),
        runs: 1,
        sizes: vec![(15, 21), (100, 1000), (1000, 10000)],
        reference: true,
        use_clingo: true,
        scale: true,
    };
    let mut it = std::env::args().skip(1);
    while let Some(a) = it.next() {
        let mut val = || it.next().with_context(|| format!("{a} needs a value"));
        match a.as_str() {
            "--out" => o.out = val()?,
            "--bench" => o.bench = val()?.into(),
            "--scasp-lib" => o.scasp_lib = val()?.into(),
            "--swipl" => o.swipl = val()?,
            "--clingo" => o.clingo = Some(val()?.split_whitespace().map(String::from).collect()),
            "--engine" => o.engine = val()?.into(),
            "--timeout" => {
                let s: f64 = val()?.parse().context("--timeout: seconds")?;
                if !(s.is_finite() && s > 0.0) {
                    bail!("--timeout: a positive number of seconds");
                }
                o.timeout = Duration::from_secs_f64(s);
            }
            "--scale-timeout" => {
                let s: f64 = val()?.parse().context("--scale-timeout: seconds")?;
                if !(s.is_finite() && s > 0.0) {
                    bail!("--scale-timeout: a positive number of seconds");
                }
                o.scale_timeout = Duration::from_secs_f64(s);
            }
            "--runs" => o.runs = val()?.parse().context("--runs: a count")?,
            "--sizes" => {
                o.sizes = val()?
                    .split(',')
                    .map(|s| {
                        let (b, n) = s.split_once('x').context("--sizes: BEDSxOBJECTS,...")?;
                        Ok((b.parse()?, n.parse()?))
                    })
                    .collect::<anyhow::Result<_>>()?
            }
            "--skip-reference" => o.reference = false,
            "--skip-clingo" => o.use_clingo = false,
            "--skip-scale" => o.scale = false,
            "-h" | "--help" => {
                println!(
                    "bench_engine [--out FILE|-] [--bench DIR] [--scasp-lib DIR] [--swipl PATH] \
                     [--clingo CMD] [--engine PATH] [--timeout SECS] [--scale-timeout SECS] [--runs N] \
                     [--sizes BxO,...] [--skip-reference] [--skip-clingo] [--skip-scale]"
                );
                std::process::exit(0);
            }
            _ => bail!("unknown option {a} (--help)"),
        }
    }
    Ok(o)
}

fn main() -> anyhow::Result<()> {
    let o = parse_args()?;
    if !o.engine.exists() {
        bail!(
            "{} does not exist: build it first (cargo build --release -p vecsra-scasp)",
            o.engine.display()
        );
    }
    let tmp = std::env::temp_dir().join(format!("vecsra-bench-engine-{}", std::process::id()));
    std::fs::create_dir_all(&tmp).with_context(|| format!("creating {}", tmp.display()))?;
    let engine = o.engine.display().to_string();
    let main_pl = o.scasp_lib.join("scasp").join("main.pl");
    let swipl_cmd = vec![o.swipl.clone(), main_pl.display().to_string()];
    let reference = if !o.reference {
        Err("skipped: --skip-reference".to_string())
    } else if !main_pl.exists() {
        Err(format!("{} not found", main_pl.display()))
    } else if !tool_ok(std::slice::from_ref(&o.swipl), "--version") {
        Err(format!("{} not found", o.swipl))
    } else {
        Ok(swipl_cmd)
    };
    let clingo = if !o.use_clingo {
        Err("skipped: --skip-clingo".to_string())
    } else {
        let cands: Vec<Vec<String>> = match &o.clingo {
            Some(c) => vec![c.clone()],
            None => vec![
                vec!["clingo".into()],
                vec!["python3".into(), "-m".into(), "clingo".into()],
            ],
        };
        cands
            .into_iter()
            .find(|c| tool_ok(c, "--version"))
            .ok_or_else(|| "clingo not found (pip install clingo)".to_string())
    };
    let mut doc = String::new();
    let host = host_line();
    let _ = writeln!(doc, "{BEGIN}");
    let _ = writeln!(doc, "## 4. Engine against the reference and clingo\n");
    let _ = writeln!(
        doc,
        "Whole-process CPU time (user + sys of the child, from `wait4`), minimum of {} run(s), \
         each bounded by {:.0} CPU seconds ({:.0} s for the scaled worlds); {host}. Written by `cargo run --release -p vecsra-scasp \
         --example bench_engine`. The reference is `swipl {}` (its figures include about 1 s of \
         compiling the s(CASP) library at every start: see the empty program); \"ratio\" is \
         reference / engine.\n",
        o.runs,
        o.timeout.as_secs_f64(),
        o.scale_timeout.as_secs_f64(),
        main_pl.display()
    );
    // empty program: start-up
    let empty = tmp.join("empty.pl");
    std::fs::write(&empty, "p.\n?- p.\n").context("writing the empty program")?;
    let mut rows: Vec<(String, String, Vec<String>)> = vec![(
        "empty program".into(),
        "`p. ?- p.`, `-s1`".into(),
        vec!["-s1".into(), empty.display().to_string()],
    )];
    for (file, args) in [
        ("uav_cycle.pl", "-s0"),
        ("queens.pl", "-s1"),
        ("hamcycle.pl", "-s0"),
        ("grid_path.pl", "-s1"),
    ] {
        let path = o.bench.join(file);
        rows.push((
            file.into(),
            format!("`{args}`"),
            vec![args.into(), path.display().to_string()],
        ));
    }
    let _ = writeln!(
        doc,
        "| program | run | vecsra-scasp | reference s(CASP) | ratio |"
    );
    let _ = writeln!(doc, "|---|---|---|---|---|");
    for (name, run, args) in &rows {
        let path_missing = args.last().is_some_and(|p| !Path::new(p).exists());
        if path_missing {
            let _ = writeln!(doc, "| {name} | {run} | — (file not found) | — | — |");
            continue;
        }
        eprintln!("{name} {run}: engine");
        // no time limit of its own (the bound here is on CPU time)
        let mut cmd = vec![engine.clone(), "--timeout=0".into()];
        cmd.extend(args.iter().cloned());
        let ours = measure(&cmd, &o, o.timeout, &tmp, Some("Answer 1"));
        let theirs = match &reference {
            Ok(r) => {
                eprintln!("{name} {run}: reference");
                let mut cmd = r.clone();
                cmd.extend(args.iter().cloned());
                measure(&cmd, &o, o.timeout, &tmp, None)
            }
            Err(why) => Cost::Failed(why.clone()),
        };
        let _ = writeln!(
            doc,
            "| {name} | {run} | {} | {} | {} |",
            ours.text(),
            theirs.text(),
            ratio(&theirs, &ours)
        );
    }
    if o.scale {
        scale_section(&mut doc, &o, &engine, &reference, &clingo, &tmp);
    }
    let _ = writeln!(doc, "{END}");
    let _ = std::fs::remove_dir_all(&tmp);
    if o.out == "-" {
        print!("{doc}");
        return Ok(());
    }
    let old = std::fs::read_to_string(&o.out).unwrap_or_default();
    let new = match (old.find(BEGIN), old.find(END)) {
        (Some(b), Some(e)) if e > b => {
            format!(
                "{}{}{}",
                &old[..b],
                doc,
                &old[e + END.len()..].trim_start_matches('\n')
            )
        }
        _ if old.is_empty() => format!("# Benchmarks\n\n{doc}"),
        _ => format!("{}\n{doc}", old.trim_end_matches('\n').to_string() + "\n"),
    };
    std::fs::write(&o.out, new).with_context(|| format!("writing {}", o.out))?;
    eprintln!("wrote {}", o.out);
    Ok(())
}

fn scale_section(
    doc: &mut String,
    o: &Opts,
    engine: &str,
    reference: &Result<Vec<String>, String>,
    clingo: &Result<Vec<String>, String>,
    tmp: &Path,
) {
    let gen_script = o.bench.join("scale").join("gen_uav_cycle.py");
    let _ = writeln!(
        doc,
        "\nThe scaled `uav_cycle` decision (`scale/gen_uav_cycle.py BEDS OBJECTS scasp|clingo`), \
         first answer: the engine with `--forall=prev` (the agent's algorithm) and with the \
         default `--forall=all`, clingo as `clingo FILE 0` (ground and solve; \"own\" is the \
         CPU time clingo reports itself, without the start-up of its Python package), the \
         reference with `-s1`. \"vs clingo\" is clingo / engine (`prev`) on process times, \"vs clingo own\" the same with clingo's own figure.\n"
    );
    let _ = writeln!(
        doc,
        "| beds / objects | engine `prev` | engine `all` | clingo | vs clingo | vs clingo own | reference `-s1` |"
    );
    let _ = writeln!(doc, "|---|---|---|---|---|---|---|");
    if !gen_script.exists() {
        let _ = writeln!(
            doc,
            "| — | {} not found | — | — | — | — | — |",
            gen_script.display()
        );
        return;
    }
    for &(beds, objs) in &o.sizes {
        let label = format!("{beds} / {objs}");
        let mut files = Vec::new();
        // the reference reads `.pl` files only
        for (kind, ext) in [("scasp", "pl"), ("clingo", "lp")] {
            let path = tmp.join(format!("uav_{beds}_{objs}.{ext}"));
            let made = Command::new("python3")
                .arg(&gen_script)
                .args([beds.to_string(), objs.to_string(), kind.to_string()])
                .stdin(Stdio::null())
                .stderr(Stdio::null())
                .output();
            match made {
                Ok(out) if out.status.success() && std::fs::write(&path, &out.stdout).is_ok() => {
                    files.push(path.display().to_string())
                }
                _ => {
                    let _ = writeln!(
                        doc,
                        "| {label} | — (python3 {} failed) | — | — | — | — | — |",
                        gen_script.display()
                    );
                    break;
                }
            }
        }
        let [scasp, lp] = files.as_slice() else {
            continue;
        };
        eprintln!("{label}: engine");
        let prev = measure(
            &[
                engine.into(),
                "--timeout=0".into(),
                "--forall=prev".into(),
                "-s1".into(),
                scasp.clone(),
            ],
            o,
            o.scale_timeout,
            tmp,
            Some("Answer 1"),
        );
        let all = measure(
            &[
                engine.into(),
                "--timeout=0".into(),
                "-s1".into(),
                scasp.clone(),
            ],
            o,
            o.scale_timeout,
            tmp,
            Some("Answer 1"),
        );
        let cl = match clingo {
            Ok(c) => {
                eprintln!("{label}: clingo");
                let mut cmd = c.clone();
                cmd.extend([lp.clone(), "0".into()]);
                measure(&cmd, o, o.scale_timeout, tmp, None)
            }
            Err(why) => Cost::Failed(why.clone()),
        };
        let re = match reference {
            Ok(r) => {
                eprintln!("{label}: reference");
                let mut cmd = r.clone();
                cmd.extend(["-s1".into(), scasp.clone()]);
                measure(&cmd, o, o.scale_timeout, tmp, None)
            }
            Err(why) => Cost::Failed(why.clone()),
        };
        let _ = writeln!(
            doc,
            "| {label} | {} | {} | {} | {} | {} | {} |",
            prev.text(),
            all.text(),
            cl.text(),
            ratio(&cl, &prev),
            match &cl {
                Cost::Done { own: Some(t), .. } => ratio(&Cost::Done { cpu: *t, own: None }, &prev),
                _ => "—".into(),
            },
            re.text()
        );
    }
}

/// "host: N cores, MODEL, DATE".
fn host_line() -> String {
    let cores = std::thread::available_parallelism().map_or(0, |n| n.get());
    let model = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|t| {
            t.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    let days = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs() / 86_400) as i64;
    let (y, m, d) = civil(days);
    format!("host: {cores} cores, {model}, {y:04}-{m:02}-{d:02}")
}

/// Days since 1970-01-01 to (year, month, day) (the proleptic Gregorian calendar).
fn civil(z: i64) -> (i64, u32, u32) {
    let z = z + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = (doy - (153 * mp + 2) / 5 + 1) as u32;
    let m = if mp < 10 { mp + 3 } else { mp - 9 } as u32;
    (yoe + era * 400 + i64::from(m <= 2), m, d)
}
