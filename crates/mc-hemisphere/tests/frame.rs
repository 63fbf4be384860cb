//! Frame orthonormality over 10⁶ random normals and a set near −z, in f32 and f64.

mod common;

use common::*;
use mc_core::{Float, Vector3};
use mc_hemisphere::Frame;

/// The largest |eᵢ·eⱼ − δᵢⱼ| of the frame, computed in f64 from the F components (so the
/// measurement adds no rounding of its own), and the handedness t × b · n.
fn orthonormality_error<F: Float>(frame: &Frame<F>) -> (f64, f64) {
    let e = [
        to_f64::<F>(frame.tangent),
        to_f64::<F>(frame.bitangent),
        to_f64::<F>(frame.normal),
    ];
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let mut worst = 0.0f64;
    for i in 0..3 {
        for j in 0..3 {
            let target = if i == j { 1.0 } else { 0.0 };
            worst = worst.max((dot(e[i], e[j]) - target).abs());
        }
    }
    (worst, dot(cross(e[0], e[1]), e[2]))
}

/// A unit normal computed in f64 and rounded to F.
fn normal<F: Float>(x: f64, y: f64, z: f64) -> F::Vec3 {
    let l = (x * x + y * y + z * z).sqrt();
    F::Vec3::new(F::from_f64(x / l), F::from_f64(y / l), F::from_f64(z / l))
}

fn near_minus_z<F: Float>() -> Vec<F::Vec3> {
    let mut out = vec![
        F::Vec3::new(F::ZERO, F::ZERO, -F::ONE),
        F::Vec3::new(F::ZERO, F::ZERO, F::ONE),
        F::Vec3::new(-F::ZERO, F::ZERO, -F::ONE),
        F::Vec3::new(F::ONE, F::ZERO, F::ZERO),
        F::Vec3::new(F::ZERO, -F::ONE, -F::ZERO),
        F::Vec3::new(F::ZERO, F::ONE, F::ZERO),
    ];
    for k in 0..40 {
        let t = 10f64.powf(-(k as f64) * 0.4);
        for phi in [0.0f64, 0.7, 2.0, 3.9, 5.5] {
            out.push(normal::<F>(t * phi.cos(), t * phi.sin(), -1.0));
            out.push(normal::<F>(
                t * phi.cos(),
                t * phi.sin(),
                -(1.0 - t * t / 2.0),
            ));
            // And around the branch switch z = ±0.
            out.push(normal::<F>(phi.cos(), phi.sin(), -t * 1e-3));
            out.push(normal::<F>(phi.cos(), phi.sin(), t * 1e-3));
        }
    }
    out
}

fn frames<F: Float>(count: usize, bound: f64) {
    let mut h = Hash(2024);
    let mut worst = 0.0f64;
    let mut round_trip = 0.0f64;
    let check = |n: F::Vec3, worst: &mut f64| {
        let frame = Frame::<F>::from_normal(n);
        let (e, hand) = orthonormality_error(&frame);
        assert!(e <= bound, "{}: error {e:e} for n = {n:?}", F::NAME);
        assert!(
            hand >= 1.0 - 4.0 * bound,
            "left-handed frame for {n:?}: {hand}"
        );
        assert_eq!(frame.normal, n);
        *worst = worst.max(e);
        frame
    };
    for _ in 0..count {
        let (u0, u1) = (h.uniform::<f64>(), h.uniform::<f64>());
        let z = 1.0 - 2.0 * u0;
        let s = 2.0 * (u0 * (1.0 - u0)).sqrt();
        let phi = core::f64::consts::TAU * u1;
        check(normal::<F>(s * phi.cos(), s * phi.sin(), z), &mut worst);
    }
    let random_worst = worst;
    let mut near = 0.0f64;
    for n in near_minus_z::<F>() {
        let frame = check(n, &mut near);
        // to_world ∘ to_local is the identity up to rounding.
        let v = F::Vec3::new(F::from_f64(0.3), F::from_f64(-0.5), F::from_f64(0.7));
        let back = to_f64::<F>(frame.to_world(frame.to_local(v)));
        let diff = norm([
            back[0] - v.x().into_f64(),
            back[1] - v.y().into_f64(),
            back[2] - v.z().into_f64(),
        ]);
        assert!(diff <= 8.0 * eps::<F>(), "round trip {diff}");
        round_trip = round_trip.max(diff);
        // The normal is local +z.
        let local = to_f64::<F>(frame.to_local(n));
        assert!(
            local[0].abs() <= 4.0 * eps::<F>() && local[1].abs() <= 4.0 * eps::<F>(),
            "{local:?}"
        );
        assert!((local[2] - 1.0).abs() <= 4.0 * eps::<F>(), "{local:?}");
    }
    println!(
        "{}: orthonormality error over {count} random normals {random_worst:.3e}, near -z and z = ±0 {near:.3e} (bound {bound:e}); local/world round trip {round_trip:.2e}",
        F::NAME
    );
}

#[test]
fn frame_orthonormal_f32() {
    frames::<f32>(1_000_000, 2e-7);
}

#[test]
fn frame_orthonormal_f64() {
    frames::<f64>(1_000_000, 1e-15);
}

#[test]
fn frame_maps_the_axes() {
    let n = normal::<f64>(0.2, -0.4, 0.7);
    let frame = Frame::<f64>::from_normal(n);
    let local = frame.to_local(n);
    assert!((local - mc_core::glam::DVec3::Z).length() <= 2e-16);
    assert_eq!(frame.to_world(mc_core::glam::DVec3::X), frame.tangent);
    assert_eq!(frame.to_world(mc_core::glam::DVec3::Y), frame.bitangent);
    // The exact basis at ±z.
    let up = Frame::<f32>::from_normal(mc_core::glam::Vec3::Z);
    assert_eq!(
        (up.tangent, up.bitangent),
        (mc_core::glam::Vec3::X, mc_core::glam::Vec3::Y)
    );
    let down = Frame::<f32>::from_normal(-mc_core::glam::Vec3::Z);
    assert_eq!(down.tangent.cross(down.bitangent), -mc_core::glam::Vec3::Z);
}
