//! Scattering lobes: the directions a renderer samples at a surface or in a medium, each with
//! its density and its inverse.
//!
//! Every sampler implements [`mc_core::Sampler`] (re-exported as [`Sampler`]) with
//! `Uniform = [F; 2]` (a canonical uniform in `[0, 1)²`) and `Point = F::Vec3`, a unit direction
//! in the local shading frame (+z the normal, or the lobe's axis), generic over f32 and f64:
//!
//! | lobe | type | domain | density (measure) |
//! |---|---|---|---|
//! | GGX visible normals | [`GgxVisibleNormals`] (from [`Ggx::visible_normals`]) | m.z > 0, ωo·m > 0 | G1(ωo) max(0, ωo·m) D(m)/cos θo (solid angle of m) |
//! | Beckmann visible normals | [`BeckmannVisibleNormals`] (from [`Beckmann::visible_normals`]) | m.z > 0, ωo·m > 0 | G1(ωo) max(0, ωo·m) D(m)/cos θo (solid angle of m) |
//! | microfacet reflection | [`MicrofacetReflection`] (from [`Ggx::reflection`], [`Beckmann::reflection`]) | the sphere | D_ωo(m)/(4 \|ωo·m\|), m the half vector (solid angle of ωi) |
//! | Henyey–Greenstein | [`HenyeyGreenstein`] | the sphere | (1 − g²)/(4π (1 + g² − 2g cos θ)^{3/2}) (solid angle) |
//! | von Mises–Fisher | [`VonMisesFisher`] | the sphere | κ/(2π(1 − e^{−2κ})) e^{κ(cos θ − 1)} (solid angle) |
//!
//! Every lobe's methods are also inherent (one calling convention, no trait import needed).
//!
//! Directions are local: move them to and from world space with
//! [`mc_hemisphere::Frame`] built on the shading normal (for a phase function, on the
//! direction of propagation).
//!
//! The distributions themselves ([`Ggx`], [`Beckmann`]) give D(m), Smith's Λ(ω) and G1(ω);
//! [`reflect`] mirrors a direction about a normal. Parameters are checked by `new(..)`, which
//! returns a [`ScatterError`] naming the valid range and the offending value:
//! roughness α ∈ [[`MIN_ALPHA`], [`MAX_ALPHA`]] (Beckmann: up to [`BECKMANN_MAX_ALPHA_F64`] in
//! f64, [`BECKMANN_MAX_ALPHA_F32`] in f32), asymmetry g ∈ (−1, 1), concentration
//! κ ∈ [0, [`MAX_KAPPA`]], incident directions unit (within [`UNIT_LENGTH_TOLERANCE`]) with z ≥ 0.
//!
//! Precision: no formula here subtracts nearly equal numbers. Directions are built from
//! 1 − cos θ (sin θ = √(d(2 − d))), Smith's functions and the visible-normal densities are
//! written without tangents or 1 − cos, so grazing incidence (cos θo = 10⁻⁸, or 0) gives finite
//! values; Henyey–Greenstein is exact up to |g| = 1 − 10⁻⁶ and beyond; von Mises–Fisher works
//! from κ = 0 (the uniform sphere) to 10¹⁰ without overflow.
//!
//! ```
//! use mc_scatter::{Ggx, HenyeyGreenstein, VonMisesFisher};
//! use mc_core::glam::DVec3;
//!
//! // A rough conductor lit at 60°: sample a reflected direction and its density.
//! let wo = DVec3::new(0.75f64.sqrt(), 0.0, 0.5);
//! let lobe = Ggx::<f64>::isotropic(0.2)?.reflection(wo)?;
//! let (wi, pdf) = lobe.sample_with_pdf([0.4, 0.1]);
//! assert!((wi.length() - 1.0).abs() <= 1e-12 && pdf > 0.0);
//! assert!((lobe.pdf(wi) - pdf).abs() <= 1e-10 * pdf);
//!
//! // A forward-scattering medium and a sharp spherical lobe.
//! let phase = HenyeyGreenstein::<f32>::new(0.9)?;
//! let w = phase.sample([0.5, 0.5]);
//! assert!(w.z > 0.9 && phase.pdf(w) > 1.0);
//! let lobe = VonMisesFisher::<f64>::new(1e6)?;
//! assert!(lobe.sample([0.999, 0.3]).z > 0.9999);
//! # Ok::<(), mc_scatter::ScatterError>(())
//! ```
#![no_std]
#![forbid(unsafe_code)]

