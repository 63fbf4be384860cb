//! Piecewise-constant densities tabulated over an interval ([`PiecewiseConstant1D`]) or a
//! rectangle ([`PiecewiseConstant2D`]).

use alloc::vec::Vec;

use mc_core::{Float, Sampler, Vector2};

use crate::math::{below_one, clamp};
use crate::table::{Cdf, Grid, validate};
use crate::{ContinuousSampler, DiscreteSample, DiscreteSampler, InversionError};

/// A density constant on each of `n` equal bins of `[min, max]`, proportional to the table.
///
/// With values `vᵢ`, bin width `h = (max − min)/n`, integral `I = h·Σvᵢ` and `xᵢ = min + i·h`:
/// - pdf `p(x) = vᵢ/I` on bin `i` (length measure), 0 outside `[min, max]`;
/// - cdf `P(x) = Cᵢ + (x − xᵢ)/h·(Cᵢ₊₁ − Cᵢ)` with `Cᵢ = Σ_{k<i} v_k / Σv`, accumulated in f64
///   whatever `F` is;
/// - sample: find `i` with `Cᵢ ≤ u < Cᵢ₊₁` through a guide (cut-point) table, O(1) expected,
///   then `x = xᵢ + h·(u − Cᵢ)/(Cᵢ₊₁ − Cᵢ)`. A bin of zero mass is never returned, at
///   `u = F::ONE_MINUS_EPSILON` included, and `x` is rounded into the sampled bin, so
///   `pdf(sample(u))` is exactly the sampled bin's density;
/// - invert `u = P(x)`, clamped below 1.
///
/// It is also a [`DiscreteSampler`] over its bins (pmf `vᵢ/Σv`), with the position inside the
/// bin as the remaining uniform.
///
/// ```
/// use mc_core::{Float, Sampler};
/// use mc_inversion::{ContinuousSampler, DiscreteSampler, PiecewiseConstant1D};
/// let table = PiecewiseConstant1D::<f32>::new(&[1.0, 0.0, 3.0], 0.0, 3.0)?;
/// assert_eq!(table.integral(), 4.0);
/// let x = table.sample(0.5); // bin 2 holds u ∈ [0.25, 1)
/// assert!(x >= 2.0 && x < 3.0);
/// assert_eq!(table.pdf(x), 0.75);
/// assert_eq!(table.pdf(1.5), 0.0);
/// assert_eq!(table.sample_discrete(f32::ONE_MINUS_EPSILON).index, 2);
/// assert!((table.invert(x) - 0.5).abs() <= 1e-6);
/// # Ok::<(), mc_inversion::InversionError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct PiecewiseConstant1D<F: Float> {
    cdf: Cdf,
    grid: Grid,
    /// The normalized density on each bin.
    density: Vec<F>,
    integral: f64,
    min: F,
    max: F,
}

impl<F: Float> PiecewiseConstant1D<F> {
    /// The density proportional to `values` (`n ≥ 1` bins) over `[min, max]`.
    ///
    /// # Errors
    /// [`InversionError::EmptyTable`], [`InversionError::InvalidEntry`] (negative, NaN or
    /// infinite, with its index), [`InversionError::AllZero`], [`InversionError::SumOverflow`],
    /// [`InversionError::SizeOverflow`] (more than `u32::MAX` bins),
    /// [`InversionError::InvalidDomain`], and [`InversionError::UnrepresentableBin`] when a bin
    /// of positive mass is too narrow for `F` or its density or probability rounds to 0 in `F`.
    pub fn new(values: &[F], min: F, max: F) -> Result<Self, InversionError> {
        let (weights, sum) = validate(values)?;
        let n = weights.len();
        let grid = Grid::new(min, max, n)?;
        let cdf = Cdf::new(&weights)?;
        let mut density = Vec::with_capacity(n);
        for (index, &w) in weights.iter().enumerate() {
            let d = F::from_f64(w / sum * grid.scale);
            if !d.is_finite() {
                return Err(InversionError::InvalidDomain {
                    min: grid.min,
                    max: grid.max,
                });
            }
            if cdf.mass(index) > 0.0
                && !(d > F::ZERO
                    && F::from_f64(cdf.mass(index)) > F::ZERO
                    && grid.representable::<F>(index))
            {
                return Err(InversionError::UnrepresentableBin { index });
            }
            density.push(d);
        }
        let integral = crate::error::checked_integral(sum * grid.bin_width)?;
        Ok(Self {
            cdf,
            grid,
            density,
            integral,
            min,
            max,
        })
    }

