//! Kronecker (rank-1, additive recurrence) sequences: Roberts' R-sequences.

use mc_core::Float;

use crate::hash::hash2;
use crate::{PointSet, QmcError};

/// The largest dimension count of a [`Kronecker`] sequence.
pub const KRONECKER_MAX_DIMENSIONS: u32 = 64;

/// A randomly shifted Kronecker sequence `x_{i,j} = {s_j + i·α_j}` (fractional part), in
/// 64-bit fixed point: `α_j` and `s_j` are 64-bit binary fractions and `i·α_j + s_j` is
/// computed modulo 2⁶⁴, exactly, for every `u64` index.
///
/// [`Kronecker::roberts`] gives Roberts' R_s sequence (2018): `α_j = φ_s^{−(j+1)}` where `φ_s`
/// is the positive root of `x^{s+1} = x + 1` (φ₁ is the golden ratio, φ₂ ≈ 1.3247 the plastic
/// number, giving R2). The shift `s_j` is a hash of (seed, j); seed 0 gives a random-looking
/// shift too, so a plain, unshifted sequence is [`Kronecker::from_alphas`] with
/// `shifted = false`.
///
/// ```
/// use mc_qmc::{Kronecker, PointSet};
/// let r2 = Kronecker::roberts(2, 7).unwrap();
/// let p: [f64; 2] = r2.sample_2d(10, 0).unwrap();
/// assert!(p.iter().all(|x| (0.0..1.0).contains(x)));
/// assert!(PointSet::<f64>::sample(&r2, 0, 2).is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Kronecker {
    alphas: [u64; KRONECKER_MAX_DIMENSIONS as usize],
    dimensions: u32,
    seed: u64,
    shifted: bool,
}

/// φ_s, the positive root of x^{s+1} = x + 1, by Newton's method from 2 (convex and
/// increasing there, so the iteration decreases monotonically onto the root).
fn roberts_root(dimensions: u32) -> f64 {
    let exponent = dimensions + 1;
    let mut x = 2.0f64;
    for _ in 0..200 {
        let mut power = 1.0f64; // x^(exponent − 1)
        for _ in 0..exponent - 1 {
            power *= x;
        }
        let f = power * x - x - 1.0;
        let derivative = exponent as f64 * power - 1.0;
        let next = x - f / derivative;
        if next >= x {
            break;
        }
        x = next;
    }
    x
}

/// ⌊x⌋ through num-traits (libm), not `std`.
#[inline]
fn libm_floor<F: Float>(x: F) -> F {
    x.floor()
}

#[cfg(test)]
fn libm_powi<F: Float>(x: F, n: i32) -> F {
    x.powi(n)
}

#[cfg(test)]
fn libm_abs<F: Float>(x: F) -> F {
    x.abs()
}

/// A fraction in `[0, 1)` as a 64-bit fixed-point number (truncated).
fn to_fixed(x: f64) -> u64 {
    (x * 18_446_744_073_709_551_616.0) as u64
}

fn check_dimensions(dimensions: u32) -> Result<(), QmcError> {
    if dimensions == 0 || dimensions > KRONECKER_MAX_DIMENSIONS {
        Err(QmcError::InvalidDimensionCount {
            dimensions,
            max: KRONECKER_MAX_DIMENSIONS,
        })
    } else {
        Ok(())
    }
}

impl Kronecker {
    /// Roberts' R-sequence in `dimensions` (1..=64) dimensions, randomly shifted by `seed`.
    pub fn roberts(dimensions: u32, seed: u64) -> Result<Self, QmcError> {
        check_dimensions(dimensions)?;
        Ok(Self::roberts_unchecked(dimensions, seed))
    }

    /// `dimensions` must be in 1..=64.
    fn roberts_unchecked(dimensions: u32, seed: u64) -> Self {
        let phi = roberts_root(dimensions);
        let mut alphas = [0u64; KRONECKER_MAX_DIMENSIONS as usize];
        let mut alpha = 1.0f64;
        for slot in alphas.iter_mut().take(dimensions as usize) {
            alpha /= phi;
            *slot = to_fixed(alpha);
        }
        Self {
            alphas,
            dimensions,
            seed,
            shifted: true,
        }
    }

    /// R2, the two-dimensional R-sequence (plastic number), shifted by `seed`.
    pub fn r2(seed: u64) -> Self {
        Self::roberts_unchecked(2, seed)
    }

    /// A Kronecker sequence with the given generating fractions `α_j ∈ [0, 1)` (their
    /// fractional parts are taken), randomly shifted by `seed` when `shifted`.
    pub fn from_alphas(alphas: &[f64], seed: u64, shifted: bool) -> Result<Self, QmcError> {
        let dimensions = u32::try_from(alphas.len()).unwrap_or(u32::MAX);
        check_dimensions(dimensions)?;
        let mut table = [0u64; KRONECKER_MAX_DIMENSIONS as usize];
        for (slot, alpha) in table.iter_mut().zip(alphas) {
            let fraction = alpha - libm_floor(*alpha);
            *slot = if fraction.is_finite() {
                to_fixed(fraction)
            } else {
                0
            };
        }
        Ok(Self {
            alphas: table,
            dimensions,
            seed,
            shifted,
        })
    }

    /// The number of dimensions.
    #[inline]
    pub const fn dimensions(&self) -> u32 {
        self.dimensions
    }

    /// The generating fraction of `dimension` as a 64-bit binary fraction.
    #[inline]
    pub fn alpha_fixed(&self, dimension: u32) -> Result<u64, QmcError> {
        if dimension >= self.dimensions {
            return Err(QmcError::DimensionOutOfRange {
                dimension,
                limit: self.dimensions,
            });
        }
        Ok(self.alphas[dimension as usize])
    }

    /// Coordinate `dimension` of point `index` as a 64-bit binary fraction.
    #[inline]
    pub fn sample_fixed(&self, index: u64, dimension: u32) -> Result<u64, QmcError> {
        let alpha = self.alpha_fixed(dimension)?;
        let shift = if self.shifted {
            hash2(self.seed ^ 0x4b0e_c4e4, dimension as u64)
        } else {
            0
        };
        Ok(index.wrapping_mul(alpha).wrapping_add(shift))
    }
}

impl<F: Float> PointSet<F> for Kronecker {
    #[inline]
    fn index_limit(&self) -> Option<u64> {
        None
    }
    #[inline]
    fn dimension_limit(&self) -> Option<u32> {
        Some(self.dimensions)
    }
    #[inline]
    fn sample(&self, index: u64, dimension: u32) -> Result<F, QmcError> {
        Ok(F::from_canonical_u64(self.sample_fixed(index, dimension)?))
    }
    #[inline]
    fn reseeded(&self, seed: u64) -> Self {
        Self { seed, ..*self }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roots_are_the_golden_ratio_and_the_plastic_number() {
        assert!(libm_abs(roberts_root(1) - 1.618_033_988_749_895) <= 1e-15);
        assert!(libm_abs(roberts_root(2) - 1.324_717_957_244_746) <= 1e-15);
        for s in 1..=64u32 {
            let phi = roberts_root(s);
            let residual = libm_powi(phi, s as i32 + 1) - phi - 1.0;
            assert!(libm_abs(residual) <= 1e-12, "s = {s}: residual {residual}");
        }
    }
}
