//! One calling convention for every warp: `sample`, `pdf`, `invert`, `sample_with_pdf` and
//! `sample_slice` are inherent methods, callable with no trait in scope (this file imports
//! none), the precision inferred from the argument, in f32 and f64; each gives the trait's
//! result bit for bit. With the traits in scope too (a glob import, as the facade's prelude is),
//! the same calls compile, unambiguous and without warnings.
//!
//! Before the inherent methods, every parameterised warp here needed `use Sampler`, and
//! `UniformTriangle` had no inherent methods at all: this file did not compile.

use mc_core::glam::{DVec3, Vec3};
use mc_hemisphere::{
    ConcentricDisk, CosineHemisphere, CosinePowerLobe, EqualAreaSphere, LatLong, PolarDisk,
    SphericalRectangle, SphericalTriangle, TriangleSurface, UniformCone, UniformHemisphere,
    UniformSphere, UniformTriangle,
};

/// Bit patterns, so that "the same" means bit for bit (and a NaN equals the same NaN).
trait Bits {
    fn bits(&self) -> Vec<u64>;
}

impl Bits for f32 {
    fn bits(&self) -> Vec<u64> {
        vec![u64::from(self.to_bits())]
    }
}

impl Bits for f64 {
    fn bits(&self) -> Vec<u64> {
        vec![self.to_bits()]
    }
}

impl Bits for usize {
    fn bits(&self) -> Vec<u64> {
        vec![*self as u64]
    }
}

impl<T: Bits, const N: usize> Bits for [T; N] {
    fn bits(&self) -> Vec<u64> {
        self.iter().flat_map(Bits::bits).collect()
    }
}

impl<A: Bits, B: Bits> Bits for (A, B) {
    fn bits(&self) -> Vec<u64> {
        let mut bits = self.0.bits();
        bits.extend(self.1.bits());
        bits
    }
}

macro_rules! vector_bits {
    ($($t:ty),*) => {$(
        impl Bits for $t {
            fn bits(&self) -> Vec<u64> {
                self.to_array().bits()
            }
        }
    )*};
}

vector_bits!(
    mc_core::glam::Vec2,
    mc_core::glam::Vec3,
    mc_core::glam::DVec2,
    mc_core::glam::DVec3
);

const ONE_MINUS_EPSILON_32: f32 = 1.0 - f32::EPSILON / 2.0;
const ONE_MINUS_EPSILON_64: f64 = 1.0 - f64::EPSILON / 2.0;

/// Edge and interior values of a canonical uniform, 0 and 1 − ε included.
fn values_32() -> [f32; 7] {
    [0.0, 1e-30, 0.125, 0.3, 0.5, 0.9, ONE_MINUS_EPSILON_32]
}

fn values_64() -> [f64; 7] {
    [0.0, 1e-300, 0.125, 0.3, 0.5, 0.9, ONE_MINUS_EPSILON_64]
}

fn grid_32() -> Vec<[f32; 2]> {
    let v = values_32();
    v.iter()
        .flat_map(|&a| v.iter().map(move |&b| [a, b]))
        .collect()
}

fn grid_64() -> Vec<[f64; 2]> {
    let v = values_64();
    v.iter()
        .flat_map(|&a| v.iter().map(move |&b| [a, b]))
        .collect()
}

/// Calls every method of `$sampler` as written by a user with no trait in scope (inherent
/// methods, the precision inferred from the argument) and checks each result against the
/// trait's, bit for bit, at every uniform of `$uniforms`. `continuous` adds `cdf` and `support`.
macro_rules! same_as_trait {
    ($sampler:expr, $f:ty, $uniforms:expr) => {{
        let sampler = &$sampler;
        let uniforms = $uniforms;
        for &u in uniforms.iter() {
            let x = sampler.sample(u);
            let trait_x = <_ as mc_core::Sampler<$f>>::sample(sampler, u);
            assert_eq!(x.bits(), trait_x.bits(), "sample({u:?})");
            let (y, p) = sampler.sample_with_pdf(u);
            let trait_pair = <_ as mc_core::Sampler<$f>>::sample_with_pdf(sampler, u);
            assert_eq!((y, p).bits(), trait_pair.bits(), "sample_with_pdf({u:?})");
            let density: $f = sampler.pdf(x);
            assert_eq!(
                density.bits(),
                <_ as mc_core::Sampler<$f>>::pdf(sampler, x).bits(),
                "pdf at {u:?}"
            );
            let back = sampler.invert(x);
            assert_eq!(
                back.bits(),
                <_ as mc_core::Sampler<$f>>::invert(sampler, x).bits(),
                "invert at {u:?}"
            );
        }
        let mut out = vec![sampler.sample(uniforms[0]); uniforms.len()];
        let mut trait_out = out.clone();
        sampler.sample_slice(&uniforms[..], &mut out).unwrap();
        <_ as mc_core::Sampler<$f>>::sample_slice(sampler, &uniforms[..], &mut trait_out).unwrap();
        assert_eq!(
            out.iter().flat_map(Bits::bits).collect::<Vec<_>>(),
            trait_out.iter().flat_map(Bits::bits).collect::<Vec<_>>()
        );
        let error = sampler
            .sample_slice(&uniforms[..], &mut out[1..])
            .unwrap_err();
        assert_eq!(
            (error.inputs, error.outputs),
            (uniforms.len(), uniforms.len() - 1)
        );
    }};
}

