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
mod sweep;
mod warps;

use std::process::ExitCode;
use std::time::Instant;

use report::Report;

const USAGE: &str = "usage: cargo xtask stress [--quick] [--only sweep|warps|extreme|estimators|qmc|kernels] [--threads N]";

/// Runs the suite; `args` are the arguments after `stress`.
pub fn run(args: &[String]) -> ExitCode {
    let mut quick = false;
    let mut only: Option<String> = None;
    let mut threads = std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1);
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--quick" => quick = true,
            "--only" => match it.next() {
                Some(v)
                    if ["sweep", "warps", "extreme", "estimators", "qmc", "kernels"]
                        .contains(&v.as_str()) =>
                {
                    only = Some(v.clone())
                }
                _ => {
                    eprintln!("{USAGE}");
                    return ExitCode::from(2);
                }
            },
            "--threads" => match it
                .next()
                .and_then(|v| v.parse::<usize>().ok())
                .filter(|&n| n >= 1)
            {
                Some(n) => threads = n,
                None => {
                    eprintln!("{USAGE}");
                    return ExitCode::from(2);
                }
            },
            _ => {
                eprintln!("{USAGE}");
                return ExitCode::from(2);
            }
        }
    }
    let wanted = |part: &str| only.as_deref().is_none_or(|o| o == part);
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
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}
