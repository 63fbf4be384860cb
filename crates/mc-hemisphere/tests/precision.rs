//! Precision where naive formulas cancel: poles, tiny cones, sharp lobes; degenerate parameters
//! and typed errors.

mod common;

use common::*;
use mc_core::{Float, Vector3};
use mc_hemisphere::{
    CosinePowerLobe, UniformCone, UniformHemisphere, UniformSphere, WarpError, one_minus_cos_theta,
    sin_theta,
};

/// Relative error of sin θ and of 1 − cos θ against f64 references, in units of F's ε.
fn rel_eps<F: Float>(computed: F, exact: f64) -> f64 {
    (computed.into_f64() - exact).abs() / exact.abs() / eps::<F>()
}

/// Near the poles the sphere and hemisphere keep full relative precision in sin θ (no
/// √(1 − z²)): u₀ = 10⁻ᵏ.
fn poles<F: Float>() {
    let mut worst = 0.0f64;
    for k in 1..30 {
        let u0f = F::from_f64(10f64.powi(-k));
        if u0f == F::ZERO {
            continue;
        }
        let u0 = u0f.into_f64();
        // Sphere, north pole: sin θ = 2√(u₀(1 − u₀)).
        let w = UniformSphere.sample([u0f, F::from_f64(0.1)]);
        let e1 = rel_eps(sin_theta(w), 2.0 * (u0 * (1.0 - u0)).sqrt());
        // Sphere, south pole: u₀' = 1 − δ.
        let topf = F::ONE - u0f;
        let top = topf.into_f64();
        // (1 − δ rounds to 1 for tiny δ: no uniform there, so nothing to sample.)
        let e2 = if topf < F::ONE {
            let w = UniformSphere.sample([topf, F::from_f64(0.1)]);
            rel_eps(sin_theta(w), 2.0 * (top * (1.0 - top)).sqrt())
        } else {
            0.0
        };
        // Hemisphere pole: 1 − cos θ = u₀, and its inverse.
        let w = UniformHemisphere.sample([u0f, F::from_f64(0.1)]);
        let e3 = rel_eps(one_minus_cos_theta(w), u0);
        let back = UniformHemisphere.invert(w)[0];
        let e4 = rel_eps(back, u0);
        for (e, what) in [
            (e1, "sphere north"),
            (e2, "sphere south"),
            (e3, "hemisphere 1-cos"),
            (e4, "hemisphere invert"),
        ] {
            assert!(e <= 4.0, "{} {what}: {e} ε at u₀ = {u0:e}", F::NAME);
            worst = worst.max(e);
        }
    }
    println!("{} poles: max relative error {worst:.2} eps", F::NAME);
}

#[test]
fn poles_f32() {
    poles::<f32>();
}

#[test]
fn poles_f64() {
    poles::<f64>();
}

