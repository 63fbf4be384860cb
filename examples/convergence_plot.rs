//! Convergence of the error against N and against time, for plain Monte Carlo, stratified
//! (jittered) sampling and randomized QMC (Owen-scrambled Sobol), on a smooth and a
//! discontinuous 2-D integrand:
//! - smooth: ∫∫ e^(x+y) over [0,1]² = (e − 1)²;
//! - discontinuous: the quarter-disk indicator x² + y² < 1, integral π/4.
//!
//! RMSE over 32 independent replicates at N = 4², 4³, …; writes `docs/convergence.svg` with
//! log RMSE against log N (left) and against the time per estimate (right), with the fitted
//! slopes in the legend (theory: −1/2 plain; −1 smooth stratified; about −3/2 smooth RQMC;
//! about −3/4 for the discontinuous one with stratified or RQMC).
//!
//! Run: `cargo run --release --example convergence_plot` (`-- --quick` for smaller N).

#[path = "common/svg.rs"]
mod svg;

use std::time::Instant;

use montecarlo::Pcg32;
use montecarlo::estimate::{Estimator, UniformBox};
use montecarlo::qmc::{OwenSobol, Sequence, Stratified};

const REPLICATES: u64 = 32;

/// A test problem: its name, the integrand on [0,1]², and the exact integral.
type Problem = (&'static str, fn(&[f64; 2]) -> f64, f64);
const COLOURS: [&str; 3] = ["#1f77b4", "#2ca02c", "#d62728"];
const METHODS: [&str; 3] = ["plain MC", "stratified", "Owen Sobol"];

/// RMSE and seconds per estimate of one method at one N.
fn measure(method: usize, integrand: fn(&[f64; 2]) -> f64, exact: f64, n: u64) -> (f64, f64) {
    let mut estimator = UniformBox::new([0.0; 2], [1.0; 2], integrand).expect("the unit square");
    let side = (n as f64).sqrt() as u32;
    let start = Instant::now();
    let mut squared_error = 0.0;
    for r in 0..REPLICATES {
        let value = match method {
            0 => {
                estimator
                    .estimate(&mut Pcg32::from_seed_and_index(11, r), n)
                    .value
            }
            1 => {
                let strata = Stratified::new_2d(side, side, r).expect("positive strata");
                estimator.estimate(&mut Sequence::new(strata), n).value
            }
            _ => {
                estimator
                    .estimate(&mut Sequence::new(OwenSobol::new(r)), n)
                    .value
            }
        };
        squared_error += (value - exact).powi(2);
    }
    let seconds = start.elapsed().as_secs_f64() / REPLICATES as f64;
    ((squared_error / REPLICATES as f64).sqrt(), seconds)
}

fn fitted_slope(points: &[(f64, f64)]) -> f64 {
    let n = points.len() as f64;
    let mean_x = points.iter().map(|p| p.0).sum::<f64>() / n;
    let mean_y = points.iter().map(|p| p.1).sum::<f64>() / n;
    let covariance: f64 = points.iter().map(|p| (p.0 - mean_x) * (p.1 - mean_y)).sum();
    let variance: f64 = points.iter().map(|p| (p.0 - mean_x).powi(2)).sum();
    covariance / variance
}

fn main() -> std::io::Result<()> {
    let quick = std::env::args().any(|a| a == "--quick");
    let max_power = if quick { 6 } else { 9 };
    let e = std::f64::consts::E;
    let problems: [Problem; 2] = [
        (
            "smooth e^(x+y)",
            |p| (p[0] + p[1]).exp(),
            (e - 1.0) * (e - 1.0),
        ),
        (
            "disk indicator",
            |p| {
                if p[0] * p[0] + p[1] * p[1] < 1.0 {
                    1.0
                } else {
                    0.0
                }
            },
            std::f64::consts::FRAC_PI_4,
        ),
    ];
    let mut svg_parts = Vec::new();
    for (name, integrand, exact) in problems {
        println!("{name}: exact {exact:.6}");
        let mut by_n = Vec::new();
        let mut by_time = Vec::new();
        for (method, method_name) in METHODS.iter().enumerate() {
            let mut against_n = Vec::new();
            let mut against_time = Vec::new();
            for power in 2..=max_power {
                let n = 4u64.pow(power);
                let (rmse, seconds) = measure(method, integrand, exact, n);
                against_n.push(((n as f64).log10(), rmse.log10()));
                against_time.push((seconds.log10(), rmse.log10()));
            }
            let slope = fitted_slope(&against_n);
            println!("  {method_name:<11} slope of log RMSE against log N: {slope:+.2}");
            by_n.push((against_n, slope));
            by_time.push(against_time);
        }
        svg_parts.push((name, by_n, by_time));
    }

    // Two rows (problems) × two columns (against N, against time), stacked into one SVG.
    let (width, height) = (520.0, 360.0);
    let mut body = String::new();
    for (row, (name, by_n, by_time)) in svg_parts.iter().enumerate() {
        for column in 0..2 {
            let series: Vec<&Vec<(f64, f64)>> = if column == 0 {
                by_n.iter().map(|s| &s.0).collect()
            } else {
                by_time.iter().collect()
            };
            let all = series.iter().flat_map(|s| s.iter());
            let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
            for &(x, y) in all {
                x0 = x0.min(x);
                x1 = x1.max(x);
                y0 = y0.min(y);
                y1 = y1.max(y);
            }
            let mut plot = svg::Plot::new(width, height, (x0, x1), (y0 - 0.1, y1 + 0.1));
            plot.title(&format!(
                "{name}: log₁₀ RMSE against {}",
                if column == 0 {
                    "log₁₀ N"
                } else {
                    "log₁₀ seconds"
                }
            ));
            for (method, points) in series.iter().enumerate() {
                plot.polyline(points, COLOURS[method], false);
                let label = if column == 0 {
                    format!("{} (slope {:+.2})", METHODS[method], by_n[method].1)
                } else {
                    METHODS[method].to_string()
                };
                plot.legend(method, &label, COLOURS[method]);
            }
            plot.axes(
                if column == 0 {
                    "log₁₀ N"
                } else {
                    "log₁₀ time per estimate (s)"
                },
                "log₁₀ RMSE",
                4,
            );
            let inner = plot.finish();
            body.push_str(&format!(
                r#"<g transform="translate({},{})">{}</g>"#,
                column as f64 * width,
                row as f64 * height,
                inner
            ));
        }
    }
    let document = format!(
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{}" height="{}">{body}</svg>"#,
        2.0 * width,
        2.0 * height
    );
    let path = svg::output_path("convergence.svg");
    svg::write_file(&path, &document)?;
    println!("wrote {path}");
    Ok(())
}