#[test]
fn parameterless_warps_infer_the_precision_from_the_argument() {
    same_as_trait!(UniformHemisphere, f32, grid_32());
    same_as_trait!(UniformHemisphere, f64, grid_64());
    same_as_trait!(CosineHemisphere, f32, grid_32());
    same_as_trait!(CosineHemisphere, f64, grid_64());
    same_as_trait!(UniformSphere, f32, grid_32());
    same_as_trait!(UniformSphere, f64, grid_64());
    same_as_trait!(EqualAreaSphere, f32, grid_32());
    same_as_trait!(EqualAreaSphere, f64, grid_64());
    same_as_trait!(ConcentricDisk, f32, grid_32());
    same_as_trait!(ConcentricDisk, f64, grid_64());
    same_as_trait!(PolarDisk, f32, grid_32());
    same_as_trait!(PolarDisk, f64, grid_64());
    same_as_trait!(UniformTriangle, f32, grid_32());
    same_as_trait!(UniformTriangle, f64, grid_64());
    // The example: no annotation beyond the literal's.
    let (w, pdf) = CosineHemisphere.sample_with_pdf([0.3, 0.7]);
    assert_eq!(CosineHemisphere.pdf(w), pdf);
    assert_eq!(UniformTriangle.pdf([0.25f32, 0.25, 0.5]), 2.0);
}

#[test]
fn parameterised_warps_need_no_trait() {
    same_as_trait!(CosinePowerLobe::<f32>::new(20.0).unwrap(), f32, grid_32());
    same_as_trait!(CosinePowerLobe::<f64>::new(20.0).unwrap(), f64, grid_64());
    same_as_trait!(UniformCone::<f32>::new(0.9).unwrap(), f32, grid_32());
    same_as_trait!(UniformCone::<f64>::new(0.9).unwrap(), f64, grid_64());
    same_as_trait!(LatLong::<f32>::from_up(Vec3::Y), f32, grid_32());
    same_as_trait!(LatLong::<f64>::from_up(DVec3::Y), f64, grid_64());
    let (a, b, c) = (
        Vec3::new(1.0, 0.0, 1.0),
        Vec3::new(0.0, 1.0, 1.0),
        Vec3::new(-1.0, -0.5, 2.0),
    );
    same_as_trait!(SphericalTriangle::new(a, b, c).unwrap(), f32, grid_32());
    same_as_trait!(TriangleSurface::new(a, b, c).unwrap(), f32, grid_32());
    let (a, b, c) = (a.as_dvec3(), b.as_dvec3(), c.as_dvec3());
    same_as_trait!(SphericalTriangle::new(a, b, c).unwrap(), f64, grid_64());
    same_as_trait!(TriangleSurface::new(a, b, c).unwrap(), f64, grid_64());
    let (corner, x, y) = (
        Vec3::new(-0.5, -0.5, 1.0),
        Vec3::new(1.0, 0.0, 0.0),
        Vec3::new(0.0, 2.0, 0.5),
    );
    same_as_trait!(
        SphericalRectangle::new(corner, x, y).unwrap(),
        f32,
        grid_32()
    );
    let (corner, x, y) = (corner.as_dvec3(), x.as_dvec3(), y.as_dvec3());
    same_as_trait!(
        SphericalRectangle::new(corner, x, y).unwrap(),
        f64,
        grid_64()
    );
}

/// With the traits in scope as well (a glob import, as `montecarlo::prelude::*` is), the
/// method calls resolve to the inherent methods: no ambiguity, and the same values.
mod with_the_traits_in_scope {
    use mc_hemisphere::*;

    #[test]
    fn calls_are_unambiguous() {
        let u = [0.3f64, 0.7];
        let (w, pdf) = CosineHemisphere.sample_with_pdf(u);
        assert_eq!(CosineHemisphere.pdf(w), pdf);
        assert_eq!(
            <CosineHemisphere as Sampler<f64>>::sample(&CosineHemisphere, u),
            w
        );
        let cone = UniformCone::<f32>::new(0.5).unwrap();
        let v = cone.sample([0.2, 0.9]);
        assert_eq!(cone.pdf(v), Sampler::pdf(&cone, v));
        assert_eq!(cone.invert(v), Sampler::invert(&cone, v));
    }
}
