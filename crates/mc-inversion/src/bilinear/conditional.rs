//! [`ConditionalBilinear2D`]: bilinear tables over conditional parameters, and
//! [`BilinearSlice`], one parameter vector's blend.

use alloc::vec::Vec;

use mc_core::{Float, Sampler, Vector2};

use super::table::NodeGrid;
use crate::InversionError;
use crate::math::{below_one, clamp};
use crate::table::{Grid, validate};

/// The most conditional parameters [`ConditionalBilinear2D`] takes (2³ = 8 slices blended).
const MAX_PARAMETERS: usize = 3;

/// A family of [`crate::PiecewiseBilinear2D`] densities on one grid of `columns × rows` nodes over a
/// rectangle, indexed by `P ≤ 3` conditional parameters (an angle of incidence, a wavelength)
/// and interpolated multilinearly between the tabulated slices: Mitsuba 3's `Marginal2D<P>`,
/// pbrt-v4's `PiecewiseLinear2D<P>`, for measured BRDFs.
///
/// Parameter axis `k` has the strictly increasing values `θ_k,0 < θ_k,1 < …`; the table holds
/// one slice per combination, slice `s = Σ_k index_k·stride_k` with the last axis fastest
/// (`values[θ₀][θ₁][row][column]` in C order). Each slice is normalized on its own, so for a
/// parameter vector `θ` between tabulated values, with `λ_c` the multilinear weights of the
/// `2^P` surrounding slices `c` (`Σλ_c = 1`):
/// - pdf `p(x, y | θ) = Σ_c λ_c·p_c(x, y)` (area measure), each `p_c` the bilinear density of
///   slice `c` as in [`crate::PiecewiseBilinear2D`]; it integrates to 1 for every `θ`;
/// - sample: the marginal CDF of `y` and the conditional CDF of `x` are the same blends of the
///   slices' CDFs (the blend of normalized densities is their CDFs' blend), searched by
///   bisection and inverted exactly per segment as in [`crate::PiecewiseBilinear2D`];
/// - invert `(x, y) → [P(x | y, θ), P(y | θ)]`.
///
/// Parameters outside the tabulated range are clamped to it (NaN to its lower end). Use
/// [`ConditionalBilinear2D::at`] to get the slice at `θ` as a [`Sampler`].
///
/// ```
/// use mc_core::{Sampler, Vector2};
/// use mc_inversion::ConditionalBilinear2D;
/// // Two 2 × 2 slices over [0, 1]²: flat at θ = 0, a ramp in x at θ = 1.
/// let table = ConditionalBilinear2D::<f64, 1>::new(
///     &[1.0, 1.0, 1.0, 1.0, /* θ = 1: */ 0.0, 1.0, 0.0, 1.0],
///     2, 2, [0.0; 2], [1.0; 2], [&[0.0, 1.0]])?;
/// let flat = table.at([0.0]);
/// assert_eq!(flat.sample([0.25, 0.5]), Vector2::new(0.25, 0.5));
/// let halfway = table.at([0.5]); // p = (1 + 2x)/2
/// let p = Vector2::new(0.5, 0.3);
/// assert!((halfway.pdf(p) - 1.0).abs() <= 1e-15);
/// let u = halfway.invert(halfway.sample([0.7, 0.2]));
/// assert!((u[0] - 0.7).abs() <= 1e-15 && (u[1] - 0.2).abs() <= 1e-15);
/// # Ok::<(), mc_inversion::InversionError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct ConditionalBilinear2D<F: Float, const P: usize> {
    grid_x: Grid,
    grid_y: Grid,
    /// Each axis's tabulated values, widened to f64.
    parameters: [Vec<f64>; P],
    /// Slice-index strides, the last axis 1.
    strides: [usize; P],
    /// Every slice's node densities on the unit square (mean 1 over the cells), slice-major,
    /// then row-major.
    shape: Vec<f64>,
    /// Every slice's prefix sums of `shape` along each row, laid out like `shape`.
    prefix: Vec<f64>,
    /// Every slice's normalized marginal CDF at the node rows (0 first, exactly 1 last).
    marginal: Vec<f64>,
    /// `1/area` of a unit-square density: (columns − 1)(rows − 1)/(h₀h₁·cells) = 1/(w₀w₁).
    area_scale: f64,
    min: [F; 2],
    max: [F; 2],
}

