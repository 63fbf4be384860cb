//! One-sample Kolmogorov–Smirnov test: the statistic, the exact distribution of Marsaglia,
//! Tsang and Wang (2003) for moderate n, and the Kolmogorov limit with a small-sample
//! correction for large n.

/// D = sup |F_n(x) − F(x)| of the sorted sample `xs` against the CDF `cdf`.
///
/// Ties are handled: the formula takes the ECDF's value just before and just after each
/// point, which over a run of equal points gives the jump of the whole run.
pub fn ks_statistic(sorted: &[f64], cdf: impl Fn(f64) -> f64) -> f64 {
    let n = sorted.len() as f64;
    let mut d: f64 = 0.0;
    for (i, &x) in sorted.iter().enumerate() {
        let f = cdf(x);
        if !f.is_finite() {
            return f64::INFINITY;
        }
        let above = (i as f64 + 1.0) / n - f;
        let below = f - i as f64 / n;
        d = d.max(above).max(below);
    }
    d
}

/// P(D_n ≥ d), the p-value of the one-sample KS statistic `d` for a sample of size `n`.
///
/// Exact (Marsaglia–Tsang–Wang) when the matrix it needs is small, the corrected Kolmogorov
/// limit otherwise; both agree to about 1e-4 where they meet (see the tests).
pub fn ks_p_value(n: usize, d: f64) -> f64 {
    if d.is_nan() {
        return 0.0;
    }
    if d <= 0.0 {
        return 1.0;
    }
    if d >= 1.0 {
        return 0.0;
    }
    let nf = n as f64;
    // Far in the tail both forms are below 1e-15: the one-term bound is plenty.
    if nf * d * d > 18.0 {
        return (2.0 * (-2.0 * nf * d * d).exp()).min(1.0);
    }
    let k = (nf * d).floor() as usize + 1;
    if n <= 2000 && 2 * k - 1 <= 241 {
        (1.0 - kolmogorov_cdf_exact(n, d)).clamp(0.0, 1.0)
    } else {
        kolmogorov_limit_sf(kolmogorov_corrected_argument(n, d))
    }
}

/// Vrbik's (2018) first-order small-sample correction of √n·D, after which the Kolmogorov limit
/// holds to O(n^-3/2).
pub fn kolmogorov_corrected_argument(n: usize, d: f64) -> f64 {
    let rn = (n as f64).sqrt();
    let x = rn * d;
    x + 1.0 / (6.0 * rn) + (x - 1.0) / (4.0 * n as f64)
}

/// 1 − K(x) for the Kolmogorov distribution K(x) = lim P(√n D_n ≤ x).
pub fn kolmogorov_limit_sf(x: f64) -> f64 {
    if x <= 0.0 {
        return 1.0;
    }
    if x < 1.0 {
        // K(x) = √(2π)/x Σ_{k≥1} exp(−(2k−1)²π²/(8x²)), which converges fast for small x.
        let mut sum = 0.0;
        let c = std::f64::consts::PI * std::f64::consts::PI / (8.0 * x * x);
        for k in 1..=20 {
            let j = (2 * k - 1) as f64;
            sum += (-j * j * c).exp();
        }
        (1.0 - (2.0 * std::f64::consts::PI).sqrt() / x * sum).clamp(0.0, 1.0)
    } else {
        // 1 − K(x) = 2 Σ_{k≥1} (−1)^{k−1} exp(−2k²x²).
        let mut sum = 0.0;
        for k in 1..=100 {
            let kf = k as f64;
            let term = (-2.0 * kf * kf * x * x).exp();
            sum += if k % 2 == 1 { term } else { -term };
            if term < 1e-300 {
                break;
            }
        }
        (2.0 * sum).clamp(0.0, 1.0)
    }
}

/// A square matrix with a separate power-of-two exponent, so that large powers neither
/// overflow nor underflow.
struct Scaled {
    m: usize,
    a: Vec<f64>,
    exponent: i64,
}

