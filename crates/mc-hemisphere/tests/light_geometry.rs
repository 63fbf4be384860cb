//! The light-sampling geometry of issue 14: planar and spherical triangles, spherical
//! rectangles, the equal-area and lat-long sphere maps, in f32 and f64.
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
mod common;

use common::{Hash, edge_inputs, grid};
use mc_core::glam::{DVec3, Vec3};
use mc_core::{Float, Sampler, Vector3};
use mc_hemisphere::{
    EqualAreaSphere, Frame, LatLong, SphericalRectangle, SphericalTriangle, TriangleSurface,
    UniformTriangle, WarpError, area_to_solid_angle_pdf, solid_angle_to_area_pdf,
    solid_angle_to_uv_pdf, uv_to_solid_angle_pdf,
};

type V = [f64; 3];

fn v<F: Float>(p: V) -> F::Vec3 {
    F::Vec3::new(F::from_f64(p[0]), F::from_f64(p[1]), F::from_f64(p[2]))
}
fn f64v<F: Float>(w: F::Vec3) -> DVec3 {
    DVec3::new(w.x().into_f64(), w.y().into_f64(), w.z().into_f64())
}
fn d(p: V) -> DVec3 {
    DVec3::from_array(p)
}
fn eps<F: Float>() -> f64 {
    F::epsilon().into_f64()
}

/// The uniforms every sampler is run on: a 48×48 grid, the square's edge values, and the
/// corners with ONE_MINUS_EPSILON.
fn inputs<F: Float>() -> Vec<[F; 2]> {
    let mut u = grid::<F>(48);
    u.extend(edge_inputs::<F>());
    u
}

/// Solid angle of the planar triangle (a, b, c) seen from the origin, by quadrature of
/// |n·x|/|x|³ over the triangle (Gauss–Legendre 5-point on a 64×64 Duffy square), in f64.
fn quadrature_solid_angle_triangle(a: DVec3, b: DVec3, c: DVec3) -> f64 {
    let n = (b - a).cross(c - a);
    let nodes = [
        (-0.906_179_845_938_664, 0.236_926_885_056_189),
        (-0.538_469_310_105_683, 0.478_628_670_499_366),
        (0.0, 0.568_888_888_888_889),
        (0.538_469_310_105_683, 0.478_628_670_499_366),
        (0.906_179_845_938_664, 0.236_926_885_056_189),
    ];
    let cells = 64;
    let mut total = 0.0;
    for i in 0..cells {
        for j in 0..cells {
            for &(xi, wi) in &nodes {
                for &(xj, wj) in &nodes {
                    let s = (i as f64 + 0.5 + 0.5 * xi) / cells as f64;
                    let t = (j as f64 + 0.5 + 0.5 * xj) / cells as f64;
                    // Duffy: (s, t) ∈ [0,1]² ↦ barycentrics (1 − s, s(1 − t), st), Jacobian s.
                    let x = a * (1.0 - s) + b * (s * (1.0 - t)) + c * (s * t);
                    let f = n.dot(x).abs() / x.length().powi(3);
                    total += wi * wj * f * s / (4.0 * (cells * cells) as f64);
                }
            }
        }
    }
    total
}

/// The sine of the distance of w to the plane through the origin, x and y, positive on the
/// side of z.
fn side(x: DVec3, y: DVec3, z: DVec3, w: DVec3) -> f64 {
    // det[x, y, ·] from differences (x × y cancels for nearby vertices).
    let det = |p: DVec3| (x - p).dot((y - p).cross(p));
    let s = if det(z) >= 0.0 { 1.0 } else { -1.0 };
    s * det(w) / (x - y).cross(y).length()
}

/// Worst |invert(sample(u)) − u| in units of ε, each coordinate, over the inputs with both
/// coordinates in [lo, 1 − lo].
fn round_trip<F: Float, S: Sampler<F, Uniform = [F; 2]>>(s: &S, lo: f64) -> [f64; 2] {
    let mut worst = [0.0f64; 2];
    for u in grid::<F>(48) {
        let (a, b) = (u[0].into_f64(), u[1].into_f64());
        if a < lo || a > 1.0 - lo || b < lo || b > 1.0 - lo {
            continue;
        }
        let back = s.invert(s.sample(u));
        for k in 0..2 {
            let e = (back[k].into_f64() - u[k].into_f64()).abs() / eps::<F>();
            assert!(e.is_finite(), "non-finite inverse at {u:?}");
            worst[k] = worst[k].max(e);
        }
    }
    worst
}

/// |∂w/∂u₀ × ∂w/∂u₁| · pdf over a 12×12 interior grid by central differences (f64 only): the
/// warp's true density relative to the one it reports. Returns the worst |ratio − 1|.
fn jacobian_error<S: Sampler<f64, Uniform = [f64; 2], Point = DVec3>>(
    s: &S,
    step: f64,
    lo: f64,
) -> f64 {
    let mut worst = 0.0f64;
    for i in 0..12 {
        for j in 0..12 {
            let u = [
                lo + (1.0 - 2.0 * lo) * (i as f64 + 0.5) / 12.0,
                lo + (1.0 - 2.0 * lo) * (j as f64 + 0.5) / 12.0,
            ];
            let du0 =
                (s.sample([u[0] + step, u[1]]) - s.sample([u[0] - step, u[1]])) / (2.0 * step);
            let du1 =
                (s.sample([u[0], u[1] + step]) - s.sample([u[0], u[1] - step])) / (2.0 * step);
            let jac = du0.cross(du1).length();
            let ratio = jac * s.pdf(s.sample(u));
            worst = worst.max((ratio - 1.0).abs());
        }
    }
    worst
}

// ------------------------------------------------------------------------------------------
// Spherical triangles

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

fn f64_to<F: Float>(w: DVec3) -> F::Vec3 {
    v::<F>(w.to_array())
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

// ------------------------------------------------------------------------------------------
// Spherical rectangles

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

// ------------------------------------------------------------------------------------------
// Planar triangles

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