/// The sun (0.27° half-angle) in f32 matches the f64 computation: solid angle, directions and
/// the inverse. Through cos θmax in f32 the cap would be off by ~0.5%.
#[test]
fn sun_cone_in_f32_matches_f64() {
    let theta = 0.27f64.to_radians();
    let exact_d = 2.0 * (0.5 * theta).sin().powi(2);
    let sun32 = UniformCone::<f32>::from_half_angle(theta as f32).unwrap();
    let d32 = sun32.one_minus_cos_theta_max() as f64;
    let theta32 = theta as f32 as f64; // the f32 input itself is rounded
    let exact_d32 = 2.0 * (0.5 * theta32).sin().powi(2);
    assert!(
        (d32 - exact_d32).abs() <= 4.0 * eps::<f32>() * exact_d32,
        "d = {d32} vs {exact_d32}"
    );
    assert!((d32 - exact_d).abs() <= 1e-6 * exact_d);
    let naive = 1.0 - (theta as f32).cos() as f64;
    println!(
        "sun: 1-cos via f32 cos = {naive:e} (rel err {:.1e}), stable = {d32:e} (rel err {:.1e})",
        (naive - exact_d).abs() / exact_d,
        (d32 - exact_d).abs() / exact_d
    );
    let density = sun32.density() as f64;
    assert!((density - 1.0 / (core::f64::consts::TAU * exact_d32)).abs() <= 4e-7 * density);

    let sun64 = UniformCone::<f64>::from_half_angle(theta32).unwrap();
    let mut h = Hash(3);
    let mut worst = 0.0f64;
    for _ in 0..20_000 {
        let u: [f32; 2] = h.uniform2();
        let w32 = sun32.sample(u);
        let w64 = sun64.sample([u[0] as f64, u[1] as f64]);
        // x, y carry full relative precision even though z rounds to within a few ulps of 1.
        let s64 = sin_theta(w64);
        let e = (sin_theta(w32) as f64 - s64).abs() / s64.max(1e-30);
        if u[0] > 1e-6 {
            assert!(e <= 1e-6, "sin θ rel err {e} at {u:?}");
            worst = worst.max(e);
        }
        let angle = ((w32.x as f64 - w64.x).powi(2) + (w32.y as f64 - w64.y).powi(2)).sqrt();
        assert!(angle <= 4e-9, "direction off by {angle} at {u:?}");
        assert!(sun32.pdf(w32) > 0.0);
    }
    println!("sun f32 vs f64: max relative sin θ error {worst:.2e}");
    // Just outside the cap the density is 0 (θ = 1.01 θmax).
    let outside = mc_hemisphere::spherical_direction(
        (1.01 * theta).sin() as f32,
        (1.01 * theta).cos() as f32,
        0.5,
    );
    assert_eq!(sun32.pdf(outside), 0.0);
    let inside = mc_hemisphere::spherical_direction(
        (0.99 * theta).sin() as f32,
        (0.99 * theta).cos() as f32,
        0.5,
    );
    assert_eq!(sun32.pdf(inside), sun32.density());
}

/// A sphere light at α = 30° (sin²α = 1/4): d = 1 − √3/2; and tiny/distant lights.
#[test]
fn sphere_light_cones() {
    let cone = UniformCone::<f64>::from_sin_squared_theta_max(0.25).unwrap();
    assert!((cone.one_minus_cos_theta_max() - (1.0 - 0.75f64.sqrt())).abs() <= 1e-16);
    assert!((cone.solid_angle() - core::f64::consts::TAU * (1.0 - 0.75f64.sqrt())).abs() <= 1e-15);
    for s2 in [1e-10f64, 1e-20, 1e-30] {
        let c32 = UniformCone::<f32>::from_sin_squared_theta_max(s2 as f32).unwrap();
        let exact = (s2 as f32 as f64) / 2.0; // 1 − cos θ ≈ sin²θ/2 for tiny caps
        assert!(
            (c32.one_minus_cos_theta_max() as f64 - exact).abs() <= 1e-6 * exact,
            "{s2}"
        );
        assert!(c32.density().is_finite());
    }
    // The full sphere and the hemisphere as cones.
    let full = UniformCone::<f32>::new(-1.0).unwrap();
    assert_eq!(full.density(), <f32 as Float>::INV_FOUR_PI);
    assert_eq!(full.sample([0.0f32, 0.3]).z, 1.0);
    assert_eq!(
        full.pdf(mc_core::glam::Vec3::new(0.0, 0.0, -1.0)),
        <f32 as Float>::INV_FOUR_PI
    );
    let half = UniformCone::<f64>::new(0.0).unwrap();
    assert_eq!(half.density(), <f64 as Float>::INV_TWO_PI);
}

