//! Inversion samplers of `montecarlo::inversion`, RNG included.
//!
//! - Normal variates against `rand_distr::StandardNormal` / `rand_distr::Normal` (ziggurat):
//!   our `Pcg32` uniform through `StandardNormal` and `Normal` (Φ⁻¹(u), by inversion) against
//!   `rand_pcg::Pcg32` through the ziggurat, scalar (group `normal_scalar`) and filling a slice
//!   (group `normal_batch`: our `fill_uniform` + `sample_slice` against one ziggurat draw per
//!   element). rand_distr's f32 normal is its f64 ziggurat rounded (one `next_u64` per try);
//!   ours in f32 takes one 32-bit uniform.
//! - Timed on their own (group `distributions`): `LogNormal` (μ = 0, σ = 0.5), `Logistic`
//!   (mean 0, scale 1), `TrimmedLogistic` (s = 0.5 on [−π, π], pbrt's hair azimuth),
//!   `IrregularPiecewiseLinear1D` (1024 nodes), `Bilinear`, `PiecewiseBilinear2D` (64 × 64
//!   nodes), `ConditionalBilinear2D` (one parameter, 8 slices of 32 × 32 nodes; once at a fixed
//!   parameter, once with the parameter drawn per sample so `at(θ)` is timed too) and
//!   `WeightedReservoir` (`add` with a weight and a decision uniform drawn per item, `merge`
//!   of reservoirs built before the timing, one decision uniform per merge).
//!
//! Run: `cargo bench -p montecarlo-benches --bench distributions` (add `-- --warm-up-time 1
//! --measurement-time 2` for a quick run). Each iteration draws `DRAWS` samples (`TABLE_DRAWS`
//! for the tables) and sums them into one `black_box`ed value; time per sample = time per
//! iteration / draws.
//!
//! IDs: in `normal_*`, `ours_*` is timed against the peer ID of the same precision in the same
//! group (`cargo xtask bench --peers` pairs them); in `distributions`, `<sampler>_<f32|f64>`.

use std::hint::black_box;

use criterion::measurement::WallTime;
use criterion::{BenchmarkGroup, Criterion, Throughput, criterion_group, criterion_main};
use montecarlo::Float;
use montecarlo::core::{Sampler, Vector2};
use montecarlo::inversion::{
    Bilinear, ConditionalBilinear2D, IrregularPiecewiseLinear1D, LogNormal, Logistic, Normal,
    PiecewiseBilinear2D, StandardNormal, TrimmedLogistic, WeightedReservoir,
};
use montecarlo::rng::Pcg32;
use rand::distr::Distribution;

const DRAWS: usize = 4096;
const TABLE_DRAWS: usize = 1024;

