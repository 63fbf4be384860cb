//! [`PiecewiseBilinear2D`], and the sampling path it shares with the slices of
//! [`super::ConditionalBilinear2D`] ([`NodeGrid`]).

use alloc::vec::Vec;

use mc_core::{Float, Sampler, Vector2};

use super::{conditional_weights, invert_segment, lerp, to_uniform};
use crate::InversionError;
use crate::math::{below_one, bisect, clamp, linear_cdf};
use crate::table::{Cdf, Grid, validate};

/// A density bilinear in each cell of a grid of `columns × rows` nodes spread evenly over the
/// rectangle `[min₀, max₀] × [min₁, max₁]`, proportional to the row-major node values: a
/// measured BRDF slice, an interpolated environment map. Mitsuba 3's `Marginal2D<0>` and
/// pbrt-v4's `PiecewiseLinear2D` without conditional parameters.
///
/// With node values `v_{ij}` (column `i` along the first coordinate, row `j` along the second,
/// index `j·columns + i`), cell sizes `h₀ × h₁`, integral `I = h₀h₁·Σ_cells (sum of its four
/// corners)/4`, and `(s, t)` the position inside cell `(i, j)`:
/// - pdf `p(x, y) = [(1 − t)((1 − s)v_{ij} + s·v_{i+1,j}) + t((1 − s)v_{i,j+1} + s·v_{i+1,j+1})]/I`
///   (area measure), 0 outside the rectangle;
/// - sample `[u₀, u₁]`: `y` from the marginal `m(y) = ∫p dx`, which is linear between node
///   rows with node values `h₀·Σᵢ(v_{ij} + v_{i+1,j})/2` (row segments found through a guide
///   table, the exact root as in [`crate::PiecewiseLinear1D`]); then `x` from the conditional at that
///   `y`, piecewise linear with node values `(1 − t)v_{ij} + t·v_{i,j+1}`, whose CDF is the
///   same interpolation of the two rows' prefix sums (binary search, then the exact root).
///   Everything is accumulated and computed in f64, then rounded to `F`; a zero segment is
///   never chosen, and a sample rounded onto a zero of the density is moved off it;
/// - invert `(x, y) → [P(x | y), P(y)]`, the two CDFs evaluated forwards.
///
/// ```
/// use mc_core::{Float, Sampler, Vector2};
/// use mc_inversion::PiecewiseBilinear2D;
/// // 3 × 2 nodes over [0, 2] × [0, 1]: zero on the left column, 1 elsewhere.
/// let table = PiecewiseBilinear2D::<f64>::new(
///     &[0.0, 1.0, 1.0, 0.0, 1.0, 1.0], 3, 2, [0.0, 0.0], [2.0, 1.0])?;
/// assert_eq!(table.integral(), 1.5);
/// let p = table.sample([0.5, 0.25]);
/// assert!(p.x() > 0.0 && p.x() <= 2.0 && p.y() >= 0.0 && p.y() <= 1.0);
/// assert!((table.pdf(p) - 1.0 / 1.5).abs() <= 1e-15); // the flat part
/// assert_eq!(table.pdf(Vector2::new(0.0, 0.5)), 0.0);
/// let u = table.invert(p);
/// assert!((u[0] - 0.5).abs() <= 1e-15 && (u[1] - 0.25).abs() <= 1e-15);
/// # Ok::<(), mc_inversion::InversionError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct PiecewiseBilinear2D<F: Float> {
    /// Over the `rows − 1` row segments.
    marginal: Cdf,
    /// `columns − 1` segments along the first coordinate.
    grid_x: Grid,
    /// `rows − 1` segments along the second coordinate.
    grid_y: Grid,
    /// Node densities `v/I`, row-major.
    nodes: Vec<f64>,
    /// Node values divided by the largest, `v/max v ≤ 1`: the conditionals' shape, which
    /// the scaled weights of [`conditional_weights`] cannot overflow.
    shape: Vec<f64>,
    /// For each node row, the prefix sums `Σ_{k<i}(s_k + s_{k+1})/2` of its `shape` values
    /// over unit-width segments, `i = 0..columns`: row-major like `nodes`.
    prefix: Vec<f64>,
    integral: f64,
    min: [F; 2],
    max: [F; 2],
}

/// A horizontal line `y = const` through the table: the node row below it and the fraction of
/// the way to the next.
#[derive(Clone, Copy)]
pub(super) struct Line {
    row: usize,
    t: f64,
    /// [`conditional_weights`] of `t`.
    weights: (f64, f64),
}

