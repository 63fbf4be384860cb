//! `cargo xtask bench [--quick] [--smoke]`: run time against error.
//!
//! For every configuration (plain MC on PCG32, stratified, Latin hypercube, RQMC with
//! Owen-scrambled Sobol and Halton, importance sampling, the direct-lighting strategies) on
//! every problem (the Genz families at d = 2, 5, 10, a 2D disk indicator, the hemisphere
//! scenes of `../shared/REFERENCE.md`), the RMSE over R independent replicates at
//! N = 2⁴ … 2²⁰ and the wall time per estimate; then the log–log slope, the time to reach 10⁻³
//! relative RMSE, the efficiency 1/(MSE·time), and an adaptive RQMC run with a t-interval over
//! scrambles, with its calls against the oracle fixed sample size. Writes
//! `target/bench/report.md` and two SVG plots per problem.
//!
//! Options: `--quick` (N ≤ 2¹⁴), `--smoke` (N ≤ 2⁶, R = 4: exercises every path in seconds,
//! its figures mean nothing), `--replicates R`, `--max-log2 K`, `--seed S`, `--out DIR`.
//! A configuration stops growing N once its next level's R estimates would take more than
//! `--budget` seconds (default 60, 1 with `--quick`): the slow ones (Owen-scrambled Halton) end at a smaller N, and the
//! report says where each series ends.
//!
//! `cargo xtask bench --peers [--quick] [--only BENCH,...]` is a different task: it runs the
//! criterion benches side by side with the ecosystem peers and writes the ratio table
//! `target/bench/ratios.md` (see [`peers`]).
//!
//! (Over 600 lines: the bench study's configurations, oracle and report share one run loop.)

mod peers;
mod plots;
mod problems;
mod report;
mod study;

use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::Instant;

use crate::cli::{self, Command, Parsed, Stop, flag, option};

use montecarlo::estimate::{
    Accumulator, Estimator, StoppingRule, replicated, run_replicated_until, run_until,
};

use problems::{Family, Genz, Scene};
use report::{ProblemReport, slope, time_to_target};
use study::{Problem, replicate_seed};

/// The study's options.
pub struct Options {
    smoke: bool,
    quick: bool,
    replicates: u64,
    max_log2: u32,
    seed: u64,
    out: PathBuf,
    budget_seconds: f64,
}

/// The command line of `cargo xtask bench`.
pub const COMMAND: Command = Command {
    name: "bench",
    about: "Run time against error of every configuration on every problem: RMSE over R \
replicates at N = 2⁴ … 2^K, wall time, slopes, efficiency; writes target/bench/report.md and \
the plots. `--peers` runs the criterion benches against their peers instead (see `bench --peers --help`).",
    args: &[],
    options: &[
        flag("quick", "N ≤ 2¹⁴ and a 1 s budget per level"),
        flag(
            "smoke",
            "N ≤ 2⁶, R = 4: every path in seconds, figures meaningless",
        ),
        option(
            "replicates",
            "R",
            "independent replicates (≥ 2; default 30, 4 with --smoke)",
        ),
        option(
            "max-log2",
            "K",
            "the largest N is 2^K (4..=24; default 20, 14 with --quick, 6 with --smoke)",
        ),
        option("seed", "S", "the seed (default 2026)"),
        option(
            "budget",
            "SECONDS",
            "stop growing N once a level would take longer (> 0; default 60, 1 with --quick, 0.5 with --smoke)",
        ),
        option("out", "DIR", "where the report goes (default target/bench)"),
        flag(
            "peers",
            "the ratio table against the peers instead (see `bench --peers --help`)",
        ),
    ],
    free_options: None,
};

pub use peers::COMMAND as PEERS_COMMAND;

