//! Extreme apertures and exponents of the direction warps.

use super::*;

pub(super) fn directions<F: Float>(report: &mut Report) {
    let mut axis: Vec<F> = (0..64).map(|k| F::from_f64(f64::from(k) / 64.0)).collect();
    let (mut lo, mut hi) = (F::ZERO, F::ONE_MINUS_EPSILON);
    for _ in 0..64 {
        axis.push(lo);
        axis.push(hi);
        lo = lo.next_up();
        hi = hi.next_down();
    }
    let eps = F::epsilon().into_f64();
    // `inside`: in the cap, or on the upper hemisphere for the lobe.
    let direction_fault = |w: F::Vec3, pdf: F, back: [F; 2], inside: bool| -> Option<String> {
        let length = w.length_squared().into_f64();
        if !((length - 1.0).abs() <= 8.0 * eps && inside && pdf > F::ZERO && pdf.is_finite()) {
            return Some(format!("w = {w:?}, pdf {pdf:e}"));
        }
        if !(back.iter().all(|&b| b >= F::ZERO && b < F::ONE)) {
            return Some(format!("invert = {back:?}"));
        }
        None
    };

    let mut family = Family::new(format!("UniformCone apertures 1e-7 rad .. π [{}]", F::NAME));
    let mut worst_relative = 0.0f64;
    let mut thetas: Vec<f64> = (0..=40)
        .map(|k| 1e-7 * (std::f64::consts::PI / 1e-7).powf(f64::from(k) / 40.0))
        .collect();
    thetas.push(0.0);
    for theta in thetas {
        let t = F::from_f64(theta);
        family.try_one(
            &format!("θmax {theta:e}"),
            || UniformCone::from_half_angle(t),
            |cone| {
                let exact = 2.0 * (0.5 * t.into_f64()).sin().powi(2);
                worst_relative = worst_relative
                    .max((cone.one_minus_cos_theta_max().into_f64() - exact).abs() / exact / eps);
                for &a in &axis {
                    for &b in &axis {
                        let w = cone.sample([a, b]);
                        if let Some(f) =
                            direction_fault(w, cone.pdf(w), cone.invert(w), cone.contains(w))
                        {
                            return Some(format!("u = ({a:e}, {b:e}): {f}"));
                        }
                    }
                }
                None
            },
        );
    }
    for cos in [F::ONE, F::ONE_MINUS_EPSILON, F::HALF, F::ZERO, -F::ONE] {
        family.try_one(
            &format!("cos θmax {cos:e}"),
            || UniformCone::new(cos),
            |cone| {
                let w = cone.sample([F::ONE_MINUS_EPSILON, F::HALF]);
                direction_fault(w, cone.pdf(w), cone.invert(w), cone.contains(w))
            },
        );
    }
    for s2 in [
        F::ZERO,
        F::from_f64(1e-30),
        F::from_f64(1e-14),
        F::HALF,
        F::ONE,
    ] {
        family.try_one(
            &format!("sin²θmax {s2:e}"),
            || UniformCone::from_sin_squared_theta_max(s2),
            |cone| {
                let w = cone.sample([F::ONE_MINUS_EPSILON, F::HALF]);
                direction_fault(w, cone.pdf(w), cone.invert(w), cone.contains(w))
            },
        );
    }
    family.finish(report);
    report.add(
        "extreme",
        format!("UniformCone apertures 1e-7 rad .. π [{}]", F::NAME),
        "1 − cos θmax, relative to 2 sin²(θ/2) in f64 (ε)",
        format!("{worst_relative:.2}"),
        "",
        "4 ε",
        41,
        u64::from(!(worst_relative <= 4.0)),
    );

    let mut family = Family::new(format!("CosinePowerLobe exponents 0 .. 1e6 [{}]", F::NAME));
    let mut worst_mismatch = 0.0f64;
    for n in [
        0.0,
        1e-6,
        0.5,
        1.0,
        10.0,
        100.0,
        1e3,
        1e4,
        1e5,
        1e6,
        1e30,
        f64::from(f32::MAX),
        f64::INFINITY,
        -1.0,
    ] {
        let exponent = F::from_f64(n);
        family.try_one(
            &format!("n {n:e}"),
            || CosinePowerLobe::new(exponent),
            |lobe| {
                for &a in &axis {
                    for &b in &axis {
                        let (w, p) = lobe.sample_with_pdf([a, b]);
                        let pdf = lobe.pdf(w);
                        if !(w.z() > F::ZERO) {
                            return Some(format!("u = ({a:e}, {b:e}): z = {:e}", w.z()));
                        }
                        if let Some(f) = direction_fault(w, p, lobe.invert(w), w.z() >= F::ZERO) {
                            return Some(format!("u = ({a:e}, {b:e}): {f}"));
                        }
                        if !(pdf.is_finite() && pdf >= F::ZERO) {
                            return Some(format!("u = ({a:e}, {b:e}): pdf(w) = {pdf:e}"));
                        }
                        if pdf > F::ZERO {
                            worst_mismatch = worst_mismatch
                                .max((pdf.into_f64() - p.into_f64()).abs() / p.into_f64());
                        }
                    }
                }
                None
            },
        );
    }
    family.finish(report);
    report.add(
        "extreme",
        format!("CosinePowerLobe exponents 0 .. 1e6 [{}]", F::NAME),
        "pdf(sample) vs sample_with_pdf, relative (measured)",
        format!("{worst_mismatch:.3e}"),
        "",
        "—",
        1,
        0,
    );
}
