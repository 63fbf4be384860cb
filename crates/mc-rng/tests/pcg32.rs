//! Known answers, rand_pcg bit-identity, jump round trips, uniform edges and moments.

use core::num::{NonZeroU32, NonZeroU64};

use mc_core::{Float, UniformSource};
use mc_rng::Pcg32;
use proptest::prelude::*;
use rand_core::{Rng, SeedableRng};

/// `pcg32_srandom_r(42, 54)` in the reference C implementation (shared/REFERENCE.md).
const REFERENCE_42_54: [u32; 6] = [
    0xa15c02b7, 0x7b47f409, 0xba1d3330, 0x83d2f293, 0xbfa4784b, 0xcbed606e,
];

#[test]
fn new_matches_the_reference_pcg32_srandom_r() {
    let mut rng = Pcg32::new(42, 54);
    let outputs: [u32; 6] = core::array::from_fn(|_| rng.next_u32());
    assert_eq!(outputs, REFERENCE_42_54);
}

#[test]
fn outputs_are_bit_identical_to_rand_pcg() {
    for (state, stream) in [(42, 54), (0, 0), (u64::MAX, u64::MAX), (1 << 63, 12345)] {
        let mut ours = Pcg32::new(state, stream);
        let mut theirs = rand_pcg::Pcg32::new(state, stream);
        for _ in 0..10_000 {
            assert_eq!(ours.next_u32(), theirs.next_u32());
        }
        for _ in 0..1000 {
            assert_eq!(ours.next_u64(), theirs.next_u64());
        }
        let mut our_bytes = [0u8; 37];
        let mut their_bytes = [0u8; 37];
        Rng::fill_bytes(&mut ours, &mut our_bytes);
        theirs.fill_bytes(&mut their_bytes);
        assert_eq!(our_bytes, their_bytes);
        assert_eq!(ours.next_u32(), theirs.next_u32());
    }
}

#[test]
fn from_seed_matches_rand_pcg() {
    let seed: [u8; 16] = core::array::from_fn(|i| (i * 37 + 11) as u8);
    let mut ours = Pcg32::from_seed(seed);
    let mut theirs = rand_pcg::Pcg32::from_seed(seed);
    for _ in 0..1000 {
        assert_eq!(ours.next_u32(), theirs.next_u32());
    }
}

#[test]
fn advance_by_zero_is_the_identity() {
    let a = Pcg32::new(42, 54);
    let mut b = a.clone();
    b.advance(0);
    assert_eq!(a, b);
    b.retreat(0);
    assert_eq!(a, b);
    assert_eq!(a.distance(&b), Some(0));
}

#[test]
fn advance_by_minus_one_undoes_a_step() {
    let mut rng = Pcg32::new(42, 54);
    let start = rng.clone();
    let first = rng.next_u32();
    rng.advance(u64::MAX); // −1 modulo 2⁶⁴
    assert_eq!(rng, start);
    assert_eq!(rng.next_u32(), first);
    rng.retreat(1);
    assert_eq!(rng, start);
}

#[test]
fn advance_by_two_to_the_63_twice_is_a_full_period() {
    let start = Pcg32::new(3, 5);
    let mut rng = start.clone();
    rng.advance(1 << 63);
    assert_ne!(rng, start);
    assert_eq!(start.distance(&rng), Some(1 << 63));
    rng.advance(1 << 63);
    assert_eq!(rng, start);
}

#[test]
fn advance_matches_stepping_and_rand_pcg() {
    let mut stepped = Pcg32::new(11, 13);
    let mut theirs = rand_pcg::Pcg32::new(11, 13);
    for _ in 0..4097 {
        stepped.next_u32();
    }
    let mut jumped = Pcg32::new(11, 13);
    jumped.advance(4097);
    theirs.advance(4097);
    assert_eq!(stepped, jumped);
    assert_eq!(jumped.next_u32(), theirs.next_u32());
}

#[test]
fn distance_is_none_across_streams() {
    assert_eq!(Pcg32::new(1, 1).distance(&Pcg32::new(1, 2)), None);
}

#[test]
fn derived_generators_are_distinct_and_reproducible() {
    let mut seen = std::collections::HashSet::new();
    for index in 0..10_000u64 {
        let mut rng = Pcg32::from_seed_and_index(99, index);
        assert!(seen.insert((rng.next_u32(), rng.next_u32())));
        assert_eq!(rng.increment() & 1, 1);
    }
    assert_eq!(
        Pcg32::from_seed_and_index(u64::MAX, u64::MAX),
        Pcg32::from_seed_and_index(u64::MAX, u64::MAX)
    );
    assert_ne!(
        Pcg32::from_seed_and_index(1, 0),
        Pcg32::from_seed_and_index(0, 1)
    );
}

