//! Spherical rectangles (the light-sampling geometry of issue 14), in f32 and f64.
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

use common::Hash;
use common::light::*;
use mc_core::glam::{DVec3, Vec3};
use mc_core::{Float, Vector3};
use mc_hemisphere::{EqualAreaSphere, Frame, SphericalRectangle, WarpError};

struct RectangleCase {
    name: &'static str,
    corner: V,
    edge_x: V,
    edge_y: V,
    /// Round-trip bound in ε for u in [0.01, 0.99]², (f32, f64).
    round_trip_eps: [f64; 2],
    jacobian: (f64, f64),
}

fn rectangle_cases() -> Vec<RectangleCase> {
    vec![
        RectangleCase {
            name: "unit square centred 1 above",
            corner: [-0.5, -0.5, 1.0],
            edge_x: [1.0, 0.0, 0.0],
            edge_y: [0.0, 1.0, 0.0],
            round_trip_eps: [16.0, 16.0],
            jacobian: (1e-6, 1e-4),
        },
        RectangleCase {
            name: "oblique, tilted",
            corner: [0.3, -1.2, 0.8],
            edge_x: [0.6, 0.8, 0.0],
            edge_y: [-0.8 * 0.5, 0.6 * 0.5, 2.0],
            round_trip_eps: [16.0, 16.0],
            jacobian: (1e-6, 1e-4),
        },
        RectangleCase {
            name: "tiny 1e-10 sr head-on",
            corner: [-0.5e-5, -0.5e-5, 1.0],
            edge_x: [1e-5, 0.0, 0.0],
            edge_y: [0.0, 1e-5, 0.0],
            round_trip_eps: [16.0, 16.0],
            jacobian: (1e-3, 1e-4),
        },
        RectangleCase {
            name: "tiny 1e-10 sr off-axis",
            corner: [3e4, -4e4, 2e4],
            edge_x: [0.0, 0.0, 1.0],
            edge_y: [0.8, 0.6, 0.0],
            round_trip_eps: [2.5e5, 2.5e5],
            jacobian: (1e-3, 1e-4),
        },
        RectangleCase {
            name: "touching the horizon (vertical, down to z = 0)",
            corner: [-1.0, 2.0, 0.0],
            edge_x: [2.0, 0.0, 0.0],
            edge_y: [0.0, 0.0, 1.0],
            round_trip_eps: [16.0, 16.0],
            jacobian: (1e-6, 1e-4),
        },
        RectangleCase {
            name: "nearly 2π (2000 × 2000 at height 1)",
            corner: [-1000.0, -1000.0, 1.0],
            edge_x: [2000.0, 0.0, 0.0],
            edge_y: [0.0, 2000.0, 0.0],
            round_trip_eps: [1024.0, 1024.0],
            jacobian: (1e-3, 1e-4),
        },
        RectangleCase {
            name: "thin strip, grazing",
            corner: [1.0, 0.0, 0.01],
            edge_x: [100.0, 0.0, 0.0],
            edge_y: [0.0, 1e-3, 0.0],
            round_trip_eps: [64.0, 64.0],
            jacobian: (1e-3, 1e-4),
        },
    ]
}

