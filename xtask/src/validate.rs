//! The validation harness: cases, checks, rows, the table, and the failure artefacts.

use crate::erased::{DynSampler, Point};
use crate::rng::Pcg32;
use crate::stats::chi2::chi2_test;
use crate::stats::ks::{ks_p_value, ks_statistic};
use crate::stats::multi::{holm_adjust, uniformity_of_p_values};
use crate::stats::quad::simpson_2d;
use mc_core::Float;
use std::sync::Arc;

/// The overall false-alarm rate of one run.
pub const ALPHA: f64 = 0.01;

/// How a 2D sample space is cut into cells for χ².
#[derive(Clone, Debug)]
pub enum Layout {
    /// Directions, binned in (φ ∈ [0, 2π), z = cos θ) with the given z edges (from −1 to 1);
    /// equal-area, so the cell's probability is ∫∫ pdf dφ dz.
    Sphere {
        /// Band edges in z, increasing, from −1 to 1.
        z_edges: Vec<f64>,
        /// Number of φ slices.
        phi_bins: usize,
    },
    /// The unit disk in (r² ∈ [0, 1], φ): dA = ½ d(r²) dφ.
    Disk {
        /// Bins in r².
        r2_bins: usize,
        /// Bins in φ.
        phi_bins: usize,
    },
    /// A rectangle in (x, y).
    Rect {
        /// x range.
        x: (f64, f64),
        /// y range.
        y: (f64, f64),
        /// Bins in x.
        nx: usize,
        /// Bins in y.
        ny: usize,
    },
}

impl Layout {
    /// `bands` equal bands of z over [0, 1], plus the lower hemisphere as one band of its own.
    pub fn hemisphere(bands: usize, phi_bins: usize) -> Self {
        let mut z_edges = vec![-1.0];
        z_edges.extend((0..=bands).map(|i| i as f64 / bands as f64));
        Layout::Sphere { z_edges, phi_bins }
    }

    /// `bands` equal bands of z over [−1, 1].
    pub fn sphere(bands: usize, phi_bins: usize) -> Self {
        let z_edges = (0..=bands)
            .map(|i| -1.0 + 2.0 * i as f64 / bands as f64)
            .collect();
        Layout::Sphere { z_edges, phi_bins }
    }

    /// `bands` equal bands of z over [cos_max, 1], and [−1, cos_max] as one band.
    pub fn cone(cos_max: f64, bands: usize, phi_bins: usize) -> Self {
        let mut z_edges = vec![-1.0];
        z_edges.extend((0..=bands).map(|i| cos_max + (1.0 - cos_max) * i as f64 / bands as f64));
        z_edges.dedup();
        Layout::Sphere { z_edges, phi_bins }
    }

    fn dims(&self) -> (usize, usize) {
        match self {
            Layout::Sphere { z_edges, phi_bins } => (*phi_bins, z_edges.len() - 1),
            Layout::Disk { r2_bins, phi_bins } => (*r2_bins, *phi_bins),
            Layout::Rect { nx, ny, .. } => (*nx, *ny),
        }
    }

    /// Number of cells, the last one being "outside the domain".
    pub fn cells(&self) -> usize {
        let (a, b) = self.dims();
        a * b + 1
    }

    fn short(&self) -> String {
        let (a, b) = self.dims();
        match self {
            Layout::Sphere { .. } => format!("χ² (φ,cosθ) {a}×{b}"),
            Layout::Disk { .. } => format!("χ² (r²,φ) {a}×{b}"),
            Layout::Rect { .. } => format!("χ² (x,y) {a}×{b}"),
        }
    }

