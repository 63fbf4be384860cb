//! `rand::distr::Distribution` (feature `rand`):
//! `cargo test -p mc-hemisphere --features rand --test rand_feature`.
//!
//! For every warp, `rng.sample(warp)` must be bit for bit `warp.sample([u₀, u₁])` for the two
//! uniforms the same generator stream gives, `u₀` first. The reference uniforms are computed
//! here from the raw words (the top 24 bits of a `u32` × 2⁻²⁴ for f32, the top 53 bits of a
//! `u64` × 2⁻⁵³ for f64), not through the crate's helper, so a wrong helper fails.
#![cfg(feature = "rand")]

use mc_core::glam::{DVec2, DVec3, Vec2, Vec3};
use mc_core::{Float, Sampler};
use mc_hemisphere::{
    ConcentricDisk, CosineHemisphere, CosinePowerLobe, EqualAreaSphere, Frame, LatLong, PolarDisk,
    SphericalRectangle, SphericalTriangle, TriangleSurface, UniformCone, UniformHemisphere,
    UniformSphere, UniformTriangle,
};
use rand::distr::Distribution;
use rand::{Rng, RngExt, SeedableRng};
use rand_pcg::Pcg32;

const DRAWS: usize = 200;

fn reference_f32(rng: &mut Pcg32) -> [f32; 2] {
    let u0 = (rng.next_u32() >> 8) as f32 / 16_777_216.0;
    let u1 = (rng.next_u32() >> 8) as f32 / 16_777_216.0;
    [u0, u1]
}

fn reference_f64(rng: &mut Pcg32) -> [f64; 2] {
    let u0 = (rng.next_u64() >> 11) as f64 / 9_007_199_254_740_992.0;
    let u1 = (rng.next_u64() >> 11) as f64 / 9_007_199_254_740_992.0;
    [u0, u1]
}

/// A point's coordinates as bits (so that −0 and NaN compare exactly).
trait Coordinates {
    type F: Float + core::fmt::Debug;
    fn bits(&self) -> [u64; 3];
}
impl Coordinates for Vec3 {
    type F = f32;
    fn bits(&self) -> [u64; 3] {
        [self.x, self.y, self.z].map(|c| u64::from(c.to_bits()))
    }
}
impl Coordinates for DVec3 {
    type F = f64;
    fn bits(&self) -> [u64; 3] {
        [self.x, self.y, self.z].map(f64::to_bits)
    }
}
impl Coordinates for Vec2 {
    type F = f32;
    fn bits(&self) -> [u64; 3] {
        [u64::from(self.x.to_bits()), u64::from(self.y.to_bits()), 0]
    }
}
impl Coordinates for DVec2 {
    type F = f64;
    fn bits(&self) -> [u64; 3] {
        [self.x.to_bits(), self.y.to_bits(), 0]
    }
}
impl Coordinates for [f32; 3] {
    type F = f32;
    fn bits(&self) -> [u64; 3] {
        self.map(|c| u64::from(c.to_bits()))
    }
}
impl Coordinates for [f64; 3] {
    type F = f64;
    fn bits(&self) -> [u64; 3] {
        self.map(f64::to_bits)
    }
}

fn check<W, P>(name: &str, warp: &W, seed: u64)
where
    P: Coordinates,
    W: Distribution<P> + Sampler<P::F, Uniform = [P::F; 2], Point = P>,
{
    let mut drawn = Pcg32::seed_from_u64(seed);
    let mut reference = Pcg32::seed_from_u64(seed);
    for i in 0..DRAWS {
        let got: P = drawn.sample(warp);
        let u = if P::F::MANTISSA_DIGITS <= 32 {
            let [a, b] = reference_f32(&mut reference);
            [P::F::from_f64(f64::from(a)), P::F::from_f64(f64::from(b))]
        } else {
            let [a, b] = reference_f64(&mut reference);
            [P::F::from_f64(a), P::F::from_f64(b)]
        };
        let want = Sampler::sample(warp, u);
        assert_eq!(got.bits(), want.bits(), "{name}: draw {i}, u = {u:?}");
    }
    // Both streams consumed the same number of words.
    assert_eq!(
        drawn.next_u64(),
        reference.next_u64(),
        "{name}: stream position"
    );
}

#[test]
fn parameterless_warps_sample_through_their_map_in_both_precisions() {
    check::<_, Vec3>("UniformHemisphere f32", &UniformHemisphere, 1);
    check::<_, DVec3>("UniformHemisphere f64", &UniformHemisphere, 1);
    check::<_, Vec3>("CosineHemisphere f32", &CosineHemisphere, 2);
    check::<_, DVec3>("CosineHemisphere f64", &CosineHemisphere, 2);
    check::<_, Vec3>("UniformSphere f32", &UniformSphere, 3);
    check::<_, DVec3>("UniformSphere f64", &UniformSphere, 3);
    check::<_, Vec3>("EqualAreaSphere f32", &EqualAreaSphere, 4);
    check::<_, DVec3>("EqualAreaSphere f64", &EqualAreaSphere, 4);
    check::<_, Vec2>("ConcentricDisk f32", &ConcentricDisk, 5);
    check::<_, DVec2>("ConcentricDisk f64", &ConcentricDisk, 5);
    check::<_, Vec2>("PolarDisk f32", &PolarDisk, 6);
    check::<_, DVec2>("PolarDisk f64", &PolarDisk, 6);
    check::<_, [f32; 3]>("UniformTriangle f32", &UniformTriangle, 7);
    check::<_, [f64; 3]>("UniformTriangle f64", &UniformTriangle, 7);
}

