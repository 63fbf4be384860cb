//! `cargo xtask stress [--quick]`: the numerical-stability stress suite.
//!
//! - **1D sweeps** ([`sweep`]): every continuous 1D sampler of mc-inversion, in f32, over all
//!   1,065,353,216 f32 values in `[0, 1)` (sampled in `--quick`), on every core.
//! - **2D warps** ([`warps`]): every warp of mc-hemisphere and mc-inversion's 2D table on a
//!   4096² grid plus the square's boundary lines at full f32 resolution near 0 and 1.
//! - **Extreme parameters** ([`extreme`]): rates, tables, apertures and exponents at the ends
//!   of what the constructors accept; every rejection must be a typed error, never a panic.
//! - **Estimators** ([`estimators`]): offsets of 10¹², 10⁹ samples in one accumulator,
//!   injected NaN/∞, a merge tree of 10⁴ accumulators.
//! - **Radical inverse** ([`qmc`]): mc-qmc's Halton bases at indices near `u64::MAX`.
//! - **Math kernels** ([`kernels`]): mc-core's `ln_1p`, `ln`, `exp`, `exp_m1` and
//!   `sin_cos_turns` against a double-double reference ([`reference`](mod@reference)),
//!   exhaustively over their f32 domains (sampled in `--quick`) and on 1.2·10⁸ f64 inputs per
//!   kernel plus every edge.
//!
//! It prints a Markdown table of every check's worst case and exits non-zero on any violation.

mod estimators;
mod extreme;
mod kernels;
mod qmc;
mod reference;
mod report;
pub(crate) mod sweep;
mod warps;

use std::time::Instant;

use crate::cli::{self, Command, choice, flag, option};

use report::Report;

/// The parts, in the order they run.
const PARTS: &[&str] = &["sweep", "warps", "extreme", "estimators", "qmc", "kernels"];

/// The command line of `cargo xtask stress`.
pub const COMMAND: Command = Command {
    name: "stress",
    about: "The numerical-stability stress suite: exhaustive f32 sweeps of the 1D samplers, \
the 2D warps on a grid and the square's edges, extreme parameters, estimators, the radical \
inverse near u64::MAX, the math kernels against a double-double reference. Prints a Markdown \
table of every check's worst case; exit code 1 on any violation.",
    args: &[],
    options: &[
        flag(
            "quick",
            "sampled sweeps instead of exhaustive ones (minutes, not hours)",
        ),
        choice("only", "PART", PARTS, "run one part"),
        option(
            "threads",
            "N",
            "threads of the parallel parts (≥ 1; default: every core)",
        ),
    ],
    free_options: None,
};

/// `cargo xtask stress ARGS`: the exit code.
pub fn main(args: &[String]) -> i32 {
    let parsed = COMMAND.parse(args).and_then(|p| {
        let threads = p.parse("threads", "a thread count ≥ 1", |&n: &usize| n >= 1)?;
        Ok((p.flag("quick"), p.value("only").map(String::from), threads))
    });
    match parsed {
        Ok((quick, only, threads)) => run(
            quick,
            only.as_deref(),
            threads.unwrap_or_else(|| {
                std::thread::available_parallelism()
                    .map(|n| n.get())
                    .unwrap_or(1)
            }),
        ),
        Err(stop) => stop.report(),
    }
}

/// Runs the suite (every part, or `only` one); the exit code.
pub fn run(quick: bool, only: Option<&str>, threads: usize) -> i32 {
    let wanted = |part: &str| only.is_none_or(|o| o == part);
    let start = Instant::now();
    let mut report = Report::default();
    let mut timings = Vec::new();
    let mut part = |name: &'static str, report: &mut Report, f: &dyn Fn(&mut Report)| {
        if wanted(name) {
            let t = Instant::now();
            f(report);
            let seconds = t.elapsed().as_secs_f64();
            eprintln!("stress: {name} done in {seconds:.1} s");
            timings.push((name, seconds));
        }
    };
    let plan = if quick {
        sweep::Plan::quick()
    } else {
        sweep::Plan::full()
    };
    part("sweep", &mut report, &|r| sweep::run(&plan, threads, r));
    part("warps", &mut report, &|r| warps::run(quick, threads, r));
    part("extreme", &mut report, &|r| extreme::run(quick, r));
    part("estimators", &mut report, &|r| {
        estimators::run(quick, threads, r)
    });
    part("qmc", &mut report, &|r| qmc::run(quick, r));
    part("kernels", &mut report, &|r| kernels::run(quick, threads, r));
    print!("{}", report.markdown());
    let failed = report.failed_rows();
    let timing: Vec<String> = timings
        .iter()
        .map(|(n, s)| format!("{n} {s:.1} s"))
        .collect();
    println!(
        "\nstress{}: {} checks, {} failed, {} thread(s), {:.1} s ({})",
        if quick { " --quick" } else { "" },
        report.rows().len(),
        failed,
        threads,
        start.elapsed().as_secs_f64(),
        timing.join(", ")
    );
    if failed == 0 {
        cli::SUCCESS
    } else {
        cli::FAILED
    }
}
