//! A density linear between tabulated nodes: [`PiecewiseLinear1D`].

use alloc::vec::Vec;

use mc_core::{Float, Sampler};

use crate::math::{below_one, clamp, invert_linear, linear_cdf};
use crate::table::{Cdf, Grid, bisect, validate};
use crate::{ContinuousSampler, InversionError};

/// A density linear between `n + 1` equally spaced nodes on `[min, max]` (`n ≥ 1` segments),
/// proportional to the node values.
///
/// With node values `vᵢ`, spacing `h = (max − min)/n`, integral `I = h·Σ(vᵢ + vᵢ₊₁)/2` and
/// `t = (x − xᵢ)/h` inside segment `i`:
/// - pdf `p(x) = ((1 − t)·vᵢ + t·vᵢ₊₁)/I` (length measure), 0 outside `[min, max]`;
/// - cdf `P(x) = Cᵢ + (Cᵢ₊₁ − Cᵢ)·t(vᵢ(2 − t) + vᵢ₊₁t)/(vᵢ + vᵢ₊₁)`, segment masses
///   accumulated in f64;
/// - sample: the segment `i` with `Cᵢ ≤ u < Cᵢ₊₁` (guide table), `r = (u − Cᵢ)/(Cᵢ₊₁ − Cᵢ)`,
///   then the exact root of the segment's quadratic CDF in the cancellation-free form
///   `t = r(vᵢ + vᵢ₊₁)/(vᵢ + √((1 − r)vᵢ² + r·vᵢ₊₁²))`. A segment with equal ends gives
///   `t = r` with no 0/0, and a zero segment is never returned; a sample that rounds onto a
///   zero node is moved off it, so the reported pdf is never 0;
/// - invert `u = P(x)`, clamped below 1.
///
/// ```
/// use mc_core::Sampler;
/// use mc_inversion::{ContinuousSampler, PiecewiseLinear1D};
/// // A hat on [0, 2]: 0 at the ends, 1 in the middle; integral 1.
/// let hat = PiecewiseLinear1D::<f64>::new(&[0.0, 1.0, 0.0], 0.0, 2.0)?;
/// assert_eq!(hat.integral(), 1.0);
/// assert_eq!(hat.sample(0.5), 1.0);
/// assert_eq!(hat.pdf(0.5), 0.5);
/// assert!((hat.cdf(0.5) - 0.125).abs() <= 1e-15);
/// assert!(hat.pdf(hat.sample(0.0)) > 0.0);
/// # Ok::<(), mc_inversion::InversionError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct PiecewiseLinear1D<F: Float> {
    cdf: Cdf,
    grid: Grid,
    /// Node values, divided by the sum of the segment means.
    nodes: Vec<f64>,
    integral: f64,
    min: F,
    max: F,
}

impl<F: Float> PiecewiseLinear1D<F> {
    /// The density through `values` (`≥ 2` nodes) equally spaced over `[min, max]`.
    ///
    /// # Errors
    /// [`InversionError::EmptyTable`], [`InversionError::TooFewEntries`] (one node),
    /// [`InversionError::InvalidEntry`], [`InversionError::AllZero`],
    /// [`InversionError::SumOverflow`], [`InversionError::SizeOverflow`],
    /// [`InversionError::InvalidDomain`] and [`InversionError::UnrepresentableBin`] (a segment
    /// of positive mass with no value of `F` of positive density inside).
    pub fn new(values: &[F], min: F, max: F) -> Result<Self, InversionError> {
        let (widened, _) = validate(values)?;
        if widened.len() < 2 {
            return Err(InversionError::TooFewEntries {
                minimum: 2,
                found: widened.len(),
            });
        }
        let n = widened.len() - 1;
        let grid = Grid::new(min, max, n)?;
        let masses: Vec<f64> = widened
            .windows(2)
            .map(|w| 0.5 * w[0] + 0.5 * w[1])
            .collect();
        let sum: f64 = masses.iter().sum();
        if sum.is_infinite() {
            return Err(InversionError::SumOverflow {
                entries: widened.len() as u64,
            });
        }
        let cdf = Cdf::new(&masses)?;
        let integral = crate::error::checked_integral(sum * grid.bin_width)?;
        let normalization = grid.scale / sum;
        if !F::from_f64(widened.iter().fold(0.0f64, |m, &v| m.max(v)) * normalization).is_finite() {
            return Err(InversionError::InvalidDomain {
                min: grid.min,
                max: grid.max,
            });
        }
        let sampler = Self {
            cdf,
            grid,
            nodes: widened.iter().map(|v| v * normalization).collect(),
            integral,
            min,
            max,
        };
        for index in 0..n {
            if sampler.cdf.mass(index) > 0.0 {
                let x = F::from_f64(grid.point(index, 0.5));
                if !(sampler.pdf(x) > F::ZERO && grid.bin_of(x.into_f64()) == index) {
                    return Err(InversionError::UnrepresentableBin { index });
                }
            }
        }
        Ok(sampler)
    }

    /// `∫ f = h·Σ(vᵢ + vᵢ₊₁)/2` of the unnormalized table, in f64.
    #[inline]
    pub fn integral(&self) -> f64 {
        self.integral
    }

    /// The number of segments, one less than the number of nodes.
    #[inline]
    pub fn segment_count(&self) -> usize {
        self.cdf.len()
    }

    /// Rounds to `F` and, if that lands on a zero of the density, moves to the nearest
    /// value of positive density towards the middle of `segment` (monotone: a clamp).
    #[inline]
    fn settle(&self, x64: f64, segment: usize) -> F {
        let x = F::from_f64(x64);
        if self.pdf(x) > F::ZERO {
            return x;
        }
        let anchor = F::from_f64(self.grid.point(segment, 0.5));
        bisect(anchor, x, |y| self.pdf(y) > F::ZERO)
    }

    fn density64(&self, x: f64) -> f64 {
        let i = self.grid.bin_of(x);
        let t = self.grid.fraction(i, x);
        (1.0 - t) * self.nodes[i] + t * self.nodes[i + 1]
    }

    fn cdf64(&self, x: f64) -> f64 {
        let x = clamp(x, self.grid.min, self.grid.max);
        let i = self.grid.bin_of(x);
        let t = self.grid.fraction(i, x);
        let (a, b) = (self.nodes[i], self.nodes[i + 1]);
        let inside = if a + b > 0.0 {
            linear_cdf(t, a, b)
        } else {
            0.0
        };
        clamp(self.cdf.at(i) + self.cdf.mass(i) * inside, 0.0, 1.0)
    }
}

impl<F: Float> Sampler<F> for PiecewiseLinear1D<F> {
    type Uniform = F;
    type Point = F;

    #[inline]
    fn sample(&self, u: F) -> F {
        mc_core::debug_assert_canonical!(u);
        let (i, r) = self.cdf.find(u.into_f64());
        let t = invert_linear(r, self.nodes[i], self.nodes[i + 1]);
        self.settle(self.grid.point(i, t), i)
    }

    #[inline]
    fn pdf(&self, x: F) -> F {
        let x = x.into_f64();
        if x >= self.grid.min && x <= self.grid.max {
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
    impl[F: Float] Sampler<F> for PiecewiseLinear1D<F> {
        uniform: F,
        point: F,
        measure: "length",
        continuous: crate::ContinuousSampler<F>,
    }
}

impl<F: Float> ContinuousSampler<F> for PiecewiseLinear1D<F> {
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
