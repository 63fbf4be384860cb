//! Quantiles of the normal and Student-t distributions, for confidence intervals (mc-core's
//! kernels for ln, ln_1p and exp; libm for erfc and the rest).

/// Φ⁻¹(p) for p in (0, 1): Acklam's rational approximation (relative error 1.15e-9), then one
/// Halley step on Φ(x) − p with Φ from erfc, which brings it to a few ulps.
pub fn normal_quantile(p: f64) -> f64 {
    const A: [f64; 6] = [
        -3.969_683_028_665_376e1,
        2.209_460_984_245_205e2,
        -2.759_285_104_469_687e2,
        1.383_577_518_672_69e2,
        -3.066_479_806_614_716e1,
        2.506_628_277_459_239,
    ];
    const B: [f64; 5] = [
        -5.447_609_879_822_406e1,
        1.615_858_368_580_409e2,
        -1.556_989_798_598_866e2,
        6.680_131_188_771_972e1,
        -1.328_068_155_288_572e1,
    ];
    const C: [f64; 6] = [
        -7.784_894_002_430_293e-3,
        -3.223_964_580_411_365e-1,
        -2.400_758_277_161_838,
        -2.549_732_539_343_734,
        4.374_664_141_464_968,
        2.938_163_982_698_783,
    ];
    const D: [f64; 4] = [
        7.784_695_709_041_462e-3,
        3.224_671_290_700_398e-1,
        2.445_134_137_142_996,
        3.754_408_661_907_416,
    ];
    const LOW: f64 = 0.02425;
    let x = if p < LOW {
        let q = libm::sqrt(-2.0 * mc_core::kernels::ln_f64(p));
        (((((C[0] * q + C[1]) * q + C[2]) * q + C[3]) * q + C[4]) * q + C[5])
            / ((((D[0] * q + D[1]) * q + D[2]) * q + D[3]) * q + 1.0)
    } else if p <= 1.0 - LOW {
        let q = p - 0.5;
        let r = q * q;
        (((((A[0] * r + A[1]) * r + A[2]) * r + A[3]) * r + A[4]) * r + A[5]) * q
            / (((((B[0] * r + B[1]) * r + B[2]) * r + B[3]) * r + B[4]) * r + 1.0)
    } else {
        let q = libm::sqrt(-2.0 * mc_core::kernels::ln_1p_f64(-p));
        -(((((C[0] * q + C[1]) * q + C[2]) * q + C[3]) * q + C[4]) * q + C[5])
            / ((((D[0] * q + D[1]) * q + D[2]) * q + D[3]) * q + 1.0)
    };
    // Halley refinement: e = Φ(x) − p, u = e·√(2π)·exp(x²/2).
    let e = 0.5 * libm::erfc(-x / core::f64::consts::SQRT_2) - p;
    let u = e * libm::sqrt(2.0 * core::f64::consts::PI) * mc_core::kernels::exp_f64(x * x / 2.0);
    x - u / (1.0 + x * u / 2.0)
}

/// The regularized incomplete beta function I_x(a, b), by the continued fraction of
/// Abramowitz & Stegun 26.5.8 evaluated with the modified Lentz method.
pub fn regularized_incomplete_beta(x: f64, a: f64, b: f64) -> f64 {
    if x <= 0.0 {
        return 0.0;
    }
    if x >= 1.0 {
        return 1.0;
    }
    let log_front = libm::lgamma(a + b) - libm::lgamma(a) - libm::lgamma(b)
        + a * libm::log(x)
        + b * libm::log1p(-x);
    // The fraction converges fast for x < (a + 1)/(a + b + 2); use the symmetry otherwise.
    if x > (a + 1.0) / (a + b + 2.0) {
        return 1.0 - regularized_incomplete_beta(1.0 - x, b, a);
    }
    const TINY: f64 = 1e-300;
    let mut c = 1.0;
    let mut d = 1.0 - (a + b) * x / (a + 1.0);
    if d.abs() < TINY {
        d = TINY;
    }
    d = 1.0 / d;
    let mut fraction = d;
    for m in 1..=300 {
        let m = m as f64;
        // Even step.
        let numerator = m * (b - m) * x / ((a + 2.0 * m - 1.0) * (a + 2.0 * m));
        d = 1.0 + numerator * d;
        d = if d.abs() < TINY { 1.0 / TINY } else { 1.0 / d };
        c = 1.0 + numerator / c;
        if c.abs() < TINY {
            c = TINY;
        }
        fraction *= d * c;
        // Odd step.
        let numerator = -(a + m) * (a + b + m) * x / ((a + 2.0 * m) * (a + 2.0 * m + 1.0));
        d = 1.0 + numerator * d;
        d = if d.abs() < TINY { 1.0 / TINY } else { 1.0 / d };
        c = 1.0 + numerator / c;
        if c.abs() < TINY {
            c = TINY;
        }
        let step = d * c;
        fraction *= step;
        if (step - 1.0).abs() <= 1e-16 {
            break;
        }
    }
    libm::exp(log_front) * fraction / a
}