macro_rules! normal_pair {
    ($group:expr, $f:ty, $ours:literal, $ours_sampler:expr, $peer:literal, $peer_distr:expr) => {{
        $group.bench_function($ours, |b| {
            let mut rng = Pcg32::new(42, 54);
            let normal = $ours_sampler;
            b.iter(|| {
                let mut sum: $f = 0.0;
                for _ in 0..DRAWS {
                    sum += Sampler::<$f>::sample(&normal, rng.uniform::<$f>());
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

fn normal_scalar(c: &mut Criterion) {
    let mut group = c.benchmark_group("normal_scalar");
    group.throughput(Throughput::Elements(DRAWS as u64));
    normal_pair!(
        group,
        f32,
        "ours_standard_f32",
        StandardNormal,
        "rand_distr_standard_normal_f32",
        rand_distr::StandardNormal
    );
    normal_pair!(
        group,
        f64,
        "ours_standard_f64",
        StandardNormal,
        "rand_distr_standard_normal_f64",
        rand_distr::StandardNormal
    );
    normal_pair!(
        group,
        f32,
        "ours_mean1_sigma2_f32",
        Normal::<f32>::new(1.0, 2.0).unwrap(),
        "rand_distr_normal_f32",
        rand_distr::Normal::<f32>::new(1.0, 2.0).unwrap()
    );
    normal_pair!(
        group,
        f64,
        "ours_mean1_sigma2_f64",
        Normal::<f64>::new(1.0, 2.0).unwrap(),
        "rand_distr_normal_f64",
        rand_distr::Normal::<f64>::new(1.0, 2.0).unwrap()
    );
    group.finish();
}

macro_rules! batch_pair {
    ($group:expr, $f:ty, $ours:literal, $peer:literal) => {{
        $group.bench_function($ours, |b| {
            let mut rng = Pcg32::new(42, 54);
            let mut uniforms = vec![0.0 as $f; DRAWS];
            let mut out = vec![0.0 as $f; DRAWS];
            b.iter(|| {
                rng.fill_uniform::<$f>(&mut uniforms);
                Sampler::<$f>::sample_slice(&StandardNormal, &uniforms, &mut out)
                    .expect("slices of equal length");
                black_box(&mut out);
            })
        });
        $group.bench_function($peer, |b| {
            let mut rng = rand_pcg::Pcg32::new(42, 54);
            let mut out = vec![0.0 as $f; DRAWS];
            b.iter(|| {
                for x in out.iter_mut() {
                    *x = rand_distr::StandardNormal.sample(&mut rng);
                }
                black_box(&mut out);
            })
        });
    }};
}

fn normal_batch(c: &mut Criterion) {
    let mut group = c.benchmark_group("normal_batch");
    group.throughput(Throughput::Elements(DRAWS as u64));
    batch_pair!(
        group,
        f32,
        "ours_sample_slice_f32",
        "rand_distr_standard_normal_f32"
    );
    batch_pair!(
        group,
        f64,
        "ours_sample_slice_f64",
        "rand_distr_standard_normal_f64"
    );
    group.finish();
}

/// Times `DRAWS` samples of a 1D sampler per iteration, RNG included.
fn one_d<F: Float, S: Sampler<F, Uniform = F, Point = F>>(
    group: &mut BenchmarkGroup<'_, WallTime>,
    name: &str,
    sampler: &S,
    draws: usize,
) {
    group.throughput(Throughput::Elements(draws as u64));
    group.bench_function(format!("{name}_{}", F::NAME), |b| {
        let mut rng = Pcg32::new(42, 54);
        b.iter(|| {
            let mut sum = F::ZERO;
            for _ in 0..draws {
                sum += sampler.sample(rng.uniform::<F>());
            }
            black_box(sum)
        })
    });
}

/// Times `TABLE_DRAWS` samples of a 2D sampler per iteration, RNG included.
fn two_d<F: Float, S: Sampler<F, Uniform = [F; 2], Point = F::Vec2>>(
    group: &mut BenchmarkGroup<'_, WallTime>,
    name: &str,
    sampler: &S,
) {
    group.throughput(Throughput::Elements(TABLE_DRAWS as u64));
    group.bench_function(format!("{name}_{}", F::NAME), |b| {
        let mut rng = Pcg32::new(42, 54);
        b.iter(|| {
            let mut sum = F::ZERO;
            for _ in 0..TABLE_DRAWS {
                let p = sampler.sample(rng.uniform_2d::<F>());
                sum += p.x() + p.y();
            }
            black_box(sum)
        })
    });
}

/// Node values in [0.01, 1.01), the same for every run.
fn values<F: Float>(n: usize) -> Vec<F> {
    let mut rng = Pcg32::new(7, 11);
    (0..n)
        .map(|_| rng.uniform::<F>() + F::from_f64(0.01))
        .collect()
}

fn reservoirs_for<F: Float>(group: &mut BenchmarkGroup<'_, WallTime>) {
    group.throughput(Throughput::Elements(DRAWS as u64));
    group.bench_function(format!("weighted_reservoir_add_{}", F::NAME), |b| {
        let mut rng = Pcg32::new(42, 54);
        b.iter(|| {
            let mut reservoir = WeightedReservoir::<u32, F>::new();
            for item in 0..DRAWS as u32 {
                let weight = rng.uniform::<F>();
                reservoir
                    .add(item, weight, rng.uniform::<F>())
                    .expect("a finite weight");
            }
            black_box(reservoir.into_selected())
        })
    });

    // Reservoirs of four items each, built before the timing.
    let mut rng = Pcg32::new(7, 11);
    let others: Vec<WeightedReservoir<u32, F>> = (0..DRAWS as u32)
        .map(|k| {
            let mut reservoir = WeightedReservoir::new();
            for item in 0..4 {
                let weight = rng.uniform::<F>();
                reservoir
                    .add(4 * k + item, weight, rng.uniform::<F>())
                    .expect("a finite weight");
            }
            reservoir
        })
        .collect();
    group.bench_function(format!("weighted_reservoir_merge_{}", F::NAME), |b| {
        let mut rng = Pcg32::new(42, 54);
        b.iter(|| {
            let mut reservoir = WeightedReservoir::<u32, F>::new();
            for &other in black_box(&others) {
                reservoir
                    .merge(other, rng.uniform::<F>())
                    .expect("a finite weight sum");
            }
            black_box(reservoir.into_selected())
        })
    });
}

fn distributions_for<F: Float>(group: &mut BenchmarkGroup<'_, WallTime>) {
    let log_normal = LogNormal::<F>::new(F::ZERO, F::HALF).expect("σ > 0");
    one_d(group, "log_normal", &log_normal, DRAWS);
    let logistic = Logistic::<F>::new(F::ZERO, F::ONE).expect("scale > 0");
    one_d(group, "logistic", &logistic, DRAWS);
    let trimmed = TrimmedLogistic::<F>::new(F::HALF, -F::PI, F::PI).expect("s > 0, min < max");
    one_d(group, "trimmed_logistic", &trimmed, DRAWS);

    // 1024 nodes at gaps in [0.1, 1.1).
    let nodes = 1024;
    let mut x = F::ZERO;
    let positions: Vec<F> = values::<F>(nodes)
        .into_iter()
        .map(|gap| {
            x += gap + F::from_f64(0.09);
            x
        })
        .collect();
    let mut rng = Pcg32::new(3, 5);
    let node_values: Vec<F> = (0..nodes)
        .map(|_| rng.uniform::<F>() + F::from_f64(0.01))
        .collect();
    let irregular = IrregularPiecewiseLinear1D::<F>::new(&positions, &node_values)
        .expect("increasing positions, positive values");
    one_d(
        group,
        "irregular_piecewise_linear_1024",
        &irregular,
        TABLE_DRAWS,
    );

    let bilinear = Bilinear::<F>::new([1.0, 2.0, 0.5, 3.0].map(F::from_f64)).expect("corners ≥ 0");
    two_d(group, "bilinear", &bilinear);

    let table =
        PiecewiseBilinear2D::<F>::new(&values::<F>(64 * 64), 64, 64, [F::ZERO; 2], [F::ONE; 2])
            .expect("a 64 × 64 table");
    two_d(group, "piecewise_bilinear_64x64", &table);

    let slices = 8;
    let parameters: Vec<F> = (0..slices).map(|k| F::from_f64(k as f64)).collect();
    let conditional = ConditionalBilinear2D::<F, 1>::new(
        &values::<F>(32 * 32 * slices),
        32,
        32,
        [F::ZERO; 2],
        [F::ONE; 2],
        [&parameters],
    )
    .expect("8 slices of 32 × 32");
    two_d(
        group,
        "conditional_bilinear_32x32x8_fixed",
        &conditional.at([F::from_f64(3.3)]),
    );
    group.throughput(Throughput::Elements(TABLE_DRAWS as u64));
    group.bench_function(
        format!("conditional_bilinear_32x32x8_per_sample_{}", F::NAME),
        |b| {
            let mut rng = Pcg32::new(42, 54);
            let top = F::from_f64((slices - 1) as f64);
            b.iter(|| {
                let mut sum = F::ZERO;
                for _ in 0..TABLE_DRAWS {
                    let theta = rng.uniform::<F>() * top;
                    let p = Sampler::sample(&conditional.at([theta]), rng.uniform_2d::<F>());
                    sum += p.x() + p.y();
                }
                black_box(sum)
            })
        },
    );

    reservoirs_for::<F>(group);
}

fn distributions(c: &mut Criterion) {
    let mut group = c.benchmark_group("distributions");
    distributions_for::<f32>(&mut group);
    distributions_for::<f64>(&mut group);
    group.finish();
}

criterion_group!(benches, normal_scalar, normal_batch, distributions);
criterion_main!(benches);
