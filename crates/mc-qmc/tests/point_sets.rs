//! The PointSet contract for every point set in f32 and f64, value stability, the sequential
//! wrapper, stratification and Latin hypercube properties, and proptest properties.

use mc_core::{Float, UniformSource};
use mc_qmc::{
    Halton, HaltonScramble, Independent, Kronecker, LatinHypercube, OwenSobol, PointSet, QmcError,
    Sequence, Sobol, SobolScramble, Stratified,
};
use proptest::prelude::*;

/// Edge indices and dimensions inside the limits are Ok and in [0, 1); just outside, the
/// matching error.
fn check_contract<F: Float, P: PointSet<F>>(set: &P, name: &str) {
    let last_index = set.index_limit().map_or(u64::MAX, |limit| limit - 1);
    let last_dimension = set.dimension_limit().map_or(u32::MAX, |limit| limit - 1);
    for index in [
        0,
        1.min(last_index),
        last_index / 2,
        last_index.saturating_sub(1),
        last_index,
    ] {
        for dimension in [0, 1.min(last_dimension), last_dimension / 2, last_dimension] {
            let x = set.sample(index, dimension);
            let x = x.unwrap_or_else(|e| panic!("{name} ({index}, {dimension}): {e}"));
            assert!(
                x >= F::ZERO && x < F::ONE,
                "{name} ({index}, {dimension}) = {x}"
            );
            // Pure function of its arguments.
            assert_eq!(set.sample(index, dimension), Ok(x));
        }
    }
    if let Some(limit) = set.index_limit() {
        assert_eq!(
            set.sample(limit, 0),
            Err(QmcError::IndexOutOfRange {
                index: limit,
                limit
            }),
            "{name}"
        );
    }
    if let Some(limit) = set.dimension_limit() {
        assert_eq!(
            set.sample(0, limit),
            Err(QmcError::DimensionOutOfRange {
                dimension: limit,
                limit
            }),
            "{name}"
        );
    }
}

fn contract_for<F: Float>() {
    for seed in [0u64, 1, u64::MAX] {
        for scramble in [
            SobolScramble::None,
            SobolScramble::DigitalShift,
            SobolScramble::Owen,
        ] {
            check_contract::<F, _>(&Sobol::new(scramble, seed), "Sobol");
        }
        check_contract::<F, _>(&OwenSobol::new(seed), "OwenSobol");
        for scramble in [
            HaltonScramble::None,
            HaltonScramble::DigitPermutation,
            HaltonScramble::Owen,
        ] {
            check_contract::<F, _>(&Halton::new(scramble, seed), "Halton");
        }
        check_contract::<F, _>(&Kronecker::roberts(1, seed).unwrap(), "R1");
        check_contract::<F, _>(&Kronecker::r2(seed), "R2");
        check_contract::<F, _>(&Kronecker::roberts(64, seed).unwrap(), "R64");
        for n in [1u32, 2, 3, 1000, u32::MAX] {
            check_contract::<F, _>(&Stratified::new_1d(n, seed).unwrap(), "Stratified 1D");
            check_contract::<F, _>(&LatinHypercube::new(n, seed).unwrap(), "LatinHypercube");
        }
        for (x, y) in [(1u32, 1u32), (1, 7), (3, 5), (65535, 65537)] {
            check_contract::<F, _>(&Stratified::new_2d(x, y, seed).unwrap(), "Stratified 2D");
        }
        check_contract::<F, _>(&Independent::new(seed), "Independent");
    }
}

#[test]
fn every_point_set_meets_the_contract_f32() {
    contract_for::<f32>();
}

#[test]
fn every_point_set_meets_the_contract_f64() {
    contract_for::<f64>();
}

#[test]
fn construction_errors_are_typed() {
    assert_eq!(Stratified::new_1d(0, 0), Err(QmcError::ZeroStrata));
    assert_eq!(Stratified::new_2d(0, 3, 0), Err(QmcError::ZeroStrata));
    assert_eq!(
        Stratified::new_2d(1 << 16, 1 << 16, 0),
        Err(QmcError::TooManyStrata {
            x: 1 << 16,
            y: 1 << 16
        })
    );
    assert_eq!(LatinHypercube::new(0, 0), Err(QmcError::ZeroStrata));
    assert_eq!(
        Kronecker::roberts(0, 0),
        Err(QmcError::InvalidDimensionCount {
            dimensions: 0,
            max: 64
        })
    );
    assert_eq!(
        Kronecker::roberts(65, 0),
        Err(QmcError::InvalidDimensionCount {
            dimensions: 65,
            max: 64
        })
    );
    assert!(Kronecker::from_alphas(&[], 0, true).is_err());
    // Display names the offending value.
    let message = format!(
        "{}",
        QmcError::IndexOutOfRange {
            index: 17,
            limit: 16
        }
    );
    assert!(message.contains("17") && message.contains("16"));
    let _: &dyn core::error::Error = &QmcError::ZeroStrata;
}

