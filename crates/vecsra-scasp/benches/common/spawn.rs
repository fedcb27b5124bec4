//! `vecsra-scasp --server` as the benches `server` and `tcp` start it: stdin and stdout
//! piped, stderr shown. Included with `#[path]`.

use std::process::{Child, Command, Stdio};

/// Starts the built binary `bin` as a pipe server.
pub fn server(bin: &str) -> Child {
    Command::new(bin)
        .arg("--server")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .spawn()
        .expect("spawn vecsra-scasp --server")
}
