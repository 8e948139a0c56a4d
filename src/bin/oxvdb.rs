//! The `oxvdb` command-line tool: see `oxvdb --help`. The subcommands live in src/cli/.

#[path = "../cli/mod.rs"]
mod cli;

fn main() -> std::process::ExitCode {
    cli::main()
}
