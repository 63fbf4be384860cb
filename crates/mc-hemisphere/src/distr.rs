//! `rand::distr::Distribution` for every warp (feature `rand`).
//!
//! Each warp draws its two canonical uniforms `[u₀, u₁]` from the generator, `u₀` first, and
//! returns exactly what [`Sampler::sample`] returns for them: `rng.sample(warp)` is
//! `warp.sample([canonical(rng), canonical(rng)])`.
//!
//! The canonical uniform is drawn exactly as in `mc-inversion`'s `distr` module: for f32 the
//! top 24 bits of one `u32`, for f64 the top 53 bits of one `u64`, times 2⁻²⁴ or 2⁻⁵³
//! ([`Float::from_canonical_u32`], [`Float::from_canonical_u64`]), so it lies in `[0, 1)` and
//! `F::ONE_MINUS_EPSILON` is reached.
//!
//! `Rng::sample` lives on rand's extension trait: bring `rand::RngExt` into scope. The
//! parameterless warps (unit structs such as [`CosineHemisphere`]) implement `Distribution`
//! for both precisions, so the result's type chooses one:
//!
//! ```
//! use mc_core::glam::{DVec3, Vec2};
//! use mc_hemisphere::{ConcentricDisk, CosineHemisphere, UniformCone};
//! use rand::{RngExt, SeedableRng};
//!
//! let mut rng = rand_pcg::Pcg32::seed_from_u64(1);
//! let w: DVec3 = rng.sample(CosineHemisphere);
//! assert!(w.z >= 0.0);
//! let p: Vec2 = rng.sample(ConcentricDisk);
//! assert!(p.length_squared() <= 1.0);
//! let cone = UniformCone::<f32>::new(0.9)?;
//! assert!(rng.sample(cone).z >= 0.9 - 1e-6);
//! # Ok::<(), mc_hemisphere::WarpError>(())
//! ```

use mc_core::glam::{DVec2, DVec3, Vec2, Vec3};
use mc_core::{Float, Sampler};
use rand::Rng;
use rand::distr::Distribution;

use crate::{
    ConcentricDisk, CosineHemisphere, CosinePowerLobe, EqualAreaSphere, LatLong, PolarDisk,
    SphericalRectangle, SphericalTriangle, TriangleSurface, UniformCone, UniformHemisphere,
    UniformSphere, UniformTriangle,
};

/// The canonical uniforms these impls draw, from mc-core (one definition for every sampler crate).
pub use mc_core::rand_uniform::{canonical, canonical_2d};

/// The unit-struct warps: one impl per precision (the point type names it).
macro_rules! parameterless {
    ($($warp:ty => $f32_point:ty, $f64_point:ty;)*) => {$(
        impl Distribution<$f32_point> for $warp {
            #[inline]
            fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> $f32_point {
                Sampler::<f32>::sample(self, canonical_2d(rng))
            }
        }
        impl Distribution<$f64_point> for $warp {
            #[inline]
            fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> $f64_point {
                Sampler::<f64>::sample(self, canonical_2d(rng))
            }
        }
    )*};
}

parameterless! {
    UniformHemisphere => Vec3, DVec3;
    CosineHemisphere => Vec3, DVec3;
    UniformSphere => Vec3, DVec3;
    EqualAreaSphere => Vec3, DVec3;
    ConcentricDisk => Vec2, DVec2;
    PolarDisk => Vec2, DVec2;
}

/// Barycentrics `[b₀, b₁, b₂]` (the precision follows the array's element type).
impl<F: Float> Distribution<[F; 3]> for UniformTriangle {
    #[inline]
    fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> [F; 3] {
        Sampler::<F>::sample(self, canonical_2d(rng))
    }
}

/// The warps with parameters: the precision is the type's.
macro_rules! parameterized {
    ($($warp:ident),*) => {$(
        impl<F: Float> Distribution<F::Vec3> for $warp<F> {
            #[inline]
            fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> F::Vec3 {
                Sampler::sample(self, canonical_2d(rng))
            }
        }
    )*};
}

parameterized!(
    CosinePowerLobe,
    UniformCone,
    LatLong,
    SphericalTriangle,
    SphericalRectangle,
    TriangleSurface
);
