//! Exponential variates against `rand_distr::Exp1` / `rand_distr::Exp` (ziggurat), RNG included:
//! our `Pcg32` uniform through `mc_inversion::Exponential` (−ln_1p(−u)/λ) against
//! `rand_pcg::Pcg32` through the ziggurat, scalar and filling a slice.
//! Run: `cargo bench -p montecarlo-benches --bench exponential`. Report ours/peer per sample.
//!
//! The batch form is our best batch path: fill a slice with uniforms, then map it with
//! `Sampler::sample_slice`. The peer fills its slice one ziggurat draw at a time.
//!
//! IDs: `ours_*` is timed against the peer ID of the same precision in the same group
//! (`cargo xtask bench --peers` pairs them).

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use montecarlo::core::Sampler;
use montecarlo::inversion::Exponential;
use montecarlo::rng::Pcg32;
use rand::distr::Distribution;
use rand_distr::{Exp, Exp1};

const DRAWS: usize = 4096;

macro_rules! scalar_pair {
    ($group:expr, $f:ty, $rate:expr, $ours:literal, $peer:literal, $peer_distr:expr) => {{
        $group.bench_function($ours, |b| {
            let mut rng = Pcg32::new(42, 54);
            let exponential = Exponential::<$f>::new($rate).unwrap();
            b.iter(|| {
                let mut sum: $f = 0.0;
                for _ in 0..DRAWS {
                    sum += Sampler::sample(&exponential, rng.uniform::<$f>());
                }
                black_box(sum)
            })
        });
        $group.bench_function($peer, |b| {
            let mut rng = rand_pcg::Pcg32::new(42, 54);
            let distribution = $peer_distr;
            b.iter(|| {
                let mut sum: $f = 0.0;
                for _ in 0..DRAWS {
                    let x: $f = distribution.sample(&mut rng);
                    sum += x;
                }
                black_box(sum)
            })
        });
    }};
}

fn scalar(c: &mut Criterion) {
    let mut group = c.benchmark_group("exponential_scalar");
    group.throughput(Throughput::Elements(DRAWS as u64));
    scalar_pair!(
        group,
        f32,
        1.0,
        "ours_rate1_f32",
        "rand_distr_exp1_f32",
        Exp1
    );
    scalar_pair!(
        group,
        f64,
        1.0,
        "ours_rate1_f64",
        "rand_distr_exp1_f64",
        Exp1
    );
    scalar_pair!(
        group,
        f32,
        2.5,
        "ours_rate2.5_f32",
        "rand_distr_exp_f32",
        Exp::<f32>::new(2.5).unwrap()
    );
    scalar_pair!(
        group,
        f64,
        2.5,
        "ours_rate2.5_f64",
        "rand_distr_exp_f64",
        Exp::<f64>::new(2.5).unwrap()
    );
    group.finish();
}

macro_rules! batch_pair {
    ($group:expr, $f:ty, $ours:literal, $peer:literal) => {{
        $group.bench_function($ours, |b| {
            let mut rng = Pcg32::new(42, 54);
            let exponential = Exponential::<$f>::new(1.0).unwrap();
            let mut uniforms = vec![0.0 as $f; DRAWS];
            let mut out = vec![0.0 as $f; DRAWS];
            b.iter(|| {
                rng.fill_uniform::<$f>(&mut uniforms);
                Sampler::sample_slice(&exponential, &uniforms, &mut out)
                    .expect("slices of equal length");
                black_box(&mut out);
            })
        });
        $group.bench_function($peer, |b| {
            let mut rng = rand_pcg::Pcg32::new(42, 54);
            let mut out = vec![0.0 as $f; DRAWS];
            b.iter(|| {
                for x in out.iter_mut() {
                    *x = Exp1.sample(&mut rng);
                }
                black_box(&mut out);
            })
        });
    }};
}

fn batch(c: &mut Criterion) {
    let mut group = c.benchmark_group("exponential_batch");
    group.throughput(Throughput::Elements(DRAWS as u64));
    batch_pair!(group, f32, "ours_sample_slice_f32", "rand_distr_exp1_f32");
    batch_pair!(group, f64, "ours_sample_slice_f64", "rand_distr_exp1_f64");
    group.finish();
}

criterion_group!(benches, scalar, batch);
criterion_main!(benches);
