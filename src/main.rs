//! specular-lab: the app (no subcommand) and the headless CLI; `specular_lab::cli` does the work.

fn main() -> std::process::ExitCode {
    specular_lab::cli::main()
}
