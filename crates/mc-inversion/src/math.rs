//! f64 math through mc-core's kernels (its `sqrt` is correctly rounded, with or without `std`), never `std`'s
//! inherent methods, so that results are identical with and without `std`.

#[inline(always)]
pub(crate) fn sqrt(x: f64) -> f64 {
    mc_core::kernels::sqrt_f64(x)
}
#[inline(always)]
pub(crate) fn exp(x: f64) -> f64 {
    mc_core::kernels::exp_f64(x)
}
#[inline(always)]
pub(crate) fn exp_m1(x: f64) -> f64 {
    mc_core::kernels::exp_m1_f64(x)
}
#[inline(always)]
pub(crate) fn ln_1p(x: f64) -> f64 {
    mc_core::kernels::ln_1p_f64(x)
}

/// `min(x, 1 − 2⁻⁵³)`; NaN propagates.
#[inline(always)]
pub(crate) fn below_one(x: f64) -> f64 {
    <f64 as mc_core::Float>::clamp_below_one(x)
}

/// Clamps to `[lo, hi]`; NaN propagates.
#[inline(always)]
pub(crate) fn clamp(x: f64, lo: f64, hi: f64) -> f64 {
    if x < lo {
        lo
    } else if x > hi {
        hi
    } else {
        x
    }
}

/// The root `t ∈ [0, 1]` of the CDF of the density proportional to `(1 − t)·a + t·b` on
/// `[0, 1]` at level `r ∈ [0, 1)`, with `a, b ≥ 0`, not both 0.
///
/// The quadratic `(b − a)/2·t² + a·t − r·(a + b)/2 = 0` is solved without cancellation, and so
/// that every rounded operation is monotone in `r` (stratified and QMC inputs rely on
/// `sample` never stepping back):
/// - decreasing or flat density (`b ≤ a`): `t = r(a + b) / (a + √((1 − r)a² + r·b²))`, which
///   gives `t = r` for `a = b` and has no 0/0;
/// - increasing density (`b > a`): the same root divided through by `r`,
///   `t = (a + b)·K / (a·σ + √(σ·(a²σ + (b² − a²)·K)))` with `σ = K/r`. Every operation is
///   then non-decreasing in σ, so `t` is non-decreasing in `r`, and all terms are positive.
///   `K = 1`, or `K = 2⁻⁶⁰⁰` for `r < 2⁻⁵⁰⁰` so that `σ²` cannot overflow; a power of two
///   scales every rounded step exactly, so both give the same bits where both are normal.
#[inline]
pub(crate) fn invert_linear(r: f64, a: f64, b: f64) -> f64 {
    let scale = if a > b { a } else { b };
    let (a, b) = (a / scale, b / scale);
    if b > a {
        if r <= 0.0 {
            return 0.0;
        }
        // 2⁻⁵⁰⁰ and 2⁻⁶⁰⁰, exact powers of two.
        let k = if r >= f64::from_bits(0x20b0_0000_0000_0000) {
            1.0
        } else {
            f64::from_bits(0x1a70_0000_0000_0000)
        };
        let sigma = k / r;
        let denominator = a * sigma + sqrt(sigma * (a * a * sigma + (b * b - a * a) * k));
        return clamp((a + b) * k / denominator, 0.0, 1.0);
    }
    let denominator = a + sqrt((1.0 - r) * a * a + r * b * b);
    if denominator == 0.0 {
        return 0.0;
    }
    clamp(r * (a + b) / denominator, 0.0, 1.0)
}

/// The CDF at `t ∈ [0, 1]` of the density proportional to `(1 − t)·a + t·b`:
/// `t·(a(2 − t) + b·t)/(a + b)`.
#[inline]
pub(crate) fn linear_cdf(t: f64, a: f64, b: f64) -> f64 {
    let scale = if a > b { a } else { b };
    let (a, b) = (a / scale, b / scale);
    clamp(t * (a * (2.0 - t) + b * t) / (a + b), 0.0, 1.0)
}

/// The value between `good` (where `ok` holds) and `bad` (where it does not) nearest `bad` for
/// which `ok` still holds, by bisection, assuming `ok` holds on an interval around `good`.
/// The interval halves each step, so this ends within about 1100 steps even across zero in
/// f64 (a few dozen in practice); it runs only when rounding crossed a boundary.
pub(crate) fn bisect<F: mc_core::Float>(mut good: F, mut bad: F, ok: impl Fn(F) -> bool) -> F {
    for _ in 0..2200 {
        let mid = good * F::HALF + bad * F::HALF;
        if mid == good || mid == bad || !mid.is_finite() {
            break;
        }
        if ok(mid) {
            good = mid;
        } else {
            bad = mid;
        }
    }
    good
}
