//! Halton and radical inverses: exact values, overflow safety, uniformity above 2³².

use mc_core::Float;
use mc_qmc::{
    Halton, HaltonScramble, PointSet, QmcError, halton_prime, owen_scrambled_radical_inverse,
    radical_inverse,
};

/// The exact radical inverse as a reduced fraction `numerator / base^digits` in u128.
fn exact_radical_inverse(base: u64, mut index: u64) -> f64 {
    let mut numerator = 0u128;
    let mut denominator = 1u128;
    while index != 0 {
        numerator = numerator * base as u128 + (index % base) as u128;
        denominator *= base as u128;
        index /= base;
    }
    numerator as f64 / denominator as f64
}

#[test]
fn base_two_is_bit_reversal() {
    for index in [0u32, 1, 2, 3, 5, 1000, 0x8000_0000, u32::MAX] {
        let x: f64 = radical_inverse(2, index as u64).unwrap();
        assert_eq!(x, index.reverse_bits() as f64 / 4_294_967_296.0);
    }
}

#[test]
fn radical_inverse_is_accurate_for_every_u64_index() {
    // pbrt-v4 before 4ac95e65 overflowed its u64 digit accumulator for large indices.
    for base in [2u32, 3, 5, 7, 97, 251, 8161] {
        for index in [
            1u64,
            12345,
            1 << 32,
            (1 << 32) + 7,
            1 << 53,
            (1 << 63) + 12345,
            u64::MAX - 1,
            u64::MAX,
        ] {
            let x: f64 = radical_inverse(base, index).unwrap();
            let exact = exact_radical_inverse(base as u64, index);
            assert!((0.0..1.0).contains(&x), "base {base}, index {index}: {x}");
            let err = (x - exact).abs();
            assert!(
                err <= 4.0 * f64::EPSILON,
                "base {base}, index {index}: {x} vs {exact}"
            );
            let single: f32 = radical_inverse(base, index).unwrap();
            assert!(
                single as f64 <= exact.max(x)
                    && (exact - single as f64) <= 2.0 * f32::EPSILON as f64
            );
        }
    }
}

#[test]
fn invalid_bases_are_errors() {
    assert_eq!(
        radical_inverse::<f64>(0, 3),
        Err(QmcError::InvalidBase { base: 0 })
    );
    assert_eq!(
        owen_scrambled_radical_inverse::<f32>(1, 3, 0),
        Err(QmcError::InvalidBase { base: 1 })
    );
    let h = Halton::new(HaltonScramble::Owen, 0);
    assert_eq!(
        PointSet::<f64>::sample(&h, 0, 1024),
        Err(QmcError::DimensionOutOfRange {
            dimension: 1024,
            limit: 1024
        })
    );
}

/// `count = base^digits` consecutive indices from `start`: their first `digits` digits run
/// through every residue, so each interval of length `base^−digits` holds exactly one point.
/// Deterministic bound (allowing one point to straddle an edge through rounding): for every
/// grid edge t = j·base^−digits, |#{x < t} − j| ≤ 1.
fn assert_uniform_window<F: Float>(set: &Halton, dimension: u32, start: u64, digits: u32) {
    let base = halton_prime(dimension).unwrap() as u64;
    let count = base.pow(digits) as usize;
    let mut per_cell = vec![0u32; count];
    for offset in 0..count as u64 {
        let x = set
            .sample(start + offset, dimension)
            .map(|x: F| x.into_f64())
            .unwrap();
        assert!((0.0..1.0).contains(&x));
        per_cell[((x * count as f64) as usize).min(count - 1)] += 1;
    }
    let mut below = 0i64;
    let mut worst = 0i64;
    for (j, c) in per_cell.iter().enumerate() {
        worst = worst.max((below - j as i64).abs());
        below += *c as i64;
    }
    assert!(
        worst <= 1,
        "{:?} base {base} from {start}: max deviation {worst} (expected ≤ 1)",
        set.scramble()
    );
}

fn uniform_above_2_32<F: Float>(digits_for: impl Fn(u64) -> u32) {
    for scramble in [
        HaltonScramble::None,
        HaltonScramble::DigitPermutation,
        HaltonScramble::Owen,
    ] {
        let set = Halton::new(scramble, 2024);
        for dimension in [0u32, 1, 2, 3, 4, 5, 30] {
            let base = halton_prime(dimension).unwrap() as u64;
            let digits = digits_for(base);
            for start in [
                (1u64 << 32) + 12345,
                (1 << 40) + 3,
                (1 << 53) + 1,
                u64::MAX - base.pow(digits),
            ] {
                assert_uniform_window::<F>(&set, dimension, start, digits);
            }
        }
    }
}

/// About 2¹⁶ points per window in f64 (2¹² in debug builds, to keep them fast).
fn digits_f64(base: u64) -> u32 {
    let bits = if cfg!(debug_assertions) { 12.0 } else { 16.0 };
    (bits / (base as f64).log2()).floor().max(1.0) as u32
}

#[test]
fn halton_f64_is_uniform_above_2_32() {
    uniform_above_2_32::<f64>(digits_f64);
}

#[test]
fn halton_f32_is_uniform_above_2_32() {
    // 2¹⁰ cells: far coarser than the f32 grid.
    uniform_above_2_32::<f32>(|base| (10.0 / (base as f64).log2()).floor().max(1.0) as u32);
}

#[test]
fn scrambled_halton_is_uniform_per_point() {
    // Over many seeds, a fixed point's scrambled coordinate is uniform: mean 1/2, and its
    // distribution over 10 bins passes mc-validate's χ² test at α = 1e-4 (8 tests: a
    // false-alarm rate of 8e-4 for the whole function, with fixed seeds so it is deterministic).
    for scramble in [HaltonScramble::DigitPermutation, HaltonScramble::Owen] {
        for (index, dimension) in [(0u64, 0u32), (1, 1), (5, 4), (1 << 40, 7)] {
            let mut bins = [0.0f64; 10];
            let seeds = 4000u64;
            for seed in 0..seeds {
                let x: f64 = Halton::new(scramble, seed)
                    .sample(index, dimension)
                    .unwrap();
                bins[(x * 10.0) as usize] += 1.0;
            }
            let expected = [seeds as f64 / 10.0; 10];
            let outcome = mc_validate::stats::chi2::chi2_test(&bins, &expected, 0.0);
            assert!(
                outcome.p_value > 1e-4,
                "{scramble:?} ({index}, {dimension}): χ² {}, p {}, {bins:?}",
                outcome.statistic,
                outcome.p_value
            );
        }
    }
}
