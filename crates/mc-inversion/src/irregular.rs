//! A density linear between nodes at arbitrary increasing positions:
//! [`IrregularPiecewiseLinear1D`].

use alloc::vec::Vec;

use mc_core::{Float, Sampler};

use crate::math::{below_one, bisect, clamp, invert_linear, linear_cdf};
use crate::table::{Cdf, validate};
use crate::{ContinuousSampler, InversionError};

/// A density linear between `n + 1` nodes at strictly increasing positions
/// `x₀ < x₁ < … < xₙ` (`n ≥ 1` segments), proportional to the node values: Mitsuba 3's
/// `IrregularContinuousDistribution`, a spectrum tabulated at measured wavelengths.
///
/// With node values `vᵢ`, widths `hᵢ = xᵢ₊₁ − xᵢ`, integral `I = Σ hᵢ(vᵢ + vᵢ₊₁)/2` and
/// `t = (x − xᵢ)/hᵢ` inside segment `i`:
/// - pdf `p(x) = ((1 − t)·vᵢ + t·vᵢ₊₁)/I` (length measure), 0 outside `[x₀, xₙ]`;
/// - cdf `P(x) = Cᵢ + (Cᵢ₊₁ − Cᵢ)·t(vᵢ(2 − t) + vᵢ₊₁t)/(vᵢ + vᵢ₊₁)`, the segment masses
///   `hᵢ(vᵢ + vᵢ₊₁)/2` accumulated in f64;
/// - sample: the segment `i` with `Cᵢ ≤ u < Cᵢ₊₁` (guide table, O(1) expected), then the exact
///   root `t` of the segment's quadratic CDF as in [`crate::PiecewiseLinear1D`], and
///   `x = xᵢ + t·hᵢ` (or `xᵢ₊₁ − (1 − t)·hᵢ` in a segment whose right end is nearer zero).
///   A zero segment is never chosen, and a sample that rounds onto a zero node is moved off
///   it, so `pdf(sample(u)) > 0` for every `u`;
/// - invert `u = P(x)`, clamped below 1.
///
/// ```
/// use mc_core::Sampler;
/// use mc_inversion::{ContinuousSampler, IrregularPiecewiseLinear1D};
/// // A triangle on [0, 4] peaking at x = 1: integral 2, so p(1) = 1/2.
/// let triangle = IrregularPiecewiseLinear1D::<f64>::new(&[0.0, 1.0, 4.0], &[0.0, 1.0, 0.0])?;
/// assert_eq!(triangle.integral(), 2.0);
/// assert_eq!(triangle.pdf(1.0), 0.5);
/// assert_eq!(triangle.cdf(1.0), 0.25);
/// assert_eq!(triangle.sample(0.25), 1.0);
/// assert_eq!(triangle.invert(1.0), 0.25);
/// assert!(triangle.pdf(triangle.sample(0.0)) > 0.0);
/// assert_eq!(triangle.support(), (0.0, 4.0));
/// # Ok::<(), mc_inversion::InversionError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct IrregularPiecewiseLinear1D<F: Float> {
    cdf: Cdf,
    /// The node positions, widened to f64 (exactly).
    positions: Vec<f64>,
    /// The node values divided by the integral: the pdf at the nodes.
    nodes: Vec<f64>,
    integral: f64,
    min: F,
    max: F,
}

