//! Regressions from the extreme-geometry stress rows (`xtask/src/stress/extreme/lights.rs`):
//! configurations f32 used to accept and then break at the edge uniforms.

use mc_core::Float;
use mc_core::glam::Vec3;
use mc_hemisphere::{SphericalRectangle, TriangleSurface};

/// The uniforms of one axis: a grid, 0 and the smallest positive floats, the largest below 1,
/// and the values the stress rows failed at.
fn edge_axis() -> Vec<f32> {
    let mut axis: Vec<f32> = (0..16).map(|k| k as f32 / 16.0).collect();
    let (mut lo, mut hi) = (0.0f32, f32::ONE_MINUS_EPSILON);
    for _ in 0..4 {
        axis.push(lo);
        axis.push(hi);
        lo = lo.next_up();
        hi = hi.next_down();
    }
    axis.extend([
        6.1035156e-5f32,
        1e-30,
        1e-10,
        2f32.powi(-20),
        2f32.powi(-40),
    ]);
    axis
}

/// The square [−10³, 10³]² at `height` above the shading point: nearly the whole hemisphere.
fn near_hemisphere(height: f32) -> SphericalRectangle<f32> {
    SphericalRectangle::<f32>::new(
        Vec3::new(-1e3, -1e3, height),
        Vec3::new(2e3, 0.0, 0.0),
        Vec3::new(0.0, 2e3, 0.0),
    )
    .expect("a valid rectangle")
}

#[test]
fn rectangle_just_above_the_point_has_nearly_two_pi() {
    // The two Van Oosterom–Strackee triangles have D = 4√2·h², which vanishes in f32 while
    // their T = 4h does not: the sign of the rounding noise used to pick 0 or π per triangle
    // (Ω = 4π). Ω = 2π − O(h/10³); within 2ε of 2π.
    for height in [1e-10f32, 1e-20, 1e-30, 1e-37, 1e-40] {
        let omega = near_hemisphere(height).solid_angle();
        let two_pi = 2.0 * core::f32::consts::PI;
        assert!(
            (omega - two_pi).abs() <= 2.0 * f32::EPSILON * two_pi,
            "height {height:e}: Ω = {omega}"
        );
    }
}

#[test]
fn rectangle_just_above_the_point_keeps_its_invariants() {
    let axis = edge_axis();
    for height in [1e-3f32, 1e-10, 1e-20, 1e-30, 1e-37] {
        let rect = near_hemisphere(height);
        for &a in &axis {
            for &b in &axis {
                let (w, p) = rect.sample_with_pdf([a, b]);
                let label = format!("height {height:e}, u = ({a:e}, {b:e}): w = {w:?}");
                assert!(w.is_finite(), "{label}");
                assert!(
                    (w.length_squared() - 1.0).abs() <= 16.0 * f32::EPSILON,
                    "{label}"
                );
                assert!(rect.contains(w), "{label}");
                assert!(p > 0.0 && p.is_finite() && rect.pdf(w) == p, "{label}");
                let back = rect.invert(w);
                assert!(
                    back.iter().all(|&c| (0.0..1.0).contains(&c)),
                    "{label}: {back:?}"
                );
            }
        }
    }
}

#[test]
fn rectangle_at_the_stress_uniform_is_finite() {
    // The stress row's failure: (−inf, NaN, inf) at u = (6.1e-5, 1e-45), height 1e-30.
    let w = near_hemisphere(1e-30).sample([6.1035156e-5, 1e-45]);
    assert!(w.is_finite() && w.z > 0.0, "{w:?}");
}

/// Every sample of `t` over the edge uniforms: finite, density 1/area, barycentrics within
/// 16ε of the triangle (the needle's are exact up to the rounding of the point), and invert
/// within `tolerance` of the input.
fn check_surface(t: &TriangleSurface<f32>, tolerance: f32, label: &str) {
    let axis = edge_axis();
    for &a in &axis {
        for &b in &axis {
            let (x, p) = t.sample_with_pdf([a, b]);
            let at = format!("{label}, u = ({a:e}, {b:e}): x = {x:?}");
            assert!(x.is_finite() && p > 0.0 && p.is_finite(), "{at}");
            assert!(t.pdf(x) == p, "{at}");
            let bary = t.barycentrics(x);
            let slack = 16.0 * f32::EPSILON;
            assert!(
                bary.iter().all(|&c| c >= -slack && c <= 1.0 + slack),
                "{at}: {bary:?}"
            );
            let back = t.invert(x);
            assert!(
                (back[0] - a).abs() <= tolerance && (back[1] - b).abs() <= tolerance,
                "{at}: invert {back:?}"
            );
        }
    }
}

