//! Jittered (stratified) samples in 1D and 2D, and Latin hypercube samples.

use mc_core::Float;

use crate::hash::{hash2, hash3, permutation_element};
use crate::{PointSet, QmcError, unit_from_f64};

/// `(stratum + ξ) / strata` in f64 with `ξ ∈ [0, 1)` from 53 hashed bits, rounded toward zero
/// into `F`: `(n − 1 + ξ)/n` can round to 1 in floating point, and the clamp keeps it below.
#[inline(always)]
fn jittered<F: Float>(stratum: u32, strata: u32, jitter_bits: u64) -> F {
    let xi = (jitter_bits >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
    unit_from_f64((stratum as f64 + xi) / strata as f64)
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Grid {
    OneD { strata: u32 },
    TwoD { x: u32, y: u32 },
}

/// Jittered stratified samples: one uniform point in each of `n` strata (1D) or
/// `n_x × n_y` cells (2D), `index ∈ 0..strata`.
///
/// - 1D, `Stratified::new_1d(n, seed)`: `x_{i,d} = (π_d(i) + ξ_{i,d}) / n`, where `π_0` is
///   the identity (sample `i` lies in stratum `i`) and `π_d` for `d ≥ 1` is a random
///   permutation per dimension, so dimensions are decorrelated (pbrt's shuffle).
/// - 2D, `Stratified::new_2d(n_x, n_y, seed)`: dimensions `2k, 2k+1` form pair `k`; with
///   cell `c = π_k(i)` (identity for `k = 0`), `x = (c mod n_x + ξ)/n_x`,
///   `y = (⌊c / n_x⌋ + ξ')/n_y`.
///
/// `ξ` are 53-bit hashed jitters of (seed, index, dimension). The quotient is rounded toward
/// zero and clamped below 1, so the result is never 1 even where `(n − 1 + ξ)/n` rounds to 1
/// (pbrt's bug). A value within one ulp of a stratum's lower edge can, through rounding, land
/// on the edge's other side.
///
/// ```
/// use mc_qmc::{PointSet, Stratified};
/// let strata = Stratified::new_1d(4, 1).unwrap();
/// let x: f32 = strata.sample(3, 0).unwrap();
/// assert!((0.75..1.0).contains(&x));
/// let grid = Stratified::new_2d(2, 3, 1).unwrap();
/// let [u, v]: [f64; 2] = grid.sample_2d(5, 0).unwrap();
/// assert!((0.5..1.0).contains(&u) && (2.0 / 3.0..1.0).contains(&v));
/// assert!(Stratified::new_1d(0, 1).is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Stratified {
    grid: Grid,
    seed: u64,
}

impl Stratified {
    /// `strata` jittered strata per dimension (≥ 1).
    pub fn new_1d(strata: u32, seed: u64) -> Result<Self, QmcError> {
        if strata == 0 {
            return Err(QmcError::ZeroStrata);
        }
        Ok(Self {
            grid: Grid::OneD { strata },
            seed,
        })
    }

    /// A jittered `x × y` grid per pair of dimensions (both ≥ 1, product ≤ `u32::MAX`).
    pub fn new_2d(x: u32, y: u32, seed: u64) -> Result<Self, QmcError> {
        if x == 0 || y == 0 {
            return Err(QmcError::ZeroStrata);
        }
        if x.checked_mul(y).is_none() {
            return Err(QmcError::TooManyStrata { x, y });
        }
        Ok(Self {
            grid: Grid::TwoD { x, y },
            seed,
        })
    }

    /// The number of points (strata or cells).
    #[inline]
    pub const fn points(&self) -> u32 {
        match self.grid {
            Grid::OneD { strata } => strata,
            Grid::TwoD { x, y } => x * y,
        }
    }

    #[inline(always)]
    fn permuted(&self, index: u32, count: u32, group: u32) -> u32 {
        if group == 0 {
            index
        } else {
            permutation_element(index, count, hash2(self.seed ^ 0x57a7_1f1e, group as u64))
        }
    }
}

impl<F: Float> PointSet<F> for Stratified {
    #[inline]
    fn index_limit(&self) -> Option<u64> {
        Some(self.points() as u64)
    }
    #[inline]
    fn dimension_limit(&self) -> Option<u32> {
        None
    }
    fn sample(&self, index: u64, dimension: u32) -> Result<F, QmcError> {
        let points = self.points();
        if index >= points as u64 {
            return Err(QmcError::IndexOutOfRange {
                index,
                limit: points as u64,
            });
        }
        let index = index as u32;
        let jitter = hash3(self.seed, index as u64, dimension as u64);
        Ok(match self.grid {
            Grid::OneD { strata } => {
                jittered(self.permuted(index, strata, dimension), strata, jitter)
            }
            Grid::TwoD { x, y } => {
                let cell = self.permuted(index, points, dimension / 2);
                if dimension.is_multiple_of(2) {
                    jittered(cell % x, x, jitter)
                } else {
                    jittered(cell / x, y, jitter)
                }
            }
        })
    }
    #[inline]
    fn reseeded(&self, seed: u64) -> Self {
        Self { seed, ..*self }
    }
}

/// Latin hypercube samples: `n` points, each dimension split into `n` strata with exactly one
/// point per stratum, `x_{i,d} = (π_d(i) + ξ_{i,d}) / n` with an independent random
/// permutation `π_d` and a hashed jitter `ξ` per (point, dimension). Unlike
/// [`Stratified::new_1d`], dimension 0 is permuted too. `index ∈ 0..n`.
///
/// ```
/// use mc_qmc::{LatinHypercube, PointSet};
/// let lhs = LatinHypercube::new(8, 3).unwrap();
/// let mut rows = [false; 8];
/// for i in 0..8 {
///     let x: f64 = lhs.sample(i, 5).unwrap();
///     rows[(x * 8.0) as usize] = true;
/// }
/// assert!(rows.iter().all(|&r| r));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct LatinHypercube {
    points: u32,
    seed: u64,
}

impl LatinHypercube {
    /// `points` (≥ 1) samples.
    pub fn new(points: u32, seed: u64) -> Result<Self, QmcError> {
        if points == 0 {
            return Err(QmcError::ZeroStrata);
        }
        Ok(Self { points, seed })
    }

    /// The number of points.
    #[inline]
    pub const fn points(&self) -> u32 {
        self.points
    }
}

impl<F: Float> PointSet<F> for LatinHypercube {
    #[inline]
    fn index_limit(&self) -> Option<u64> {
        Some(self.points as u64)
    }
    #[inline]
    fn dimension_limit(&self) -> Option<u32> {
        None
    }
    fn sample(&self, index: u64, dimension: u32) -> Result<F, QmcError> {
        if index >= self.points as u64 {
            return Err(QmcError::IndexOutOfRange {
                index,
                limit: self.points as u64,
            });
        }
        let index = index as u32;
        let row = permutation_element(
            index,
            self.points,
            hash2(self.seed ^ 0x1a7e_4c0b, dimension as u64),
        );
        Ok(jittered(
            row,
            self.points,
            hash3(self.seed ^ 0x7177, index as u64, dimension as u64),
        ))
    }
    #[inline]
    fn reseeded(&self, seed: u64) -> Self {
        Self { seed, ..*self }
    }
}
