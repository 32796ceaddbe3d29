//! `hullfit check` as a process: the JSON of the contract, `--strict` and the exit codes.

use std::path::Path;
use std::process::{Command, Output};

use serde_json::Value;

fn hullfit(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_hullfit"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("run hullfit")
}

fn code(out: &Output) -> i32 {
    out.status.code().expect("exit code")
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// The freighter with a decimal slip at ST10's 0.75 T waterline and the 0.075 T value of
/// ST13 copied from the row above, written to a temporary file.
fn dirty() -> tempfile::NamedTempFile {
    let text =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("hulls/freighter.toml"))
            .unwrap();
    let mut parts: Vec<String> = text.split("[[stations]]").map(String::from).collect();
    for (name, old, new) in [
        ("ST10", "[11.0, 6.375]", "[1.1, 6.375]"),
        ("ST13", "[9.276, 0.6375]", "[10.408, 0.6375]"),
    ] {
        let part = parts
            .iter_mut()
            .find(|p| p.contains(&format!("name = \"{name}\"")))
            .unwrap();
        assert!(part.contains(old));
        *part = part.replacen(old, new, 1);
    }
    let file = tempfile::Builder::new().suffix(".toml").tempfile().unwrap();
    std::fs::write(file.path(), parts.join("[[stations]]")).unwrap();
    file
}

