//! The `rotlab` binary: the app window with no subcommand, or a command-line tool
//! (`rotlab::cli`, which holds the whole command line).

fn main() -> std::process::ExitCode {
    rotlab::cli::main()
}
