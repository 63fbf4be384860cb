//! Cases, their checks, the rows they produce, running them in parallel, and Holm's correction.

use crate::domain::Domain;
use crate::erased::{DynSampler, ErasedSampler, Point};
use crate::rng::Pcg32;
use crate::stats::chi2::chi2_test;
use crate::stats::ks::{ks_p_value, ks_statistic};
use crate::stats::multi::{holm_adjust, uniformity_of_p_values};
use mc_core::Float;
use std::sync::Arc;

/// The overall false-alarm rate of one run.
pub const ALPHA: f64 = 0.01;

type CdfFn<F> = Arc<dyn Fn(F) -> f64 + Send + Sync>;

/// One statistical test of a case.
#[derive(Clone)]
pub enum Check<F> {
    /// One-sample KS against a CDF; `label` names the CDF ("own cdf", "statrs Exp").
    Ks {
        /// Which CDF.
        label: String,
        /// The CDF, evaluated at the sample in its own precision.
        cdf: CdfFn<F>,
    },
    /// χ² over the cells of a layout, expected counts from quadrature of the sampler's pdf.
    Grid(Domain),
    /// χ² over indices against the given probabilities.
    Indices {
        /// Which probabilities ("weights", "own pmf").
        label: String,
        /// Probability of each index.
        probabilities: Vec<f64>,
    },
}

/// A sampler with its tests.
pub struct Case<F> {
    /// Sampler name as `cargo xtask sample` spells it.
    pub name: String,
    /// Parameters, human-readable.
    pub params: String,
    /// The sampler.
    pub sampler: DynSampler<F>,
    /// Its tests, each with its sample count.
    pub checks: Vec<(Check<F>, usize)>,
    /// Second-level tests: (index into `checks`, number of seeds, samples per seed).
    pub second_level: Vec<(usize, usize, usize)>,
    /// A deliberately wrong sampler that must be rejected.
    pub mutant: bool,
}

/// Observed against expected counts of one failed row.
#[derive(Clone, Debug, Default)]
pub struct Histogram {
    /// Observed count per cell.
    pub observed: Vec<f64>,
    /// Expected count per cell.
    pub expected: Vec<f64>,
}

/// One line of the table.
#[derive(Clone, Debug)]
pub struct Row {
    /// Sampler name.
    pub sampler: String,
    /// Parameters.
    pub params: String,
    /// "f32" or "f64".
    pub precision: &'static str,
    /// The test.
    pub test: String,
    /// Samples.
    pub n: usize,
    /// The statistic.
    pub statistic: f64,
    /// Its p-value.
    pub p_value: f64,
    /// A mutant row (must be rejected).
    pub mutant: bool,
    /// Counts, for the failure artefacts.
    pub histogram: Histogram,
    /// Filled in after the correction.
    pub verdict: String,
    /// Whether the row counts as a failure of the run.
    pub failed: bool,
}

fn draw<F: Float>(sampler: &dyn ErasedSampler<F>, rng: &mut Pcg32, u: &mut [F]) -> Point<F> {
    for v in u.iter_mut() {
        *v = rng.uniform();
    }
    sampler.sample(u)
}

/// Runs one check once: (statistic, p-value, histogram).
pub(crate) fn run_once<F: Float>(
    sampler: &dyn ErasedSampler<F>,
    check: &Check<F>,
    prepared: &[f64],
    n: usize,
    rng: &mut Pcg32,
) -> (f64, f64, Histogram) {
    let mut u = vec![F::ZERO; sampler.uniforms()];
    match check {
        Check::Ks { cdf, .. } => {
            let mut xs = Vec::with_capacity(n);
            for _ in 0..n {
                match draw(sampler, rng, &mut u) {
                    Point::Scalar(x) if x.into_f64().is_finite() => xs.push(x.into_f64()),
                    _ => xs.push(f64::NAN),
                }
            }
            if xs.iter().any(|x| x.is_nan()) {
                return (f64::INFINITY, 0.0, Histogram::default());
            }
            xs.sort_by(f64::total_cmp);
            let cdf_f = |x: f64| cdf(F::from_f64(x));
            let d = ks_statistic(&xs, cdf_f);
            // Histogram in u = F(x): uniform under the null.
            let bins = 50;
            let mut observed = vec![0.0; bins];
            for &x in &xs {
                let c = cdf_f(x);
                let b = if c.is_finite() {
                    ((c * bins as f64).max(0.0) as usize).min(bins - 1)
                } else {
                    0
                };
                observed[b] += 1.0;
            }
            let expected = vec![n as f64 / bins as f64; bins];
            (d, ks_p_value(n, d), Histogram { observed, expected })
        }
        Check::Grid(layout) => {
            let mut observed = vec![0.0; layout.cells()];
            for _ in 0..n {
                let p = draw(sampler, rng, &mut u);
                observed[layout.cell_of(&p)] += 1.0;
            }
            let expected: Vec<f64> = prepared.iter().map(|p| p * n as f64).collect();
            let r = chi2_test(&observed, &expected, 1e-12 * n as f64);
            (r.statistic, r.p_value, Histogram { observed, expected })
        }
        Check::Indices { probabilities, .. } => {
            let k = probabilities.len();
            let mut observed = vec![0.0; k + 1];
            for _ in 0..n {
                match draw(sampler, rng, &mut u) {
                    Point::Index(i) if i < k => observed[i] += 1.0,
                    _ => observed[k] += 1.0,
                }
            }
            let mut expected: Vec<f64> = probabilities.iter().map(|p| p * n as f64).collect();
            expected.push(0.0);
            let r = chi2_test(&observed, &expected, 1e-12 * n as f64);
            (r.statistic, r.p_value, Histogram { observed, expected })
        }
    }
}

