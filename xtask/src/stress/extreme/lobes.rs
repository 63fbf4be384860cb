//! Extreme scattering lobes: GGX and Beckmann from roughness 10⁻⁸ to 10⁴, anisotropic, at
//! normal, grazing (cos θo = 10⁻⁸) and tangent (cos θo = 0) incidence; Henyey–Greenstein at
//! g = ±(1 − 10⁻⁶) and the largest g below 1; von Mises–Fisher from κ = 0 to 10¹⁰.
//!
//! The invariants are [`direction_fault`]'s: a finite unit direction in the support (the
//! upper hemisphere and ωo·m ≥ 0 for visible normals, the sphere otherwise), a positive
//! finite density equal to `pdf(sample)`, an inverse in `[0, 1)²`; or a typed error.

use mc_scatter::{Beckmann, Ggx, HenyeyGreenstein, ScatterError, VonMisesFisher};

use super::lights::{PdfAgreement, direction_fault, square_axis};
use super::*;

/// The incident directions: cos θo from 1 to 0, at two azimuths; and two that `new` must
/// refuse (below the horizon, not unit).
fn incident<F: Float>() -> Vec<(String, F::Vec3)> {
    let mut out = Vec::new();
    for cos in [1.0, 0.5, 1e-4, 1e-8, 0.0] {
        let sin = (1.0f64 - cos * cos).sqrt();
        for phi in [0.0f64, 0.7] {
            out.push((
                format!("cos θo {cos:e}, φo {phi}"),
                F::Vec3::new(
                    F::from_f64(sin * phi.cos()),
                    F::from_f64(sin * phi.sin()),
                    F::from_f64(cos),
                ),
            ));
        }
    }
    out.push((
        "below the horizon".into(),
        F::Vec3::new(F::from_f64(0.6), F::ZERO, F::from_f64(-0.8)),
    ));
    out.push((
        "length 2".into(),
        F::Vec3::new(F::ZERO, F::ZERO, F::from_f64(2.0)),
    ));
    out
}

/// The roughness pairs (α_x, α_y): the brief's 10⁻⁴ and 1, anisotropic both ways, the ends of
/// the accepted ranges (GGX's and Beckmann's per precision) and beyond them.
fn roughness() -> Vec<(f64, f64)> {
    vec![
        (1e-4, 1e-4),
        (1.0, 1.0),
        (1e-4, 1.0),
        (1.0, 1e-4),
        (0.3, 1e-4),
        (mc_scatter::MIN_ALPHA, mc_scatter::MIN_ALPHA),
        (mc_scatter::MAX_ALPHA, mc_scatter::MAX_ALPHA),
        (mc_scatter::MIN_ALPHA, mc_scatter::MAX_ALPHA),
        // The top of Beckmann's narrower accepted ranges (in range for GGX too).
        (
            mc_scatter::BECKMANN_MAX_ALPHA_F32,
            mc_scatter::BECKMANN_MAX_ALPHA_F32,
        ),
        (mc_scatter::MIN_ALPHA, mc_scatter::BECKMANN_MAX_ALPHA_F32),
        (
            mc_scatter::BECKMANN_MAX_ALPHA_F64,
            mc_scatter::BECKMANN_MAX_ALPHA_F64,
        ),
        (mc_scatter::MIN_ALPHA, mc_scatter::BECKMANN_MAX_ALPHA_F64),
        (0.0, 0.5),
        (1e5, 1.0),
        (-1.0, 1.0),
        (f64::NAN, 1.0),
    ]
}

