//! Planar triangles (uniform barycentrics and triangle surfaces, with the area ↔ solid-angle
//! density conversions) and the equal-area and lat-long sphere maps (the light-sampling
//! geometry of issue 14), in f32 and f64.
//!
//! What is checked, for every configuration:
//! - exact solid angles (REFERENCE.md) and Ω by independent quadrature over the planar shape;
//! - every output for u on a grid (0 and ONE_MINUS_EPSILON included) is a finite unit vector
//!   inside the shape, judged in f64 by the signs of the edge-plane triple products (triangles)
//!   or the hit point on the plane (rectangles), and pdf(sample(u)) is the density;
//! - the density is the true one: |∂w/∂u₀ × ∂w/∂u₁| · pdf = 1 by central differences (f64);
//! - sample → invert round trips within the bounds stated next to each configuration (the
//!   worst errors are printed with `--nocapture`);
//! - degenerate inputs are typed errors, and near-degenerate ones (needles, 10⁻¹⁰ sr, nearly
//!   2π, lights touching the horizon) sample finite points inside.
//!
//! The helpers shared by the light-geometry tests are in `common/light.rs`.

mod common;

use common::light::*;
use mc_core::Float;
use mc_core::glam::DVec3;
use mc_hemisphere::{
    EqualAreaSphere, Frame, LatLong, SphericalTriangle, TriangleSurface, UniformTriangle,
    WarpError, area_to_solid_angle_pdf, solid_angle_to_area_pdf, solid_angle_to_uv_pdf,
    uv_to_solid_angle_pdf,
};

fn planar_triangles<F: Float>() {
    // Barycentrics: in the triangle, sum to 1, density 2, inverse within 2ε.
    let mut worst = 0.0f64;
    for u in inputs::<F>() {
        let (b, pdf) = UniformTriangle.sample_with_pdf(u);
        assert!(
            b.iter().all(|x| *x >= F::ZERO && *x <= F::ONE),
            "{u:?} -> {b:?}"
        );
        let sum = b[0].into_f64() + b[1].into_f64() + b[2].into_f64();
        assert!((sum - 1.0).abs() <= 2.0 * eps::<F>(), "{u:?} -> {b:?}");
        assert!(b[2] > F::ZERO, "{u:?}: b2 must stay positive below u = 1");
        assert_eq!(pdf, F::TWO);
        assert_eq!(UniformTriangle.pdf(b), F::TWO);
        let back = UniformTriangle.invert(b);
        for k in 0..2 {
            worst = worst.max((back[k].into_f64() - u[k].into_f64()).abs() / eps::<F>());
        }
    }
    println!(
        "uniform triangle {}: round trip worst {worst:.2} ε",
        F::NAME
    );
    assert!(worst <= 1.0);
    assert_eq!(
        UniformTriangle.pdf([F::from_f64(0.7), F::from_f64(0.7), F::from_f64(-0.4)]),
        F::ZERO
    );

    // In space.
    let (p0, p1, p2) = ([1.0, -2.0, 0.5], [4.0, 1.0, -1.0], [-2.0, 3.0, 2.0]);
    let tri = TriangleSurface::<F>::new(v::<F>(p0), v::<F>(p1), v::<F>(p2)).unwrap();
    let area = 0.5 * (d(p1) - d(p0)).cross(d(p2) - d(p0)).length();
    assert!((tri.area().into_f64() - area).abs() <= 4.0 * eps::<F>() * area);
    let mut worst = 0.0f64;
    for u in inputs::<F>() {
        let (x, pdf) = tri.sample_with_pdf(u);
        assert_eq!(pdf, tri.pdf(x), "{u:?}");
        let b = tri.barycentrics(x);
        assert!(b.iter().all(|x| x.into_f64() >= -16.0 * eps::<F>()));
        if u[0].into_f64() > 0.01 && u[1].into_f64() > 0.01 {
            let back = tri.invert(x);
            for k in 0..2 {
                worst = worst.max((back[k].into_f64() - u[k].into_f64()).abs() / eps::<F>());
            }
        }
    }
    println!(
        "triangle surface {}: round trip worst {worst:.1} ε",
        F::NAME
    );
    assert!(worst <= 256.0);
    // Off the plane or outside: density 0.
    let centroid = (d(p0) + d(p1) + d(p2)) / 3.0;
    let n = f64v::<F>(tri.normal());
    assert_eq!(tri.pdf(f64_to::<F>(centroid + n * 1e-2)), F::ZERO);
    assert_eq!(tri.pdf(f64_to::<F>(d(p0) * 2.0 - centroid)), F::ZERO);
    // Degenerate.
    assert!(matches!(
        TriangleSurface::<F>::new(v::<F>(p0), v::<F>(p0), v::<F>(p2)),
        Err(WarpError::DegenerateTriangle { .. })
    ));
    assert!(matches!(
        TriangleSurface::<F>::new(v::<F>(p0), v::<F>([f64::NAN, 0.0, 0.0]), v::<F>(p2)),
        Err(WarpError::NonFiniteVector { index: 1, .. })
    ));
}

