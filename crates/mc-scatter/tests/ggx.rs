//! GGX: D's normalization, Smith's G1, the visible-normal density (its formula, its mass, χ²),
//! the reflected-direction density, round trips, extreme parameters, errors.

mod common;

use common::*;
use mc_core::{Float, Vector3};
use mc_scatter::{Ggx, GgxVisibleNormals, ScatterError, reflect};
use std::f64::consts::PI;

/// D, Λ and G1 written as in REFERENCE.md (with tan θ and φ), in f64: an independent check.
fn reference_d(ax: f64, ay: f64, m: [f64; 3]) -> f64 {
    if m[2] <= 0.0 {
        return 0.0;
    }
    let cos2 = m[2] * m[2];
    let sin2 = m[0] * m[0] + m[1] * m[1];
    let tan2 = sin2 / cos2;
    let phi = m[1].atan2(m[0]);
    let e = tan2 * (phi.cos().powi(2) / (ax * ax) + phi.sin().powi(2) / (ay * ay));
    1.0 / (PI * ax * ay * cos2 * cos2 * (1.0 + e).powi(2))
}

fn reference_g1(ax: f64, ay: f64, w: [f64; 3]) -> f64 {
    let sin2 = w[0] * w[0] + w[1] * w[1];
    let tan2 = sin2 / (w[2] * w[2]);
    let phi = w[1].atan2(w[0]);
    let alpha2 = phi.cos().powi(2) * ax * ax + phi.sin().powi(2) * ay * ay;
    let lambda = (-1.0 + (1.0 + alpha2 * tan2).sqrt()) / 2.0;
    1.0 / (1.0 + lambda)
}

const ROUGHNESSES: [(f64, f64); 6] = [
    (1e-4, 1e-4),
    (0.05, 0.05),
    (0.3, 0.3),
    (1.0, 1.0),
    (0.1, 0.5),
    (0.6, 0.15),
];

/// Incident directions by cos θo, including grazing 10⁻⁸ and exactly 0.
const INCIDENT_COS: [f64; 6] = [1.0, 0.8, 0.3, 1e-3, 1e-8, 0.0];

