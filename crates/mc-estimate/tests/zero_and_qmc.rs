//! No silent fallbacks: a strict QMC source that runs out of dimensions fails the estimate that
//! owns it, the fallback is the caller's explicit choice, and `estimate(source, 0)` is the same
//! everywhere.

use mc_core::UniformSource;
use mc_estimate::*;
use mc_hemisphere::CosineHemisphere;
use mc_qmc::{OutOfRange, Sequence, Sobol, SobolScramble};
use mc_rng::Pcg32;

/// 1025 dimensions: one more than the Joe–Kuo Sobol table has.
const D: usize = 1025;

fn mean_of_coordinates(p: &[f64; D]) -> f64 {
    p.iter().sum::<f64>() / D as f64
}

#[test]
fn a_replicated_run_beyond_the_sobol_dimensions_fails_with_a_strict_source() {
    let mut estimator = UniformBox::new([0.0; D], [1.0; D], mean_of_coordinates).unwrap();
    let strict = replicated(
        &mut estimator,
        |r| Sequence::strict(Sobol::new(SobolScramble::Owen, r)),
        4,
        16,
    )
    .unwrap();
    assert!(!strict.is_trustworthy(), "{strict:?}");
    assert_eq!(strict.non_finite, 64);
    // The adaptive form stops with a typed error instead of converging on hashed points.
    let rule = StoppingRule {
        batch_size: 16,
        ..StoppingRule::new(0.0, 1e-2).unwrap()
    };
    let adaptive = run_replicated_until(
        &mut estimator,
        |r| Sequence::strict(Sobol::new(SobolScramble::Owen, r)),
        4,
        &rule,
    );
    assert!(
        matches!(
            adaptive,
            Err(EstimateError::NonFiniteTerms {
                count: 64,
                evaluated: 64
            })
        ),
        "{adaptive:?}"
    );
    // The hashed fallback, asked for explicitly, stays unbiased for ∫ mean = 1/2.
    let fallback = replicated(
        &mut estimator,
        |r| {
            Sequence::with_out_of_range(
                Sobol::new(SobolScramble::Owen, r),
                OutOfRange::HashedUniform,
            )
        },
        4,
        16,
    )
    .unwrap();
    assert!(fallback.is_trustworthy());
    assert!((fallback.value - 0.5).abs() <= 1e-2);
}

/// Release builds only: debug builds assert that every `sample` gets a uniform in [0, 1), and
/// the warp's assertion fires on the NaN first (a loud failure, which is the point there).
#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "feeds NaN uniforms on purpose, which debug builds assert against; run with --release"
)]
fn importance_sampling_turns_a_nan_uniform_into_a_non_finite_term() {
    let mut source = Sequence::strict(Sobol::new(SobolScramble::Owen, 3));
    source.start_sample(1 << 33);
    let u: f64 = source.next_1d();
    assert!(u.is_nan());
    // Points beyond 2³² of a strict Sobol: every term is non-finite, none a silent 0.
    struct Beyond(Sequence<Sobol>);
    impl UniformSource<f64> for Beyond {
        fn start_sample(&mut self, index: u64) {
            UniformSource::<f64>::start_sample(&mut self.0, index + (1 << 32));
        }
        fn next_1d(&mut self) -> f64 {
            self.0.next_1d()
        }
    }
    let mut beyond = Beyond(Sequence::strict(Sobol::new(SobolScramble::Owen, 3)));
    let estimate =
        ImportanceSampled::new(CosineHemisphere, |w: glam::DVec3| w.z).estimate(&mut beyond, 32);
    assert_eq!(estimate.non_finite, 32, "{estimate:?}");
    assert!(!estimate.is_trustworthy());
}

#[test]
fn zero_samples_give_the_same_estimate_everywhere() {
    let empty = Accumulator::new().to_estimate();
    assert_eq!(
        (
            empty.value,
            empty.variance_of_mean,
            empty.samples,
            empty.degrees_of_freedom
        ),
        (0.0, f64::INFINITY, 0, 0)
    );
    assert!(!empty.is_trustworthy());
    let mut rng = Pcg32::new(1, 1);
    let estimates = [
        UniformInterval::new(0.0f64, 1.0, |x: f64| x)
            .unwrap()
            .estimate(&mut rng, 0),
        UniformBox::new([0.0f64; 2], [1.0; 2], |p: &[f64; 2]| p[0])
            .unwrap()
            .estimate(&mut rng, 0),
        ImportanceSampled::new(CosineHemisphere, |w: glam::DVec3| w.z).estimate(&mut rng, 0),
        Antithetic::new([0.0f64], [1.0], |p: &[f64; 1]| p[0])
            .unwrap()
            .estimate(&mut rng, 0),
        ControlVariate::new(0.0f64, 1.0, |x: f64| x, |x: f64| x, 0.5)
            .unwrap()
            .estimate(&mut rng, 0),
        DirectLighting::new(LightingStrategy::CosineHemisphere, |_w: glam::DVec3| 1.0)
            .estimate(&mut rng, 0),
        // Today these two returned errors.
        replicated(
            &mut UniformInterval::new(0.0f64, 1.0, |x: f64| x).unwrap(),
            |r| Pcg32::from_seed_and_index(1, r),
            8,
            0,
        )
        .unwrap(),
        replicated(
            &mut UniformInterval::new(0.0f64, 1.0, |x: f64| x).unwrap(),
            |r| Pcg32::from_seed_and_index(1, r),
            0,
            16,
        )
        .unwrap(),
    ];
    for estimate in estimates {
        assert_eq!(estimate, empty);
    }
}
