//! ns per coordinate: our Owen-scrambled Sobol against `sobol_burley` 0.5 (Burley 2020 with
//! Vegdahl's hash), one coordinate at a time and four at a time.
//!
//! Each benchmark computes 4096 points × 4 dimensions = 16384 coordinates (indices 0..4096,
//! within sobol_burley's 2¹⁶ limit), reported as elements, so ns/coordinate = time / 16384.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use mc_qmc::{OwenSobol, Sobol, SobolScramble};

const POINTS: u32 = 4096;
const COORDINATES: u64 = POINTS as u64 * 4;

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("owen_sobol_per_coordinate");
    group.throughput(Throughput::Elements(COORDINATES));

    group.bench_function("sobol_burley::sample f32", |b| {
        b.iter(|| {
            let mut sum = 0.0f32;
            for i in 0..POINTS {
                for d in 0..4 {
                    sum += sobol_burley::sample(black_box(i), d, black_box(7));
                }
            }
            sum
        })
    });
    group.bench_function("mc_qmc::OwenSobol::sample_f f32", |b| {
        let set = OwenSobol::new(black_box(7));
        b.iter(|| {
            let mut sum = 0.0f32;
            for i in 0..POINTS {
                for d in 0..4 {
                    sum += set.sample_f::<f32>(black_box(i), d);
                }
            }
            sum
        })
    });
    group.bench_function("sobol_burley::sample_4d f32", |b| {
        b.iter(|| {
            let mut sum = 0.0f32;
            for i in 0..POINTS {
                let p = sobol_burley::sample_4d(black_box(i), 0, black_box(7));
                sum += p[0] + p[1] + p[2] + p[3];
            }
            sum
        })
    });
    group.bench_function("mc_qmc::OwenSobol::sample_4d f32", |b| {
        let set = OwenSobol::new(black_box(7));
        b.iter(|| {
            let mut sum = 0.0f32;
            for i in 0..POINTS {
                let p = set.sample_4d::<f32>(black_box(i), 0);
                sum += p[0] + p[1] + p[2] + p[3];
            }
            sum
        })
    });
    group.bench_function("mc_qmc::OwenSobol::sample_f f64 (53 bits)", |b| {
        let set = OwenSobol::new(black_box(7));
        b.iter(|| {
            let mut sum = 0.0f64;
            for i in 0..POINTS {
                for d in 0..4 {
                    sum += set.sample_f::<f64>(black_box(i), d);
                }
            }
            sum
        })
    });
    group.bench_function("mc_qmc::OwenSobol::sample_4d f64 (53 bits)", |b| {
        let set = OwenSobol::new(black_box(7));
        b.iter(|| {
            let mut sum = 0.0f64;
            for i in 0..POINTS {
                let p = set.sample_4d::<f64>(black_box(i), 0);
                sum += p[0] + p[1] + p[2] + p[3];
            }
            sum
        })
    });
    group.bench_function("mc_qmc::Sobol Owen (full table, dims 0..4) f32", |b| {
        let set = Sobol::new(SobolScramble::Owen, black_box(7));
        b.iter(|| {
            let mut sum = 0.0f32;
            for i in 0..POINTS {
                for d in 0..4 {
                    sum += set.sample_f::<f32>(black_box(i), d).unwrap_or(0.0);
                }
            }
            sum
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
