//! `towline completions SHELL` and `towline man`: shell completions and the man page, generated
//! from the command line's own definition (clap_complete, clap_mangen), so they never drift from
//! it. Install, e.g.: `towline completions bash > ~/.local/share/bash-completion/completions/towline`,
//! `towline man > ~/.local/share/man/man1/towline.1`.

use crate::cli::Cli;
use crate::Failure;
use clap::CommandFactory;

/// Writes the completion script for `shell` to standard output.
pub fn completions(shell: clap_complete::Shell) -> Result<(), Failure> {
    let mut cmd = Cli::command();
    clap_complete::generate(shell, &mut cmd, "towline", &mut std::io::stdout());
    Ok(())
}

/// Writes the man page (roff) to standard output.
pub fn man() -> Result<(), Failure> {
    clap_mangen::Man::new(Cli::command())
        .render(&mut std::io::stdout())
        .map_err(|e| Failure::RunFailed(format!("cannot write the man page: {e}")))
}
