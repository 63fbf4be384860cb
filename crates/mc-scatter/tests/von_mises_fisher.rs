//! von Mises–Fisher: the exact value at κ = 10⁶, normalization from κ = 0 to 10¹⁰, κ = 0 as
//! the uniform sphere bit for bit, the smooth κ → 0 limit, the cdf, χ², round trips, extremes.

mod common;

use common::*;
use mc_core::{Float, Vector3};
use mc_hemisphere::UniformSphere;
use mc_scatter::{ScatterError, VonMisesFisher};
use std::f64::consts::PI;

const CONCENTRATIONS: [f64; 10] = [0.0, 1e-30, 1e-6, 0.5, 5.0, 100.0, 709.0, 1e3, 1e6, 1e10];

#[test]
fn exact_value_at_the_pole() {
    // REFERENCE.md: κ = 10⁶, cos θ = 1.
    let exact = 159154.94309189534;
    let sharp = VonMisesFisher::<f64>::new(1e6).unwrap();
    let p = sharp.pdf(mc_core::glam::DVec3::Z);
    println!("f64: {p} against {exact}");
    assert!((p - exact).abs() <= 2.0 * f64::EPSILON * exact, "{p}");
    let p32 = VonMisesFisher::<f32>::new(1e6)
        .unwrap()
        .pdf(mc_core::glam::Vec3::Z) as f64;
    assert!(
        (p32 - exact).abs() <= 2.0 * f32::EPSILON as f64 * exact,
        "{p32}"
    );
    // Away from the pole, against the textbook form where it does not overflow (κ = 5).
    let vmf = VonMisesFisher::<f64>::new(5.0).unwrap();
    for cos in [-1.0, -0.3, 0.0, 0.4, 0.99] {
        let w = at_cos::<f64>(cos, 0.3);
        let textbook = 5.0 * (5.0 * w.z).exp() / (4.0 * PI * 5.0f64.sinh());
        let p = vmf.pdf(w);
        assert!(
            (p - textbook).abs() <= 1e-14 * textbook,
            "{cos}: {p} vs {textbook}"
        );
    }
}

fn integrates_to_one<F: Float>(tol: f64) {
    for &kappa in &CONCENTRATIONS {
        let vmf = VonMisesFisher::<F>::new(F::from_f64(kappa)).unwrap();
        let mass = sphere_mass::<F>(false, 1, |w| vmf.pdf(w));
        println!("{} κ = {kappa}: mass {mass}", F::NAME);
        assert!((mass - 1.0).abs() <= tol, "κ = {kappa}: {mass}");
    }
}

#[test]
fn integrates_to_one_f32() {
    integrates_to_one::<f32>(1e-6);
}

#[test]
fn integrates_to_one_f64() {
    integrates_to_one::<f64>(1e-12);
}

fn zero_is_the_uniform_sphere<F: Float>() {
    let vmf = VonMisesFisher::<F>::new(F::ZERO).unwrap();
    for u in test_uniforms::<F>(1000, 3) {
        let w = vmf.sample(u);
        let reference: F::Vec3 = UniformSphere.sample(u);
        assert_eq!(w, reference, "u = {u:?}");
        assert_eq!(vmf.pdf(w), F::INV_FOUR_PI);
        assert_eq!(vmf.sample_with_pdf(u).1, F::INV_FOUR_PI);
        assert_eq!(vmf.invert(w), UniformSphere.invert(w));
    }
    // The limit κ → 0 is smooth: a tiny κ gives the uniform density to rounding.
    for kappa in [1e-30, 1e-20, 1e-8] {
        let tiny = VonMisesFisher::<F>::new(F::from_f64(kappa)).unwrap();
        for cos in [-1.0, 0.0, 1.0] {
            let p = tiny.pdf(at_cos::<F>(cos, 0.0)).into_f64();
            let expected = (1.0 / (4.0 * PI)) * (1.0 + kappa * cos);
            assert!(
                (p - expected).abs() <= 4.0 * eps::<F>() * expected,
                "κ {kappa}: {p}"
            );
        }
        let w = tiny.sample([F::HALF, F::ZERO]);
        assert!(
            w.z().abs() <= F::from_f64(4.0 * eps::<F>() + kappa),
            "{w:?}"
        );
    }
    // The smallest positive κ (subnormal) keeps the normalization 1/(4π).
    let subnormal = VonMisesFisher::<F>::new(F::min_positive_value() * F::epsilon()).unwrap();
    assert_eq!(subnormal.normalization(), F::INV_FOUR_PI);
}

#[test]
fn zero_is_the_uniform_sphere_f32() {
    zero_is_the_uniform_sphere::<f32>();
}

#[test]
fn zero_is_the_uniform_sphere_f64() {
    zero_is_the_uniform_sphere::<f64>();
}

