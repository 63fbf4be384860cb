//! The shared per-index functions compute what the library's samplers compute, and the
//! non-allocating table lookup agrees with `PiecewiseConstant1D` on the same tables.

use mc_core::ulp::ulp_distance;
use mc_core::{Float, Sampler};
use mc_gpu_shared::{
    Exponential, OwenSobol, TableCdf, TableError, UniformCone, Vec3, block_sum, cone_direction,
    cosine_direction, exponential_sample, lighting_term, sobol_point, table_sample,
};
use mc_hemisphere::CosineHemisphere;
use mc_inversion::{DiscreteSampler, PiecewiseConstant1D};

const INDICES: u32 = 2048;

/// The normalized CDF the host uploads (the runner's `cdf_from_weights`, repeated here so
/// that this crate's tests stand alone).
fn cdf_of(weights: &[f64]) -> Vec<f64> {
    let sum: f64 = weights.iter().fold(0.0, |acc, &w| acc + w);
    let mut running = 0.0;
    let mut cdf = vec![0.0];
    for &w in weights {
        running += w;
        cdf.push((running / sum).min(1.0));
    }
    *cdf.last_mut().unwrap() = 1.0;
    cdf
}

#[test]
fn sobol_points_are_the_samplers_dimensions_zero_and_one() {
    let points = OwenSobol::new(11);
    for i in 0..INDICES {
        let [x, y] = sobol_point(&points, i);
        let four: [f32; 4] = points.sample_4d(i, 0);
        assert_eq!(
            [x.to_bits(), y.to_bits()],
            [four[0].to_bits(), four[1].to_bits()]
        );
        assert!((0.0..1.0).contains(&x) && (0.0..1.0).contains(&y));
    }
    // Stratification: the first 2⁸ points put one point in each of the 16 × 16 cells.
    let mut cells = [0u32; 256];
    for i in 0..256 {
        let [x, y] = sobol_point(&points, i);
        cells[(x * 16.0) as usize * 16 + (y * 16.0) as usize] += 1;
    }
    assert!(cells.iter().all(|&c| c == 1), "{cells:?}");
}

#[test]
fn exponential_samples_are_the_exponentials() {
    let points = OwenSobol::new(12);
    let exponential = Exponential::<f32>::new(2.0).unwrap();
    for i in 0..INDICES {
        let u: f32 = points.sample_f(i, 0);
        let x = exponential_sample(&exponential, &points, i);
        assert_eq!(x.to_bits(), Sampler::sample(&exponential, u).to_bits());
        assert!(x >= 0.0 && x <= exponential.max_sample());
    }
}

#[test]
fn directions_are_the_warps() {
    let points = OwenSobol::new(13);
    let cone = UniformCone::<f32>::new(0.5).unwrap();
    for i in 0..INDICES {
        let u = sobol_point(&points, i);
        let w = cosine_direction(&points, i);
        let expected: Vec3 = Sampler::<f32>::sample(&CosineHemisphere, u);
        assert_eq!(w.map(f32::to_bits), expected.to_array().map(f32::to_bits));
        assert!(w[2] >= 0.0);
        let c = cone_direction(&cone, &points, i);
        assert_eq!(
            c.map(f32::to_bits),
            Sampler::sample(&cone, u).to_array().map(f32::to_bits)
        );
        assert!(cone.contains(Vec3::from_array(c)));
    }
}

#[test]
fn a_lighting_term_is_pi_times_the_sky_radiance_of_the_cosine_direction() {
    let points = OwenSobol::new(14);
    let mut terms = Vec::new();
    for i in 0..INDICES {
        let w = cosine_direction(&points, i);
        let term = lighting_term(&points, i);
        // DirectLighting's cosine strategy: L cos θ / (cos θ/π) = π·L, in f64.
        let expected = if w[2] > 0.0 {
            core::f64::consts::PI * f64::from(1.0 + w[2])
        } else {
            0.0
        };
        assert_eq!(term.to_bits(), expected.to_bits(), "index {i}");
        terms.push(term);
    }
    // The block sum is the left-to-right sum.
    let mut running = 0.0;
    for &t in &terms[..256] {
        running += t;
    }
    assert_eq!(block_sum(&terms[..256]).to_bits(), running.to_bits());
    let mean = block_sum(&terms) / f64::from(INDICES);
    assert!(
        (mean - mc_gpu_shared::SKY_IRRADIANCE).abs() <= 1e-3,
        "{mean}"
    );
}

