//! Helpers shared by the integration tests that run the knowledge base through the engine
//! in process: where `kb/` is, its `.pl` files, and one batch of JSON-lines requests served.
#![allow(dead_code, reason = "each test binary uses its own part")]

use serde_json::Value;
use std::io::Cursor;
use std::path::{Path, PathBuf};

/// The repository's `kb/` folder.
pub fn kb_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../kb")
}

/// The `.pl` files of `dir`, sorted.
pub fn pl_files(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_file() && p.extension().is_some_and(|x| x == "pl"))
        .collect();
    v.sort();
    v
}

/// Runs the requests through the engine's JSON-lines service (`vecsra_scasp::server::serve`),
/// returning the responses sorted by id (out-of-band answers may come first).
pub fn exchange(requests: &[Value]) -> Vec<Value> {
    let mut input = String::new();
    for r in requests {
        input.push_str(&r.to_string());
        input.push('\n');
    }
    let mut out = Vec::new();
    vecsra_scasp::server::serve(Cursor::new(input.into_bytes()), &mut out).unwrap();
    let mut resp: Vec<Value> = String::from_utf8(out)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    resp.sort_by_key(|v| v["id"].as_u64().unwrap_or(u64::MAX));
    resp
}