fn check_name<F>(check: &Check<F>) -> String {
    match check {
        Check::Ks { label, .. } => format!("KS vs {label}"),
        Check::Grid(layout) => layout.short(),
        Check::Indices {
            label,
            probabilities,
        } => format!("χ² indices {} vs {label}", probabilities.len()),
    }
}

/// A unit of work: computes one row.
pub type Job = Box<dyn FnOnce() -> Row + Send>;

/// The jobs of a set of cases in precision `F`.
pub fn jobs<F: Float + 'static>(cases: Vec<Case<F>>, seed: u64) -> Vec<Job> {
    let mut out: Vec<Job> = Vec::new();
    for case in cases {
        let case = Arc::new(case);
        for ci in 0..case.checks.len() {
            let case = case.clone();
            out.push(Box::new(move || {
                let (check, n) = &case.checks[ci];
                let test = check_name(check);
                let key = format!("{} {} {} {}", case.name, case.params, F::NAME, test);
                let mut rng = crate::rng::stream_for(seed, &key);
                let prepared = match check {
                    Check::Grid(layout) => layout.cell_probabilities(&case.sampler),
                    _ => Vec::new(),
                };
                let (statistic, p_value, histogram) =
                    run_once(&case.sampler, check, &prepared, *n, &mut rng);
                Row::new(&case, test, *n, statistic, p_value, histogram)
            }));
        }
        for si in 0..case.second_level.len() {
            let case = case.clone();
            out.push(Box::new(move || {
                let (ci, seeds, n) = case.second_level[si];
                let check = &case.checks[ci].0;
                let test = format!("2nd-level KS of {seeds} p ({})", check_name(check));
                let prepared = match check {
                    Check::Grid(layout) => layout.cell_probabilities(&case.sampler),
                    _ => Vec::new(),
                };
                let mut ps = Vec::with_capacity(seeds);
                for s in 0..seeds {
                    let key = format!(
                        "{} {} {} {} seed {s}",
                        case.name,
                        case.params,
                        F::NAME,
                        test
                    );
                    let mut rng = crate::rng::stream_for(seed, &key);
                    ps.push(run_once(&case.sampler, check, &prepared, n, &mut rng).1);
                }
                let (d, p) = uniformity_of_p_values(&ps);
                let bins = 20;
                let mut observed = vec![0.0; bins];
                for &q in &ps {
                    observed[((q * bins as f64) as usize).min(bins - 1)] += 1.0;
                }
                let expected = vec![seeds as f64 / bins as f64; bins];
                Row::new(
                    &case,
                    test,
                    seeds * n,
                    d,
                    p,
                    Histogram { observed, expected },
                )
            }));
        }
    }
    out
}

impl Row {
    fn new<F: Float>(
        case: &Case<F>,
        test: String,
        n: usize,
        statistic: f64,
        p_value: f64,
        histogram: Histogram,
    ) -> Row {
        Row {
            sampler: case.name.clone(),
            params: case.params.clone(),
            precision: F::NAME,
            test,
            n,
            statistic,
            p_value,
            mutant: case.mutant,
            histogram,
            verdict: String::new(),
            failed: false,
        }
    }
}

/// Runs the jobs on `threads` threads, keeping their order.
pub fn run_jobs(jobs: Vec<Job>, threads: usize) -> Vec<Row> {
    let n = jobs.len();
    let queue = std::sync::Mutex::new(jobs.into_iter().enumerate().collect::<Vec<_>>());
    let results = std::sync::Mutex::new(Vec::with_capacity(n));
    std::thread::scope(|scope| {
        for _ in 0..threads.max(1) {
            scope.spawn(|| {
                loop {
                    let next = queue.lock().map(|mut q| {
                        if q.is_empty() {
                            None
                        } else {
                            Some(q.remove(0))
                        }
                    });
                    let Ok(Some((i, job))) = next else { break };
                    let row = job();
                    if let Ok(mut r) = results.lock() {
                        r.push((i, row));
                    }
                }
            });
        }
    });
    let mut rows = results.into_inner().unwrap_or_default();
    rows.sort_by_key(|(i, _)| *i);
    rows.into_iter().map(|(_, r)| r).collect()
}