/// A point set's sample at (index, dimension) in f32 and in f64.
type SampleBoth = dyn Fn(u64, u32) -> (f32, f64);

/// Bit patterns of fixed (seed, index, dimension) samples: any change to a hash, a table or
/// a conversion shows up here.
fn stability_values() -> Vec<u64> {
    let mut out = Vec::new();
    let mut push = |x32: f32, x64: f64| {
        out.push(x32.to_bits() as u64);
        out.push(x64.to_bits());
    };
    let sets: Vec<Box<SampleBoth>> = vec![
        Box::new(|i, d| {
            let s = Sobol::new(SobolScramble::DigitalShift, 11);
            (s.sample(i, d).unwrap(), s.sample(i, d).unwrap())
        }),
        Box::new(|i, d| {
            let s = Sobol::new(SobolScramble::Owen, 11);
            (s.sample(i, d).unwrap(), s.sample(i, d).unwrap())
        }),
        Box::new(|i, d| {
            let s = OwenSobol::new(11);
            (s.sample(i, d).unwrap(), s.sample(i, d).unwrap())
        }),
        Box::new(|i, d| {
            let s = Halton::new(HaltonScramble::Owen, 11);
            (s.sample(i, d).unwrap(), s.sample(i, d).unwrap())
        }),
        Box::new(|i, d| {
            let s = Halton::new(HaltonScramble::DigitPermutation, 11);
            (s.sample(i, d).unwrap(), s.sample(i, d).unwrap())
        }),
        Box::new(|i, d| {
            let s = Kronecker::roberts(3, 11).unwrap();
            (s.sample(i, d).unwrap(), s.sample(i, d).unwrap())
        }),
        Box::new(|i, d| {
            let s = Stratified::new_2d(4, 4, 11).unwrap();
            (s.sample(i, d).unwrap(), s.sample(i, d).unwrap())
        }),
        Box::new(|i, d| {
            let s = LatinHypercube::new(16, 11).unwrap();
            (s.sample(i, d).unwrap(), s.sample(i, d).unwrap())
        }),
        Box::new(|i, d| {
            let s = Independent::new(11);
            (s.sample(i, d).unwrap(), s.sample(i, d).unwrap())
        }),
    ];
    for set in &sets {
        for (index, dimension) in [(0u64, 0u32), (1, 1), (13, 2)] {
            let (a, b) = set(index, dimension);
            push(a, b);
        }
    }
    out
}

/// Recorded from this implementation (f32 bits, f64 bits) per (set, index, dimension); one line
/// per set: xor Sobol, Owen Sobol, padded Owen Sobol, Owen Halton, permuted Halton, R3,
/// jittered 4×4, Latin hypercube 16, independent.
#[rustfmt::skip]
const EXPECTED: [u64; 54] = [
    0x3ec2dc80, 0x3fd85b900eebcae2, 0x3e0afcfc, 0x3fc15f9f937b2480, 0x3f3a18f7, 0x3fe7431ee32a2f46,
    0x3e174fa8, 0x3fc2e9f514f90678, 0x3e33d8d4, 0x3fc67b1ae8444c90, 0x3ebbbee4, 0x3fd777dcb4955a62,
    0x3b424e00, 0x3f6849df66074e00, 0x3f0c7c83, 0x3fe18f907168ed43, 0x3d834230, 0x3fb06846fa6d2630,
    0x3eb843a0, 0x3fd70874184d61e0, 0x3ee888d8, 0x3fdd111b19585b10, 0x3f729b8d, 0x3fee5371a7ce81f2,
    0x3e8f63e4, 0x3fd1ec7c84da8324, 0x3f6aa481, 0x3fed5490200b6e89, 0x3f5d86be, 0x3febb0d7d3afc087,
    0x3eff03d2, 0x3fdfe07a554dfe48, 0x3e7299d8, 0x3fce533b329bb4b4, 0x3e8e7efc, 0x3fd1cfdf9e212ba2,
    0x3c570151, 0x3f8ae02a38a9cb90, 0x3d71efc3, 0x3fae3df86b6efb14, 0x3ea27d8e, 0x3fd44fb1cfddf426,
    0x3e5cfe7a, 0x3fcb9fcf5f7e7708, 0x3d2f6f0e, 0x3fa5ede1c164b504, 0x3e328b66, 0x3fc6516cd960435e,
    0x3f2da132, 0x3fe84dc871d5b426, 0x3eb630d8, 0x3fec1c320d22cb8a, 0x3ee20b94, 0x3fc93e4cca5f9874,
];

