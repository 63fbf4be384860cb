//! Owen-scrambled Sobol against `sobol_burley` 0.5 (Burley 2020, the same construction: 4D
//! Sobol sets, index shuffle and per-dimension Laine–Karras scrambles), per coordinate and per
//! set of four. sobol_burley only produces f32, so our f64 output is timed against its f32.
//!
//! Also timed: the Joe–Kuo `Sobol` with `SobolScramble::Owen` (1024 dimensions, no padding),
//! per coordinate, against the same peer.
//!
//! Run: `cargo bench -p montecarlo-benches --bench sobol`. Report ours/peer per coordinate.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use mc_qmc::{OwenSobol, Sobol, SobolScramble};

/// Points per iteration; each point is read in DIMENSIONS coordinates.
const POINTS: u32 = 1024;
const DIMENSIONS: u32 = 8;
const SEED: u32 = 0x1234_5678;

macro_rules! per_coordinate_ours {
    ($group:expr, $name:expr, $f:ty, $sampler:expr, $call:ident $(, $unwrap:ident)?) => {{
        let sampler = $sampler;
        $group.bench_function($name, |b| {
            b.iter(|| {
                let mut sum: $f = 0.0;
                for i in 0..POINTS {
                    for d in 0..DIMENSIONS {
                        sum += sampler.$call::<$f>(black_box(i), d)$(.$unwrap())?;
                    }
                }
                black_box(sum)
            })
        });
    }};
}

fn per_coordinate(c: &mut Criterion) {
    let mut group = c.benchmark_group("sobol_per_coordinate");
    group.throughput(Throughput::Elements(u64::from(POINTS * DIMENSIONS)));
    per_coordinate_ours!(
        group,
        "ours_owen_sobol_f32",
        f32,
        OwenSobol::new(u64::from(SEED)),
        sample_f
    );
    per_coordinate_ours!(
        group,
        "ours_owen_sobol_f64",
        f64,
        OwenSobol::new(u64::from(SEED)),
        sample_f
    );
    per_coordinate_ours!(
        group,
        "ours_joe_kuo_owen_f32",
        f32,
        Sobol::new(SobolScramble::Owen, u64::from(SEED)),
        sample_f,
        unwrap
    );
    per_coordinate_ours!(
        group,
        "ours_joe_kuo_owen_f64",
        f64,
        Sobol::new(SobolScramble::Owen, u64::from(SEED)),
        sample_f,
        unwrap
    );
    group.bench_function("sobol_burley_sample_f32", |b| {
        b.iter(|| {
            let mut sum = 0.0f32;
            for i in 0..POINTS {
                for d in 0..DIMENSIONS {
                    sum += sobol_burley::sample(black_box(i), d, SEED);
                }
            }
            black_box(sum)
        })
    });
    group.finish();
}

fn four_at_once(c: &mut Criterion) {
    let mut group = c.benchmark_group("sobol_4d");
    group.throughput(Throughput::Elements(u64::from(POINTS * DIMENSIONS)));
    macro_rules! ours {
        ($name:literal, $f:ty) => {
            group.bench_function($name, |b| {
                let sampler = OwenSobol::new(u64::from(SEED));
                b.iter(|| {
                    let mut sum: $f = 0.0;
                    for i in 0..POINTS {
                        for set in 0..DIMENSIONS / 4 {
                            let x = sampler.sample_4d::<$f>(black_box(i), set);
                            sum += x[0] + x[1] + x[2] + x[3];
                        }
                    }
                    black_box(sum)
                })
            });
        };
    }
    ours!("ours_owen_sobol_4d_f32", f32);
    ours!("ours_owen_sobol_4d_f64", f64);
    group.bench_function("sobol_burley_sample_4d_f32", |b| {
        b.iter(|| {
            let mut sum = 0.0f32;
            for i in 0..POINTS {
                for set in 0..DIMENSIONS / 4 {
                    let x = sobol_burley::sample_4d(black_box(i), set, SEED);
                    sum += x[0] + x[1] + x[2] + x[3];
                }
            }
            black_box(sum)
        })
    });
    group.finish();
}

criterion_group!(benches, per_coordinate, four_at_once);
criterion_main!(benches);