fn spherical_rectangles<F: Float>() {
    let (k, label) = if F::MANTISSA_DIGITS == 24 {
        (0, "f32")
    } else {
        (1, "f64")
    };
    for case in rectangle_cases() {
        let rect = SphericalRectangle::<F>::new(
            v::<F>(case.corner),
            v::<F>(case.edge_x),
            v::<F>(case.edge_y),
        )
        .unwrap_or_else(|e| panic!("{}: {e}", case.name));
        let (s, ex, ey) = (
            f64v::<F>(v::<F>(case.corner)),
            f64v::<F>(v::<F>(case.edge_x)),
            f64v::<F>(v::<F>(case.edge_y)),
        );
        let n = ex.cross(ey).normalize();
        let density = rect.density();
        let mut lo = [f64::INFINITY; 2];
        let mut hi = [f64::NEG_INFINITY; 2];
        for u in inputs::<F>() {
            let (w, pdf) = rect.sample_with_pdf(u);
            let dw = f64v::<F>(w);
            assert!(
                dw.is_finite() && (dw.length() - 1.0).abs() <= 4.0 * eps::<F>(),
                "{} {label}: {u:?} -> {dw:?}",
                case.name
            );
            // The hit point on the rectangle's plane, in edge coordinates.
            let t = s.dot(n) / dw.dot(n);
            assert!(
                t > 0.0,
                "{} {label}: {u:?} goes away from the plane",
                case.name
            );
            let p = dw * t - s;
            let (a, b) = (
                p.dot(ex) / ex.length_squared(),
                p.dot(ey) / ey.length_squared(),
            );
            // 32ε of angle at distance t, in units of each edge.
            let slack = 32.0 * eps::<F>() * t * t / s.dot(n).abs();
            assert!(
                a >= -slack / ex.length()
                    && a <= 1.0 + slack / ex.length()
                    && b >= -slack / ey.length()
                    && b <= 1.0 + slack / ey.length(),
                "{} {label}: {u:?} hits ({a}, {b})",
                case.name
            );
            lo = [lo[0].min(a), lo[1].min(b)];
            hi = [hi[0].max(a), hi[1].max(b)];
            assert_eq!(pdf, density);
            assert_eq!(rect.pdf(w), density, "{} {label}: {u:?}", case.name);
        }
        // The samples cover the whole rectangle (pbrt-v4's small-rectangle fallback would too,
        // but with the wrong density; the Jacobian test checks that part).
        let cover = if k == 0 { 0.05 } else { 1e-6 };
        assert!(
            lo[0] <= cover && lo[1] <= cover && hi[0] >= 1.0 - cover && hi[1] >= 1.0 - cover,
            "{} {label}: covers [{lo:?}, {hi:?}]",
            case.name
        );
        let worst = round_trip(&rect, 0.01);
        println!(
            "spherical rectangle {label} {}: Ω = {:e}, round trip worst (u0, u1) = ({:.1}, {:.1}) ε",
            case.name,
            rect.solid_angle().into_f64(),
            worst[0],
            worst[1]
        );
        assert!(
            worst[0] <= case.round_trip_eps[k] && worst[1] <= case.round_trip_eps[k],
            "{} {label}: round trip {worst:?} ε",
            case.name
        );
        assert_eq!(
            rect.pdf(f64_to::<F>(-(s + (ex + ey) * 0.5).normalize())),
            F::ZERO
        );
    }
}

#[test]
fn spherical_rectangles_f32() {
    spherical_rectangles::<f32>();
}

#[test]
fn spherical_rectangles_f64() {
    spherical_rectangles::<f64>();
}

#[test]
fn spherical_rectangle_solid_angles() {
    // Centred a × b at distance h: Ω = 4 asin(ab/√((a² + 4h²)(b² + 4h²))).
    let centred = |a: f64, b: f64, h: f64| {
        4.0 * (a * b / ((a * a + 4.0 * h * h) * (b * b + 4.0 * h * h)).sqrt()).asin()
    };
    for &(a, b, h) in &[
        (1.0, 1.0, 1.0),
        (1e-5, 1e-5, 1.0),
        (2.0, 0.5, 0.1),
        (2000.0, 2000.0, 1.0),
        (1e-7, 3e-6, 0.2),
    ] {
        let exact = centred(a, b, h);
        let r64 = SphericalRectangle::<f64>::new(
            DVec3::new(-a / 2.0, -b / 2.0, h),
            DVec3::X * a,
            DVec3::Y * b,
        )
        .unwrap();
        // The closed form's asin is itself ill-conditioned near 2π: 1e-13 there.
        let tol = if a > 100.0 { 1e-13 } else { 1e-14 };
        assert!(
            (r64.solid_angle() - exact).abs() <= tol * exact,
            "{a} {b} {h}: {} vs {exact}",
            r64.solid_angle()
        );
        let r32 = SphericalRectangle::<f32>::new(
            Vec3::new((-a / 2.0) as f32, (-b / 2.0) as f32, h as f32),
            Vec3::X * a as f32,
            Vec3::Y * b as f32,
        )
        .unwrap();
        assert!(
            (r32.solid_angle() as f64 - exact).abs() <= 4e-6 * exact,
            "f32 {a} {b} {h}: {} vs {exact}",
            r32.solid_angle()
        );
    }
    // 1e-10 sr exactly: the tiny head-on case.
    let tiny = SphericalRectangle::<f64>::new(
        DVec3::new(-0.5e-5, -0.5e-5, 1.0),
        DVec3::X * 1e-5,
        DVec3::Y * 1e-5,
    )
    .unwrap();
    assert!((tiny.solid_angle() - 1e-10).abs() <= 1e-19);
    // Quadrature over the planar rectangle (as two triangles); the nearly-2π one, whose
    // integrand is a 1e-3-wide spike, is covered by the closed form above instead.
    for case in rectangle_cases()
        .into_iter()
        .filter(|c| !c.name.contains("2π"))
    {
        let (s, ex, ey) = (d(case.corner), d(case.edge_x), d(case.edge_y));
        let rect = SphericalRectangle::<f64>::new(s, ex, ey).unwrap();
        let q = quadrature_solid_angle_triangle(s, s + ex, s + ex + ey)
            + quadrature_solid_angle_triangle(s, s + ex + ey, s + ey);
        let rel = (q - rect.solid_angle()).abs() / rect.solid_angle();
        let tol = if case.name.contains("grazing") || case.name.contains("horizon") {
            1e-3
        } else {
            1e-9
        };
        assert!(
            rel <= tol,
            "{}: Ω {} vs quadrature {q} (rel {rel:e})",
            case.name,
            rect.solid_angle()
        );
    }
}

