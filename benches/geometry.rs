//! Light-geometry warps of `montecarlo::hemisphere`, RNG included: our `Pcg32` uniforms through
//! `UniformTriangle` (barycentrics), `TriangleSurface`, `SphericalTriangle` (the octant, and a
//! light of about 5e-9 sr right above the point), `SphericalRectangle` (the unit square at
//! height 1, and one of about 4e-10 sr), `EqualAreaSphere` and `LatLong`. No peer: these are
//! timed on their own, per sample.
//!
//! Run: `cargo bench -p montecarlo-benches --bench geometry` (add `-- --warm-up-time 1
//! --measurement-time 2` for a quick run). Each iteration draws `DRAWS` samples and sums their
//! coordinates into one `black_box`ed value; time per sample = time per iteration / `DRAWS`.
//!
//! IDs: `<sampler>_<f32|f64>` in the group `geometry`; the parameters are in the module's
//! builders below.

use std::hint::black_box;

use criterion::measurement::WallTime;
use criterion::{BenchmarkGroup, Criterion, Throughput, criterion_group, criterion_main};
use montecarlo::Float;
use montecarlo::core::{Sampler, Vector3};
use montecarlo::hemisphere::{
    EqualAreaSphere, LatLong, SphericalRectangle, SphericalTriangle, TriangleSurface,
    UniformTriangle,
};
use montecarlo::rng::Pcg32;

const DRAWS: usize = 4096;

fn vector<F: Float>(x: f64, y: f64, z: f64) -> F::Vec3 {
    F::Vec3::new(F::from_f64(x), F::from_f64(y), F::from_f64(z))
}

/// Times `DRAWS` samples of a warp to directions (or points) per iteration, RNG included.
fn directions<F: Float, S: Sampler<F, Uniform = [F; 2], Point = F::Vec3>>(
    group: &mut BenchmarkGroup<'_, WallTime>,
    name: &str,
    sampler: &S,
) {
    group.bench_function(format!("{name}_{}", F::NAME), |b| {
        let mut rng = Pcg32::new(42, 54);
        b.iter(|| {
            let mut sum = F::ZERO;
            for _ in 0..DRAWS {
                let w = sampler.sample(rng.uniform_2d::<F>());
                sum += w.x() + w.y() + w.z();
            }
            black_box(sum)
        })
    });
}

fn geometry_for<F: Float>(group: &mut BenchmarkGroup<'_, WallTime>) {
    group.bench_function(format!("uniform_triangle_{}", F::NAME), |b| {
        let mut rng = Pcg32::new(42, 54);
        b.iter(|| {
            let mut sum = F::ZERO;
            for _ in 0..DRAWS {
                let barycentrics: [F; 3] = UniformTriangle.sample(rng.uniform_2d::<F>());
                sum += barycentrics[0] + barycentrics[1] + barycentrics[2];
            }
            black_box(sum)
        })
    });

    let surface = TriangleSurface::<F>::new(
        vector::<F>(0.0, 0.0, 0.0),
        vector::<F>(2.0, 0.0, 0.3),
        vector::<F>(0.5, 1.0, -0.2),
    )
    .expect("a triangle of positive area");
    directions(group, "triangle_surface", &surface);

    let octant = SphericalTriangle::<F>::new(
        vector::<F>(1.0, 0.0, 0.0),
        vector::<F>(0.0, 1.0, 0.0),
        vector::<F>(0.0, 0.0, 1.0),
    )
    .expect("the octant");
    directions(group, "spherical_triangle_octant", &octant);

    // About 5e-9 sr right above the point (the catalogue's tiny light).
    let small = SphericalTriangle::<F>::new(
        vector::<F>(1e-4, 0.0, 1.0),
        vector::<F>(0.0, 1e-4, 1.0),
        vector::<F>(0.0, 0.0, 1.0),
    )
    .expect("a small spherical triangle");
    directions(group, "spherical_triangle_small", &small);

    let square = SphericalRectangle::<F>::new(
        vector::<F>(-0.5, -0.5, 1.0),
        vector::<F>(1.0, 0.0, 0.0),
        vector::<F>(0.0, 1.0, 0.0),
    )
    .expect("the unit square at height 1");
    directions(group, "spherical_rectangle_unit", &square);

    // About 4e-10 sr right above the point (the catalogue's tiny light).
    let tiny = SphericalRectangle::<F>::new(
        vector::<F>(-1e-5, -1e-5, 1.0),
        vector::<F>(2e-5, 0.0, 0.0),
        vector::<F>(0.0, 2e-5, 0.0),
    )
    .expect("a tiny rectangle");
    directions(group, "spherical_rectangle_tiny", &tiny);

    directions::<F, _>(group, "equal_area_sphere", &EqualAreaSphere);
    directions(group, "lat_long", &LatLong::<F>::z_up());
}

fn geometry(c: &mut Criterion) {
    let mut group = c.benchmark_group("geometry");
    group.throughput(Throughput::Elements(DRAWS as u64));
    geometry_for::<f32>(&mut group);
    geometry_for::<f64>(&mut group);
    group.finish();
}

criterion_group!(benches, geometry);
criterion_main!(benches);