/// Neighbouring pixel generators must not be correlated: the correlation of their first
/// uniforms over 10⁵ consecutive indices has σ = 1/√n ≈ 0.0032; |r| ≤ 0.0175 (5.5σ) has a
/// two-sided false-alarm rate below 4e-8.
#[test]
fn neighbouring_derived_generators_are_uncorrelated() {
    let n = 100_000u64;
    let (mut sum_xy, mut sum_x, mut sum_y, mut sum_xx, mut sum_yy) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for index in 0..n {
        let x: f64 = Pcg32::from_seed_and_index(5, index).uniform();
        let y: f64 = Pcg32::from_seed_and_index(5, index + 1).uniform();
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
    assert!(r.abs() <= 0.0175, "correlation {r}");
}

#[test]
fn uniform_conversion_is_below_one_at_the_extreme_bits() {
    assert_eq!(f32::from_canonical_u32(u32::MAX), f32::ONE_MINUS_EPSILON);
    assert_eq!(f64::from_canonical_u64(u64::MAX), f64::ONE_MINUS_EPSILON);
    assert_eq!(f32::from_canonical_u64(u64::MAX), f32::ONE_MINUS_EPSILON);
    assert!(f64::from_canonical_u32(u32::MAX) < 1.0);
    assert_eq!(f32::from_canonical_u32(0), 0.0);
    assert_eq!(f64::from_canonical_u64(0), 0.0);
    // The open variant reaches 1 and never 0.
    assert_eq!(f32::from_canonical_u64_open(u64::MAX), 1.0);
    assert!(f64::from_canonical_u64_open(0) > 0.0);
}

/// A million draws in each precision all lie in [0, 1).
#[test]
fn a_million_uniforms_lie_in_the_unit_interval() {
    let mut rng = Pcg32::new(0, 0);
    for _ in 0..1_000_000 {
        let x: f32 = rng.uniform();
        let y: f64 = rng.uniform();
        assert!((0.0..1.0).contains(&x));
        assert!((0.0..1.0).contains(&y));
    }
}

/// Moments of 10⁶ uniforms. The mean has σ = √(1/12)/√n = 2.89e-4 and the variance estimate
/// σ ≈ √(1/180)/√n = 7.45e-5. Bounds at 6σ: two-sided false-alarm rate 2e-9 each.
fn check_moments<F: Float>(seed: u64) {
    let n = 1_000_000;
    let mut rng = Pcg32::new(seed, 17);
    let (mut sum, mut sum_sq) = (0.0f64, 0.0f64);
    for _ in 0..n {
        let x = rng.uniform::<F>().into_f64();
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
    check_moments::<f32>(1);
}

#[test]
fn uniform_moments_f64() {
    check_moments::<f64>(2);
}

#[test]
fn f32_uniform_uses_the_top_24_bits_of_one_output() {
    let mut a = Pcg32::new(8, 8);
    let mut b = a.clone();
    for _ in 0..1000 {
        let x: f32 = a.uniform();
        assert_eq!(x, (b.next_u32() >> 8) as f32 / 16_777_216.0);
    }
}

#[test]
fn f64_uniform_uses_the_top_53_bits_of_two_outputs() {
    let mut a = Pcg32::new(8, 8);
    let mut b = a.clone();
    for _ in 0..1000 {
        let x: f64 = a.uniform();
        assert_eq!(x, (b.next_u64() >> 11) as f64 / 9_007_199_254_740_992.0);
    }
}

#[test]
fn open_uniform_is_in_zero_one_closed_above() {
    let mut rng = Pcg32::new(4, 4);
    for _ in 0..100_000 {
        let x: f32 = rng.uniform_open();
        let y: f64 = rng.uniform_open();
        assert!(x > 0.0 && x <= 1.0);
        assert!(y > 0.0 && y <= 1.0);
    }
}

#[test]
fn points_fill_every_coordinate() {
    let mut a = Pcg32::new(6, 6);
    let mut b = a.clone();
    let p: [f64; 3] = a.uniform_3d();
    let q: [f64; 3] = core::array::from_fn(|_| b.uniform());
    assert_eq!(p, q);
    let mut buffer = [0.0f32; 7];
    a.fill_uniform(&mut buffer);
    let r: [f32; 7] = b.uniform_array();
    assert_eq!(buffer, r);
    let s: [f32; 2] = a.uniform_2d();
    let t: [f32; 2] = [b.uniform(), b.uniform()];
    assert_eq!(s, t);
}

#[test]
fn uniform_source_follows_the_stream() {
    let mut a = Pcg32::new(2, 3);
    let mut b = a.clone();
    UniformSource::<f32>::start_sample(&mut a, 99);
    let x: f32 = a.next_1d();
    let pair: [f64; 2] = a.next_2d();
    assert_eq!(x, b.uniform::<f32>());
    assert_eq!(pair, [b.uniform::<f64>(), b.uniform::<f64>()]);
}

/// χ² over the 6 faces of a die: 6·10⁵ rolls, mc-validate's χ² test at a false-alarm rate of
/// 1e-6 (fixed seed, so deterministic).
#[test]
fn bounded_integers_are_uniform() {
    let mut rng = Pcg32::new(10, 20);
    let mut counts = [0.0f64; 6];
    let six = NonZeroU32::new(6).unwrap();
    let n = 600_000;
    for _ in 0..n {
        counts[rng.bounded_u32(six) as usize] += 1.0;
    }
    let expected = [n as f64 / 6.0; 6];
    let outcome = mc_validate::stats::chi2::chi2_test(&counts, &expected, 0.0);
    assert!(
        outcome.p_value > 1e-6,
        "χ² = {}, p = {}",
        outcome.statistic,
        outcome.p_value
    );
}

#[test]
fn bounded_integers_respect_extreme_bounds() {
    let mut rng = Pcg32::new(1, 2);
    for _ in 0..10_000 {
        assert_eq!(rng.bounded_u32(NonZeroU32::MIN), 0);
        assert_eq!(rng.bounded_u64(NonZeroU64::MIN), 0);
        let _ = rng.bounded_u32(NonZeroU32::MAX);
        assert!(rng.bounded_u32(NonZeroU32::new((1 << 31) + 1).unwrap()) <= 1 << 31);
        assert!(rng.bounded_u64(NonZeroU64::new(u64::MAX / 3 * 2).unwrap()) < u64::MAX / 3 * 2);
    }
}

proptest! {
    #[test]
    fn advance_then_retreat_round_trips(state: u64, stream: u64, delta: u64) {
        let start = Pcg32::new(state, stream);
        let mut rng = start.clone();
        rng.advance(delta);
        prop_assert_eq!(start.distance(&rng), Some(delta));
        rng.retreat(delta);
        prop_assert_eq!(rng, start);
    }

    #[test]
    fn advance_composes(state: u64, stream: u64, a: u64, b: u64) {
        let mut once = Pcg32::new(state, stream);
        once.advance(a.wrapping_add(b));
        let mut twice = Pcg32::new(state, stream);
        twice.advance(a);
        twice.advance(b);
        prop_assert_eq!(once, twice);
    }

    #[test]
    fn matches_rand_pcg_for_any_seed(state: u64, stream: u64) {
        let mut ours = Pcg32::new(state, stream);
        let mut theirs = rand_pcg::Pcg32::new(state, stream);
        for _ in 0..64 {
            prop_assert_eq!(ours.next_u32(), theirs.next_u32());
        }
    }

    #[test]
    fn uniforms_are_in_the_unit_interval(state: u64, stream: u64) {
        let mut rng = Pcg32::new(state, stream);
        for _ in 0..64 {
            let x: f32 = rng.uniform();
            let y: f64 = rng.uniform();
            prop_assert!((0.0..1.0).contains(&x));
            prop_assert!((0.0..1.0).contains(&y));
        }
    }

    #[test]
    fn bounded_is_below_bound(state: u64, bound in 1u32..) {
        let mut rng = Pcg32::new(state, 0);
        let bound = NonZeroU32::new(bound).unwrap();
        prop_assert!(rng.bounded_u32(bound) < bound.get());
    }
}

/// PCG32 stepped one output at a time, written out independently of the library: the
/// reference that the jump-ahead paths must reproduce bit for bit.
struct Stepper {
    state: u64,
    increment: u64,
}

impl Stepper {
    fn of(rng: &Pcg32) -> Self {
        Self {
            state: rng.state(),
            increment: rng.increment(),
        }
    }

    fn next_u32(&mut self) -> u32 {
        let old = self.state;
        self.state = old
            .wrapping_mul(0x5851_f42d_4c95_7f2d)
            .wrapping_add(self.increment);
        let xorshifted = (((old >> 18) ^ old) >> 27) as u32;
        xorshifted.rotate_right((old >> 59) as u32)
    }

    fn next_u64(&mut self) -> u64 {
        let low = u64::from(self.next_u32());
        (u64::from(self.next_u32()) << 32) | low
    }

    fn f32(&mut self) -> f32 {
        (self.next_u32() >> 8) as f32 / 16_777_216.0
    }

    fn f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / 9_007_199_254_740_992.0
    }
}

/// Checks every multi-output call against [`Stepper`], leaving both at the same state.
fn check_jump_ahead_against_stepping(state: u64, stream: u64) {
    let mut ours = Pcg32::new(state, stream);
    let mut reference = Stepper::of(&ours);
    for _ in 0..100 {
        assert_eq!(ours.next_u64(), reference.next_u64());
        assert_eq!(ours.uniform::<f64>(), reference.f64());
        assert_eq!(ours.uniform::<f32>(), reference.f32());
        assert_eq!(ours.uniform_2d::<f32>(), [reference.f32(), reference.f32()]);
        assert_eq!(ours.uniform_2d::<f64>(), [reference.f64(), reference.f64()]);
        let point: [f32; 3] = ours.uniform_3d();
        assert_eq!(point, [reference.f32(), reference.f32(), reference.f32()]);
        let point: [f64; 3] = ours.uniform_3d();
        assert_eq!(point, [reference.f64(), reference.f64(), reference.f64()]);
        let open: f64 = ours.uniform_open();
        assert_eq!(
            open,
            ((reference.next_u64() >> 11) + 1) as f64 / 9_007_199_254_740_992.0
        );
        assert_eq!(ours.state(), reference.state);
    }
    macro_rules! arrays {
        ($($d:literal)*) => {$(
            let point: [f32; $d] = ours.uniform_array();
            let expected: [f32; $d] = core::array::from_fn(|_| reference.f32());
            assert_eq!(point, expected, "f32 D = {}", $d);
            let point: [f64; $d] = ours.uniform_array();
            let expected: [f64; $d] = core::array::from_fn(|_| reference.f64());
            assert_eq!(point, expected, "f64 D = {}", $d);
            assert_eq!(ours.state(), reference.state);
        )*};
    }
    arrays!(0 1 2 3 4 5 6 7 8 9 10 11 12 13 16 17 33 100);
    for length in 0..=41 {
        let mut narrow = vec![0.0f32; length];
        ours.fill_uniform(&mut narrow);
        let expected: Vec<f32> = (0..length).map(|_| reference.f32()).collect();
        assert_eq!(narrow, expected, "f32 length {length}");
        let mut wide = vec![0.0f64; length];
        ours.fill_uniform(&mut wide);
        let expected: Vec<f64> = (0..length).map(|_| reference.f64()).collect();
        assert_eq!(wide, expected, "f64 length {length}");
        let mut bytes = vec![0u8; length];
        Rng::fill_bytes(&mut ours, &mut bytes);
        let mut expected = Vec::new();
        while expected.len() < length {
            expected.extend_from_slice(&reference.next_u32().to_le_bytes());
        }
        expected.truncate(length);
        assert_eq!(bytes, expected, "bytes length {length}");
        assert_eq!(ours.state(), reference.state);
    }
}

#[test]
fn multi_output_calls_equal_stepping_one_output_at_a_time() {
    for (state, stream) in [(42, 54), (0, 0), (u64::MAX, u64::MAX), (1 << 63, 12345)] {
        check_jump_ahead_against_stepping(state, stream);
    }
}

/// The stepping reference itself agrees with the published outputs, so the comparison above
/// is against PCG32 and not against a second copy of a mistake.
#[test]
fn the_stepping_reference_matches_the_reference_outputs() {
    let mut reference = Stepper::of(&Pcg32::new(42, 54));
    let outputs: [u32; 6] = core::array::from_fn(|_| reference.next_u32());
    assert_eq!(outputs, REFERENCE_42_54);
}

proptest! {
    #[test]
    fn jump_ahead_equals_stepping_for_any_seed(state: u64, stream: u64, length in 0usize..64) {
        let mut ours = Pcg32::new(state, stream);
        let mut reference = Stepper::of(&ours);
        let mut narrow = vec![0.0f32; length];
        ours.fill_uniform(&mut narrow);
        let mut wide = vec![0.0f64; length];
        ours.fill_uniform(&mut wide);
        for x in narrow {
            prop_assert_eq!(x, reference.f32());
        }
        for x in wide {
            prop_assert_eq!(x, reference.f64());
        }
        prop_assert_eq!(ours.next_u64(), reference.next_u64());
        prop_assert_eq!(ours.state(), reference.state);
    }
}
