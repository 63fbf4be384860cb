//! The helpers of the light-geometry tests (`spherical_triangle.rs`, `spherical_rectangle.rs`,
//! `planar_triangle_and_sphere_maps.rs`): vectors in either precision, the uniforms every
//! sampler runs on, an independent quadrature of a triangle's solid angle, the side of an edge
//! plane, the round-trip and Jacobian measures.

use super::{edge_inputs, grid};
use mc_core::glam::DVec3;
use mc_core::{Float, Sampler, Vector3};

pub type V = [f64; 3];

pub fn v<F: Float>(p: V) -> F::Vec3 {
    F::Vec3::new(F::from_f64(p[0]), F::from_f64(p[1]), F::from_f64(p[2]))
}
pub fn f64v<F: Float>(w: F::Vec3) -> DVec3 {
    DVec3::new(w.x().into_f64(), w.y().into_f64(), w.z().into_f64())
}
pub fn d(p: V) -> DVec3 {
    DVec3::from_array(p)
}
pub fn eps<F: Float>() -> f64 {
    F::epsilon().into_f64()
}

/// The uniforms every sampler is run on: a 48×48 grid, the square's edge values, and the
/// corners with ONE_MINUS_EPSILON.
pub fn inputs<F: Float>() -> Vec<[F; 2]> {
    let mut u = grid::<F>(48);
    u.extend(edge_inputs::<F>());
    u
}

/// Solid angle of the planar triangle (a, b, c) seen from the origin, by quadrature of
/// |n·x|/|x|³ over the triangle (Gauss–Legendre 5-point on a 64×64 Duffy square), in f64.
pub fn quadrature_solid_angle_triangle(a: DVec3, b: DVec3, c: DVec3) -> f64 {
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
pub fn side(x: DVec3, y: DVec3, z: DVec3, w: DVec3) -> f64 {
    // det[x, y, ·] from differences (x × y cancels for nearby vertices).
    let det = |p: DVec3| (x - p).dot((y - p).cross(p));
    let s = if det(z) >= 0.0 { 1.0 } else { -1.0 };
    s * det(w) / (x - y).cross(y).length()
}

/// Worst |invert(sample(u)) − u| in units of ε, each coordinate, over the inputs with both
/// coordinates in [lo, 1 − lo].
pub fn round_trip<F: Float, S: Sampler<F, Uniform = [F; 2]>>(s: &S, lo: f64) -> [f64; 2] {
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
pub fn jacobian_error<S: Sampler<f64, Uniform = [f64; 2], Point = DVec3>>(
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

pub fn f64_to<F: Float>(w: DVec3) -> F::Vec3 {
    v::<F>(w.to_array())
}
