//! Open-interval uniforms (never 0, never 1, same cell, nets kept, unbiased under scrambling)
//! and replicate seeds from one seed.

use std::collections::HashSet;

use mc_core::{Float, UniformSource};
use mc_qmc::{
    OpenInterval, PointSet, Sequence, Sobol, SobolScramble, open_unit, replicate_seed,
    replicate_seeds,
};

/// Grid values of F's 2⁻ᵖ lattice at the edges and around 1/2.
fn edge_values<F: Float>() -> Vec<F> {
    let cell = F::from_f64(1.0 / (1u64 << F::MANTISSA_DIGITS) as f64);
    let half = F::HALF;
    vec![
        F::ZERO,
        cell,
        cell + cell,
        half - cell,
        half,
        half + cell,
        F::ONE_MINUS_EPSILON.next_down(),
        F::ONE_MINUS_EPSILON,
    ]
}

fn open_unit_stays_in_its_cell<F: Float>() {
    let cell = 1.0 / (1u64 << F::MANTISSA_DIGITS) as f64;
    for u in edge_values::<F>() {
        let y = open_unit(u);
        assert!(
            y > F::ZERO && y < F::ONE,
            "{} -> {}",
            u.into_f64(),
            y.into_f64()
        );
        // The same 2⁻ᵖ cell: u ≤ y < u + 2⁻ᵖ.
        assert!(
            y >= u && y.into_f64() < u.into_f64() + cell,
            "{}",
            u.into_f64()
        );
    }
    // The bottom cell's midpoint, exactly.
    assert_eq!(open_unit(F::ZERO).into_f64(), 0.5 * cell);
    assert!(open_unit(F::nan()).is_nan());
}

#[test]
fn open_unit_is_never_0_nor_1_and_keeps_the_cell() {
    open_unit_stays_in_its_cell::<f32>();
    open_unit_stays_in_its_cell::<f64>();
    // Below 1/2 the midpoint is representable and taken.
    assert_eq!(open_unit(0.25f32), 0.25 + 2f32.powi(-25));
    // Above 1/2 the cell holds no other value: u itself (not rounded up into the next cell).
    assert_eq!(open_unit(0.75f32), 0.75);
    assert_eq!(open_unit(0.75f64), 0.75);
}

/// Every coordinate of the first 2¹² points in dimensions 0..8 is in (0, 1).
fn open_sobol_is_open<F: Float>(scramble: SobolScramble) {
    let mut source = Sequence::strict(OpenInterval::new(Sobol::new(scramble, 11)));
    let mut point = [F::ZERO; 8];
    for i in 0..4096 {
        source.start_sample(i);
        source.next_point(&mut point);
        for x in point {
            assert!(x > F::ZERO && x < F::ONE, "point {i}: {}", x.into_f64());
        }
        source.start_sample(i);
        let x: F = source.next_1d();
        assert_eq!(x, point[0]);
    }
    assert_eq!(source.error(), None);
}

#[test]
fn open_sobol_points_are_never_0_nor_1() {
    // The unscrambled sequence's point 0 is the origin; the open form moves it.
    let closed: f32 = Sobol::new(SobolScramble::None, 0).sample(0, 0).unwrap();
    assert_eq!(closed, 0.0);
    for scramble in [
        SobolScramble::None,
        SobolScramble::DigitalShift,
        SobolScramble::Owen,
    ] {
        open_sobol_is_open::<f32>(scramble);
        open_sobol_is_open::<f64>(scramble);
    }
    // Limits and errors pass through.
    let open = OpenInterval::new(Sobol::new(SobolScramble::Owen, 1));
    assert_eq!(PointSet::<f64>::dimension_limit(&open), Some(1024));
    assert!(PointSet::<f64>::sample(&open, 0, 1024).is_err());
    assert_eq!(
        PointSet::<f64>::reseeded(&open, 5),
        OpenInterval::new(Sobol::new(SobolScramble::Owen, 5))
    );
}

/// The first 2⁸ points of dimensions 0, 1 are a (0, 8, 2)-net: every elementary box of volume
/// 2⁻⁸ holds exactly one point.
fn is_net<F: Float, P: PointSet<F>>(set: &P) -> bool {
    let m = 8u32;
    let points: Vec<[f64; 2]> = (0..1u64 << m)
        .map(|i| {
            let [x, y] = set.sample_2d(i, 0).unwrap();
            [x.into_f64(), y.into_f64()]
        })
        .collect();
    (0..=m).all(|k| {
        let mut seen = HashSet::new();
        points.iter().all(|[x, y]| {
            let cell = (
                (x * (1u64 << k) as f64) as u64,
                (y * (1u64 << (m - k)) as f64) as u64,
            );
            seen.insert(cell)
        })
    })
}

#[test]
fn the_open_form_keeps_the_net() {
    for seed in 0..4 {
        for scramble in [SobolScramble::None, SobolScramble::Owen] {
            let set = Sobol::new(scramble, seed);
            assert!(is_net::<f32, _>(&set) && is_net::<f64, _>(&set));
            let open = OpenInterval::new(set);
            assert!(is_net::<f32, _>(&open), "{scramble:?} {seed}");
            assert!(is_net::<f64, _>(&open), "{scramble:?} {seed}");
        }
    }
}

/// E[−ln u] = 1 (variance 1) by 256 open Owen-scrambled points, over 400 replicates: the
/// z-score of the replicates' mean. |z| > 4.5 has probability 7·10⁻⁶ for an unbiased estimator.
fn log_z<F: Float>() -> f64 {
    let replicates = 400;
    let means: Vec<f64> = replicate_seeds(99)
        .take(replicates)
        .map(|seed| {
            let open = OpenInterval::new(Sobol::new(SobolScramble::Owen, seed));
            let mut source = Sequence::strict(open);
            let mut sum = 0.0;
            for i in 0..256 {
                source.start_sample(i);
                source.skip_to_dimension(3);
                let u: F = source.next_1d();
                sum += -u.into_f64().ln();
            }
            sum / 256.0
        })
        .collect();
    let r = replicates as f64;
    let mean = means.iter().sum::<f64>() / r;
    let spread = (means.iter().map(|m| (m - mean).powi(2)).sum::<f64>() / (r - 1.0)).sqrt();
    assert!(means.iter().all(|m| m.is_finite()));
    (mean - 1.0) / (spread / r.sqrt())
}

#[test]
fn open_scrambled_sobol_stays_unbiased_under_log() {
    let (z32, z64) = (log_z::<f32>(), log_z::<f64>());
    assert!(z32.abs() <= 4.5, "{z32}");
    assert!(z64.abs() <= 4.5, "{z64}");
}

#[test]
fn replicate_seeds_come_from_one_seed_and_never_collide() {
    let mut seen = HashSet::new();
    for seed in 0..64u64 {
        for (r, s) in replicate_seeds(seed).take(64).enumerate() {
            assert_eq!(s, replicate_seed(seed, r as u64));
            assert!(seen.insert(s), "seed {seed} replicate {r}");
        }
    }
    // Hand-made seeds collide (seed + r gives (0, 1) and (1, 0) the same scramble); these do not.
    assert_ne!(replicate_seed(0, 1), replicate_seed(1, 0));
    let mut seeds = replicate_seeds(3);
    seeds.next();
    assert_eq!(seeds.next_replicate(), 1);
}