/// Applies Holm's correction over the real rows, and the strictest Holm threshold α/m to
/// the mutants (which must fall below it), and sets each row's verdict.
pub fn decide(rows: &mut [Row]) {
    let real: Vec<usize> = (0..rows.len()).filter(|&i| !rows[i].mutant).collect();
    let adjusted = holm_adjust(&real.iter().map(|&i| rows[i].p_value).collect::<Vec<_>>());
    for (k, &i) in real.iter().enumerate() {
        let fail = adjusted[k] <= ALPHA;
        rows[i].failed = fail;
        rows[i].verdict = if fail { "FAIL".into() } else { "PASS".into() };
    }
    let threshold = ALPHA / real.len().max(1) as f64;
    for row in rows.iter_mut().filter(|r| r.mutant) {
        let rejected = row.p_value <= threshold;
        row.failed = !rejected;
        row.verdict = if rejected {
            "PASS (mutant rejected)".into()
        } else {
            "FAIL (mutant accepted)".into()
        };
    }
}

/// Cases run together: in parallel, under Holm's correction at [`ALPHA`], with their
/// second-level tests and mutants, giving a [`Report`].
///
/// ```
/// use mc_hemisphere::CosineHemisphere;
/// use mc_validate::{Case, Check, Domain, DynSampler, Suite, mutant::ScaledPdf};
/// let mut suite = Suite::new(7);
/// suite.add(Case::new("cosine", DynSampler::<f64>::of(CosineHemisphere))
///     .check(Check::Grid(Domain::hemisphere(6, 8)), 100_000));
/// suite.add(Case::new("cosine ×1.05", DynSampler::<f64>::of(ScaledPdf::new(CosineHemisphere, 1.05)))
///     .check(Check::Grid(Domain::hemisphere(6, 8)), 200_000)
///     .mutant());
/// let report = suite.run();
/// assert!(report.failures().is_empty(), "{}", report.table());
/// ```
pub struct Suite {
    seed: u64,
    threads: usize,
    jobs: Vec<Job>,
}

impl Suite {
    /// An empty suite whose uniforms derive from `seed`, run on every available core.
    pub fn new(seed: u64) -> Self {
        let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
        Self {
            seed,
            threads,
            jobs: Vec::new(),
        }
    }

    /// Runs on `threads` threads instead (at least one).
    pub fn threads(&mut self, threads: usize) -> &mut Self {
        self.threads = threads.max(1);
        self
    }

    /// Adds a case's rows.
    pub fn add<F: Float + 'static>(&mut self, case: Case<F>) -> &mut Self {
        self.jobs.extend(jobs(vec![case], self.seed));
        self
    }

    /// Runs every row and decides each verdict.
    pub fn run(self) -> Report {
        let mut rows = run_jobs(self.jobs, self.threads);
        decide(&mut rows);
        Report { rows }
    }
}

/// The rows of a run, with their verdicts.
#[derive(Clone, Debug)]
pub struct Report {
    /// One per check, in the order they were added.
    pub rows: Vec<Row>,
}

impl Report {
    /// The rows that failed: a real row rejected after the correction, or a mutant accepted.
    pub fn failures(&self) -> Vec<&Row> {
        self.rows.iter().filter(|r| r.failed).collect()
    }

    /// The table of every row, as Markdown.
    pub fn table(&self) -> String {
        crate::report::table(&self.rows)
    }

    /// Writes `<slug>.csv` (and with the `plots` feature `<slug>.svg`) under `dir` for each
    /// failed row, returning the paths written.
    pub fn write_failures(
        &self,
        dir: &std::path::Path,
    ) -> std::io::Result<Vec<std::path::PathBuf>> {
        let mut written = Vec::new();
        for row in self.failures() {
            written.push(crate::report::write_csv(row, dir)?);
            #[cfg(feature = "plots")]
            written.push(crate::plot::write_svg(row, dir).map_err(std::io::Error::other)?);
        }
        Ok(written)
    }
}

impl<F> Case<F> {
    /// A case with no checks yet, named `name`, parameters "-".
    pub fn new(name: impl Into<String>, sampler: DynSampler<F>) -> Self {
        Self {
            name: name.into(),
            params: "-".into(),
            sampler,
            checks: Vec::new(),
            second_level: Vec::new(),
            mutant: false,
        }
    }

    /// Sets the human-readable parameters.
    pub fn params(mut self, params: impl Into<String>) -> Self {
        self.params = params.into();
        self
    }

    /// Adds a check of `samples` samples.
    pub fn check(mut self, check: Check<F>, samples: usize) -> Self {
        self.checks.push((check, samples));
        self
    }

    /// Adds a second-level test of the last check: a KS test of its p-values over `seeds`
    /// independent runs of `samples` samples each, which must be uniform.
    pub fn second_level(mut self, seeds: usize, samples: usize) -> Self {
        let last = self.checks.len().saturating_sub(1);
        self.second_level.push((last, seeds, samples));
        self
    }

    /// Marks the case as a mutant: each of its rows must be rejected.
    pub fn mutant(mut self) -> Self {
        self.mutant = true;
        self
    }
}

#[cfg(test)]
mod tests;