#[test]
fn spherical_rectangle_density_is_the_jacobian() {
    for case in rectangle_cases() {
        let rect =
            SphericalRectangle::<f64>::new(d(case.corner), d(case.edge_x), d(case.edge_y)).unwrap();
        let (tol, step) = case.jacobian;
        let err = jacobian_error(&rect, step, 0.02);
        println!("spherical rectangle {}: |J·pdf − 1| ≤ {err:e}", case.name);
        assert!(err <= tol, "{}: |J·pdf − 1| = {err:e}", case.name);
    }
}

#[test]
fn spherical_rectangle_typed_errors() {
    let new = |s: DVec3, ex: DVec3, ey: DVec3| SphericalRectangle::<f64>::new(s, ex, ey);
    assert!(matches!(
        new(DVec3::new(-1.0, 0.0, 0.0), DVec3::X, DVec3::Y),
        Err(WarpError::PointOnPlane { .. })
    ));
    assert!(matches!(
        new(DVec3::new(5.0, 5.0, 0.0), DVec3::X, DVec3::Y),
        Err(WarpError::PointOnPlane { .. })
    ));
    assert_eq!(
        new(DVec3::Z, DVec3::ZERO, DVec3::Y),
        Err(WarpError::ZeroVector { index: 1 })
    );
    assert_eq!(
        new(DVec3::Z, DVec3::X, DVec3::ZERO),
        Err(WarpError::ZeroVector { index: 2 })
    );
    assert!(matches!(
        new(DVec3::Z, DVec3::X, DVec3::new(0.01, 1.0, 0.0)),
        Err(WarpError::NonOrthogonalEdges { cosine }) if cosine > 0.009
    ));
    assert!(matches!(
        new(DVec3::new(0.0, f64::NAN, 1.0), DVec3::X, DVec3::Y),
        Err(WarpError::NonFiniteVector { index: 0, .. })
    ));
    assert!(matches!(
        SphericalRectangle::<f32>::new(Vec3::Z, Vec3::X, Vec3::new(0.0, f32::INFINITY, 0.0)),
        Err(WarpError::NonFiniteVector { index: 2, .. })
    ));
    // The shading point behind or in front: the same rectangle either way.
    let front = new(DVec3::new(-0.5, -0.5, 1.0), DVec3::X, DVec3::Y).unwrap();
    let back = new(DVec3::new(-0.5, -0.5, -1.0), DVec3::X, DVec3::Y).unwrap();
    assert!((front.solid_angle() - back.solid_angle()).abs() <= 1e-15);
    // Huge and tiny coordinates in f32 (rescaled internally).
    let huge = SphericalRectangle::<f32>::new(
        Vec3::new(-5e30, -5e30, 1e31),
        Vec3::X * 1e31,
        Vec3::Y * 1e31,
    )
    .unwrap();
    let small = SphericalRectangle::<f32>::new(
        Vec3::new(-5e-31, -5e-31, 1e-30),
        Vec3::X * 1e-30,
        Vec3::Y * 1e-30,
    )
    .unwrap();
    assert!((huge.solid_angle() - 4.0 * 0.2f32.asin()).abs() <= 1e-6);
    assert!((small.solid_angle() - 4.0 * 0.2f32.asin()).abs() <= 1e-6);
}

