//! [`sampler_methods!`](crate::sampler_methods): one calling convention for every sampler.
//!
//! Every sampler's methods are callable as inherent methods, `sampler.sample(u)`,
//! `sampler.pdf(x)`, without importing [`Sampler`](crate::Sampler), and with the precision
//! inferred from the argument. The macro writes them once for every sampler type; they forward
//! to the trait impls, so there is one implementation and the two paths agree bit for bit.
//! With the trait in scope too, the inherent methods are the ones called (Rust prefers them),
//! so nothing is ambiguous.

/// Writes the inherent `sample`, `pdf`, `invert`, `sample_with_pdf` and `sample_slice` (and
/// `cdf` and `support` for a 1D continuous sampler) of a [`Sampler`](crate::Sampler) type,
/// each `#[inline]`, documented, and forwarding to the trait impl.
///
/// Two forms:
/// - the type names its precision (`Exponential<F>`): the methods take the trait's own types,
///   `impl[F: Float] Sampler<F> for Exponential<F> { … }`;
/// - the type does not (`CosineHemisphere`, `StandardNormal`, a sampler generic over another
///   sampler): the methods are generic over the precision `F`, inferred from the uniform for
///   `sample` and from the point for `pdf` and `invert` (the point is any
///   [`Precision`](crate::Precision) with `Float = F`), written
///   `impl[] Sampler<any F> for CosineHemisphere { … }`, with an optional
///   `where [V: Trait<F>]` after the type for bounds that involve `F`.
///
/// The body names the uniform and point types (in terms of `F`), the measure the density is
/// per unit of (it goes into `pdf`'s doc), and optionally the path of a 1D-continuous trait
/// with methods `cdf(&self, x: F) -> F` and `support(&self) -> (F, F)` (mc-inversion's
/// `ContinuousSampler<F>`).
///
/// ```
/// mod samplers {
///     use mc_core::{Float, Sampler};
///
///     /// Uniform on [0, 2): x = 2u.
///     pub struct Twice;
///     impl<F: Float> Sampler<F> for Twice {
///         type Uniform = F;
///         type Point = F;
///         fn sample(&self, u: F) -> F { F::TWO * u }
///         fn pdf(&self, x: F) -> F { if x >= F::ZERO && x < F::TWO { F::HALF } else { F::ZERO } }
///         fn invert(&self, x: F) -> F { (x * F::HALF).clamp_below_one() }
///     }
///     mc_core::sampler_methods! {
///         impl[] Sampler<any F> for Twice { uniform: F, point: F, measure: "length" }
///     }
///
///     /// Uniform on [0, w).
///     pub struct Stretch<F: Float>(pub F);
///     impl<F: Float> Sampler<F> for Stretch<F> {
///         type Uniform = F;
///         type Point = F;
///         fn sample(&self, u: F) -> F { self.0 * u }
///         fn pdf(&self, x: F) -> F {
///             if x >= F::ZERO && x < self.0 { F::ONE / self.0 } else { F::ZERO }
///         }
///         fn invert(&self, x: F) -> F { (x / self.0).clamp_below_one() }
///     }
///     mc_core::sampler_methods! {
///         impl[F: Float] Sampler<F> for Stretch<F> { uniform: F, point: F, measure: "length" }
///     }
/// }
///
/// // No trait in scope here, and the precision comes from the argument:
/// use samplers::{Stretch, Twice};
/// assert_eq!(Twice.sample(0.25f32), 0.5f32);
/// assert_eq!(Twice.pdf(1.5f64), 0.5f64);
/// assert_eq!(Twice.sample_with_pdf(0.25), (0.5, 0.5));
/// assert_eq!(Stretch(4.0f64).invert(1.0), 0.25);
/// let mut out = [0.0f32; 2];
/// Stretch(4.0f32).sample_slice(&[0.0, 0.5], &mut out).unwrap();
/// assert_eq!(out, [0.0, 2.0]);
/// ```
#[macro_export]
macro_rules! sampler_methods {
    // The type does not name its precision, with bounds on `F`.
    (
        impl $generics:tt Sampler<any $f:ident> for $ty:ty where $bounds:tt {
            uniform: $uniform:ty,
            point: $point:ty,
            measure: $measure:literal
            $(, continuous: $continuous:path)?
            $(,)?
        }
    ) => {
        $crate::sampler_methods!(@unit $generics $f, $ty, $bounds, $uniform, $point, $measure);
        $($crate::sampler_methods!(@unit_continuous $generics $f, $ty, $bounds, $continuous);)?
    };
    // The type does not name its precision.
    (impl $generics:tt Sampler<any $f:ident> for $ty:ty { $($body:tt)* }) => {
        $crate::sampler_methods!(impl $generics Sampler<any $f> for $ty where [] { $($body)* });
    };
    // The type names its precision.
    (
        impl $generics:tt Sampler<$f:ident> for $ty:ty {
            uniform: $uniform:ty,
            point: $point:ty,
            measure: $measure:literal
            $(, continuous: $continuous:path)?
            $(,)?
        }
    ) => {
        $crate::sampler_methods!(@typed $generics $f, $ty, $uniform, $point, $measure);
        $($crate::sampler_methods!(@typed_continuous $generics $f, $ty, $continuous);)?
    };

    (
        @unit [$($generics:tt)*] $f:ident, $ty:ty, [$($bounds:tt)*], $uniform:ty, $point:ty,
        $measure:literal
    ) => {
        impl<$($generics)*> $ty {
            /// Maps a canonical uniform `u` (every coordinate in `[0, 1)`) to a sample; the
            /// precision `F` is inferred from `u`.
            ///
            /// [`Sampler::sample`](mc_core::Sampler::sample), callable without importing the
            /// trait. Debug builds assert that `u` is canonical.
            #[inline]
            pub fn sample<$f: $crate::Float>(&self, u: $uniform) -> $point
            where
                $($bounds)*
            {
                <Self as $crate::Sampler<$f>>::sample(self, u)
            }

            #[doc = concat!(
                "The density `sample` draws from at `x`, per unit ", $measure,
                "; 0 outside the support. The precision `F` is inferred from `x` (`f32`, `f64`, ",
                "an array of them, or glam's `Vec2`/`Vec3`/`DVec2`/`DVec3`)."
            )]
            ///
            /// [`Sampler::pdf`](mc_core::Sampler::pdf), callable without importing the trait.
            #[inline]
            pub fn pdf<$f: $crate::Float, X: $crate::Precision<Float = $f>>(&self, x: X) -> $f
            where
                Self: $crate::Sampler<$f, Uniform = $uniform, Point = X>,
                $($bounds)*
            {
                <Self as $crate::Sampler<$f>>::pdf(self, x)
            }

            /// The uniform that `sample` maps to `x`; the precision `F` is inferred from `x`.
            ///
            /// [`Sampler::invert`](mc_core::Sampler::invert), callable without importing the
            /// trait.
            #[inline]
            pub fn invert<$f: $crate::Float, X: $crate::Precision<Float = $f>>(
                &self,
                x: X,
            ) -> $uniform
            where
                Self: $crate::Sampler<$f, Uniform = $uniform, Point = X>,
                $($bounds)*
            {
                <Self as $crate::Sampler<$f>>::invert(self, x)
            }

            #[doc = concat!(
                "`(sample(u), pdf(sample(u)))`, the density per unit ", $measure,
                "; the precision `F` is inferred from `u`."
            )]
            ///
            /// [`Sampler::sample_with_pdf`](mc_core::Sampler::sample_with_pdf), callable
            /// without importing the trait.
            #[inline]
            pub fn sample_with_pdf<$f: $crate::Float>(&self, u: $uniform) -> ($point, $f)
            where
                $($bounds)*
            {
                <Self as $crate::Sampler<$f>>::sample_with_pdf(self, u)
            }

            /// The batch form of `sample`: `out[i] = sample(uniforms[i])` for every `i`, bit for
            /// bit; the precision `F` is inferred from the slices.
            ///
            /// [`Sampler::sample_slice`](mc_core::Sampler::sample_slice), callable without
            /// importing the trait.
            ///
            /// # Errors
            /// [`SliceLengthMismatch`](mc_core::SliceLengthMismatch) if the two slices differ
            /// in length; `out` is then untouched.
            #[inline]
            pub fn sample_slice<$f: $crate::Float>(
                &self,
                uniforms: &[$uniform],
                out: &mut [$point],
            ) -> ::core::result::Result<(), $crate::SliceLengthMismatch>
            where
                $($bounds)*
            {
                <Self as $crate::Sampler<$f>>::sample_slice(self, uniforms, out)
            }
        }
    };

    (@unit_continuous [$($generics:tt)*] $f:ident, $ty:ty, [$($bounds:tt)*], $continuous:path) => {
        impl<$($generics)*> $ty {
            /// The CDF `P(X ≤ x)`, in `[0, 1]`; the precision `F` is inferred from `x`.
            /// Callable without importing the trait.
            #[inline]
            pub fn cdf<$f: $crate::Float>(&self, x: $f) -> $f
            where
                Self: $continuous,
                $($bounds)*
            {
                <Self as $continuous>::cdf(self, x)
            }

            /// The closed interval `(lower, upper)` holding every sample (the upper end may be
            /// `+∞`), in the precision asked for (`support::<f64>()`). Callable without
            /// importing the trait.
            #[inline]
            pub fn support<$f: $crate::Float>(&self) -> ($f, $f)
            where
                Self: $continuous,
                $($bounds)*
            {
                <Self as $continuous>::support(self)
            }
        }
    };

    (@typed [$($generics:tt)*] $f:ident, $ty:ty, $uniform:ty, $point:ty, $measure:literal) => {
        impl<$($generics)*> $ty {
            /// Maps a canonical uniform `u` (every coordinate in `[0, 1)`) to a sample.
            ///
            /// [`Sampler::sample`](mc_core::Sampler::sample), callable without importing the
            /// trait. Debug builds assert that `u` is canonical.
            #[inline]
            pub fn sample(&self, u: $uniform) -> $point {
                <Self as $crate::Sampler<$f>>::sample(self, u)
            }

            #[doc = concat!(
                "The density `sample` draws from at `x`, per unit ", $measure,
                "; 0 outside the support."
            )]
            ///
            /// [`Sampler::pdf`](mc_core::Sampler::pdf), callable without importing the trait.
            #[inline]
            pub fn pdf(&self, x: $point) -> $f {
                <Self as $crate::Sampler<$f>>::pdf(self, x)
            }

            /// The uniform that `sample` maps to `x`.
            ///
            /// [`Sampler::invert`](mc_core::Sampler::invert), callable without importing the
            /// trait.
            #[inline]
            pub fn invert(&self, x: $point) -> $uniform {
                <Self as $crate::Sampler<$f>>::invert(self, x)
            }

            #[doc = concat!(
                "`(sample(u), pdf(sample(u)))`, the density per unit ", $measure, "."
            )]
            ///
            /// [`Sampler::sample_with_pdf`](mc_core::Sampler::sample_with_pdf), callable
            /// without importing the trait.
            #[inline]
            pub fn sample_with_pdf(&self, u: $uniform) -> ($point, $f) {
                <Self as $crate::Sampler<$f>>::sample_with_pdf(self, u)
            }

            /// The batch form of `sample`: `out[i] = sample(uniforms[i])` for every `i`, bit for
            /// bit.
            ///
            /// [`Sampler::sample_slice`](mc_core::Sampler::sample_slice), callable without
            /// importing the trait.
            ///
            /// # Errors
            /// [`SliceLengthMismatch`](mc_core::SliceLengthMismatch) if the two slices differ
            /// in length; `out` is then untouched.
            #[inline]
            pub fn sample_slice(
                &self,
                uniforms: &[$uniform],
                out: &mut [$point],
            ) -> ::core::result::Result<(), $crate::SliceLengthMismatch> {
                <Self as $crate::Sampler<$f>>::sample_slice(self, uniforms, out)
            }
        }
    };

    (@typed_continuous [$($generics:tt)*] $f:ident, $ty:ty, $continuous:path) => {
        impl<$($generics)*> $ty {
            /// The CDF `P(X ≤ x)`, in `[0, 1]`. Callable without importing the trait.
            #[inline]
            pub fn cdf(&self, x: $f) -> $f {
                <Self as $continuous>::cdf(self, x)
            }

            /// The closed interval `(lower, upper)` holding every sample (the upper end may be
            /// `+∞`). Callable without importing the trait.
            #[inline]
            pub fn support(&self) -> ($f, $f) {
                <Self as $continuous>::support(self)
            }
        }
    };
}