/// Sharp lobes: f32 against f64 for n up to 10⁶, where cos θ rounds to 1 in f32.
#[test]
fn sharp_lobes_in_f32_match_f64() {
    let mut h = Hash(11);
    for n in [1000.0f64, 5000.0, 1e5, 1e6] {
        let l32 = CosinePowerLobe::<f32>::new(n as f32).unwrap();
        let l64 = CosinePowerLobe::<f64>::new(n as f32 as f64).unwrap();
        let mut worst = 0.0f64;
        for _ in 0..5000 {
            let u: [f32; 2] = h.uniform2();
            let (w32, p32) = l32.sample_with_pdf(u);
            let (w64, p64) = l64.sample_with_pdf([u[0] as f64, u[1] as f64]);
            let s64 = sin_theta(w64);
            if u[0] > 1e-5 {
                let e = (sin_theta(w32) as f64 - s64).abs() / s64;
                assert!(e <= 2e-6, "n={n}: sin θ rel err {e}");
                worst = worst.max(e);
            }
            let ep = (p32 as f64 - p64).abs() / p64;
            assert!(ep <= 1e-5, "n={n}: pdf rel err {ep} ({p32} vs {p64})");
            let q32 = l32.pdf(w32) as f64;
            assert!(
                (q32 - p64).abs() <= 2e-5 * p64,
                "n={n}: pdf(ω) {q32} vs {p64}"
            );
        }
        println!("lobe n={n:e}: f32 max relative sin θ error {worst:.2e}");
    }
    // n = 0 is the uniform hemisphere's density; the pdf at the horizon is 1/(2π) for n = 0, 0 else.
    let flat = CosinePowerLobe::<f64>::new(0.0).unwrap();
    let horizon = mc_core::glam::DVec3::new(1.0, 0.0, 0.0);
    assert_eq!(flat.pdf(horizon), <f64 as Float>::INV_TWO_PI);
    assert_eq!(CosinePowerLobe::<f64>::new(2.0).unwrap().pdf(horizon), 0.0);
    assert_eq!(
        flat.pdf(-horizon + mc_core::glam::DVec3::new(0.0, 0.0, -0.1)),
        0.0
    );
}

fn errors<F: Float>() {
    let nan = F::nan();
    let bad_cos = [
        nan,
        F::from_f64(1.5),
        F::from_f64(-1.0000001),
        F::infinity(),
    ];
    for c in bad_cos {
        match UniformCone::<F>::new(c) {
            Err(WarpError::CosThetaMaxOutOfRange { cos_theta_max }) => {
                assert!(cos_theta_max.is_nan() == c.is_nan())
            }
            other => panic!("cos θmax = {c}: {other:?}"),
        }
    }
    assert!(
        matches!(UniformCone::<F>::new(F::ONE), Err(WarpError::EmptyCone { one_minus_cos_theta_max }) if one_minus_cos_theta_max == 0.0)
    );
    assert!(UniformCone::<F>::new(F::ONE.next_down()).is_ok());
    for t in [nan, -F::epsilon(), F::from_f64(3.2), F::neg_infinity()] {
        assert!(
            matches!(
                UniformCone::<F>::from_half_angle(t),
                Err(WarpError::HalfAngleOutOfRange { .. })
            ),
            "{t}"
        );
    }
    assert!(matches!(
        UniformCone::<F>::from_half_angle(F::ZERO),
        Err(WarpError::EmptyCone { .. })
    ));
    // So small that 1 − cos θmax underflows to 0 or the density overflows.
    assert!(matches!(
        UniformCone::<F>::from_half_angle(F::min_positive_value()),
        Err(WarpError::EmptyCone { .. })
    ));
    for s in [nan, F::from_f64(-0.1), F::from_f64(1.1)] {
        assert!(
            matches!(
                UniformCone::<F>::from_sin_squared_theta_max(s),
                Err(WarpError::SinSquaredThetaMaxOutOfRange { .. })
            ),
            "{s}"
        );
    }
    assert!(matches!(
        UniformCone::<F>::from_sin_squared_theta_max(F::ZERO),
        Err(WarpError::EmptyCone { .. })
    ));
    assert!(UniformCone::<F>::from_sin_squared_theta_max(F::ONE).is_ok());
    for n in [
        nan,
        -F::ONE,
        -F::min_positive_value(),
        F::infinity(),
        F::neg_infinity(),
    ] {
        assert!(
            matches!(
                CosinePowerLobe::<F>::new(n),
                Err(WarpError::InvalidExponent { .. })
            ),
            "{n}"
        );
    }
    assert!(CosinePowerLobe::<F>::new(F::ZERO).is_ok());
    for n in [F::from_f64(1e30), F::max_value()] {
        let lobe = CosinePowerLobe::<F>::new(n).unwrap();
        for u in edge_inputs::<F>() {
            let (w, p) = lobe.sample_with_pdf(u);
            assert!(
                w.x().is_finite() && w.z() > F::ZERO && p.is_finite() && p > F::ZERO,
                "n = {n}, {u:?}"
            );
        }
    }
}