impl<F: Float> PiecewiseBilinear2D<F> {
    /// The density through the row-major node `values` (`columns ≥ 2` nodes along the first
    /// coordinate, `rows ≥ 2` along the second) spread evenly over
    /// `[min[0], max[0]] × [min[1], max[1]]`, corners included.
    ///
    /// # Errors
    /// [`InversionError::EmptyTable`] (a zero dimension), [`InversionError::TooFewEntries`]
    /// (a dimension of 1), [`InversionError::SizeOverflow`], [`InversionError::LengthMismatch`],
    /// [`InversionError::InvalidEntry`] (row-major index), [`InversionError::AllZero`],
    /// [`InversionError::SumOverflow`], [`InversionError::InvalidDomain`] (either axis, or a
    /// density that overflows `F`), [`InversionError::IntegralNotRepresentable`] and
    /// [`InversionError::UnrepresentableBin`] (row-major index of a cell of positive mass whose
    /// centre `F` cannot resolve or whose density there rounds to 0 in `F`).
    pub fn new(
        values: &[F],
        columns: usize,
        rows: usize,
        min: [F; 2],
        max: [F; 2],
    ) -> Result<Self, InversionError> {
        if columns == 0 || rows == 0 {
            return Err(InversionError::EmptyTable);
        }
        let expected = columns
            .checked_mul(rows)
            .ok_or(InversionError::SizeOverflow {
                requested: columns as u128 * rows as u128,
                limit: usize::MAX,
            })?;
        if values.len() != expected {
            return Err(InversionError::LengthMismatch {
                expected,
                found: values.len(),
            });
        }
        let (widened, _) = validate(values)?;
        if columns < 2 || rows < 2 {
            return Err(InversionError::TooFewEntries {
                minimum: 2,
                found: columns.min(rows),
            });
        }
        let grid_x = Grid::new(min[0], max[0], columns - 1)?;
        let grid_y = Grid::new(min[1], max[1], rows - 1)?;
        // The integral over unit cells, Σ_j (R_j + R_{j+1})/2 with R_j = Σ_i (v_ij + v_i+1,j)/2.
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
                entries: widened.len() as u64,
            });
        }
        let integral =
            crate::error::checked_integral(unit_integral * grid_x.bin_width * grid_y.bin_width)?;
        let normalization = grid_x.scale * grid_y.scale / unit_integral;
        let largest = widened.iter().fold(0.0f64, |m, &v| m.max(v));
        if !F::from_f64(largest * normalization).is_finite() {
            let (axis_min, axis_max) = if grid_x.scale > grid_y.scale {
                (grid_x.min, grid_x.max)
            } else {
                (grid_y.min, grid_y.max)
            };
            return Err(InversionError::InvalidDomain {
                min: axis_min,
                max: axis_max,
            });
        }
        let nodes: Vec<f64> = widened.iter().map(|v| v * normalization).collect();
        let shape: Vec<f64> = widened.iter().map(|v| v / largest).collect();
        let mut prefix = Vec::with_capacity(expected);
        for row in shape.chunks_exact(columns) {
            let mut running = 0.0f64;
            prefix.push(0.0);
            for w in row.windows(2) {
                running += 0.5 * w[0] + 0.5 * w[1];
                prefix.push(running);
            }
        }
        let segment_masses: Vec<f64> = (0..rows - 1)
            .map(|j| {
                let (a, b) = (
                    prefix[j * columns + columns - 1],
                    prefix[(j + 1) * columns + columns - 1],
                );
                0.5 * a + 0.5 * b
            })
            .collect();
        let marginal = Cdf::new(&segment_masses)?;
        let table = Self {
            marginal,
            grid_x,
            grid_y,
            nodes,
            shape,
            prefix,
            integral,
            min,
            max,
        };
        for j in 0..rows - 1 {
            for i in 0..columns - 1 {
                let corners = [
                    widened[j * columns + i],
                    widened[j * columns + i + 1],
                    widened[(j + 1) * columns + i],
                    widened[(j + 1) * columns + i + 1],
                ];
                if table.marginal.mass(j) > 0.0 && corners.iter().any(|&v| v > 0.0) {
                    let x = F::from_f64(grid_x.point(i, 0.5));
                    let y = F::from_f64(grid_y.point(j, 0.5));
                    let resolved = grid_x.bin_of(x.into_f64()) == i
                        && grid_y.bin_of(y.into_f64()) == j
                        && table.pdf(F::Vec2::new(x, y)) > F::ZERO;
                    if !resolved {
                        return Err(InversionError::UnrepresentableBin {
                            index: j * (columns - 1) + i,
                        });
                    }
                }
            }
        }
        Ok(table)
    }

    /// `∫∫ f` of the bilinear interpolant of the unnormalized nodes, `h₀h₁·Σ_cells (corner
    /// sum)/4`, in f64.
    #[inline]
    pub fn integral(&self) -> f64 {
        self.integral
    }

    /// The number of node columns (along the first coordinate), one more than the cells.
    #[inline]
    pub fn columns(&self) -> usize {
        self.grid_x.n + 1
    }

    /// The number of node rows (along the second coordinate), one more than the cells.
    #[inline]
    pub fn rows(&self) -> usize {
        self.grid_y.n + 1
    }

    /// The rectangle, as `(min, max)` corners.
    #[inline]
    pub fn domain(&self) -> ([F; 2], [F; 2]) {
        (self.min, self.max)
    }
}