#[test]
fn values_are_stable_for_fixed_seeds() {
    let values = stability_values();
    if values[..] != EXPECTED[..] {
        for chunk in values.chunks(6) {
            let line: Vec<String> = chunk.iter().map(|v| format!("0x{v:x}")).collect();
            println!("    {},", line.join(", "));
        }
    }
    assert_eq!(values[..], EXPECTED[..]);
}

#[test]
fn sequence_walks_dimensions_and_reports_errors() {
    let set = Sobol::new(SobolScramble::Owen, 3);
    let mut source = Sequence::new(set);
    source.start_sample(9);
    let a: f64 = source.next_1d();
    let [b, c]: [f64; 2] = source.next_2d();
    assert_eq!(a, set.sample_f::<f64>(9, 0).unwrap());
    assert_eq!(
        [b, c],
        [
            set.sample_f::<f64>(9, 1).unwrap(),
            set.sample_f::<f64>(9, 2).unwrap()
        ]
    );
    assert_eq!(source.dimension(), 3);
    source.skip_to_dimension(1023);
    let _: f32 = source.next_1d();
    assert_eq!(source.error(), None);
    let beyond: f32 = source.next_1d();
    assert!((0.0..1.0).contains(&beyond));
    assert_eq!(
        source.error(),
        Some(QmcError::DimensionOutOfRange {
            dimension: 1024,
            limit: 1024
        })
    );
    source.clear_error();
    source.start_sample(2);
    let _: f32 = source.next_1d();
    assert_eq!(source.error(), None);

    // Independent: the sequential source gives the random-access values, in f32 and f64.
    let mc = Independent::new(77);
    let mut sequential = mc.source();
    for index in [0u64, 5, u64::MAX] {
        sequential.start_sample(index);
        for dimension in 0..5 {
            let x: f32 = sequential.next_1d();
            assert_eq!(mc.sample(index, dimension), Ok(x));
        }
        sequential.start_sample(index);
        for dimension in 0..5 {
            let x: f64 = sequential.next_1d();
            assert_eq!(mc.sample(index, dimension), Ok(x));
        }
    }
}

fn stratification_for<F: Float>() {
    for seed in [0u64, 5] {
        // 1D: sample i of dimension 0 in stratum i; other dimensions a permutation of strata.
        for n in [1u32, 2, 7, 64, 1000] {
            let set = Stratified::new_1d(n, seed).unwrap();
            let lhs = LatinHypercube::new(n, seed).unwrap();
            for dimension in 0..4 {
                let mut seen = vec![false; n as usize];
                let mut seen_lhs = vec![false; n as usize];
                for i in 0..n {
                    let x: F = set.sample(i as u64, dimension).unwrap();
                    let stratum = (x.into_f64() * n as f64) as usize;
                    if dimension == 0 {
                        assert_eq!(stratum, i as usize);
                    }
                    assert!(!seen[stratum]);
                    seen[stratum] = true;
                    let y: F = lhs.sample(i as u64, dimension).unwrap();
                    let row = (y.into_f64() * n as f64) as usize;
                    assert!(!seen_lhs[row]);
                    seen_lhs[row] = true;
                }
            }
        }
        // 2D: every cell once per pair of dimensions.
        let (nx, ny) = (5u32, 3u32);
        let set = Stratified::new_2d(nx, ny, seed).unwrap();
        for pair in 0..3 {
            let mut seen = [false; 15];
            for i in 0..nx * ny {
                let [x, y]: [F; 2] = set.sample_2d(i as u64, 2 * pair).unwrap();
                let cell = (x.into_f64() * nx as f64) as usize
                    + nx as usize * (y.into_f64() * ny as f64) as usize;
                assert!(!seen[cell]);
                seen[cell] = true;
            }
        }
    }
}

#[test]
fn strata_hold_one_point_each_f32() {
    stratification_for::<f32>();
}

