//! Shared test cases and checks, generic over the float type.
#![allow(dead_code)]

use mc_core::Float;
use mc_inversion::{
    ContinuousSampler, Exponential, Linear, PiecewiseConstant1D, PiecewiseLinear1D, Tent,
    TruncatedExponential,
};

/// A named continuous sampler with its stated round-trip bound.
pub struct Case<F: Float> {
    pub name: &'static str,
    pub sampler: Box<dyn ContinuousSampler<F>>,
    /// `|invert(sample(u)) − u| ≤ bound · (ε_F + p(x)·ulp(x))` where ε_F = 2⁻²³ (f32) or 2⁻⁵² (f64).
    pub roundtrip_eps: f64,
}

/// Parameters go through f32 first, so that the f32 and f64 cases are the same distribution
/// and the f64 one is a reference for the f32 one.
fn f<F: Float>(x: f64) -> F {
    F::from_f64(x as f32 as f64)
}

fn fs<F: Float>(xs: &[f64]) -> Vec<F> {
    xs.iter().map(|&x| f(x)).collect()
}

/// Every continuous sampler of the crate, with parameters from ordinary to extreme.
pub fn continuous_cases<F: Float>() -> Vec<Case<F>> {
    let mut cases: Vec<Case<F>> = Vec::new();
    macro_rules! case {
        ($name:expr, $bound:expr, $s:expr) => {
            cases.push(Case {
                name: $name,
                sampler: Box::new($s.unwrap()),
                roundtrip_eps: $bound,
            })
        };
    }
    case!("Exponential(1)", 2.0, Exponential::<F>::new(F::ONE));
    case!("Exponential(1e-3)", 2.0, Exponential::<F>::new(f(1e-3)));
    case!("Exponential(37.5)", 2.0, Exponential::<F>::new(f(37.5)));
    case!("Exponential(1e30)", 2.0, Exponential::<F>::new(f(1e30)));
    case!(
        "TruncatedExponential(1, 2)",
        2.0,
        TruncatedExponential::<F>::new(F::ONE, F::TWO)
    );
    case!(
        "TruncatedExponential(0, 3)",
        2.0,
        TruncatedExponential::<F>::new(F::ZERO, f(3.0))
    );
    case!(
        "TruncatedExponential(1e-12, 5)",
        2.0,
        TruncatedExponential::<F>::new(f(1e-12), f(5.0))
    );
    case!(
        "TruncatedExponential(1e-9, 1)",
        2.0,
        TruncatedExponential::<F>::new(f(1e-9), F::ONE)
    );
    case!(
        "TruncatedExponential(50, 1)",
        2.0,
        TruncatedExponential::<F>::new(f(50.0), F::ONE)
    );
    case!("Linear(1, 1)", 2.0, Linear::<F>::new(F::ONE, F::ONE));
    case!("Linear(0, 1)", 2.0, Linear::<F>::new(F::ZERO, F::ONE));
    case!("Linear(1, 0)", 2.0, Linear::<F>::new(F::ONE, F::ZERO));
    case!("Linear(0.3, 5)", 2.0, Linear::<F>::new(f(0.3), f(5.0)));
    case!("Linear(1e-30, 1)", 2.0, Linear::<F>::new(f(1e-30), F::ONE));
    case!("Tent(1)", 2.0, Tent::<F>::new(F::ONE));
    case!("Tent(1e-3)", 2.0, Tent::<F>::new(f(1e-3)));
    case!("Tent(1e4)", 2.0, Tent::<F>::new(f(1e4)));
    case!(
        "PiecewiseConstant1D[1,2,3] on [0,1]",
        4.0,
        PiecewiseConstant1D::<F>::new(&fs(&[1.0, 2.0, 3.0]), F::ZERO, F::ONE)
    );
    case!(
        "PiecewiseConstant1D[0,0,1,0,2,0,0] on [-1,2]",
        4.0,
        PiecewiseConstant1D::<F>::new(&fs(&[0.0, 0.0, 1.0, 0.0, 2.0, 0.0, 0.0]), -F::ONE, F::TWO)
    );
    case!(
        "PiecewiseConstant1D[5] on [0,1e-3]",
        4.0,
        PiecewiseConstant1D::<F>::new(&fs(&[5.0]), F::ZERO, f(1e-3))
    );
    case!(
        "PiecewiseConstant1D[1e-20,1,1e10,0,7] on [10,20]",
        4.0,
        PiecewiseConstant1D::<F>::new(&fs(&[1e-20, 1.0, 1e10, 0.0, 7.0]), f(10.0), f(20.0))
    );
    case!(
        "PiecewiseLinear1D[0,1,0] on [0,2]",
        4.0,
        PiecewiseLinear1D::<F>::new(&fs(&[0.0, 1.0, 0.0]), F::ZERO, F::TWO)
    );
    case!(
        "PiecewiseLinear1D[1,1] on [-3,-1]",
        4.0,
        PiecewiseLinear1D::<F>::new(&fs(&[1.0, 1.0]), f(-3.0), -F::ONE)
    );
    case!(
        "PiecewiseLinear1D[0,0,1,3,0,0] on [0,5]",
        4.0,
        PiecewiseLinear1D::<F>::new(&fs(&[0.0, 0.0, 1.0, 3.0, 0.0, 0.0]), F::ZERO, f(5.0))
    );
    case!(
        "PiecewiseLinear1D[2,1e-5,3,3,0] on [0,1]",
        4.0,
        PiecewiseLinear1D::<F>::new(&fs(&[2.0, 1e-5, 3.0, 3.0, 0.0]), F::ZERO, F::ONE)
    );
    cases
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
    let name = case.name;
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
