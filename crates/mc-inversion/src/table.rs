//! The shared machinery of the tabulated samplers: validation, an f64 CDF with a guide
//! (cut-point) table, and a uniform grid over a domain that maps values to bins.

use alloc::vec::Vec;

use mc_core::Float;

use crate::InversionError;

/// Widens a table to f64, checking every entry: finite and non-negative.
/// Returns the entries and their sum.
pub(crate) fn validate<F: Float>(values: &[F]) -> Result<(Vec<f64>, f64), InversionError> {
    if values.is_empty() {
        return Err(InversionError::EmptyTable);
    }
    let mut widened = Vec::with_capacity(values.len());
    let mut sum = 0.0f64;
    for (index, value) in values.iter().enumerate() {
        let value = value.into_f64();
        if !(value.is_finite() && value >= 0.0) {
            return Err(InversionError::InvalidEntry { index, value });
        }
        // -0.0 becomes +0.0.
        let value = value + 0.0;
        sum += value;
        widened.push(value);
    }
    if sum.is_infinite() {
        return Err(InversionError::SumOverflow {
            entries: values.len() as u64,
        });
    }
    if sum == 0.0 {
        return Err(InversionError::AllZero {
            entries: values.len(),
        });
    }
    Ok((widened, sum))
}

/// The sum of a table in f64, checking every entry as [`validate`] does (finite,
/// non-negative; the same errors, in the same order) without widening a copy of it.
///
/// The sum is accumulated in eight interleaved partial sums, `Σ_{i ≡ k mod 8} vᵢ` for
/// `k = 0..8`, added together at the end: a fixed order (the same bits on every platform),
/// which lets the loop run at the adder's throughput rather than its latency.
pub(crate) fn validated_sum<F: Float>(values: &[F]) -> Result<f64, InversionError> {
    if values.is_empty() {
        return Err(InversionError::EmptyTable);
    }
    let mut partial = [0.0f64; 8];
    // `x >= 0 && x <= MAX` is false for NaN, ±∞ and negatives; -0.0 passes (and adds as 0).
    let mut valid = true;
    let chunks = values.chunks_exact(8);
    let rest = chunks.remainder();
    for chunk in chunks {
        for (sum, value) in partial.iter_mut().zip(chunk) {
            let value = value.into_f64();
            valid &= (0.0..=f64::MAX).contains(&value);
            *sum += value;
        }
    }
    for (sum, value) in partial.iter_mut().zip(rest) {
        let value = value.into_f64();
        valid &= (0.0..=f64::MAX).contains(&value);
        *sum += value;
    }
    if !valid {
        // The first offending entry, as `validate` reports it.
        return validate(values).map(|(_, sum)| sum);
    }
    let sum = ((partial[0] + partial[1]) + (partial[2] + partial[3]))
        + ((partial[4] + partial[5]) + (partial[6] + partial[7]));
    if sum.is_infinite() {
        return Err(InversionError::SumOverflow {
            entries: values.len() as u64,
        });
    }
    if sum == 0.0 {
        return Err(InversionError::AllZero {
            entries: values.len(),
        });
    }
    Ok(sum)
}

/// A normalized CDF over `n` bins, accumulated in f64: `cdf[0] = 0`, `cdf[n] = 1`,
/// non-decreasing. Bin `i` holds `[cdf[i], cdf[i+1])`; a bin of zero mass holds nothing, so
/// [`Cdf::find`] never returns it.
///
/// Lookup goes through a guide table of `n` cut points (Chen & Asau 1974): `guide[k]` is the
/// bin containing `k/n`, so a lookup starts at most a few bins before its answer (O(1)
/// expected), instead of a binary search's `log₂ n` dependent, cache-missing probes.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Cdf {
    cdf: Vec<f64>,
    guide: Vec<u32>,
}

impl Cdf {
    /// From non-negative finite weights whose sum is finite. A zero sum gives the uniform
    /// CDF (used only for 2D rows that the marginal never selects).
    ///
    /// The normalizing sum is the running sum itself, accumulated in the same order, so the
    /// CDF reaches exactly 1 at the last positive weight and every zero weight after it has
    /// exactly zero mass.
    pub(crate) fn new(weights: &[f64]) -> Result<Self, InversionError> {
        let sum: f64 = weights.iter().fold(0.0, |acc, &w| acc + w);
        let n = weights.len();
        // The guide stores bin indices as u32.
        if n > u32::MAX as usize {
            return Err(InversionError::SizeOverflow {
                requested: n as u128,
                limit: u32::MAX as usize,
            });
        }
        let len = n.checked_add(1).ok_or(InversionError::SizeOverflow {
            requested: n as u128 + 1,
            limit: usize::MAX,
        })?;
        let mut cdf = Vec::with_capacity(len);
        cdf.push(0.0);
        if sum > 0.0 {
            let mut running = 0.0f64;
            for &w in weights {
                running += w;
                cdf.push(running / sum);
            }
        } else {
            for i in 1..=n {
                cdf.push(i as f64 / n as f64);
            }
        }
        // Rounding can leave the last entries a hair off 1.
        for c in cdf.iter_mut() {
            if *c > 1.0 {
                *c = 1.0;
            }
        }
        cdf[n] = 1.0;
        let mut guide = Vec::with_capacity(n);
        let mut bin = 0usize;
        for k in 0..n {
            let level = k as f64 / n as f64;
            while bin + 1 < n && cdf[bin + 1] <= level {
                bin += 1;
            }
            guide.push(bin as u32);
        }
        Ok(Self { cdf, guide })
    }

