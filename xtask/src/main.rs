//! `cargo xtask`: project tasks. Every subcommand's command line goes through [`cli`] (`--help`
//! per subcommand, "did you mean", exit code 0 success, 1 a failed check, 2 bad input).
//!
//! - `cargo xtask validate [--quick] [--seed S] [--filter NAME] [--samples N]`: the statistical
//!   validation of every sampler in f32 and f64 (see [`validate`]; the harness is the
//!   `mc-validate` crate, the samplers are listed once in [`catalogue`]). Exit code 1 on any failed row, with
//!   `<slug>.csv` and `<slug>.svg` per failure under `target/validate/` (or `--out DIR`);
//!   `--include-broken` adds a deliberately broken sampler, for the tests.
//!   Sample counts (`--quick` / full): KS 2·10⁵ / 2·10⁶; χ² 10⁶ / 10⁷; the 1/1.01 cosine
//!   mutant 4·10⁶ / 10⁷; second-level 100 seeds × 10⁴ / 500 × 5·10⁴; randomized QMC 2·10⁴ /
//!   2·10⁵ seeds. `--samples N` overrides the KS and χ² counts.
//! - `cargo xtask generate sobol-directions`: regenerates `crates/mc-qmc/src/joe_kuo.rs` from
//!   the Joe–Kuo data file (see [`generate`]).
//! - `cargo xtask sample <SAMPLER> ...`: samples for outside tools (see [`sample`]).
//! - `cargo xtask stress ...`: exhaustive and edge sweeps (see [`stress`]).
//! - `cargo xtask bench [--quick] [--smoke] ...`: run time against error (see [`mod@bench`]).
//! - `cargo xtask bench --peers [--quick] [--only BENCH,...] [--no-run]`: runs every criterion
//!   bench of `montecarlo-benches` side by side with its peers (fat-LTO `[profile.bench]`,
//!   baseline target) and writes `target/bench/ratios.md`: one row per pair, ours/peer in f32
//!   and f64 from criterion's median time per iteration, the target and whether it is met.
//!   `--quick` passes `--warm-up-time 1 --measurement-time 2`. Exit code 1 if any estimate is
//!   missing (the table says which).

mod bench;
mod catalogue;
mod cli;
mod estimators;
mod generate;
mod registry;
mod sample;
mod stress;
mod suite;
mod validate;

use cli::Stop;

/// The subcommands, with what `cargo xtask --help` says of each.
const COMMANDS: &[(&str, &str)] = &[
    (
        "validate",
        "statistical validation of every sampler (see `validate --help`)",
    ),
    ("sample", "samples of any sampler for outside tools"),
    (
        "stress",
        "exhaustive and edge sweeps of numerical stability",
    ),
    (
        "bench",
        "run time against error; `bench --peers`: the ratio table against the peers",
    ),
    (
        "generate",
        "regenerate generated sources (the Sobol direction numbers)",
    ),
];

/// `cargo xtask --help`.
fn help() -> String {
    let mut text = String::from("usage: cargo xtask <COMMAND> [OPTIONS]\n\nCommands:\n");
    for (name, about) in COMMANDS {
        text.push_str(&format!("  {name:<10} {about}\n"));
    }
    text.push_str("\n`cargo xtask <COMMAND> --help` lists a command's options.\n");
    text
}