/// The study's options from its parsed command line (`--peers` is [`main`]'s to route).
fn options(p: &Parsed) -> Result<Options, Stop> {
    let smoke = p.flag("smoke");
    let quick = p.flag("quick");
    let replicates = p.parse("replicates", "a count ≥ 2", |&r: &u64| r >= 2)?;
    let max_log2 = p.parse("max-log2", "in 4..=24", |k: &u32| (4..=24).contains(k))?;
    let budget = p.parse("budget", "a positive number of seconds", |&b: &f64| b > 0.0)?;
    let default_log2 = if smoke {
        6
    } else if quick {
        14
    } else {
        20
    };
    Ok(Options {
        smoke,
        quick,
        replicates: replicates.unwrap_or(if smoke { 4 } else { 30 }),
        max_log2: max_log2.unwrap_or(default_log2),
        seed: p.parse("seed", "a u64", |_| true)?.unwrap_or(2026),
        out: p.value("out").map_or_else(
            || PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/bench"),
            PathBuf::from,
        ),
        budget_seconds: budget.unwrap_or(if smoke {
            0.5
        } else if quick {
            1.0
        } else {
            60.0
        }),
    })
}

/// The problems of the study, in report order.
fn problems() -> Vec<Problem> {
    let mut problems = Vec::new();
    for d in [2, 5, 10] {
        for family in Family::ALL {
            problems.push(Problem::Genz(Genz::new(family, d)));
        }
    }
    problems.push(Problem::Disk);
    problems.push(Problem::Scene(Scene::UniformEnvironment));
    problems.push(Problem::Scene(Scene::SphereLight30));
    problems
}

fn slug(name: &str) -> String {
    let mut s = String::new();
    for c in name.chars() {
        if c.is_ascii_alphanumeric() {
            s.push(c.to_ascii_lowercase());
        } else if !s.ends_with('_') {
            s.push('_');
        }
    }
    s.trim_matches('_').to_string()
}

/// An estimator wrapper that counts the points it consumes.
struct Counting<E> {
    inner: E,
    points: u64,
}

impl<E: Estimator<f64>> Estimator<f64> for Counting<E> {
    fn accumulate<S: mc_core::UniformSource<f64> + ?Sized>(
        &mut self,
        source: &mut S,
        first_index: u64,
        count: u64,
        into: &mut Accumulator,
    ) {
        self.points += count;
        self.inner.accumulate(source, first_index, count, into);
    }
}

/// The adaptive runs of the time target, over `runs` independent seeds.
struct AdaptiveRow {
    problem: String,
    method: String,
    runs: usize,
    median_seconds: f64,
    p90_seconds: f64,
    median_points: u64,
    converged: usize,
    covered: usize,
    median_relative_error: f64,
    max_relative_error: f64,
    /// Mean integrand calls per run (pilot and final, over every replicate).
    mean_calls: f64,
    /// The oracle: the smallest fixed sample size that meets the tolerance in 95% of runs
    /// (see [`oracle_calls`]); `None` if it lies beyond the budget.
    oracle_calls: Option<f64>,
}

impl AdaptiveRow {
    /// Mean calls over the oracle's, as text ("—" without an oracle).
    fn calls_over_oracle(&self) -> String {
        self.oracle_calls.map_or("—".into(), |oracle| {
            format!("{:.2}×", self.mean_calls / oracle)
        })
    }

    /// The oracle's calls, as text.
    fn oracle_text(&self) -> String {
        self.oracle_calls
            .map_or("beyond the budget".into(), |oracle| format!("{oracle:.0}"))
    }
}

/// Relative tolerance of the adaptive runs.
const ADAPTIVE_TOLERANCE: f64 = 1e-3;

