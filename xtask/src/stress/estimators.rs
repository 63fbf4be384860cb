//! Estimator torture: mc-estimate's `Accumulator` on the inputs that broke Cuba and Mitsuba 2.
//!
//! - Data offset by 10¹² (Cuba's E\[x²\] − E\[x\]² goes negative at 10⁸): variance and mean
//!   against an exact two-pass reference on the exact deviations.
//! - 10⁹ samples of one constant into one accumulator (10⁸ in `--quick`): the mean is the
//!   constant exactly and the variance exactly 0; 10⁹ f32 uniforms `k·2⁻²⁴` into one
//!   accumulator: the mean against the exact integer sum (Mitsuba 2 #82: f32 accumulation
//!   drifts), next to what naive f32 summation gives.
//! - Injected NaN and ±∞: counted exactly, kept out of the mean, reported by `estimate()`.
//! - A merge tree of 10⁴ accumulators of uneven sizes (empty ones included) against one
//!   sequential accumulator.

use std::thread;

use mc_estimate::Accumulator;
use mc_rng::Pcg32;

use super::report::Report;

fn relative(a: f64, b: f64) -> f64 {
    if a == b {
        0.0
    } else {
        (a - b).abs() / b.abs().max(f64::MIN_POSITIVE)
    }
}

fn offsets(report: &mut Report) {
    let mut rng = Pcg32::new(2026, 9);
    let n = 1_000_000;
    let group = "estimator";
    for offset in [1e8, 1e12] {
        let mut acc = Accumulator::new();
        let mut deviations = Vec::with_capacity(n);
        for _ in 0..n {
            let x: f64 = offset + rng.uniform::<f64>();
            acc.push(x);
            // Exact: x and the offset are within a factor of 2 (Sterbenz).
            deviations.push(x - offset);
        }
        let mean_dev = deviations.iter().sum::<f64>() / n as f64;
        let m2: f64 = deviations
            .iter()
            .map(|d| (d - mean_dev) * (d - mean_dev))
            .sum();
        let variance = m2 / (n - 1) as f64;
        let variance_error = relative(acc.sample_variance(), variance);
        let mean_error = (acc.mean() - (offset + mean_dev)).abs() / offset;
        report.add(
            group,
            format!("Accumulator, 10⁶ uniforms + {offset:e}"),
            "variance, relative to two-pass",
            format!(
                "{variance_error:.2e} (variance {:.6})",
                acc.sample_variance()
            ),
            "",
            "1e-5",
            n as u64,
            u64::from(!(variance_error <= 1e-5 && acc.sample_variance() > 0.0)),
        );
        report.add(
            group,
            format!("Accumulator, 10⁶ uniforms + {offset:e}"),
            "mean, relative",
            format!("{mean_error:.2e}"),
            "",
            "1e-13",
            n as u64,
            u64::from(!(mean_error <= 1e-13)),
        );
    }
}

fn billions(quick: bool, threads: usize, report: &mut Report) {
    let n: u64 = if quick { 100_000_000 } else { 1_000_000_000 };
    let group = "estimator";
    let constant = 0.1f64;
    let constant_f32 = f64::from(0.1f32);
    let constant_run = move |c: f64| {
        let mut acc = Accumulator::new();
        for _ in 0..n {
            acc.push(c);
        }
        acc
    };
    let drift_run = move || {
        // f32 uniforms k·2⁻²⁴: their exact sum is an integer sum.
        let mut rng = Pcg32::new(7, 11);
        let mut acc = Accumulator::new();
        let mut exact: u128 = 0;
        let mut naive = 0.0f32;
        for _ in 0..n {
            let u: f32 = rng.uniform();
            exact += u128::from((u * 16_777_216.0) as u32);
            naive += u;
            acc.push(f64::from(u));
        }
        (acc, exact, naive)
    };
    let (a, b, (drift, exact, naive)) = if threads >= 2 {
        thread::scope(|s| {
            let h1 = s.spawn(move || (constant_run(constant), constant_run(constant_f32)));
            let h2 = s.spawn(drift_run);
            let (a, b) = h1.join().expect("constant thread");
            (a, b, h2.join().expect("drift thread"))
        })
    } else {
        (
            constant_run(constant),
            constant_run(constant_f32),
            drift_run(),
        )
    };
    for (name, acc, c) in [
        ("0.1 (f64)", &a, constant),
        ("0.1f32 widened", &b, constant_f32),
    ] {
        let ok = acc.mean() == c && acc.sample_variance() == 0.0 && acc.count() == n;
        report.add(
            group,
            format!("Accumulator, {n} × {name}"),
            "mean exact, variance exactly 0",
            format!(
                "mean − c = {:e}, variance {:e}",
                acc.mean() - c,
                acc.sample_variance()
            ),
            "",
            "0",
            n,
            u64::from(!ok),
        );
    }
    let exact_mean = exact as f64 / 16_777_216.0 / n as f64;
    let drift_error = relative(drift.mean(), exact_mean);
    let naive_error = relative(f64::from(naive) / n as f64, exact_mean);
    report.add(
        group,
        format!("Accumulator, {n} f32 uniforms (PCG32)"),
        "mean vs exact integer sum, relative",
        format!("{drift_error:.2e} (naive f32 sum: {naive_error:.2e})"),
        "",
        "1e-12",
        n,
        u64::from(!(drift_error <= 1e-12)),
    );
}

