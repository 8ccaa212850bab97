//! The `sym` binary: a thin wrapper over [`symcli::main_with_args`].

fn main() -> std::process::ExitCode {
    symcli::main_with_args(std::env::args_os())
}
