//! Pcg32Lanes: every lane is the documented Pcg32, draws are served in turn whatever the mix
//! of calls, uniforms are exact and below 1, moments, and the rand_core impls.

use mc_core::{Float, UniformSource};
use mc_rng::{Pcg32, Pcg32Lanes, Pcg32x4, mix64};
use proptest::prelude::*;
use rand_core::{Rng, SeedableRng};

const MULTIPLIER: u64 = 0x5851_f42d_4c95_7f2d;

/// The model the type documents: `N` ordinary generators and the lane of the next draw.
struct Model<const N: usize> {
    lanes: [Pcg32; N],
    next_lane: usize,
}

impl<const N: usize> Model<N> {
    fn new(lanes: [Pcg32; N]) -> Self {
        Self {
            lanes,
            next_lane: 0,
        }
    }

    fn lane(&mut self) -> &mut Pcg32 {
        let lane = self.next_lane;
        self.next_lane = (lane + 1) % N;
        &mut self.lanes[lane]
    }

    fn next_u32(&mut self) -> u32 {
        self.lane().next_u32()
    }

    fn next_u64(&mut self) -> u64 {
        // Two single steps of the same lane, low half first (not Pcg32::next_u64, so that the
        // model does not share the jump-ahead code).
        let lane = self.lane();
        let low = u64::from(lane.next_u32());
        (u64::from(lane.next_u32()) << 32) | low
    }

    fn f32(&mut self) -> f32 {
        (self.next_u32() >> 8) as f32 / 16_777_216.0
    }

    fn f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / 9_007_199_254_740_992.0
    }
}

/// The documented lanes of `new(initstate, initseq)`.
fn documented_new<const N: usize>(initstate: u64, initseq: u64) -> [Pcg32; N] {
    core::array::from_fn(|k| {
        Pcg32::new(
            initstate,
            mix64(initseq.wrapping_mul(N as u64).wrapping_add(k as u64)),
        )
    })
}

/// The documented lanes of `from_seed_and_index(seed, index)`.
fn documented_derived<const N: usize>(seed: u64, index: u64) -> [Pcg32; N] {
    core::array::from_fn(|k| {
        Pcg32::from_seed_and_index(seed, index.wrapping_mul(N as u64).wrapping_add(k as u64))
    })
}

/// Draws of every kind, scalar and in slices of every length, against the model.
fn check_against_model<const N: usize>(lanes: [Pcg32; N]) {
    let mut ours = Pcg32Lanes::<N>::from_lanes(lanes.clone());
    let mut model = Model::new(lanes);
    for length in 0..=(3 * N + 2) {
        assert_eq!(ours.next_u32(), model.next_u32());
        let mut words = vec![0u32; length];
        ours.fill_u32(&mut words);
        assert!(
            words.iter().all(|&w| w == model.next_u32()),
            "u32 length {length}"
        );
        let mut narrow = vec![0.0f32; length];
        ours.fill_uniform(&mut narrow);
        assert!(
            narrow.iter().all(|&x| x == model.f32()),
            "f32 length {length}"
        );
        assert_eq!(ours.next_u64(), model.next_u64());
        let mut wide = vec![0.0f64; length];
        ours.fill_uniform(&mut wide);
        assert!(
            wide.iter().all(|&x| x == model.f64()),
            "f64 length {length}"
        );
        let mut long_words = vec![0u64; length];
        ours.fill_u64(&mut long_words);
        assert!(
            long_words.iter().all(|&w| w == model.next_u64()),
            "u64 length {length}"
        );
        assert_eq!(ours.uniform::<f32>(), model.f32());
        assert_eq!(ours.uniform::<f64>(), model.f64());
        assert_eq!(ours.lanes(), model.lanes);
        assert_eq!(ours.next_lane(), model.next_lane);
    }
    // A long slice in both precisions, from whatever lane is next.
    let mut narrow = vec![0.0f32; 4096 + 3];
    ours.fill_uniform(&mut narrow);
    assert!(narrow.iter().all(|&x| x == model.f32()));
    let mut wide = vec![0.0f64; 4096 + 1];
    ours.fill_uniform(&mut wide);
    assert!(wide.iter().all(|&x| x == model.f64()));
    assert_eq!(ours.lanes(), model.lanes);
}

