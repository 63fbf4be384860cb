//! Spherical triangles (the light-sampling geometry of issue 14), in f32 and f64.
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
use mc_hemisphere::{EqualAreaSphere, SphericalTriangle, WarpError};

struct TriangleCase {
    name: &'static str,
    vertices: [V; 3],
    /// Bound on the round-trip error in ε, for u in [0.05, 0.95]², per precision (f32, f64).
    round_trip_eps: [f64; 2],
    /// Bound on the Jacobian check (f64), with its finite-difference step.
    jacobian: (f64, f64),
}

fn horizon_triangle(elevation: f64) -> [V; 3] {
    // Three vertices around the shading point, 120° apart, `elevation` above the horizon:
    // pbrt-v4's #211 configuration (a triangle covering nearly the whole hemisphere).
    let z = elevation.tan();
    let at = |deg: f64| {
        let p = deg.to_radians();
        [p.cos(), p.sin(), z]
    };
    [at(90.0), at(210.0), at(330.0)]
}

fn triangle_cases() -> Vec<TriangleCase> {
    vec![
        TriangleCase {
            name: "octant",
            vertices: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
            round_trip_eps: [16.0, 16.0],
            jacobian: (1e-6, 1e-4),
        },
        TriangleCase {
            name: "oblique, clockwise",
            vertices: [[2.0, -1.0, 1.5], [-0.5, -1.0, 3.0], [0.3, 2.0, 0.7]],
            round_trip_eps: [16.0, 16.0],
            jacobian: (1e-6, 1e-4),
        },
        TriangleCase {
            name: "tiny 5e-11 sr (REFERENCE)",
            vertices: [[1.0, 0.0, 1e5], [0.0, 1.0, 1e5], [0.0, 0.0, 1e5]],
            round_trip_eps: [64.0, 64.0],
            jacobian: (1e-3, 1e-4),
        },
        TriangleCase {
            name: "tiny off-axis",
            vertices: [
                [3e4, 4e4, 1e4],
                [3e4 + 1.0, 4e4, 1e4],
                [3e4, 4e4 + 0.5, 1e4 + 0.3],
            ],
            round_trip_eps: [4e5, 4e5],
            jacobian: (1e-3, 1e-4),
        },
        TriangleCase {
            name: "needle",
            vertices: [[0.0, 0.0, 1.0], [1.0, 1e-6, 1.0], [1.0, -1e-6, 1.0]],
            round_trip_eps: [64.0, 64.0],
            jacobian: (1e-3, 1e-4),
        },
        TriangleCase {
            name: "nearly 2π: 1e-2 rad above the horizon",
            vertices: horizon_triangle(1e-2),
            round_trip_eps: [256.0, 256.0],
            jacobian: (1e-3, 1e-4),
        },
        TriangleCase {
            name: "nearly 2π: 1e-4 rad above the horizon (pbrt-v4 #211)",
            vertices: horizon_triangle(1e-4),
            round_trip_eps: [3e4, 3e4],
            jacobian: (1e-2, 1e-5),
        },
        TriangleCase {
            // Two vertices 1e-3 rad from antipodal, the third at the pole: Ω = π − atan(1e-3).
            // The edge between the near-antipodes is itself ill-conditioned (an ε change of a
            // unit vector tilts its plane by ε/1e-3), so round trips lose that factor.
            name: "lune: two vertices 1e-3 rad from antipodal",
            vertices: [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [-1.0, 1e-3, 0.0]],
            round_trip_eps: [1e4, 1e4],
            jacobian: (1e-6, 1e-4),
        },
        TriangleCase {
            name: "touching the horizon",
            vertices: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [-0.3, -0.3, 1e-3]],
            round_trip_eps: [4e3, 4e3],
            jacobian: (1e-3, 1e-4),
        },
    ]
}

