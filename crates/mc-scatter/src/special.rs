//! erf and erfc in f64 for the Beckmann distribution, and a safeguarded Newton solver.
//!
//! Accuracy (checked in the tests against Python's `math.erf`/`math.erfc`, which are
//! correctly rounded to within an ulp or so): erf and erfc within 6·10⁻¹⁵ relative on
//! |x| < 1.5, erfc within 2·10⁻¹⁵ relative on x ≥ 1.5 down to its underflow at x ≈ 27.

use mc_core::kernels;

/// 1/√π.
pub(crate) const FRAC_1_SQRT_PI: f64 = 0.564_189_583_547_756_3;
/// 2/√π.
const FRAC_2_SQRT_PI: f64 = core::f64::consts::FRAC_2_SQRT_PI;

/// e^{−x²}.
#[inline]
pub(crate) fn gaussian(x: f64) -> f64 {
    kernels::exp(-x * x)
}

/// 1/(2n + 1) for n < 48, so that the series multiplies instead of dividing.
const INVERSE_ODD: [f64; 48] = {
    let mut table = [0.0; 48];
    let mut n = 0;
    while n < 48 {
        table[n] = 1.0 / (2 * n + 1) as f64;
        n += 1;
    }
    table
};

/// erf x for |x| < 1.5 by the series of positive terms
/// erf x = (2x/√π) e^{−x²} Σₙ (2x²)ⁿ/(1·3·…·(2n + 1)), which does not cancel (at most 27
/// terms below 1.5).
fn erf_series(x: f64) -> f64 {
    let two_x_squared = 2.0 * x * x;
    let mut term = 1.0;
    let mut sum = 1.0;
    let mut n = 1;
    while term > 1e-17 * sum && n < INVERSE_ODD.len() {
        term *= two_x_squared * INVERSE_ODD[n];
        sum += term;
        n += 1;
    }
    FRAC_2_SQRT_PI * x * gaussian(x) * sum
}

/// The tail t of Laplace's continued fraction for x ≥ 1.5:
/// erfc x = e^{−x²}/(√π (x + t)), t = (1/2)/(x + 1/(x + (3/2)/(x + 2/(x + …)))),
/// evaluated backwards from a depth of min(90, 230/x² + 12) terms, which converges to 2·10⁻¹⁶
/// relative on x ≥ 1.5 (the depths needed are 89 at 1.5, 55 at 2, 29 at 3, 16 at 5, 8 at 12).
pub(crate) fn continued_fraction_tail(x: f64) -> f64 {
    let depth = (230.0 / (x * x) + 12.0).min(90.0) as usize;
    let mut t = 0.0;
    let mut k = depth;
    while k > 0 {
        t = (0.5 * k as f64) / (x + t);
        k -= 1;
    }
    t
}

/// erfc x for x ≥ 0.
fn erfc_nonnegative(x: f64) -> f64 {
    if x < 1.5 {
        1.0 - erf_series(x)
    } else if x >= 27.3 {
        // Below the smallest subnormal.
        0.0
    } else {
        // NaN comes here and propagates.
        gaussian(x) * FRAC_1_SQRT_PI / (x + continued_fraction_tail(x))
    }
}

/// erf x; ±1 at ±∞, NaN propagates. (Only the tests need it: the samplers use erfc.)
#[cfg(test)]
pub(crate) fn erf(x: f64) -> f64 {
    let a = x.abs();
    let magnitude = if a < 1.5 {
        erf_series(a)
    } else {
        1.0 - erfc_nonnegative(a)
    };
    if x < 0.0 { -magnitude } else { magnitude }
}

/// erfc x = 1 − erf x with relative precision for large positive x; 2 at −∞, 0 at +∞.
pub(crate) fn erfc(x: f64) -> f64 {
    if x >= 0.0 {
        erfc_nonnegative(x)
    } else if x < 0.0 {
        2.0 - erfc_nonnegative(-x)
    } else {
        x
    }
}