#[test]
fn typed_errors_f32() {
    errors::<f32>();
}

#[test]
fn typed_errors_f64() {
    errors::<f64>();
}

#[test]
fn errors_display_and_implement_error() {
    let all = [
        WarpError::CosThetaMaxOutOfRange { cos_theta_max: 2.0 },
        WarpError::HalfAngleOutOfRange { theta_max: -1.0 },
        WarpError::SinSquaredThetaMaxOutOfRange {
            sin_squared_theta_max: f64::NAN,
        },
        WarpError::EmptyCone {
            one_minus_cos_theta_max: 0.0,
        },
        WarpError::InvalidExponent { exponent: -3.0 },
    ];
    let texts: Vec<String> = all.iter().map(|e| e.to_string()).collect();
    assert!(texts[0].contains('2') && texts[0].contains("[-1, 1]"));
    assert!(texts[2].contains("NaN"));
    assert!(texts[4].contains("-3"));
    for (i, a) in texts.iter().enumerate() {
        for b in &texts[i + 1..] {
            assert_ne!(a, b);
        }
    }
    let boxed: Box<dyn core::error::Error> = Box::new(all[3]);
    assert!(boxed.to_string().contains("empty"));
}

/// The helper functions on exact inputs.
#[test]
fn spherical_helpers_and_density_conversions() {
    use mc_core::glam::{DVec3, Vec3};
    use mc_hemisphere::*;
    let w = DVec3::new(0.36, 0.48, 0.8);
    assert_eq!(cos_theta(w), 0.8);
    assert!((sin_theta(w) - 0.6).abs() <= 1e-16);
    assert!((one_minus_cos_theta(w) - 0.2).abs() <= 1e-16);
    assert!((phi(w) - (0.48f64).atan2(0.36)).abs() <= 1e-16);
    assert_eq!(phi(DVec3::new(-0.0, -0.0, 1.0)), 0.0);
    assert!(phi(DVec3::new(-0.0, -0.0, 1.0)).is_sign_positive());
    assert!(phi(Vec3::new(1.0, -1e-30, 0.0)) < <f32 as Float>::TWO_PI);
    assert!(phi(Vec3::new(-1.0, -1e-30, 0.0)) >= 0.0);
    assert!(phi(DVec3::new(f64::NAN, 0.0, 0.0)).is_nan());
    assert_eq!(sin_theta(Vec3::new(0.8, 0.7, 0.0)), 1.0);
    let d: DVec3 = spherical_direction(0.6, 0.8, core::f64::consts::FRAC_PI_2);
    assert!((d - DVec3::new(0.0, 0.6, 0.8)).length() <= 1e-16);
    let clamped: Vec3 = spherical_direction(1.5f32, -1.5, 0.0);
    assert_eq!(clamped, Vec3::new(1.0, 0.0, -1.0));
    // Area ↔ solid angle round trip and the edge cases.
    let pa = solid_angle_to_area_pdf(0.7f64, 0.3, 2.5);
    assert!((area_to_solid_angle_pdf(pa, -0.3, 2.5) - 0.7).abs() <= 1e-16);
    assert_eq!(area_to_solid_angle_pdf(1.0f64, 0.0, 1.0), f64::INFINITY);
    assert_eq!(area_to_solid_angle_pdf(0.0f64, 0.0, 1.0), 0.0);
    // Disk ↔ hemisphere: the uniform disk lifts to the cosine density.
    let w = mc_hemisphere::CosineHemisphere.sample([0.3f64, 0.8]);
    let pdf_disk: f64 = ConcentricDisk.pdf(mc_core::glam::DVec2::new(w.x, w.y));
    let lifted = disk_to_hemisphere_pdf(pdf_disk, w.z);
    assert!((lifted - CosineHemisphere.pdf(w)).abs() <= 1e-16);
    assert!((hemisphere_to_disk_pdf(lifted, w.z) - pdf_disk).abs() <= 1e-16);
    assert_eq!(disk_to_hemisphere_pdf(1.0f32, -0.1), 0.0);
    assert_eq!(hemisphere_to_disk_pdf(1.0f32, 0.0), f32::INFINITY);
    assert_eq!(hemisphere_to_disk_pdf(0.0f32, 0.0), 0.0);
    let _ = w.length();
}

