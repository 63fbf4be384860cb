//! The small vector interface generic code needs from glam's `Vec2`/`Vec3` and `DVec2`/`DVec3`.
//!
//! Concrete code can use glam's own, richer API directly; these traits only make the two
//! precisions interchangeable behind [`crate::Float::Vec2`] and [`crate::Float::Vec3`].

use core::fmt::Debug;
use core::ops::{Add, Mul, Neg, Sub};

/// A 2-vector of `F`: glam's `Vec2` (f32) or `DVec2` (f64).
pub trait Vector2<F>:
    Copy
    + Debug
    + PartialEq
    + Send
    + Sync
    + 'static
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<F, Output = Self>
    + Neg<Output = Self>
{
    /// (x, y).
    fn new(x: F, y: F) -> Self;
    /// The first component.
    fn x(self) -> F;
    /// The second component.
    fn y(self) -> F;
    /// `[x, y]`.
    fn to_array(self) -> [F; 2];
    /// x·x' + y·y'.
    fn dot(self, other: Self) -> F;
    /// √(x² + y²).
    fn length(self) -> F;
}

/// A 3-vector of `F`: glam's `Vec3` (f32) or `DVec3` (f64).
pub trait Vector3<F>:
    Copy
    + Debug
    + PartialEq
    + Send
    + Sync
    + 'static
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<F, Output = Self>
    + Neg<Output = Self>
{
    /// (x, y, z).
    fn new(x: F, y: F, z: F) -> Self;
    /// The first component.
    fn x(self) -> F;
    /// The second component.
    fn y(self) -> F;
    /// The third component.
    fn z(self) -> F;
    /// `[x, y, z]`.
    fn to_array(self) -> [F; 3];
    /// x·x' + y·y' + z·z'.
    fn dot(self, other: Self) -> F;
    /// The cross product self × other.
    fn cross(self, other: Self) -> Self;
    /// √(x² + y² + z²).
    fn length(self) -> F;
    /// x² + y² + z².
    fn length_squared(self) -> F;
    /// self / |self| (not finite for the zero vector, as in glam).
    fn normalize(self) -> Self;
}

macro_rules! impl_vectors {
    ($f:ty, $v2:ty, $v3:ty) => {
        impl Vector2<$f> for $v2 {
            #[inline(always)]
            fn new(x: $f, y: $f) -> Self {
                <$v2>::new(x, y)
            }
            #[inline(always)]
            fn x(self) -> $f {
                self.x
            }
            #[inline(always)]
            fn y(self) -> $f {
                self.y
            }
            #[inline(always)]
            fn to_array(self) -> [$f; 2] {
                <$v2>::to_array(&self)
            }
            #[inline(always)]
            fn dot(self, other: Self) -> $f {
                <$v2>::dot(self, other)
            }
            #[inline(always)]
            fn length(self) -> $f {
                <$v2>::length(self)
            }
        }

        impl Vector3<$f> for $v3 {
            #[inline(always)]
            fn new(x: $f, y: $f, z: $f) -> Self {
                <$v3>::new(x, y, z)
            }
            #[inline(always)]
            fn x(self) -> $f {
                self.x
            }
            #[inline(always)]
            fn y(self) -> $f {
                self.y
            }
            #[inline(always)]
            fn z(self) -> $f {
                self.z
            }
            #[inline(always)]
            fn to_array(self) -> [$f; 3] {
                <$v3>::to_array(&self)
            }
            #[inline(always)]
            fn dot(self, other: Self) -> $f {
                <$v3>::dot(self, other)
            }
            #[inline(always)]
            fn cross(self, other: Self) -> Self {
                <$v3>::cross(self, other)
            }
            #[inline(always)]
            fn length(self) -> $f {
                <$v3>::length(self)
            }
            #[inline(always)]
            fn length_squared(self) -> $f {
                <$v3>::length_squared(self)
            }
            #[inline(always)]
            fn normalize(self) -> Self {
                <$v3>::normalize(self)
            }
        }
    };
}

impl_vectors!(f32, glam::Vec2, glam::Vec3);
impl_vectors!(f64, glam::DVec2, glam::DVec3);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Float;

    fn check<F: Float>() {
        let a = F::Vec3::new(F::ONE, F::ZERO, F::ZERO);
        let b = F::Vec3::new(F::ZERO, F::ONE, F::ZERO);
        assert_eq!(a.cross(b).to_array(), [F::ZERO, F::ZERO, F::ONE]);
        assert_eq!(a.dot(b), F::ZERO);
        assert_eq!((a + b).length_squared(), F::TWO);
        assert_eq!((a * F::TWO).normalize(), a);
        let p = F::Vec2::new(F::from_f64(3.0), F::from_f64(4.0));
        assert_eq!(p.length(), F::from_f64(5.0));
        assert_eq!((-p).to_array(), [F::from_f64(-3.0), F::from_f64(-4.0)]);
    }

    #[test]
    fn vectors_behave_in_both_precisions() {
        check::<f32>();
        check::<f64>();
    }
}