/// The Student-t CDF with ν degrees of freedom.
pub fn student_t_cdf(t: f64, degrees_of_freedom: f64) -> f64 {
    let x = degrees_of_freedom / (degrees_of_freedom + t * t);
    let tail = 0.5 * regularized_incomplete_beta(x, degrees_of_freedom / 2.0, 0.5);
    if t > 0.0 { 1.0 - tail } else { tail }
}

/// The Student-t quantile for p in (0, 1) and ν ≥ 1, by bisection on the CDF to full double
/// precision (about 60 evaluations; only called when an interval is asked for).
pub fn student_t_quantile(p: f64, degrees_of_freedom: f64) -> f64 {
    if p == 0.5 {
        return 0.0;
    }
    if p < 0.5 {
        return -student_t_quantile(1.0 - p, degrees_of_freedom);
    }
    let mut low = 0.0f64;
    let mut high = normal_quantile(p).max(1.0);
    while student_t_cdf(high, degrees_of_freedom) < p {
        low = high;
        high *= 2.0;
        if !high.is_finite() {
            return f64::INFINITY;
        }
    }
    for _ in 0..200 {
        let middle = 0.5 * (low + high);
        if middle <= low || middle >= high {
            break;
        }
        if student_t_cdf(middle, degrees_of_freedom) < p {
            low = middle;
        } else {
            high = middle;
        }
    }
    0.5 * (low + high)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normal_quantiles_match_tables() {
        // Φ⁻¹(0.975) = 1.959963984540054, Φ⁻¹(0.995) = 2.5758293035489004.
        assert!((normal_quantile(0.975) - 1.959_963_984_540_054).abs() <= 1e-14);
        assert!((normal_quantile(0.995) - 2.575_829_303_548_900_4).abs() <= 1e-14);
        assert!((normal_quantile(0.025) + 1.959_963_984_540_054).abs() <= 1e-14);
        assert!((normal_quantile(1e-10) + 6.361_340_902_404_056).abs() <= 1e-11);
        assert_eq!(normal_quantile(0.5), 0.0);
    }

    #[test]
    fn student_t_quantiles_match_tables() {
        // t_{0.975}: ν = 1: 12.706204736174698, ν = 4: 2.7764451051977934,
        // ν = 29: 2.045229642132703, ν = 1000: 1.9623390808264078.
        for (nu, expected) in [
            (1.0, 12.706_204_736_174_698),
            (4.0, 2.776_445_105_197_793_4),
            (29.0, 2.045_229_642_132_703),
            (1000.0, 1.962_339_080_826_407_8),
        ] {
            let t = student_t_quantile(0.975, nu);
            assert!((t - expected).abs() <= 1e-9 * expected, "ν = {nu}: {t}");
        }
        assert!((student_t_quantile(0.025, 4.0) + 2.776_445_105_197_793_4).abs() <= 1e-9);
    }

    #[test]
    fn incomplete_beta_has_known_values() {
        // I_x(1, 1) = x; I_x(2, 3) = Σ_{j=2..4} C(4,j) xʲ(1−x)⁴⁻ʲ = 0.5248 at x = 0.4.
        assert!((regularized_incomplete_beta(0.3, 1.0, 1.0) - 0.3).abs() <= 1e-14);
        assert!((regularized_incomplete_beta(0.4, 2.0, 3.0) - 0.5248).abs() <= 1e-13);
        assert_eq!(regularized_incomplete_beta(0.0, 2.0, 3.0), 0.0);
        assert_eq!(regularized_incomplete_beta(1.0, 2.0, 3.0), 1.0);
    }
}
