//! Pcg32 uniforms against `rand_pcg::Pcg32` with `rand::distr::StandardUniform`, same profile.
//! Run: `cargo bench -p montecarlo-benches --bench rng`. Report the ratio ours/peer of time per sample.
//!
//! Groups and pairs (ours / peer, each in f32 and f64):
//! - `pcg32_uniform`: one uniform per call, summed (`ours_f32` / `rand_pcg_f32`, `ours_f64` /
//!   `rand_pcg_f64`).
//! - `pcg32_fill`: a 4096-slice filled with uniforms. `ours_f32`, `ours_f64`:
//!   `Pcg32::fill_uniform`; `ours_lanes_f32`, `ours_lanes_f64`: `Pcg32x4::fill_uniform`; both
//!   against `rand_pcg_f32`, `rand_pcg_f64` (a loop of `random()` into the slice, rand has no
//!   float `fill`). `ours_lanes_u32` / `rand_pcg_u32`: 32-bit words, `Pcg32x4::fill_u32`
//!   against `rng.fill(&mut [u32])`.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use rand::RngExt;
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

/// `b.iter` over `fill`, which fills the buffer in place.
fn fill_bench<T: Copy + Default>(
    group: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    id: &str,
    mut fill: impl FnMut(&mut [T]),
) {
    let mut buffer = vec![T::default(); DRAWS];
    group.bench_function(id, |b| {
        b.iter(|| {
            fill(&mut buffer);
            black_box(&mut buffer);
        })
    });
}

fn fills(c: &mut Criterion) {
    use montecarlo::rng::{Pcg32, Pcg32x4};

    let mut group = c.benchmark_group("pcg32_fill");
    group.throughput(Throughput::Elements(DRAWS as u64));

    let mut rng = Pcg32::new(42, 54);
    fill_bench::<f32>(&mut group, "ours_f32", |out| rng.fill_uniform(out));
    let mut rng = Pcg32x4::new(42, 54);
    fill_bench::<f32>(&mut group, "ours_lanes_f32", |out| rng.fill_uniform(out));
    let mut rng = rand_pcg::Pcg32::new(42, 54);
    fill_bench::<f32>(&mut group, "rand_pcg_f32", |out| {
        for x in out {
            *x = rng.random();
        }
    });

    let mut rng = Pcg32::new(42, 54);
    fill_bench::<f64>(&mut group, "ours_f64", |out| rng.fill_uniform(out));
    let mut rng = Pcg32x4::new(42, 54);
    fill_bench::<f64>(&mut group, "ours_lanes_f64", |out| rng.fill_uniform(out));
    let mut rng = rand_pcg::Pcg32::new(42, 54);
    fill_bench::<f64>(&mut group, "rand_pcg_f64", |out| {
        for x in out {
            *x = rng.random();
        }
    });

    let mut rng = Pcg32x4::new(42, 54);
    fill_bench::<u32>(&mut group, "ours_lanes_u32", |out| rng.fill_u32(out));
    let mut rng = rand_pcg::Pcg32::new(42, 54);
    fill_bench::<u32>(&mut group, "rand_pcg_u32", |out| rng.fill(out));
    group.finish();
}

criterion_group!(benches, uniforms, fills);
criterion_main!(benches);