    /// The cell of a sample (the last cell for anything outside the domain).
    pub fn cell_of<F: Float>(&self, p: &Point<F>) -> usize {
        let outside = self.cells() - 1;
        let bin = |v: f64, lo: f64, hi: f64, n: usize| -> Option<usize> {
            if !(lo..=hi).contains(&v) {
                return None;
            }
            Some((((v - lo) / (hi - lo) * n as f64) as usize).min(n - 1))
        };
        let phi_of = |x: f64, y: f64| {
            let phi = y.atan2(x);
            if phi < 0.0 {
                phi + 2.0 * std::f64::consts::PI
            } else {
                phi
            }
        };
        match (self, p) {
            (Layout::Sphere { z_edges, phi_bins }, Point::Direction(x, y, z)) => {
                let (x, y, z) = (x.into_f64(), y.into_f64(), z.into_f64());
                let len = (x * x + y * y + z * z).sqrt();
                if (len - 1.0).abs() > 1e-3 || !len.is_finite() {
                    return outside;
                }
                let Some(i) = bin(phi_of(x, y), 0.0, 2.0 * std::f64::consts::PI, *phi_bins) else {
                    return outside;
                };
                // Near the pole z itself is coarse in f32 (a 1e-5 cap spans ~170 values of z):
                // bin by 1 − z = (x² + y²)/(1 + z), which keeps the precision of x and y.
                let z = if z > 0.5 {
                    1.0 - (x * x + y * y) / (1.0 + z)
                } else {
                    z
                };
                let bands = z_edges.len() - 1;
                let j = z_edges[1..].partition_point(|&e| e <= z).min(bands - 1);
                j * phi_bins + i
            }
            (Layout::Disk { r2_bins, phi_bins }, Point::Planar(x, y)) => {
                let (x, y) = (x.into_f64(), y.into_f64());
                // The closed disk, with the rounding of a few ulps of F that every disk warp
                // documents (mc-hemisphere's pdf accepts r² ≤ 1 + 4ε) folded into the last ring.
                let r2 = x * x + y * y;
                let r2 = if r2 > 1.0 && r2 <= 1.0 + 8.0 * epsilon_of::<F>() {
                    1.0
                } else {
                    r2
                };
                let Some(i) = bin(r2, 0.0, 1.0, *r2_bins) else {
                    return outside;
                };
                let Some(j) = bin(phi_of(x, y), 0.0, 2.0 * std::f64::consts::PI, *phi_bins) else {
                    return outside;
                };
                j * r2_bins + i
            }
            (
                Layout::Rect {
                    x: xr,
                    y: yr,
                    nx,
                    ny,
                },
                Point::Planar(x, y),
            ) => {
                let Some(i) = bin(x.into_f64(), xr.0, xr.1, *nx) else {
                    return outside;
                };
                let Some(j) = bin(y.into_f64(), yr.0, yr.1, *ny) else {
                    return outside;
                };
                j * nx + i
            }
            _ => outside,
        }
    }

    /// Each cell's probability under `pdf`, by adaptive quadrature in the cell's coordinates.
    pub fn cell_probabilities<F: Float>(&self, sampler: &DynSampler<F>) -> Vec<f64> {
        let rel_tol = (epsilon_of::<F>() * 64.0).max(1e-9);
        let depth = 22;
        let mut out = vec![0.0; self.cells()];
        let two_pi = 2.0 * std::f64::consts::PI;
        match self {
            Layout::Sphere { z_edges, phi_bins } => {
                for j in 0..z_edges.len() - 1 {
                    for i in 0..*phi_bins {
                        let phi = (
                            two_pi * i as f64 / *phi_bins as f64,
                            two_pi * (i + 1) as f64 / *phi_bins as f64,
                        );
                        let mut f = |phi: f64, z: f64| {
                            let s = ((1.0 - z) * (1.0 + z)).max(0.0).sqrt();
                            let p = Point::Direction(
                                F::from_f64(s * phi.cos()),
                                F::from_f64(s * phi.sin()),
                                F::from_f64(z),
                            );
                            sampler.pdf(p).into_f64()
                        };
                        out[j * phi_bins + i] =
                            interior_2d(&mut f, phi, (z_edges[j], z_edges[j + 1]), rel_tol, depth);
                    }
                }
            }
            Layout::Disk { r2_bins, phi_bins } => {
                for j in 0..*phi_bins {
                    for i in 0..*r2_bins {
                        let r2 = (i as f64 / *r2_bins as f64, (i + 1) as f64 / *r2_bins as f64);
                        let phi = (
                            two_pi * j as f64 / *phi_bins as f64,
                            two_pi * (j + 1) as f64 / *phi_bins as f64,
                        );
                        let mut f = |s: f64, phi: f64| {
                            let r = s.max(0.0).sqrt();
                            let p = Point::Planar(
                                F::from_f64(r * phi.cos()),
                                F::from_f64(r * phi.sin()),
                            );
                            0.5 * sampler.pdf(p).into_f64()
                        };
                        out[j * r2_bins + i] = interior_2d(&mut f, r2, phi, rel_tol, depth);
                    }
                }
            }
            Layout::Rect { x, y, nx, ny } => {
                for j in 0..*ny {
                    for i in 0..*nx {
                        let xs = (
                            x.0 + (x.1 - x.0) * i as f64 / *nx as f64,
                            x.0 + (x.1 - x.0) * (i + 1) as f64 / *nx as f64,
                        );
                        let ys = (
                            y.0 + (y.1 - y.0) * j as f64 / *ny as f64,
                            y.0 + (y.1 - y.0) * (j + 1) as f64 / *ny as f64,
                        );
                        let mut f = |a: f64, b: f64| {
                            sampler
                                .pdf(Point::Planar(F::from_f64(a), F::from_f64(b)))
                                .into_f64()
                        };
                        out[j * nx + i] = interior_2d(&mut f, xs, ys, rel_tol, depth);
                    }
                }
            }
        }
        out
    }
}

