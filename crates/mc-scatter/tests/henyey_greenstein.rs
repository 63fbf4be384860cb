//! Henyey–Greenstein: the exact value, normalization up to |g| = 1 − 10⁻⁶, the cdf of cos θ,
//! χ², round trips, extremes, errors.

mod common;

use common::*;
use mc_core::Float;
use mc_scatter::{HenyeyGreenstein, ScatterError};
use std::f64::consts::PI;

const ASYMMETRIES: [f64; 11] = [
    0.0,
    0.3,
    -0.3,
    0.9,
    -0.9,
    0.999,
    -0.999,
    0.999999,
    -0.999999,
    0.99999999,
    -0.99999999,
];

/// The asymmetries above that stay inside (−1, 1) when rounded to `F` (±0.99999999 round to
/// ±1 in f32), each as `F`.
fn asymmetries<F: Float>() -> Vec<F> {
    ASYMMETRIES
        .iter()
        .map(|&g| F::from_f64(g))
        .filter(|g| g.abs() < F::ONE)
        .collect()
}

/// The textbook density at cos θ in f64, for a g given in f64 (1 − g² as (1 − g)(1 + g),
/// which is exact for |g| ≥ 1/2 where 1 − g·g is not).
fn reference(g: f64, cos: f64) -> f64 {
    (1.0 - g) * (1.0 + g) / (4.0 * PI * (1.0 + g * g - 2.0 * g * cos).powf(1.5))
}

#[test]
fn exact_value_at_the_forward_peak() {
    // REFERENCE.md: g = 0.999999, cos θ = 1.
    let hg = HenyeyGreenstein::<f64>::new(0.999999).unwrap();
    let peak = hg.pdf(mc_core::glam::DVec3::Z);
    #[allow(clippy::excessive_precision)] // the digits as REFERENCE.md prints them
    let exact = 159154863514.42379;
    println!(
        "f64: {peak} against {exact}: {:.2e}",
        (peak - exact).abs() / exact
    );
    // g = 0.999999 rounds to f64 within 2⁻⁵³; 1 − g carries that as 10⁻¹⁰ relative, tripled.
    assert!((peak - exact).abs() <= 4e-10 * exact, "{peak}");
    assert_eq!(peak, hg.pdf_cos_theta(1.0));
    // The mirrored lobe at the backward pole.
    let back = HenyeyGreenstein::<f64>::new(-0.999999).unwrap();
    assert_eq!(back.pdf(-mc_core::glam::DVec3::Z), peak);
    // f32: g rounds to 1 − 1.013·10⁻⁶; the density is exact for that g.
    let g32 = 0.999999f32;
    let hg32 = HenyeyGreenstein::<f32>::new(g32).unwrap();
    let peak32 = hg32.pdf(mc_core::glam::Vec3::Z) as f64;
    let exact32 = reference(g32 as f64, 1.0);
    assert!(
        (peak32 - exact32).abs() <= 4e-7 * exact32,
        "{peak32} vs {exact32}"
    );
}

fn density_matches_the_textbook<F: Float>(tol: f64) {
    let mut worst = 0.0f64;
    for g in asymmetries::<F>() {
        let hg = HenyeyGreenstein::<F>::new(g).unwrap();
        let g = g.into_f64();
        for i in 0..=200 {
            let cos = -1.0 + 2.0 * i as f64 / 200.0;
            let w = at_cos::<F>(cos, 1.0);
            let cos = widen::<F>(w)[2];
            let expected = reference(g, cos);
            let pdf = hg.pdf(w).into_f64();
            // The textbook form itself cancels in 1 + g² − 2g cos θ near the peak; compare
            // only where it is well conditioned (the quadrature tests cover the rest).
            if (1.0 + g * g - 2.0 * g * cos) > 1e-3 {
                worst = worst.max((pdf - expected).abs() / expected);
            }
        }
    }
    println!("{}: density vs textbook {worst:.2e}", F::NAME);
    assert!(worst <= tol, "{worst}");
}

#[test]
fn density_matches_the_textbook_f32() {
    density_matches_the_textbook::<f32>(2e-5);
}

#[test]
fn density_matches_the_textbook_f64() {
    density_matches_the_textbook::<f64>(1e-12);
}

fn integrates_to_one<F: Float>(tol: f64) {
    for g in asymmetries::<F>() {
        let hg = HenyeyGreenstein::<F>::new(g).unwrap();
        let mass = sphere_mass::<F>(false, 1, |w| hg.pdf(w));
        println!("{} g = {g}: mass {mass}", F::NAME);
        assert!((mass - 1.0).abs() <= tol, "g = {g}: {mass}");
    }
}

#[test]
fn integrates_to_one_f32() {
    integrates_to_one::<f32>(1e-6);
}

#[test]
fn integrates_to_one_f64() {
    integrates_to_one::<f64>(1e-11);
}

fn cdf_is_the_integral_of_the_density<F: Float>(tol: f64) {
    let mut worst = 0.0f64;
    // Up to |g| = 0.9: sharper peaks (half-width (1 − g)²/(2g) in 1 − cos θ) need the
    // logarithmic quadrature, and the round-trip test checks their cdf against the map.
    for &g in &ASYMMETRIES[..5] {
        let hg = HenyeyGreenstein::<F>::new(F::from_f64(g)).unwrap();
        let mut previous_c = -1.0;
        let mut integral = 0.0;
        for i in 1..=64 {
            let c = -1.0 + 2.0 * i as f64 / 64.0;
            integral += integrate(previous_c, c, 32, |x| {
                2.0 * PI * hg.pdf_cos_theta(F::from_f64(x)).into_f64()
            });
            previous_c = c;
            let cdf = hg.cdf_cos_theta(F::from_f64(c)).into_f64();
            worst = worst.max((cdf - integral).abs());
        }
        assert_eq!(hg.cdf_cos_theta(-F::ONE), F::ZERO);
        assert_eq!(hg.cdf_cos_theta(F::ONE), F::ONE);
    }
    println!("{}: cdf vs ∫pdf {worst:.2e}", F::NAME);
    assert!(worst <= tol, "{worst}");
}