fn cdf_matches_the_map<F: Float>(tol_eps: f64) {
    let mut worst = 0.0f64;
    for &kappa in &CONCENTRATIONS[..7] {
        let vmf = VonMisesFisher::<F>::new(F::from_f64(kappa)).unwrap();
        for u in test_uniforms::<F>(500, 13) {
            let w = vmf.sample(u);
            let z = w.z();
            // u₀ is the mass between the pole and the sample: 1 − cdf(cos θ).
            let from_cdf = 1.0 - vmf.cdf_cos_theta(z).into_f64();
            let p = vmf
                .pdf(w)
                .into_f64()
                .max(vmf.pdf(at_cos::<F>(z.into_f64(), 0.0)).into_f64());
            let conditioning = 2.0 * PI * p * eps::<F>() + eps::<F>();
            worst = worst.max((from_cdf - u[0].into_f64()).abs() / conditioning);
        }
        assert_eq!(vmf.cdf_cos_theta(-F::ONE), F::ZERO);
        assert_eq!(vmf.cdf_cos_theta(F::ONE), F::ONE);
    }
    println!("{}: cdf vs u₀ within {worst:.2} × (2πpε + ε)", F::NAME);
    assert!(worst <= tol_eps, "{worst}");
}

#[test]
fn cdf_matches_the_map_f32() {
    cdf_matches_the_map::<f32>(8.0);
}

#[test]
fn cdf_matches_the_map_f64() {
    cdf_matches_the_map::<f64>(8.0);
}

fn chi_square<F: Float>() {
    for (i, &kappa) in [0.0, 0.5, 5.0].iter().enumerate() {
        let vmf = VonMisesFisher::<F>::new(F::from_f64(kappa)).unwrap();
        let bins = Bins {
            z_lo: -1.0,
            z_hi: 1.0,
            n_z: 40,
            n_phi: 20,
        };
        let name = format!("{} von Mises–Fisher κ = {kappa}", F::NAME);
        chi_square_lobe::<F>(&name, &vmf, bins, 100_000, 80 + i as u64);
    }
}

#[test]
fn chi_square_f32() {
    chi_square::<f32>();
}

#[test]
fn chi_square_f64() {
    chi_square::<f64>();
}

fn round_trips_and_pdf_agreement<F: Float>(bound_eps: f64, pdf_tol: f64) {
    let uniforms = test_uniforms::<F>(3000, 19);
    let (mut worst, mut worst_pdf) = (0.0f64, 0.0f64);
    for &kappa in &CONCENTRATIONS {
        let vmf = VonMisesFisher::<F>::new(F::from_f64(kappa)).unwrap();
        for &u in &uniforms {
            let (w, pdf) = vmf.sample_with_pdf(u);
            let back = vmf.invert(w);
            let (u0, u1) = (u[0].into_f64(), u[1].into_f64());
            let e0 = (back[0].into_f64() - u0).abs();
            let e1 = circular(back[1].into_f64(), u1) * (2.0 * u0).sqrt().min(1.0);
            worst = worst.max(e0.max(e1));
            let direct = vmf.pdf(w).into_f64();
            if direct > 0.0 {
                worst_pdf = worst_pdf.max((pdf.into_f64() - direct).abs() / direct);
            }
        }
    }
    println!(
        "{}: round trip within {worst:.2e} = {:.1} ε; sample_with_pdf vs pdf {worst_pdf:.2e}",
        F::NAME,
        worst / eps::<F>()
    );
    assert!(worst <= bound_eps * eps::<F>(), "{worst}");
    assert!(worst_pdf <= pdf_tol, "{worst_pdf}");
}

#[test]
fn round_trips_f32() {
    round_trips_and_pdf_agreement::<f32>(16.0, 1e-4);
}

#[test]
fn round_trips_f64() {
    round_trips_and_pdf_agreement::<f64>(16.0, 1e-12);
}

fn extremes<F: Float>() {
    for &kappa in &CONCENTRATIONS {
        let vmf = VonMisesFisher::<F>::new(F::from_f64(kappa)).unwrap();
        for u in edge_inputs::<F>() {
            let name = format!("κ {kappa} u {u:?}");
            let (w, pdf) = vmf.sample_with_pdf(u);
            assert_unit::<F>(&name, w, 4.0);
            assert!(pdf.is_finite() && pdf >= F::ZERO, "{name}: {pdf}");
            assert!(vmf.pdf(w).is_finite(), "{name}");
            let back = vmf.invert(w);
            assert!(
                back.iter().all(|x| *x >= F::ZERO && *x < F::ONE),
                "{name}: {back:?}"
            );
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
    for bad in [-1e-300, -1.0, 2e10, f64::NAN, f64::INFINITY] {
        let e = VonMisesFisher::<f64>::new(bad).unwrap_err();
        assert!(matches!(e, ScatterError::ConcentrationOutOfRange { .. }));
        let text = e.to_string();
        assert!(
            text.contains("[0, 1e10]") && text.contains(&format!("{bad}")),
            "{text}"
        );
    }
    assert!(VonMisesFisher::<f32>::new(1e10).is_ok());
    assert!(VonMisesFisher::<f32>::new(-0.0).is_ok());
}
