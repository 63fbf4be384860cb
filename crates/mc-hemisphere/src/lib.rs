//! Warps from the unit square to directions and disk points, each with its density and inverse,
//! plus orthonormal frames.
//!
//! Every warp implements [`mc_core::Sampler`] (re-exported as [`Sampler`]) with
//! `Uniform = [F; 2]` (a canonical uniform in `[0, 1)²`) and `Point = F::Vec3` for directions or
//! `F::Vec2` for disk points:
//!
//! | warp | domain | density (measure) |
//! |---|---|---|
//! | [`UniformHemisphere`] | z ≥ 0 | 1/(2π) (solid angle) |
//! | [`CosineHemisphere`] | z ≥ 0 | cos θ/π (solid angle) |
//! | [`CosinePowerLobe`] | z ≥ 0 | (n+1)/(2π)·cosⁿθ (solid angle) |
//! | [`UniformSphere`] | the sphere | 1/(4π) (solid angle) |
//! | [`UniformCone`] | cos θ ≥ cos θmax | 1/(2π(1 − cos θmax)) (solid angle) |
//! | [`ConcentricDisk`], [`PolarDisk`] | the unit disk | 1/π (area) |
//! | [`EqualAreaSphere`] | the sphere (Clarberg's map) | 1/(4π) (solid angle) |
//! | [`LatLong`] | the sphere (equirectangular, any up axis) | 1/(2π² sin θ) (solid angle) |
//! | [`SphericalTriangle`] | a triangle seen from a point | 1/Ω (solid angle) |
//! | [`SphericalRectangle`] | a rectangle seen from a point | 1/Ω (solid angle) |
//! | [`UniformTriangle`] | barycentrics `[b₀, b₁, b₂]` (Heitz's map) | 2 (area of (b₀, b₁)) |
//! | [`TriangleSurface`] | a triangle in space | 1/area (area) |
//!
//! Every warp's methods are also inherent (one calling convention, no trait import needed),
//! with the precision inferred from the argument for the warps whose type does not name it:
//! `CosineHemisphere.pdf(w)` is the f64 density when `w` is a `DVec3`.
//!
//! Directions are expressed in a local frame whose +z axis is the normal (or the cone's axis);
//! [`Frame`] moves them to and from world space. The spherical helpers ([`cos_theta`],
//! [`sin_theta`], [`phi`], [`spherical_direction`], [`one_minus_cos_theta`]) and the density
//! conversions ([`solid_angle_to_area_pdf`], [`area_to_solid_angle_pdf`],
//! [`disk_to_hemisphere_pdf`], [`hemisphere_to_disk_pdf`], [`uv_to_solid_angle_pdf`],
//! [`solid_angle_to_uv_pdf`]) complete the set.
//!
//! Precision: every warp works from 1 − cos θ rather than cos θ where that matters, so the poles,
//! tiny cones (a 0.27° sun) and sharp lobes (n = 10⁶) keep their relative precision; no warp forms
//! √(1 − z²).
//!
//! ```
//! use mc_hemisphere::{CosineHemisphere, Frame};
//! use mc_core::glam::DVec3;
//!
//! let frame = Frame::<f64>::from_normal(DVec3::new(0.0, 0.6, 0.8));
//! let (local, pdf) = CosineHemisphere.sample_with_pdf([0.3, 0.7]);
//! let world = frame.to_world(local);
//! assert!(world.dot(frame.normal) > 0.0);
//! assert!((pdf - local.z / core::f64::consts::PI).abs() <= 1e-15);
//! ```
#![no_std]
#![forbid(unsafe_code)]

#[cfg(feature = "alloc")]
extern crate alloc;
#[cfg(feature = "std")]
extern crate std;

mod disk;
#[cfg(feature = "rand")]
pub mod distr;
mod equal_area;
mod error;
mod frame;
mod hemisphere;
mod lat_long;
mod sphere;
mod spherical;
mod spherical_rectangle;
mod spherical_triangle;
mod triangle;