#[cfg(feature = "alloc")]
extern crate alloc;
#[cfg(feature = "std")]
extern crate std;

mod beckmann;
mod direction;
#[cfg(feature = "rand")]
pub mod distr;
mod error;
mod ggx;
mod henyey_greenstein;
mod microfacet;
mod special;
mod von_mises_fisher;

pub use beckmann::{Beckmann, BeckmannVisibleNormals};
pub use error::ScatterError;
pub use ggx::{Ggx, GgxVisibleNormals};
pub use henyey_greenstein::HenyeyGreenstein;
/// The traits every lobe here implements, and glam (the vector types), re-exported so that
/// depending on this crate alone is enough.
pub use mc_core::{Float, Sampler, Vector3, glam};
pub use microfacet::{MicrofacetReflection, VisibleNormals, reflect};
pub use von_mises_fisher::VonMisesFisher;

/// The smallest microfacet roughness α accepted, 10⁻⁸ (in f32 too: 1/(π α²) and the
/// intermediate (m.x/α)² stay finite).
pub const MIN_ALPHA: f64 = 1e-8;
/// The largest GGX roughness α accepted, 10⁴ (Beckmann's is smaller:
/// [`BECKMANN_MAX_ALPHA_F64`], [`BECKMANN_MAX_ALPHA_F32`]).
pub const MAX_ALPHA: f64 = 1e4;
/// The largest Beckmann roughness α accepted in f64, 10³: beyond it the reflection's density
/// recomputed from a rounded direction near backscatter can underflow to 0 (see [`Beckmann`]).
pub const BECKMANN_MAX_ALPHA_F64: f64 = 1e3;
/// The largest Beckmann roughness α accepted in f32, 10, for the same reason as
/// [`BECKMANN_MAX_ALPHA_F64`] at f32's ε.
pub const BECKMANN_MAX_ALPHA_F32: f64 = 10.0;
/// The largest von Mises–Fisher concentration κ accepted, 10¹⁰ (in f32 the sampled
/// 1 − cos θ, down to 10⁻¹⁰·ln 2, and x² + y² stay normal).
pub const MAX_KAPPA: f64 = 1e10;
/// How far an incident direction's squared length may be from 1: |‖ωo‖² − 1| ≤ 10⁻⁴. The
/// direction is used as given, not renormalized.
pub const UNIT_LENGTH_TOLERANCE: f64 = 1e-4;

/// Debug builds assert that every `sample` and `sample_with_pdf` gets a canonical uniform:
/// a coordinate at 1, NaN or negative panics, naming the lobe and the value; `−0` (which equals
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

    fn wo() -> DVec3 {
        DVec3::new(0.6, 0.0, 0.8)
    }

    rejects! {
        ggx_normals_at_one: Ggx::<f64>::isotropic(0.3).unwrap().visible_normals(wo()).unwrap()
            .sample([1.0, 0.5]);
        ggx_reflection_at_nan: Ggx::<f64>::isotropic(0.3).unwrap().reflection(wo()).unwrap()
            .sample_with_pdf([0.5, f64::NAN]);
        beckmann_normals_below_zero: Beckmann::<f32>::isotropic(0.3).unwrap()
            .visible_normals(Vec3::Z).unwrap()
            .sample([-0.5, 0.5]);
        henyey_greenstein_at_one: HenyeyGreenstein::<f32>::new(0.5).unwrap().sample([0.5, 1.0]);
        von_mises_fisher_at_nan: VonMisesFisher::<f64>::new(10.0).unwrap()
            .sample_with_pdf([f64::NAN, 0.5]);
    }

    #[test]
    fn negative_zero_and_the_largest_uniform_pass() {
        for u in [-0.0, f64::ONE_MINUS_EPSILON] {
            for v in [[u, 0.5], [0.5, u], [u, u]] {
                let _ = Ggx::<f64>::isotropic(0.3)
                    .unwrap()
                    .reflection(wo())
                    .unwrap()
                    .sample_with_pdf(v);
                let _ = Beckmann::<f64>::isotropic(0.3)
                    .unwrap()
                    .reflection(wo())
                    .unwrap()
                    .sample(v);
                let _ = HenyeyGreenstein::<f64>::new(-0.5)
                    .unwrap()
                    .sample_with_pdf(v);
                let _ = VonMisesFisher::<f64>::new(10.0).unwrap().sample(v);
            }
        }
    }
}