#[test]
fn json_lists_the_suspects_most_confident_first_with_the_contract_keys() {
    let file = dirty();
    let out = hullfit(&["check", file.path().to_str().unwrap(), "--json"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let doc: Value = serde_json::from_slice(&out.stdout).unwrap();
    let suspects = doc["suspects"].as_array().unwrap();
    assert_eq!(suspects.len(), 2, "{doc:#}");
    for s in suspects {
        for key in [
            "station",
            "point",
            "value",
            "suggested",
            "confidence",
            "off",
            "agree",
            "reason",
        ] {
            assert!(s.get(key).is_some(), "a suspect lacks {key}: {s}");
        }
    }
    let conf: Vec<f64> = suspects
        .iter()
        .map(|s| s["confidence"].as_f64().unwrap())
        .collect();
    assert!(conf.windows(2).all(|w| w[0] >= w[1]), "{conf:?}");
    let first = &suspects[0];
    assert_eq!(first["station"], "ST10");
    assert_eq!(first["point"], 5);
    assert_eq!(first["value"], serde_json::json!([1.1, 6.375]));
    assert_eq!(first["suggested"], serde_json::json!([11.0, 6.375]));
    assert_eq!(first["reason"], "decimal point one place off?");
    let second = &suspects[1];
    assert_eq!(second["station"], "ST13");
    assert!(
        second["reason"]
            .as_str()
            .unwrap()
            .starts_with("looks like the value of the waterline above"),
        "{second}"
    );
    let y = second["suggested"][0].as_f64().unwrap();
    assert!((y - 9.276).abs() < 0.02 * 9.276, "{second}");
    assert_eq!(doc["points"], 201);
}

#[test]
fn strict_fails_only_with_suspects() {
    let file = dirty();
    let path = file.path().to_str().unwrap();
    let out = hullfit(&["check", path, "--strict"]);
    assert_eq!(code(&out), 1, "{}", stderr(&out));
    assert!(stderr(&out).contains("2 suspects"), "{}", stderr(&out));
    // Above both suspects' confidence, nothing is reported and nothing fails.
    let out = hullfit(&["check", path, "--strict", "--threshold", "1"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    for clean in [
        "hulls/freighter.toml",
        "hulls/workboat.toml",
        "hulls/merchant.toml",
    ] {
        let out = hullfit(&["check", clean, "--strict"]);
        assert_eq!(code(&out), 0, "{clean}: {}", stderr(&out));
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(text.contains("0 suspects"), "{text}");
    }
}

#[test]
fn bad_input_has_the_contract_exit_codes() {
    let out = hullfit(&["check", "hulls/no-such-hull.toml"]);
    assert_eq!(code(&out), 74, "{}", stderr(&out));
    let out = hullfit(&["check", "hulls/freighter.toml", "--threshold", "2"]);
    assert_eq!(code(&out), 2, "{}", stderr(&out));
    assert!(stderr(&out).contains("--threshold"), "{}", stderr(&out));
    let bad = tempfile::Builder::new().suffix(".toml").tempfile().unwrap();
    std::fs::write(
        bad.path(),
        "name = \"x\"\n[[stations]]\nx = 0.0\npoints = [[1.0]]\n",
    )
    .unwrap();
    let out = hullfit(&["check", bad.path().to_str().unwrap()]);
    assert_eq!(code(&out), 65, "{}", stderr(&out));
    let empty = tempfile::Builder::new().suffix(".toml").tempfile().unwrap();
    std::fs::write(empty.path(), "name = \"empty\"\n").unwrap();
    let out = hullfit(&["check", empty.path().to_str().unwrap()]);
    assert_eq!(code(&out), 65, "{}", stderr(&out));
}

/// The freighter with one more bilge offset at ST10, at a height no other station has
/// (z = 1.3, on no waterline), its digits 7 and 3 swapped (10.373 for 10.733).
fn bilge_error() -> tempfile::NamedTempFile {
    let text =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("hulls/freighter.toml"))
            .unwrap();
    let mut parts: Vec<String> = text.split("[[stations]]").map(String::from).collect();
    let part = parts
        .iter_mut()
        .find(|p| p.contains("name = \"ST10\""))
        .unwrap();
    let old = "[10.229, 0.6375],";
    assert!(part.contains(old), "{part}");
    *part = part.replacen(old, "[10.229, 0.6375],\n    [10.373, 1.3],", 1);
    let file = tempfile::Builder::new().suffix(".toml").tempfile().unwrap();
    std::fs::write(file.path(), parts.join("[[stations]]")).unwrap();
    file
}

#[test]
fn a_bilge_point_on_no_waterline_is_reported_with_its_diagonal_in_text_and_json() {
    let file = bilge_error();
    let path = file.path().to_str().unwrap();
    let out = hullfit(&["check", path, "--json"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let doc: Value = serde_json::from_slice(&out.stdout).unwrap();
    let cuts = doc["cuts"].as_array().expect("a cuts array");
    assert_eq!(cuts.len(), 12, "{doc:#}");
    for c in cuts {
        for key in ["name", "from", "direction", "checked"] {
            assert!(c.get(key).is_some(), "{key} in {c}");
        }
    }
    let suspects = doc["suspects"].as_array().unwrap();
    assert_eq!(suspects.len(), 1, "{doc:#}");
    let s = &suspects[0];
    assert_eq!(s["station"], "ST10", "{s}");
    assert_eq!(s["point"], 3, "{s}");
    let agree: Vec<&str> = s["agree"]
        .as_array()
        .unwrap()
        .iter()
        .map(|a| a.as_str().unwrap())
        .collect();
    let diagonal = agree
        .iter()
        .find(|a| a.starts_with("diagonal "))
        .unwrap_or_else(|| panic!("a diagonal agrees: {agree:?}"));
    assert!(
        cuts.iter()
            .any(|c| c["name"] == *diagonal && c["checked"].as_u64() >= Some(1)),
        "{diagonal} compared the point: {cuts:?}"
    );
    let y = s["suggested"][0].as_f64().unwrap();
    assert!((y - 10.733).abs() <= 0.02 * 10.733, "suggested {y}");
    // The text names it too, and says what the diagonal is.
    let out = hullfit(&["check", path]);
    let text = String::from_utf8_lossy(&out.stdout);
    println!("{text}");
    assert!(
        text.contains(&format!("{diagonal} and section see it")),
        "{text}"
    );
    assert!(text.contains("45° down from z"), "{text}");
}