    /// `∫ f = h·Σvᵢ` of the unnormalized table, in f64 (so it does not overflow for f32 tables).
    #[inline]
    pub fn integral(&self) -> f64 {
        self.integral
    }

    /// The number of bins.
    #[inline]
    pub fn bin_count(&self) -> usize {
        self.cdf.len()
    }

    /// The bin `x` falls in (clamped into `0..n`).
    #[inline]
    pub fn bin_of(&self, x: F) -> usize {
        self.grid.bin_of(x.into_f64())
    }

    fn cdf64(&self, x: f64) -> f64 {
        let x = clamp(x, self.grid.min, self.grid.max);
        let i = self.grid.bin_of(x);
        let t = self.grid.fraction(i, x);
        clamp(self.cdf.at(i) + t * self.cdf.mass(i), 0.0, 1.0)
    }
}

impl<F: Float> Sampler<F> for PiecewiseConstant1D<F> {
    type Uniform = F;
    type Point = F;

    #[inline]
    fn sample(&self, u: F) -> F {
        mc_core::debug_assert_canonical!(u);
        self.sample_with_pdf(u).0
    }

    #[inline]
    fn pdf(&self, x: F) -> F {
        let x64 = x.into_f64();
        if x64 >= self.grid.min && x64 <= self.grid.max {
            self.density[self.grid.bin_of(x64)]
        } else {
            F::ZERO
        }
    }

    #[inline]
    fn invert(&self, x: F) -> F {
        let x = x.into_f64();
        if x.is_nan() {
            return F::nan();
        }
        F::from_f64(below_one(self.cdf64(x))).clamp_below_one()
    }

    /// The sample and its bin's density, with no second lookup.
    #[inline]
    fn sample_with_pdf(&self, u: F) -> (F, F) {
        mc_core::debug_assert_canonical!(u);
        let (bin, t) = self.cdf.find(u.into_f64());
        let x = self.grid.settle(self.grid.point(bin, t), bin);
        (x, self.density[bin])
    }
}

mc_core::sampler_methods! {
    impl[F: Float] Sampler<F> for PiecewiseConstant1D<F> {
        uniform: F,
        point: F,
        measure: "length",
        continuous: crate::ContinuousSampler<F>,
    }
}

impl<F: Float> ContinuousSampler<F> for PiecewiseConstant1D<F> {
    #[inline]
    fn cdf(&self, x: F) -> F {
        let x = x.into_f64();
        if x.is_nan() {
            return F::nan();
        }
        F::from_f64(self.cdf64(x))
    }

    #[inline]
    fn support(&self) -> (F, F) {
        (self.min, self.max)
    }
}

impl<F: Float> DiscreteSampler<F> for PiecewiseConstant1D<F> {
    #[inline]
    fn sample_discrete(&self, u: F) -> DiscreteSample<F> {
        mc_core::debug_assert_canonical!(u);
        let (index, t) = self.cdf.find(u.into_f64());
        DiscreteSample {
            index,
            probability: F::from_f64(self.cdf.mass(index)),
            remaining_u: F::from_f64(t).clamp_below_one(),
        }
    }

    #[inline]
    fn pmf(&self, index: usize) -> F {
        if index < self.cdf.len() {
            F::from_f64(self.cdf.mass(index))
        } else {
            F::ZERO
        }
    }

    #[inline]
    fn len(&self) -> usize {
        self.cdf.len()
    }
}

// ---------------------------------------------------------------------------------------------