#[test]
fn parameterized_warps_sample_through_their_map_in_both_precisions() {
    check(
        "CosinePowerLobe f32",
        &CosinePowerLobe::<f32>::new(20.0).unwrap(),
        11,
    );
    check(
        "CosinePowerLobe f64",
        &CosinePowerLobe::<f64>::new(20.0).unwrap(),
        11,
    );
    check(
        "UniformCone f32",
        &UniformCone::<f32>::new(0.7).unwrap(),
        12,
    );
    check(
        "UniformCone f64",
        &UniformCone::<f64>::new(0.7).unwrap(),
        12,
    );
    check(
        "LatLong f32",
        &LatLong::<f32>::from_up(Vec3::new(0.0, 1.0, 0.0)),
        13,
    );
    check::<_, DVec3>(
        "LatLong f64",
        &LatLong::<f64>::new(Frame::from_normal(DVec3::new(0.6, 0.0, 0.8))),
        13,
    );
    let [a, b, c] = [[0.2, 0.1, 1.0], [-0.3, 0.4, 1.2], [0.1, -0.5, 0.9]];
    check(
        "SphericalTriangle f32",
        &SphericalTriangle::<f32>::new(
            Vec3::from(a.map(|x: f64| x as f32)),
            Vec3::from(b.map(|x: f64| x as f32)),
            Vec3::from(c.map(|x: f64| x as f32)),
        )
        .unwrap(),
        14,
    );
    check(
        "SphericalTriangle f64",
        &SphericalTriangle::<f64>::new(DVec3::from(a), DVec3::from(b), DVec3::from(c)).unwrap(),
        14,
    );
    check(
        "SphericalRectangle f32",
        &SphericalRectangle::<f32>::new(
            Vec3::new(-0.5, -0.2, 1.0),
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(0.0, 0.7, 0.0),
        )
        .unwrap(),
        15,
    );
    check(
        "SphericalRectangle f64",
        &SphericalRectangle::<f64>::new(
            DVec3::new(-0.5, -0.2, 1.0),
            DVec3::new(1.0, 0.0, 0.0),
            DVec3::new(0.0, 0.7, 0.0),
        )
        .unwrap(),
        15,
    );
    check(
        "TriangleSurface f32",
        &TriangleSurface::<f32>::new(Vec3::ZERO, Vec3::X, Vec3::new(0.3, 2.0, 1.0)).unwrap(),
        16,
    );
    check(
        "TriangleSurface f64",
        &TriangleSurface::<f64>::new(DVec3::ZERO, DVec3::X, DVec3::new(0.3, 2.0, 1.0)).unwrap(),
        16,
    );
}

#[test]
fn rng_sample_works_by_value_and_the_result_type_picks_the_precision() {
    let mut rng = Pcg32::seed_from_u64(21);
    let w: DVec3 = rng.sample(CosineHemisphere);
    assert!(w.z >= 0.0 && (w.length() - 1.0).abs() <= 1e-12);
    let p: Vec2 = rng.sample(ConcentricDisk);
    assert!(p.length_squared() <= 1.0);
    let b: [f64; 3] = rng.sample(UniformTriangle);
    assert!(b.iter().all(|&x| (0.0..=1.0).contains(&x)));
    let cone = UniformCone::<f32>::new(0.9).unwrap();
    let v = rng.sample(cone);
    assert!(cone.pdf(v) > 0.0);
    let many: Vec<DVec3> = (&mut rng).sample_iter(UniformSphere).take(10).collect();
    assert_eq!(many.len(), 10);
}

/// A generator that returns one fixed word.
struct Constant(u64);
impl rand::TryRng for Constant {
    type Error = core::convert::Infallible;
    fn try_next_u32(&mut self) -> Result<u32, Self::Error> {
        Ok((self.0 >> 32) as u32)
    }
    fn try_next_u64(&mut self) -> Result<u64, Self::Error> {
        Ok(self.0)
    }
    fn try_fill_bytes(&mut self, _: &mut [u8]) -> Result<(), Self::Error> {
        Ok(())
    }
}

#[test]
fn canonical_uniforms_reach_both_ends() {
    use mc_hemisphere::distr::{canonical, canonical_2d};
    let top: [f32; 2] = canonical_2d(&mut Constant(u64::MAX));
    assert_eq!(top, [f32::ONE_MINUS_EPSILON; 2]);
    let top: f64 = canonical(&mut Constant(u64::MAX));
    assert_eq!(top, f64::ONE_MINUS_EPSILON);
    let bottom: [f64; 2] = canonical_2d(&mut Constant(0));
    assert_eq!(bottom, [0.0; 2]);
    // The warps at the corners of the square: finite and on the sphere.
    let w: Vec3 = RngExt::sample(&mut Constant(u64::MAX), UniformSphere);
    assert_eq!(w, UniformSphere.sample([f32::ONE_MINUS_EPSILON; 2]));
    assert!(w.is_finite() && (w.length() - 1.0).abs() <= 1e-6);
    let w: DVec3 = RngExt::sample(&mut Constant(0), CosineHemisphere);
    assert_eq!(w, CosineHemisphere.sample([0.0f64; 2]));
}