#[test]
fn strata_hold_one_point_each_f64() {
    stratification_for::<f64>();
}

#[test]
fn top_stratum_never_reaches_one() {
    // (n − 1 + ξ)/n rounds to 1 for ξ near 1 (pbrt's bug); here the result stays below 1.
    for n in [1u32, 3, 1000, 1 << 24, u32::MAX] {
        for seed in 0..2000u64 {
            let x: f32 = Stratified::new_1d(n, seed)
                .unwrap()
                .sample(n as u64 - 1, 1)
                .unwrap();
            assert!(x < 1.0);
            let y: f32 = LatinHypercube::new(n, seed).unwrap().sample(0, 0).unwrap();
            assert!(y < 1.0);
        }
    }
}

#[test]
fn kronecker_is_exact_fixed_point() {
    // x_i = s + i·α mod 1 in 64-bit fixed point: x_{i+j} = x_i + j·α exactly.
    let r2 = Kronecker::r2(1);
    let alpha = r2.alpha_fixed(0).unwrap();
    let x = r2.sample_fixed(u64::MAX - 3, 0).unwrap();
    let y = r2.sample_fixed(2, 0).unwrap();
    assert_eq!(x.wrapping_add(alpha.wrapping_mul(6)), y);
    // R2's α = (1/φ₂, 1/φ₂²) with φ₂ the plastic number.
    let phi = 1.324_717_957_244_746f64;
    assert!((alpha as f64 / 18_446_744_073_709_551_616.0 - 1.0 / phi).abs() <= 1e-15);
    let plain = Kronecker::from_alphas(&[0.25, 1.75], 0, false).unwrap();
    assert_eq!(plain.sample(3, 0), Ok(0.75f64));
    assert_eq!(plain.sample(3, 1), Ok(0.25f64));
}

proptest! {
    #[test]
    fn samples_are_in_the_unit_interval(seed: u64, index: u32, dimension in 0u32..1024) {
        let sets: [&dyn Fn() -> (f32, f64); 5] = [
            &|| (Sobol::new(SobolScramble::Owen, seed).sample_f(index, dimension).unwrap(),
                 Sobol::new(SobolScramble::Owen, seed).sample_f(index, dimension).unwrap()),
            &|| (OwenSobol::new(seed).sample_f(index, dimension), OwenSobol::new(seed).sample_f(index, dimension)),
            &|| (Halton::new(HaltonScramble::Owen, seed).sample(index as u64 * 7919, dimension).unwrap(),
                 Halton::new(HaltonScramble::Owen, seed).sample(index as u64 * 7919, dimension).unwrap()),
            &|| (Independent::new(seed).sample(index as u64, dimension).unwrap(),
                 Independent::new(seed).sample(index as u64, dimension).unwrap()),
            &|| (Kronecker::roberts(64, seed).unwrap().sample(index as u64, dimension % 64).unwrap(),
                 Kronecker::roberts(64, seed).unwrap().sample(index as u64, dimension % 64).unwrap()),
        ];
        for set in sets {
            let (single, double) = set();
            prop_assert!((0.0..1.0).contains(&single));
            prop_assert!((0.0..1.0).contains(&double));
        }
    }

    #[test]
    fn padded_sobol_f32_is_the_top_bits_of_its_u32(seed: u64, index: u32, dimension: u32) {
        let set = OwenSobol::new(seed);
        let bits = set.sample_u32(index, dimension);
        let single: f32 = set.sample_f(index, dimension);
        let double: f64 = set.sample_f(index, dimension);
        prop_assert_eq!(single as f64, (bits >> 8) as f64 / 16_777_216.0);
        prop_assert_eq!((double * 4_294_967_296.0) as u32, bits);
    }

    #[test]
    fn owen_halton_keeps_one_point_per_interval(seed: u64, start: u64) {
        // b^k consecutive indices: one per interval of length b^−k (base 3, k = 5).
        let start = start.min(u64::MAX - 243);
        let set = Halton::new(HaltonScramble::Owen, seed);
        let mut seen = [false; 243];
        for offset in 0..243 {
            let x: f64 = set.sample(start + offset, 1).unwrap();
            let cell = ((x * 243.0) as usize).min(242);
            seen[cell] = true;
        }
        let filled = seen.iter().filter(|&&s| s).count();
        // Rounding at a cell edge may move at most a point or two.
        prop_assert!(filled >= 241, "{filled} of 243 cells filled");
    }
}
