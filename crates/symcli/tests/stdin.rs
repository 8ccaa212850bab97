//! The `sym` binary with stdin/stdout (`-`), including WKT pasted on stdin.

use std::io::Write;
use std::process::{Command, Stdio};

fn sym_with_stdin(args: &[&str], input: &str) -> (i32, String, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_sym"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(input.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

#[test]
fn pasted_wkt_on_stdin() {
    let wkt = "\n  POLYGON ((0 0, 4 0, 4 4, 0 4, 0 0), (1 1, 1 2, 2 2, 1 1))\n";
    let (code, out, _) = sym_with_stdin(&["info", "-", "--json"], wkt);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["input"]["format"], "wkt");
    assert_eq!(v["input"]["rings"], 2);
    let (code, out, _) =
        sym_with_stdin(&["convert", "-", "-", "--from", "wkt", "--to", "obj"], wkt);
    assert_eq!(code, 0);
    assert_eq!(out.lines().filter(|l| l.starts_with("f ")).count(), 2);
}

#[test]
fn warnings_go_to_stderr_and_errors_have_codes() {
    let (code, out, err) = sym_with_stdin(
        &["convert", "-", "-", "--to", "txt"],
        "0 0\n1 0\n1 0\n0 1\n",
    );
    assert_eq!(code, 0);
    assert_eq!(out.lines().count(), 3);
    assert!(err.contains("warning:"), "{err}");
    let (code, _, err) = sym_with_stdin(&["info", "-", "--from", "wkt"], "POLYGON ((0 0, 1 0");
    assert_eq!(code, 3);
    assert!(err.contains("line 1"), "{err}");
    let (code, _, _) = sym_with_stdin(&["info", "-"], "\u{1}\u{2} nothing known");
    assert_eq!(code, 2);
}