/// The exit code of `cargo xtask ARGS`.
fn run(args: &[String]) -> i32 {
    let Some(first) = args.first() else {
        eprint!("{}", help());
        return cli::BAD_INPUT;
    };
    let rest = &args[1..];
    match first.as_str() {
        "validate" => validate::main(rest),
        "sample" => sample::main(rest),
        "stress" => stress::main(rest),
        "bench" => bench::main(rest),
        "generate" => generate::main(rest),
        "--help" | "-h" | "help" => match rest.first() {
            Some(command) if command != "--help" => {
                let mut again = vec![command.clone(), "--help".into()];
                again.extend(rest[1..].iter().cloned());
                run(&again)
            }
            _ => Stop::Help(help()).report(),
        },
        other => Stop::Bad(format!(
            "unknown subcommand `{other}`{} (see `cargo xtask --help`)",
            cli::suggestion(other, COMMANDS.iter().map(|(n, _)| *n))
        ))
        .report(),
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    std::process::exit(run(&args));
}

#[cfg(test)]
mod tests {
    use super::*;
    use cli::Command;

    /// Every subcommand's command line, as `--help` shows it.
    fn commands() -> [&'static Command; 6] {
        [
            &validate::COMMAND,
            &sample::COMMAND,
            &stress::COMMAND,
            &bench::COMMAND,
            &bench::PEERS_COMMAND,
            &generate::COMMAND,
        ]
    }

    fn words(line: &str) -> Vec<String> {
        line.split_whitespace().map(String::from).collect()
    }

    #[test]
    fn every_subcommand_is_listed_and_its_help_names_every_option_and_argument() {
        for command in commands() {
            let first = command.name.split(' ').next().unwrap_or_default();
            assert!(
                COMMANDS.iter().any(|(n, _)| *n == first),
                "{}",
                command.name
            );
            let Err(Stop::Help(text)) = command.parse(&words("--help")) else {
                panic!("{}: --help", command.name);
            };
            assert!(text.starts_with(&format!("usage: cargo xtask {}", command.name)));
            for o in command.options {
                assert!(
                    text.contains(&format!("--{}", o.name)),
                    "{}: --{}",
                    command.name,
                    o.name
                );
                for c in o.choices {
                    assert!(text.contains(c), "{}: --{} {c}", command.name, o.name);
                }
            }
            for a in command.args {
                assert!(
                    text.contains(&format!("<{}>", a.name)),
                    "{}: {}",
                    command.name,
                    a.name
                );
            }
        }
        assert!(help().contains("validate") && help().contains("generate"));
    }

    #[test]
    fn unknown_options_of_every_subcommand_are_bad_input_with_a_suggestion() {
        for (command, typo, meant) in [
            (&validate::COMMAND, "--quik", "--quick"),
            (&validate::COMMAND, "--seeds", "--seed"),
            (&stress::COMMAND, "--thread", "--threads"),
            (&bench::COMMAND, "--replicate", "--replicates"),
            (&bench::PEERS_COMMAND, "--no-runs", "--no-run"),
            (&generate::COMMAND, "--quick", ""),
        ] {
            let Err(stop) = command.parse(&words(&format!("{typo} 1"))) else {
                panic!("{}: {typo} is not an option", command.name);
            };
            assert_eq!(stop.exit_code(), cli::BAD_INPUT);
            let Stop::Bad(message) = stop else { panic!() };
            assert!(
                message.contains(&format!("unknown option `{typo}`")),
                "{message}"
            );
            if !meant.is_empty() {
                assert!(
                    message.contains(&format!("did you mean `{meant}`?")),
                    "{message}"
                );
            }
        }
        let Err(Stop::Bad(m)) = stress::COMMAND.parse(&words("--only sweeps")) else {
            panic!()
        };
        assert!(m.contains("did you mean `sweep`?"), "{m}");
    }

    #[test]
    fn unknown_subcommands_and_bad_values_exit_2() {
        assert_eq!(run(&words("validat")), cli::BAD_INPUT);
        assert_eq!(run(&[]), cli::BAD_INPUT);
        assert_eq!(run(&words("validate --samples 10")), cli::BAD_INPUT);
        assert_eq!(run(&words("validate --seed x")), cli::BAD_INPUT);
        assert_eq!(run(&words("stress --threads 0")), cli::BAD_INPUT);
        assert_eq!(run(&words("stress --only nothing")), cli::BAD_INPUT);
        assert_eq!(run(&words("bench --max-log2")), cli::BAD_INPUT);
        assert_eq!(run(&words("bench --peers --bogus")), cli::BAD_INPUT);
        assert_eq!(run(&words("bench --replicates 1")), cli::BAD_INPUT);
        assert_eq!(run(&words("bench --peers --only nope")), cli::BAD_INPUT);
        assert_eq!(run(&words("generate sobol")), cli::BAD_INPUT);
        assert_eq!(run(&words("sample --list extra")), cli::BAD_INPUT);
        assert_eq!(run(&words("help stress")), cli::SUCCESS);
        assert_eq!(run(&words("stress --help")), cli::SUCCESS);
    }
}