#[test]
fn lane_k_of_new_is_the_documented_pcg32() {
    assert_eq!(
        Pcg32Lanes::<4>::new(42, 54).lanes(),
        documented_new::<4>(42, 54)
    );
    assert_eq!(
        Pcg32Lanes::<3>::new(0, u64::MAX).lanes(),
        documented_new::<3>(0, u64::MAX)
    );
    check_against_model(documented_new::<1>(42, 54));
    check_against_model(documented_new::<3>(7, 8));
    check_against_model(documented_new::<4>(42, 54));
    check_against_model(documented_new::<8>(u64::MAX, 1));
}

#[test]
fn lane_k_of_from_seed_and_index_is_the_documented_pcg32() {
    let rng = Pcg32Lanes::<4>::from_seed_and_index(2026, 7);
    assert_eq!(rng.lanes(), documented_derived::<4>(2026, 7));
    check_against_model(documented_derived::<4>(2026, 7));
    check_against_model(documented_derived::<2>(u64::MAX, u64::MAX));
}

#[test]
fn lanes_are_distinct_streams() {
    for initseq in 0..100 {
        let lanes = Pcg32x4::new(0, initseq).lanes();
        for j in 0..4 {
            for k in 0..j {
                assert_ne!(lanes[j].increment(), lanes[k].increment());
            }
        }
    }
}

/// The stream is not Pcg32's: the first draws differ from `Pcg32::new` with the same
/// arguments (a fixed known answer, not a statistical statement).
#[test]
fn the_sequence_differs_from_pcg32() {
    let mut lanes = Pcg32x4::new(42, 54);
    let mut single = Pcg32::new(42, 54);
    let ours: [u32; 8] = core::array::from_fn(|_| lanes.next_u32());
    let theirs: [u32; 8] = core::array::from_fn(|_| single.next_u32());
    assert_ne!(ours, theirs);
}

/// The multiplicative inverse of an odd number modulo 2⁶⁴ (Newton: each step doubles the
/// correct low bits, from 3 bits for x·x ≡ 1 mod 8).
fn inverse(a: u64) -> u64 {
    let mut x = a;
    for _ in 0..5 {
        x = x.wrapping_mul(2u64.wrapping_sub(a.wrapping_mul(x)));
    }
    assert_eq!(a.wrapping_mul(x), 1);
    x
}

/// A Pcg32 whose current state and increment are exactly these (the increment odd), through
/// the rand_pcg seed layout: `from_seed` sets `state = (s₀ + c)·a + c`.
fn generator_at(state: u64, increment: u64) -> Pcg32 {
    let seed_state = state
        .wrapping_sub(increment)
        .wrapping_mul(inverse(MULTIPLIER))
        .wrapping_sub(increment);
    let mut seed = [0u8; 16];
    seed[..8].copy_from_slice(&seed_state.to_le_bytes());
    seed[8..].copy_from_slice(&increment.to_le_bytes());
    let rng = Pcg32::from_seed(seed);
    assert_eq!((rng.state(), rng.increment()), (state, increment));
    rng
}

/// The state whose output is all ones: `s ⊕ s≫18` must have bits 27…58 set and a zero
/// rotation (bits 59…63), and the xorshift is undone by `x ⊕ x≫18 ⊕ x≫36 ⊕ x≫54`.
fn all_ones_state() -> u64 {
    let x: u64 = 0x07ff_ffff_f800_0000;
    x ^ (x >> 18) ^ (x >> 36) ^ (x >> 54)
}