#[allow(dead_code)]
fn _uses<F: Float>(w: F::Vec3) -> F {
    w.z()
}

/// The direct-lighting use: a sphere light of radiance 1 and angular radius α = 30°, whose centre
/// is β = 20° off the normal (so the whole cap is above the horizon), gives E = π sin²α cos β.
/// Cone sampling toward it (a frame around the light's direction), cosine and uniform
/// hemisphere sampling all converge to it on a stratified grid.
#[test]
fn sphere_light_irradiance_by_three_strategies() {
    use mc_core::glam::DVec3;
    let normal = DVec3::new(0.3, -0.4, 0.866_025_403_784_438_6).normalize();
    let shading = mc_hemisphere::Frame::<f64>::from_normal(normal);
    let beta = 20f64.to_radians();
    let to_light = shading.to_world(DVec3::new(beta.sin() * 0.6, beta.sin() * 0.8, beta.cos()));
    let light_frame = mc_hemisphere::Frame::<f64>::from_normal(to_light);
    let cone = UniformCone::<f64>::from_sin_squared_theta_max(0.25).unwrap();
    let inside = |world: DVec3| world.dot(to_light) >= cone.cos_theta_max();
    let n = 400usize;
    let (mut by_cone, mut by_cosine, mut by_uniform) = (0.0, 0.0, 0.0);
    for i in 0..n {
        for j in 0..n {
            let u = [(i as f64 + 0.5) / n as f64, (j as f64 + 0.5) / n as f64];
            let (local, pdf) = cone.sample_with_pdf(u);
            let world = light_frame.to_world(local);
            by_cone += world.dot(normal).max(0.0) / pdf;
            let (local, pdf) = mc_hemisphere::CosineHemisphere.sample_with_pdf(u);
            let world = shading.to_world(local);
            if pdf > 0.0 && inside(world) {
                by_cosine += local.z / pdf;
            }
            let (local, pdf) = mc_hemisphere::UniformHemisphere.sample_with_pdf(u);
            if inside(shading.to_world(local)) {
                by_uniform += local.z / pdf;
            }
        }
    }
    let count = (n * n) as f64;
    let exact = core::f64::consts::FRAC_PI_4 * beta.cos();
    for (name, estimate, tol) in [
        ("cone", by_cone / count, 1e-8),
        ("cosine", by_cosine / count, 3e-4),
        ("uniform", by_uniform / count, 3e-4),
    ] {
        println!("sphere light by {name}: {estimate:.9} (exact {exact:.9})");
        assert!(
            (estimate - exact).abs() <= tol,
            "{name}: {estimate} vs {exact}"
        );
    }
}
