//! End-to-end tests of the `xtask` binary: `sample`'s exact output format, `--u-from-stdin`,
//! exit code 2 on bad input, `validate` failing (with its CSV and SVG) on a broken sampler, and
//! `bench --peers --no-run` building its ratio table from fixture estimates.

use std::io::Write;
use std::process::{Command, Output, Stdio};

fn xtask(args: &[&str], stdin: Option<&str>) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_xtask"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the xtask binary runs");
    {
        let mut pipe = child.stdin.take().expect("stdin is piped");
        if let Some(text) = stdin {
            pipe.write_all(text.as_bytes())
                .expect("stdin accepts the input");
        }
    }
    child.wait_with_output().expect("xtask finishes")
}

fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).expect("utf-8 output")
}

#[test]
fn list_names_every_sampler_with_its_parameters() {
    let o = xtask(&["sample", "--list"], None);
    assert_eq!(o.status.code(), Some(0));
    let text = stdout(&o);
    for line in [
        "exponential --rate",
        "truncated-exponential --rate --max",
        "piecewise-constant --values v1,v2,... [--min --max]",
        "alias --weights w1,w2,...",
        "piecewise-constant-2d --values ... --width W --height H",
        "cone --cos-max C",
        "cosine-power --exponent N",
        "uniform --dims D",
        "sobol --dims D [--scramble none|xor|owen]",
        "halton --dims D [--scramble none|permute|owen]",
    ] {
        assert!(
            text.lines().any(|l| l == line),
            "missing `{line}` in\n{text}"
        );
    }
}

#[test]
fn generated_samples_are_the_library_values_in_shortest_round_trip_form() {
    let o = xtask(
        &[
            "sample",
            "exponential",
            "--rate",
            "2",
            "--n",
            "5",
            "--seed",
            "9",
            "--pdf",
        ],
        None,
    );
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let text = stdout(&o);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 5);
    let exp = mc_inversion::Exponential::<f64>::new(2.0).expect("valid rate");
    let mut rng = mc_rng::Pcg32::from_seed_and_index(9, 0);
    for line in lines {
        let fields: Vec<&str> = line.split(' ').collect();
        assert_eq!(fields.len(), 2, "`{line}`");
        let x: f64 = fields[0].parse().expect("a float");
        let pdf: f64 = fields[1].parse().expect("a float");
        let want = exp.sample(rng.uniform::<f64>());
        assert_eq!(x.to_bits(), want.to_bits(), "`{line}`");
        assert_eq!(pdf.to_bits(), exp.pdf(want).to_bits());
        assert_eq!(fields[0], format!("{want:?}"), "shortest round-trip form");
    }
}

#[test]
fn f32_directions_print_three_f32_columns() {
    let o = xtask(
        &[
            "sample",
            "cosine-hemisphere",
            "--precision",
            "f32",
            "--n",
            "4",
            "--pdf",
        ],
        None,
    );
    assert_eq!(o.status.code(), Some(0));
    for line in stdout(&o).lines() {
        let fields: Vec<&str> = line.split(' ').collect();
        assert_eq!(fields.len(), 4, "`{line}`");
        let v: Vec<f32> = fields.iter().map(|f| f.parse().expect("an f32")).collect();
        for (f, x) in fields.iter().zip(&v) {
            assert_eq!(
                *f,
                format!("{x:?}"),
                "f32 shortest form, not an f64 widening"
            );
        }
        let len = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        assert!((len - 1.0).abs() <= 1e-5 && v[2] >= 0.0, "`{line}`");
        assert!(
            (v[3] - v[2] / std::f32::consts::PI).abs() <= 1e-6,
            "`{line}`"
        );
    }
}

#[test]
fn u_from_stdin_maps_the_given_uniforms_exactly() {
    // Edge values: 0 and ONE_MINUS_EPSILON of f32, parsed exactly in f32.
    let input = "0\n0.99999994\n0.25\n";
    let o = xtask(
        &[
            "sample",
            "exponential",
            "--rate",
            "1",
            "--precision",
            "f32",
            "--u-from-stdin",
        ],
        Some(input),
    );
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let exp = mc_inversion::Exponential::<f32>::new(1.0).expect("valid rate");
    let want: Vec<String> = [0.0f32, f32::from_bits(0x3f7f_ffff), 0.25]
        .iter()
        .map(|&u| format!("{:?}", exp.sample(u)))
        .collect();
    assert_eq!(stdout(&o).lines().collect::<Vec<_>>(), want);

    // Two uniforms per line for a disk.
    let o = xtask(
        &["sample", "concentric-disk", "--u-from-stdin"],
        Some("0.5 0.5\n0.75 0.5\n"),
    );
    assert_eq!(o.status.code(), Some(0));
    let lines: Vec<String> = stdout(&o).lines().map(String::from).collect();
    let p = mc_hemisphere::ConcentricDisk.sample([0.75f64, 0.5]);
    assert_eq!(
        lines,
        vec!["0.0 0.0".to_string(), format!("{:?} {:?}", p.x, p.y)]
    );

    // A discrete sampler prints an index.
    let o = xtask(
        &[
            "sample",
            "alias",
            "--weights",
            "0,1,0",
            "--u-from-stdin",
            "--pdf",
        ],
        Some("0.3\n"),
    );
    assert_eq!(stdout(&o), "1 1.0\n");
}

