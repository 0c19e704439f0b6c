//! `spine-ejection`: the command-line front of the spine model under seat ejection.

mod cli;

fn main() -> std::process::ExitCode {
    cli::main()
}