/// The smallest fixed sample size that meets the relative tolerance in 95% of runs: the size
/// n with 1.96·RMSE(n) ≤ tolerance·|I| (the normal approximation of "|error| ≤ tolerance in
/// 95% of runs"), in integrand calls. RQMC (`replicates` > 0): `replicates` Owen-scrambled
/// Sobol replicates of m = 16, 32, 64, … points (powers of 2, as the run uses), the RMSE over
/// `runs` (at least 8) independent fixed-size estimates with fresh scrambles. Plain MC: n =
/// (1.96·σ/(tolerance·|I|))², σ from 2¹⁶ PCG32 terms. `None` beyond `budget` calls.
fn oracle_calls(
    genz: &Genz,
    replicates: u64,
    runs: usize,
    budget: u64,
    seed: u64,
) -> Result<Option<f64>, String> {
    let exact = genz.exact();
    let target = ADAPTIVE_TOLERANCE * exact.abs() / 1.959_963_984_540_054;
    if replicates == 0 {
        let mut estimator = study::genz_box::<5>(genz);
        let estimate =
            estimator.estimate(&mut mc_rng::Pcg32::from_seed_and_index(seed, 0), 1 << 16);
        let sigma = (estimate.variance_of_mean * estimate.samples as f64).sqrt();
        let n = (sigma / target).powi(2).ceil();
        return Ok((n <= budget as f64).then_some(n));
    }
    let runs = runs.max(8);
    let mut points = 16u64;
    while points * replicates <= budget {
        let mut squared = 0.0;
        for run in 0..runs {
            let mut estimator = study::genz_box::<5>(genz);
            let estimate = replicated(
                &mut estimator,
                |r| study::sobol_source(replicate_seed(seed, 5000 + run, points as usize, r)),
                replicates,
                points,
            )
            .map_err(|e| e.to_string())?;
            squared += (estimate.value - exact).powi(2);
        }
        if (squared / runs as f64).sqrt() <= target {
            return Ok(Some((points * replicates) as f64));
        }
        points *= 2;
    }
    Ok(None)
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn quantile(v: &mut [f64], q: f64) -> f64 {
    v.sort_by(f64::total_cmp);
    v[((v.len() - 1) as f64 * q).round() as usize]
}

/// RQMC (Owen Sobol, `replicates` scrambles, 95% t-interval, relative half-width ≤ 10⁻³,
/// first batch 16 points per scramble, doubling) and, for contrast, plain MC on PCG32 with the
/// same rule, on a d = 5 Genz problem.
fn adaptive(
    genz: &Genz,
    replicates: u64,
    runs: usize,
    budget: u64,
    seed: u64,
    plain: bool,
) -> Result<AdaptiveRow, String> {
    let exact = genz.exact();
    let mut rule = StoppingRule::new(0.0, ADAPTIVE_TOLERANCE).map_err(|e| e.to_string())?;
    rule.max_samples = budget;
    rule.batch_size = if plain { 4096 } else { 16 };
    let (mut times, mut points, mut errors) = (Vec::new(), Vec::new(), Vec::new());
    let (mut converged, mut covered, mut calls) = (0, 0, 0u64);
    for run in 0..runs {
        let mut estimator = Counting {
            inner: study::genz_box::<5>(genz),
            points: 0,
        };
        let start = Instant::now();
        let result = if plain {
            let mut source = mc_rng::Pcg32::from_seed_and_index(seed, run as u64);
            run_until(&mut estimator, &mut source, &rule)
        } else {
            run_replicated_until(
                &mut estimator,
                |r| study::sobol_source(replicate_seed(seed, 1000 + run, 0, r)),
                replicates,
                &rule,
            )
        }
        .map_err(|e| e.to_string())?;
        times.push(start.elapsed().as_secs_f64());
        points.push(estimator.points as f64);
        let error = (result.estimate.value - exact).abs();
        errors.push(error / exact.abs());
        converged += usize::from(result.converged);
        covered += usize::from(error <= result.half_width);
        calls += result.calls;
    }
    let oracle = oracle_calls(
        genz,
        if plain { 0 } else { replicates },
        runs,
        budget,
        seed ^ 0x0dac1e,
    )?;
    Ok(AdaptiveRow {
        problem: format!("Genz {} d=5", genz.family.name()),
        method: if plain {
            "plain MC (PCG32), normal interval".into()
        } else {
            format!("RQMC Owen Sobol, R = {replicates} scrambles, t-interval")
        },
        runs,
        median_seconds: median(&mut times.clone()),
        p90_seconds: quantile(&mut times, 0.9),
        median_points: median(&mut points) as u64,
        converged,
        covered,
        median_relative_error: median(&mut errors.clone()),
        max_relative_error: errors.iter().copied().fold(0.0, f64::max),
        mean_calls: calls as f64 / runs as f64,
        oracle_calls: oracle,
    })
}

/// `cargo xtask bench ARGS`: the ratio table with `--peers` (the other words parsed by
/// [`PEERS_COMMAND`]), else the study (parsed by [`COMMAND`]); the exit code (2 on bad input).
pub fn main(args: &[String]) -> i32 {
    let result = if args.iter().any(|a| a == "--peers") {
        let rest: Vec<String> = args.iter().filter(|a| *a != "--peers").cloned().collect();
        PEERS_COMMAND
            .parse(&rest)
            .and_then(|p| peers::options(&p))
            .map(|o| peers::run(&o, &rest))
    } else {
        COMMAND
            .parse(args)
            .and_then(|p| options(&p))
            .map(|o| run(&o))
    };
    result.unwrap_or_else(|stop| stop.report())
}

/// Runs the study; see the module docs. The exit code: 0, or 1 if it could not finish.
pub fn run(options: &Options) -> i32 {
    match study_and_report(options) {
        Ok(path) => {
            println!("report: {}", path.display());
            cli::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e}");
            cli::FAILED
        }
    }
}