#[test]
fn needle_with_an_underflowing_squared_normal() {
    // |n|² = 1e-40 is subnormal in f32: 1/|n|² overflowed, the barycentrics were inf/NaN and
    // invert gave (0.99999994, 0.99999994).
    let t = TriangleSurface::<f32>::new(Vec3::ZERO, Vec3::X, Vec3::new(1.0, 1e-20, 0.0))
        .expect("a thin but valid triangle");
    let expected_area = 0.5e-20f32;
    assert!((t.area() - expected_area).abs() <= 2.0 * f32::EPSILON * expected_area);
    assert_eq!(t.normal(), Vec3::Z);
    // The needle's y coordinates are exact multiples of 1e-20 only up to rounding; the
    // inverse is within a few ε of the input (Heitz's map: one rounding each way).
    check_surface(&t, 4.0 * f32::EPSILON, "needle 1 × 1e-20");
}

#[test]
fn tiny_and_huge_triangles_keep_their_invariants() {
    // Area 1e-30: |n|² = 4e-60 underflowed to 0 and the triangle was refused.
    let tiny = TriangleSurface::<f32>::new(Vec3::ZERO, Vec3::X * 1e-15, Vec3::Y * 2e-15)
        .expect("area 1e-30, density 1e30: representable");
    assert!((tiny.area() - 1e-30).abs() <= 2.0 * f32::EPSILON * 1e-30);
    check_surface(&tiny, 4.0 * f32::EPSILON, "area 1e-30");
    // Coordinates 1e18: |n|² = 3e72 overflowed; |n| = 1.7e36 does not.
    let huge = TriangleSurface::<f32>::new(Vec3::ZERO, Vec3::X * 1e18, Vec3::new(0.0, 1e18, 1e18))
        .expect("finite cross product");
    check_surface(&huge, 4.0 * f32::EPSILON, "coordinates 1e18");
    // A cross product that overflows is still refused with the typed error.
    assert!(TriangleSurface::<f32>::new(Vec3::ZERO, Vec3::X * 1e20, Vec3::Y * 1e20).is_err());
}

#[test]
fn rectangle_just_above_the_point_samples_and_inverts_accurately() {
    // Θ₀ + u₀Ω ≈ −π and N = Δη + η₀·2 sin²(Θ/2) ≈ 2 − 2 cancelled: at height 1e-10 the f32
    // sample at u₀ = 6.1e-5 was 4·10⁴ times too far from the foot, and x − x₀ in the inverse
    // rounded x away (u₀ = 0.1 came back as 0.5, in f64 at height 1e-20 too). Measured now:
    // f32 within 2e-6 of the f64 direction; f64 round trips within 1e-12 relative.
    use mc_core::glam::DVec3;
    for height in [1e-3f64, 1e-6, 1e-10, 1e-20, 1e-30] {
        let r64 = SphericalRectangle::<f64>::new(
            DVec3::new(-1e3, -1e3, height),
            DVec3::new(2e3, 0.0, 0.0),
            DVec3::new(0.0, 2e3, 0.0),
        )
        .expect("valid");
        let r32 = near_hemisphere(height as f32);
        for u0 in [6.1035156e-5f32, 1e-3, 0.1, 0.3, 0.5, 0.7, 0.999] {
            for u1 in [1e-3f32, 0.25, 0.5, 0.9] {
                let u = [f64::from(u0), f64::from(u1)];
                let w64 = r64.sample(u);
                let back = r64.invert(w64);
                for k in 0..2 {
                    assert!(
                        (back[k] - u[k]).abs() <= 1e-12 * u[k].min(1.0 - u[k]),
                        "f64 height {height:e}, u {u:?}: invert {back:?}"
                    );
                }
                if height >= 1e-20 {
                    // (Below, the f32 height 1e-30/1e3 is itself rounded differently.)
                    let w32 = r32.sample([u0, u1]).as_dvec3();
                    // Compared as directions to the hit points: x/z and y/z relative to r/z.
                    let (p32, p64) = (w32 / w32.z, w64 / w64.z);
                    let scale = p64.length();
                    assert!(
                        (p32 - p64).length() <= 2e-6 * scale,
                        "f32 height {height:e}, u {u:?}: {w32:?} vs {w64:?}"
                    );
                }
            }
        }
    }
}
