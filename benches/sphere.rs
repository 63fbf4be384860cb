//! Direction warps against `rand_distr::UnitSphere` (Marsaglia's rejection method), RNG
//! included: our `Pcg32` uniforms through `UniformSphere` and `CosineHemisphere` (invertible
//! warps with a density) against `rand_pcg::Pcg32` through `UnitSphere`.
//!
//! Run: `cargo bench -p montecarlo-benches --bench sphere`. Report ours/peer per direction.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use montecarlo::hemisphere::{CosineHemisphere, UniformSphere};
use montecarlo::rng::Pcg32;
use rand::distr::Distribution;
use rand_distr::UnitSphere;

const DRAWS: usize = 4096;

macro_rules! sphere_for {
    ($group:expr, $f:ty) => {{
        $group.bench_function(concat!("ours_uniform_sphere_", stringify!($f)), |b| {
            let mut rng = Pcg32::new(42, 54);
            b.iter(|| {
                let mut sum: $f = 0.0;
                for _ in 0..DRAWS {
                    let w = UniformSphere.sample::<$f>(rng.uniform_2d());
                    sum += w.x + w.y + w.z;
                }
                black_box(sum)
            })
        });
        $group.bench_function(concat!("ours_cosine_hemisphere_", stringify!($f)), |b| {
            let mut rng = Pcg32::new(42, 54);
            b.iter(|| {
                let mut sum: $f = 0.0;
                for _ in 0..DRAWS {
                    let w = CosineHemisphere.sample::<$f>(rng.uniform_2d());
                    sum += w.x + w.y + w.z;
                }
                black_box(sum)
            })
        });
        $group.bench_function(concat!("rand_distr_unit_sphere_", stringify!($f)), |b| {
            let mut rng = rand_pcg::Pcg32::new(42, 54);
            b.iter(|| {
                let mut sum: $f = 0.0;
                for _ in 0..DRAWS {
                    let w: [$f; 3] = UnitSphere.sample(&mut rng);
                    sum += w[0] + w[1] + w[2];
                }
                black_box(sum)
            })
        });
    }};
}

fn directions(c: &mut Criterion) {
    let mut group = c.benchmark_group("sphere");
    group.throughput(Throughput::Elements(DRAWS as u64));
    sphere_for!(group, f32);
    sphere_for!(group, f64);
    group.finish();
}

criterion_group!(benches, directions);
criterion_main!(benches);