#[test]
fn bad_input_exits_2_with_one_line_on_stderr() {
    let cases: &[(&[&str], Option<&str>)] = &[
        (&["sample", "nope"], None),
        (&["sample", "alias", "--weights", "1,-2,3"], None),
        (&["sample", "exponential", "--rate", "NaN"], None),
        (&["sample", "exponential", "--rate", "abc"], None),
        (&["sample", "exponential"], None),
        (
            &["sample", "exponential", "--rate", "1", "--bogus", "2"],
            None,
        ),
        (
            &["sample", "exponential", "--rate", "1", "--precision", "f16"],
            None,
        ),
        (
            &["sample", "cone", "--cos-max", "0.5", "--u-from-stdin"],
            Some("0.5\n"),
        ),
        (
            &["sample", "exponential", "--rate", "1", "--u-from-stdin"],
            Some("0.5 0.5\n"),
        ),
        (
            &["sample", "exponential", "--rate", "1", "--u-from-stdin"],
            Some("1.0\n"),
        ),
        (
            &["sample", "exponential", "--rate", "1", "--u-from-stdin"],
            Some("nan\n"),
        ),
        (
            &[
                "sample",
                "piecewise-constant-2d",
                "--values",
                "1,2,3",
                "--width",
                "2",
                "--height",
                "2",
            ],
            None,
        ),
        (
            &["sample", "sobol", "--dims", "2", "--scramble", "maybe"],
            None,
        ),
        (&["sample", "exponential", "--rate", "1", "--n"], None),
    ];
    for (args, stdin) in cases {
        let o = xtask(args, *stdin);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: `{err}`");
        assert!(
            err.starts_with("error: ") && !err.contains("panicked"),
            "{args:?}: `{err}`"
        );
    }
}

