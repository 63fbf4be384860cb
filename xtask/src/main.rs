//! `cargo xtask`: project tasks.
//!
//! - `cargo xtask validate [--quick] [--seed S] [--filter NAME] [--samples N]`: the statistical
//!   validation of every sampler in f32 and f64 (the harness is the `mc-validate` crate, the
//!   samplers are listed once in [`catalogue`]). Exit code 1 on any failed row, with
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
mod estimators;
mod generate;
mod registry;
mod sample;
mod stress;
mod suite;

use std::time::Instant;

const USAGE: &str = "usage: cargo xtask validate [--quick] [--seed S] [--filter NAME] [--samples N] [--out DIR]\n       cargo xtask sample <SAMPLER> [--PARAM VALUE]... [--precision f32|f64] [--n N] [--seed S] [--u-from-stdin] [--pdf]\n       cargo xtask sample --list\n       cargo xtask stress [--quick] [--only sweep|warps|extreme|estimators|qmc|kernels] [--threads N]\n       cargo xtask bench [--quick] [--smoke] [--replicates R] [--max-log2 K] [--seed S] [--budget SECONDS] [--out DIR]\n       cargo xtask bench --peers [--quick] [--only BENCH[,BENCH...]] [--no-run] [--criterion-dir DIR] [--out DIR]\n       cargo xtask generate sobol-directions";

struct ValidateOptions {
    quick: bool,
    seed: u64,
    filter: Option<String>,
    samples: Option<usize>,
    out: std::path::PathBuf,
    include_broken: bool,
}

fn parse_validate(args: &[String]) -> Result<ValidateOptions, String> {
    let mut o = ValidateOptions {
        quick: false,
        seed: 2026,
        filter: None,
        samples: None,
        out: std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/validate"),
        include_broken: false,
    };
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = |name: &str| {
            it.next()
                .cloned()
                .ok_or_else(|| format!("{name} needs a value"))
        };
        match a.as_str() {
            "--quick" => o.quick = true,
            "--include-broken" => o.include_broken = true,
            "--seed" => {
                let v = value("--seed")?;
                o.seed = v
                    .parse()
                    .map_err(|_| format!("--seed: `{v}` is not a u64"))?;
            }
            "--filter" => o.filter = Some(value("--filter")?),
            "--samples" => {
                let v = value("--samples")?;
                o.samples = Some(
                    v.parse()
                        .ok()
                        .filter(|&n| n >= 100)
                        .ok_or_else(|| format!("--samples: `{v}` is not a count ≥ 100"))?,
                );
            }
            "--out" => o.out = value("--out")?.into(),
            other => return Err(format!("unknown option `{other}`")),
        }
    }
    Ok(o)
}

fn run_validate(o: &ValidateOptions) -> i32 {
    let start = Instant::now();
    let sizes = suite::Sizes::new(o.quick, o.samples);
    let keep = |name: &str| o.filter.as_deref().is_none_or(|f| name.contains(f));
    let mut jobs = Vec::new();
    macro_rules! add {
        ($f:ty) => {{
            let mut cases = catalogue::cases::<$f>(sizes);
            cases.extend(suite::mutants::<$f>(sizes));
            cases.extend(catalogue::mutants::<$f>(sizes));
            if o.include_broken {
                cases.extend(suite::broken::<$f>(sizes));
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
    rows.extend(estimators::rows::<f32>(o.quick, o.seed, &keep));
    rows.extend(estimators::rows::<f64>(o.quick, o.seed, &keep));
    if rows.is_empty() {
        eprintln!("error: no case matches the filter");
        return 2;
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
    if failures.is_empty() { 0 } else { 1 }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let code = match args.first().map(String::as_str) {
        Some("validate") => match parse_validate(&args[1..]) {
            Ok(o) => run_validate(&o),
            Err(e) => {
                eprintln!("error: {e}");
                2
            }
        },
        Some("sample") => sample::main(&args[1..]),
        Some("stress") => i32::from(stress::run(&args[1..]) != std::process::ExitCode::SUCCESS),
        Some("bench") => bench::main(&args[1..]),
        Some("generate") => generate::main(&args[1..]),
        _ => {
            eprintln!("{USAGE}");
            2
        }
    };
    std::process::exit(code);
}