/// ∫∫ over a cell, evaluating the pdf strictly inside it (the rectangle shrunk by 1e-9 of
/// its width on each side, the result rescaled): a support's edge often lies on a cell's edge
/// (a cone's cap, a table's cell), and a nonzero value there would leak into its zero neighbour.
fn interior_2d(
    f: &mut dyn FnMut(f64, f64) -> f64,
    x: (f64, f64),
    y: (f64, f64),
    rel_tol: f64,
    depth: u32,
) -> f64 {
    let shrink = |a: (f64, f64)| {
        let e = (a.1 - a.0) * 1e-9;
        (a.0 + e, a.1 - e)
    };
    let (xi, yi) = (shrink(x), shrink(y));
    let scale = (x.1 - x.0) * (y.1 - y.0) / ((xi.1 - xi.0) * (yi.1 - yi.0));
    scale * simpson_2d(f, xi, yi, rel_tol, depth)
}

/// Machine epsilon of `F`, as f64.
pub fn epsilon_of<F: Float>() -> f64 {
    2f64.powi(1 - F::MANTISSA_DIGITS as i32)
}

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
    Grid(Layout),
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

fn draw<F: Float>(sampler: &DynSampler<F>, rng: &mut Pcg32, u: &mut [F]) -> Point<F> {
    for v in u.iter_mut() {
        *v = rng.uniform();
    }
    sampler.sample(u)
}

/// Runs one check once: (statistic, p-value, histogram).
fn run_once<F: Float>(
    sampler: &DynSampler<F>,
    check: &Check<F>,
    prepared: &[f64],
    n: usize,
    rng: &mut Pcg32,
) -> (f64, f64, Histogram) {
    let mut u = vec![F::ZERO; sampler.uniforms];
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

fn fmt_p(p: f64) -> String {
    if p == 0.0 {
        "0".into()
    } else if p < 1e-3 {
        format!("{p:.2e}")
    } else {
        format!("{p:.4}")
    }
}

/// The table, as printed on stdout.
pub fn table(rows: &[Row]) -> String {
    let header = [
        "sampler",
        "parameters",
        "precision",
        "test",
        "N",
        "statistic",
        "p-value",
        "verdict",
    ];
    let cells: Vec<[String; 8]> = rows
        .iter()
        .map(|r| {
            [
                r.sampler.clone(),
                r.params.clone(),
                r.precision.to_string(),
                r.test.clone(),
                r.n.to_string(),
                format!("{:.5}", r.statistic),
                fmt_p(r.p_value),
                r.verdict.clone(),
            ]
        })
        .collect();
    let mut widths = header.map(|h| h.chars().count());
    for c in &cells {
        for (w, s) in widths.iter_mut().zip(c) {
            *w = (*w).max(s.chars().count());
        }
    }
    let line = |c: &[String]| {
        let mut s = String::from("|");
        for (w, v) in widths.iter().zip(c) {
            s.push(' ');
            s.push_str(v);
            s.push_str(&" ".repeat(w - v.chars().count() + 1));
            s.push('|');
        }
        s.push('\n');
        s
    };
    let mut out = line(&header.map(String::from));
    out.push('|');
    for w in widths {
        out.push_str(&"-".repeat(w + 2));
        out.push('|');
    }
    out.push('\n');
    for c in &cells {
        out.push_str(&line(c));
    }
    out
}

/// A file-name-safe name for a row.
pub fn slug(row: &Row) -> String {
    let raw = format!(
        "{}_{}_{}_{}",
        row.sampler, row.params, row.precision, row.test
    );
    let mut s: String = raw
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '.' || c == '-' {
                c
            } else {
                '_'
            }
        })
        .collect();
    while s.contains("__") {
        s = s.replace("__", "_");
    }
    s.trim_matches('_').to_string()
}