#[test]
fn uniforms_are_exact_at_the_extreme_outputs() {
    let top = all_ones_state();
    // Increment chosen so that the next state is `top ^ 1`, whose output is all ones too.
    let increment = (top ^ 1).wrapping_sub(MULTIPLIER.wrapping_mul(top));
    let ones = generator_at(top, increment);
    // State 0 with increment 1 outputs 0 twice (states 0 and 1).
    let zeros = generator_at(0, 1);
    assert_eq!(ones.clone().next_u64(), u64::MAX);
    assert_eq!(zeros.clone().next_u64(), 0);

    let lanes = [ones.clone(), zeros.clone(), ones, zeros];
    let mut rng = Pcg32Lanes::<4>::from_lanes(lanes.clone());
    assert_eq!(rng.uniform::<f32>(), f32::ONE_MINUS_EPSILON);
    assert_eq!(rng.uniform::<f32>(), 0.0);
    let mut rng = Pcg32Lanes::<4>::from_lanes(lanes.clone());
    let mut narrow = [1.0f32; 4];
    rng.fill_uniform(&mut narrow);
    assert_eq!(
        narrow,
        [f32::ONE_MINUS_EPSILON, 0.0, f32::ONE_MINUS_EPSILON, 0.0]
    );
    let mut rng = Pcg32Lanes::<4>::from_lanes(lanes.clone());
    let mut wide = [1.0f64; 4];
    rng.fill_uniform(&mut wide);
    assert_eq!(
        wide,
        [f64::ONE_MINUS_EPSILON, 0.0, f64::ONE_MINUS_EPSILON, 0.0]
    );
    let mut rng = Pcg32Lanes::<4>::from_lanes(lanes);
    assert_eq!(rng.uniform::<f64>(), f64::ONE_MINUS_EPSILON);
    assert_eq!(rng.uniform::<f64>(), 0.0);
}

#[test]
fn a_million_uniforms_lie_in_the_unit_interval() {
    let mut rng = Pcg32x4::new(0, 0);
    let mut narrow = vec![0.0f32; 1_000_000];
    let mut wide = vec![0.0f64; 1_000_000];
    rng.fill_uniform(&mut narrow);
    rng.fill_uniform(&mut wide);
    assert!(narrow.iter().all(|x| (0.0..1.0).contains(x)));
    assert!(wide.iter().all(|x| (0.0..1.0).contains(x)));
}

/// Moments of 10⁶ uniforms from a slice fill. The mean has σ = √(1/12)/√n = 2.89e-4 and the
/// variance estimate σ ≈ √(1/180)/√n = 7.45e-5. Bounds at 6σ: two-sided false-alarm rate 2e-9
/// each.
fn check_moments<F: Float, const N: usize>(seed: u64) {
    let n = 1_000_000;
    let mut rng = Pcg32Lanes::<N>::new(seed, 17);
    let mut values = vec![F::ZERO; n];
    rng.fill_uniform(&mut values);
    let (mut sum, mut sum_sq) = (0.0f64, 0.0f64);
    for x in values {
        let x = x.into_f64();
        sum += x;
        sum_sq += x * x;
    }
    let mean = sum / n as f64;
    let variance = sum_sq / n as f64 - mean * mean;
    assert!(
        (mean - 0.5).abs() <= 6.0 * 2.89e-4,
        "{} mean {mean}",
        F::NAME
    );
    assert!(
        (variance - 1.0 / 12.0).abs() <= 6.0 * 7.45e-5,
        "{} variance {variance}",
        F::NAME
    );
}

#[test]
fn uniform_moments_f32() {
    check_moments::<f32, 4>(1);
    check_moments::<f32, 8>(3);
}

#[test]
fn uniform_moments_f64() {
    check_moments::<f64, 4>(2);
    check_moments::<f64, 8>(4);
}

