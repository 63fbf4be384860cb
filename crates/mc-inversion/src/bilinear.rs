//! Bilinear densities: on the unit square from four corner values ([`Bilinear`]), and
//! tabulated on a grid of nodes over a rectangle ([`PiecewiseBilinear2D`]).
//!
//! Both are sampled the same way: the marginal density of the second coordinate is linear
//! (between node rows), so it is inverted exactly by `math::invert_linear`; given
//! that coordinate, the conditional density of the first is linear again (between node
//! columns), inverted the same way. The inverse map runs the two CDFs forwards.

#[cfg(feature = "alloc")]
use alloc::vec::Vec;

use mc_core::{Float, Sampler, Vector2};

use crate::InversionError;
use crate::math::{below_one, bisect, clamp, invert_linear, linear_cdf};
#[cfg(feature = "alloc")]
use crate::table::{Cdf, Grid, validate};

/// `(1 − t)·a + t·b`.
#[inline(always)]
fn lerp(t: f64, a: f64, b: f64) -> f64 {
    (1.0 - t) * a + t * b
}

/// The weights `(1 − t, t)` of a conditional density interpolated at `t ∈ [0, 1]`, scaled by
/// 2⁶⁰⁰ (exactly) when `t < 2⁻⁵⁰⁰`: only the ratios of the interpolated values matter, and an
/// f64 `t` that small would otherwise make `t·v` subnormal and lose its digits (a sample
/// moved off a zero edge to `t = 5·10⁻³²⁴` must still see the exact shape of the next row).
#[inline]
fn conditional_weights(t: f64) -> (f64, f64) {
    // 2⁻⁵⁰⁰ and 2⁶⁰⁰, exact powers of two.
    if t > 0.0 && t < f64::from_bits(0x20b0_0000_0000_0000) {
        let scale = f64::from_bits(0x6570_0000_0000_0000);
        ((1.0 - t) * scale, t * scale)
    } else {
        (1.0 - t, t)
    }
}

/// The root of a linear segment's CDF, or the segment's middle when the segment has no mass
/// (reached only by out-of-contract input; never NaN).
#[inline]
fn invert_segment(r: f64, a: f64, b: f64) -> f64 {
    if a + b > 0.0 {
        invert_linear(r, a, b)
    } else {
        0.5
    }
}

/// A computed uniform, rounded to `F` and kept in `[0, 1)`; NaN propagates.
#[inline]
fn to_uniform<F: Float>(u: f64) -> F {
    F::from_f64(below_one(clamp(u, 0.0, 1.0))).clamp_below_one()
}

// ---------------------------------------------------------------------------------------------

/// The bilinear density on the unit square `[0, 1]²` through four non-negative corner values
/// `[v₀₀, v₁₀, v₀₁, v₁₁]` (`v_{ab}` at `(x, y) = (a, b)`).
///
/// - pdf `p(x, y) = 4·f(x, y)/(v₀₀ + v₁₀ + v₀₁ + v₁₁)` with
///   `f = (1 − x)(1 − y)v₀₀ + x(1 − y)v₁₀ + (1 − x)y·v₀₁ + xy·v₁₁` (area measure), 0 outside
///   the square;
/// - sample `[u₀, u₁]`: `y` from the linear marginal `∝ (1 − y)(v₀₀ + v₁₀) + y(v₀₁ + v₁₁)` with
///   `u₁`, then `x` from the linear conditional `∝ (1 − x)·a(y) + x·b(y)`,
///   `a(y) = (1 − y)v₀₀ + y·v₀₁`, `b(y) = (1 − y)v₁₀ + y·v₁₁`, with `u₀`, both by the exact
///   cancellation-free root of [`crate::PiecewiseLinear1D`]. Computed in f64 and rounded to
///   `F`; a sample that rounds onto a zero edge or corner of the density is moved off it, so
///   `pdf(sample(u)) > 0` always;
/// - invert `(x, y) → [P(x | y), P(y)]`, the two linear CDFs, exact up to rounding.
///
/// Equal corners give the uniform density exactly: `sample(u) = u` and `pdf = 1`, bit for bit.
/// Unlike pbrt-v4 (whose all-zero corners give pdf 1 and NaN samples), all-zero corners are a
/// typed error.
///
/// ```
/// use mc_core::{Float, Sampler, Vector2};
/// use mc_inversion::Bilinear;
/// // Zero along x = 0, growing to the right: p(x, y) = 2x.
/// let ramp = Bilinear::<f64>::new([0.0, 1.0, 0.0, 1.0])?;
/// let p = ramp.sample([0.25, 0.5]);
/// assert_eq!((p.x(), p.y()), (0.5, 0.5));
/// assert_eq!(ramp.pdf(p), 1.0);
/// assert_eq!(ramp.invert(p), [0.25, 0.5]);
/// assert!(ramp.pdf(ramp.sample([0.0, 0.0])) > 0.0);
/// // Equal corners: the uniform square, exactly.
/// let flat = Bilinear::<f32>::new([2.0; 4])?;
/// let q = flat.sample([0.3, 0.7]);
/// assert_eq!((q.x(), q.y(), flat.pdf(q)), (0.3, 0.7, 1.0));
/// # Ok::<(), mc_inversion::InversionError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bilinear<F: Float> {
    corners: [F; 4],
    /// The normalized density at the corners, `4vᵢ/Σv`, in f64 (their mean is 1).
    density: [f64; 4],
}