impl<F: Float> IrregularPiecewiseLinear1D<F> {
    /// The density through the `values` at the strictly increasing `positions` (at least two
    /// nodes, one value per position).
    ///
    /// # Errors
    /// [`InversionError::NodeCountMismatch`] (the slices differ in length),
    /// [`InversionError::EmptyTable`], [`InversionError::TooFewEntries`] (one node),
    /// [`InversionError::InvalidPosition`] (a NaN or infinite position),
    /// [`InversionError::PositionsNotIncreasing`], [`InversionError::InvalidDomain`] (the span
    /// `xₙ − x₀` overflows, or a density overflows `F`), [`InversionError::InvalidEntry`],
    /// [`InversionError::AllZero`], [`InversionError::SumOverflow`],
    /// [`InversionError::IntegralNotRepresentable`], [`InversionError::SizeOverflow`] and
    /// [`InversionError::UnrepresentableBin`] (a segment with positive values whose mass
    /// underflows f64, or whose larger node density rounds to 0 in `F`).
    pub fn new(positions: &[F], values: &[F]) -> Result<Self, InversionError> {
        if positions.len() != values.len() {
            return Err(InversionError::NodeCountMismatch {
                positions: positions.len(),
                values: values.len(),
            });
        }
        if positions.is_empty() {
            return Err(InversionError::EmptyTable);
        }
        if positions.len() < 2 {
            return Err(InversionError::TooFewEntries {
                minimum: 2,
                found: positions.len(),
            });
        }
        let mut widened_positions = Vec::with_capacity(positions.len());
        for (index, position) in positions.iter().enumerate() {
            let value = position.into_f64();
            if !value.is_finite() {
                return Err(InversionError::InvalidPosition { index, value });
            }
            if let Some(&previous) = widened_positions.last()
                && !(value > previous)
            {
                return Err(InversionError::PositionsNotIncreasing {
                    index,
                    previous,
                    value,
                });
            }
            // -0.0 becomes +0.0.
            widened_positions.push(value + 0.0);
        }
        let (values64, _) = validate(values)?;
        let n = values64.len() - 1;
        let (first, last) = (widened_positions[0], widened_positions[n]);
        let span = last - first;
        if !span.is_finite() {
            return Err(InversionError::InvalidDomain {
                min: first,
                max: last,
            });
        }
        // Masses relative to the largest value and the span (each factor ≤ 1), so that neither
        // overflow nor, for ordinary tables, underflow can happen.
        let largest = values64.iter().fold(0.0f64, |m, &v| m.max(v));
        let masses: Vec<f64> = (0..n)
            .map(|i| {
                let width = (widened_positions[i + 1] - widened_positions[i]) / span;
                (0.5 * (values64[i] / largest) + 0.5 * (values64[i + 1] / largest)) * width
            })
            .collect();
        let relative_integral: f64 = masses.iter().sum();
        if relative_integral == 0.0 {
            return Err(InversionError::IntegralNotRepresentable { integral: 0.0 });
        }
        let integral = crate::error::checked_integral(relative_integral * largest * span)?;
        let cdf = Cdf::new(&masses)?;
        let normalization = 1.0 / (relative_integral * span);
        if !F::from_f64(normalization).is_finite() {
            return Err(InversionError::InvalidDomain {
                min: first,
                max: last,
            });
        }
        let nodes: Vec<f64> = values64
            .iter()
            .map(|v| v / largest * normalization)
            .collect();
        for index in 0..n {
            let larger = nodes[index].max(nodes[index + 1]);
            if larger > 0.0 && !(cdf.mass(index) > 0.0 && F::from_f64(larger) > F::ZERO) {
                return Err(InversionError::UnrepresentableBin { index });
            }
        }
        Ok(Self {
            cdf,
            positions: widened_positions,
            nodes,
            integral,
            min: positions[0],
            max: positions[n],
        })
    }

    /// `∫ f = Σ hᵢ(vᵢ + vᵢ₊₁)/2` of the unnormalized nodes, in f64.
    #[inline]
    pub fn integral(&self) -> f64 {
        self.integral
    }

    /// The number of segments, one less than the number of nodes.
    #[inline]
    pub fn segment_count(&self) -> usize {
        self.cdf.len()
    }

    /// The segment holding `x`: the `i` with `xᵢ ≤ x < xᵢ₊₁`, clamped into `0..n` (NaN gives
    /// 0), by binary search.
    #[inline]
    fn segment_of(&self, x: f64) -> usize {
        let n = self.cdf.len();
        self.positions[1..n].partition_point(|&p| p <= x)
    }