pub(super) fn lobes<F: Float>(report: &mut Report) {
    let axis = square_axis::<F>();
    let never = |_: [F; 2]| false;
    let sphere = |_: F::Vec3| true;

    let measured = |report: &mut Report, subject: String, worst: f64| {
        report.add(
            "extreme",
            subject,
            "pdf(sample) vs sample_with_pdf, relative (measured)",
            format!("{worst:.3e}"),
            "",
            "—",
            1,
            0,
        );
    };
    for distribution in ["GGX", "Beckmann"] {
        let subject = format!(
            "{distribution} visible normals and reflection: α 1e-8 .. 1e4, anisotropic, cos θo 1 .. 0 [{}]",
            F::NAME
        );
        let mut family = Family::new(subject.clone());
        let mut worst = 0.0f64;
        for (ax, ay) in roughness() {
            for (label, wo) in incident::<F>() {
                let (ax, ay) = (F::from_f64(ax), F::from_f64(ay));
                let name = format!("α ({ax:e}, {ay:e}), {label}");
                let visible = move |m: F::Vec3| m.z() >= F::ZERO && m.dot(wo) >= F::ZERO;
                // The two families differ only in their type: the same rows for each.
                macro_rules! normals_and_reflection {
                    ($distribution:ident) => {{
                        family.try_one(
                            &format!("{name}: normals"),
                            || $distribution::<F>::new(ax, ay).and_then(|d| d.visible_normals(wo)),
                            |s| {
                                direction_fault(
                                    s,
                                    &axis,
                                    visible,
                                    never,
                                    PdfAgreement::Measured,
                                    &mut worst,
                                )
                            },
                        );
                        family.try_one(
                            &format!("{name}: reflection"),
                            || $distribution::<F>::new(ax, ay).and_then(|d| d.reflection(wo)),
                            |s| {
                                direction_fault(
                                    s,
                                    &axis,
                                    sphere,
                                    never,
                                    PdfAgreement::Measured,
                                    &mut worst,
                                )
                            },
                        );
                    }};
                }
                if distribution == "GGX" {
                    normals_and_reflection!(Ggx);
                } else {
                    normals_and_reflection!(Beckmann);
                }
            }
        }
        family.finish(report);
        measured(report, subject, worst);
    }

    let subject = format!(
        "HenyeyGreenstein g = 0 .. ±(1 − 1e-6), ±ONE_MINUS_EPSILON, ±1 [{}]",
        F::NAME
    );
    let mut family = Family::new(subject.clone());
    let mut worst = 0.0f64;
    let mut gs: Vec<F> = [0.0, 0.5, 0.99, 1.0 - 1e-6]
        .iter()
        .map(|&g| F::from_f64(g))
        .collect();
    gs.push(F::ONE_MINUS_EPSILON);
    gs.push(F::ONE);
    gs.push(F::nan());
    gs.push(F::infinity());
    for g in gs {
        for sign in [F::ONE, -F::ONE] {
            let g = g * sign;
            family.try_one(
                &format!("g {g:e}"),
                || HenyeyGreenstein::<F>::new(g),
                |s| direction_fault(s, &axis, sphere, never, PdfAgreement::Measured, &mut worst),
            );
        }
    }
    family.finish(report);
    measured(report, subject, worst);

    let subject = format!(
        "VonMisesFisher κ = 0, 709, 710, 1e6, 1e10 and beyond [{}]",
        F::NAME
    );
    let mut family = Family::new(subject.clone());
    let mut worst = 0.0f64;
    let kappas: Vec<F> = [
        0.0, 1e-300, 1e-30, 1e-10, 1e-3, 1.0, 709.0, 710.0, 1e6, 1e10, 1e11, -1.0,
    ]
    .iter()
    .map(|&k| F::from_f64(k))
    .chain([F::nan(), F::infinity(), F::max_value()])
    .collect();
    for kappa in kappas {
        family.try_one(
            &format!("κ {kappa:e}"),
            || VonMisesFisher::<F>::new(kappa),
            |s| direction_fault(s, &axis, sphere, never, PdfAgreement::Measured, &mut worst),
        );
    }
    family.finish(report);
    measured(report, subject, worst);

    // The refusals above must be the typed errors; this counts that they were.
    let refused: [Result<(), ScatterError>; 3] = [
        Ggx::<F>::isotropic(F::ZERO).map(|_| ()),
        HenyeyGreenstein::<F>::new(F::ONE).map(|_| ()),
        VonMisesFisher::<F>::new(-F::ONE).map(|_| ()),
    ];
    let wrong = refused.iter().filter(|r| r.is_ok()).count() as u64;
    report.add(
        "extreme",
        format!("mc-scatter refusals α = 0, g = 1, κ = −1 [{}]", F::NAME),
        "a typed ScatterError",
        if wrong == 0 { "ok" } else { "accepted" },
        "",
        "holds",
        3,
        wrong,
    );
}
