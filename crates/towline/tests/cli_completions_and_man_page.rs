//! `towline completions SHELL` and `towline man` (README "Shell completions and man page"):
//! generated from the command line itself, so they name every subcommand.

use std::process::Command;

fn towline(args: &[&str]) -> String {
    let o = Command::new(env!("CARGO_BIN_EXE_towline")).args(args).output().expect("towline runs");
    assert!(o.status.success(), "{args:?}: {}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8(o.stdout).expect("UTF-8")
}

#[test]
fn the_bash_completions_are_valid_shell_and_name_every_subcommand() {
    let script = towline(&["completions", "bash"]);
    for sub in ["run", "sweep", "study", "report", "geometry", "flow", "foam", "lines", "completions"] {
        assert!(script.contains(sub), "the completions lack {sub}");
    }
    let o = Command::new("bash").args(["-n", "-c", &script]).output().expect("bash");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for shell in ["zsh", "fish"] {
        assert!(towline(&["completions", shell]).contains("towline"));
    }
}

#[test]
fn the_man_page_is_roff_and_lists_the_subcommands() {
    let page = towline(&["man"]);
    assert!(page.starts_with(".ie") || page.starts_with(".TH"), "{}", &page[..page.len().min(200)]);
    assert!(page.contains(".TH towline") && page.contains("study") && page.contains("\\-\\-threads"), "{page}");
}