/// Neighbouring lanes must not be correlated: over 10⁵ rounds the correlation of lane k and
/// lane k + 1 has σ = 1/√n ≈ 0.0032; |r| ≤ 0.0175 (5.5σ) has a false-alarm rate below 4e-8 per
/// pair, 1.2e-7 for the three pairs.
#[test]
fn neighbouring_lanes_are_uncorrelated() {
    let n = 100_000;
    let mut rng = Pcg32x4::new(5, 0);
    let mut values = vec![0.0f64; 4 * n];
    rng.fill_uniform(&mut values);
    for k in 0..3 {
        let (mut sum_xy, mut sum_x, mut sum_y, mut sum_xx, mut sum_yy) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for round in values.chunks_exact(4) {
            let (x, y) = (round[k], round[k + 1]);
            sum_xy += x * y;
            sum_x += x;
            sum_y += y;
            sum_xx += x * x;
            sum_yy += y * y;
        }
        let n = n as f64;
        let covariance = sum_xy / n - sum_x * sum_y / (n * n);
        let r = covariance
            / ((sum_xx / n - (sum_x / n).powi(2)) * (sum_yy / n - (sum_y / n).powi(2))).sqrt();
        assert!(r.abs() <= 0.0175, "lanes {k}, {}: correlation {r}", k + 1);
    }
}

#[test]
fn advance_moves_every_lane_and_retreat_undoes_it() {
    let start = Pcg32x4::new(11, 13);
    let mut rng = start.clone();
    rng.next_u32(); // the cursor is kept
    let before = rng.clone();
    rng.advance(4097);
    let expected: [Pcg32; 4] = before.lanes().map(|mut lane| {
        lane.advance(4097);
        lane
    });
    assert_eq!(rng.lanes(), expected);
    assert_eq!(rng.next_lane(), 1);
    rng.retreat(4097);
    assert_eq!(rng, before);
}

#[test]
fn rand_core_impls_follow_the_draws() {
    let mut ours = Pcg32x4::new(3, 4);
    let mut model = Model::new(documented_new::<4>(3, 4));
    assert_eq!(Rng::next_u32(&mut ours), model.next_u32());
    assert_eq!(Rng::next_u64(&mut ours), model.next_u64());
    let mut bytes = [0u8; 23];
    Rng::fill_bytes(&mut ours, &mut bytes);
    let mut expected = Vec::new();
    while expected.len() < bytes.len() {
        expected.extend_from_slice(&model.next_u32().to_le_bytes());
    }
    assert_eq!(bytes[..], expected[..23]);
    assert_eq!(ours.lanes(), model.lanes);

    let mut seed = [0u8; 16];
    seed[..8].copy_from_slice(&42u64.to_le_bytes());
    seed[8..].copy_from_slice(&54u64.to_le_bytes());
    assert_eq!(Pcg32x4::from_seed(seed), Pcg32x4::new(42, 54));
}

#[test]
fn uniform_source_follows_the_draws() {
    let mut ours = Pcg32x4::new(2, 3);
    let mut model = Model::new(documented_new::<4>(2, 3));
    UniformSource::<f32>::start_sample(&mut ours, 99);
    let x: f32 = ours.next_1d();
    let pair: [f64; 2] = ours.next_2d();
    assert_eq!(x, model.f32());
    assert_eq!(pair, [model.f64(), model.f64()]);
}

proptest! {
    #[test]
    fn any_mix_of_calls_follows_the_model(
        initstate: u64,
        initseq: u64,
        calls in proptest::collection::vec((0u8..4, 0usize..20), 0..20),
    ) {
        let mut ours = Pcg32x4::new(initstate, initseq);
        let mut model = Model::new(documented_new::<4>(initstate, initseq));
        for (kind, length) in calls {
            match kind {
                0 => prop_assert_eq!(ours.next_u32(), model.next_u32()),
                1 => prop_assert_eq!(ours.next_u64(), model.next_u64()),
                2 => {
                    let mut narrow = vec![0.0f32; length];
                    ours.fill_uniform(&mut narrow);
                    for x in narrow {
                        prop_assert_eq!(x, model.f32());
                    }
                }
                _ => {
                    let mut wide = vec![0.0f64; length];
                    ours.fill_uniform(&mut wide);
                    for x in wide {
                        prop_assert_eq!(x, model.f64());
                    }
                }
            }
        }
        prop_assert_eq!(ours.lanes(), model.lanes);
    }
}
