//! Scaling of `mc_estimate::parallel::estimate_parallel` over `estimate_chunked` (the same
//! chunks on one thread) for an integrand of about 100+ ns: the target is ≥ 1.8× on 2 cores.
//! Run: `cargo bench -p montecarlo-benches --bench parallel -- --warm-up-time 1 --measurement-time 5`.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use montecarlo::Pcg32;
use montecarlo::estimate::UniformInterval;
use montecarlo::estimate::parallel::{estimate_chunked, estimate_parallel};

const SAMPLES: u64 = 1 << 16;
const CHUNK: u64 = 1 << 11;

/// About 100–150 ns per call: a short chain of transcendental functions.
fn costly(x: f64) -> f64 {
    let mut y = x;
    for _ in 0..6 {
        y = (y + 0.5).sin().exp().ln_1p();
    }
    y
}

fn scaling(c: &mut Criterion) {
    let mut group = c.benchmark_group("parallel");
    group.throughput(Throughput::Elements(SAMPLES));
    group.sample_size(20);
    let make = || UniformInterval::new(0.0f64, 1.0, costly).expect("valid");
    let source = |chunk| Pcg32::from_seed_and_index(1, chunk);
    group.bench_function("chunked_one_thread", |b| {
        b.iter(|| black_box(estimate_chunked(make, source, SAMPLES, CHUNK).expect("valid")))
    });
    group.bench_function("parallel_all_threads", |b| {
        b.iter(|| black_box(estimate_parallel(make, source, SAMPLES, CHUNK).expect("valid")))
    });
    group.finish();
}

criterion_group!(benches, scaling);
criterion_main!(benches);
