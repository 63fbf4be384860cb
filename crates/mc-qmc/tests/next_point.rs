//! `UniformSource::next_point` gives exactly what successive `next_1d` calls give, for every
//! point set behind a `Sequence`, for the independent source and for `Pcg32`: in f32 and f64,
//! for consecutive and jumping indices, points that cross the stepped dimensions of Sobol and
//! the dimension limits, and through the `&mut S` forwarding impl.

use mc_core::{Float, UniformSource};
use mc_qmc::{
    Halton, HaltonScramble, Independent, Kronecker, LatinHypercube, OwenSobol, PointSet, Sequence,
    Sobol, SobolScramble, Stratified,
};
use mc_rng::Pcg32;

/// The sample indices visited: a run in order (the cursor steps), jumps forward and back, a
/// repeat, and the edges of the 2³²-point sets (the last point and the first beyond).
fn indices() -> Vec<u64> {
    let mut indices: Vec<u64> = (0..40).collect();
    indices.extend([
        1000,
        999,
        1001,
        1001,
        7,
        (1 << 32) - 2,
        (1 << 32) - 1,
        1 << 32,
        (1 << 32) + 1,
        u64::MAX,
        0,
        1,
    ]);
    indices
}

/// The lengths of the points drawn from each sample, in turn: empty, short, the whole stepped
/// range of Sobol and points straddling its end, in several alignments.
const LENGTHS: [usize; 10] = [0, 1, 5, 2, 3, 2, 16, 17, 4, 31];

fn bits<F: Float>(x: F) -> u64 {
    x.into_f64().to_bits()
}

/// Walks two copies of a source through the same samples: `one_at_a_time` with `next_1d`
/// only, `batched` with `next_point` (directly, and through `&mut S` on every other point)
/// and `next_2d`,
/// and compares every value bit for bit.
fn compare<F: Float, S: UniformSource<F> + Clone>(source: &S, name: &str) {
    let mut one_at_a_time = source.clone();
    let mut batched = source.clone();
    let mut point = [F::ZERO; 31];
    for index in indices() {
        one_at_a_time.start_sample(index);
        batched.start_sample(index);
        for (draw, &length) in LENGTHS.iter().enumerate() {
            let point = &mut point[..length];
            if length == 2 && draw % 2 == 1 {
                let pair: [F; 2] = batched.next_2d();
                point.copy_from_slice(&pair);
            } else if draw % 2 == 0 {
                batched.next_point(point);
            } else {
                let mut forwarded = &mut batched;
                UniformSource::<F>::next_point(&mut forwarded, point);
            }
            for (k, x) in point.iter().enumerate() {
                let expected: F = one_at_a_time.next_1d();
                assert_eq!(
                    bits(*x),
                    bits(expected),
                    "{name}: index {index}, draw {draw}, coordinate {k}"
                );
            }
        }
        // The two end at the same dimension: the next values agree too.
        let expected: F = one_at_a_time.next_1d();
        let actual: F = batched.next_1d();
        assert_eq!(bits(actual), bits(expected), "{name}: index {index}, after");
    }
}

/// For a [`Sequence`]: also from dimensions near the Sobol limit of 1024 and near `u32::MAX`
/// (where the dimension wraps), with the recorded error and the position compared as well.
fn compare_sequence<F: Float, P: PointSet<F> + Clone>(set: &P, name: &str) {
    compare::<F, _>(&Sequence::new(set.clone()), name);
    for first_dimension in [0u32, 11, 14, 15, 16, 1000, 1020, 1023, 1024, u32::MAX - 3] {
        let mut one_at_a_time = Sequence::new(set.clone());
        let mut batched = Sequence::new(set.clone());
        for index in [3u64, 4, 5, 1 << 32] {
            one_at_a_time.start_sample(index);
            batched.start_sample(index);
            one_at_a_time.skip_to_dimension(first_dimension);
            batched.skip_to_dimension(first_dimension);
            let mut point = [F::ZERO; 9];
            batched.next_point(&mut point);
            for (k, x) in point.iter().enumerate() {
                let expected: F = one_at_a_time.next_1d();
                assert_eq!(
                    bits(*x),
                    bits(expected),
                    "{name}: index {index}, dimension {first_dimension} + {k}"
                );
            }
            assert_eq!(batched.dimension(), one_at_a_time.dimension(), "{name}");
            assert_eq!(batched.error(), one_at_a_time.error(), "{name}");
        }
    }
}

fn every_source<F: Float>() {
    for seed in [0u64, 1, 0x5eed, u64::MAX] {
        for scramble in [
            SobolScramble::None,
            SobolScramble::DigitalShift,
            SobolScramble::Owen,
        ] {
            compare_sequence::<F, _>(&Sobol::new(scramble, seed), "Sobol");
        }
        compare_sequence::<F, _>(&OwenSobol::new(seed), "OwenSobol");
        for scramble in [
            HaltonScramble::None,
            HaltonScramble::DigitPermutation,
            HaltonScramble::Owen,
        ] {
            compare_sequence::<F, _>(&Halton::new(scramble, seed), "Halton");
        }
        compare_sequence::<F, _>(&Kronecker::r2(seed), "R2");
        compare_sequence::<F, _>(&Kronecker::roberts(5, seed).unwrap(), "R5");
        compare_sequence::<F, _>(&Kronecker::roberts(64, seed).unwrap(), "R64");
        for n in [1u32, 3, 1000] {
            compare_sequence::<F, _>(&Stratified::new_1d(n, seed).unwrap(), "Stratified 1D");
            compare_sequence::<F, _>(&LatinHypercube::new(n, seed).unwrap(), "LatinHypercube");
        }
        compare_sequence::<F, _>(&Stratified::new_2d(3, 5, seed).unwrap(), "Stratified 2D");
        compare_sequence::<F, _>(&Independent::new(seed), "Independent");
        compare::<F, _>(&Independent::new(seed).source(), "IndependentSource");
        compare::<F, _>(&Pcg32::new(seed, 54), "Pcg32");
    }
}

#[test]
fn next_point_is_successive_next_1d_f32() {
    every_source::<f32>();
}

#[test]
fn next_point_is_successive_next_1d_f64() {
    every_source::<f64>();
}