/// The slices surrounding a parameter vector and their multilinear weights.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Blend {
    slices: [usize; 1 << MAX_PARAMETERS],
    weights: [f64; 1 << MAX_PARAMETERS],
    count: usize,
}

impl<F: Float, const P: usize> ConditionalBilinear2D<F, P> {
    /// The family through `values` (slice-major, last parameter axis fastest; each slice
    /// row-major with `columns ≥ 2` nodes along the first coordinate and `rows ≥ 2` along the
    /// second), over `[min[0], max[0]] × [min[1], max[1]]`, with the tabulated values of each
    /// of the `P` conditional parameters.
    ///
    /// # Errors
    /// [`InversionError::InvalidParameter`] (`"P"`, more than 3 parameters),
    /// [`InversionError::TooFewEntries`] (a parameter axis with no value),
    /// [`InversionError::InvalidConditionalParameter`] (a NaN, infinite or non-increasing
    /// parameter value), [`InversionError::EmptyTable`], [`InversionError::SizeOverflow`],
    /// [`InversionError::LengthMismatch`] (the length is not slices × columns × rows),
    /// [`InversionError::InvalidEntry`] (index into `values`), [`InversionError::ZeroSlice`],
    /// [`InversionError::SumOverflow`], [`InversionError::InvalidDomain`],
    /// [`InversionError::IntegralNotRepresentable`] and [`InversionError::UnrepresentableBin`]
    /// (slice-major index of a cell, `slice·cells + row·(columns − 1) + column`), as for
    /// [`crate::PiecewiseBilinear2D`].
    pub fn new(
        values: &[F],
        columns: usize,
        rows: usize,
        min: [F; 2],
        max: [F; 2],
        parameters: [&[F]; P],
    ) -> Result<Self, InversionError> {
        if P > MAX_PARAMETERS {
            return Err(InversionError::InvalidParameter {
                name: "P",
                value: P as f64,
                requirement: "at most 3 conditional parameters",
            });
        }
        let mut slice_count = 1usize;
        for (axis, axis_values) in parameters.iter().enumerate() {
            if axis_values.is_empty() {
                return Err(InversionError::TooFewEntries {
                    minimum: 1,
                    found: 0,
                });
            }
            let mut previous = f64::NEG_INFINITY;
            for (index, value) in axis_values.iter().enumerate() {
                let value = value.into_f64();
                if !(value.is_finite() && value > previous) {
                    return Err(InversionError::InvalidConditionalParameter { axis, index, value });
                }
                previous = value;
            }
            let too_big = InversionError::SizeOverflow {
                requested: slice_count as u128 * axis_values.len() as u128,
                limit: usize::MAX,
            };
            slice_count = slice_count.checked_mul(axis_values.len()).ok_or(too_big)?;
        }
        if columns == 0 || rows == 0 {
            return Err(InversionError::EmptyTable);
        }
        let slice_len = columns
            .checked_mul(rows)
            .ok_or(InversionError::SizeOverflow {
                requested: columns as u128 * rows as u128,
                limit: usize::MAX,
            })?;
        let expected = slice_len
            .checked_mul(slice_count)
            .ok_or(InversionError::SizeOverflow {
                requested: slice_len as u128 * slice_count as u128,
                limit: usize::MAX,
            })?;
        if values.len() != expected {
            return Err(InversionError::LengthMismatch {
                expected,
                found: values.len(),
            });
        }
        if columns < 2 || rows < 2 {
            return Err(InversionError::TooFewEntries {
                minimum: 2,
                found: columns.min(rows),
            });
        }
        let grid_x = Grid::new(min[0], max[0], columns - 1)?;
        let grid_y = Grid::new(min[1], max[1], rows - 1)?;
        let cells = ((columns - 1) * (rows - 1)) as f64;
        let area_scale = grid_x.scale * grid_y.scale / cells;
        let mut shape = Vec::with_capacity(expected);
        let mut prefix = Vec::with_capacity(expected);
        let mut marginal = Vec::with_capacity(slice_count * rows);
        for (slice, chunk) in values.chunks_exact(slice_len).enumerate() {
            let (widened, _) = validate(chunk).map_err(|error| match error {
                InversionError::InvalidEntry { index, value } => InversionError::InvalidEntry {
                    index: slice * slice_len + index,
                    value,
                },
                InversionError::AllZero { .. } => InversionError::ZeroSlice { slice },
                other => other,
            })?;
            // Σ_cells (corner sum)/4, as in PiecewiseBilinear2D.
            let row_total = |row: &[f64]| {
                row.windows(2)
                    .fold(0.0, |s, w| s + (0.5 * w[0] + 0.5 * w[1]))
            };
            let totals: Vec<f64> = widened.chunks_exact(columns).map(row_total).collect();
            let unit_integral = totals
                .windows(2)
                .fold(0.0, |s, w| s + (0.5 * w[0] + 0.5 * w[1]));
            if unit_integral.is_infinite() {
                return Err(InversionError::SumOverflow {
                    entries: slice_len as u64,
                });
            }
            crate::error::checked_integral(unit_integral * grid_x.bin_width * grid_y.bin_width)?;
            // Each value is at most 4× the unit integral, so the mean-1 densities are at most
            // 4·cells: no overflow here, nor with the 2⁶⁰⁰ conditional weights.
            let start = shape.len();
            shape.extend(widened.iter().map(|v| v / unit_integral * cells));
            let largest = shape[start..].iter().fold(0.0f64, |m, &v| m.max(v));
            if !F::from_f64(largest * area_scale).is_finite() {
                return Err(InversionError::InvalidDomain {
                    min: grid_x.min,
                    max: grid_x.max,
                });
            }
            for row in shape[start..].chunks_exact(columns) {
                let mut running = 0.0f64;
                prefix.push(0.0);
                for w in row.windows(2) {
                    running += 0.5 * w[0] + 0.5 * w[1];
                    prefix.push(running);
                }
            }
            // The marginal CDF at the node rows, normalized by its own running sum so that it
            // ends at exactly 1.
            let row_end = |j: usize| prefix[start + j * columns + columns - 1];
            let masses: Vec<f64> = (0..rows - 1)
                .map(|j| 0.5 * row_end(j) + 0.5 * row_end(j + 1))
                .collect();
            let sum = masses.iter().fold(0.0, |a, &m| a + m);
            let mut running = 0.0;
            marginal.push(0.0);
            for m in &masses {
                running += m;
                marginal.push((running / sum).min(1.0));
            }
            *marginal.last_mut().expect("rows ≥ 2") = 1.0;
        }
        let mut strides = [1usize; P];
        for axis in (0..P.saturating_sub(1)).rev() {
            strides[axis] = strides[axis + 1] * parameters[axis + 1].len();
        }
        let table = Self {
            grid_x,
            grid_y,
            parameters: parameters.map(|axis| axis.iter().map(|v| v.into_f64()).collect()),
            strides,
            shape,
            prefix,
            marginal,
            area_scale,
            min,
            max,
        };
        // Every cell of positive mass in every slice must be resolvable, as in
        // PiecewiseBilinear2D.
        let cell_count = (columns - 1) * (rows - 1);
        for slice in 0..slice_count {
            let view = BilinearSlice {
                table: &table,
                blend: Blend::single(slice),
            };
            for j in 0..rows - 1 {
                let (_, row_mass) = view.marginal_at(j);
                for i in 0..columns - 1 {
                    let positive = [(i, j), (i + 1, j), (i, j + 1), (i + 1, j + 1)]
                        .iter()
                        .any(|&(a, b)| view.shape_node(a, b) > 0.0);
                    if row_mass > 0.0 && positive {
                        let x = F::from_f64(grid_x.point(i, 0.5));
                        let y = F::from_f64(grid_y.point(j, 0.5));
                        let resolved = grid_x.bin_of(x.into_f64()) == i
                            && grid_y.bin_of(y.into_f64()) == j
                            && view.pdf(F::Vec2::new(x, y)) > F::ZERO;
                        if !resolved {
                            return Err(InversionError::UnrepresentableBin {
                                index: slice * cell_count + j * (columns - 1) + i,
                            });
                        }
                    }
                }
            }
        }
        Ok(table)
    }

