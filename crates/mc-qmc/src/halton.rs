//! Radical inverses in any base, plain or scrambled, and the Halton sequence.

use mc_core::Float;

use crate::hash::{hash2, mix64};
use crate::{PointSet, QmcError, unit_from_f64};

/// The number of Halton dimensions: one per prime in the built-in table (the first 1024
/// primes, 2 to 8161).
pub const HALTON_DIMENSIONS: u32 = 1024;

const fn build_primes() -> [u32; HALTON_DIMENSIONS as usize] {
    let mut primes = [0u32; HALTON_DIMENSIONS as usize];
    let mut count = 0;
    let mut candidate = 2u32;
    while count < HALTON_DIMENSIONS as usize {
        let mut is_prime = true;
        let mut k = 0;
        while k < count && primes[k] * primes[k] <= candidate {
            if candidate.is_multiple_of(primes[k]) {
                is_prime = false;
                break;
            }
            k += 1;
        }
        if is_prime {
            primes[count] = candidate;
            count += 1;
        }
        candidate += 1;
    }
    primes
}

static PRIMES: [u32; HALTON_DIMENSIONS as usize] = build_primes();

/// The prime base of Halton dimension `dimension`: 2, 3, 5, 7, …
///
/// ```
/// assert_eq!(mc_qmc::halton_prime(0), Ok(2));
/// assert_eq!(mc_qmc::halton_prime(1023), Ok(8161));
/// assert!(mc_qmc::halton_prime(1024).is_err());
/// ```
#[inline]
pub fn halton_prime(dimension: u32) -> Result<u32, QmcError> {
    PRIMES
        .get(dimension as usize)
        .copied()
        .ok_or(QmcError::DimensionOutOfRange {
            dimension,
            limit: HALTON_DIMENSIONS,
        })
}

/// The digits needed so that `base^digits ≥ 2⁵³`: beyond them a digit changes the value by
/// less than an f64 ulp near 1.
#[inline]
fn precision_digits(base: u64) -> u32 {
    let mut digits = 0;
    let mut power = 1u64;
    while power < (1u64 << 53) {
        power = power.saturating_mul(base);
        digits += 1;
    }
    digits
}

/// Sums `Σ_k p_k · b^{−(k+1)}` for the digits `p_k = permute(k, d_k)` of `index` in base `b`
/// (least significant first), overflow-safe for every `u64` index and base.
///
/// The head is accumulated exactly as an integer `acc / b^k` while `b^k · b` fits in `u64`;
/// the digit loop of the head stops *before* that product would overflow (pbrt-v4 overflowed
/// here, commit 4ac95e65). The remaining digits, worth less than `b · 2⁻⁶⁴` together, are
/// added as an f64 tail. At least `min_digits` digits are produced (scrambles turn the
/// leading zeros of short indices into random digits); unscrambled, the loop ends with the
/// index digits.
#[inline]
fn digit_sum(
    base: u64,
    mut index: u64,
    min_digits: u32,
    mut permute: impl FnMut(u32, u64) -> u64,
) -> f64 {
    let mut accumulated = 0u64;
    let mut power = 1u64;
    let mut position = 0u32;
    let limit = u64::MAX / base;
    while (index != 0 || position < min_digits) && power <= limit {
        let digit = index % base;
        index /= base;
        accumulated = accumulated * base + permute(position, digit);
        power *= base;
        position += 1;
    }
    let mut tail = 0.0f64;
    let mut scale = 1.0 / base as f64;
    let inverse_base = scale;
    while (index != 0 || position < min_digits) && scale > 0.0 {
        let digit = index % base;
        index /= base;
        tail += permute(position, digit) as f64 * scale;
        scale *= inverse_base;
        position += 1;
    }
    (accumulated as f64 + tail) / power as f64
}

fn check_base(base: u32) -> Result<u64, QmcError> {
    if base < 2 {
        Err(QmcError::InvalidBase { base })
    } else {
        Ok(base as u64)
    }
}

/// The radical inverse `φ_b(i) = Σ_k d_k b^{−(k+1)}` of `index = Σ_k d_k b^k`, for any
/// base ≥ 2 and every `u64` index, in `[0, 1)`.
///
/// Overflow-safe: the integer digit loop stops before `b^k` overflows and the last digits go
/// through an f64 tail (see the crate docs). The f64 sum is rounded toward zero into `F`, never up to 1.
///
/// ```
/// assert_eq!(mc_qmc::radical_inverse::<f64>(2, 3), Ok(0.75));
/// assert_eq!(mc_qmc::radical_inverse::<f64>(3, 5), Ok(7.0 / 9.0));
/// let top: f64 = mc_qmc::radical_inverse(3, u64::MAX).unwrap();
/// assert!(top < 1.0);
/// assert!(mc_qmc::radical_inverse::<f32>(1, 5).is_err());
/// ```
#[inline]
pub fn radical_inverse<F: Float>(base: u32, index: u64) -> Result<F, QmcError> {
    let base = check_base(base)?;
    Ok(unit_from_f64(digit_sum(base, index, 0, |_, digit| digit)))
}

/// A random permutation of the digits `0..base` chosen by `hash`: `d ↦ (a·d + c) mod b` with
/// `c` uniform in `0..b` and `a` uniform among the units mod `b`. For a prime base this
/// affine group is sharply 2-transitive, so pairs of digits are mapped exactly as by a
/// uniformly random permutation: the variance of Owen's nested uniform scrambling is kept.
#[inline(always)]
fn affine_digit_permutation(digit: u64, base: u64, hash: u64) -> u64 {
    if base == 2 {
        return digit ^ (hash & 1);
    }
    let shift = (hash >> 32) % base;
    let mut multiplier = 1 + (hash & 0xffff_ffff) % (base - 1);
    // Composite bases: step to the next unit (terminates: b − 1 is a unit).
    while gcd(multiplier, base) != 1 {
        multiplier += 1;
    }
    (multiplier * digit + shift) % base
}