    /// Whether segment `i` is measured from its right end (the end nearer zero).
    #[inline]
    fn measured_from_right(&self, i: usize) -> bool {
        self.positions[i + 1].abs() < self.positions[i].abs()
    }

    /// The point at fraction `t ∈ [0, 1]` of segment `i`, inside the segment.
    #[inline]
    fn point(&self, i: usize, t: f64) -> f64 {
        let (left, right) = (self.positions[i], self.positions[i + 1]);
        let x = if self.measured_from_right(i) {
            right - (1.0 - t) * (right - left)
        } else {
            left + t * (right - left)
        };
        clamp(x, left, right)
    }

    /// The fraction of segment `i` at which `x` lies, clamped into `[0, 1]`.
    #[inline]
    fn fraction(&self, i: usize, x: f64) -> f64 {
        let (left, right) = (self.positions[i], self.positions[i + 1]);
        let t = if self.measured_from_right(i) {
            1.0 - (right - x) / (right - left)
        } else {
            (x - left) / (right - left)
        };
        clamp(t, 0.0, 1.0)
    }

    fn density64(&self, x: f64) -> f64 {
        let i = self.segment_of(x);
        let t = self.fraction(i, x);
        (1.0 - t) * self.nodes[i] + t * self.nodes[i + 1]
    }

    fn cdf64(&self, x: f64) -> f64 {
        let x = clamp(x, self.positions[0], self.positions[self.cdf.len()]);
        let i = self.segment_of(x);
        let t = self.fraction(i, x);
        let (a, b) = (self.nodes[i], self.nodes[i + 1]);
        let inside = if a + b > 0.0 {
            linear_cdf(t, a, b)
        } else {
            0.0
        };
        clamp(self.cdf.at(i) + self.cdf.mass(i) * inside, 0.0, 1.0)
    }

    /// Rounds to `F` and, if that lands on a zero of the density, moves to the nearest value
    /// of positive density towards the segment's larger node (a node is exact in `F`).
    #[inline]
    fn settle(&self, x64: f64, segment: usize) -> F {
        let x = F::from_f64(x64);
        if self.pdf(x) > F::ZERO {
            return x;
        }
        let larger = if self.nodes[segment + 1] > self.nodes[segment] {
            segment + 1
        } else {
            segment
        };
        bisect(F::from_f64(self.positions[larger]), x, |y| {
            self.pdf(y) > F::ZERO
        })
    }
}

impl<F: Float> Sampler<F> for IrregularPiecewiseLinear1D<F> {
    type Uniform = F;
    type Point = F;

    #[inline]
    fn sample(&self, u: F) -> F {
        mc_core::debug_assert_canonical!(u);
        let (i, r) = self.cdf.find(u.into_f64());
        let t = invert_linear(r, self.nodes[i], self.nodes[i + 1]);
        self.settle(self.point(i, t), i)
    }

    /// The density with respect to length; 0 outside `[x₀, xₙ]` (and for NaN).
    #[inline]
    fn pdf(&self, x: F) -> F {
        let x = x.into_f64();
        if x >= self.positions[0] && x <= self.positions[self.cdf.len()] {
            F::from_f64(self.density64(x))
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
}

mc_core::sampler_methods! {
    impl[F: Float] Sampler<F> for IrregularPiecewiseLinear1D<F> {
        uniform: F,
        point: F,
        measure: "length",
        continuous: crate::ContinuousSampler<F>,
    }
}

impl<F: Float> ContinuousSampler<F> for IrregularPiecewiseLinear1D<F> {
    #[inline]
    fn cdf(&self, x: F) -> F {
        let x = x.into_f64();
        if x.is_nan() {
            return F::nan();
        }
        F::from_f64(self.cdf64(x))
    }

    /// `(x₀, xₙ)`, the first and last positions.
    #[inline]
    fn support(&self) -> (F, F) {
        (self.min, self.max)
    }
}