fn spherical_triangles<F: Float>() {
    let (k, label) = if F::MANTISSA_DIGITS == 24 {
        (0, "f32")
    } else {
        (1, "f64")
    };
    for case in triangle_cases() {
        let [a, b, c] = case.vertices;
        let tri = SphericalTriangle::<F>::new(v::<F>(a), v::<F>(b), v::<F>(c))
            .unwrap_or_else(|e| panic!("{}: {e}", case.name));
        // The vertices as F holds them, in f64, normalized.
        let [da, db, dc] = [a, b, c].map(|p| f64v::<F>(v::<F>(p)).normalize());
        let omega = tri.solid_angle().into_f64();
        assert!(
            omega > 0.0 && omega < 2.0 * core::f64::consts::PI,
            "{}",
            case.name
        );
        let density = tri.density();
        let tol = 32.0 * eps::<F>();
        for u in inputs::<F>() {
            let (w, pdf) = tri.sample_with_pdf(u);
            let dw = f64v::<F>(w);
            assert!(
                dw.is_finite() && (dw.length() - 1.0).abs() <= 4.0 * eps::<F>(),
                "{} {label}: {u:?} -> {dw:?}",
                case.name
            );
            let sides = [
                side(da, db, dc, dw),
                side(db, dc, da, dw),
                side(dc, da, db, dw),
            ];
            assert!(
                sides.iter().all(|&s| s >= -tol),
                "{} {label}: {u:?} -> {dw:?} outside by {sides:?}",
                case.name
            );
            assert_eq!(pdf, density);
            assert_eq!(tri.pdf(w), density, "{} {label}: {u:?}", case.name);
            let back = tri.invert(w);
            assert!(back.iter().all(|x| *x >= F::ZERO && *x < F::ONE));
        }
        let worst = round_trip(&tri, 0.05);
        println!(
            "spherical triangle {label} {}: Ω = {omega:e}, round trip worst (u0, u1) = ({:.1}, {:.1}) ε",
            case.name, worst[0], worst[1]
        );
        assert!(
            worst[0] <= case.round_trip_eps[k] && worst[1] <= case.round_trip_eps[k],
            "{} {label}: round trip {worst:?} ε",
            case.name
        );
        // Directions outside get density 0.
        assert_eq!(tri.pdf(-f64_to::<F>((da + db + dc).normalize())), F::ZERO);
    }
}

#[test]
fn spherical_triangles_f32() {
    spherical_triangles::<f32>();
}

#[test]
fn spherical_triangles_f64() {
    spherical_triangles::<f64>();
}

#[test]
fn spherical_triangle_solid_angles_are_exact() {
    // REFERENCE.md: the octant is π/2, the tiny triangle 4.99999999975e-11 sr.
    let octant = SphericalTriangle::<f64>::new(DVec3::X, DVec3::Y, DVec3::Z).unwrap();
    assert!((octant.solid_angle() - core::f64::consts::FRAC_PI_2).abs() <= 2e-16);
    let octant32 = SphericalTriangle::<f32>::new(Vec3::X, Vec3::Y, Vec3::Z).unwrap();
    assert!((octant32.solid_angle() - core::f32::consts::FRAC_PI_2).abs() <= 2e-7);
    let tiny = [[1.0, 0.0, 1e5], [0.0, 1.0, 1e5], [0.0, 0.0, 1e5]];
    let exact = 4.999_999_999_75e-11;
    let t64 = SphericalTriangle::<f64>::new(d(tiny[0]), d(tiny[1]), d(tiny[2])).unwrap();
    assert!((t64.solid_angle() - exact).abs() <= 1e-14 * exact);
    let t32 =
        SphericalTriangle::<f32>::new(v::<f32>(tiny[0]), v::<f32>(tiny[1]), v::<f32>(tiny[2]))
            .unwrap();
    assert!((t32.solid_angle() as f64 - exact).abs() <= 4e-7 * exact);
    // Any vertex order and scale gives the same solid angle.
    let t = SphericalTriangle::<f64>::new(d(tiny[2]) * 7.0, d(tiny[1]), d(tiny[0]) * 1e-3).unwrap();
    assert!((t.solid_angle() - exact).abs() <= 1e-14 * exact);
}

#[test]
fn spherical_triangle_solid_angle_matches_quadrature() {
    for case in triangle_cases() {
        let [a, b, c] = case.vertices.map(d);
        let tri = SphericalTriangle::<f64>::new(a, b, c).unwrap();
        // Independent of the formula: the fixed-grid quadrature over the planar triangle, or,
        // for the triangles nearly covering the hemisphere (an integrand peaked in a 1e-4-wide
        // spot), the sum of the three sub-triangles that the pole (inside) forms with the edges.
        let q = if case.name.starts_with("lune") {
            core::f64::consts::PI - 1e-3f64.atan()
        } else if case.name.contains("2π") || case.name.contains("horizon") {
            let z = DVec3::Z;
            [(a, b), (b, c), (c, a)]
                .iter()
                .map(|&(p, q)| {
                    SphericalTriangle::<f64>::new(z, p, q)
                        .unwrap()
                        .solid_angle()
                })
                .sum()
        } else {
            quadrature_solid_angle_triangle(a, b, c)
        };
        let rel = (q - tri.solid_angle()).abs() / tri.solid_angle();
        // The quadrature itself is the weak part for the grazing cases (an integrand peaked at
        // the vertex nearest the horizon).
        // The lune's Ω is itself conditioned like ε/1e-3 (tilting the plane of the long edge
        // by ε/1e-3 changes the lune's angle by as much).
        let tol = if case.name.starts_with("lune") {
            1e-12
        } else if case.name.contains("2π") || case.name.contains("horizon") {
            1e-14
        } else {
            1e-9
        };
        assert!(
            rel <= tol,
            "{}: Ω = {}, quadrature {q}, rel {rel:e}",
            case.name,
            tri.solid_angle()
        );
    }
}