impl<F: Float> NodeGrid for PiecewiseBilinear2D<F> {
    #[inline]
    fn grid_x(&self) -> &Grid {
        &self.grid_x
    }
    #[inline]
    fn grid_y(&self) -> &Grid {
        &self.grid_y
    }
    #[inline]
    fn density_node(&self, i: usize, j: usize) -> f64 {
        self.nodes[j * (self.grid_x.n + 1) + i]
    }
    #[inline]
    fn shape_node(&self, i: usize, j: usize) -> f64 {
        self.shape[j * (self.grid_x.n + 1) + i]
    }
    #[inline]
    fn prefix_node(&self, i: usize, j: usize) -> f64 {
        self.prefix[j * (self.grid_x.n + 1) + i]
    }
    #[inline]
    fn marginal_find(&self, u: f64) -> (usize, f64) {
        self.marginal.find(u)
    }
    #[inline]
    fn marginal_at(&self, j: usize) -> (f64, f64) {
        (self.marginal.at(j), self.marginal.mass(j))
    }
}

impl<F: Float> Sampler<F> for PiecewiseBilinear2D<F> {
    type Uniform = [F; 2];
    type Point = F::Vec2;

    #[inline]
    fn sample(&self, u: [F; 2]) -> F::Vec2 {
        mc_core::debug_assert_canonical!(u);
        self.sample_point(u)
    }

    /// The density with respect to area on the rectangle; 0 outside (and for NaN).
    #[inline]
    fn pdf(&self, p: F::Vec2) -> F {
        self.pdf_point(p)
    }

    /// `[P(x | y), P(y)]`, with the point clamped into the rectangle first. On a line
    /// `y = const` where the density is zero throughout, `P(x | y)` is taken as the fraction
    /// of the way across.
    #[inline]
    fn invert(&self, p: F::Vec2) -> [F; 2] {
        self.invert_point(p)
    }
}

mc_core::sampler_methods! {
    impl[F: Float] Sampler<F> for PiecewiseBilinear2D<F> {
        uniform: [F; 2],
        point: F::Vec2,
        measure: "area",
    }
}

// ---------------------------------------------------------------------------------------------

/// The sampling algorithm shared by [`PiecewiseBilinear2D`] and the slices of
/// [`ConditionalBilinear2D`]: a grid of nodes, their densities, the conditionals' shape (any
/// scale common to the table, small enough that 2⁶⁰⁰ times it is finite) with its prefix sums
/// along each row, and the marginal over row segments.
pub(super) trait NodeGrid {
    /// `columns − 1` segments along the first coordinate.
    fn grid_x(&self) -> &Grid;
    /// `rows − 1` segments along the second coordinate.
    fn grid_y(&self) -> &Grid;
    /// The pdf at node `(i, j)`.
    fn density_node(&self, i: usize, j: usize) -> f64;
    /// The conditional's shape at node `(i, j)`.
    fn shape_node(&self, i: usize, j: usize) -> f64;
    /// `Σ_{k<i} (s_{kj} + s_{k+1,j})/2` of the shape along row `j`.
    fn prefix_node(&self, i: usize, j: usize) -> f64;
    /// The row segment holding the marginal level `u` and the position inside its mass, in
    /// `[0, 1)`; never a segment of zero mass.
    fn marginal_find(&self, u: f64) -> (usize, f64);
    /// The marginal CDF at node row `j` and the mass of row segment `j`.
    fn marginal_at(&self, j: usize) -> (f64, f64);

    #[inline]
    fn line(&self, y: f64) -> Line {
        let grid = self.grid_y();
        let row = grid.bin_of(y);
        let t = grid.fraction(row, y);
        Line {
            row,
            t,
            weights: conditional_weights(t),
        }
    }

    /// The density at node column `i` on `line`.
    #[inline]
    fn node(&self, line: Line, i: usize) -> f64 {
        lerp(
            line.t,
            self.density_node(i, line.row),
            self.density_node(i, line.row + 1),
        )
    }

    /// The conditional density's node `i` on `line`, up to a factor constant along the line.
    #[inline]
    fn shape(&self, line: Line, i: usize) -> f64 {
        let (w0, w1) = line.weights;
        w0 * self.shape_node(i, line.row) + w1 * self.shape_node(i, line.row + 1)
    }

