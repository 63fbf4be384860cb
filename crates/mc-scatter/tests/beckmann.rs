//! Beckmann: D's normalization, Smith's Λ and G1 against quadrature, the visible-normal density
//! (its formula, its mass for grazing wo, χ²), reflection, round trips, extremes, errors.

mod common;

use common::*;
use mc_core::{Float, Vector3};
use mc_scatter::{Beckmann, ScatterError};
use std::f64::consts::PI;

const ROUGHNESSES: [(f64, f64); 6] = [
    (1e-4, 1e-4),
    (0.05, 0.05),
    (0.3, 0.3),
    (1.0, 1.0),
    (0.1, 0.5),
    (0.6, 0.15),
];

const INCIDENT_COS: [f64; 6] = [1.0, 0.8, 0.3, 1e-3, 1e-8, 0.0];

/// erfc a = (2/√π)∫ₐ^∞ e^{−t²} dt by quadrature: independent of the crate's series and
/// continued fraction.
fn erfc_by_quadrature(a: f64) -> f64 {
    if a < 0.0 {
        return 2.0 - erfc_by_quadrature(-a);
    }
    2.0 / PI.sqrt() * integrate(a, a + 12.0, 240, |t| (-t * t).exp())
}

/// Λ(ω) = (e^{−a²}/(a√π) − erfc a)/2 and D(m), the textbook forms with tan θ and φ.
fn reference_lambda(ax: f64, ay: f64, w: [f64; 3]) -> f64 {
    let tan = (w[0] * w[0] + w[1] * w[1]).sqrt() / w[2].abs();
    let phi = w[1].atan2(w[0]);
    let alpha = (phi.cos().powi(2) * ax * ax + phi.sin().powi(2) * ay * ay).sqrt();
    let a = 1.0 / (alpha * tan);
    ((-a * a).exp() / (a * PI.sqrt()) - erfc_by_quadrature(a)) / 2.0
}

fn reference_d(ax: f64, ay: f64, m: [f64; 3]) -> f64 {
    if m[2] <= 0.0 {
        return 0.0;
    }
    let cos2 = m[2] * m[2];
    let tan2 = (m[0] * m[0] + m[1] * m[1]) / cos2;
    let phi = m[1].atan2(m[0]);
    let e = tan2 * (phi.cos().powi(2) / (ax * ax) + phi.sin().powi(2) / (ay * ay));
    (-e).exp() / (PI * ax * ay * cos2 * cos2)
}

fn projected_area<F: Float>(tol: f64) {
    for &(ax, ay) in &ROUGHNESSES {
        let beckmann = Beckmann::<F>::new(F::from_f64(ax), F::from_f64(ay)).unwrap();
        let panels = if ax == ay { 1 } else { 48 };
        let mass = sphere_mass::<F>(true, panels, |m| beckmann.d(m) * m.z());
        println!("{} alpha = ({ax}, {ay}): projected area {mass}", F::NAME);
        assert!((mass - 1.0).abs() <= tol, "alpha ({ax}, {ay}): {mass}");
    }
}

#[test]
fn d_has_unit_projected_area_f32() {
    projected_area::<f32>(2e-6);
}

#[test]
fn d_has_unit_projected_area_f64() {
    projected_area::<f64>(1e-10);
}

fn smith_matches_the_reference<F: Float>(tol: f64) {
    let mut rng = mc_rng::Pcg32::new(8, 9);
    let mut worst = [0.0f64; 3];
    for &(ax, ay) in &ROUGHNESSES {
        let beckmann = Beckmann::<F>::new(F::from_f64(ax), F::from_f64(ay)).unwrap();
        for _ in 0..300 {
            let u: [f64; 2] = rng.uniform_2d();
            let w = at_cos::<F>((1.0 - u[0]).max(1e-6), 2.0 * PI * u[1]);
            let v = widen::<F>(w);
            let lambda = beckmann.lambda(w).into_f64();
            let g1 = beckmann.g1(w).into_f64();
            let reference = reference_lambda(ax, ay, v);
            // Λ relative where it is not negligible against 1 (else absolute).
            worst[0] = worst[0].max((lambda - reference).abs() / reference.max(1e-3));
            worst[1] = worst[1].max((g1 - 1.0 / (1.0 + reference)).abs() * (1.0 + reference));
            let d = beckmann.d(w).into_f64();
            let rd = reference_d(ax, ay, v);
            if rd > 1e-30 {
                worst[2] = worst[2].max((d - rd).abs() / rd);
            }
        }
    }
    println!(
        "{}: Λ {:.2e}, G1 {:.2e}, D {:.2e}",
        F::NAME,
        worst[0],
        worst[1],
        worst[2]
    );
    assert!(worst.iter().all(|&e| e <= tol), "{worst:?}");
}