/// A density constant on each cell of a `width × height` grid over the rectangle
/// `[min₀, max₀] × [min₁, max₁]`, proportional to a row-major table: an environment map.
///
/// With values `v_{ij}` (row `j`, column `i`, index `j·width + i`), cell area `A` and
/// integral `I = A·Σv`:
/// - pdf `p(x, y) = v_{ij}/I` on cell `(i, j)` (area measure), 0 outside the rectangle;
/// - sample `[u₀, u₁]`: the row `j` from the marginal over row sums with `u₁`, then the column
///   `i` from row `j`'s conditional with `u₀`, each inverted like [`PiecewiseConstant1D`]
///   (f64 CDFs, guide tables). A zero cell is never returned, and the point is rounded into
///   the sampled cell, so `pdf(sample(u))` is exactly the sampled cell's density;
/// - invert `(x, y) → [P(x | row), P_marginal(y)]`, each clamped below 1.
///
/// ```
/// use mc_core::{Float, Sampler};
/// use mc_inversion::PiecewiseConstant2D;
/// // 2 columns × 2 rows over [0, 2] × [0, 1]; only the top-right cell is lit.
/// let map = PiecewiseConstant2D::<f64>::new(&[0.0, 0.0, 0.0, 5.0], 2, 2, [0.0, 0.0], [2.0, 1.0])?;
/// let p = map.sample([0.3, 0.7]);
/// assert!(p.x >= 1.0 && p.y >= 0.5);
/// assert_eq!(map.pdf(p), 2.0); // 1 / (cell area 0.5)
/// assert_eq!(map.integral(), 2.5);
/// let u = map.invert(p);
/// assert!((u[0] - 0.3).abs() <= 1e-12 && (u[1] - 0.7).abs() <= 1e-12);
/// # Ok::<(), mc_inversion::InversionError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct PiecewiseConstant2D<F: Float> {
    marginal: Cdf,
    conditional: Vec<Cdf>,
    grid_x: Grid,
    grid_y: Grid,
    density: Vec<F>,
    integral: f64,
    min: [F; 2],
    max: [F; 2],
}

impl<F: Float> PiecewiseConstant2D<F> {
    /// The density proportional to the row-major `values` (`width` columns along the first
    /// coordinate, `height` rows along the second) over `[min[0], max[0]] × [min[1], max[1]]`.
    ///
    /// # Errors
    /// [`InversionError::EmptyTable`] (a zero dimension), [`InversionError::SizeOverflow`]
    /// (`width × height` overflows, or a dimension exceeds `u32::MAX`),
    /// [`InversionError::LengthMismatch`], [`InversionError::InvalidEntry`] (row-major index),
    /// [`InversionError::AllZero`], [`InversionError::SumOverflow`],
    /// [`InversionError::InvalidDomain`] (either axis) and
    /// [`InversionError::UnrepresentableBin`] (row-major index of a cell `F` cannot resolve).
    pub fn new(
        values: &[F],
        width: usize,
        height: usize,
        min: [F; 2],
        max: [F; 2],
    ) -> Result<Self, InversionError> {
        if width == 0 || height == 0 {
            return Err(InversionError::EmptyTable);
        }
        let expected = width
            .checked_mul(height)
            .ok_or(InversionError::SizeOverflow {
                requested: width as u128 * height as u128,
                limit: usize::MAX,
            })?;
        if values.len() != expected {
            return Err(InversionError::LengthMismatch {
                expected,
                found: values.len(),
            });
        }
        let (weights, sum) = validate(values)?;
        let grid_x = Grid::new(min[0], max[0], width)?;
        let grid_y = Grid::new(min[1], max[1], height)?;
        let mut row_sums = Vec::with_capacity(height);
        let mut conditional = Vec::with_capacity(height);
        for row in weights.chunks_exact(width) {
            let row_sum: f64 = row.iter().sum();
            conditional.push(Cdf::new(row)?);
            row_sums.push(row_sum);
        }
        let marginal = Cdf::new(&row_sums)?;
        let density_scale = grid_x.scale * grid_y.scale;
        let mut density = Vec::with_capacity(expected);
        for (index, &w) in weights.iter().enumerate() {
            let d = F::from_f64(w / sum * density_scale);
            if !d.is_finite() {
                return Err(InversionError::InvalidDomain {
                    min: if grid_x.scale > grid_y.scale {
                        grid_x.min
                    } else {
                        grid_y.min
                    },
                    max: if grid_x.scale > grid_y.scale {
                        grid_x.max
                    } else {
                        grid_y.max
                    },
                });
            }
            let (row, column) = (index / width, index % width);
            let reachable = marginal.mass(row) > 0.0 && conditional[row].mass(column) > 0.0;
            if reachable
                && !(d > F::ZERO
                    && grid_x.representable::<F>(column)
                    && grid_y.representable::<F>(row))
            {
                return Err(InversionError::UnrepresentableBin { index });
            }
            density.push(d);
        }
        let integral = crate::error::checked_integral(sum * grid_x.bin_width * grid_y.bin_width)?;
        Ok(Self {
            marginal,
            conditional,
            grid_x,
            grid_y,
            density,
            integral,
            min,
            max,
        })
    }

