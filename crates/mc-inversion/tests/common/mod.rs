//! Shared checks of a continuous sampler, generic over the float type. The list of every
//! continuous sampler they run on is the catalogue's (`xtask/src/catalogue/`): its tests
//! (`xtask/src/catalogue/continuous_checks.rs`) include this file, and this crate's tests run
//! the same checks on their own per-sampler cases.
#![allow(dead_code)]

use mc_core::Float;
use mc_inversion::ContinuousSampler;
use std::sync::Arc;

/// A named continuous sampler with its stated round-trip bound.
pub struct Case<F: Float> {
    pub name: String,
    pub sampler: Arc<dyn ContinuousSampler<F>>,
    /// `|invert(sample(u)) − u| ≤ bound · (ε_F + p(x)·ulp(x))` where ε_F = 2⁻²³ (f32) or 2⁻⁵² (f64).
    pub roundtrip_eps: f64,
}

/// The edge uniforms plus a dense grid `k/2¹⁶`, sorted.
pub fn uniform_grid<F: Float>() -> Vec<F> {
    let mut us: Vec<F> = (0..1u32 << 16)
        .map(|k| F::from_f64(k as f64 / 65536.0))
        .collect();
    let mut extra = vec![
        F::ONE_MINUS_EPSILON,
        F::ONE_MINUS_EPSILON.next_down(),
        F::ONE_MINUS_EPSILON.next_down().next_down(),
        F::min_positive_value(),
        F::from_f64(1e-30),
        F::from_f64(1e-10),
        F::epsilon(),
        F::HALF.next_down(),
        F::HALF.next_up(),
        F::from_f64(1.0 / 3.0),
        F::from_f64(2.0 / 3.0),
    ];
    us.append(&mut extra);
    us.sort_by(|a, b| a.partial_cmp(b).unwrap());
    us.dedup();
    us
}

/// The spacing of `F` at `x`.
pub fn spacing<F: Float>(x: F) -> f64 {
    let a = x.abs();
    (a.next_up().into_f64() - a.into_f64()).abs()
}

/// The round-trip error `|invert(sample(u)) − u|` in units of the resolution the sample can
/// carry, `ε_F + p(x)·ulp(x)`: rounding `x` to `F` alone moves `P(x)` by up to
/// `p(x)·ulp(x)/2`, and the uniform itself is known to `ε_F`. Also the raw error in `ε_F`
/// and the ulp distance.
pub fn roundtrip_errors<F: Float>(s: &dyn ContinuousSampler<F>, u: F) -> (f64, f64, u64) {
    let x = s.sample(u);
    let back = s.invert(x);
    if back.is_nan() {
        return (f64::INFINITY, f64::INFINITY, u64::MAX);
    }
    let eps = F::epsilon().into_f64();
    let raw = (back.into_f64() - u.into_f64()).abs();
    let resolution = eps + s.pdf(x).into_f64() * spacing(x);
    (
        raw / resolution,
        raw / eps,
        mc_core::ulp::ulp_distance(back, u),
    )
}

/// [`roundtrip_errors`]'s first figure with its ulp distance.
pub fn roundtrip_error<F: Float>(s: &dyn ContinuousSampler<F>, u: F) -> (f64, u64) {
    let (normalized, _, ulps) = roundtrip_errors(s, u);
    (normalized, ulps)
}

/// The sampler invariants at one `u`.
pub fn check_point<F: Float>(case: &Case<F>, u: F) {
    let s = case.sampler.as_ref();
    let name = &case.name;
    let x = s.sample(u);
    let (lo, hi) = s.support();
    assert!(x.is_finite(), "{name} [{}]: sample({u:e}) = {x:e}", F::NAME);
    assert!(
        lo <= x && x <= hi,
        "{name} [{}]: sample({u:e}) = {x:e} outside [{lo:e}, {hi:e}]",
        F::NAME
    );
    let pdf = s.pdf(x);
    assert!(
        pdf > F::ZERO && pdf.is_finite(),
        "{name} [{}]: pdf(sample({u:e}) = {x:e}) = {pdf:e}",
        F::NAME
    );
    let (x2, pdf2) = s.sample_with_pdf(u);
    assert!(
        x2 == x && pdf2 == pdf,
        "{name} [{}]: sample_with_pdf({u:e}) = ({x2:e}, {pdf2:e}) vs ({x:e}, {pdf:e})",
        F::NAME
    );
    let back = s.invert(x);
    assert!(
        back >= F::ZERO && back < F::ONE,
        "{name} [{}]: invert({x:e}) = {back:e}",
        F::NAME
    );
    let (err, _) = roundtrip_error(s, u);
    assert!(
        err <= case.roundtrip_eps,
        "{name} [{}]: round trip at u = {u:e}: {err} ε > {}",
        F::NAME,
        case.roundtrip_eps
    );
    let c = s.cdf(x);
    assert!(
        c >= F::ZERO && c <= F::ONE,
        "{name} [{}]: cdf({x:e}) = {c:e}",
        F::NAME
    );
}

/// Midpoint-rule integral of the pdf over the support (or up to 60 means for the exponential).
pub fn integrate_pdf<F: Float>(s: &dyn ContinuousSampler<F>, upper_if_infinite: f64) -> f64 {
    let (lo, hi) = s.support();
    let (lo, hi) = (
        lo.into_f64(),
        if hi.is_finite() {
            hi.into_f64()
        } else {
            upper_if_infinite
        },
    );
    let n = 200_000;
    let h = (hi - lo) / n as f64;
    (0..n)
        .map(|k| s.pdf(F::from_f64(lo + (k as f64 + 0.5) * h)).into_f64() * h)
        .sum()
}