    /// The density at the parameters `θ`, as a [`Sampler`] over the rectangle; `θ` is clamped
    /// into each axis's tabulated range (NaN to its lower end).
    pub fn at(&self, parameters: [F; P]) -> BilinearSlice<'_, F, P> {
        let mut blend = Blend::single(0);
        for (axis, &theta) in parameters.iter().enumerate() {
            let axis_values = &self.parameters[axis];
            let theta = theta.into_f64();
            let last = axis_values.len() - 1;
            let (index, t) = if last == 0 || !(theta > axis_values[0]) {
                (0, 0.0)
            } else if theta >= axis_values[last] {
                (last - 1, 1.0)
            } else {
                let index = axis_values[1..last].partition_point(|&v| v <= theta);
                let (a, b) = (axis_values[index], axis_values[index + 1]);
                (index, clamp((theta - a) / (b - a), 0.0, 1.0))
            };
            blend = blend.split(index * self.strides[axis], self.strides[axis], t);
        }
        BilinearSlice { table: self, blend }
    }

    /// The number of node columns (along the first coordinate).
    #[inline]
    pub fn columns(&self) -> usize {
        self.grid_x.n + 1
    }

    /// The number of node rows (along the second coordinate).
    #[inline]
    pub fn rows(&self) -> usize {
        self.grid_y.n + 1
    }

    /// The number of tabulated slices, the product of the parameter axes' lengths.
    #[inline]
    pub fn slice_count(&self) -> usize {
        self.marginal.len() / (self.grid_y.n + 1)
    }

    /// The rectangle, as `(min, max)` corners.
    #[inline]
    pub fn domain(&self) -> ([F; 2], [F; 2]) {
        (self.min, self.max)
    }
}