fn study_and_report(o: &Options) -> Result<PathBuf, String> {
    let start = Instant::now();
    std::fs::create_dir_all(&o.out).map_err(|e| format!("{}: {e}", o.out.display()))?;
    let sizes: Vec<u64> = (4..=o.max_log2).map(|k| 1u64 << k).collect();
    let mut reports = Vec::new();
    for (p, problem) in problems().iter().enumerate() {
        let prepared = study::prepare(problem)?;
        let mut series = Vec::new();
        let problem_start = Instant::now();
        for (c, config) in problem.configs().iter().enumerate() {
            series.push(study::measure(
                problem,
                p,
                &prepared,
                c,
                config,
                &sizes,
                o.replicates,
                o.seed,
                o.budget_seconds,
            )?);
        }
        let name = problem.name();
        eprintln!("{name}: {:.1} s", problem_start.elapsed().as_secs_f64());
        reports.push(ProblemReport {
            slug: slug(&name),
            name,
            exact: problem.exact(),
            smooth_low_dimensional: matches!(problem, Problem::Genz(g) if g.family.is_smooth() && g.dimensions() <= 5),
            series,
        });
    }
    let study_seconds = start.elapsed().as_secs_f64();

    // The time target: adaptive RQMC with a t-interval over scrambles at d = 5.
    let (runs, budget) = if o.smoke {
        (1, 1 << 12)
    } else if o.quick {
        (21, 1 << 22)
    } else {
        (101, 1 << 24)
    };
    let mut adaptive_rows = Vec::new();
    for family in [
        Family::Gaussian,
        Family::Continuous,
        Family::Oscillatory,
        Family::ProductPeak,
    ] {
        let genz = Genz::new(family, 5);
        for replicates in [4, 8, 16] {
            adaptive_rows.push(adaptive(
                &genz,
                replicates,
                runs,
                budget,
                o.seed ^ 0xada,
                false,
            )?);
        }
        if matches!(family, Family::Gaussian | Family::Continuous) {
            adaptive_rows.push(adaptive(
                &genz,
                0,
                runs.min(5),
                budget,
                o.seed ^ 0x91a1,
                true,
            )?);
        }
    }

    let mut plot_errors = Vec::new();
    for r in &reports {
        if let Err(e) = plots::write(r, &o.out) {
            plot_errors.push(e);
        }
    }
    let markdown = render(
        o,
        &reports,
        &adaptive_rows,
        study_seconds,
        start.elapsed().as_secs_f64(),
        &plot_errors,
    );
    let csv_path = o.out.join("levels.csv");
    std::fs::write(&csv_path, report::csv(&reports))
        .map_err(|e| format!("{}: {e}", csv_path.display()))?;
    let path = o.out.join("report.md");
    std::fs::write(&path, &markdown).map_err(|e| format!("{}: {e}", path.display()))?;
    print!("{}", summary(&reports, &adaptive_rows));
    Ok(path)
}