impl<F: Float> Bilinear<F> {
    /// The density through `corners = [v₀₀, v₁₀, v₀₁, v₁₁]`, the values at `(0, 0)`, `(1, 0)`,
    /// `(0, 1)` and `(1, 1)`.
    ///
    /// # Errors
    /// [`InversionError::InvalidEntry`] (a negative, NaN or infinite corner, with its index in
    /// `0..4`) and [`InversionError::AllZero`] (every corner zero).
    pub fn new(corners: [F; 4]) -> Result<Self, InversionError> {
        let mut largest = 0.0f64;
        for (index, corner) in corners.iter().enumerate() {
            let value = corner.into_f64();
            if !(value.is_finite() && value >= 0.0) {
                return Err(InversionError::InvalidEntry { index, value });
            }
            largest = largest.max(value);
        }
        if largest == 0.0 {
            return Err(InversionError::AllZero);
        }
        // Scaled by the largest corner first, so the sum (at most 4) cannot overflow.
        let scaled = corners.map(|c| c.into_f64() / largest + 0.0);
        let sum = (scaled[0] + scaled[1]) + (scaled[2] + scaled[3]);
        Ok(Self {
            corners,
            density: scaled.map(|v| 4.0 * v / sum),
        })
    }

    /// The corner values as given, `[v₀₀, v₁₀, v₀₁, v₁₁]`.
    #[inline]
    pub fn corners(&self) -> [F; 4] {
        self.corners
    }

    /// The end values of the (unnormalized) linear marginal of `y`.
    #[inline]
    fn marginal_ends(&self) -> (f64, f64) {
        let [d00, d10, d01, d11] = self.density;
        (d00 + d10, d01 + d11)
    }

    /// The end values (`x = 0` and `x = 1`) of the density along the line at `y`.
    #[inline]
    fn row(&self, y: f64) -> (f64, f64) {
        let [d00, d10, d01, d11] = self.density;
        (lerp(y, d00, d01), lerp(y, d10, d11))
    }

    /// [`Bilinear::row`] up to a constant factor, without underflow: the conditional's shape.
    #[inline]
    fn conditional(&self, y: f64) -> (f64, f64) {
        let [d00, d10, d01, d11] = self.density;
        let (w0, w1) = conditional_weights(y);
        (w0 * d00 + w1 * d01, w0 * d10 + w1 * d11)
    }

    #[inline]
    fn density64(&self, x: f64, y: f64) -> f64 {
        let (a, b) = self.row(y);
        lerp(x, a, b)
    }

    #[inline]
    fn pdf_at(&self, x: F, y: F) -> F {
        F::from_f64(self.density64(x.into_f64(), y.into_f64()))
    }
}

impl<F: Float> Sampler<F> for Bilinear<F> {
    type Uniform = [F; 2];
    type Point = F::Vec2;

    #[inline]
    fn sample(&self, u: [F; 2]) -> F::Vec2 {
        let (a, b) = self.marginal_ends();
        let y = F::from_f64(invert_linear(u[1].into_f64(), a, b));
        // The density along y = const is positive somewhere iff it is at x = ½ (its mean):
        // move y off a zero edge of the density if rounding put it there.
        let y = if self.pdf_at(F::HALF, y) > F::ZERO {
            y
        } else {
            bisect(F::HALF, y, |y| self.pdf_at(F::HALF, y) > F::ZERO)
        };
        let (a, b) = self.conditional(y.into_f64());
        let x = F::from_f64(invert_segment(u[0].into_f64(), a, b));
        let x = if self.pdf_at(x, y) > F::ZERO {
            x
        } else {
            bisect(F::HALF, x, |x| self.pdf_at(x, y) > F::ZERO)
        };
        F::Vec2::new(x, y)
    }