#[test]
fn smith_matches_the_reference_f32() {
    smith_matches_the_reference::<f32>(2e-5);
}

#[test]
fn smith_matches_the_reference_f64() {
    // The reference's exp(−tan²θ/α²) carries tan²θ's rounding times the exponent (up to ~700).
    smith_matches_the_reference::<f64>(1e-11);
}

fn visible_density_formula_and_mass<F: Float>(mass_tol: f64, formula_tol: f64) {
    let (mut worst_mass, mut worst_formula) = (0.0f64, 0.0f64);
    // f32 checks its rounding on every other roughness (the quadrature is the f64 test's job).
    let step = if F::MANTISSA_DIGITS < 53 { 2 } else { 1 };
    for &(ax, ay) in ROUGHNESSES.iter().step_by(step) {
        let beckmann = Beckmann::<F>::new(F::from_f64(ax), F::from_f64(ay)).unwrap();
        for (i, &cos) in INCIDENT_COS.iter().enumerate() {
            let wo = incident::<F>(cos, i);
            let normals = beckmann.visible_normals(wo).unwrap();
            let panels = if ax == ay { 8 } else { 32 };
            let mass = visible_mass::<F>(wo, panels, |m| normals.pdf(m));
            worst_mass = worst_mass.max((mass - 1.0).abs());
            assert!(
                (mass - 1.0).abs() <= mass_tol,
                "{} alpha ({ax}, {ay}), cos θo = {cos}: mass {mass}",
                F::NAME
            );
            if cos < 1e-3 {
                continue;
            }
            let o = widen::<F>(wo);
            let g1 = 1.0 / (1.0 + reference_lambda(ax, ay, o));
            for u in test_uniforms::<F>(30, 11) {
                let m = normals.sample(u);
                let v = widen::<F>(m);
                let dot = o[0] * v[0] + o[1] * v[1] + o[2] * v[2];
                let expected = g1 * dot.max(0.0) * reference_d(ax, ay, v) / o[2];
                let pdf = normals.pdf(m).into_f64();
                if expected > 1e-30 {
                    worst_formula = worst_formula.max((pdf - expected).abs() / expected);
                }
            }
        }
    }
    println!(
        "{}: visible mass within {worst_mass:.2e} of 1; pdf vs G1·(wo·m)·D/cos within {worst_formula:.2e}",
        F::NAME
    );
    assert!(worst_formula <= formula_tol, "{worst_formula}");
}

#[test]
fn visible_density_formula_and_mass_f32() {
    visible_density_formula_and_mass::<f32>(1e-6, 5e-5);
}

#[test]
fn visible_density_formula_and_mass_f64() {
    visible_density_formula_and_mass::<f64>(1e-10, 1e-11);
}

fn chi_square_visible<F: Float>() {
    let cases = [
        ((0.3, 0.3), 0.8),
        ((0.15, 0.6), 0.5),
        ((1.0, 1.0), 1e-8),
        ((0.5, 0.5), 1.0),
    ];
    for (i, &((ax, ay), cos)) in cases.iter().enumerate() {
        let beckmann = Beckmann::<F>::new(F::from_f64(ax), F::from_f64(ay)).unwrap();
        let wo = incident::<F>(cos, i);
        let normals = beckmann.visible_normals(wo).unwrap();
        let bins = Bins {
            z_lo: 0.0,
            z_hi: 1.0,
            n_z: 16,
            n_phi: 24,
        };
        let name = format!("{} Beckmann visible ({ax}, {ay}) cos θo = {cos}", F::NAME);
        chi_square_lobe::<F>(&name, &normals, bins, 40_000, 90 + i as u64);
    }
    let beckmann = Beckmann::<F>::new(F::from_f64(0.4), F::from_f64(0.2)).unwrap();
    let lobe = beckmann.reflection(incident::<F>(0.6, 1)).unwrap();
    let bins = Bins {
        z_lo: -1.0,
        z_hi: 1.0,
        n_z: 20,
        n_phi: 24,
    };
    let name = format!("{} Beckmann reflection (0.4, 0.2) cos θo = 0.6", F::NAME);
    chi_square_lobe::<F>(&name, &lobe, bins, 40_000, 99);
}

