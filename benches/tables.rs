//! Tabulated discrete sampling against rand's weighted samplers, same RNG stream class:
//! - `AliasTable` build and sample at N = 16, 1024, 10⁶ against
//!   `rand_distr::weighted::WeightedAliasIndex`;
//! - `PiecewiseConstant1D` sample (guide table) at N = 10⁶ against
//!   `rand::distr::weighted::WeightedIndex` (binary search over the cumulative weights).
//!
//! Run: `cargo bench -p montecarlo-benches --bench tables`. Report ours/peer per build or draw.
//!
//! `WeightedAliasIndex::new` takes its weights by value, so its build is timed with
//! `iter_batched` (the copy of the weights in the untimed setup); ours borrows a slice.

use std::hint::black_box;

use criterion::{BatchSize, BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use montecarlo::core::Sampler;
use montecarlo::inversion::{AliasTable, PiecewiseConstant1D};
use montecarlo::rng::Pcg32;
use rand::distr::Distribution;
use rand::distr::weighted::WeightedIndex;
use rand_distr::weighted::WeightedAliasIndex;

const DRAWS: usize = 4096;
const SIZES: [usize; 3] = [16, 1024, 1_000_000];

/// Positive weights in [0.01, 1.01), the same values for us and the peer.
fn weights<F: montecarlo::Float>(n: usize) -> Vec<F> {
    let mut rng = Pcg32::new(7, 11);
    (0..n)
        .map(|_| rng.uniform::<F>() + F::from_f64(0.01))
        .collect()
}

macro_rules! alias_for {
    ($c:expr, $f:ty) => {{
        let mut build = $c.benchmark_group(concat!("alias_build_", stringify!($f)));
        for n in SIZES {
            if n >= 1_000_000 {
                build.sample_size(10);
            } else {
                build.sample_size(50);
            }
            build.throughput(Throughput::Elements(n as u64));
            let w = weights::<$f>(n);
            build.bench_with_input(BenchmarkId::new("ours", n), &w, |b, w| {
                b.iter(|| black_box(AliasTable::<$f>::new(black_box(w)).unwrap()))
            });
            build.bench_with_input(BenchmarkId::new("rand_distr", n), &w, |b, w| {
                b.iter_batched(
                    || w.clone(),
                    |w| black_box(WeightedAliasIndex::<$f>::new(w).unwrap()),
                    BatchSize::LargeInput,
                )
            });
        }
        build.finish();

        let mut sample = $c.benchmark_group(concat!("alias_sample_", stringify!($f)));
        sample.throughput(Throughput::Elements(DRAWS as u64));
        for n in SIZES {
            let w = weights::<$f>(n);
            let ours = AliasTable::<$f>::new(&w).unwrap();
            let peer = WeightedAliasIndex::<$f>::new(w).unwrap();
            sample.bench_function(BenchmarkId::new("ours", n), |b| {
                let mut rng = Pcg32::new(42, 54);
                b.iter(|| {
                    let mut sum = 0usize;
                    for _ in 0..DRAWS {
                        sum = sum.wrapping_add(Sampler::sample(&ours, rng.uniform::<$f>()));
                    }
                    black_box(sum)
                })
            });
            sample.bench_function(BenchmarkId::new("rand_distr", n), |b| {
                let mut rng = rand_pcg::Pcg32::new(42, 54);
                b.iter(|| {
                    let mut sum = 0usize;
                    for _ in 0..DRAWS {
                        sum = sum.wrapping_add(peer.sample(&mut rng));
                    }
                    black_box(sum)
                })
            });
        }
        sample.finish();
    }};
}

fn alias(c: &mut Criterion) {
    alias_for!(c, f32);
    alias_for!(c, f64);
}

macro_rules! piecewise_for {
    ($c:expr, $f:ty) => {{
        let n = 1_000_000;
        let mut group = $c.benchmark_group(concat!("piecewise_constant_sample_", stringify!($f)));
        group.throughput(Throughput::Elements(DRAWS as u64));
        let w = weights::<$f>(n);
        let ours = PiecewiseConstant1D::<$f>::new(&w, 0.0, 1.0).unwrap();
        let peer = WeightedIndex::new(w.iter().copied()).unwrap();
        group.bench_function(BenchmarkId::new("ours_continuous", n), |b| {
            let mut rng = Pcg32::new(42, 54);
            b.iter(|| {
                let mut sum: $f = 0.0;
                for _ in 0..DRAWS {
                    sum += Sampler::sample(&ours, rng.uniform::<$f>());
                }
                black_box(sum)
            })
        });
        group.bench_function(BenchmarkId::new("ours_index", n), |b| {
            let mut rng = Pcg32::new(42, 54);
            b.iter(|| {
                let mut sum = 0usize;
                for _ in 0..DRAWS {
                    sum = sum.wrapping_add(ours.sample_discrete(rng.uniform::<$f>()).index);
                }
                black_box(sum)
            })
        });
        group.bench_function(BenchmarkId::new("rand_weighted_index", n), |b| {
            let mut rng = rand_pcg::Pcg32::new(42, 54);
            b.iter(|| {
                let mut sum = 0usize;
                for _ in 0..DRAWS {
                    sum = sum.wrapping_add(peer.sample(&mut rng));
                }
                black_box(sum)
            })
        });
        group.finish();
    }};
}

fn piecewise(c: &mut Criterion) {
    piecewise_for!(c, f32);
    piecewise_for!(c, f64);
}

criterion_group!(benches, alias, piecewise);
criterion_main!(benches);
