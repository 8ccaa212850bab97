//! The `sym` command line run in-process (the same `symcli::Cli` and `symcli::run` the
//! binary's `main` calls), and scratch files for the outputs it writes.
//!
//! Only symcli's own tests can start the binary (`CARGO_BIN_EXE_sym`); these runners cover
//! everything but real stdin and stderr.

use clap::Parser as _;
use symcli::{Cli, CliError};

fn parse(args: &[&str]) -> Result<Cli, clap::Error> {
    Cli::try_parse_from(std::iter::once("sym").chain(args.iter().copied()))
}

/// Runs `sym` with `args` (without the program name) and returns the bytes it wrote to
/// stdout; a parse failure is a [`CliError::Usage`].
pub fn sym_bytes(args: &[&str]) -> Result<Vec<u8>, CliError> {
    let cli = parse(args).map_err(|e| CliError::Usage(e.to_string()))?;
    let mut out = Vec::new();
    symcli::run(cli, &mut out)?;
    Ok(out)
}

/// [`sym_bytes`] as text.
pub fn sym(args: &[&str]) -> Result<String, CliError> {
    sym_bytes(args).map(|out| String::from_utf8_lossy(&out).into_owned())
}

/// [`sym`] parsed as JSON (the command should print JSON); panics with the arguments on
/// failure.
pub fn sym_json(args: &[&str]) -> serde_json::Value {
    let text = sym(args).unwrap_or_else(|e| panic!("{args:?}: {e}"));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{args:?}: {e}: {text}"))
}

/// Runs `sym` as the binary would exit: `(exit code, stdout)`, with clap's own codes for
/// parse failures and `--help` / `--version` (0).
pub fn sym_exit(args: &[&str]) -> (u8, String) {
    let cli = match parse(args) {
        Ok(c) => c,
        Err(e) => return (e.exit_code() as u8, String::new()),
    };
    let mut out = Vec::new();
    let code = match symcli::run(cli, &mut out) {
        Ok(()) => 0,
        Err(e) => e.exit_code(),
    };
    (code, String::from_utf8_lossy(&out).into_owned())
}

/// A path for a scratch file `name` in a folder of its own per test module (`tag`) and
/// process, under the system's temporary directory. (The tests of one module run in
/// parallel: they use different names.)
pub fn scratch_path(tag: &str, name: &str) -> String {
    let dir = std::env::temp_dir().join(format!("sym-tests-{}/{tag}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    dir.join(name).to_string_lossy().into_owned()
}

/// Writes `text` to [`scratch_path`]`(tag, name)` and returns the path.
pub fn scratch_file(tag: &str, name: &str, text: &str) -> String {
    let path = scratch_path(tag, name);
    std::fs::write(&path, text).unwrap_or_else(|e| panic!("{path}: {e}"));
    path
}