/// Writes `<dir>/<slug>.csv` (cell, observed, expected, signed difference) for a failed row.
pub fn write_csv(row: &Row, dir: &std::path::Path) -> std::io::Result<std::path::PathBuf> {
    std::fs::create_dir_all(dir)?;
    let path = dir.join(format!("{}.csv", slug(row)));
    let mut s = String::from("cell,observed,expected,difference\n");
    for (i, (o, e)) in row
        .histogram
        .observed
        .iter()
        .zip(&row.histogram.expected)
        .enumerate()
    {
        s.push_str(&format!("{i},{o},{e},{}\n", o - e));
    }
    std::fs::write(&path, s)?;
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cosine<F: Float>(scale: f64) -> DynSampler<F> {
        use mc_core::{Sampler, Vector3};
        DynSampler::new(
            2,
            |u: &[F]| {
                let d = Sampler::<F>::sample(&mc_hemisphere::CosineHemisphere, [u[0], u[1]]);
                Point::Direction(d.x(), d.y(), d.z())
            },
            move |x| match x {
                Point::Direction(_, _, z) if z >= F::ZERO => z * F::INV_PI * F::from_f64(scale),
                _ => F::ZERO,
            },
        )
    }

    fn quadrature_sums_to_one<F: Float>() {
        let layout = Layout::hemisphere(6, 8);
        let p = layout.cell_probabilities(&cosine::<F>(1.0));
        let total: f64 = p.iter().sum();
        assert!((total - 1.0).abs() <= 1e-6, "{total}");
        // The lower hemisphere's band is exactly zero, and so is the outside cell.
        assert!(p[..8].iter().all(|&q| q == 0.0) && p[p.len() - 1] == 0.0);
        // A band of the cosine lobe in z ∈ [a, b] has probability b² − a², shared by 8 slices.
        let (a, b) = (2.0 / 6.0, 3.0 / 6.0);
        let cell = p[8 + 2 * 8];
        assert!((cell - (b * b - a * a) / 8.0).abs() <= 1e-7, "{cell}");
    }

    #[test]
    fn cell_probabilities_of_the_cosine_lobe() {
        quadrature_sums_to_one::<f32>();
        quadrature_sums_to_one::<f64>();
    }

    #[test]
    fn disk_and_rect_cells() {
        let uniform_disk = DynSampler::<f64>::new(
            2,
            |_| Point::Planar(0.0, 0.0),
            |x| match x {
                Point::Planar(a, b) if a * a + b * b <= 1.0 => std::f64::consts::FRAC_1_PI,
                _ => 0.0,
            },
        );
        let layout = Layout::Disk {
            r2_bins: 4,
            phi_bins: 4,
        };
        let p = layout.cell_probabilities(&uniform_disk);
        // (r², φ) is equal-area: every cell has probability 1/16.
        for &q in &p[..16] {
            assert!((q - 1.0 / 16.0).abs() <= 1e-9, "{q}");
        }
        assert_eq!(layout.cell_of(&Point::Planar(0.0f64, 0.0)), 0);
        assert_eq!(layout.cell_of(&Point::Planar(0.0f64, 1.5)), 16);
        // A few ulps past the rim (f32 rounding of a rim sample) is the last ring, not outside.
        assert_eq!(layout.cell_of(&Point::Planar(1.000_000_1_f32, 0.0)), 3);
        assert_eq!(layout.cell_of(&Point::Planar(1.000_01_f32, 0.0)), 16);
        assert_eq!(layout.cell_of(&Point::Planar(f64::NAN, 0.0)), 16);
        // φ just below 2π lands in the last slice; r² = 1 in the last ring.
        assert_eq!(layout.cell_of(&Point::Planar(1.0f64, -1e-12)), 3 * 4 + 3);
        let rect = Layout::Rect {
            x: (0.0, 1.0),
            y: (0.0, 1.0),
            nx: 2,
            ny: 2,
        };
        assert_eq!(rect.cell_of(&Point::Planar(0.75f32, 0.25)), 1);
        assert_eq!(rect.cell_of(&Point::Planar(1.0f32, 1.0)), 3);
        assert_eq!(rect.cell_of(&Point::Planar(-0.1f32, 0.5)), 4);
    }

    #[test]
    fn sphere_cells_near_the_pole_keep_their_precision() {
        // A direction 2e-6 from the pole in f32: z rounds to 1 − 0 or 1 − 6e-8 steps, but the
        // bin uses (x² + y²)/(1 + z).
        let layout = Layout::Sphere {
            z_edges: vec![-1.0, 1.0 - 1e-11, 1.0 - 4e-12, 1.0],
            phi_bins: 1,
        };
        let s = (2.0f64 * 5e-12).sqrt() as f32; // 1 − z = s²/2 ≈ 5e-12
        let p = Point::Direction(s, 0.0f32, 1.0f32);
        assert_eq!(layout.cell_of(&p), 1);
    }

    fn row(p: f64, mutant: bool) -> Row {
        Row {
            sampler: "s".into(),
            params: "-".into(),
            precision: "f64",
            test: "t".into(),
            n: 10,
            statistic: 0.0,
            p_value: p,
            mutant,
            histogram: Histogram::default(),
            verdict: String::new(),
            failed: false,
        }
    }

    #[test]
    fn holm_verdicts_and_mutants() {
        // Four real tests: 0.002 ≤ 0.01/4 fails; 0.004 × 3 = 0.012 > 0.01 passes, and so does the rest.
        let mut rows = vec![
            row(0.002, false),
            row(0.004, false),
            row(0.5, false),
            row(0.9, false),
        ];
        rows.push(row(0.0024, true)); // ≤ α/m = 0.0025: rejected, which is a pass
        rows.push(row(0.003, true)); // above it: the mutant slipped through, a failure
        decide(&mut rows);
        let failed: Vec<bool> = rows.iter().map(|r| r.failed).collect();
        assert_eq!(failed, [true, false, false, false, false, true]);
        assert_eq!(rows[4].verdict, "PASS (mutant rejected)");
        let t = table(&rows);
        assert_eq!(t.lines().count(), 8);
        assert!(t.lines().nth(1).is_some_and(|l| l.starts_with("|--")));
    }

    fn end_to_end<F: Float + 'static>() {
        let mk = |scale: f64, mutant: bool| Case {
            name: format!("cosine ×{scale}"),
            params: "-".into(),
            sampler: cosine::<F>(scale),
            checks: vec![(Check::Grid(Layout::hemisphere(4, 4)), 200_000)],
            second_level: Vec::new(),
            mutant,
        };
        let mut rows = run_jobs(
            jobs(
                vec![mk(1.0, false), mk(1.0 / 1.03, true), mk(0.9, false)],
                7,
            ),
            2,
        );
        decide(&mut rows);
        assert!(!rows[0].failed, "{:?}", rows[0]);
        assert!(
            rows[1].p_value <= 1e-6 && !rows[1].failed,
            "the 1/1.03 mutant is rejected: {}",
            rows[1].p_value
        );
        assert!(
            rows[2].failed && rows[2].p_value <= 1e-20,
            "{}",
            rows[2].p_value
        );
        let dir =
            std::env::temp_dir().join(format!("xtask-unit-{}-{}", F::NAME, std::process::id()));
        let csv = write_csv(&rows[2], &dir).expect("csv written");
        let svg = crate::plot::write_svg(&rows[2], &dir).expect("svg written");
        let body = std::fs::read_to_string(&csv).expect("csv readable");
        assert_eq!(body.lines().count(), 1 + Layout::hemisphere(4, 4).cells());
        assert!(
            std::fs::read_to_string(&svg)
                .expect("svg readable")
                .contains("<svg")
        );
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_wrong_pdf_fails_and_a_right_one_passes() {
        end_to_end::<f32>();
        end_to_end::<f64>();
    }
}
