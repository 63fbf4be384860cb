//! The analysis of the measured series (log–log slopes, time to a target error, efficiency)
//! and the markdown report.

use std::fmt::Write as _;

use super::study::{Level, Series};

/// The relative RMSE the "time to target" column is measured at.
pub const TARGET_RELATIVE_RMSE: f64 = 1e-3;

/// Levels below this N are left out of the slope fit (pre-asymptotic).
pub const FIT_FROM_N: u64 = 64;

/// The least-squares slope of ln RMSE against ln N over the levels with N ≥ [`FIT_FROM_N`] and
/// RMSE > 0; `None` with fewer than 3 such levels (an exact estimator has no slope).
pub fn slope(levels: &[Level]) -> Option<f64> {
    slope_from(levels, FIT_FROM_N)
}

/// The same fit over the levels with N ≥ `from` only (the asymptotic end).
pub fn slope_from(levels: &[Level], from: u64) -> Option<f64> {
    let points: Vec<(f64, f64)> = levels
        .iter()
        .filter(|l| l.n >= from && l.rmse > 0.0 && l.rmse.is_finite())
        .map(|l| ((l.n as f64).ln(), l.rmse.ln()))
        .collect();
    fit(&points)
}

fn fit(points: &[(f64, f64)]) -> Option<f64> {
    if points.len() < 3 {
        return None;
    }
    let n = points.len() as f64;
    let mean_x = points.iter().map(|p| p.0).sum::<f64>() / n;
    let mean_y = points.iter().map(|p| p.1).sum::<f64>() / n;
    let sxx: f64 = points.iter().map(|p| (p.0 - mean_x).powi(2)).sum();
    let sxy: f64 = points.iter().map(|p| (p.0 - mean_x) * (p.1 - mean_y)).sum();
    (sxx > 0.0).then(|| sxy / sxx)
}

/// How the time to the target error was obtained.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TimeToTarget {
    /// Interpolated (log–log) between two measured levels.
    Measured(f64),
    /// Already met at the smallest N: at most this.
    AtMost(f64),
    /// Not reached: extrapolated along the last levels' RMSE-against-time slope.
    Extrapolated(f64),
    /// Not reached and no trend to extrapolate.
    Unknown,
}

impl TimeToTarget {
    /// The figure in seconds, if there is one.
    pub fn seconds(self) -> Option<f64> {
        match self {
            TimeToTarget::Measured(t) | TimeToTarget::AtMost(t) | TimeToTarget::Extrapolated(t) => {
                Some(t)
            }
            TimeToTarget::Unknown => None,
        }
    }

    fn cell(self) -> String {
        match self {
            TimeToTarget::Measured(t) => seconds(t),
            TimeToTarget::AtMost(t) => format!("≤ {}", seconds(t)),
            TimeToTarget::Extrapolated(t) => format!("≈ {} (extrap.)", seconds(t)),
            TimeToTarget::Unknown => "—".into(),
        }
    }
}

/// The time per estimate at which the relative RMSE reaches [`TARGET_RELATIVE_RMSE`].
pub fn time_to_target(levels: &[Level]) -> TimeToTarget {
    let target = TARGET_RELATIVE_RMSE;
    for (k, level) in levels.iter().enumerate() {
        if level.relative_rmse <= target {
            if k == 0 {
                return TimeToTarget::AtMost(level.seconds);
            }
            let previous = levels[k - 1];
            if previous.relative_rmse <= 0.0 || level.relative_rmse <= 0.0 {
                return TimeToTarget::AtMost(level.seconds);
            }
            let (x0, x1) = (previous.seconds.ln(), level.seconds.ln());
            let (y0, y1) = (previous.relative_rmse.ln(), level.relative_rmse.ln());
            let t = if y1 < y0 {
                (x0 + (target.ln() - y0) * (x1 - x0) / (y1 - y0)).exp()
            } else {
                level.seconds
            };
            return TimeToTarget::Measured(t.min(level.seconds));
        }
    }
    let tail: Vec<(f64, f64)> = levels
        .iter()
        .rev()
        .take(4)
        .filter(|l| l.relative_rmse > 0.0 && l.seconds > 0.0)
        .map(|l| (l.seconds.ln(), l.relative_rmse.ln()))
        .collect();
    match (fit(&tail), levels.last()) {
        (Some(s), Some(last)) if s < -0.05 => {
            TimeToTarget::Extrapolated(last.seconds * (target / last.relative_rmse).powf(1.0 / s))
        }
        _ => TimeToTarget::Unknown,
    }
}

/// 1/(MSE·time) at the largest N, with the MSE relative to the exact value squared (so that
/// problems of different scale compare); `None` for an exact (zero-variance) estimator.
pub fn efficiency(levels: &[Level]) -> Option<f64> {
    let last = levels.last()?;
    let mse = last.relative_rmse * last.relative_rmse;
    (mse > 0.0).then(|| 1.0 / (mse * last.seconds))
}