#[test]
fn chi_square_visible_normals_f32() {
    chi_square_visible::<f32>();
}

#[test]
fn chi_square_visible_normals_f64() {
    chi_square_visible::<f64>();
}

fn round_trips<F: Float>(bound: f64) {
    let uniforms = test_uniforms::<F>(200, 23);
    let mut worst = 0.0f64;
    for &(ax, ay) in &ROUGHNESSES {
        let beckmann = Beckmann::<F>::new(F::from_f64(ax), F::from_f64(ay)).unwrap();
        for (i, &cos) in INCIDENT_COS.iter().enumerate() {
            let normals = beckmann.visible_normals(incident::<F>(cos, i)).unwrap();
            for &u in &uniforms {
                let m = normals.sample(u);
                let back = normals.invert(m);
                let e = (back[0].into_f64() - u[0].into_f64())
                    .abs()
                    .max((back[1].into_f64() - u[1].into_f64()).abs());
                assert!(e <= bound, "({ax}, {ay}) cos {cos} u {u:?}: {back:?}");
                worst = worst.max(e);
            }
        }
    }
    println!(
        "{}: worst |invert(sample(u)) − u| = {worst:.2e} = {:.1} ε",
        F::NAME,
        worst / eps::<F>()
    );
}

#[test]
fn round_trips_f32() {
    round_trips::<f32>(16.0 * f32::EPSILON as f64);
}

#[test]
fn round_trips_f64() {
    round_trips::<f64>(32.0 * f64::EPSILON);
}

fn extremes<F: Float>() {
    // The roughest accepted is the precision's maximum (10³ in f64, 10 in f32).
    let alphas = [1e-8, 1e-4, 1.0, Beckmann::<F>::max_alpha()];
    let cosines = [1.0, 0.5, 1e-4, 1e-8, 0.0];
    for &ax in &alphas {
        for &ay in &alphas {
            let beckmann = Beckmann::<F>::new(F::from_f64(ax), F::from_f64(ay)).unwrap();
            for (i, &cos) in cosines.iter().enumerate() {
                let wo = incident::<F>(cos, i);
                let normals = beckmann.visible_normals(wo).unwrap();
                let lobe = normals.reflection();
                assert!(beckmann.g1(wo).is_finite() && beckmann.lambda(wo) >= F::ZERO);
                for u in edge_inputs::<F>().into_iter().step_by(4) {
                    let name = format!("({ax}, {ay}) cos {cos} u {u:?}");
                    let (m, pdf) = normals.sample_with_pdf(u);
                    let v = assert_unit::<F>(&name, m, 4.0);
                    assert!(v[2] > 0.0, "{name}: m = {v:?}");
                    assert!(pdf.is_finite() && pdf >= F::ZERO, "{name}: pdf {pdf}");
                    let back = normals.invert(m);
                    assert!(
                        back.iter().all(|x| *x >= F::ZERO && *x < F::ONE),
                        "{name}: {back:?}"
                    );
                    let (wi, pdf) = lobe.sample_with_pdf(u);
                    assert_unit::<F>(&name, wi, 16.0);
                    assert!(
                        pdf.is_finite() && pdf >= F::ZERO,
                        "{name}: reflected pdf {pdf}"
                    );
                }
            }
        }
    }
}

#[test]
fn extremes_f32() {
    extremes::<f32>();
}

#[test]
fn extremes_f64() {
    extremes::<f64>();
}

#[test]
fn errors_name_the_value_and_the_range() {
    for bad in [0.0, -0.5, 1e-9, 1e5, f64::NAN] {
        let e = Beckmann::<f64>::new(bad, 0.5).unwrap_err();
        assert!(matches!(
            e,
            ScatterError::RoughnessOutOfRange {
                axis: "alpha_x",
                ..
            }
        ));
        assert!(e.to_string().contains(&format!("{bad}")));
    }
    let beckmann = Beckmann::<f32>::isotropic(0.3).unwrap();
    let e = beckmann
        .visible_normals(vec3::<f32>(0.0, 0.0, -1.0))
        .unwrap_err();
    assert!(matches!(e, ScatterError::InvalidIncidentDirection { .. }));
}