fn projected_area<F: Float>(tol: f64) {
    for &(ax, ay) in &ROUGHNESSES {
        let ggx = Ggx::<F>::new(F::from_f64(ax), F::from_f64(ay)).unwrap();
        let panels = if ax == ay { 1 } else { 48 };
        let mass = sphere_mass::<F>(true, panels, |m| ggx.d(m) * m.z());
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

fn d_and_g1_match_the_reference<F: Float>(tol: f64) {
    let mut rng = mc_rng::Pcg32::new(3, 4);
    let mut worst = [0.0f64; 3];
    for &(ax, ay) in &ROUGHNESSES {
        let ggx = Ggx::<F>::new(F::from_f64(ax), F::from_f64(ay)).unwrap();
        for _ in 0..2000 {
            let u: [f64; 2] = rng.uniform_2d();
            let z = 1.0 - u[0];
            let w = at_cos::<F>(z.max(1e-6), 2.0 * PI * u[1]);
            let v = widen::<F>(w);
            let d = ggx.d(w).into_f64();
            let g1 = ggx.g1(w).into_f64();
            let lambda = ggx.lambda(w).into_f64();
            let rd = reference_d(ax, ay, v);
            let rg = reference_g1(ax, ay, v);
            worst[0] = worst[0].max((d - rd).abs() / rd);
            worst[1] = worst[1].max((g1 - rg).abs() / rg);
            worst[2] = worst[2].max((g1 - 1.0 / (1.0 + lambda)).abs() / g1);
        }
    }
    println!(
        "{}: D {:.2e}, G1 {:.2e}, G1 vs 1/(1+Λ) {:.2e}",
        F::NAME,
        worst[0],
        worst[1],
        worst[2]
    );
    assert!(worst.iter().all(|&e| e <= tol), "{worst:?}");
}

#[test]
fn d_and_g1_match_the_reference_f32() {
    d_and_g1_match_the_reference::<f32>(1e-5);
}

#[test]
fn d_and_g1_match_the_reference_f64() {
    // The reference's own tan²θ and (1 + Λ) round; 10⁻¹² covers them near the horizon.
    d_and_g1_match_the_reference::<f64>(1e-12);
}

fn visible_density_formula_and_mass<F: Float>(mass_tol: f64, formula_tol: f64) {
    let mut worst_mass = 0.0f64;
    let mut worst_formula = 0.0f64;
    // f32 checks its rounding on every other roughness (the quadrature is the f64 test's job).
    let step = if F::MANTISSA_DIGITS < 53 { 2 } else { 1 };
    for &(ax, ay) in ROUGHNESSES.iter().step_by(step) {
        let ggx = Ggx::<F>::new(F::from_f64(ax), F::from_f64(ay)).unwrap();
        for (i, &cos) in INCIDENT_COS.iter().enumerate() {
            let wo = incident::<F>(cos, i);
            let normals = ggx.visible_normals(wo).unwrap();
            let panels = if ax == ay { 8 } else { 32 };
            let mass = visible_mass::<F>(wo, panels, |m| normals.pdf(m));
            println!(
                "{} ({ax}, {ay}) cos θo = {cos}: visible mass {mass}",
                F::NAME
            );
            worst_mass = worst_mass.max((mass - 1.0).abs());
            assert!(
                (mass - 1.0).abs() <= mass_tol,
                "{} alpha ({ax}, {ay}), cos θo = {cos}: mass {mass}",
                F::NAME
            );
            if cos < 1e-3 {
                continue; // G1/cos θo in the reference rounds badly there
            }
            let o = widen::<F>(wo);
            for u in test_uniforms::<F>(200, 11) {
                let m = normals.sample(u);
                let v = widen::<F>(m);
                let dot = o[0] * v[0] + o[1] * v[1] + o[2] * v[2];
                let expected =
                    reference_g1(ax, ay, o) * dot.max(0.0) * reference_d(ax, ay, v) / o[2];
                let pdf = normals.pdf(m).into_f64();
                if expected > 0.0 {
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

// Mass tolerances: the quadrature's (split where the visible arc closes) and f32's
// rounding of the density (~10⁻⁷ relative).
#[test]
fn visible_density_formula_and_mass_f32() {
    visible_density_formula_and_mass::<f32>(1e-6, 1e-5);
}

#[test]
fn visible_density_formula_and_mass_f64() {
    visible_density_formula_and_mass::<f64>(1e-10, 1e-13);
}

fn chi_square_visible<F: Float>() {
    let cases = [
        ((0.3, 0.3), 0.8),
        ((0.15, 0.6), 0.5),
        ((1.0, 1.0), 1e-8),
        ((0.5, 0.5), 1.0),
    ];
    for (i, &((ax, ay), cos)) in cases.iter().enumerate() {
        let ggx = Ggx::<F>::new(F::from_f64(ax), F::from_f64(ay)).unwrap();
        let wo = incident::<F>(cos, i);
        let normals = ggx.visible_normals(wo).unwrap();
        let bins = Bins {
            z_lo: 0.0,
            z_hi: 1.0,
            n_z: 20,
            n_phi: 40,
        };
        let name = format!("{} GGX visible ({ax}, {ay}) cos θo = {cos}", F::NAME);
        chi_square_lobe::<F>(&name, &normals, bins, 60_000, 17 + i as u64);
    }
}

/// The χ² test has power: a sampler for α = 0.3 judged against the density for α = 0.33, and
/// the reflection judged against a lobe 10% rougher, fail at the same sample count.
#[test]
fn chi_square_rejects_a_shifted_roughness() {
    let wo = incident::<f64>(0.8, 0);
    let right = Ggx::<f64>::isotropic(0.3)
        .unwrap()
        .visible_normals(wo)
        .unwrap();
    let wrong = Ggx::<f64>::isotropic(0.33)
        .unwrap()
        .visible_normals(wo)
        .unwrap();
    let bins = Bins {
        z_lo: 0.0,
        z_hi: 1.0,
        n_z: 20,
        n_phi: 40,
    };
    let p = chi_square_p::<f64>(
        &Mismatched {
            sampler: &right,
            density: &wrong,
        },
        bins,
        60_000,
        17,
    );
    println!("α 0.3 against 0.33: p = {p:e}");
    assert!(p < CHI_SQUARE_FALSE_ALARM, "{p}");
    let right = right.reflection();
    let wrong = Ggx::<f64>::new(0.3, 0.33).unwrap().reflection(wo).unwrap();
    let bins = Bins {
        z_lo: -1.0,
        z_hi: 1.0,
        n_z: 20,
        n_phi: 40,
    };
    let p = chi_square_p::<f64>(
        &Mismatched {
            sampler: &right,
            density: &wrong,
        },
        bins,
        60_000,
        18,
    );
    println!("reflection α (0.3, 0.3) against (0.3, 0.33): p = {p:e}");
    assert!(p < CHI_SQUARE_FALSE_ALARM, "{p}");
}

#[test]
fn chi_square_visible_normals_f32() {
    chi_square_visible::<f32>();
}

#[test]
fn chi_square_visible_normals_f64() {
    chi_square_visible::<f64>();
}

fn reflection<F: Float>(mass_tol: f64, formula_tol: f64) {
    let cases = [((0.3, 0.3), 0.8), ((0.1, 0.5), 0.4), ((1.0, 1.0), 0.05)];
    for (i, &((ax, ay), cos)) in cases.iter().enumerate() {
        let ggx = Ggx::<F>::new(F::from_f64(ax), F::from_f64(ay)).unwrap();
        let wo = incident::<F>(cos, i);
        let lobe = ggx.reflection(wo).unwrap();
        let normals = ggx.visible_normals(wo).unwrap();
        // The density is 0 below z = −cos θo (the half vector's horizon) and jumps there, so
        // the quadrature runs over z ∈ [−cos θo, 1] only.
        let zo = widen::<F>(wo)[2];
        let mass = integrate(-zo, 1.0, 100, |z| {
            let s = ((1.0 - z) * (1.0 + z)).max(0.0).sqrt();
            integrate_phi(256, |phi| lobe.pdf(direction::<F>(z, s, phi)).into_f64())
        });
        println!(
            "{} reflection ({ax}, {ay}) cos θo = {cos}: mass {mass}",
            F::NAME
        );
        assert!((mass - 1.0).abs() <= mass_tol, "{mass}");
        // pdf(ωi) = D_ωo(m)/(4|ωo·m|), from the visible-normal pdf.
        let mut worst = 0.0f64;
        for u in test_uniforms::<F>(300, 5) {
            let (wi, pdf) = lobe.sample_with_pdf(u);
            // 2(ωo·m)m − ωo: the rounding of m, ωo and the products, up to about 11ε.
            assert_unit::<F>("reflected", wi, 16.0);
            let m = normals.sample(u);
            assert_eq!(reflect(wo, m), wi);
            let expected = normals.pdf(m).into_f64() / (4.0 * wo.dot(m).into_f64().abs());
            let from_direction = lobe.pdf(wi).into_f64();
            if expected > 0.0 && expected.is_finite() {
                worst = worst.max((pdf.into_f64() - expected).abs() / expected);
                worst = worst.max((from_direction - expected).abs() / expected);
            }
        }
        println!("  pdf vs D_wo(m)/(4|wo·m|): {worst:.2e}");
        // Round trip through the half vector (ωo + ωi)/|ωo + ωi|, whose rounding is relative
        // to |ωo + ωi| = 2 ωo·m: weighted by that and by √(1 − u₀) as for the normals.
        let mut worst_trip = 0.0f64;
        for u in test_uniforms::<F>(300, 6) {
            let wi = lobe.sample(u);
            let back = lobe.invert(wi);
            let (u0, u1) = (u[0].into_f64(), u[1].into_f64());
            let weight = (1.0 - u0).sqrt() * (wo + wi).length().into_f64().min(1.0);
            let e0 = (back[0].into_f64() - u0).abs();
            let e1 = circular(back[1].into_f64(), u1) * (2.0 * u0).sqrt().min(1.0);
            worst_trip = worst_trip.max(e0.max(e1) * weight);
        }
        println!(
            "  round trip within {:.1} ε (weighted)",
            worst_trip / eps::<F>()
        );
        assert!(worst_trip <= 16.0 * eps::<F>(), "{worst_trip}");
        assert!(worst <= formula_tol, "{worst}");
        let bins = Bins {
            z_lo: -1.0,
            z_hi: 1.0,
            n_z: 20,
            n_phi: 40,
        };
        let name = format!("{} GGX reflection ({ax}, {ay}) cos θo = {cos}", F::NAME);
        chi_square_lobe::<F>(&name, &lobe, bins, 60_000, 40 + i as u64);
    }
}

// Mass tolerances: the quadrature's, which meets the point ωi = −ωo (no half vector, the
// density discontinuous in every direction around it) on the domain's edge z = −cos θo; it
// converges there only slowly in φ (1.5·10⁻⁵ with 64 panels, 8·10⁻⁷ with 256).
#[test]
fn reflection_f32() {
    reflection::<f32>(3e-6, 1e-5);
}

#[test]
fn reflection_f64() {
    reflection::<f64>(2e-6, 1e-12);
}

/// The worst |invert(sample(u)) − u|·√(1 − u₀). Near the cap's lowest point (u₀ → 1) the
/// half vector h = c + ωs is as short as √(1 − u₀) and its rounding (absolute ε) turns its
/// direction by ε/|h|, so the round trip is good to ε/√(1 − u₀) there, not to ε.
fn round_trip_error<F: Float>(normals: &GgxVisibleNormals<F>, uniforms: &[[F; 2]]) -> f64 {
    let mut worst = 0.0f64;
    for &u in uniforms {
        let m = normals.sample(u);
        let back = normals.invert(m);
        let (u0, u1) = (u[0].into_f64(), u[1].into_f64());
        let e0 = (back[0].into_f64() - u0).abs();
        // φ of the cap point is meaningless at its pole (u₀ → 0): weigh by sin θc ≈ √(2u₀).
        let e1 = circular(back[1].into_f64(), u1) * (2.0 * u0).sqrt().min(1.0);
        worst = worst.max(e0.max(e1) * (1.0 - u0).sqrt());
    }
    worst
}

fn round_trips<F: Float>(bound_eps: f64) {
    let uniforms = test_uniforms::<F>(2000, 21);
    let mut worst = 0.0f64;
    for &(ax, ay) in &ROUGHNESSES {
        let ggx = Ggx::<F>::new(F::from_f64(ax), F::from_f64(ay)).unwrap();
        for (i, &cos) in INCIDENT_COS.iter().enumerate() {
            let normals = ggx.visible_normals(incident::<F>(cos, i)).unwrap();
            let e = round_trip_error(&normals, &uniforms);
            assert!(e <= bound_eps * eps::<F>(), "({ax}, {ay}) cos {cos}: {e:e}");
            worst = worst.max(e);
        }
    }
    println!(
        "{}: worst |invert(sample(u)) − u|·√(1 − u₀) = {worst:.2e} = {:.1} ε",
        F::NAME,
        worst / eps::<F>()
    );
}

#[test]
fn round_trips_f32() {
    round_trips::<f32>(64.0);
}

#[test]
fn round_trips_f64() {
    round_trips::<f64>(64.0);
}

fn extremes<F: Float>() {
    let alphas = [1e-8, 1e-4, 1.0, 1e4];
    let cosines = [1.0, 0.5, 1e-4, 1e-8, 0.0];
    for &ax in &alphas {
        for &ay in &alphas {
            let ggx = Ggx::<F>::new(F::from_f64(ax), F::from_f64(ay)).unwrap();
            for (i, &cos) in cosines.iter().enumerate() {
                let wo = incident::<F>(cos, i);
                let normals = ggx.visible_normals(wo).unwrap();
                let lobe = normals.reflection();
                for u in edge_inputs::<F>() {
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
                    let back = lobe.invert(wi);
                    assert!(
                        back.iter().all(|x| *x >= F::ZERO && *x < F::ONE),
                        "{name}: {back:?}"
                    );
                    assert!(ggx.g1(wo).is_finite() && ggx.d(m).is_finite());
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
    for bad in [0.0, -1.0, 1e-9, 2e4, f64::NAN, f64::INFINITY] {
        let e = Ggx::<f64>::new(0.5, bad).unwrap_err();
        assert!(matches!(
            e,
            ScatterError::RoughnessOutOfRange {
                axis: "alpha_y",
                ..
            }
        ));
        let text = e.to_string();
        assert!(
            text.contains("alpha_y") && text.contains("[1e-8, 1e4]"),
            "{text}"
        );
        assert!(text.contains(&format!("{bad}")), "{text}");
        assert!(Ggx::<f32>::isotropic(bad as f32).is_err());
    }
    assert!(Ggx::<f32>::isotropic(1e-8).is_ok() && Ggx::<f32>::isotropic(1e4).is_ok());
    let ggx = Ggx::<f64>::isotropic(0.5).unwrap();
    for bad in [
        vec3::<f64>(0.0, 0.6, -0.8),
        vec3::<f64>(0.0, 0.0, 2.0),
        vec3::<f64>(f64::NAN, 0.0, 1.0),
        vec3::<f64>(0.0, 0.0, 0.0),
    ] {
        let e = ggx.visible_normals(bad).unwrap_err();
        assert!(
            matches!(e, ScatterError::InvalidIncidentDirection { .. }),
            "{e:?}"
        );
        assert!(e.to_string().contains("z >= 0"));
    }
    // A direction rounded to f32 and then widened is still accepted.
    assert!(
        ggx.visible_normals(mc_core::glam::DVec3::new(0.6, 0.0, 0.8))
            .is_ok()
    );
}

/// Reflected directions are unit vectors to within 2ε in f32: |ωi|² − 1, computed exactly in
/// f64 from the f32 components, stays within 4.5ε over a 1024² grid (measured 3.97ε). Without
/// the length-preserving s = 2(ωo·m)/(m·m) and its Newton step, 2(ωo·m)m − ωo reached 10.8ε.
#[test]
fn reflections_are_unit_vectors_to_the_last_bits_f32() {
    let wo = mc_core::glam::Vec3::new(0.6, 0.0, 0.8);
    for alpha in [0.3f32, 1.0] {
        let lobe = Ggx::<f32>::isotropic(alpha)
            .unwrap()
            .reflection(wo)
            .unwrap();
        let mut worst = 0.0f64;
        for i in 0..1024 {
            for j in 0..1024 {
                let u = [(i as f32 + 0.5) / 1024.0, (j as f32 + 0.5) / 1024.0];
                let w = lobe.sample(u);
                let (x, y, z) = (f64::from(w.x()), f64::from(w.y()), f64::from(w.z()));
                worst = worst.max((x * x + y * y + z * z - 1.0).abs() / f64::from(f32::EPSILON));
            }
        }
        assert!(worst <= 4.5, "α = {alpha}: |ωi|² − 1 = {worst}ε");
    }
}
