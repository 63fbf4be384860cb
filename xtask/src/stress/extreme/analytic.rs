//! Extreme parameters of the analytic 1D samplers (rates, slopes, radii).

use super::*;

pub(super) fn analytic<F: Float>(report: &mut Report) {
    let us = uniforms::<F>();
    let mut family = Family::new(format!(
        "Exponential rates from subnormal to MAX [{}]",
        F::NAME
    ));
    for rate in scalars::<F>() {
        family.try_one(
            &format!("rate {rate:e}"),
            || Exponential::new(rate),
            |s| {
                continuous_fault(s, &us).or_else(|| {
                    (!s.max_sample().is_finite()).then(|| "max_sample not finite".into())
                })
            },
        );
    }
    family.finish(report);

    let mut family = Family::new(format!("TruncatedExponential rates × max [{}]", F::NAME));
    for rate in scalars::<F>() {
        for max in [
            F::from_f64(1e-30),
            F::ONE,
            F::from_f64(1e30),
            F::from_f64(f64::from(f32::MAX)),
        ] {
            family.try_one(
                &format!("rate {rate:e}, max {max:e}"),
                || TruncatedExponential::new(rate, max),
                |s| continuous_fault(s, &us),
            );
        }
    }
    family.finish(report);

    let mut family = Family::new(format!(
        "Linear(a, b) over extreme end values [{}]",
        F::NAME
    ));
    for a in scalars::<F>() {
        for b in [
            F::ZERO,
            F::from_f64(f64::from(f32::from_bits(1))),
            F::ONE,
            F::from_f64(1e30),
            F::from_f64(f64::from(f32::MAX)),
        ] {
            family.try_one(
                &format!("a {a:e}, b {b:e}"),
                || Linear::new(a, b),
                |s| continuous_fault_with(s, &us, 0),
            );
        }
    }
    family.finish(report);

    let mut family = Family::new(format!("Tent radii from subnormal to MAX [{}]", F::NAME));
    for radius in scalars::<F>() {
        family.try_one(
            &format!("radius {radius:e}"),
            || Tent::new(radius),
            |s| continuous_fault(s, &us),
        );
    }
    family.finish(report);
}