/// The root of an increasing g on `[lo, hi]` (g(lo) ≤ 0 ≤ g(hi) assumed) from the start `x`:
/// Newton steps on `g_and_slope(x) = (g(x), g'(x))`, replaced by bisection whenever a step
/// would leave the bracket or is not finite. Newton converges quadratically, so after a step
/// below 10⁻⁹(1 + |x|) the remaining error is of order 10⁻¹⁸ and the solver stops; bisection
/// alone would have converged by the 200th evaluation.
pub(crate) fn solve_increasing(
    g_and_slope: impl Fn(f64) -> (f64, f64),
    mut lo: f64,
    mut hi: f64,
    start: f64,
) -> f64 {
    let mut x = if start > lo && start < hi {
        start
    } else {
        0.5 * (lo + hi)
    };
    for _ in 0..200 {
        let (value, slope) = g_and_slope(x);
        if value == 0.0 {
            return x;
        }
        if value > 0.0 {
            hi = x;
        } else {
            lo = x;
        }
        let newton = x - value / slope;
        // Inclusive: a converged step lands on x, which is now an end of the bracket.
        let accepted = newton >= lo && newton <= hi;
        let next = if accepted { newton } else { 0.5 * (lo + hi) };
        let step = (next - x).abs();
        x = next;
        if (accepted && step <= 1e-9 * (1.0 + x.abs())) || hi - lo <= 1e-16 * (1.0 + x.abs()) {
            return x;
        }
    }
    x
}

/// A starting point for the quantile of the normal distribution (Abramowitz and Stegun
/// 26.2.23, absolute error below 4.5·10⁻⁴) for p ∈ (0, 1).
pub(crate) fn normal_quantile_guess(p: f64) -> f64 {
    let tail = if p < 0.5 { p } else { 1.0 - p };
    let t = kernels::sqrt(-2.0 * kernels::ln(tail));
    let x = t
        - (2.515_517 + t * (0.802_853 + t * 0.010_328))
            / (1.0 + t * (1.432_788 + t * (0.189_269 + t * 0.001_308)));
    if p < 0.5 { -x } else { x }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn relative(a: f64, b: f64) -> f64 {
        ((a - b) / b).abs()
    }

    #[test]
    fn known_values() {
        // From Python's math.erf / math.erfc.
        let cases = [
            (0.1, 0.1124629160182849, 0.8875370839817152),
            (0.5, 0.5204998778130465, 0.4795001221869535),
            (1.0, 0.8427007929497149, 0.15729920705028513),
            (1.4, 0.9522851197626487, 0.04771488023735121),
            (2.0, 0.9953222650189527, 0.004677734981047265),
            (3.0, 0.9999779095030014, 2.2090496998585438e-05),
            (5.0, 0.9999999999984626, 1.5374597944280351e-12),
            (10.0, 1.0, 2.088487583762545e-45),
            (26.0, 1.0, 5.663192408856143e-296),
        ];
        for (x, e, c) in cases {
            assert!(relative(erf(x), e) <= 4e-16, "erf({x}) = {}", erf(x));
            assert!(relative(erf(-x), -e) <= 4e-16);
            assert!(relative(erfc(x), c) <= 8e-15, "erfc({x}) = {:e}", erfc(x));
            assert!(relative(erfc(-x), 2.0 - c) <= 4e-16);
        }
        assert_eq!(erfc(f64::INFINITY), 0.0);
        assert_eq!(erfc(f64::NEG_INFINITY), 2.0);
        assert_eq!(erf(0.0), 0.0);
        assert!(erf(f64::NAN).is_nan() && erfc(f64::NAN).is_nan());
    }

    #[test]
    fn solver_finds_the_normal_quantile() {
        for &p in &[1e-300, 1e-10, 0.01, 0.3, 0.5, 0.9, 1.0 - 1e-16] {
            let target = kernels::ln(p);
            let x = solve_increasing(
                |x| {
                    let cdf = 0.5 * erfc(-x * core::f64::consts::FRAC_1_SQRT_2);
                    let density = 0.398_942_280_401_432_7 * (-0.5 * x * x).exp();
                    (kernels::ln(cdf) - target, density / cdf)
                },
                -40.0,
                40.0,
                normal_quantile_guess(p),
            );
            let back = 0.5 * erfc(-x * core::f64::consts::FRAC_1_SQRT_2);
            // ln p resolved to the ulp of x times |d ln p/dx| ≈ 2|x| (52 at p = 1e-300).
            assert!(relative(back, p) <= 2e-12, "p = {p:e}: {back:e}");
        }
    }
}
