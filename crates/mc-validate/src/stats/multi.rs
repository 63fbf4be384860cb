//! Corrections for many tests at once, and the second-level test of p-values.

use super::ks::{ks_p_value, ks_statistic};

/// Holm's step-down adjusted p-values: rejecting where the adjusted value is ≤ α keeps the
/// family-wise error rate at α whatever the dependence between the tests.
pub fn holm_adjust(p: &[f64]) -> Vec<f64> {
    let m = p.len();
    let mut order: Vec<usize> = (0..m).collect();
    order.sort_by(|&a, &b| p[a].total_cmp(&p[b]));
    let mut adjusted = vec![1.0; m];
    let mut running: f64 = 0.0;
    for (rank, &i) in order.iter().enumerate() {
        let value = if p[i].is_nan() {
            0.0
        } else {
            ((m - rank) as f64 * p[i]).min(1.0)
        };
        running = running.max(value);
        adjusted[i] = running;
    }
    adjusted
}

/// Šidák's per-test level for a family of `m` independent tests at overall level `alpha`.
pub fn sidak_level(alpha: f64, m: usize) -> f64 {
    -((-alpha).ln_1p() / m.max(1) as f64).exp_m1()
}

/// Second level: the KS statistic and p-value of `p_values` against the uniform distribution.
pub fn uniformity_of_p_values(p_values: &[f64]) -> (f64, f64) {
    let mut sorted = p_values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let d = ks_statistic(&sorted, |x| x.clamp(0.0, 1.0));
    (d, ks_p_value(sorted.len(), d))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn holm_known_values() {
        // m = 4, sorted p = 0.01, 0.02, 0.03, 0.5 → 0.04, 0.06, 0.06, 0.5.
        let adj = holm_adjust(&[0.03, 0.5, 0.01, 0.02]);
        let want = [0.06, 0.5, 0.04, 0.06];
        for (a, w) in adj.iter().zip(want) {
            assert!((a - w).abs() <= 1e-15, "{adj:?}");
        }
        assert_eq!(holm_adjust(&[f64::NAN])[0], 0.0);
    }

    #[test]
    fn sidak_is_exact_for_independent_tests() {
        let a = sidak_level(0.01, 50);
        let family = 1.0 - (1.0 - a).powi(50);
        assert!((family - 0.01).abs() <= 1e-15, "{a} {family}");
        assert!(a > 0.01 / 50.0);
    }

    #[test]
    fn second_level_accepts_a_lattice_and_rejects_clumps() {
        let n = 200;
        let lattice: Vec<f64> = (0..n).map(|i| (i as f64 + 0.5) / n as f64).collect();
        assert!(uniformity_of_p_values(&lattice).1 >= 0.99);
        let clumped: Vec<f64> = (0..n).map(|i| 0.5 * (i as f64 + 0.5) / n as f64).collect();
        assert!(uniformity_of_p_values(&clumped).1 <= 1e-10);
    }
}
