//! Scattering lobes of `montecarlo::scatter`, RNG included: our `Pcg32` uniforms through
//! `GgxVisibleNormals` (α = 0.3, ωo = (0.6, 0, 0.8)): sample, sample with its pdf, and the
//! reflection `reflection()` built on it; `BeckmannVisibleNormals` (the same α and ωo),
//! `HenyeyGreenstein` (g = 0.7) and `VonMisesFisher` (κ = 50). Also the GGX densities alone:
//! `pdf` of the visible normals and of the reflection, at directions drawn before the timing.
//! No peer: these are timed on their own, per sample.
//!
//! Run: `cargo bench -p montecarlo-benches --bench lobes` (add `-- --warm-up-time 1
//! --measurement-time 2` for a quick run). Each iteration draws `DRAWS` samples (`BECKMANN_DRAWS`
//! for Beckmann, whose slope solver costs about a microsecond) and sums their coordinates into
//! one `black_box`ed value; time per sample = time per iteration / draws.
//!
//! IDs: `<lobe>_<f32|f64>` in the group `lobes`.

use std::hint::black_box;

use criterion::measurement::WallTime;
use criterion::{BenchmarkGroup, Criterion, Throughput, criterion_group, criterion_main};
use montecarlo::Float;
use montecarlo::core::{Sampler, Vector3};
use montecarlo::rng::Pcg32;
use montecarlo::scatter::{Beckmann, Ggx, HenyeyGreenstein, VonMisesFisher};

const DRAWS: usize = 4096;
const BECKMANN_DRAWS: usize = 256;

fn vector<F: Float>(x: f64, y: f64, z: f64) -> F::Vec3 {
    F::Vec3::new(F::from_f64(x), F::from_f64(y), F::from_f64(z))
}

/// Times `draws` samples of a lobe per iteration, RNG included.
fn lobe<F: Float, S: Sampler<F, Uniform = [F; 2], Point = F::Vec3>>(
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
                let w = sampler.sample(rng.uniform_2d::<F>());
                sum += w.x() + w.y() + w.z();
            }
            black_box(sum)
        })
    });
}

/// Times `DRAWS` evaluations of a density at points drawn from the sampler beforehand (no RNG
/// in the timing).
fn density<F: Float, S: Sampler<F, Uniform = [F; 2], Point = F::Vec3>>(
    group: &mut BenchmarkGroup<'_, WallTime>,
    name: &str,
    sampler: &S,
) {
    let mut rng = Pcg32::new(7, 11);
    let points: Vec<F::Vec3> = (0..DRAWS)
        .map(|_| sampler.sample(rng.uniform_2d::<F>()))
        .collect();
    group.throughput(Throughput::Elements(DRAWS as u64));
    group.bench_function(format!("{name}_{}", F::NAME), |b| {
        b.iter(|| {
            let mut sum = F::ZERO;
            for &w in black_box(&points) {
                sum += sampler.pdf(w);
            }
            black_box(sum)
        })
    });
}

fn lobes_for<F: Float>(group: &mut BenchmarkGroup<'_, WallTime>) {
    let wo = vector::<F>(0.6, 0.0, 0.8);
    let alpha = F::from_f64(0.3);
    let ggx = Ggx::isotropic(alpha)
        .and_then(|g| g.visible_normals(wo))
        .expect("a valid roughness and direction");
    lobe(group, "ggx_visible_normals", &ggx, DRAWS);
    group.throughput(Throughput::Elements(DRAWS as u64));
    group.bench_function(format!("ggx_visible_normals_with_pdf_{}", F::NAME), |b| {
        let mut rng = Pcg32::new(42, 54);
        b.iter(|| {
            let mut sum = F::ZERO;
            for _ in 0..DRAWS {
                let (m, pdf) = ggx.sample_with_pdf(rng.uniform_2d::<F>());
                sum += m.x() + m.y() + m.z() + pdf;
            }
            black_box(sum)
        })
    });
    density(group, "ggx_visible_normals_pdf", &ggx);
    let reflection = ggx.reflection();
    lobe(group, "ggx_reflection", &reflection, DRAWS);
    density(group, "ggx_reflection_pdf", &reflection);

    let beckmann = Beckmann::isotropic(alpha)
        .and_then(|b| b.visible_normals(wo))
        .expect("a valid roughness and direction");
    lobe(group, "beckmann_visible_normals", &beckmann, BECKMANN_DRAWS);

    let phase = HenyeyGreenstein::new(F::from_f64(0.7)).expect("|g| < 1");
    lobe(group, "henyey_greenstein_g0.7", &phase, DRAWS);

    let von_mises_fisher = VonMisesFisher::new(F::from_f64(50.0)).expect("0 ≤ κ ≤ 1e10");
    lobe(group, "von_mises_fisher_kappa50", &von_mises_fisher, DRAWS);
}

fn lobes(c: &mut Criterion) {
    let mut group = c.benchmark_group("lobes");
    lobes_for::<f32>(&mut group);
    lobes_for::<f64>(&mut group);
    group.finish();
}

criterion_group!(benches, lobes);
criterion_main!(benches);
