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
//! use mc_hemisphere::{CosineHemisphere, Frame, Sampler};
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

/// Inherent `sample`, `pdf`, `invert`, `sample_with_pdf` and `sample_slice` for the parameterless warps, generic over the
/// vector type so that `CosineHemisphere.pdf(w)` infers the precision from `w` (the trait
/// methods cannot: `F::Vec3` does not name `F`). They forward to the [`Sampler`] impls.
macro_rules! inherent_forms {
    ($warp:ty, $vector:ident, $assoc:ident, $measure:literal) => {
        impl $warp {
            #[doc = concat!("[`Sampler::sample`] for this warp.")]
            #[inline]
            pub fn sample<F: Float>(&self, u: [F; 2]) -> <F as Float>::$assoc {
                <Self as Sampler<F>>::sample(self, u)
            }
            #[doc = concat!("[`Sampler::pdf`] for this warp, per unit ", $measure, "; the precision is inferred from the point's type.")]
            #[inline]
            pub fn pdf<F: Float, V: mc_core::$vector<F>>(&self, x: V) -> F {
                <Self as Sampler<F>>::pdf(self, inherent_forms!(@convert $vector, x))
            }
            #[doc = concat!("[`Sampler::invert`] for this warp; the precision is inferred from the point's type.")]
            #[inline]
            pub fn invert<F: Float, V: mc_core::$vector<F>>(&self, x: V) -> [F; 2] {
                <Self as Sampler<F>>::invert(self, inherent_forms!(@convert $vector, x))
            }
            #[doc = concat!("[`Sampler::sample_with_pdf`] for this warp.")]
            #[inline]
            pub fn sample_with_pdf<F: Float>(&self, u: [F; 2]) -> (<F as Float>::$assoc, F) {
                <Self as Sampler<F>>::sample_with_pdf(self, u)
            }
            #[doc = concat!("[`Sampler::sample_slice`] for this warp: `out[i] = sample(uniforms[i])`.")]
            ///
            /// # Errors
            /// [`mc_core::SliceLengthMismatch`] if the slices differ in length.
            #[inline]
            pub fn sample_slice<F: Float>(
                &self,
                uniforms: &[[F; 2]],
                out: &mut [<F as Float>::$assoc],
            ) -> Result<(), mc_core::SliceLengthMismatch> {
                <Self as Sampler<F>>::sample_slice(self, uniforms, out)
            }
        }
    };
    (@convert Vector3, $x:ident) => {
        <F::Vec3 as mc_core::Vector3<F>>::new($x.x(), $x.y(), $x.z())
    };
    (@convert Vector2, $x:ident) => {
        <F::Vec2 as mc_core::Vector2<F>>::new($x.x(), $x.y())
    };
}

inherent_forms!(UniformHemisphere, Vector3, Vec3, "solid angle");
inherent_forms!(CosineHemisphere, Vector3, Vec3, "solid angle");
inherent_forms!(UniformSphere, Vector3, Vec3, "solid angle");
inherent_forms!(EqualAreaSphere, Vector3, Vec3, "solid angle");
inherent_forms!(ConcentricDisk, Vector2, Vec2, "area");
inherent_forms!(PolarDisk, Vector2, Vec2, "area");

/// The README's example, compiled and run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