/// The three targets of the issue, as text.
fn summary(reports: &[ProblemReport], adaptive_rows: &[AdaptiveRow]) -> String {
    let mut out = String::new();
    let plain: Vec<(String, f64)> = reports
        .iter()
        .flat_map(|r| {
            r.series
                .iter()
                .filter(|s| s.config.is_plain())
                .filter_map(move |s| {
                    slope(&s.levels).map(|v| (format!("{} / {}", r.name, s.config.name), v))
                })
        })
        .collect();
    let within = plain
        .iter()
        .filter(|(_, v)| (v + 0.5).abs() <= 0.05)
        .count();
    let (lo, hi) = plain.iter().fold((f64::MAX, f64::MIN), |(a, b), (_, v)| {
        (a.min(*v), b.max(*v))
    });
    if plain.is_empty() {
        let _ = writeln!(
            out,
            "- Plain MC slope: no fit (fewer than 3 levels with N ≥ {}).",
            report::FIT_FROM_N
        );
    } else {
        let _ = writeln!(
            out,
            "- Plain MC slope: {within}/{} within −0.50 ± 0.05 (range {lo:+.3} … {hi:+.3}).",
            plain.len()
        );
    }
    for (name, v) in plain.iter().filter(|(_, v)| (v + 0.5).abs() > 0.05) {
        let _ = writeln!(out, "  - outside: {name}: {v:+.3}");
    }
    let sobol: Vec<(String, Option<f64>, Option<f64>)> = reports
        .iter()
        .filter(|r| r.smooth_low_dimensional)
        .flat_map(|r| {
            r.series
                .iter()
                .filter(|s| s.config.is_owen_sobol())
                .map(move |s| {
                    (
                        r.name.clone(),
                        slope(&s.levels),
                        report::slope_from(&s.levels, 1024),
                    )
                })
        })
        .collect();
    let met = sobol
        .iter()
        .filter(|(_, v, _)| v.is_some_and(|v| v <= -1.3))
        .count();
    let _ = writeln!(
        out,
        "- Owen Sobol slope ≤ −1.3 on smooth Genz at d ≤ 5: {met}/{}:",
        sobol.len()
    );
    for (name, v, tail) in &sobol {
        let _ = writeln!(
            out,
            "  - {name}: {} (fit over N ≥ 1024: {})",
            v.map_or("—".into(), |v| format!("{v:+.3}")),
            tail.map_or("—".into(), |v| format!("{v:+.3}"))
        );
    }
    let _ = writeln!(
        out,
        "- Adaptive runs to a 95% half-width ≤ 10⁻³·|mean| (target ≤ 0.5 ms for RQMC on Gaussian and continuous d=5):"
    );
    for a in adaptive_rows {
        let _ = writeln!(
            out,
            "  - {} / {}: median {} (p90 {}), median {} points, calls {} the oracle's {}, converged {}/{}, truth inside the interval {}/{}, median |error|/I {:.2e}, max {:.2e}",
            a.problem,
            a.method,
            report::seconds(a.median_seconds),
            report::seconds(a.p90_seconds),
            a.median_points,
            a.calls_over_oracle(),
            a.oracle_text(),
            a.converged,
            a.runs,
            a.covered,
            a.runs,
            a.median_relative_error,
            a.max_relative_error
        );
    }
    out
}