#[test]
fn cdf_is_the_integral_of_the_density_f32() {
    cdf_is_the_integral_of_the_density::<f32>(2e-6);
}

#[test]
fn cdf_is_the_integral_of_the_density_f64() {
    cdf_is_the_integral_of_the_density::<f64>(1e-10);
}

fn chi_square<F: Float>() {
    for (i, &g) in [0.0, 0.7, -0.5, 0.95].iter().enumerate() {
        let hg = HenyeyGreenstein::<F>::new(F::from_f64(g)).unwrap();
        let bins = Bins {
            z_lo: -1.0,
            z_hi: 1.0,
            n_z: 40,
            n_phi: 20,
        };
        let name = format!("{} Henyey–Greenstein g = {g}", F::NAME);
        chi_square_lobe::<F>(&name, &hg, bins, 100_000, 60 + i as u64);
    }
}

/// The χ² test has power: samples for g = 0.7 against the density for g = 0.72 fail.
#[test]
fn chi_square_rejects_a_shifted_asymmetry() {
    let right = HenyeyGreenstein::<f64>::new(0.7).unwrap();
    let wrong = HenyeyGreenstein::<f64>::new(0.72).unwrap();
    let bins = Bins {
        z_lo: -1.0,
        z_hi: 1.0,
        n_z: 40,
        n_phi: 20,
    };
    let p = chi_square_p::<f64>(
        &Mismatched {
            sampler: &right,
            density: &wrong,
        },
        bins,
        100_000,
        61,
    );
    println!("g 0.7 against 0.72: p = {p:e}");
    assert!(p < CHI_SQUARE_FALSE_ALARM, "{p}");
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
    let uniforms = test_uniforms::<F>(3000, 9);
    let (mut worst, mut worst_pdf, mut worst_cdf) = (0.0f64, 0.0f64, 0.0f64);
    for g in asymmetries::<F>() {
        let hg = HenyeyGreenstein::<F>::new(g).unwrap();
        for &u in &uniforms {
            let (w, pdf) = hg.sample_with_pdf(u);
            let back = hg.invert(w);
            let (u0, u1) = (u[0].into_f64(), u[1].into_f64());
            let e0 = (back[0].into_f64() - u0).abs();
            let e1 = circular(back[1].into_f64(), u1) * (2.0 * u0).sqrt().min(1.0);
            worst = worst.max(e0.max(e1));
            // u₀ is the mass between the lobe's pole and the sample: 1 − cdf for g ≥ 0.
            // cos θ rounds by up to ε, which moves the cdf by 2π·p·ε with p the density
            // between the true and the rounded cos θ: the check is relative to that (and ε).
            let z = mc_core::Vector3::z(w);
            let cdf = hg.cdf_cos_theta(z).into_f64();
            let from_cdf = if g < F::ZERO { cdf } else { 1.0 - cdf };
            let p = hg.pdf(w).into_f64().max(hg.pdf_cos_theta(z).into_f64());
            let conditioning = 2.0 * PI * p * eps::<F>() + eps::<F>();
            worst_cdf = worst_cdf.max((from_cdf - u0).abs() / conditioning);
            let direct = hg.pdf(w).into_f64();
            worst_pdf = worst_pdf.max((pdf.into_f64() - direct).abs() / direct);
        }
    }
    println!(
        "{}: round trip within {worst:.2e} = {:.1} ε; cdf(cos θ) vs u₀ {worst_cdf:.2e}; \
         sample_with_pdf vs pdf {worst_pdf:.2e}",
        F::NAME,
        worst / eps::<F>()
    );
    assert!(worst <= bound_eps * eps::<F>(), "{worst}");
    assert!(worst_cdf <= 8.0, "{worst_cdf}");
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
    let mut gs = asymmetries::<F>();
    gs.push(F::ONE_MINUS_EPSILON);
    gs.push(-F::ONE_MINUS_EPSILON);
    gs.push(F::min_positive_value());
    for g in gs {
        let hg = HenyeyGreenstein::<F>::new(g).unwrap();
        for u in edge_inputs::<F>() {
            let (w, pdf) = hg.sample_with_pdf(u);
            let name = format!("g {g} u {u:?}");
            assert_unit::<F>(&name, w, 4.0);
            assert!(pdf.is_finite() && pdf > F::ZERO, "{name}: {pdf}");
            let p = hg.pdf(w);
            assert!(p.is_finite() && p > F::ZERO, "{name}: {p}");
            let back = hg.invert(w);
            assert!(
                back.iter().all(|x| *x >= F::ZERO && *x < F::ONE),
                "{name}: {back:?}"
            );
            let c = hg.cdf_cos_theta(mc_core::Vector3::z(w));
            assert!(c >= F::ZERO && c <= F::ONE, "{name}: cdf {c}");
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
    for bad in [1.0, -1.0, 1.5, f64::NAN, f64::INFINITY] {
        let e = HenyeyGreenstein::<f64>::new(bad).unwrap_err();
        assert!(matches!(e, ScatterError::AsymmetryOutOfRange { .. }));
        let text = e.to_string();
        assert!(
            text.contains("(-1, 1)") && text.contains(&format!("{bad}")),
            "{text}"
        );
        assert!(HenyeyGreenstein::<f32>::new(bad as f32).is_err());
    }
}