    /// The density with respect to area on `[0, 1]²`; 0 outside (and for NaN).
    #[inline]
    fn pdf(&self, p: F::Vec2) -> F {
        let (x, y) = (p.x().into_f64(), p.y().into_f64());
        if (0.0..=1.0).contains(&x) && (0.0..=1.0).contains(&y) {
            F::from_f64(self.density64(x, y))
        } else {
            F::ZERO
        }
    }

    /// `[P(x | y), P(y)]`, with the point clamped into the square first. Where the density is
    /// zero along the whole line `y = const` (a zero edge), `P(x | y)` is taken as `x`.
    #[inline]
    fn invert(&self, p: F::Vec2) -> [F; 2] {
        let x = clamp(p.x().into_f64(), 0.0, 1.0);
        let y = clamp(p.y().into_f64(), 0.0, 1.0);
        let (a, b) = self.marginal_ends();
        let u1 = linear_cdf(y, a, b);
        let (a, b) = self.conditional(y);
        let u0 = if a + b > 0.0 { linear_cdf(x, a, b) } else { x };
        [to_uniform(u0), to_uniform(u1)]
    }
}

// ---------------------------------------------------------------------------------------------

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
#[cfg(feature = "alloc")]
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
#[cfg(feature = "alloc")]
#[derive(Clone, Copy)]
struct Line {
    row: usize,
    t: f64,
    /// [`conditional_weights`] of `t`.
    weights: (f64, f64),
}

#[cfg(feature = "alloc")]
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
            .ok_or(InversionError::SizeOverflow)?;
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
            return Err(InversionError::SumOverflow);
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

#[cfg(feature = "alloc")]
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

#[cfg(feature = "alloc")]
impl<F: Float> Sampler<F> for PiecewiseBilinear2D<F> {
    type Uniform = [F; 2];
    type Point = F::Vec2;

    #[inline]
    fn sample(&self, u: [F; 2]) -> F::Vec2 {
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

// ---------------------------------------------------------------------------------------------

/// The sampling algorithm shared by [`PiecewiseBilinear2D`] and the slices of
/// [`ConditionalBilinear2D`]: a grid of nodes, their densities, the conditionals' shape (any
/// scale common to the table, small enough that 2⁶⁰⁰ times it is finite) with its prefix sums
/// along each row, and the marginal over row segments.
#[cfg(feature = "alloc")]
trait NodeGrid {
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

// ---------------------------------------------------------------------------------------------

/// The most conditional parameters [`ConditionalBilinear2D`] takes (2³ = 8 slices blended).
#[cfg(feature = "alloc")]
const MAX_PARAMETERS: usize = 3;

/// A family of [`PiecewiseBilinear2D`] densities on one grid of `columns × rows` nodes over a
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
///   slice `c` as in [`PiecewiseBilinear2D`]; it integrates to 1 for every `θ`;
/// - sample: the marginal CDF of `y` and the conditional CDF of `x` are the same blends of the
///   slices' CDFs (the blend of normalized densities is their CDFs' blend), searched by
///   bisection and inverted exactly per segment as in [`PiecewiseBilinear2D`];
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
#[cfg(feature = "alloc")]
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
#[cfg(feature = "alloc")]
#[derive(Clone, Copy, Debug, PartialEq)]
struct Blend {
    slices: [usize; 1 << MAX_PARAMETERS],
    weights: [f64; 1 << MAX_PARAMETERS],
    count: usize,
}

#[cfg(feature = "alloc")]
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
    /// [`PiecewiseBilinear2D`].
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
            slice_count = slice_count
                .checked_mul(axis_values.len())
                .ok_or(InversionError::SizeOverflow)?;
        }
        if columns == 0 || rows == 0 {
            return Err(InversionError::EmptyTable);
        }
        let slice_len = columns
            .checked_mul(rows)
            .ok_or(InversionError::SizeOverflow)?;
        let expected = slice_len
            .checked_mul(slice_count)
            .ok_or(InversionError::SizeOverflow)?;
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
                InversionError::AllZero => InversionError::ZeroSlice { slice },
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
                return Err(InversionError::SumOverflow);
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

#[cfg(feature = "alloc")]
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
#[cfg(feature = "alloc")]
#[derive(Clone, Copy, Debug)]
pub struct BilinearSlice<'a, F: Float, const P: usize> {
    table: &'a ConditionalBilinear2D<F, P>,
    blend: Blend,
}

#[cfg(feature = "alloc")]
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

#[cfg(feature = "alloc")]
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

#[cfg(feature = "alloc")]
impl<F: Float, const P: usize> Sampler<F> for BilinearSlice<'_, F, P> {
    type Uniform = [F; 2];
    type Point = F::Vec2;

    #[inline]
    fn sample(&self, u: [F; 2]) -> F::Vec2 {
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