impl Blend {
    /// Slice `slice` alone.
    fn single(slice: usize) -> Self {
        let mut blend = Self {
            slices: [0; 1 << MAX_PARAMETERS],
            weights: [0.0; 1 << MAX_PARAMETERS],
            count: 1,
        };
        blend.slices[0] = slice;
        blend.weights[0] = 1.0;
        blend
    }

    /// Each slice `s` becomes `s + offset` with weight `1 − t` and `s + offset + stride` with
    /// weight `t`; zero weights are dropped (so a clamped end never indexes past the table).
    fn split(self, offset: usize, stride: usize, t: f64) -> Self {
        let mut next = Self {
            slices: [0; 1 << MAX_PARAMETERS],
            weights: [0.0; 1 << MAX_PARAMETERS],
            count: 0,
        };
        for k in 0..self.count {
            for (shift, weight) in [(0, 1.0 - t), (stride, t)] {
                let weight = self.weights[k] * weight;
                if weight > 0.0 {
                    next.slices[next.count] = self.slices[k] + offset + shift;
                    next.weights[next.count] = weight;
                    next.count += 1;
                }
            }
        }
        next
    }
}

/// The density of a [`ConditionalBilinear2D`] at one parameter vector: the blend of its
/// surrounding slices, a [`Sampler`] over the rectangle (area measure). Made by
/// [`ConditionalBilinear2D::at`].
#[derive(Clone, Copy, Debug)]
pub struct BilinearSlice<'a, F: Float, const P: usize> {
    table: &'a ConditionalBilinear2D<F, P>,
    blend: Blend,
}