impl Scaled {
    fn mul(&self, other: &Scaled) -> Scaled {
        let m = self.m;
        let mut c = vec![0.0; m * m];
        for i in 0..m {
            for k in 0..m {
                let aik = self.a[i * m + k];
                if aik == 0.0 {
                    continue;
                }
                let row = &other.a[k * m..(k + 1) * m];
                let out = &mut c[i * m..(i + 1) * m];
                for (o, &b) in out.iter_mut().zip(row) {
                    *o += aik * b;
                }
            }
        }
        let mut r = Scaled {
            m,
            a: c,
            exponent: self.exponent + other.exponent,
        };
        r.renormalize();
        r
    }

    fn renormalize(&mut self) {
        let centre = self.a[(self.m / 2) * self.m + self.m / 2];
        if centre > 2f64.powi(460) || (centre > 0.0 && centre < 2f64.powi(-460)) {
            let e = centre.log2().round() as i32;
            let s = 2f64.powi(-e);
            for v in &mut self.a {
                *v *= s;
            }
            self.exponent += e as i64;
        }
    }

    fn pow(&self, mut n: usize) -> Scaled {
        let m = self.m;
        let mut result = Scaled {
            m,
            a: vec![0.0; m * m],
            exponent: 0,
        };
        for i in 0..m {
            result.a[i * m + i] = 1.0;
        }
        let mut base = Scaled {
            m,
            a: self.a.clone(),
            exponent: self.exponent,
        };
        while n > 0 {
            if n & 1 == 1 {
                result = result.mul(&base);
            }
            n >>= 1;
            if n > 0 {
                base = base.mul(&base);
            }
        }
        result
    }
}

