//! `cargo xtask validate`: the statistical validation of every sampler of the catalogue in f32
//! and f64 on the `mc-validate` harness, with the estimators' rows; see [`COMMAND`].

use crate::cli::{self, Command, flag, option};
use std::time::Instant;

/// The command line of `cargo xtask validate`.
pub const COMMAND: Command = Command {
    name: "validate",
    about: "The statistical validation of every sampler in f32 and f64 (KS, χ², index tests, \
second-level tests, mutants that must be rejected) under Holm's correction, with the estimators' \
rows. Exit code 1 on any failed row, with <slug>.csv and <slug>.svg per failure under --out.",
    args: &[],
    options: &[
        flag(
            "quick",
            "KS 2·10⁵, χ² 10⁶, mutant 4·10⁶, second-level 100 × 10⁴ (full: 2·10⁶, 10⁷, 10⁷, 500 × 5·10⁴)",
        ),
        option("seed", "S", "the seed of every case (default 2026)"),
        option("filter", "NAME", "only the rows whose name contains NAME"),
        option("samples", "N", "the KS and χ² sample counts (≥ 100)"),
        option(
            "out",
            "DIR",
            "where failures' CSV and SVG go (default target/validate)",
        ),
        flag(
            "include-broken",
            "add a deliberately broken sampler (for the tests)",
        ),
    ],
    free_options: None,
};

/// The options of a run.
pub struct Options {
    quick: bool,
    seed: u64,
    filter: Option<String>,
    samples: Option<usize>,
    out: std::path::PathBuf,
    include_broken: bool,
}

/// The options from the words after `validate`.
pub fn parse(args: &[String]) -> Result<Options, cli::Stop> {
    let p = COMMAND.parse(args)?;
    Ok(Options {
        quick: p.flag("quick"),
        seed: p.parse("seed", "a u64", |_| true)?.unwrap_or(2026),
        filter: p.value("filter").map(String::from),
        samples: p.parse("samples", "a count ≥ 100", |&n: &usize| n >= 100)?,
        out: p.value("out").map_or_else(
            || std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/validate"),
            Into::into,
        ),
        include_broken: p.flag("include-broken"),
    })
}

/// `cargo xtask validate ARGS`: the exit code.
pub fn main(args: &[String]) -> i32 {
    match parse(args) {
        Ok(o) => run(&o),
        Err(stop) => stop.report(),
    }
}

/// Runs the suite; the exit code.
pub fn run(o: &Options) -> i32 {
    let start = Instant::now();
    let sizes = crate::suite::Sizes::new(o.quick, o.samples);
    let keep = |name: &str| o.filter.as_deref().is_none_or(|f| name.contains(f));
    let mut jobs = Vec::new();
    macro_rules! add {
        ($f:ty) => {{
            let mut cases = crate::catalogue::cases::<$f>(sizes);
            cases.extend(crate::suite::mutants::<$f>(sizes));
            cases.extend(crate::catalogue::mutants::<$f>(sizes));
            if o.include_broken {
                cases.extend(crate::suite::broken::<$f>(sizes));
            }
            cases.retain(|c| keep(&c.name));
            jobs.extend(mc_validate::suite::jobs(cases, o.seed));
        }};
    }
    add!(f32);
    add!(f64);
    let threads = std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1);
    let mut rows = mc_validate::suite::run_jobs(jobs, threads);
    rows.extend(crate::estimators::rows::<f32>(o.quick, o.seed, &keep));
    rows.extend(crate::estimators::rows::<f64>(o.quick, o.seed, &keep));
    if rows.is_empty() {
        eprintln!("error: no case matches the filter (see `cargo xtask validate --help`)");
        return cli::BAD_INPUT;
    }
    mc_validate::suite::decide(&mut rows);
    print!("{}", mc_validate::report::table(&rows));
    let real = rows.iter().filter(|r| !r.mutant).count();
    let failures: Vec<&mc_validate::suite::Row> = rows.iter().filter(|r| r.failed).collect();
    for row in &failures {
        match (
            mc_validate::report::write_csv(row, &o.out),
            mc_validate::plot::write_svg(row, &o.out),
        ) {
            (Ok(c), Ok(s)) => println!("failure artefacts: {} {}", c.display(), s.display()),
            (c, s) => eprintln!(
                "error: could not write the artefacts of a failed row: {:?} {:?}",
                c.err(),
                s.err()
            ),
        }
    }
    println!(
        "{} rows ({} tests under Holm's correction at α = {}: first threshold α/m = {:.2e}, Šidák level {:.2e}; {} mutant rows, rejected below α/m), {} failed, seed {}, {:.1} s",
        rows.len(),
        real,
        mc_validate::suite::ALPHA,
        mc_validate::suite::ALPHA / real.max(1) as f64,
        mc_validate::stats::multi::sidak_level(mc_validate::suite::ALPHA, real),
        rows.len() - real,
        failures.len(),
        o.seed,
        start.elapsed().as_secs_f64()
    );
    if failures.is_empty() {
        cli::SUCCESS
    } else {
        cli::FAILED
    }
}
