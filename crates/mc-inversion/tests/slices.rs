//! `sample_slice` returns exactly what `sample` returns, bit for bit, for every sampler of
//! mc-inversion in f32 and f64, on uniforms that include the edges 0 and `ONE_MINUS_EPSILON`;
//! a length mismatch is a typed error that leaves the output untouched.

use mc_core::{Float, Sampler, SliceLengthMismatch, Vector2};
use mc_inversion::{
    AliasTable, Exponential, Linear, PiecewiseConstant1D, PiecewiseConstant2D, PiecewiseLinear1D,
    PowerLaw, Tent, TruncatedExponential,
};

/// 4096 uniforms on a lattice, then the edges and the neighbours of ½.
fn uniforms<F: Float>() -> Vec<F> {
    let mut u: Vec<F> = (0..4096).map(|i| F::from_f64(i as f64 / 4096.0)).collect();
    u.extend([
        F::ONE_MINUS_EPSILON,
        F::ZERO.next_up(),
        F::from_f64(1e-30),
        F::HALF.next_up(),
        F::HALF.next_down(),
        F::ONE_MINUS_EPSILON.next_down(),
    ]);
    u
}

fn check_scalar<F: Float, P: Copy + Default + PartialEq + core::fmt::Debug>(
    name: &str,
    sampler: &impl Sampler<F, Uniform = F, Point = P>,
    bits: impl Fn(P) -> u64,
) {
    let u = uniforms::<F>();
    let mut out = vec![P::default(); u.len()];
    sampler.sample_slice(&u, &mut out).unwrap();
    for (&ui, &x) in u.iter().zip(&out) {
        assert_eq!(
            bits(x),
            bits(sampler.sample(ui)),
            "{name} ({}) at u = {ui:e}",
            F::NAME
        );
    }
    let mut short = vec![P::default(); 3];
    assert_eq!(
        sampler.sample_slice(&u, &mut short),
        Err(SliceLengthMismatch::check(u.len(), 3).unwrap_err())
    );
    assert!(
        short.iter().all(|&x| x == P::default()),
        "{name}: output touched on error"
    );
}

fn float_bits<F: Float>(x: F) -> u64 {
    x.into_f64().to_bits()
}

fn every_sampler<F: Float>() {
    let f = F::from_f64;
    for rate in [1e-3, 1.0, 2.5, 1e6] {
        check_scalar(
            "Exponential",
            &Exponential::<F>::new(f(rate)).unwrap(),
            float_bits::<F>,
        );
    }
    for (rate, max) in [(0.0, 1.0), (1e-12, 3.0), (1.0, 2.0), (50.0, 1.0)] {
        check_scalar(
            "TruncatedExponential",
            &TruncatedExponential::<F>::new(f(rate), f(max)).unwrap(),
            float_bits::<F>,
        );
    }
    for exponent in [0.2, 0.5, 1.0, 2.0, 3.7, 1e3] {
        check_scalar(
            "PowerLaw",
            &PowerLaw::<F>::new(f(exponent)).unwrap(),
            float_bits::<F>,
        );
    }
    for (a, b) in [(1.0, 1.0), (0.0, 1.0), (3.0, 0.5)] {
        check_scalar(
            "Linear",
            &Linear::<F>::new(f(a), f(b)).unwrap(),
            float_bits::<F>,
        );
    }
    check_scalar("Tent", &Tent::<F>::new(f(0.5)).unwrap(), float_bits::<F>);
    let values: Vec<F> = [0.0, 3.0, 1.0, 0.0, 2.5, 1e-6].map(f).to_vec();
    check_scalar(
        "PiecewiseConstant1D",
        &PiecewiseConstant1D::new(&values, f(-1.0), f(2.0)).unwrap(),
        float_bits::<F>,
    );
    check_scalar(
        "PiecewiseLinear1D",
        &PiecewiseLinear1D::new(&values, f(0.0), f(1.0)).unwrap(),
        float_bits::<F>,
    );
    check_scalar(
        "AliasTable",
        &AliasTable::new(&values).unwrap(),
        |i: usize| i as u64,
    );
}

#[test]
fn slices_equal_scalar_samples_f32() {
    every_sampler::<f32>();
}

#[test]
fn slices_equal_scalar_samples_f64() {
    every_sampler::<f64>();
}

#[test]
fn two_dimensional_table_slices_equal_scalar_samples() {
    let values: Vec<f64> = (0..12).map(|i| (i % 5) as f64).collect();
    let table = PiecewiseConstant2D::new(&values, 4, 3, [0.0, 0.0], [1.0, 2.0]).unwrap();
    let u: Vec<[f64; 2]> = uniforms::<f64>()
        .iter()
        .zip(uniforms::<f64>().iter().rev())
        .map(|(&a, &b)| [a, b])
        .collect();
    let mut out = vec![mc_core::glam::DVec2::ZERO; u.len()];
    table.sample_slice(&u, &mut out).unwrap();
    for (ui, p) in u.iter().zip(&out) {
        let q = table.sample(*ui);
        assert_eq!(
            [p.x().to_bits(), p.y().to_bits()],
            [q.x().to_bits(), q.y().to_bits()]
        );
    }
}
