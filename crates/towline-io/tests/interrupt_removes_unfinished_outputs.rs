//! An interrupted command leaves nothing behind: what a SIGINT/SIGTERM handler calls removes
//! this process's unfinished outputs (its own test binary: it removes every temporary of the
//! process, so it must not share one with other tests).

use std::fs;
use towline_io::output::{temporary, towline_flow_sample, OutputFile, ResultsDir};

#[test]
fn signal_clean_up_removes_this_processs_unfinished_outputs() {
    let base = std::env::temp_dir().join(format!("towline-policy-signal-{}", std::process::id()));
    let _ = fs::remove_dir_all(&base);
    fs::create_dir_all(&base).unwrap();
    let r = ResultsDir::prepare(&base.join("res"), "run", &[], false).unwrap();
    r.write("summary.json", b"x").unwrap();
    let f = OutputFile::prepare(&base.join("v.csv"), false, towline_flow_sample, &[]).unwrap();
    let removed = temporary::remove_unfinished();
    assert!(removed.contains(&r.staging().to_path_buf()), "{removed:?}");
    assert_eq!(fs::read_dir(&base).unwrap().count(), 0);
    drop((r, f));
}