pub use disk::{ConcentricDisk, PolarDisk};
pub use equal_area::EqualAreaSphere;
pub use error::WarpError;
pub use frame::Frame;
pub use hemisphere::{CosineHemisphere, CosinePowerLobe, UniformHemisphere};
pub use lat_long::{LatLong, solid_angle_to_uv_pdf, uv_to_solid_angle_pdf};
/// The traits every warp here implements, and glam (the vector types), re-exported so that
/// depending on this crate alone is enough.
pub use mc_core::{Float, Sampler, Vector2, Vector3, glam};
pub use sphere::{UniformCone, UniformSphere};
pub use spherical::{
    area_to_solid_angle_pdf, cos_theta, disk_to_hemisphere_pdf, hemisphere_to_disk_pdf,
    one_minus_cos_theta, phi, sin_theta, solid_angle_to_area_pdf, spherical_direction,
};
pub use spherical_rectangle::SphericalRectangle;
pub use spherical_triangle::SphericalTriangle;
pub use triangle::{TriangleSurface, UniformTriangle};

/// Clamps a computed uniform into `[0, ONE_MINUS_EPSILON]`; NaN propagates.
#[inline]
pub(crate) fn clamp_uniform<F: Float>(x: F) -> F {
    if x < F::ZERO {
        F::ZERO
    } else {
        x.clamp_below_one()
    }
}

/// The README's example, compiled and run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;

/// Debug builds assert that every `sample` and `sample_with_pdf` gets a canonical uniform:
/// a coordinate at 1, NaN or negative panics, naming the warp and the value; `−0` (which equals
/// 0) and `1 − ε` pass.
#[cfg(all(test, debug_assertions))]
mod canonical_uniforms {
    use super::*;
    use mc_core::glam::{DVec3, Vec3};

    macro_rules! rejects {
        ($($name:ident: $call:expr;)*) => {$(
            #[test]
            #[should_panic(expected = "is outside [0, 1)")]
            fn $name() {
                let _ = $call;
            }
        )*};
    }

    fn triangle() -> SphericalTriangle<f64> {
        SphericalTriangle::new(
            DVec3::new(1.0, 0.0, 1.0),
            DVec3::new(0.0, 1.0, 1.0),
            DVec3::Z,
        )
        .unwrap()
    }

    rejects! {
        cosine_at_one: CosineHemisphere.sample([1.0f64, 0.5]);
        uniform_sphere_at_nan: UniformSphere.sample_with_pdf([0.5f32, f32::NAN]);
        equal_area_below_zero: EqualAreaSphere.sample([-0.25f64, 0.5]);
        concentric_disk_at_one: ConcentricDisk.sample([0.5f32, 1.0]);
        uniform_triangle_at_nan: UniformTriangle.sample([f64::NAN, 0.0]);
        cone_at_one: UniformCone::<f64>::new(0.5).unwrap().sample([1.0, 1.0]);
        power_lobe_below_zero: CosinePowerLobe::<f32>::new(10.0).unwrap().sample_with_pdf([-1.0, 0.0]);
        spherical_triangle_at_one: triangle().sample([1.0, 0.0]);
        spherical_rectangle_at_nan: SphericalRectangle::new(
            Vec3::new(-0.5, -0.5, 1.0),
            Vec3::X,
            Vec3::Y
        )
        .unwrap()
        .sample_with_pdf([0.5, f32::NAN]);
        lat_long_at_one: LatLong::<f64>::z_up().sample([0.5, 1.0]);
        triangle_surface_at_one: TriangleSurface::new(DVec3::ZERO, DVec3::X, DVec3::Y)
            .unwrap()
            .sample([1.0, 0.5]);
    }

    #[test]
    fn negative_zero_and_the_largest_uniform_pass() {
        for u in [-0.0, f64::ONE_MINUS_EPSILON] {
            for v in [[u, 0.5], [0.5, u], [u, u]] {
                let _ = CosineHemisphere.sample_with_pdf(v);
                let _ = ConcentricDisk.sample(v);
                let _ = UniformTriangle.sample(v);
                let _ = triangle().sample(v);
                let _ = LatLong::<f64>::z_up().sample_with_pdf(v);
            }
        }
    }
}
