//! Orthonormal frames from one normal.

use mc_core::{Float, Vector3};

/// A right-handed orthonormal basis (tangent, bitangent, normal): local +z is `normal`.
///
/// [`Frame::from_normal`] uses the branchless construction of Duff, Burgess, Christensen, Hery,
/// Kensler, Liani and Villemin, "Building an Orthonormal Basis, Revisited" (JCGT 2017): with
/// s = sign(n_z) (−1 for −0), a = −1/(s + n_z) and b = n_x n_y a,
///
/// tangent = (1 + s n_x² a, s b, −s n_x), bitangent = (b, s + n_y² a, −n_y).
///
/// The denominator s + n_z has magnitude ≥ 1, so there is no singularity, in particular none
/// near −z where the classic construction of Frisvad (2012) breaks down. For a unit normal
/// rounded to `F`, the orthonormality error (largest |eᵢ·eⱼ − δᵢⱼ|) stays below 2·10⁻⁷ in f32
/// and 10⁻¹⁵ in f64 (tested over 10⁶ random normals and a set near −z).
///
/// ```
/// use mc_hemisphere::Frame;
/// use mc_core::glam::DVec3;
///
/// let n = DVec3::new(0.0, 0.0, -1.0);
/// let frame = Frame::<f64>::from_normal(n);
/// assert_eq!(frame.to_world(DVec3::Z), n);
/// let v = DVec3::new(0.3, -0.4, 0.5);
/// assert!((frame.to_local(frame.to_world(v)) - v).length() <= 1e-15);
/// assert!(frame.tangent.cross(frame.bitangent).dot(n) > 0.999_999);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame<F: Float> {
    /// Local +x in world space.
    pub tangent: F::Vec3,
    /// Local +y in world space.
    pub bitangent: F::Vec3,
    /// Local +z in world space.
    pub normal: F::Vec3,
}

impl<F: Float> Frame<F> {
    /// The frame around a unit `normal` (Duff et al. 2017). The normal is not renormalized: a
    /// non-unit input gives a non-orthonormal frame, never a panic.
    ///
    /// Generic over the vector type so that the precision is inferred from the argument:
    /// `Frame::from_normal(DVec3::Y)` is a `Frame<f64>` (`F::Vec3` alone would not name `F`).
    #[inline]
    pub fn from_normal<V: Vector3<F>>(normal: V) -> Self {
        let (x, y, z) = (normal.x(), normal.y(), normal.z());
        // sign(z) with −0 → −1, as a select (libm's copysign is an out-of-line call).
        let s = if z.is_sign_negative() {
            -F::ONE
        } else {
            F::ONE
        };
        let a = -F::ONE / (s + z);
        let b = x * y * a;
        let tangent = F::Vec3::new(F::ONE + s * x * x * a, s * b, -s * x);
        let bitangent = F::Vec3::new(b, s + y * y * a, -y);
        Self {
            tangent,
            bitangent,
            normal: F::Vec3::new(x, y, z),
        }
    }

    /// World → local: (v·tangent, v·bitangent, v·normal).
    #[inline]
    pub fn to_local(&self, v: F::Vec3) -> F::Vec3 {
        F::Vec3::new(
            v.dot(self.tangent),
            v.dot(self.bitangent),
            v.dot(self.normal),
        )
    }

    /// Local → world: v_x·tangent + v_y·bitangent + v_z·normal.
    #[inline]
    pub fn to_world(&self, v: F::Vec3) -> F::Vec3 {
        self.tangent * v.x() + self.bitangent * v.y() + self.normal * v.z()
    }
}