    /// The number of bins.
    #[inline]
    pub(crate) fn len(&self) -> usize {
        self.guide.len()
    }

    /// `cdf[i]`.
    #[inline]
    pub(crate) fn at(&self, i: usize) -> f64 {
        self.cdf[i]
    }

    /// The probability of bin `i`, `cdf[i+1] − cdf[i]`.
    #[inline]
    pub(crate) fn mass(&self, i: usize) -> f64 {
        self.cdf[i + 1] - self.cdf[i]
    }

    /// The bin `i` with `cdf[i] ≤ u < cdf[i+1]` for `u ∈ [0, 1)`, and the position of `u`
    /// inside it, `(u − cdf[i])/(cdf[i+1] − cdf[i]) ∈ [0, 1)`. Never a zero-mass bin.
    /// Out-of-range `u` is clamped into `[0, 1 − 2⁻⁵³]` and NaN read as 0, so every `u` gives a
    /// bin of positive mass.
    #[inline]
    pub(crate) fn find(&self, u: f64) -> (usize, f64) {
        // u is clamped into [0, 1 − 2⁻⁵³] (NaN to 0) first, so that a uniform outside [0, 1)
        // (u = 1 is what pbrt-v4's and Mitsuba 3's own tests feed) still lands in a bin of
        // positive mass: [0, 1, 0] at u = 1 used to return the last, empty bin.
        let u = if u >= 0.0 {
            crate::math::below_one(u)
        } else {
            0.0
        };
        let n = self.len();
        let scaled = u * n as f64;
        let k = if scaled >= 0.0 {
            (scaled as usize).min(n - 1)
        } else {
            0
        };
        let mut i = self.guide[k] as usize;
        // `u·n` can round up to the next cut point; step back if it did.
        while i > 0 && self.cdf[i] > u {
            i -= 1;
        }
        while i + 1 < n && self.cdf[i + 1] <= u {
            i += 1;
        }
        let lo = self.cdf[i];
        let width = self.cdf[i + 1] - lo;
        let t = if width > 0.0 { (u - lo) / width } else { 0.0 };
        (i, crate::math::below_one(crate::math::clamp(t, 0.0, 1.0)))
    }

    /// The smallest `i` whose bin could hold `u`, by binary search: kept for comparison with
    /// the guide table in tests.
    #[cfg(test)]
    pub(crate) fn find_binary(&self, u: f64) -> usize {
        let n = self.len();
        self.cdf[1..n].partition_point(|&c| c <= u)
    }
}

/// `n` equal bins over `[min, max]`, mapping values to bin indices in f64.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Grid {
    pub(crate) min: f64,
    pub(crate) max: f64,
    pub(crate) n: usize,
    /// `n / (max − min)`.
    pub(crate) scale: f64,
    /// `(max − min) / n`.
    pub(crate) bin_width: f64,
}

impl Grid {
    pub(crate) fn new<F: Float>(min: F, max: F, n: usize) -> Result<Self, InversionError> {
        let (min, max) = (min.into_f64(), max.into_f64());
        let error = InversionError::InvalidDomain { min, max };
        if !(min.is_finite() && max.is_finite() && min < max) {
            return Err(error);
        }
        let width = max - min;
        let scale = n as f64 / width;
        let bin_width = width / n as f64;
        if !(width.is_finite() && scale.is_finite() && bin_width > 0.0) {
            return Err(error);
        }
        Ok(Self {
            min,
            max,
            n,
            scale,
            bin_width,
        })
    }

    /// The bin of `x`, clamped into `0..n` (NaN gives 0).
    #[inline]
    pub(crate) fn bin_of(&self, x: f64) -> usize {
        let b = (x - self.min) * self.scale;
        if b >= 0.0 {
            (b as usize).min(self.n - 1)
        } else {
            0
        }
    }

    /// The left edge of bin `i ∈ 0..=n`, measured from the nearer end of the domain:
    /// `min + i·h` in the lower half, `max − (n − i)·h` in the upper half. Measuring from
    /// `min` alone would put every edge within `ulp(|min|)` only, many ulps of `x` when
    /// `|x| ≪ |min|` (on `[−67, −1.2]`, points near −5 came out 8 ulps off).
    #[inline]
    pub(crate) fn edge(&self, i: usize) -> f64 {
        if 2 * i <= self.n {
            self.min + i as f64 * self.bin_width
        } else {
            self.max - (self.n - i) as f64 * self.bin_width
        }
    }

