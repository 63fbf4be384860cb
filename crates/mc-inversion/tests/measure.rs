//! Prints the measured accuracy table of the crate docs:
//! `cargo test -p mc-inversion --release --test measure -- --ignored --nocapture`.
//!
//! For each sampler and precision, over the edge uniforms and the grid `k/2¹⁶`:
//! - the largest round-trip error `|invert(sample(u)) − u|` in units of `ε_F + p(x)·ulp(x)`,
//!   and in raw `ε_F`;
//! - for f32, the largest distance in ulps of `sample(u)` from the f64 sampler's value
//!   (correctly rounded to f32 first).

mod common;

use common::{continuous_cases, roundtrip_errors, uniform_grid};
use mc_core::Float;

fn roundtrips<F: Float>() -> Vec<(&'static str, f64, f64)> {
    let us = uniform_grid::<F>();
    continuous_cases::<F>()
        .iter()
        .map(|case| {
            let mut worst = (0.0f64, 0.0f64);
            for &u in &us {
                let (n, r, _) = roundtrip_errors(case.sampler.as_ref(), u);
                worst = (worst.0.max(n), worst.1.max(r));
            }
            (case.name, worst.0, worst.1)
        })
        .collect()
}

/// Steps back between adjacent inputs: for 2¹⁶ starts `k/2¹⁶`, the next 256 floats after each.
/// Returns (violations, the largest step back in ulps of the sample).
fn monotonicity<F: Float>(case: &common::Case<F>) -> (usize, u64) {
    let mut violations = 0;
    let mut worst = 0;
    for k in 0..1u32 << 16 {
        let mut u = F::from_f64(k as f64 / 65536.0);
        let mut previous = case.sampler.sample(u);
        for _ in 0..256 {
            u = u.next_up();
            if u >= F::ONE {
                break;
            }
            let x = case.sampler.sample(u);
            if x < previous {
                violations += 1;
                worst = worst.max(mc_core::ulp::ulp_distance(x, previous));
            }
            previous = x;
        }
    }
    (violations, worst)
}

#[test]
#[ignore = "prints the monotonicity table; run in release with --nocapture"]
fn print_monotonicity_table() {
    println!(
        "| sampler | f32 steps back (count / worst ulps) | f64 steps back (count / worst ulps) |"
    );
    println!("|---|---|---|");
    for (single, double) in continuous_cases::<f32>()
        .iter()
        .zip(&continuous_cases::<f64>())
    {
        let (a, b) = (monotonicity(single), monotonicity(double));
        println!(
            "| {} | {} / {} | {} / {} |",
            single.name, a.0, a.1, b.0, b.1
        );
    }
}

#[test]
#[ignore = "prints the accuracy table; run in release with --nocapture"]
fn print_accuracy_table() {
    let us = uniform_grid::<f32>();
    let singles = continuous_cases::<f32>();
    let doubles = continuous_cases::<f64>();
    let r32 = roundtrips::<f32>();
    let r64 = roundtrips::<f64>();
    println!(
        "| sampler | f32 sample vs f64 (ulps) | f32 round trip (res / ε) | f64 round trip (res / ε) |"
    );
    println!("|---|---|---|---|");
    for (k, (single, double)) in singles.iter().zip(&doubles).enumerate() {
        let mut worst = 0u64;
        for &u in &us {
            let x = single.sampler.sample(u);
            let reference = double.sampler.sample(u as f64);
            worst = worst.max(mc_core::ulp::ulps_from_reference(x, reference));
        }
        let (a, b) = (&r32[k], &r64[k]);
        println!(
            "| {} | {} | {:.2} / {:.2} | {:.2} / {:.2} |",
            single.name, worst, a.1, a.2, b.1, b.2
        );
    }
}

#[test]
#[ignore = "prints the 2D and alias figures; run in release with --nocapture"]
fn print_table_figures() {
    use mc_core::{Sampler, Vector2};
    use mc_inversion::{AliasTable, DiscreteSampler, PiecewiseConstant2D};
    #[rustfmt::skip]
    let values = [
        0.0, 0.0, 0.0, 0.0, 0.0,
        1.0, 0.0, 2.0, 0.0, 3.0,
        0.0, 0.0, 7.0, 0.0, 0.5,
        4.0, 0.0, 0.0, 1e-6, 0.0,
    ];
    let v32: Vec<f32> = values.iter().map(|&v| v as f32).collect();
    let v64: Vec<f64> = v32.iter().map(|&v| v as f64).collect();
    let m32 = PiecewiseConstant2D::<f32>::new(&v32, 5, 4, [-2.0, 1.0], [3.0, 5.0]).unwrap();
    let m64 = PiecewiseConstant2D::<f64>::new(&v64, 5, 4, [-2.0, 1.0], [3.0, 5.0]).unwrap();
    let g32: Vec<f32> = uniform_grid::<f32>().into_iter().step_by(64).collect();
    let (mut ulps, mut rt32, mut rt64) = (0u64, 0.0f64, 0.0f64);
    for &a in &g32 {
        for &b in &g32 {
            let p = m32.sample([a, b]);
            let q = m64.sample([a as f64, b as f64]);
            ulps = ulps.max(mc_core::ulp::ulps_from_reference(p.x(), q.x()));
            ulps = ulps.max(mc_core::ulp::ulps_from_reference(p.y(), q.y()));
            let back = m32.invert(p);
            rt32 = rt32.max(((back[0] - a).abs().max((back[1] - b).abs()) / f32::EPSILON) as f64);
            let back = m64.invert(q);
            rt64 =
                rt64.max((back[0] - a as f64).abs().max((back[1] - b as f64).abs()) / f64::EPSILON);
        }
    }
    println!("| PiecewiseConstant2D 5×4 with zeros | {ulps} | raw ε {rt32:.2} | raw ε {rt64:.2} |");
    let w: Vec<f32> = [0.0, 0.0, 1.0, 0.0, 0.0, 2.0, 0.0, 3.0, 0.0, 0.0, 0.37, 11.0].to_vec();
    let a32 = AliasTable::<f32>::new(&w).unwrap();
    let w64: Vec<f64> = w.iter().map(|&v| v as f64).collect();
    let a64 = AliasTable::<f64>::new(&w64).unwrap();
    let total: f64 = w64.iter().sum();
    let mut pmf_ulps = 0;
    for (i, &wi) in w64.iter().enumerate() {
        pmf_ulps = pmf_ulps.max(mc_core::ulp::ulps_from_reference(a32.pmf(i), wi / total));
    }
    let mut remaining_ulps = 0;
    for &u in &uniform_grid::<f32>() {
        let (d, e) = (a32.sample_discrete(u), a64.sample_discrete(u as f64));
        assert_eq!(d.index, e.index);
        remaining_ulps = remaining_ulps.max(mc_core::ulp::ulps_from_reference(
            d.remaining_u,
            e.remaining_u,
        ));
    }
    println!(
        "| AliasTable (12 weights, 7 zero) | pmf {pmf_ulps}, remaining u {remaining_ulps} | | |"
    );
}
