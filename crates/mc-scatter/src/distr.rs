//! `rand::distr::Distribution` for every lobe (feature `rand`).
//!
//! Each lobe draws its two canonical uniforms `[u₀, u₁]` with
//! [`mc_hemisphere::distr::canonical_2d`] (`u₀` first; the top 24 bits of a `u32` for f32, the
//! top 53 bits of a `u64` for f64, so each lies in `[0, 1)`) and returns exactly what
//! [`Sampler::sample`] returns for them.
//!
//! `Rng::sample` lives on rand's extension trait: bring `rand::RngExt` into scope.
//!
//! ```
//! use mc_core::glam::DVec3;
//! use mc_scatter::{Ggx, HenyeyGreenstein, Sampler};
//! use rand::{RngExt, SeedableRng};
//!
//! let mut rng = rand_pcg::Pcg32::seed_from_u64(1);
//! let phase = HenyeyGreenstein::<f64>::new(0.8)?;
//! let w = rng.sample(phase);
//! assert!((w.length() - 1.0).abs() <= 1e-12);
//! let wo = DVec3::new(0.6, 0.0, 0.8);
//! let lobe = Ggx::<f64>::isotropic(0.3)?.reflection(wo)?;
//! let wi = rng.sample(lobe);
//! assert!(lobe.pdf(wi) >= 0.0);
//! # Ok::<(), mc_scatter::ScatterError>(())
//! ```

use mc_core::{Float, Sampler};
use mc_hemisphere::distr::canonical_2d;
use rand::Rng;
use rand::distr::Distribution;

use crate::{
    BeckmannVisibleNormals, GgxVisibleNormals, HenyeyGreenstein, MicrofacetReflection,
    VonMisesFisher,
};

macro_rules! lobes {
    ($($lobe:ty),*) => {$(
        impl<F: Float> Distribution<F::Vec3> for $lobe {
            #[inline]
            fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> F::Vec3 {
                Sampler::<F>::sample(self, canonical_2d(rng))
            }
        }
    )*};
}

lobes!(
    GgxVisibleNormals<F>,
    BeckmannVisibleNormals<F>,
    MicrofacetReflection<GgxVisibleNormals<F>>,
    MicrofacetReflection<BeckmannVisibleNormals<F>>,
    HenyeyGreenstein<F>,
    VonMisesFisher<F>
);
