//! Regressions for the faults `cargo xtask stress --only extreme` found in the microfacet lobes:
//! visible normals rounded outside the visible set as u₀ → 1 (and m = +z at exact grazing), and
//! reflection densities of 0 near backscatter, where the half vector ωo + ωi recomputed from
//! the rounded ωi cancels. Each case below failed before the fix (pdf 0, or an accepted
//! roughness whose reflection density underflowed).
//!
//! The invariants are the stress test's: a finite unit sample, inside the support (m.z ≥ 0 and
//! ωo·m ≥ 0 for visible normals), a positive finite `pdf(sample)` and `sample_with_pdf`
//! density, and an inverse in `[0, 1)²`.

use mc_core::{Float, Sampler, Vector3};
use mc_scatter::{Beckmann, Ggx, ScatterError};

mod common;
use common::vec3;

/// The u₀ that reach the cap's rim (the top 64 values below 1), a few ordinary ones, and the
/// bottom 8; u₁ at the azimuths where the failures were (0, 1/4, 1/2, 3/4) and the lowest and
/// highest.
fn uniforms<F: Float>() -> Vec<[F; 2]> {
    let mut first: Vec<F> = [0.25, 0.359375, 0.40625, 0.5, 0.984375]
        .iter()
        .map(|&x| F::from_f64(x))
        .collect();
    let (mut low, mut high) = (F::ZERO, F::ONE_MINUS_EPSILON);
    for k in 0..64 {
        if k < 8 {
            first.push(low);
        }
        first.push(high);
        low = low.next_up();
        high = high.next_down();
    }
    let second: Vec<F> = [0.0, 0.234375, 0.25, 0.265625, 0.5, 0.75]
        .iter()
        .map(|&x| F::from_f64(x))
        .chain([F::ONE_MINUS_EPSILON])
        .collect();
    let mut out = Vec::new();
    for &a in &first {
        for &b in &second {
            out.push([a, b]);
        }
    }
    out
}

fn incident<F: Float>(cos: f64, phi: f64) -> F::Vec3 {
    let sin = (1.0 - cos * cos).sqrt();
    vec3::<F>(sin * phi.cos(), sin * phi.sin(), cos)
}

/// The first broken invariant, as text.
fn fault<F: Float, S: Sampler<F, Uniform = [F; 2], Point = F::Vec3>>(
    s: &S,
    visible_from: Option<F::Vec3>,
) -> Option<String> {
    let eps = F::epsilon().into_f64();
    for u in uniforms::<F>() {
        let (w, p) = s.sample_with_pdf(u);
        let length = w.length_squared().into_f64();
        if !(w.to_array().iter().all(|c| c.is_finite()) && (length - 1.0).abs() <= 16.0 * eps) {
            return Some(format!("u = {u:?}: w = {w:?} not a finite unit vector"));
        }
        if let Some(wo) = visible_from
            && !(w.z() >= F::ZERO && w.dot(wo) >= F::ZERO)
        {
            return Some(format!(
                "u = {u:?}: m = {w:?} not visible (ωo·m = {:e})",
                w.dot(wo)
            ));
        }
        let again = s.pdf(w);
        if !(p.is_finite() && p > F::ZERO && again.is_finite() && again > F::ZERO) {
            return Some(format!(
                "u = {u:?}: w = {w:?}, sample_with_pdf {p:e}, pdf(sample) {again:e}"
            ));
        }
        let back = s.invert(w);
        if !back.iter().all(|&x| x >= F::ZERO && x < F::ONE) {
            return Some(format!("u = {u:?}: invert = {back:?}"));
        }
    }
    None
}

fn ggx_case<F: Float>(ax: f64, ay: f64, cos: f64, phi: f64) {
    let wo = incident::<F>(cos, phi);
    let ggx = Ggx::<F>::new(F::from_f64(ax), F::from_f64(ay)).unwrap();
    let normals = ggx.visible_normals(wo).unwrap();
    let name = format!("{} GGX ({ax:e}, {ay:e}) cos θo {cos:e} φo {phi}", F::NAME);
    if let Some(f) = fault(&normals, Some(wo)) {
        panic!("{name} normals: {f}");
    }
    if let Some(f) = fault(&normals.reflection(), None) {
        panic!("{name} reflection: {f}");
    }
}

fn beckmann_case<F: Float>(ax: f64, ay: f64, cos: f64, phi: f64) {
    let wo = incident::<F>(cos, phi);
    let beckmann = Beckmann::<F>::new(F::from_f64(ax), F::from_f64(ay)).unwrap();
    let normals = beckmann.visible_normals(wo).unwrap();
    let name = format!(
        "{} Beckmann ({ax:e}, {ay:e}) cos θo {cos:e} φo {phi}",
        F::NAME
    );
    if let Some(f) = fault(&normals, Some(wo)) {
        panic!("{name} normals: {f}");
    }
    if let Some(f) = fault(&normals.reflection(), None) {
        panic!("{name} reflection: {f}");
    }
}