impl<F: Float, const P: usize> BilinearSlice<'_, F, P> {
    /// `Σ_c λ_c·data[c·stride + index]`.
    #[inline]
    fn blended(&self, data: &[f64], stride: usize, index: usize) -> f64 {
        let mut sum = 0.0;
        for k in 0..self.blend.count {
            sum += self.blend.weights[k] * data[self.blend.slices[k] * stride + index];
        }
        sum
    }

    #[inline]
    fn marginal_node(&self, j: usize) -> f64 {
        self.blended(&self.table.marginal, self.table.grid_y.n + 1, j)
    }
}

impl<F: Float, const P: usize> NodeGrid for BilinearSlice<'_, F, P> {
    #[inline]
    fn grid_x(&self) -> &Grid {
        &self.table.grid_x
    }
    #[inline]
    fn grid_y(&self) -> &Grid {
        &self.table.grid_y
    }
    #[inline]
    fn density_node(&self, i: usize, j: usize) -> f64 {
        self.shape_node(i, j) * self.table.area_scale
    }
    #[inline]
    fn shape_node(&self, i: usize, j: usize) -> f64 {
        let columns = self.table.grid_x.n + 1;
        let len = columns * (self.table.grid_y.n + 1);
        self.blended(&self.table.shape, len, j * columns + i)
    }
    #[inline]
    fn prefix_node(&self, i: usize, j: usize) -> f64 {
        let columns = self.table.grid_x.n + 1;
        let len = columns * (self.table.grid_y.n + 1);
        self.blended(&self.table.prefix, len, j * columns + i)
    }

    fn marginal_find(&self, u: f64) -> (usize, f64) {
        let n = self.table.grid_y.n;
        let total = self.marginal_node(n);
        let target = u * total;
        // The last row node j < n with M(j) ≤ target, skipping zero-mass segments.
        let (mut lo, mut hi) = (1usize, n);
        while lo < hi {
            let mid = lo + (hi - lo) / 2;
            if self.marginal_node(mid) <= target {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        let j = lo - 1;
        let (start, end) = (
            self.marginal_node(j) / total,
            self.marginal_node(j + 1) / total,
        );
        let r = if end > start {
            below_one(clamp((u - start) / (end - start), 0.0, 1.0))
        } else {
            0.0
        };
        (j, r)
    }

    #[inline]
    fn marginal_at(&self, j: usize) -> (f64, f64) {
        let total = self.marginal_node(self.table.grid_y.n);
        let (start, end) = (
            self.marginal_node(j) / total,
            self.marginal_node(j + 1) / total,
        );
        (start, end - start)
    }
}

impl<F: Float, const P: usize> Sampler<F> for BilinearSlice<'_, F, P> {
    type Uniform = [F; 2];
    type Point = F::Vec2;

    #[inline]
    fn sample(&self, u: [F; 2]) -> F::Vec2 {
        mc_core::debug_assert_canonical!(u);
        self.sample_point(u)
    }

    /// The blended density with respect to area on the rectangle; 0 outside (and for NaN).
    #[inline]
    fn pdf(&self, p: F::Vec2) -> F {
        self.pdf_point(p)
    }

    /// `[P(x | y, θ), P(y | θ)]`, with the point clamped into the rectangle first.
    #[inline]
    fn invert(&self, p: F::Vec2) -> [F; 2] {
        self.invert_point(p)
    }
}

mc_core::sampler_methods! {
    impl['a, F: Float, const P: usize] Sampler<F> for BilinearSlice<'a, F, P> {
        uniform: [F; 2],
        point: F::Vec2,
        measure: "area",
    }
}
