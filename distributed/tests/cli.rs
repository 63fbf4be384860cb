//! The command line: every bad input is a typed error with the offending value.

use mc_distributed::cli::{
    Command, DEFAULT_CHUNK_SIZE, DEFAULT_SAMPLES, DEFAULT_SEED, UsageError, parse, parse_count,
};
use mc_distributed::problem::{McProblem, RqmcProblem};

#[test]
fn defaults_and_modes() {
    assert_eq!(
        parse::<[&str; 0], &str>([]),
        Ok(Command::Mc(McProblem {
            samples: DEFAULT_SAMPLES,
            chunk_size: DEFAULT_CHUNK_SIZE,
            seed: DEFAULT_SEED
        }))
    );
    assert_eq!(parse(["--check"]), Ok(Command::Check));
    assert_eq!(parse(["--help"]), Ok(Command::Help));
    assert_eq!(
        parse([
            "--rqmc",
            "--replicates",
            "8",
            "--points=4096",
            "--seed",
            "3"
        ]),
        Ok(Command::Rqmc(RqmcProblem {
            replicates: 8,
            points: 4096,
            seed: 3
        }))
    );
}

#[test]
fn counts() {
    assert_eq!(parse_count("--samples", "1e8"), Ok(100_000_000));
    assert_eq!(parse_count("--samples", "1_000_000"), Ok(1_000_000));
    assert_eq!(
        parse_count("--samples", "18446744073709551615"),
        Ok(u64::MAX)
    );
    for bad in [
        "",
        "-1",
        "1.5",
        "1e20",
        "18446744073709551616",
        "e5",
        "1e",
        "0x10",
        "ten",
    ] {
        assert_eq!(
            parse_count("--samples", bad),
            Err(UsageError::InvalidNumber {
                option: "--samples",
                value: bad.to_owned()
            }),
            "{bad}"
        );
    }
}

#[test]
fn bad_command_lines() {
    let cases: [(&[&str], UsageError); 8] = [
        (
            &["--bogus"],
            UsageError::UnknownArgument {
                argument: "--bogus".into(),
            },
        ),
        (
            &["--samples"],
            UsageError::MissingValue {
                option: "--samples",
            },
        ),
        (
            &["--chunk-size", "0"],
            UsageError::Zero {
                option: "--chunk-size",
            },
        ),
        (
            &["--samples", "1", "--samples", "2"],
            UsageError::Repeated {
                option: "--samples",
            },
        ),
        (
            &["--rqmc", "--points", "4294967297"],
            UsageError::TooManyPoints {
                points: 4_294_967_297,
            },
        ),
        (
            &["--replicates", "4"],
            UsageError::NotForMode {
                option: "--replicates",
                mode: "plain MC",
            },
        ),
        (
            &["--rqmc", "--chunk-size", "4"],
            UsageError::NotForMode {
                option: "--chunk-size",
                mode: "--rqmc",
            },
        ),
        (
            &["--check", "--seed", "4"],
            UsageError::NotForMode {
                option: "--seed",
                mode: "--check",
            },
        ),
    ];
    for (arguments, expected) in cases {
        assert_eq!(
            parse(arguments.iter().copied()),
            Err(expected.clone()),
            "{arguments:?}"
        );
        assert!(!expected.to_string().is_empty());
    }
    assert!(
        UsageError::Zero {
            option: "--chunk-size"
        }
        .to_string()
        .contains("at least 1")
    );
}
