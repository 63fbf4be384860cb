//! Pearson's χ² test over cells with known expected counts, with pooling of sparse cells.

use statrs::function::gamma::gamma_ur;

/// What a χ² test found.
#[derive(Clone, Debug, PartialEq)]
pub struct Chi2Outcome {
    /// The χ² statistic (∞ if a sample fell in a cell of zero expected count).
    pub statistic: f64,
    /// Degrees of freedom after pooling.
    pub dof: usize,
    /// P(χ²_dof ≥ statistic), from the regularized upper incomplete gamma.
    pub p_value: f64,
    /// Index of a zero-probability cell that received samples, if any.
    pub zero_cell_hit: Option<usize>,
}

/// Minimum expected count of a cell before it is pooled.
pub const MIN_EXPECTED: f64 = 5.0;

/// P(χ²_dof ≥ x) = Q(dof/2, x/2).
pub fn chi2_sf(dof: usize, x: f64) -> f64 {
    if x.is_nan() {
        return 0.0;
    }
    if x <= 0.0 {
        return 1.0;
    }
    if x.is_infinite() {
        return 0.0;
    }
    gamma_ur(dof as f64 / 2.0, x / 2.0)
}

/// Pearson's χ² of `observed` against `expected`, after Mitsuba's pooling: cells are visited in
/// order of increasing expected count; those under [`MIN_EXPECTED`] accumulate into a pool that
/// becomes a cell of its own once it reaches it, and a leftover pool is merged into the last
/// cell formed. A cell of expected count 0 (to `zero_tol`) with any sample fails outright.
///
/// The expected counts are not renormalized to the number of samples: a pdf that integrates to
/// 1.01 shows.
pub fn chi2_test(observed: &[f64], expected: &[f64], zero_tol: f64) -> Chi2Outcome {
    assert_eq!(observed.len(), expected.len());
    for (i, (&o, &e)) in observed.iter().zip(expected).enumerate() {
        if e <= zero_tol && o > 0.0 {
            return Chi2Outcome {
                statistic: f64::INFINITY,
                dof: 0,
                p_value: 0.0,
                zero_cell_hit: Some(i),
            };
        }
    }
    let mut order: Vec<usize> = (0..expected.len())
        .filter(|&i| expected[i] > zero_tol)
        .collect();
    order.sort_by(|&a, &b| expected[a].total_cmp(&expected[b]));
    let mut cells: Vec<(f64, f64)> = Vec::new();
    let (mut pool_o, mut pool_e) = (0.0, 0.0);
    for &i in &order {
        if expected[i] < MIN_EXPECTED {
            pool_o += observed[i];
            pool_e += expected[i];
            if pool_e >= MIN_EXPECTED {
                cells.push((pool_o, pool_e));
                pool_o = 0.0;
                pool_e = 0.0;
            }
        } else {
            cells.push((observed[i], expected[i]));
        }
    }
    if pool_e > 0.0 {
        match cells.last_mut() {
            Some(last) => {
                last.0 += pool_o;
                last.1 += pool_e;
            }
            None => cells.push((pool_o, pool_e)),
        }
    }
    let statistic: f64 = cells.iter().map(|&(o, e)| (o - e) * (o - e) / e).sum();
    let dof = cells.len().saturating_sub(1).max(1);
    Chi2Outcome {
        statistic,
        dof,
        p_value: chi2_sf(dof, statistic),
        zero_cell_hit: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use statrs::distribution::{ChiSquared, ContinuousCDF};

    #[test]
    fn survival_function_matches_statrs_chi_squared() {
        for &dof in &[1usize, 2, 7, 30, 255, 1000] {
            let dist = ChiSquared::new(dof as f64).unwrap();
            for &q in &[0.2, 0.5, 1.0, 1.5, 3.0] {
                let x = q * dof as f64;
                let ours = chi2_sf(dof, x);
                let reference = 1.0 - dist.cdf(x);
                assert!(
                    (ours - reference).abs() <= 1e-10,
                    "{dof} {x} {ours} {reference}"
                );
            }
        }
        // Deep tail: direct upper gamma, not 1 − P; χ²₂ has sf = exp(−x/2).
        let p = chi2_sf(2, 200.0);
        assert!((p / (-100f64).exp() - 1.0).abs() <= 1e-10, "{p}");
    }

    #[test]
    fn pooling_and_known_statistic() {
        // Two regular cells and three sparse ones that pool into one (1+2+3 = 6 ≥ 5).
        let expected = [10.0, 20.0, 1.0, 2.0, 3.0];
        let observed = [12.0, 18.0, 0.0, 4.0, 4.0];
        let r = chi2_test(&observed, &expected, 0.0);
        let stat = 4.0 / 10.0 + 4.0 / 20.0 + 4.0 / 6.0; // pool: observed 8 vs 6
        assert!((r.statistic - stat).abs() <= 1e-12, "{r:?}");
        assert_eq!(r.dof, 2);
        // A leftover pool (2 < 5) is merged into the last cell formed.
        let r = chi2_test(&[9.0, 1.0, 1.0], &[10.0, 1.0, 1.0], 0.0);
        assert_eq!(r.dof, 1);
        assert!((r.statistic - 1.0 / 12.0).abs() <= 1e-12, "{r:?}");
    }

    #[test]
    fn zero_probability_cell_fails_outright() {
        let r = chi2_test(&[5.0, 1.0], &[6.0, 0.0], 1e-12);
        assert_eq!(r.zero_cell_hit, Some(1));
        assert_eq!(r.p_value, 0.0);
        // Samples exactly where expected: p = 1.
        let r = chi2_test(&[5.0, 0.0, 7.0], &[5.0, 0.0, 7.0], 1e-12);
        assert_eq!(r.zero_cell_hit, None);
        assert_eq!(r.p_value, 1.0);
    }
}
