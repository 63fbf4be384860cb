//! `mc_estimate::Accumulator` (streaming mean and variance: blocked shifted sums folded by
//! Chan's formula) against a plain f64 sum over the same values, the floor any estimator pays.
//! f32 values are widened to f64 on both sides, as the estimators do.
//!
//! Run: `cargo bench -p montecarlo-benches --bench accumulator`. Report ours/peer per value.
//!
//! IDs: `ours_push_*` and `ours_extend_from_slice_*` are each timed against `plain_sum_*` of
//! the same precision (`cargo xtask bench --peers` pairs them).
//!
//! The `bootstrap` group times `bootstrap_t_interval` over 128 replicate means (999 resamples)
//! beside the run it serves, 128 Owen-scrambled Sobol replicates of 128 points of eˣ: the
//! interval's cost against the cheapest integrand's. No peer: report the ratio of the two.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use montecarlo::estimate::Accumulator;
use montecarlo::rng::Pcg32;

const VALUES: usize = 4096;

macro_rules! accumulate_for {
    ($group:expr, $f:ty) => {{
        let mut rng = Pcg32::new(42, 54);
        let values: Vec<$f> = (0..VALUES).map(|_| rng.uniform::<$f>()).collect();
        $group.bench_function(concat!("ours_push_", stringify!($f)), |b| {
            b.iter(|| {
                let mut accumulator = Accumulator::new();
                for &x in black_box(&values) {
                    accumulator.push(f64::from(x));
                }
                black_box((accumulator.mean(), accumulator.sample_variance()))
            })
        });
        let widened: Vec<f64> = values.iter().map(|&x| f64::from(x)).collect();
        $group.bench_function(concat!("ours_extend_from_slice_", stringify!($f)), |b| {
            b.iter(|| {
                let mut accumulator = Accumulator::new();
                accumulator.extend_from_slice(black_box(&widened));
                black_box((accumulator.mean(), accumulator.sample_variance()))
            })
        });
        $group.bench_function(concat!("plain_sum_", stringify!($f)), |b| {
            b.iter(|| {
                let mut sum = 0.0f64;
                for &x in black_box(&values) {
                    sum += f64::from(x);
                }
                black_box(sum / VALUES as f64)
            })
        });
    }};
}

fn accumulate(c: &mut Criterion) {
    let mut group = c.benchmark_group("accumulator");
    group.throughput(Throughput::Elements(VALUES as u64));
    accumulate_for!(group, f32);
    accumulate_for!(group, f64);
    group.finish();
}

fn bootstrap(c: &mut Criterion) {
    use montecarlo::estimate::{
        BOOTSTRAP_RESAMPLES, NonFinitePolicy, UniformInterval, bootstrap_t_interval,
        replicated_with_means,
    };
    use montecarlo::qmc::{Sequence, Sobol, SobolScramble, replicate_seed};
    let run = |seed: u64| {
        let mut estimator = UniformInterval::new(0.0f64, 1.0, |x: f64| x.exp()).expect("valid");
        replicated_with_means(
            &mut estimator,
            |r| Sequence::strict(Sobol::new(SobolScramble::Owen, replicate_seed(seed, r))),
            128,
            128,
            NonFinitePolicy::Reject,
        )
        .expect("positive counts")
    };
    let means = run(2026).means;
    let mut group = c.benchmark_group("bootstrap");
    group.bench_function("bootstrap_t_128_replicates", |b| {
        b.iter(|| bootstrap_t_interval(black_box(&means), 0.95, BOOTSTRAP_RESAMPLES))
    });
    group.bench_function("replicated_128x128_exp", |b| {
        b.iter(|| black_box(run(black_box(2026)).report.estimate.value))
    });
    group.finish();
}

criterion_group!(benches, accumulate, bootstrap);
criterion_main!(benches);