const fn gcd(mut a: u64, mut b: u64) -> u64 {
    while b != 0 {
        let r = a % b;
        a = b;
        b = r;
    }
    a
}

/// The Owen-scrambled (nested uniform) radical inverse: digit `k` of `index` in base `b` is
/// mapped through a random permutation chosen by a hash of (`seed`, the digits `d_0 … d_{k−1}`
/// below it), and `⌈53 / log₂ b⌉` digits are produced, so that the leading zeros of small
/// indices are scrambled too. Each value is uniform in `[0, 1)`, and `b^m` consecutive
/// aligned indices stay one per interval of length `b^{−m}`.
///
/// ```
/// use mc_qmc::owen_scrambled_radical_inverse;
/// // Base 3, first 9 points: one in each ninth of [0, 1).
/// let mut seen = [false; 9];
/// for i in 0..9 {
///     let x: f64 = owen_scrambled_radical_inverse(3, i, 1234).unwrap();
///     seen[(x * 9.0) as usize] = true;
/// }
/// assert!(seen.iter().all(|&s| s));
/// ```
#[inline]
pub fn owen_scrambled_radical_inverse<F: Float>(
    base: u32,
    index: u64,
    seed: u64,
) -> Result<F, QmcError> {
    let base = check_base(base)?;
    let mut node = mix64(seed ^ base.wrapping_mul(0x2545_f491_4f6c_dd1d));
    let value = digit_sum(base, index, precision_digits(base), |_, digit| {
        let permuted = affine_digit_permutation(digit, base, node);
        // The child node: a hash chain over the unscrambled digits so far.
        node = mix64(node ^ (digit + 1).wrapping_mul(0x9e37_79b9_7f4a_7c15));
        permuted
    });
    Ok(unit_from_f64(value))
}

/// How a [`Halton`] sequence is randomized.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum HaltonScramble {
    /// The plain radical inverses.
    None,
    /// One random permutation per (dimension, digit position), the same for every point
    /// (pbrt's "permute digits"): digit `k` maps through `π_{d,k}`, leading zeros included.
    DigitPermutation,
    /// Nested uniform (Owen) scrambling, see [`owen_scrambled_radical_inverse`].
    Owen,
}

/// The Halton sequence: dimension `d` is the radical inverse in the `d`-th prime `b_d`,
/// `x_{i,d} = φ_{b_d}(i)`, randomized by random digit permutations or Owen scrambling.
///
/// Every `u64` index is valid and the f64 output stays uniform above 2³² (the radical
/// inverse is overflow-safe); [`HALTON_DIMENSIONS`] = 1024 dimensions.
///
/// ```
/// use mc_qmc::{Halton, HaltonScramble, PointSet};
/// let plain = Halton::new(HaltonScramble::None, 0);
/// assert_eq!(PointSet::<f64>::sample(&plain, 1, 1), Ok(1.0 / 3.0));
/// let owen = Halton::new(HaltonScramble::Owen, 99);
/// let x: f32 = owen.sample(1 << 40, 5).unwrap();
/// assert!((0.0..1.0).contains(&x));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Halton {
    scramble: HaltonScramble,
    seed: u64,
}

impl Halton {
    /// A Halton sequence with the given randomization and seed (ignored by
    /// [`HaltonScramble::None`]).
    #[inline]
    pub const fn new(scramble: HaltonScramble, seed: u64) -> Self {
        Self { scramble, seed }
    }

    /// The randomization.
    #[inline]
    pub const fn scramble(&self) -> HaltonScramble {
        self.scramble
    }

    /// The seed.
    #[inline]
    pub const fn seed(&self) -> u64 {
        self.seed
    }
}

impl<F: Float> PointSet<F> for Halton {
    #[inline]
    fn index_limit(&self) -> Option<u64> {
        None
    }
    #[inline]
    fn dimension_limit(&self) -> Option<u32> {
        Some(HALTON_DIMENSIONS)
    }
    fn sample(&self, index: u64, dimension: u32) -> Result<F, QmcError> {
        let base = halton_prime(dimension)?;
        match self.scramble {
            HaltonScramble::None => radical_inverse(base, index),
            HaltonScramble::Owen => {
                owen_scrambled_radical_inverse(base, index, hash2(self.seed, dimension as u64))
            }
            HaltonScramble::DigitPermutation => {
                let base = base as u64;
                let seed = hash2(self.seed ^ 0xd161_7000, dimension as u64);
                let value = digit_sum(base, index, precision_digits(base), |position, digit| {
                    affine_digit_permutation(
                        digit,
                        base,
                        mix64(seed ^ (position as u64 + 1).wrapping_mul(0x9e37_79b9_7f4a_7c15)),
                    )
                });
                Ok(unit_from_f64(value))
            }
        }
    }
    #[inline]
    fn reseeded(&self, seed: u64) -> Self {
        Self::new(self.scramble, seed)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn primes_are_the_first_1024() {
        assert_eq!(&PRIMES[..10], &[2, 3, 5, 7, 11, 13, 17, 19, 23, 29]);
        assert_eq!(PRIMES[1023], 8161);
    }

    #[test]
    fn affine_permutations_are_bijections() {
        for base in [2u64, 3, 4, 6, 7, 10, 12, 8161] {
            for hash in [0u64, 1, 0x1234_5678_9abc_def0, u64::MAX] {
                let mut seen = [false; 8161];
                for digit in 0..base {
                    let p = affine_digit_permutation(digit, base, hash) as usize;
                    assert!(!seen[p]);
                    seen[p] = true;
                }
            }
        }
    }
}
