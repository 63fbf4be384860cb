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

#[macro_use]
#[path = "../../mc-core/tests/support/calling_convention.rs"]
mod support;
use support::*;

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
