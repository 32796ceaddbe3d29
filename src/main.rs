//! The `hullfit` binary: everything is in the library; this only sets the exit code.

fn main() -> std::process::ExitCode {
    std::process::ExitCode::from(hullfit::cli::run())
}