/// Seconds in a readable unit.
pub fn seconds(t: f64) -> String {
    if t < 1e-6 {
        format!("{:.0} ns", t * 1e9)
    } else if t < 1e-3 {
        format!("{:.1} µs", t * 1e6)
    } else if t < 1.0 {
        format!("{:.2} ms", t * 1e3)
    } else {
        format!("{t:.2} s")
    }
}

/// One problem's measured series, for the report.
pub struct ProblemReport {
    /// The problem's name.
    pub name: String,
    /// File-name stem of its plots.
    pub slug: String,
    /// The exact value.
    pub exact: f64,
    /// A smooth Genz problem at d ≤ 5, where Owen Sobol must reach slope −1.3.
    pub smooth_low_dimensional: bool,
    /// Every configuration's series.
    pub series: Vec<Series>,
}

/// Markdown table of one problem.
pub fn problem_table(problem: &ProblemReport) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "### {}\n", problem.name);
    let _ = writeln!(
        out,
        "Exact value {:.17}. Plots: [RMSE vs N]({}_rmse_vs_n.svg), [RMSE vs time]({}_rmse_vs_time.svg).\n",
        problem.exact, problem.slug, problem.slug
    );
    let _ = writeln!(
        out,
        "| configuration | slope (N ≥ {FIT_FROM_N}) | slope (N ≥ 1024) | rel. RMSE at max N | time / estimate at max N | time to 10⁻³ rel. RMSE | efficiency 1/(relMSE·s) |"
    );
    let _ = writeln!(out, "|---|---|---|---|---|---|---|");
    for s in &problem.series {
        let last = s.levels.last();
        let _ = writeln!(
            out,
            "| {} | {} | {} | {} | {} | {} | {} |",
            s.config.name,
            slope(&s.levels).map_or("— (exact)".into(), |v| format!("{v:+.3}")),
            slope_from(&s.levels, 1024).map_or("—".into(), |v| format!("{v:+.3}")),
            last.map_or("—".into(), |l| format!(
                "{:.3e} (N = 2^{})",
                l.relative_rmse,
                l.n.trailing_zeros()
            )),
            last.map_or("—".into(), |l| seconds(l.seconds)),
            time_to_target(&s.levels).cell(),
            efficiency(&s.levels).map_or("∞ (exact)".into(), |e| format!("{e:.3e}")),
        );
    }
    out.push('\n');
    out
}

/// Every measured level as CSV: problem, configuration, N, RMSE, relative RMSE, seconds.
pub fn csv(problems: &[ProblemReport]) -> String {
    let mut out = String::from("problem,configuration,n,rmse,relative_rmse,seconds_per_estimate\n");
    for p in problems {
        for s in &p.series {
            for l in &s.levels {
                let _ = writeln!(
                    out,
                    "\"{}\",\"{}\",{},{:e},{:e},{:e}",
                    p.name, s.config.name, l.n, l.rmse, l.relative_rmse, l.seconds
                );
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn levels(rate: f64, seconds_per_sample: f64) -> Vec<Level> {
        (4..=16)
            .map(|k| {
                let n = 1u64 << k;
                let rmse = (n as f64).powf(rate);
                Level {
                    n,
                    rmse,
                    relative_rmse: rmse,
                    seconds: n as f64 * seconds_per_sample,
                }
            })
            .collect()
    }

    #[test]
    fn slope_recovers_an_exact_power_law() {
        for rate in [-0.5, -0.75, -1.5] {
            let fitted = slope(&levels(rate, 1e-8)).unwrap();
            assert!((fitted - rate).abs() <= 1e-12, "{fitted} vs {rate}");
        }
    }

    #[test]
    fn time_to_target_interpolates_and_extrapolates() {
        // RMSE = N^-1/2 reaches 1e-3 at N = 10⁶, beyond 2¹⁶: extrapolated to 10⁶ · 1 ns.
        match time_to_target(&levels(-0.5, 1e-9)) {
            TimeToTarget::Extrapolated(t) => assert!((t / 1e-3 - 1.0).abs() <= 1e-9, "{t}"),
            other => panic!("{other:?}"),
        }
        // RMSE = N^-1 reaches 1e-3 at N = 1000, between 2⁹ and 2¹⁰.
        match time_to_target(&levels(-1.0, 1e-9)) {
            TimeToTarget::Measured(t) => assert!((t / 1e-6 - 1.0).abs() <= 1e-9, "{t}"),
            other => panic!("{other:?}"),
        }
        let exact: Vec<Level> = levels(-1.0, 1e-9)
            .into_iter()
            .map(|l| Level {
                rmse: 0.0,
                relative_rmse: 0.0,
                ..l
            })
            .collect();
        assert_eq!(slope(&exact), None);
        assert_eq!(efficiency(&exact), None);
        assert_eq!(time_to_target(&exact), TimeToTarget::AtMost(16.0 * 1e-9));
    }
}
