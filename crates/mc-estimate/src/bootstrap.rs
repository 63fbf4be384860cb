//! The bootstrap-t interval over replicate means: the interval for heavy-tailed RQMC.

use alloc::vec::Vec;

use mc_rng::Pcg32Lanes;

use crate::{Accumulator, ConfidenceInterval, EstimateError};

/// The number of bootstrap resamples [`bootstrap_t_interval`] is usually called with: B = 999,
/// so that (B + 1)·0.025 is a whole number and the 95% quantiles are order statistics.
pub const BOOTSTRAP_RESAMPLES: usize = 999;

/// The bootstrap-t interval at `level` over `replicate_means`, from `resamples` resamples.
///
/// With R replicate means Y₁ … Y_R, mean Ȳ and standard error s/√R, resample the Yᵣ with
/// replacement B times and take T*_b = (Ȳ*_b − Ȳ)/(s*_b/√R). The interval is
/// [Ȳ − T*₍B+1−k₎ · s/√R, Ȳ − T*₍k₎ · s/√R] with k = ⌊(B + 1)(1 − level)/2⌋ (Efron and
/// Tibshirani 1993, §12.5): the quantiles of T* replace the Student-t's ±t, so a right-skewed
/// set of replicates gets an interval that reaches further up than down.
///
/// **When to use it.** Owen-scrambled replicates of an integrand unbounded at the edge of the
/// cube are right-skewed: each replicate's mean is dominated by its one point in the extreme
/// cell. The symmetric t-interval then ends below the truth far more often than 2.5% of the
/// time. Coverage over 1000 seeds (Owen-scrambled Sobol, 95% level; the study
/// `heavy_tail_interval_study` in xtask's estimator rows):
///
/// | integrand | 8 × 512, t | 8 × 512, bootstrap-t | 128 × 128, t | 128 × 128, bootstrap-t |
/// |---|---|---|---|---|
/// | x^(−1/4) | 0.846 | 0.892 | 0.938 | 0.943, 1.10× the t's width |
/// | (e^Z − 1)⁺, Z = Φ⁻¹(u) | 0.857 | 0.894 | 0.924 | 0.935, 1.08× |
/// | eˣ (smooth) | 0.941 | 0.947, 1.10× | 0.947 | 0.950, 1.006× |
/// | x^(−1/2) (infinite variance) | 0.737 | 0.825 | 0.860 | 0.905 |
///
/// (Over other seed sets, 128 × 128 gives 0.913–0.938 for the t-interval and 0.933–0.945 for
/// the bootstrap-t on the two finite-variance tails; `cargo xtask validate`'s rows hold the
/// bootstrap-t's in [0.93, 0.97] in f32 and f64.)
///
/// No interval over 8 replicates reaches 0.93 on the heavy tails: 8 draws of a Pareto-like
/// replicate mean do not show its tail, and no method can put in what the data do not hold
/// (for a mean, no nonparametric interval is valid over all finite-variance laws; Bahadur and
/// Savage 1956). With 128 replicates the bootstrap-t interval is calibrated on them, and on a
/// smooth integrand it is within 1% of the t-interval's width (0.6–0.7%). So: when
/// [`crate::ReplicatedEstimate::is_fragile`] says the t-interval cannot be relied on, take 128
/// replicates (fewer points each, if the budget is fixed) and this interval.
///
/// An integrand of infinite variance (x^(−1/2) at the cube's edge) has no calibrated interval
/// at any number of replicates; [`crate::ReplicatedEstimate::has_unstable_variance`] flags
/// it. Change variables instead: importance sampling by the power law p(x) = a·x^(a−1)
/// ([`mc_inversion::PowerLaw`], x = u^(1/a)) with a = 1/2 turns x^(−1/2)·g(x) into 2g(x), whose
/// t-interval over 8 replicates is calibrated (the `rqmc-power-law-singularity` rows).
///
/// The resamples come from one fixed PCG32 stream (four lanes), so the interval is a pure function of its
/// arguments: the same means give the same interval on every platform, and adding a constant
/// to every mean moves the interval by it, up to rounding. Equal means give the interval
/// [Ȳ, Ȳ]; two means give (−∞, +∞), since their resamples have no spread to studentize by.
///
/// Errors: a level outside (0, 1) ([`EstimateError::InvalidConfidenceLevel`]); fewer than 2
/// means ([`EstimateError::TooFewReplicates`]); fewer resamples than the level's tails need
/// ([`EstimateError::TooFewResamples`]); a NaN or infinite mean
/// ([`EstimateError::NonFiniteReplicateMean`]).
///
/// ```
/// use mc_estimate::{bootstrap_t_interval, BOOTSTRAP_RESAMPLES};
/// // Right-skewed replicate means: the interval reaches further above the mean than below.
/// let means = [1.0, 1.1, 0.9, 1.05, 0.95, 1.0, 2.5, 1.02, 0.98, 1.01];
/// let mean = means.iter().sum::<f64>() / 10.0;
/// let interval = bootstrap_t_interval(&means, 0.95, BOOTSTRAP_RESAMPLES).unwrap();
/// assert!(interval.upper - mean > mean - interval.lower);
/// assert!(interval.contains(mean));
/// ```
pub fn bootstrap_t_interval(
    replicate_means: &[f64],
    level: f64,
    resamples: usize,
) -> Result<ConfidenceInterval, EstimateError> {
    if !(level > 0.0 && level < 1.0) {
        return Err(EstimateError::InvalidConfidenceLevel { level });
    }
    let count = replicate_means.len();
    if count < 2 {
        return Err(EstimateError::TooFewReplicates {
            replicates: count,
            minimum: 2,
        });
    }
    if let Some((index, &mean)) = replicate_means
        .iter()
        .enumerate()
        .find(|(_, mean)| !mean.is_finite())
    {
        return Err(EstimateError::NonFiniteReplicateMean { index, mean });
    }
    // k = ⌊(B + 1)(1 − level)/2⌋ resamples in each tail; k ≥ 1 ⇔ B ≥ ⌈2/(1 − level)⌉ − 1. The
    // 10⁻⁹ keeps 1 − 0.95 = 0.0500…04 from costing a whole resample.
    let tail = libm::floor((resamples as f64 + 1.0) * (1.0 - level) / 2.0 + 1e-9);
    if tail < 1.0 {
        let minimum = libm::ceil(2.0 / (1.0 - level) - 1e-9) as usize - 1;
        return Err(EstimateError::TooFewResamples { resamples, minimum });
    }
    let k = tail as usize;

    let r = count as f64;
    // The mean and standard error of the t-interval over the same means.
    let mut moments = Accumulator::new();
    moments.extend_from_slice(replicate_means);
    let mean = moments.mean();
    let standard_error = libm::sqrt(moments.variance_of_mean());
    // Deviations from the mean, so that the resamples' sums do not cancel.
    let deviations: Vec<f64> = replicate_means.iter().map(|y| y - mean).collect();
    if standard_error == 0.0 {
        return Ok(ConfidenceInterval {
            lower: mean,
            upper: mean,
            level,
        });
    }

    let mut rng = Pcg32Lanes::<4>::new(0x6f77_656e_2d62_6f6f, 0x7473_7472_6170_2d74);
    let mut draws = alloc::vec![0u32; count];
    let mut t_star = Vec::with_capacity(resamples);
    for _ in 0..resamples {
        rng.fill_u32(&mut draws);
        // Four partial sums, so that the additions do not wait on each other.
        let (mut sums, mut squares) = ([0.0f64; 4], [0.0f64; 4]);
        let mut chunks = draws.chunks_exact(4);
        for chunk in &mut chunks {
            for lane in 0..4 {
                let d = deviations[resample_index(chunk[lane], count)];
                sums[lane] += d;
                squares[lane] += d * d;
            }
        }
        for &draw in chunks.remainder() {
            let d = deviations[resample_index(draw, count)];
            sums[0] += d;
            squares[0] += d * d;
        }
        let sum = (sums[0] + sums[1]) + (sums[2] + sums[3]);
        let squares = (squares[0] + squares[1]) + (squares[2] + squares[3]);
        let shift = sum / r; // Ȳ* − Ȳ
        let variance = ((squares - sum * shift) / (r - 1.0)).max(0.0);
        let resample_error = libm::sqrt(variance / r);
        t_star.push(if resample_error > 0.0 {
            shift / resample_error
        } else if shift == 0.0 {
            0.0
        } else if shift > 0.0 {
            // One value drawn R times: no spread to studentize by.
            f64::INFINITY
        } else {
            f64::NEG_INFINITY
        });
    }
    t_star.sort_unstable_by(f64::total_cmp);
    Ok(ConfidenceInterval {
        lower: mean - t_star[resamples - k] * standard_error,
        upper: mean - t_star[k - 1] * standard_error,
        level,
    })
}

/// ⌊U·R⌋ for a 32-bit U: index `draw` of R < 2³² replicates, with a bias below R/2³², far under the
/// bootstrap's own Monte Carlo error.
#[inline]
fn resample_index(draw: u32, count: usize) -> usize {
    ((u64::from(draw) * count as u64) >> 32) as usize
}