    /// `∫∫ f = A·Σv` of the unnormalized table, in f64.
    #[inline]
    pub fn integral(&self) -> f64 {
        self.integral
    }

    /// The number of columns (cells along the first coordinate).
    #[inline]
    pub fn width(&self) -> usize {
        self.grid_x.n
    }

    /// The number of rows (cells along the second coordinate).
    #[inline]
    pub fn height(&self) -> usize {
        self.grid_y.n
    }

    /// The rectangle, as `(min, max)` corners.
    #[inline]
    pub fn domain(&self) -> ([F; 2], [F; 2]) {
        (self.min, self.max)
    }

    #[inline]
    fn inside(&self, x: f64, y: f64) -> bool {
        x >= self.grid_x.min && x <= self.grid_x.max && y >= self.grid_y.min && y <= self.grid_y.max
    }
}

impl<F: Float> Sampler<F> for PiecewiseConstant2D<F> {
    type Uniform = [F; 2];
    type Point = F::Vec2;

    #[inline]
    fn sample(&self, u: [F; 2]) -> F::Vec2 {
        mc_core::debug_assert_canonical!(u);
        self.sample_with_pdf(u).0
    }

    #[inline]
    fn pdf(&self, p: F::Vec2) -> F {
        let (x, y) = (p.x().into_f64(), p.y().into_f64());
        if !self.inside(x, y) {
            return F::ZERO;
        }
        let (column, row) = (self.grid_x.bin_of(x), self.grid_y.bin_of(y));
        self.density[row * self.grid_x.n + column]
    }

    #[inline]
    fn invert(&self, p: F::Vec2) -> [F; 2] {
        let x = clamp(p.x().into_f64(), self.grid_x.min, self.grid_x.max);
        let y = clamp(p.y().into_f64(), self.grid_y.min, self.grid_y.max);
        let (column, row) = (self.grid_x.bin_of(x), self.grid_y.bin_of(y));
        let conditional = &self.conditional[row];
        let u0 =
            conditional.at(column) + self.grid_x.fraction(column, x) * conditional.mass(column);
        let u1 = self.marginal.at(row) + self.grid_y.fraction(row, y) * self.marginal.mass(row);
        [
            F::from_f64(below_one(u0)).clamp_below_one(),
            F::from_f64(below_one(u1)).clamp_below_one(),
        ]
    }

    /// The sample and its cell's density, with no second lookup.
    #[inline]
    fn sample_with_pdf(&self, u: [F; 2]) -> (F::Vec2, F) {
        mc_core::debug_assert_canonical!(u);
        let (row, ty) = self.marginal.find(u[1].into_f64());
        let (column, tx) = self.conditional[row].find(u[0].into_f64());
        let x: F = self.grid_x.settle(self.grid_x.point(column, tx), column);
        let y: F = self.grid_y.settle(self.grid_y.point(row, ty), row);
        (
            F::Vec2::new(x, y),
            self.density[row * self.grid_x.n + column],
        )
    }
}

mc_core::sampler_methods! {
    impl[F: Float] Sampler<F> for PiecewiseConstant2D<F> {
        uniform: [F; 2],
        point: F::Vec2,
        measure: "area",
    }
}