/// α = 1 at θo = 60°: u₀ = 1 − 6.8·10⁻¹⁵ gave m = (−0.501, 0, 0.865), ωo·m < 0.
#[test]
fn ggx_normals_stay_visible_as_u0_nears_one() {
    for (ax, ay) in [(1.0, 1.0), (1e-4, 1e-4), (0.3, 1e-4), (1e-4, 1.0)] {
        for phi in [0.0, 0.7] {
            ggx_case::<f64>(ax, ay, 0.5, phi);
            ggx_case::<f32>(ax, ay, 0.5, phi);
        }
    }
    ggx_case::<f64>(1e-8, 1e-8, 1e-4, 0.0);
    ggx_case::<f64>(1e-8, 1e-8, 1e-8, 0.0);
    ggx_case::<f32>(1e-8, 1e-8, 1e-8, 0.0);
}

/// Exact grazing (cos θo = 0): u₀ → 1 at u₁ = 1/2 gave m = +z, ωo·m = 0 and density 0.
#[test]
fn ggx_normals_at_exact_grazing() {
    for (ax, ay) in [
        (1.0, 1.0),
        (1e-4, 1e-4),
        (1e-8, 1e-8),
        (1e4, 1e4),
        (1e-8, 1e4),
    ] {
        ggx_case::<f32>(ax, ay, 0.0, 0.0);
        ggx_case::<f64>(ax, ay, 0.0, 0.0);
    }
}

/// Near backscatter ωo + ωi cancels: at α = 10⁴ and normal incidence ωi.z rounds to −1, the
/// recomputed half vector lies on the horizon and pdf(ωi) was 0 (f32 at u = (0.40625, 0),
/// f64 as u₀ → 1); the same for (10⁻⁸, 10⁴) from cos θo = 1 to 10⁻⁸.
#[test]
fn ggx_reflection_density_near_backscatter() {
    for cos in [1.0, 0.5, 1e-4, 1e-8] {
        for phi in [0.0, 0.7] {
            ggx_case::<f32>(1e4, 1e4, cos, phi);
            ggx_case::<f64>(1e4, 1e4, cos, phi);
            ggx_case::<f32>(1e-8, 1e4, cos, phi);
            ggx_case::<f64>(1e-8, 1e4, cos, phi);
        }
    }
}

/// The reflection's `sample_with_pdf` and `pdf(sample)` are one computation: equal bit for
/// bit, here on ordinary and extreme lobes.
#[test]
fn reflection_sample_with_pdf_is_pdf_of_the_sample() {
    for (ax, ay, cos) in [(0.3, 0.3, 0.8), (1e4, 1e4, 1.0), (1e-8, 1e4, 1e-8)] {
        let wo = incident::<f32>(cos, 0.7);
        let lobe = Ggx::<f32>::new(ax as f32, ay as f32)
            .unwrap()
            .reflection(wo)
            .unwrap();
        for u in uniforms::<f32>() {
            let (wi, pdf) = lobe.sample_with_pdf(u);
            assert_eq!(pdf.to_bits(), lobe.pdf(wi).to_bits(), "u = {u:?}");
        }
    }
}

/// Beckmann at α = 10⁴ in f32 gave reflection densities of 0 at u = (0, 0) (the slopes so steep
/// that ωi.z rounds to −ωo.z and D of the recomputed half vector underflows), and at
/// (10⁻⁸, 10⁴), cos θo = 10⁻⁸ in f64 as u₀ → 1: those roughnesses are now refused with the
/// range, and the largest accepted ones hold the invariants.
#[test]
fn beckmann_refuses_roughness_whose_reflection_density_underflows() {
    for bad in [1e4, 100.0, 10.5] {
        let e = Beckmann::<f32>::new(1.0, bad as f32).unwrap_err();
        assert!(
            matches!(
                e,
                ScatterError::RoughnessOutOfRange {
                    axis: "alpha_y",
                    ..
                }
            ),
            "{e:?}"
        );
        assert!(e.to_string().contains("[1e-8, 1e1]"), "{e}");
    }
    for bad in [1e4, 1.5e3] {
        let e = Beckmann::<f64>::new(1e-8, bad).unwrap_err();
        assert!(e.to_string().contains("[1e-8, 1e3]"), "{e}");
    }
    for cos in [1.0, 0.5, 1e-4, 1e-8, 0.0] {
        beckmann_case::<f32>(10.0, 10.0, cos, 0.0);
        beckmann_case::<f32>(1e-8, 10.0, cos, 0.0);
        beckmann_case::<f32>(1.0, 10.0, cos, 0.0);
        beckmann_case::<f64>(1e3, 1e3, cos, 0.7);
        beckmann_case::<f64>(1e-8, 1e3, cos, 0.0);
    }
}
