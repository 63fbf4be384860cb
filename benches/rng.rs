//! Pcg32 uniforms against `rand_pcg::Pcg32` with `rand::distr::StandardUniform`, same profile.
//! Run: `cargo bench -p montecarlo-benches --bench rng`. Report the ratio ours/peer of time per sample.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use rand::distr::{Distribution, StandardUniform};

const DRAWS: usize = 4096;

fn uniforms(c: &mut Criterion) {
    let mut group = c.benchmark_group("pcg32_uniform");
    group.throughput(Throughput::Elements(DRAWS as u64));

    group.bench_function("ours_f32", |b| {
        let mut rng = montecarlo::rng::Pcg32::new(42, 54);
        b.iter(|| {
            let mut sum = 0.0f32;
            for _ in 0..DRAWS {
                sum += rng.uniform::<f32>();
            }
            black_box(sum)
        })
    });
    group.bench_function("rand_pcg_f32", |b| {
        let mut rng = rand_pcg::Pcg32::new(42, 54);
        b.iter(|| {
            let mut sum = 0.0f32;
            for _ in 0..DRAWS {
                let x: f32 = StandardUniform.sample(&mut rng);
                sum += x;
            }
            black_box(sum)
        })
    });
    group.bench_function("ours_f64", |b| {
        let mut rng = montecarlo::rng::Pcg32::new(42, 54);
        b.iter(|| {
            let mut sum = 0.0f64;
            for _ in 0..DRAWS {
                sum += rng.uniform::<f64>();
            }
            black_box(sum)
        })
    });
    group.bench_function("rand_pcg_f64", |b| {
        let mut rng = rand_pcg::Pcg32::new(42, 54);
        b.iter(|| {
            let mut sum = 0.0f64;
            for _ in 0..DRAWS {
                let x: f64 = StandardUniform.sample(&mut rng);
                sum += x;
            }
            black_box(sum)
        })
    });
    group.finish();
}

criterion_group!(benches, uniforms);
criterion_main!(benches);
