//! Helpers shared by the integration tests that compare what the engine prints.
#![allow(dead_code)]

use vecsra_scasp::output::tree::TreeMode;

/// The output modes compared: (name, tree, human, json).
pub fn modes() -> Vec<(&'static str, Option<TreeMode>, bool, bool)> {
    vec![
        ("plain", None, false, false),
        ("tree", Some(TreeMode::Mid), false, false),
        ("pos", Some(TreeMode::Pos), false, false),
        ("long", Some(TreeMode::Long), false, false),
        ("human", Some(TreeMode::Mid), true, false),
        ("json", Some(TreeMode::Mid), false, true),
    ]
}

/// `s` with every timing (`(0.001 sec)`, `(0.001 seconds)`, `"time":0.001`) printed as 0.
pub fn zero_timings(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    let b = s.as_bytes();
    let mut i = 0;
    while i < b.len() {
        if b[i].is_ascii_digit() && i > 0 && (b[i - 1] == b'(' || b[i - 1] == b':') {
            let mut j = i;
            while j < b.len() && (b[j].is_ascii_digit() || b[j] == b'.') {
                j += 1;
            }
            if s[j..].starts_with(" sec") || b[i - 1] == b':' && s[i..j].contains('.') {
                out.push('0');
                i = j;
                continue;
            }
        }
        out.push(b[i] as char);
        i += 1;
    }
    out
}