/// The tables both lookups are checked on: flat, with zero bins (first, inner, last), steep,
/// a single bin, and an asymmetric domain.
fn tables() -> Vec<(Vec<f64>, f32, f32)> {
    vec![
        (vec![1.0; 8], 0.0, 1.0),
        (vec![0.0, 1.0, 0.0, 0.0, 3.0, 2.0, 0.0], -1.0, 3.0),
        ((0..100).map(|i| f64::from(i * i)).collect(), -67.0, -1.2),
        (vec![5.0], 2.0, 2.5),
        (
            (0..64)
                .map(|i| {
                    if i % 4 == 3 {
                        0.0
                    } else {
                        1.0 + f64::from(i % 7) * 0.5
                    }
                })
                .collect(),
            -1.0,
            3.0,
        ),
    ]
}

#[test]
fn the_table_lookup_is_piecewise_constant_1d_bit_for_bit() {
    // A regular grid, the edges, and 20 000 uniforms from a fixed LCG (all 24 bits random).
    let mut uniforms: Vec<f32> = (0..4096).map(|k| k as f32 / 4096.0).collect();
    uniforms.extend([0.0, f32::ONE_MINUS_EPSILON, 1e-30, 0.5f32.next_down(), 0.25]);
    let mut state = 0x2026_1215_u64;
    for _ in 0..20_000 {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        uniforms.push(f32::from_canonical_u32((state >> 32) as u32));
    }
    for (weights, min, max) in tables() {
        let cdf = cdf_of(&weights);
        let table = TableCdf::new(&cdf, min, max).unwrap();
        let weights32: Vec<f32> = weights.iter().map(|&w| w as f32).collect();
        let library = PiecewiseConstant1D::<f32>::new(&weights32, min, max).unwrap();
        assert_eq!(table.bin_count(), library.bin_count());
        for &u in &uniforms {
            let x = table.sample(u);
            let expected = Sampler::sample(&library, u);
            // The same value as the library's (the same CDF, bin search, edge and rounding
            // arithmetic), hence the same bin, never an empty one, inside the domain.
            assert_eq!(
                x.to_bits(),
                expected.to_bits(),
                "u = {u}: {x} vs {expected} ({} ulps)",
                ulp_distance(x, expected)
            );
            let bin = DiscreteSampler::sample_discrete(&library, u).index;
            assert!(weights[bin] > 0.0);
            assert_eq!(library.bin_of(x), bin, "u = {u}: x = {x}");
            assert!(x >= min && x <= max);
        }
    }
}

#[test]
fn table_samples_use_dimension_zero() {
    let cdf = cdf_of(&[1.0, 0.0, 3.0]);
    let table = TableCdf::new(&cdf, 0.0, 3.0).unwrap();
    let points = OwenSobol::new(15);
    for i in 0..INDICES {
        let u: f32 = points.sample_f(i, 0);
        let x = table_sample(&table, &points, i);
        assert_eq!(x.to_bits(), table.sample(u).to_bits());
        assert!(
            !(1.0..2.0).contains(&x),
            "the empty bin [1, 2) holds nothing: {x}"
        );
    }
}

#[test]
fn table_views_refuse_what_is_not_a_cdf() {
    assert_eq!(
        TableCdf::new(&[0.0], 0.0, 1.0),
        Err(TableError::TooShort { len: 1 })
    );
    assert_eq!(
        TableCdf::new(&[0.1, 1.0], 0.0, 1.0),
        Err(TableError::NotACdf {
            index: 0,
            value: 0.1
        })
    );
    assert_eq!(
        TableCdf::new(&[0.0, 0.6, 0.5, 1.0], 0.0, 1.0),
        Err(TableError::NotACdf {
            index: 2,
            value: 0.5
        })
    );
    assert_eq!(
        TableCdf::new(&[0.0, 0.5, 0.9], 0.0, 1.0),
        Err(TableError::NotACdf {
            index: 2,
            value: 0.9
        })
    );
    assert!(matches!(
        TableCdf::new(&[0.0, f64::NAN, 1.0], 0.0, 1.0),
        Err(TableError::NotACdf { index: 1, .. })
    ));
    assert_eq!(
        TableCdf::new(&[0.0, 1.0], 1.0, 1.0),
        Err(TableError::InvalidDomain { min: 1.0, max: 1.0 })
    );
    assert!(TableCdf::new(&[0.0, 1.0], f32::NAN, 1.0).is_err());
    // Out-of-range uniforms still land in a bin of positive mass.
    let cdf = cdf_of(&[0.0, 1.0, 0.0]);
    let table = TableCdf::new(&cdf, 0.0, 3.0).unwrap();
    for u in [-1.0, 1.0, 2.0, f32::NAN, f32::INFINITY] {
        let x = table.sample(u);
        assert!((1.0..=2.0).contains(&x), "u = {u}: {x}");
    }
}
