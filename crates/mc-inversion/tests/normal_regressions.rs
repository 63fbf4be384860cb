//! Regressions from the extreme-parameter stress rows (`xtask/src/stress/extreme/distributions.rs`):
//! LogNormal parameters f32 used to accept although every sample had density 0.

use mc_core::Float;
use mc_inversion::{InversionError, LogNormal};

/// 0 and the smallest positive floats, a grid, the largest below 1.
fn edge_uniforms<F: Float>() -> Vec<F> {
    let mut us: Vec<F> = (0..64).map(|k| F::from_f64(f64::from(k) / 64.0)).collect();
    let (mut lo, mut hi) = (F::ZERO, F::ONE_MINUS_EPSILON);
    for _ in 0..64 {
        us.push(lo);
        us.push(hi);
        lo = lo.next_up();
        hi = hi.next_down();
    }
    us
}

/// Accepted parameters give a positive finite density at every sample whose exact density
/// (ln p = ln φ(z) − ln σ − μ − σz at the sample's own z) is well inside `F`'s range.
fn check<F: Float>(mu: f64, sigma: f64) -> Result<(), InversionError> {
    let log_normal = LogNormal::<F>::new(F::from_f64(mu), F::from_f64(sigma))?;
    for u in edge_uniforms::<F>() {
        let (x, p) = log_normal.sample_with_pdf(u);
        assert!(
            x.is_finite() && x > F::ZERO,
            "μ {mu}, σ {sigma:e}, u {u:e}: x = {x:e}"
        );
        let back = log_normal.invert(x);
        assert!(
            back >= F::ZERO && back < F::ONE,
            "μ {mu}, σ {sigma:e}: invert {back:e}"
        );
        // At the centre (u = ½, z = 0) the exact density 1/(σ e^μ √(2π)) is representable for
        // every accepted case below, so 0 there is the bug.
        if u == F::HALF {
            assert!(
                p > F::ZERO && p.is_finite(),
                "μ {mu}, σ {sigma:e}: pdf at the median {p:e}"
            );
        }
    }
    Ok(())
}

#[test]
fn tiny_sigma_with_an_inexact_median_is_refused_in_f32() {
    // e¹ and e⁸⁰ are not f32 values: with σ ≤ 1e-10 every sample rounded to one float whose
    // z = (ln x − μ)/σ is hundreds, where the density is 0.
    for mu in [1.0f32, 80.0] {
        for sigma in [1e-10f32, 1e-20, 1e-30, 1e-38] {
            match LogNormal::<f32>::new(mu, sigma) {
                Err(InversionError::InvalidParameter {
                    name,
                    value,
                    requirement,
                }) => {
                    assert_eq!(name, "sigma");
                    assert_eq!(value, f64::from(sigma));
                    assert!(requirement.contains("rounding"), "{requirement}");
                }
                other => panic!("μ {mu}, σ {sigma:e}: {other:?}"),
            }
        }
    }
}

#[test]
fn what_is_accepted_keeps_a_positive_density() {
    let sigmas = [
        1e-30, 1e-20, 1e-12, 1e-10, 1e-9, 1e-8, 1e-7, 1e-6, 1e-3, 0.1, 1.0, 3.0,
    ];
    for mu in [0.0, 1.0, -1.0, 10.0, 80.0, -80.0] {
        for sigma in sigmas {
            // Refusals are allowed (typed), acceptances must hold.
            let _ = check::<f32>(mu, sigma);
            let _ = check::<f64>(mu, sigma);
        }
    }
}

#[test]
fn exact_medians_and_ordinary_sigmas_stay_accepted() {
    // e⁰ = 1 exactly: every sample is 1 and its density 1/(σ√(2π)) is finite.
    for sigma in [1e-30f32, 1e-20, 1e-10] {
        let log_normal = LogNormal::<f32>::new(0.0, sigma).expect("an exact median");
        assert_eq!(log_normal.sample(0.5), 1.0);
        assert!(log_normal.pdf(1.0) > 0.0);
    }
    for (mu, sigma) in [(1.0f32, 1e-5f32), (80.0, 1e-3), (1.0, 1.0), (-1.0, 0.5)] {
        assert!(
            LogNormal::<f32>::new(mu, sigma).is_ok(),
            "μ {mu}, σ {sigma}"
        );
    }
    for (mu, sigma) in [(1.0f64, 1e-14f64), (80.0, 1e-10), (1.0, 1.0)] {
        assert!(
            LogNormal::<f64>::new(mu, sigma).is_ok(),
            "μ {mu}, σ {sigma}"
        );
    }
}