#[test]
fn a_broken_sampler_fails_validate_and_leaves_its_plots() {
    let dir = std::env::temp_dir().join(format!("xtask-validate-broken-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let dir_s = dir.to_string_lossy().to_string();
    let o = xtask(
        &[
            "validate",
            "--quick",
            "--samples",
            "20000",
            "--filter",
            "broken",
            "--include-broken",
            "--out",
            &dir_s,
        ],
        None,
    );
    let text = stdout(&o);
    assert_eq!(o.status.code(), Some(1), "{text}");
    assert!(
        text.lines()
            .filter(|l| l.contains("broken-cosine-hemisphere") && l.contains("FAIL"))
            .count()
            == 2,
        "{text}"
    );
    let files: Vec<String> = std::fs::read_dir(&dir)
        .expect("the artefact directory exists")
        .filter_map(|e| e.ok().map(|e| e.file_name().to_string_lossy().to_string()))
        .collect();
    for precision in ["f32", "f64"] {
        for ext in ["csv", "svg"] {
            let f = files
                .iter()
                .find(|f| f.contains(precision) && f.ends_with(ext))
                .unwrap_or_else(|| panic!("no {precision} .{ext} in {files:?}"));
            let body = std::fs::read_to_string(dir.join(f)).expect("readable");
            if ext == "csv" {
                assert!(
                    body.starts_with("cell,observed,expected,difference\n")
                        && body.lines().count() > 10
                );
            } else {
                assert!(body.contains("<svg") && body.contains("observed"));
            }
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Writes a criterion `estimates.json` whose median is `nanoseconds` (the mean differs, so
/// reading the wrong statistic shows).
fn write_estimate(criterion: &std::path::Path, group: &str, id: &str, nanoseconds: f64) {
    let dir = criterion.join(group).join(id).join("new");
    std::fs::create_dir_all(&dir).expect("the fixture directory is created");
    let body = format!(
        "{{\"mean\":{{\"confidence_interval\":{{\"confidence_level\":0.95,\"lower_bound\":1.0,\"upper_bound\":2.0}},\"point_estimate\":{mean},\"standard_error\":0.1}},\
         \"median\":{{\"confidence_interval\":{{\"confidence_level\":0.95,\"lower_bound\":1.0,\"upper_bound\":2.0}},\"point_estimate\":{nanoseconds},\"standard_error\":0.1}},\
         \"median_abs_dev\":{{\"confidence_interval\":{{\"confidence_level\":0.95,\"lower_bound\":1.0,\"upper_bound\":2.0}},\"point_estimate\":3.0,\"standard_error\":0.1}},\
         \"slope\":null,\"std_dev\":{{\"confidence_interval\":{{\"confidence_level\":0.95,\"lower_bound\":1.0,\"upper_bound\":2.0}},\"point_estimate\":4.0,\"standard_error\":0.1}}}}",
        mean = 7.0 * nanoseconds
    );
    std::fs::write(dir.join("estimates.json"), body).expect("the fixture is written");
}

#[test]
fn peers_table_from_fixture_estimates_reports_ratios_and_missing_ones() {
    let root = std::env::temp_dir().join(format!("xtask-peers-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    let criterion = root.join("criterion");
    let out = root.join("out");
    let args = |only: &str| {
        vec![
            "bench".to_string(),
            "--peers".into(),
            "--no-run".into(),
            "--only".into(),
            only.into(),
            "--criterion-dir".into(),
            criterion.to_string_lossy().into(),
            "--out".into(),
            out.to_string_lossy().into(),
        ]
    };
    let run = |only: &str| {
        let a = args(only);
        let a: Vec<&str> = a.iter().map(String::as_str).collect();
        xtask(&a, None)
    };

    // The rng row with its f64 peer missing: the table is written, the exit code is 1.
    write_estimate(&criterion, "pcg32_uniform", "ours_f32", 900.0);
    write_estimate(&criterion, "pcg32_uniform", "rand_pcg_f32", 1000.0);
    write_estimate(&criterion, "pcg32_uniform", "ours_f64", 1100.0);
    let o = run("rng");
    assert_eq!(
        o.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let table = std::fs::read_to_string(out.join("ratios.md")).expect("ratios.md is written");
    let row = table
        .lines()
        .find(|l| l.starts_with("| `Pcg32::uniform`"))
        .unwrap_or_else(|| panic!("no Pcg32 row in\n{table}"));
    assert_eq!(
        row,
        "| `Pcg32::uniform` | `rand_pcg::Pcg32` + `StandardUniform` | 0.90 | **missing** | ≤ 1.05 | missing (f64) |"
    );
    assert!(table.contains("pcg32_uniform/rand_pcg_f64"), "{table}");
    assert!(
        table.contains("Command: `cargo xtask bench --peers --no-run --only rng"),
        "{table}"
    );
    assert!(
        !table.contains("Exponential"),
        "--only rng keeps only its rows:\n{table}"
    );

    // Complete: the f64 ratio is 1.10 (> 1.05, not met), and the speed-up row is peer/ours.
    write_estimate(&criterion, "pcg32_uniform", "rand_pcg_f64", 1000.0);
    write_estimate(&criterion, "parallel", "parallel_all_threads", 500.0);
    write_estimate(&criterion, "parallel", "chunked_one_thread", 950.0);
    let o = run("rng,parallel");
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let table = std::fs::read_to_string(out.join("ratios.md")).expect("ratios.md is written");
    assert!(
        table.contains("| 0.90 | 1.10 | ≤ 1.05 | no (f64) |"),
        "{table}"
    );
    assert!(
        table.contains("| — | 1.90 | ≥ 1.8 (speed-up, higher is better) | yes |"),
        "{table}"
    );
    assert!(!table.contains("missing"), "{table}");

    // A bench that does not exist is a usage error.
    let o = run("nope");
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.starts_with("error: --only: no bench `nope`"), "{err}");
    let _ = std::fs::remove_dir_all(&root);
}

#[test]
fn every_subcommand_has_help_and_unknown_names_get_a_suggestion() {
    for command in ["validate", "sample", "stress", "bench", "generate"] {
        let o = xtask(&[command, "--help"], None);
        assert_eq!(o.status.code(), Some(0), "{command} --help");
        let text = stdout(&o);
        assert!(
            text.starts_with(&format!("usage: cargo xtask {command}")) && text.contains("--help"),
            "{command}: {text}"
        );
    }
    let o = xtask(&["sample", "exponential", "--help"], None);
    assert!(stdout(&o).contains("Parameters of `exponential`: exponential --rate"));
    for (args, hint) in [
        (&["validat"][..], "did you mean `validate`?"),
        (&["stress", "--quik"], "did you mean `--quick`?"),
        (&["stress", "--only", "kernel"], "did you mean `kernels`?"),
        (
            &["validate", "--sample", "1000"],
            "did you mean `--samples`?",
        ),
        (
            &["sample", "exponentail", "--rate", "1"],
            "did you mean `exponential`?",
        ),
        (
            &["sample", "exponential", "--rat", "1"],
            "did you mean `--rate`?",
        ),
        (
            &["sample", "exponential", "--rate", "1", "--presicion", "f32"],
            "did you mean `--precision`?",
        ),
        (&["generate", "sobol"], "did you mean `sobol-directions`?"),
    ] {
        let o = xtask(args, None);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: `{err}`");
        assert!(
            err.starts_with("error: ") && err.contains(hint),
            "{args:?}: `{err}`"
        );
    }
}
