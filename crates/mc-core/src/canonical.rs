//! What a sampler may assume of its input: canonical uniforms in `[0, 1)`, checked in debug
//! builds by [`debug_assert_canonical!`](crate::debug_assert_canonical), and the [`Precision`]
//! a point names, so that methods generic over the precision can infer it from their argument.

use crate::Float;

/// A canonical uniform: one value, or every coordinate of a point, in `[0, 1)`.
///
/// Implemented for `f32`, `f64` and arrays of them (`[F; 2]`, `[F; 3]`, …). `−0.0` counts as
/// 0 (it compares equal to it, and every sampler maps it as it maps 0); NaN, negative values,
/// 1 and above are not canonical.
///
/// ```
/// use mc_core::Canonical;
/// assert!(0.0f32.is_canonical() && (-0.0f64).is_canonical());
/// assert!([0.5f64, 0.999].is_canonical());
/// assert!(!1.0f64.is_canonical() && !f32::NAN.is_canonical() && !(-1e-30f64).is_canonical());
/// assert!(![0.5, 1.0f32].is_canonical());
/// ```
pub trait Canonical: Copy + core::fmt::Debug {
    /// `true` when every coordinate `u` satisfies `0 ≤ u < 1` (so NaN is not canonical).
    fn is_canonical(&self) -> bool;
}

impl Canonical for f32 {
    #[inline(always)]
    fn is_canonical(&self) -> bool {
        *self >= 0.0 && *self < 1.0
    }
}

impl Canonical for f64 {
    #[inline(always)]
    fn is_canonical(&self) -> bool {
        *self >= 0.0 && *self < 1.0
    }
}

impl<T: Canonical, const N: usize> Canonical for [T; N] {
    #[inline(always)]
    fn is_canonical(&self) -> bool {
        self.iter().all(Canonical::is_canonical)
    }
}

/// Asserts, in debug builds only, that a sampler's input is a canonical uniform
/// ([`Canonical::is_canonical`]: every coordinate in `[0, 1)`, not NaN).
///
/// `debug_assert_canonical!(u)` names the sampler by `core::any::type_name::<Self>()` (so it
/// must be used inside an `impl`); `debug_assert_canonical!(u, "name")` names it explicitly.
/// The panic message names the sampler and the offending value. It expands to
/// [`debug_assert!`] in the calling crate, so release builds (and the caller's hot loop) are
/// unchanged: there, samplers keep their documented behaviour for such inputs (tables clamp `u`
/// into `[0, 1 − 2⁻⁵³]`, NaN to 0).
///
/// ```should_panic
/// # #[cfg(not(debug_assertions))] panic!("the assertion is compiled in debug builds only");
/// struct Halve;
/// impl Halve {
///     fn sample(&self, u: f64) -> f64 {
///         mc_core::debug_assert_canonical!(u);
///         0.5 * u
///     }
/// }
/// Halve.sample(1.0); // panics: "…Halve: the uniform 1.0 is outside [0, 1)…"
/// ```
#[macro_export]
macro_rules! debug_assert_canonical {
    ($u:expr $(,)?) => {
        $crate::debug_assert_canonical!($u, ::core::any::type_name::<Self>())
    };
    ($u:expr, $sampler:expr $(,)?) => {
        debug_assert!(
            $crate::Canonical::is_canonical(&$u),
            "{}: the uniform {:?} is outside [0, 1) (every coordinate must be finite, ≥ 0 and < 1)",
            $sampler,
            $u
        )
    };
}

/// A value whose type names its precision: `f32` and `f64`, arrays of them, and glam's
/// `Vec2`/`Vec3` (f32) and `DVec2`/`DVec3` (f64).
///
/// Samplers whose type carries no precision (the unit warps, `CosineHemisphere` and the like)
/// take their points as `X: Precision<Float = F>`, so that `CosineHemisphere.pdf(w)` infers
/// `F` from `w` (a bare `F::Vec3` parameter cannot: the compiler does not invert `F ↦ F::Vec3`).
/// Every [`Float::Vec2`] and [`Float::Vec3`] is one, so generic code infers `F` too.
pub trait Precision: Copy {
    /// The precision: `f32` or `f64`.
    type Float: Float;
}

impl Precision for f32 {
    type Float = f32;
}

impl Precision for f64 {
    type Float = f64;
}

impl<T: Precision, const N: usize> Precision for [T; N] {
    type Float = T::Float;
}

impl Precision for glam::Vec2 {
    type Float = f32;
}

impl Precision for glam::Vec3 {
    type Float = f32;
}

impl Precision for glam::DVec2 {
    type Float = f64;
}

impl Precision for glam::DVec3 {
    type Float = f64;
}