#[test]
fn spherical_triangle_density_is_the_jacobian() {
    for case in triangle_cases() {
        let [a, b, c] = case.vertices.map(d);
        let tri = SphericalTriangle::<f64>::new(a, b, c).unwrap();
        let (tol, step) = case.jacobian;
        let err = jacobian_error(&tri, step, 0.05);
        println!("spherical triangle {}: |J·pdf − 1| ≤ {err:e}", case.name);
        assert!(err <= tol, "{}: |J·pdf − 1| = {err:e}", case.name);
    }
}

#[test]
fn spherical_triangle_typed_errors() {
    let z = DVec3::ZERO;
    assert_eq!(
        SphericalTriangle::<f64>::new(DVec3::X, z, DVec3::Z),
        Err(WarpError::ZeroVector { index: 1 })
    );
    assert!(matches!(
        SphericalTriangle::<f64>::new(DVec3::X, DVec3::Y, DVec3::new(f64::NAN, 0.0, 1.0)),
        Err(WarpError::NonFiniteVector { index: 2, .. })
    ));
    assert!(matches!(
        SphericalTriangle::<f32>::new(Vec3::X, Vec3::new(f32::INFINITY, 0.0, 1.0), Vec3::Z),
        Err(WarpError::NonFiniteVector { index: 1, .. })
    ));
    // Collinear as seen from the point (coplanar with it): zero solid angle.
    assert!(matches!(
        SphericalTriangle::<f64>::new(
            DVec3::X,
            DVec3::new(1.0, 1.0, 1.0),
            DVec3::new(2.0, 2.0, 2.0)
        ),
        Err(WarpError::DegenerateTriangle { .. })
    ));
    // Three directions on a great circle (the ambiguous half sphere).
    assert!(matches!(
        SphericalTriangle::<f32>::new(Vec3::X, Vec3::Y, Vec3::new(-1.0, -1.0, 0.0)),
        Err(WarpError::DegenerateTriangle { .. })
    ));
    // A repeated vertex.
    assert!(matches!(
        SphericalTriangle::<f64>::new(DVec3::X, DVec3::X * 3.0, DVec3::Z),
        Err(WarpError::DegenerateTriangle { .. })
    ));
    // Tiny and huge coordinates are fine (the directions are what count).
    let t =
        SphericalTriangle::<f32>::new(Vec3::X * 1e-30, Vec3::Y * 1e-30, Vec3::Z * 1e30).unwrap();
    assert!((t.solid_angle() - core::f32::consts::FRAC_PI_2).abs() <= 2e-7);
}

#[test]
fn random_spherical_triangles_stay_inside() {
    // 300 random triangles (vertex directions uniform on the sphere, any size), 64 samples
    // each: finite, unit, inside, pdf consistent; f32 and f64 from the same vertices.
    let mut rng = Hash(0x5eed_0014);
    let mut made = 0;
    for _ in 0..300 {
        let mut p = [[0.0; 3]; 3];
        for q in &mut p {
            let w = EqualAreaSphere.sample([rng.uniform::<f64>(), rng.uniform::<f64>()]);
            let scale = 10f64.powf(6.0 * rng.uniform::<f64>() - 3.0);
            *q = (w * scale).to_array();
        }
        let Ok(t64) = SphericalTriangle::<f64>::new(d(p[0]), d(p[1]), d(p[2])) else {
            continue;
        };
        made += 1;
        let [da, db, dc] = t64.vertices();
        for _ in 0..64 {
            let u = [rng.uniform::<f64>(), rng.uniform::<f64>()];
            let w = t64.sample(u);
            let s = [
                side(da, db, dc, w),
                side(db, dc, da, w),
                side(dc, da, db, w),
            ];
            assert!(
                s.iter().all(|&x| x >= -32.0 * f64::EPSILON),
                "{p:?} {u:?} {s:?}"
            );
            assert_eq!(t64.pdf(w), t64.density());
        }
        if let Ok(t32) =
            SphericalTriangle::<f32>::new(v::<f32>(p[0]), v::<f32>(p[1]), v::<f32>(p[2]))
        {
            // Judged in f64 against the f32 vertices.
            let [da, db, dc] = p.map(|q| f64v::<f32>(v::<f32>(q)).normalize());
            for _ in 0..16 {
                let u = [rng.uniform::<f32>(), rng.uniform::<f32>()];
                let w = t32.sample(u);
                assert!(w.is_finite() && (w.length() - 1.0).abs() <= 4.0 * f32::EPSILON);
                let dw = f64v::<f32>(w);
                let s = [
                    side(da, db, dc, dw),
                    side(db, dc, da, dw),
                    side(dc, da, db, dw),
                ];
                assert!(
                    s.iter().all(|&x| x >= -32.0 * eps::<f32>()),
                    "{p:?} {u:?} {s:?}"
                );
                assert_eq!(t32.pdf(w), t32.density(), "{p:?} {u:?}");
            }
        }
    }
    assert!(made >= 290);
}