fn non_finite(report: &mut Report) {
    let mut acc = Accumulator::new();
    let mut finite = Accumulator::new();
    let (mut nans, mut infinities) = (0u64, 0u64);
    let mut rng = Pcg32::new(3, 3);
    for i in 0..1_000_000u64 {
        let x = if i % 997 == 0 {
            nans += 1;
            f64::NAN
        } else if i % 1009 == 0 {
            infinities += 1;
            if i % 2 == 0 {
                f64::INFINITY
            } else {
                f64::NEG_INFINITY
            }
        } else {
            let v = rng.uniform::<f64>();
            finite.push(v);
            v
        };
        acc.push(x);
    }
    let estimate = acc.to_estimate();
    let ok = acc.nan_count() == nans
        && acc.infinite_count() == infinities
        && estimate.non_finite == nans + infinities
        && acc.mean() == finite.mean()
        && acc.sample_variance() == finite.sample_variance()
        && estimate.value.is_finite();
    report.add(
        "estimator",
        "Accumulator, 10⁶ samples with NaN every 997th, ±∞ every 1009th",
        "counted, reported, kept out of the mean",
        format!(
            "{} NaN, {} ±∞ counted ({} and {} injected); estimate.non_finite = {}",
            acc.nan_count(),
            acc.infinite_count(),
            nans,
            infinities,
            estimate.non_finite
        ),
        "",
        "exact",
        1_000_000,
        u64::from(!ok),
    );
}

fn merge_tree(report: &mut Report) {
    let mut rng = Pcg32::new(99, 1);
    let count = 10_000usize;
    let mut parts = Vec::with_capacity(count);
    let mut sequential = Accumulator::new();
    for k in 0..count {
        let mut acc = Accumulator::new();
        let size = match k % 10 {
            0 => 0,
            1 => 1,
            _ => (rng.next_u32() % 300) as usize,
        };
        for _ in 0..size {
            let x = 1e6 + 3.0 * rng.uniform::<f64>();
            acc.push(x);
            sequential.push(x);
        }
        if k % 1000 == 7 {
            acc.push(f64::NAN);
            sequential.push(f64::NAN);
        }
        parts.push(acc);
    }
    // Pairwise tree.
    while parts.len() > 1 {
        parts = parts
            .chunks(2)
            .map(|pair| {
                let mut a = pair[0].clone();
                if let Some(b) = pair.get(1) {
                    a.merge(b);
                }
                a
            })
            .collect();
    }
    let tree = &parts[0];
    let mean_error = relative(tree.mean(), sequential.mean());
    let variance_error = relative(tree.sample_variance(), sequential.sample_variance());
    let ok = tree.count() == sequential.count()
        && tree.nan_count() == sequential.nan_count()
        && mean_error <= 1e-15
        && variance_error <= 1e-10;
    report.add(
        "estimator",
        format!(
            "merge tree of {count} accumulators ({} samples, offset 1e6)",
            sequential.count()
        ),
        "equals the sequential run",
        format!(
            "mean {mean_error:.2e}, variance {variance_error:.2e} relative; counts {} = {}",
            tree.count(),
            sequential.count()
        ),
        "",
        "1e-15 / 1e-10",
        count as u64,
        u64::from(!ok),
    );
}

/// Runs every estimator check and appends the rows.
pub fn run(quick: bool, threads: usize, report: &mut Report) {
    offsets(report);
    billions(quick, threads, report);
    non_finite(report);
    merge_tree(report);
}