    /// Whether bin `i` is measured from its right edge: its centre lies past the middle.
    #[inline]
    fn measured_from_right(&self, i: usize) -> bool {
        2 * i + 1 > self.n
    }

    /// The point at fraction `t ∈ [0, 1]` of bin `i`, clamped into the domain: `edge(i) + t·h`
    /// in the lower half, `edge(i + 1) − (1 − t)·h` in the upper half, so that `t = 0` in the
    /// first bin is `min` and `t = 1` in the last is `max`, exactly.
    #[inline]
    pub(crate) fn point(&self, i: usize, t: f64) -> f64 {
        let x = if self.measured_from_right(i) {
            self.edge(i + 1) - (1.0 - t) * self.bin_width
        } else {
            self.edge(i) + t * self.bin_width
        };
        crate::math::clamp(x, self.min, self.max)
    }

    /// The fraction of bin `i` at which `x` lies, clamped into `[0, 1]`: the inverse of
    /// [`Grid::point`] up to the rounding of `x`.
    #[inline]
    pub(crate) fn fraction(&self, i: usize, x: f64) -> f64 {
        let t = if self.measured_from_right(i) {
            1.0 - (self.edge(i + 1) - x) * self.scale
        } else {
            (x - self.edge(i)) * self.scale
        };
        crate::math::clamp(t, 0.0, 1.0)
    }

    /// `x64` rounded to `F`, then, if rounding (of `x64` or inside `bin_of`) put it in another
    /// bin, clamped to the nearest value of `F` that `bin_of` puts in `bin`: then
    /// `pdf(sample(u))` looks up exactly the bin that was sampled. Monotone in `x64` for a
    /// fixed bin, since it clamps to the bin's representable range.
    #[inline]
    pub(crate) fn settle<F: Float>(&self, x64: f64, bin: usize) -> F {
        let x = F::from_f64(x64);
        if self.bin_of(x.into_f64()) == bin {
            return x;
        }
        let anchor = F::from_f64(self.point(bin, 0.5));
        bisect(anchor, x, |y| self.bin_of(y.into_f64()) == bin)
    }

    /// Whether the value of `F` nearest the centre of bin `bin` lands in it (the anchor
    /// [`Grid::settle`] relies on).
    pub(crate) fn representable<F: Float>(&self, bin: usize) -> bool {
        self.bin_of(F::from_f64(self.point(bin, 0.5)).into_f64()) == bin
    }
}

/// Lives in `math.rs`, so that the samplers that need no `alloc` can use it too.
pub(crate) use crate::math::bisect;

#[cfg(test)]
mod tests {
    use super::*;

    /// A small deterministic generator, for tables with many shapes.
    fn lcg(state: &mut u64) -> f64 {
        *state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (*state >> 11) as f64 / (1u64 << 53) as f64
    }

    #[test]
    fn guide_table_finds_the_same_bin_as_binary_search() {
        let mut state = 1;
        for n in [1usize, 2, 3, 7, 64, 1000] {
            for zeros in [0.0, 0.5, 0.9] {
                let weights: Vec<f64> = (0..n)
                    .map(|_| {
                        if lcg(&mut state) < zeros {
                            0.0
                        } else {
                            lcg(&mut state).powi(4)
                        }
                    })
                    .collect();
                if weights.iter().all(|&w| w == 0.0) {
                    continue;
                }
                let cdf = Cdf::new(&weights).unwrap();
                assert_eq!(cdf.at(n), 1.0);
                let mut us: Vec<f64> = (0..4096).map(|_| lcg(&mut state)).collect();
                us.extend([0.0, 1.0 - f64::EPSILON / 2.0]);
                us.extend((0..=n).map(|i| cdf.at(i)).filter(|&c| c < 1.0));
                for u in us {
                    let (bin, t) = cdf.find(u);
                    assert_eq!(bin, cdf.find_binary(u), "n = {n}, u = {u}");
                    assert!(weights[bin] > 0.0 && cdf.mass(bin) > 0.0);
                    assert!((0.0..1.0).contains(&t));
                }
            }
        }
    }

    #[test]
    fn grid_maps_points_back_to_their_bins() {
        let grid = Grid::new(-3.0f64, 5.0, 7).unwrap();
        for i in 0..7 {
            for t in [0.25, 0.5, 0.75] {
                assert_eq!(grid.bin_of(grid.point(i, t)), i);
            }
            // The ends can round into the neighbours; settle brings them back.
            for t in [0.0, 1.0] {
                let x: f32 = grid.settle(grid.point(i, t), i);
                assert_eq!(grid.bin_of(x as f64), i);
                let x: f64 = grid.settle(grid.point(i, t), i);
                assert_eq!(grid.bin_of(x), i);
            }
        }
        assert_eq!(grid.bin_of(f64::NAN), 0);
        assert_eq!(grid.bin_of(1e300), 6);
        assert_eq!(bisect(0.0f64, 1.0, |x| x <= 0.5), 0.5);
    }
}