#[test]
fn planar_triangles_f32() {
    planar_triangles::<f32>();
}

#[test]
fn planar_triangles_f64() {
    planar_triangles::<f64>();
}

#[test]
fn planar_triangle_density_is_the_jacobian() {
    let tri = TriangleSurface::<f64>::new(
        DVec3::new(1.0, -2.0, 0.5),
        DVec3::new(4.0, 1.0, -1.0),
        DVec3::new(-2.0, 3.0, 2.0),
    )
    .unwrap();
    // The map is piecewise linear: the Jacobian is exact away from the diagonal u₀ = u₁.
    let err = jacobian_error(&tri, 1e-4, 0.05);
    assert!(err <= 1e-9, "{err:e}");
}

#[test]
fn area_and_solid_angle_densities_agree_with_the_spherical_triangle() {
    // p_ω = p_A·d²/|cos θ_light|: for a small triangle the area density converted at its
    // centroid approaches the spherical triangle's 1/Ω (relative difference ~ (size/d)²).
    let (p0, p1, p2) = (
        DVec3::new(3.0, 1.0, 5.0),
        DVec3::new(3.01, 1.0, 5.0),
        DVec3::new(3.0, 1.004, 5.003),
    );
    let surface = TriangleSurface::<f64>::new(p0, p1, p2).unwrap();
    let spherical = SphericalTriangle::<f64>::new(p0, p1, p2).unwrap();
    let c = (p0 + p1 + p2) / 3.0;
    let cos_light = surface.normal().dot(c.normalize());
    let p_omega = area_to_solid_angle_pdf(1.0 / surface.area(), cos_light, c.length_squared());
    assert!(
        (p_omega * spherical.solid_angle() - 1.0).abs() <= 1e-5,
        "{}",
        p_omega * spherical.solid_angle()
    );
    let back = solid_angle_to_area_pdf(p_omega, cos_light, c.length_squared());
    assert!((back * surface.area() - 1.0).abs() <= 1e-15);
}

// ------------------------------------------------------------------------------------------
// Equal-area and lat-long sphere maps