/// P(D_n < d), exactly, by the matrix method of Marsaglia, Tsang and Wang (2003),
/// "Evaluating Kolmogorov's distribution", J. Stat. Software 8(18).
pub fn kolmogorov_cdf_exact(n: usize, d: f64) -> f64 {
    let nf = n as f64;
    if d <= 0.5 / nf {
        return 0.0;
    }
    if d >= 1.0 {
        return 1.0;
    }
    let k = (nf * d).floor() as usize + 1;
    let m = 2 * k - 1;
    let h = k as f64 - nf * d;
    let mut a = vec![0.0; m * m];
    for i in 0..m {
        for j in 0..m {
            if i + 1 >= j {
                a[i * m + j] = 1.0;
            }
        }
    }
    for i in 0..m {
        a[i * m] -= h.powi(i as i32 + 1);
        a[(m - 1) * m + i] -= h.powi((m - i) as i32);
    }
    if 2.0 * h - 1.0 > 0.0 {
        a[(m - 1) * m] += (2.0 * h - 1.0).powi(m as i32);
    }
    for i in 0..m {
        for j in 0..m {
            if i + 1 > j {
                let mut f = 1.0;
                for g in 1..=(i + 1 - j) {
                    f *= g as f64;
                }
                a[i * m + j] /= f;
            }
        }
    }
    let q = Scaled { m, a, exponent: 0 }.pow(n);
    // s = Q[k−1][k−1] · n!/nⁿ, in log2 to stay in range.
    let centre = q.a[(k - 1) * m + (k - 1)];
    if centre <= 0.0 {
        return 0.0;
    }
    let mut log2_s = centre.log2() + q.exponent as f64;
    for i in 1..=n {
        log2_s += (i as f64 / nf).log2();
    }
    2f64.powf(log2_s).clamp(0.0, 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn marsaglia_tsang_wang_published_example() {
        // Their paper: K(10, 0.274) = 0.6284796154565043.
        let p = kolmogorov_cdf_exact(10, 0.274);
        assert!((p - 0.6284796154565043).abs() <= 1e-13, "{p}");
    }

    #[test]
    fn exact_matches_closed_forms() {
        // n = 1: P(D < d) = 2d − 1 on [1/2, 1].
        for &d in &[0.55, 0.7, 0.93] {
            let p = kolmogorov_cdf_exact(1, d);
            assert!((p - (2.0 * d - 1.0)).abs() <= 1e-14, "{d} {p}");
        }
        // 1/(2n) ≤ d ≤ 1/n: P(D < d) = n! (2d − 1/n)ⁿ (Ruben and Gambino).
        for &(n, t) in &[(5usize, 0.3), (12, 0.7), (40, 0.9)] {
            let nf = n as f64;
            let d = (0.5 + 0.5 * t) / nf;
            let mut expected = 1.0;
            for i in 1..=n {
                expected *= i as f64 * (2.0 * d - 1.0 / nf);
            }
            let p = kolmogorov_cdf_exact(n, d);
            assert!(
                (p - expected).abs() <= 1e-12 * expected.max(1e-300) + 1e-300,
                "{n} {p} {expected}"
            );
        }
        // Upper end: P(D ≥ d) = 2(1 − d)ⁿ for d > 1 − 1/n (one-sided tails are disjoint).
        for &(n, d) in &[(3usize, 0.7), (8, 0.9)] {
            let p = 1.0 - kolmogorov_cdf_exact(n, d);
            let expected = 2.0 * (1.0 - d).powi(n as i32);
            assert!((p - expected).abs() <= 1e-12, "{n} {d} {p} {expected}");
        }
    }

    #[test]
    fn limit_series_agree_and_match_known_quantiles() {
        // The two series meet around x = 1.
        let a = {
            let x: f64 = 0.999_999_9;
            kolmogorov_limit_sf(x)
        };
        let b = kolmogorov_limit_sf(1.000_000_1);
        assert!((a - b).abs() <= 1e-6, "{a} {b}");
        // Classic critical values of the Kolmogorov distribution.
        for &(x, alpha) in &[
            (1.3581, 0.05),
            (1.6276, 0.01),
            (1.2238, 0.10),
            (1.9495, 0.001),
        ] {
            let p = kolmogorov_limit_sf(x);
            assert!((p - alpha).abs() <= 2e-4 * alpha / 0.01, "{x} {p} {alpha}");
        }
    }

    #[test]
    fn exact_and_corrected_limit_agree_at_large_n() {
        for &n in &[500usize, 2000] {
            for &x in &[0.6, 0.9, 1.2, 1.6] {
                let d = x / (n as f64).sqrt();
                let exact = 1.0 - kolmogorov_cdf_exact(n, d);
                let limit = kolmogorov_limit_sf(kolmogorov_corrected_argument(n, d));
                assert!((exact - limit).abs() <= 2e-4, "{n} {x} {exact} {limit}");
            }
        }
    }

    #[test]
    fn statistic_of_a_tiny_sample() {
        // Uniform CDF, sample {0.1, 0.5, 0.8}: D = max(1/3−0.1, 2/3−0.5, 1−0.8, 0.8−2/3, 0.5−1/3, 0.1).
        let d = ks_statistic(&[0.1, 0.5, 0.8], |x| x);
        assert!((d - (1.0 / 3.0 - 0.1)).abs() <= 1e-15, "{d}");
        assert_eq!(ks_p_value(10, 0.0), 1.0);
        assert_eq!(ks_p_value(10, f64::NAN), 0.0);
        assert!(ks_statistic(&[0.5], |_| f64::NAN).is_infinite());
    }

    #[test]
    fn p_value_switches_smoothly() {
        // Around the switch from exact to limit the p-value is continuous to ~1e-4.
        let n = 2000;
        let d = 1.0 / (n as f64).sqrt();
        let exact = 1.0 - kolmogorov_cdf_exact(n, d);
        let p_big = ks_p_value(2001, d * (2000f64 / 2001.0).sqrt());
        assert!((exact - p_big).abs() <= 3e-4, "{exact} {p_big}");
    }
}
