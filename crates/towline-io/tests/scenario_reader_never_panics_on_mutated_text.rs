//! The scenario reader on random and damaged TOML: every input gives a scenario or a clean
//! error that names where it came from (the file, or the `--set` argument), never a panic.
//! Bounded for CI; `PROPTEST_CASES` raises the count.

use proptest::prelude::*;
use towline_io::{Scenario, ScenarioError};

const FILE: &str = "fuzz.toml";

fn bundled() -> Vec<String> {
    let dir = format!("{}/../../scenarios", env!("CARGO_MANIFEST_DIR"));
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .map(|p| std::fs::read_to_string(p).unwrap())
        .collect();
    v.sort();
    v
}

fn check(text: &str, set: &[String]) {
    match Scenario::from_str_with(text, FILE, set) {
        Ok(s) => assert!(s.check_work().is_ok()),
        Err(e) => {
            let m = e.to_string();
            match &e {
                ScenarioError::Override { .. } => assert!(m.starts_with("--set "), "{m}"),
                ScenarioError::Invalid { file, .. } => assert!(file == FILE || file.starts_with("--set "), "{m}"),
                _ => assert!(m.starts_with(FILE), "{m}"),
            }
        }
    }
}

/// Values that break readers: huge, negative, NaN, wrong types, empty.
fn nasty() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("nan".to_string()),
        Just("inf".to_string()),
        Just("-inf".to_string()),
        Just("1e308".to_string()),
        Just("-1e308".to_string()),
        Just("0".to_string()),
        Just("-1".to_string()),
        Just("9223372036854775807".to_string()),
        Just("\"\"".to_string()),
        Just("[]".to_string()),
        Just("[1, 2]".to_string()),
        Just("{}".to_string()),
        Just("true".to_string()),
        Just("\"paper-13\"".to_string()),
        any::<f64>().prop_map(|x| format!("{x:e}")),
        any::<i64>().prop_map(|x| x.to_string()),
        "[a-z_.]{0,12}".prop_map(|s| format!("\"{s}\"")),
    ]
}

fn config() -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES").ok().and_then(|c| c.parse().ok()).unwrap_or(256);
    ProptestConfig { cases, ..ProptestConfig::default() }
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn random_bytes_are_refused_cleanly(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        check(&String::from_utf8_lossy(&bytes), &[]);
    }

    #[test]
    fn damaged_bundled_scenarios_are_refused_cleanly(
        which in 0usize..16,
        cut in 0usize..4000,
        at in 0usize..4000,
        insert in "[\\[\\]\"=.#a-z0-9 \n-]{0,8}",
        delete in 0usize..12,
    ) {
        let all = bundled();
        let text = &all[which % all.len()];
        let mut chars: Vec<char> = text.chars().collect();
        let at = at % (chars.len() + 1);
        let end = (at + delete).min(chars.len());
        chars.splice(at..end, insert.chars());
        let damaged: String = chars.iter().collect();
        check(&damaged, &[]);
        let cut = cut % (text.len() + 1);
        let truncated: String = text.char_indices().take_while(|(i, _)| *i < cut).map(|(_, c)| c).collect();
        check(&truncated, &[]);
    }

    #[test]
    fn nasty_values_on_every_key_are_refused_cleanly(which in 0usize..16, line in 0usize..200, value in nasty()) {
        let all = bundled();
        let text = &all[which % all.len()];
        let lines: Vec<&str> = text.lines().collect();
        let k = line % lines.len();
        let replaced: Vec<String> = lines
            .iter()
            .enumerate()
            .map(|(i, l)| match l.split_once('=') {
                Some((key, _)) if i == k => format!("{key}= {value}"),
                _ => l.to_string(),
            })
            .collect();
        check(&replaced.join("\n"), &[]);
    }

    #[test]
    fn nasty_set_overrides_are_refused_cleanly(
        key in prop_oneof![
            Just("cable.length"), Just("cable.segments"), Just("simulation.duration"), Just("simulation.time_step"),
            Just("simulation.output_interval"), Just("vehicle.tow_point"), Just("vehicle.speed"), Just("name"),
            Just("environment.current"), Just("vehicle.motion.type"), Just("flow.model"), Just("cable"), Just("a.b.c"),
        ],
        value in nasty(),
    ) {
        check("", &[format!("{key}={value}")]);
    }
}