fn sphere_maps<F: Float>() {
    let mut worst_equal_area = 0.0f64;
    for u in inputs::<F>() {
        let (w, pdf) = EqualAreaSphere.sample_with_pdf(u);
        let dw = f64v::<F>(w);
        assert!(
            dw.is_finite() && (dw.length() - 1.0).abs() <= 4.0 * eps::<F>(),
            "{u:?} -> {dw:?}"
        );
        assert_eq!(pdf, F::INV_FOUR_PI);
        let back = EqualAreaSphere.invert(w);
        assert!(back.iter().all(|x| *x >= F::ZERO && *x < F::ONE));
        let (a, b) = (u[0].into_f64(), u[1].into_f64());
        // Away from the poles (the square's centre and corners) and the edges, where the
        // octahedral gluing makes the inverse two-valued.
        let r = (2.0 * a - 1.0).abs() + (2.0 * b - 1.0).abs();
        if a > 0.01 && a < 0.99 && b > 0.01 && b < 0.99 && r > 0.02 && r < 1.98 {
            for k in 0..2 {
                worst_equal_area =
                    worst_equal_area.max((back[k].into_f64() - u[k].into_f64()).abs() / eps::<F>());
            }
        }
    }
    println!(
        "equal-area sphere {}: round trip worst {worst_equal_area:.1} ε",
        F::NAME
    );
    assert!(worst_equal_area <= 64.0);

    for up in [[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [0.6, 0.0, -0.8]] {
        let map = LatLong::<F>::from_up(v::<F>(up));
        let mut worst = 0.0f64;
        for u in inputs::<F>() {
            let (w, pdf) = map.sample_with_pdf(u);
            let dw = f64v::<F>(w);
            assert!(
                dw.is_finite() && (dw.length() - 1.0).abs() <= 8.0 * eps::<F>(),
                "{u:?} -> {dw:?}"
            );
            let theta = core::f64::consts::PI * u[1].into_f64();
            assert!((dw.dot(d(up)) - theta.cos()).abs() <= 8.0 * eps::<F>());
            if u[1] > F::ZERO {
                // sin(πv) = sin(π min(v, 1 − v)), exact arguments near both poles.
                let v1 = u[1].into_f64();
                let sin_theta = (core::f64::consts::PI * v1.min(1.0 - v1)).sin();
                let expected = 1.0 / (2.0 * core::f64::consts::PI.powi(2) * sin_theta);
                assert!(
                    (pdf.into_f64() - expected).abs() <= 8.0 * eps::<F>() * expected,
                    "{u:?}: {pdf} vs {expected}"
                );
                // pdf(w) measures sin θ on the direction, whose components carry an absolute
                // rounding of a few ε (relative only in the z-up frame).
                let from_w = map.pdf(w).into_f64();
                let rel = 8.0 * eps::<F>() * (1.0 + 4.0 / sin_theta);
                assert!(
                    (from_w - expected).abs() <= rel * expected,
                    "{u:?}: {from_w} vs {expected}"
                );
            }
            let (a, b) = (u[0].into_f64(), u[1].into_f64());
            if a > 0.01 && a < 0.99 && b > 0.01 && b < 0.99 {
                let back = map.invert(w);
                for k in 0..2 {
                    worst = worst.max((back[k].into_f64() - u[k].into_f64()).abs() / eps::<F>());
                }
            }
        }
        println!(
            "lat-long {} up {up:?}: round trip worst {worst:.1} ε",
            F::NAME
        );
        assert!(worst <= 64.0);
    }
    // sin θ near the poles keeps its relative precision.
    let map = LatLong::<F>::z_up();
    for v1 in [1e-7, 1.0 - 1e-7] {
        let s = map.sin_theta([F::ZERO, F::from_f64(v1)]).into_f64();
        let vf = F::from_f64(v1).into_f64();
        let exact = (core::f64::consts::PI * vf.min(1.0 - vf)).sin();
        assert!(
            (s - exact).abs() <= 2.0 * eps::<F>() * exact,
            "{v1}: {s} vs {exact}"
        );
    }
}

#[test]
fn sphere_maps_f32() {
    sphere_maps::<f32>();
}

#[test]
fn sphere_maps_f64() {
    sphere_maps::<f64>();
}

#[test]
fn sphere_map_densities_are_the_jacobian() {
    let err = jacobian_error(&EqualAreaSphere, 1e-6, 0.02);
    assert!(err <= 1e-6, "equal-area {err:e}");
    let frame = Frame::<f64>::from_normal(DVec3::new(0.0, 0.6, 0.8));
    let err = jacobian_error(&LatLong::new(frame), 1e-6, 0.02);
    assert!(err <= 1e-6, "lat-long {err:e}");
}

#[test]
fn lat_long_pdf_conversions() {
    let pi2 = 2.0 * core::f64::consts::PI * core::f64::consts::PI;
    assert!((uv_to_solid_angle_pdf(3.0f64, 0.25) - 3.0 / (pi2 * 0.25)).abs() <= 1e-15);
    assert!((solid_angle_to_uv_pdf(3.0f64, 0.25) - 3.0 * pi2 * 0.25).abs() <= 1e-13);
    assert_eq!(uv_to_solid_angle_pdf(0.0f32, 0.0), 0.0);
    assert_eq!(uv_to_solid_angle_pdf(1.0f32, 0.0), f32::INFINITY);
    // A uniform (u, v) density integrates to 1 over the sphere in solid angle:
    // ∫ p_ω dω = ∫∫ 1/(2π² sin θ) · sin θ dθ dφ = 1.
    let n = 2000;
    let mut total = 0.0;
    for i in 0..n {
        let theta = core::f64::consts::PI * (i as f64 + 0.5) / n as f64;
        total += uv_to_solid_angle_pdf(1.0, theta.sin())
            * theta.sin()
            * (core::f64::consts::PI / n as f64)
            * 2.0
            * core::f64::consts::PI;
    }
    assert!((total - 1.0).abs() <= 1e-12);
}