#[test]
fn random_spherical_rectangles_stay_inside() {
    // 300 random rectangles: any orientation, distance 10^±3, edges from 10⁻⁴ to 10² times the
    // distance (so from about 10⁻⁸ sr to nearly 2π, head-on to grazing); 32 samples each in
    // f64 and 16 in f32, judged in f64 on the hit point.
    let mut rng = Hash(0x5eed_0015);
    let mut made = [0usize; 2];
    for _ in 0..300 {
        let dir =
            |rng: &mut Hash| EqualAreaSphere.sample([rng.uniform::<f64>(), rng.uniform::<f64>()]);
        let distance = 10f64.powf(6.0 * rng.uniform::<f64>() - 3.0);
        let corner = dir(&mut rng) * distance;
        let frame = Frame::<f64>::from_normal(dir(&mut rng));
        let lx = distance * 10f64.powf(6.0 * rng.uniform::<f64>() - 4.0);
        let ly = distance * 10f64.powf(6.0 * rng.uniform::<f64>() - 4.0);
        let (ex, ey) = (frame.tangent * lx, frame.bitangent * ly);
        let check = |w: DVec3, s: DVec3, ex: DVec3, ey: DVec3, e: f64| {
            let n = ex.cross(ey).normalize();
            let t = s.dot(n) / w.dot(n);
            assert!(t > 0.0);
            let p = w * t - s;
            let (a, b) = (
                p.dot(ex) / ex.length_squared(),
                p.dot(ey) / ey.length_squared(),
            );
            let slack = 32.0 * e * t * t / s.dot(n).abs();
            assert!(
                a >= -slack / ex.length()
                    && a <= 1.0 + slack / ex.length()
                    && b >= -slack / ey.length()
                    && b <= 1.0 + slack / ey.length(),
                "{s:?} {ex:?} {ey:?}: hits ({a}, {b})"
            );
        };
        if let Ok(r) = SphericalRectangle::<f64>::new(corner, ex, ey) {
            made[1] += 1;
            for _ in 0..32 {
                let u = [rng.uniform::<f64>(), rng.uniform::<f64>()];
                let w = r.sample(u);
                assert!(w.is_finite() && (w.length() - 1.0).abs() <= 4.0 * f64::EPSILON);
                check(w, corner, ex, ey, f64::EPSILON);
                assert_eq!(r.pdf(w), r.density(), "{corner:?} {ex:?} {ey:?} {u:?}");
            }
        }
        let (c32, ex32, ey32) = (
            v::<f32>(corner.to_array()),
            v::<f32>(ex.to_array()),
            v::<f32>(ey.to_array()),
        );
        if let Ok(r) = SphericalRectangle::<f32>::new(c32, ex32, ey32) {
            made[0] += 1;
            for _ in 0..16 {
                let u = [rng.uniform::<f32>(), rng.uniform::<f32>()];
                let w = r.sample(u);
                assert!(w.is_finite() && (w.length() - 1.0).abs() <= 4.0 * f32::EPSILON);
                check(
                    f64v::<f32>(w),
                    f64v::<f32>(c32),
                    f64v::<f32>(ex32),
                    f64v::<f32>(ey32),
                    eps::<f32>(),
                );
                assert_eq!(r.pdf(w), r.density(), "{corner:?} {ex:?} {ey:?} {u:?}");
            }
        }
    }
    // Only a shading point on (or within rounding of) the plane may be refused.
    assert!(made[1] >= 295 && made[0] >= 290, "{made:?}");
}
