//! `sample_slice` returns exactly what `sample` returns, bit for bit, for every warp in f32 and
//! f64, on a grid that contains the square's edges; and a length mismatch is a typed error that
//! leaves the output untouched.

use mc_core::{Float, Sampler, SliceLengthMismatch, Vector2, Vector3};
use mc_hemisphere::{
    ConcentricDisk, CosineHemisphere, CosinePowerLobe, PolarDisk, UniformCone, UniformHemisphere,
    UniformSphere,
};

/// 67² points of `[0, 1)²` with the edges 0 and `ONE_MINUS_EPSILON`, ½ and their neighbours.
fn grid<F: Float>() -> Vec<[F; 2]> {
    let mut axis: Vec<F> = (0..60).map(|i| F::from_f64(i as f64 / 60.0)).collect();
    axis.extend([
        F::ONE_MINUS_EPSILON,
        F::HALF,
        F::HALF.next_up(),
        F::HALF.next_down(),
        F::ZERO.next_up(),
        F::from_f64(0.25),
        F::from_f64(0.75),
    ]);
    let mut points = Vec::new();
    for &a in &axis {
        for &b in &axis {
            points.push([a, b]);
        }
    }
    points
}

fn bits3<F: Float>(w: F::Vec3) -> [u64; 3] {
    [w.x(), w.y(), w.z()].map(|c| c.into_f64().to_bits())
}

fn bits2<F: Float>(p: F::Vec2) -> [u64; 2] {
    [p.x(), p.y()].map(|c| c.into_f64().to_bits())
}

fn check_directions<F: Float, S: Sampler<F, Uniform = [F; 2], Point = F::Vec3>>(
    name: &str,
    sampler: &S,
) {
    let uniforms = grid::<F>();
    let zero = F::Vec3::new(F::ZERO, F::ZERO, F::ZERO);
    let mut out = vec![zero; uniforms.len()];
    sampler.sample_slice(&uniforms, &mut out).unwrap();
    for (u, w) in uniforms.iter().zip(&out) {
        assert_eq!(
            bits3::<F>(*w),
            bits3::<F>(sampler.sample(*u)),
            "{name} ({}) at u = {u:?}",
            F::NAME
        );
    }
    let mut short = vec![zero; uniforms.len() - 1];
    assert_eq!(
        sampler.sample_slice(&uniforms, &mut short),
        Err(SliceLengthMismatch::check(uniforms.len(), uniforms.len() - 1).unwrap_err())
    );
    assert!(short.iter().all(|w| bits3::<F>(*w) == bits3::<F>(zero)));
}

fn check_disk<F: Float, S: Sampler<F, Uniform = [F; 2], Point = F::Vec2>>(name: &str, sampler: &S) {
    let uniforms = grid::<F>();
    let zero = F::Vec2::new(F::ZERO, F::ZERO);
    let mut out = vec![zero; uniforms.len()];
    sampler.sample_slice(&uniforms, &mut out).unwrap();
    for (u, p) in uniforms.iter().zip(&out) {
        assert_eq!(
            bits2::<F>(*p),
            bits2::<F>(sampler.sample(*u)),
            "{name} ({}) at u = {u:?}",
            F::NAME
        );
    }
    let mut long = vec![zero; uniforms.len() + 1];
    let error = sampler.sample_slice(&uniforms, &mut long).unwrap_err();
    assert_eq!(
        (error.inputs, error.outputs),
        (uniforms.len(), uniforms.len() + 1)
    );
}

fn every_warp<F: Float>() {
    check_directions::<F, _>("UniformHemisphere", &UniformHemisphere);
    check_directions::<F, _>("CosineHemisphere", &CosineHemisphere);
    check_directions::<F, _>("UniformSphere", &UniformSphere);
    for cos_theta_max in [-1.0, 0.0, 0.5, 0.999] {
        check_directions::<F, _>(
            "UniformCone",
            &UniformCone::<F>::new(F::from_f64(cos_theta_max)).unwrap(),
        );
    }
    for exponent in [0.0, 1.0, 20.0, 1e4] {
        check_directions::<F, _>(
            "CosinePowerLobe",
            &CosinePowerLobe::<F>::new(F::from_f64(exponent)).unwrap(),
        );
    }
    check_disk::<F, _>("ConcentricDisk", &ConcentricDisk);
    check_disk::<F, _>("PolarDisk", &PolarDisk);
}

#[test]
fn slices_equal_scalar_samples_f32() {
    every_warp::<f32>();
}

#[test]
fn slices_equal_scalar_samples_f64() {
    every_warp::<f64>();
}

#[test]
fn inherent_slice_form_infers_the_precision() {
    let uniforms = [[0.1f32, 0.2], [0.0, f32::ONE_MINUS_EPSILON]];
    let mut out = [mc_core::glam::Vec3::ZERO; 2];
    CosineHemisphere.sample_slice(&uniforms, &mut out).unwrap();
    assert_eq!(out[0], CosineHemisphere.sample(uniforms[0]));
    assert_eq!(out[1], CosineHemisphere.sample(uniforms[1]));
}
