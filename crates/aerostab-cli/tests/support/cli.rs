//! Shared by the CLI tests (included with `#[path]`): runs the `aerostab` binary.

use std::process::Command;

/// Runs the binary with `args`: (exit code, stdout, stderr).
#[allow(dead_code)] // not every test file uses both helpers
pub fn run_code(args: &[&str]) -> (Option<i32>, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_aerostab"))
        .args(args)
        .output()
        .expect("runs");
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).to_string(),
        String::from_utf8_lossy(&out.stderr).to_string(),
    )
}

/// Runs the binary with `args`: (exited with 0, stdout, stderr).
#[allow(dead_code)] // not every test file uses both helpers
pub fn run(args: &[&str]) -> (bool, String, String) {
    let (code, out, err) = run_code(args);
    (code == Some(0), out, err)
}
