//! Owen-scrambled Sobol against `sobol_burley` 0.5 (Burley 2020, the same construction: 4D
//! Sobol sets, index shuffle and per-dimension Laine–Karras scrambles), per coordinate and per
//! set of four. sobol_burley only produces f32, so our f64 output is timed against its f32.
//!
//! Also timed: the Joe–Kuo `Sobol` with `SobolScramble::Owen` (1024 dimensions, no padding),
//! per coordinate, against the same peer.
//!
//! Also timed, ours only: a `Sequence` over the Joe–Kuo Owen `Sobol` walked in order (the
//! stepped path) against random access to the same coordinates, and the adaptive RQMC run on
//! the 5-D continuous Genz integrand that the study's time target uses (16 scrambles, first
//! batch 16 points each, doubling, relative 95% half-width ≤ 10⁻³).
//!
//! Run: `cargo bench -p montecarlo-benches --bench sobol`. Report ours/peer per coordinate.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use mc_qmc::{OwenSobol, Sequence, Sobol, SobolScramble};
use montecarlo::UniformSource;
use montecarlo::estimate::{StoppingRule, UniformBox, run_replicated_until};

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

fn in_order(c: &mut Criterion) {
    let mut group = c.benchmark_group("sobol_in_order");
    const IN_ORDER_DIMENSIONS: u32 = 5;
    group.throughput(Throughput::Elements(u64::from(
        POINTS * IN_ORDER_DIMENSIONS,
    )));
    let set = Sobol::new(SobolScramble::Owen, u64::from(SEED));
    group.bench_function("ours_joe_kuo_owen_sequence_f64", |b| {
        b.iter(|| {
            let mut source = Sequence::new(black_box(set));
            let mut sum = 0.0f64;
            for i in 0..u64::from(POINTS) {
                source.start_sample(i);
                for _ in 0..IN_ORDER_DIMENSIONS {
                    let x: f64 = source.next_1d();
                    sum += x;
                }
            }
            black_box(sum)
        })
    });
    group.bench_function("ours_joe_kuo_owen_random_access_f64", |b| {
        b.iter(|| {
            let set = black_box(set);
            let mut sum = 0.0f64;
            for i in 0..POINTS {
                for d in 0..IN_ORDER_DIMENSIONS {
                    sum += set.sample_f::<f64>(i, d).unwrap();
                }
            }
            black_box(sum)
        })
    });
    group.finish();
}

/// The shifts wᵢ = 0.1 + 0.8·frac(0.5 + i·(√5 − 1)/2) of the study's Genz integrands.
fn genz_shifts() -> [f64; 5] {
    let golden = (5f64.sqrt() - 1.0) / 2.0;
    core::array::from_fn(|i| 0.1 + 0.8 * (0.5 + i as f64 * golden).fract())
}

fn adaptive(c: &mut Criterion) {
    let mut group = c.benchmark_group("sobol_adaptive_rqmc");
    group.sample_size(50);
    let mut rule = StoppingRule::new(0.0, 1e-3).expect("valid");
    rule.batch_size = 16;
    rule.max_samples = 1 << 22;
    let shifts = genz_shifts();
    // The 5-D continuous Genz integrand exp(−Σ cᵢ|xᵢ − wᵢ|) with cᵢ = 10/5.
    let continuous = move |x: &[f64; 5]| {
        let sum: f64 = x
            .iter()
            .zip(&shifts)
            .map(|(x, w)| 2.0 * (x - w).abs())
            .sum();
        (-sum).exp()
    };
    group.bench_function("genz_continuous_5d_16_scrambles", |b| {
        b.iter(|| {
            let mut estimator = UniformBox::new([0.0; 5], [1.0; 5], continuous).expect("valid");
            // The same seeds every iteration, so every iteration draws the same points.
            black_box(
                run_replicated_until(
                    &mut estimator,
                    |r| Sequence::new(Sobol::new(SobolScramble::Owen, 1000 + r)),
                    16,
                    &rule,
                )
                .expect("valid"),
            )
        })
    });
    group.finish();
}

criterion_group!(benches, per_coordinate, four_at_once, in_order, adaptive);
criterion_main!(benches);
