//! Smoke test of `cargo xtask bench`: the whole study in its tiny mode (N ≤ 2⁶, R = 4), into a
//! scratch directory. Checks that the report and every plot are written and that the report
//! names every problem and configuration; asserts nothing about timings or errors.

use std::path::PathBuf;
use std::process::Command;

#[test]
fn bench_smoke_writes_the_report_and_the_plots() {
    let out: PathBuf =
        std::env::temp_dir().join(format!("montecarlo-bench-smoke-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let status = Command::new(env!("CARGO_BIN_EXE_xtask"))
        .args(["bench", "--smoke", "--out"])
        .arg(&out)
        .status()
        .expect("the xtask binary runs");
    assert!(status.success(), "xtask bench --smoke failed: {status}");

    let report = std::fs::read_to_string(out.join("report.md")).expect("report.md is written");
    for needle in [
        "## Targets",
        "Genz oscillatory d=2",
        "Genz continuous d=10",
        "disk indicator",
        "hemisphere: uniform environment",
        "hemisphere: sphere light 30°",
        "plain MC (PCG32)",
        "RQMC Owen Sobol",
        "RQMC Owen Halton",
        "Latin hypercube",
        "stratified",
        "importance",
        "MIS power",
        "light cone",
        "t-interval",
    ] {
        assert!(report.contains(needle), "report.md lacks `{needle}`");
    }
    let svgs = std::fs::read_dir(&out)
        .expect("the output directory exists")
        .filter_map(Result::ok)
        .filter(|e| e.path().extension().is_some_and(|x| x == "svg"))
        .count();
    // Two plots for each of the 15 problems.
    assert_eq!(svgs, 30, "expected 30 SVG plots");
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn bench_rejects_unknown_options() {
    // Bad input exits with 2 and one line on stderr, from the one parser of both commands.
    for (args, message) in [
        (
            &["bench", "--no-such-option"][..],
            "error: unknown option `--no-such-option`",
        ),
        (&["bench", "--smok"], "did you mean `--smoke`?"),
        (
            &["bench", "--replicates", "1"],
            "error: --replicates: `1` is not a count ≥ 2",
        ),
        (&["bench", "--max-log2=30"], "`30` is not in 4..=24"),
        (
            &["bench", "--peers", "--replicates", "4"],
            "unknown option `--replicates`",
        ),
        (
            &["bench", "--only", "rgn", "--peers"],
            "error: --only: no bench `rgn` (one of rng, exponential",
        ),
    ] {
        let output = Command::new(env!("CARGO_BIN_EXE_xtask"))
            .args(args)
            .output()
            .expect("the xtask binary runs");
        let err = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(message), "{args:?}: {err}");
    }
}