fn render(
    o: &Options,
    reports: &[ProblemReport],
    adaptive_rows: &[AdaptiveRow],
    study_seconds: f64,
    total_seconds: f64,
    plot_errors: &[String],
) -> String {
    let mut md = String::new();
    let mode = if o.smoke {
        " --smoke"
    } else if o.quick {
        " --quick"
    } else {
        ""
    };
    let _ = writeln!(md, "# Run time against error\n");
    let _ = writeln!(
        md,
        "Command: `cargo xtask bench{mode}` (seed {}, R = {} replicates, N = 2⁴ … 2^{}, a series stops before a level whose R estimates would exceed {} s), {} hardware threads available, study run single-threaded. \
         Study {:.1} s, total {:.1} s. Times are the median wall-clock time of one estimate over the R replicates on this machine (a noisy shared VM): compare configurations \
         within one report, not across machines.{}\n",
        o.seed,
        o.replicates,
        o.max_log2,
        o.budget_seconds,
        std::thread::available_parallelism().map_or(1, |n| n.get()),
        study_seconds,
        total_seconds,
        if o.smoke {
            " **Smoke mode: the figures below are meaningless.**"
        } else {
            ""
        }
    );
    let _ = writeln!(
        md,
        "Genz parameters: cᵢ = Σc/d with Σc = 9 (oscillatory), 7.25 (product peak), 7.03 (Gaussian), 10 (continuous); \
         wᵢ = 0.1 + 0.8·frac(0.5 + i(√5 − 1)/2). The disk has radius 0.4 centred in the unit square. \
         Importance sampling: a product of 64-bin `PiecewiseConstant1D` densities tabulated from each 1D factor (built once, not timed). \
         Slopes are least-squares fits of ln RMSE on ln N over N ≥ {}. Efficiency is 1/(relative MSE × seconds) at the largest N.\n",
        report::FIT_FROM_N
    );
    let _ = writeln!(md, "## Targets\n");
    md.push_str(&summary(reports, adaptive_rows));
    md.push('\n');
    let _ = writeln!(md, "## Adaptive runs (d = 5)\n");
    let _ = writeln!(
        md,
        "Calls against the oracle: the oracle is the smallest fixed sample size that meets the relative tolerance 10⁻³ in 95% of runs (1.96·RMSE ≤ 10⁻³·|I|): for RQMC, the same number of replicates with the smallest power-of-2 points each, its RMSE measured over the same number of runs (at least 8) with fresh scrambles; for plain MC, (1.96·σ/(10⁻³·|I|))² with σ from 2¹⁶ terms. Mean calls count pilot and final points over every replicate.\n"
    );
    let _ = writeln!(
        md,
        "| problem | method | runs | median time | p90 time | median points | mean calls | oracle calls | calls / oracle | converged | truth inside 95% interval | median rel. error | max rel. error |"
    );
    let _ = writeln!(md, "|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for a in adaptive_rows {
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} | {:.0} | {} | {} | {}/{} | {}/{} | {:.2e} | {:.2e} |",
            a.problem,
            a.method,
            a.runs,
            report::seconds(a.median_seconds),
            report::seconds(a.p90_seconds),
            a.median_points,
            a.mean_calls,
            a.oracle_text(),
            a.calls_over_oracle(),
            a.converged,
            a.runs,
            a.covered,
            a.runs,
            a.median_relative_error,
            a.max_relative_error
        );
    }
    md.push('\n');
    let _ = writeln!(md, "## Per problem\n");
    for r in reports {
        md.push_str(&report::problem_table(r));
    }
    let _ = writeln!(md, "## Time to 10⁻³ relative RMSE, all problems\n");
    let _ = writeln!(md, "| problem | fastest configuration | time |");
    let _ = writeln!(md, "|---|---|---|");
    for r in reports {
        let best = r
            .series
            .iter()
            .filter_map(|s| {
                time_to_target(&s.levels)
                    .seconds()
                    .map(|t| (s.config.name, t))
            })
            .min_by(|a, b| a.1.total_cmp(&b.1));
        let _ = writeln!(
            md,
            "| {} | {} | {} |",
            r.name,
            best.map_or("—", |b| b.0),
            best.map_or("—".into(), |b| report::seconds(b.1))
        );
    }
    if !plot_errors.is_empty() {
        let _ = writeln!(md, "\nPlots not written:\n");
        for e in plot_errors {
            let _ = writeln!(md, "- {e}");
        }
    }
    md
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    #[test]
    fn the_oracle_is_the_smallest_power_of_2_that_meets_the_tolerance() {
        // Product peak d = 5, 8 replicates: the oracle is 8·2^k calls, and a budget one call
        // short of it has none (every smaller power of 2 missed the RMSE target).
        let genz = Genz::new(Family::ProductPeak, 5);
        let oracle = oracle_calls(&genz, 8, 16, 1 << 20, 3)
            .unwrap()
            .expect("within the budget");
        let points = oracle as u64 / 8;
        assert!(points.is_power_of_two() && points >= 32, "{oracle}");
        assert_eq!(
            oracle_calls(&genz, 8, 16, oracle as u64 - 1, 3).unwrap(),
            None
        );
        // Plain MC: (1.96·σ/(10⁻³·|I|))², far above RQMC's on this smooth integrand.
        let plain = oracle_calls(&genz, 0, 16, u64::MAX, 3).unwrap().unwrap();
        assert!(plain > 100.0 * oracle, "{plain} {oracle}");
        let row = AdaptiveRow {
            problem: String::new(),
            method: String::new(),
            runs: 1,
            median_seconds: 0.0,
            p90_seconds: 0.0,
            median_points: 0,
            converged: 0,
            covered: 0,
            median_relative_error: 0.0,
            max_relative_error: 0.0,
            mean_calls: 1.5 * oracle,
            oracle_calls: Some(oracle),
        };
        assert_eq!(row.calls_over_oracle(), "1.50×");
    }

    fn words(line: &str) -> Vec<String> {
        line.split_whitespace().map(String::from).collect()
    }

    /// The study's options of `bench LINE`, through [`COMMAND`].
    fn parsed(line: &str) -> Result<Options, Stop> {
        options(&COMMAND.parse(&words(line))?)
    }

    fn bad(line: &str) -> String {
        match parsed(line) {
            Err(Stop::Bad(message)) => message,
            Err(stop) => panic!("`{line}`: {stop:?}"),
            Ok(_) => panic!("`{line}` should be bad input"),
        }
    }

    /// (smoke, quick, replicates, max_log2, seed, budget_seconds).
    fn figures(o: &Options) -> (bool, bool, u64, u32, u64, f64) {
        (
            o.smoke,
            o.quick,
            o.replicates,
            o.max_log2,
            o.seed,
            o.budget_seconds,
        )
    }

    #[test]
    fn every_option_parses_to_its_value_through_the_spec() {
        let o = parsed("").unwrap();
        assert_eq!(figures(&o), (false, false, 30, 20, 2026, 60.0));
        let default_out = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/bench");
        assert_eq!(o.out, default_out);
        assert_eq!(
            figures(&parsed("--quick").unwrap()),
            (false, true, 30, 14, 2026, 1.0)
        );
        assert_eq!(
            figures(&parsed("--smoke").unwrap()),
            (true, false, 4, 6, 2026, 0.5)
        );
        assert_eq!(
            figures(&parsed("--smoke --quick").unwrap()),
            (true, true, 4, 6, 2026, 0.5),
            "--smoke wins"
        );
        let o = parsed("--smoke --replicates 2 --max-log2=24 --seed 18446744073709551615 --budget 2.5 --out /x/y")
            .unwrap();
        assert_eq!(figures(&o), (true, false, 2, 24, u64::MAX, 2.5));
        assert_eq!(o.out, Path::new("/x/y"));
        assert_eq!(parsed("--max-log2 4").unwrap().max_log2, 4);
        assert_eq!(parsed("--budget 1e-3").unwrap().budget_seconds, 1e-3);
    }

    #[test]
    fn values_out_of_range_are_bad_input_that_says_the_range() {
        let see = " (see `cargo xtask bench --help`)";
        for (line, message) in [
            ("--replicates 1", "--replicates: `1` is not a count ≥ 2"),
            ("--replicates x", "--replicates: `x` is not a count ≥ 2"),
            ("--max-log2 3", "--max-log2: `3` is not in 4..=24"),
            ("--max-log2 25", "--max-log2: `25` is not in 4..=24"),
            ("--seed -1", "--seed: `-1` is not a u64"),
            (
                "--budget 0",
                "--budget: `0` is not a positive number of seconds",
            ),
            (
                "--budget NaN",
                "--budget: `NaN` is not a positive number of seconds",
            ),
        ] {
            assert_eq!(bad(line), format!("{message}{see}"), "{line}");
        }
        assert!(bad("--seed").contains("--seed needs a value"));
        assert!(bad("--replicate 3").contains("did you mean `--replicates`?"));
        assert_eq!(main(&words("--replicates 1")), cli::BAD_INPUT);
        assert_eq!(main(&words("--peers --only nope")), cli::BAD_INPUT);
        assert_eq!(main(&words("--peers --help")), cli::SUCCESS);
    }
}