    /// The conditional's CDF on `line` at node `i`, up to the same factor as `shape`.
    #[inline]
    fn prefix(&self, line: Line, i: usize) -> f64 {
        let (w0, w1) = line.weights;
        w0 * self.prefix_node(i, line.row) + w1 * self.prefix_node(i, line.row + 1)
    }

    /// The total of node row `j`: the marginal's node value, up to a constant factor.
    #[inline]
    fn row_total(&self, j: usize) -> f64 {
        self.prefix_node(self.grid_x().n, j)
    }

    #[inline]
    fn density64(&self, x: f64, y: f64) -> f64 {
        let line = self.line(y);
        let grid = self.grid_x();
        let i = grid.bin_of(x);
        lerp(
            grid.fraction(i, x),
            self.node(line, i),
            self.node(line, i + 1),
        )
    }

    #[inline]
    fn inside(&self, x: f64, y: f64) -> bool {
        let (gx, gy) = (self.grid_x(), self.grid_y());
        x >= gx.min && x <= gx.max && y >= gy.min && y <= gy.max
    }

    fn sample_point<F: Float>(&self, u: [F; 2]) -> F::Vec2 {
        let (grid_x, grid_y) = (*self.grid_x(), *self.grid_y());
        // The second coordinate, from the marginal.
        let (j, r) = self.marginal_find(u[1].into_f64());
        let ty = invert_segment(r, self.row_total(j), self.row_total(j + 1));
        let y = F::from_f64(grid_y.point(j, ty));
        let positive_line = |y: F| self.prefix(self.line(y.into_f64()), grid_x.n) > 0.0;
        let y = if positive_line(y) {
            y
        } else {
            bisect(F::from_f64(grid_y.point(j, 0.5)), y, positive_line)
        };
        let y64 = y.into_f64();
        // The first, from the conditional on the line through the rounded y.
        let line = self.line(y64);
        let n = grid_x.n;
        let u0 = u[0].into_f64();
        let total = self.prefix(line, n);
        let target = u0 * total;
        // The last node i < n with prefix(i) ≤ target (prefix(0) = 0).
        let (mut lo, mut hi) = (1usize, n);
        while lo < hi {
            let mid = lo + (hi - lo) / 2;
            if self.prefix(line, mid) <= target {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        let i = lo - 1;
        // The position inside the segment from the normalized CDF, which reaches exactly 1 at
        // the last node, so that a single segment gets `r = u₀` exactly.
        let (start, end) = (
            self.prefix(line, i) / total,
            self.prefix(line, i + 1) / total,
        );
        let r = if end > start {
            below_one(clamp((u0 - start) / (end - start), 0.0, 1.0))
        } else {
            0.0
        };
        let tx = invert_segment(r, self.shape(line, i), self.shape(line, i + 1));
        let x = F::from_f64(grid_x.point(i, tx));
        let positive = |x: F| F::from_f64(self.density64(x.into_f64(), y64)) > F::ZERO;
        let x = if positive(x) {
            x
        } else {
            bisect(F::from_f64(grid_x.point(i, 0.5)), x, positive)
        };
        F::Vec2::new(x, y)
    }

    #[inline]
    fn pdf_point<F: Float>(&self, p: F::Vec2) -> F {
        let (x, y) = (p.x().into_f64(), p.y().into_f64());
        if self.inside(x, y) {
            F::from_f64(self.density64(x, y))
        } else {
            F::ZERO
        }
    }

    fn invert_point<F: Float>(&self, p: F::Vec2) -> [F; 2] {
        let (x, y) = (p.x().into_f64(), p.y().into_f64());
        if x.is_nan() || y.is_nan() {
            return [F::nan(), F::nan()];
        }
        let (grid_x, grid_y) = (self.grid_x(), self.grid_y());
        let x = clamp(x, grid_x.min, grid_x.max);
        let y = clamp(y, grid_y.min, grid_y.max);
        let line = self.line(y);
        let (a, b) = (self.row_total(line.row), self.row_total(line.row + 1));
        let inside_y = if a + b > 0.0 {
            linear_cdf(line.t, a, b)
        } else {
            0.0
        };
        let (at, mass) = self.marginal_at(line.row);
        let u1 = at + mass * inside_y;
        let total = self.prefix(line, grid_x.n);
        let i = grid_x.bin_of(x);
        let tx = grid_x.fraction(i, x);
        let u0 = if total > 0.0 {
            let (start, end) = (
                self.prefix(line, i) / total,
                self.prefix(line, i + 1) / total,
            );
            let (a, b) = (self.shape(line, i), self.shape(line, i + 1));
            let inside_x = if a + b > 0.0 {
                linear_cdf(tx, a, b)
            } else {
                0.0
            };
            start + (end - start) * inside_x
        } else {
            (i as f64 + tx) / grid_x.n as f64
        };
        [to_uniform(u0), to_uniform(u1)]
    }
}
