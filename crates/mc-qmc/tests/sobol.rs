//! Sobol: published reference values, the (0, m, 2)-net property, scrambles, 4D batches.

use mc_core::{Float, UniformSource};
use mc_qmc::{
    OwenSobol, PointSet, QmcError, SOBOL_DIMENSIONS, Sequence, SequenceCursor, Sobol, SobolScramble,
};

/// The largest m checked for the net property: all m ≤ 16 in release, m ≤ 12 in debug.
const MAX_M: u32 = if cfg!(debug_assertions) { 12 } else { 16 };

const DIMS: [u32; 9] = [0, 1, 2, 3, 4, 9, 99, 511, 1023];

/// scipy 1.17.1, `qmc.Sobol(d=1024, scramble=False, bits=32)`, `fast_forward(position)` then
/// `random(1)`, times 2³², for the dimensions in `DIMS`. scipy walks the sequence in Gray-code
/// order, so its point at position p is our point at index p ⊕ (p >> 1).
const SCIPY: [(u32, [u32; 9]); 8] = [
    (
        1,
        [
            0x80000000, 0x80000000, 0x80000000, 0x80000000, 0x80000000, 0x80000000, 0x80000000,
            0x80000000, 0x80000000,
        ],
    ),
    (
        2,
        [
            0xc0000000, 0x40000000, 0x40000000, 0x40000000, 0xc0000000, 0xc0000000, 0xc0000000,
            0xc0000000, 0xc0000000,
        ],
    ),
    (
        3,
        [
            0x40000000, 0xc0000000, 0xc0000000, 0xc0000000, 0x40000000, 0x40000000, 0x40000000,
            0x40000000, 0x40000000,
        ],
    ),
    (
        7,
        [
            0x20000000, 0xa0000000, 0x60000000, 0x20000000, 0x20000000, 0xe0000000, 0xa0000000,
            0x20000000, 0xa0000000,
        ],
    ),
    (
        100,
        [
            0x6a000000, 0x42000000, 0xc6000000, 0xba000000, 0xe2000000, 0xb2000000, 0xe2000000,
            0x86000000, 0xf2000000,
        ],
    ),
    (
        1000,
        [
            0x38400000, 0x18c00000, 0x84c00000, 0xad400000, 0x47c00000, 0x11c00000, 0x2fc00000,
            0x65400000, 0xb6c00000,
        ],
    ),
    (
        65535,
        [
            0x00010000, 0xffff0000, 0x90550000, 0xc3050000, 0x40bb0000, 0x29f50000, 0x79070000,
            0x36a10000, 0x75af0000,
        ],
    ),
    (
        1000003,
        [
            0x46c71000, 0x8fd9f000, 0x13f79000, 0x6b123000, 0xe0efd000, 0x01207000, 0x0cb2d000,
            0x8be87000, 0x0c80f000,
        ],
    ),
];

/// scipy's first 16 points (positions 0..16) of dimensions 0, 1, 2, 1023, times 2³².
const SCIPY_FIRST_16: [(u32, [u32; 16]); 4] = [
    (
        0,
        [
            0x00000000, 0x80000000, 0xc0000000, 0x40000000, 0x60000000, 0xe0000000, 0xa0000000,
            0x20000000, 0x30000000, 0xb0000000, 0xf0000000, 0x70000000, 0x50000000, 0xd0000000,
            0x90000000, 0x10000000,
        ],
    ),
    (
        1,
        [
            0x00000000, 0x80000000, 0x40000000, 0xc0000000, 0x60000000, 0xe0000000, 0x20000000,
            0xa0000000, 0x50000000, 0xd0000000, 0x10000000, 0x90000000, 0x30000000, 0xb0000000,
            0x70000000, 0xf0000000,
        ],
    ),
    (
        2,
        [
            0x00000000, 0x80000000, 0x40000000, 0xc0000000, 0xa0000000, 0x20000000, 0xe0000000,
            0x60000000, 0xf0000000, 0x70000000, 0xb0000000, 0x30000000, 0x50000000, 0xd0000000,
            0x10000000, 0x90000000,
        ],
    ),
    (
        1023,
        [
            0x00000000, 0x80000000, 0xc0000000, 0x40000000, 0xe0000000, 0x60000000, 0x20000000,
            0xa0000000, 0x10000000, 0x90000000, 0xd0000000, 0x50000000, 0xf0000000, 0x70000000,
            0x30000000, 0xb0000000,
        ],
    ),
];

fn gray(position: u32) -> u32 {
    position ^ (position >> 1)
}

#[test]
fn unscrambled_sobol_matches_scipy() {
    for (position, expected) in SCIPY {
        for (dimension, want) in DIMS.iter().zip(expected) {
            assert_eq!(
                Sobol::unscrambled_u32(gray(position), *dimension),
                Ok(want),
                "position {position}, dimension {dimension}"
            );
            let plain = Sobol::new(SobolScramble::None, 0);
            let x: f64 = plain.sample(gray(position) as u64, *dimension).unwrap();
            assert_eq!(x, want as f64 / 4_294_967_296.0);
        }
    }
    for (dimension, expected) in SCIPY_FIRST_16 {
        for (position, want) in expected.iter().enumerate() {
            assert_eq!(
                Sobol::unscrambled_u32(gray(position as u32), dimension),
                Ok(*want)
            );
        }
    }
}

/// Every elementary interval [a/2^k, (a+1)/2^k) × [b/2^(m−k), (b+1)/2^(m−k)) holds exactly one of
/// the points, for every k = 0..=m.
fn assert_net<F: Float>(points: &[[F; 2]], m: u32, what: &str) {
    let n = 1usize << m;
    assert_eq!(points.len(), n);
    let mut counts = vec![0u32; n];
    for k in 0..=m {
        counts.iter_mut().for_each(|c| *c = 0);
        for p in points {
            let x = p[0].into_f64();
            let y = p[1].into_f64();
            assert!(
                (0.0..1.0).contains(&x) && (0.0..1.0).contains(&y),
                "{what}: {x}, {y}"
            );
            let a = (x * (1u64 << k) as f64) as usize;
            let b = (y * (1u64 << (m - k)) as f64) as usize;
            counts[(a << (m - k)) | b] += 1;
        }
        assert!(
            counts.iter().all(|&c| c == 1),
            "{what}: m = {m}, k = {k}: not a (0, m, 2)-net"
        );
    }
}

fn nets_for<F: Float>() {
    let sets: [(&str, Sobol); 5] = [
        ("none", Sobol::new(SobolScramble::None, 0)),
        ("xor 1", Sobol::new(SobolScramble::DigitalShift, 1)),
        (
            "xor 2",
            Sobol::new(SobolScramble::DigitalShift, 0xdead_beef),
        ),
        ("owen 1", Sobol::new(SobolScramble::Owen, 1)),
        (
            "owen 2",
            Sobol::new(SobolScramble::Owen, 0x0123_4567_89ab_cdef),
        ),
    ];
    for m in 0..=MAX_M {
        for (name, set) in &sets {
            let points: Vec<[F; 2]> = (0..1u32 << m)
                .map(|i| [set.sample_f(i, 0).unwrap(), set.sample_f(i, 1).unwrap()])
                .collect();
            assert_net(&points, m, name);
        }
        for seed in [0u64, 77] {
            let padded = OwenSobol::new(seed);
            for first in [0u32, 4, 40] {
                let points: Vec<[F; 2]> = (0..1u32 << m)
                    .map(|i| [padded.sample_f(i, first), padded.sample_f(i, first + 1)])
                    .collect();
                assert_net(&points, m, "padded owen");
            }
        }
    }
}

#[test]
fn dimensions_0_and_1_are_0_m_2_nets_f32() {
    nets_for::<f32>();
}

#[test]
fn dimensions_0_and_1_are_0_m_2_nets_f64() {
    nets_for::<f64>();
}

#[test]
fn every_block_of_two_to_the_m_points_is_a_net() {
    // Also away from the start, near the end of the 2³² points.
    let owen = Sobol::new(SobolScramble::Owen, 3);
    for start in [1u32 << 20, u32::MAX - (1 << 10) + 1] {
        let points: Vec<[f64; 2]> = (0..1u32 << 10)
            .map(|i| {
                [
                    owen.sample_f(start + i, 0).unwrap(),
                    owen.sample_f(start + i, 1).unwrap(),
                ]
            })
            .collect();
        assert_net(&points, 10, "owen block");
    }
}

#[test]
fn scrambled_f32_is_the_f64_value_rounded_down() {
    // Same 32-bit integer underneath: f32 keeps its top 24 bits, f64 all 32 (and more).
    for scramble in [
        SobolScramble::None,
        SobolScramble::DigitalShift,
        SobolScramble::Owen,
    ] {
        let set = Sobol::new(scramble, 9);
        for (index, dimension) in [(0u32, 0u32), (1, 7), (12345, 100), (u32::MAX, 1023)] {
            let bits = set.sample_u32(index, dimension).unwrap();
            let single: f32 = set.sample_f(index, dimension).unwrap();
            let double: f64 = set.sample_f(index, dimension).unwrap();
            assert_eq!(single as f64, (bits >> 8) as f64 / 16_777_216.0);
            assert_eq!((double * 4_294_967_296.0) as u32, bits);
        }
    }
    // Unscrambled f64 is exactly x · 2⁻³².
    let plain = Sobol::new(SobolScramble::None, 0);
    let x: f64 = plain.sample_f(u32::MAX, 0).unwrap();
    assert_eq!(x, 1.0 - 2f64.powi(-32));
}

#[test]
fn randomized_f64_output_has_more_than_32_bits() {
    // Low 21 bits of the 53-bit fraction are random, not all zero.
    for set in [
        Sobol::new(SobolScramble::DigitalShift, 5),
        Sobol::new(SobolScramble::Owen, 5),
    ] {
        let mut low_bits_or = 0u64;
        for i in 0..64u32 {
            let x: f64 = set.sample_f(i, 2).unwrap();
            low_bits_or |= (x * 9_007_199_254_740_992.0) as u64 & ((1 << 21) - 1);
        }
        assert_ne!(low_bits_or, 0);
    }
}

#[test]
fn four_d_batches_match_single_coordinates() {
    for seed in [0u64, 1, u64::MAX] {
        let padded = OwenSobol::new(seed);
        for index in [0u32, 1, 2, 1000, u32::MAX] {
            for set in [0u32, 1, 17, u32::MAX / 4] {
                let batch32: [f32; 4] = padded.sample_4d(index, set);
                let batch64: [f64; 4] = padded.sample_4d(index, set);
                for lane in 0..4 {
                    assert_eq!(
                        batch32[lane],
                        padded.sample_f::<f32>(index, set * 4 + lane as u32)
                    );
                    assert_eq!(
                        batch64[lane],
                        padded.sample_f::<f64>(index, set * 4 + lane as u32)
                    );
                }
            }
        }
    }
}

#[test]
fn ranges_are_checked() {
    let set = Sobol::new(SobolScramble::Owen, 0);
    assert_eq!(
        PointSet::<f32>::sample(&set, 1 << 32, 0),
        Err(QmcError::IndexOutOfRange {
            index: 1 << 32,
            limit: 1 << 32
        })
    );
    assert_eq!(
        PointSet::<f64>::sample(&set, 0, SOBOL_DIMENSIONS),
        Err(QmcError::DimensionOutOfRange {
            dimension: 1024,
            limit: 1024
        })
    );
    assert!(PointSet::<f64>::sample(&set, u32::MAX as u64, SOBOL_DIMENSIONS - 1).is_ok());
    let padded = OwenSobol::new(0);
    assert!(PointSet::<f64>::sample(&padded, u64::MAX, 0).is_err());
    assert!(PointSet::<f64>::sample(&padded, u32::MAX as u64, u32::MAX).is_ok());
    assert_eq!(PointSet::<f64>::dimension_limit(&padded), None);
}

#[test]
fn seeds_decorrelate() {
    // Different seeds give different points, and the plain sequence ignores the seed.
    let a = Sobol::new(SobolScramble::Owen, 1);
    let b = PointSet::<f64>::reseeded(&a, 2);
    assert_ne!(a.sample_u32(5, 3), b.sample_u32(5, 3));
    let plain = Sobol::new(SobolScramble::None, 1);
    assert_eq!(
        plain.sample_u32(5, 3),
        PointSet::<f32>::reseeded(&plain, 2).sample_u32(5, 3)
    );
    assert_ne!(
        OwenSobol::new(1).sample_u32(5, 3),
        OwenSobol::new(2).sample_u32(5, 3)
    );
}

/// FNV-1a over the little-endian bytes of `x`.
fn fingerprint(hash: &mut u64, x: u64) {
    for byte in x.to_le_bytes() {
        *hash ^= u64::from(byte);
        *hash = hash.wrapping_mul(0x0100_0000_01b3);
    }
}

const FINGERPRINT_START: u64 = 0xcbf2_9ce4_8422_2325;

/// The indices and dimensions the fingerprints cover: a prefix, the edges of the index range,
/// the 16 dimensions with precomputed seeds and stepping, and some beyond.
fn fingerprint_grid() -> (Vec<u32>, Vec<u32>) {
    let indices = (0..256u32)
        .chain([
            1000,
            65535,
            65536,
            1 << 20,
            0x1234_5678,
            u32::MAX - 1,
            u32::MAX,
        ])
        .collect();
    let dimensions = (0..20).chain([99, 1023]).collect();
    (indices, dimensions)
}

#[test]
fn values_are_those_of_the_reference_implementation() {
    // Fingerprints of the values before seed caching, reversed tables and stepping were added
    // (the plain per-point evaluation): every later speed-up must keep every bit.
    let (indices, dimensions) = fingerprint_grid();
    let expected = [
        (SobolScramble::None, 0x05f0_14fb_12ff_5b61u64),
        (SobolScramble::DigitalShift, 0x5e5c_d450_9f65_b92d),
        (SobolScramble::Owen, 0xa068_ae3d_7f8d_0930),
    ];
    for (scramble, want) in expected {
        let set = Sobol::new(scramble, 7);
        let mut hash = FINGERPRINT_START;
        for &index in &indices {
            for &dimension in &dimensions {
                fingerprint(
                    &mut hash,
                    u64::from(set.sample_u32(index, dimension).unwrap()),
                );
                let single: f32 = set.sample_f(index, dimension).unwrap();
                fingerprint(&mut hash, u64::from(single.to_bits()));
                let double: f64 = set.sample_f(index, dimension).unwrap();
                fingerprint(&mut hash, double.to_bits());
            }
        }
        assert_eq!(hash, want, "{scramble:?}");
    }

    let padded = OwenSobol::new(7);
    let mut padded_dimensions = dimensions.clone();
    padded_dimensions.extend([u32::MAX - 3, u32::MAX]);
    let mut hash = FINGERPRINT_START;
    for &index in &indices {
        for &dimension in &padded_dimensions {
            fingerprint(&mut hash, u64::from(padded.sample_u32(index, dimension)));
            fingerprint(
                &mut hash,
                u64::from(padded.sample_f::<f32>(index, dimension).to_bits()),
            );
            fingerprint(
                &mut hash,
                padded.sample_f::<f64>(index, dimension).to_bits(),
            );
        }
        for set in [0u32, 1, 3, 4, 9, u32::MAX / 4] {
            let single: [f32; 4] = padded.sample_4d(index, set);
            for value in single {
                fingerprint(&mut hash, u64::from(value.to_bits()));
            }
            let double: [f64; 4] = padded.sample_4d(index, set);
            for value in double {
                fingerprint(&mut hash, value.to_bits());
            }
        }
    }
    assert_eq!(hash, 0xf5d0_62be_389e_158c, "OwenSobol");

    let mut hash = FINGERPRINT_START;
    let mut source = Sequence::new(Sobol::new(SobolScramble::Owen, 3));
    for index in (0..300u64).chain(100_000..100_010).chain(7..9) {
        source.start_sample(index);
        for _ in 0..20 {
            let x: f64 = source.next_1d();
            fingerprint(&mut hash, x.to_bits());
        }
    }
    assert_eq!(hash, 0xc0aa_26da_9654_6ae6, "Sequence");
}

/// Reads `dimensions` coordinates of each index from a sequence and compares them bit for bit
/// with random access.
fn assert_sequence_matches<F: Float>(
    source: &mut Sequence<Sobol>,
    set: &Sobol,
    indices: impl Iterator<Item = u64>,
    dimensions: u32,
) {
    for index in indices {
        source.start_sample(index);
        for dimension in 0..dimensions {
            let stepped: F = source.try_next_1d().unwrap();
            let direct: F = set.sample_f(index as u32, dimension).unwrap();
            assert!(
                stepped.into_f64().to_bits() == direct.into_f64().to_bits(),
                "{:?}: index {index}, dimension {dimension}",
                set.scramble()
            );
        }
    }
}

fn stepping_equals_random_access<F: Float>() {
    for scramble in [
        SobolScramble::None,
        SobolScramble::DigitalShift,
        SobolScramble::Owen,
    ] {
        let set = Sobol::new(scramble, 0x5eed);
        // The first 2¹⁶ points in order, in the 16 stepped dimensions and 4 beyond.
        let mut source = Sequence::new(set);
        assert_sequence_matches::<F>(&mut source, &set, 0..1 << 16, 20);
        // Seeks: forward, back, the same point twice, the end of the range, then in order again.
        assert_sequence_matches::<F>(&mut source, &set, (1 << 20)..(1 << 20) + 300, 20);
        assert_sequence_matches::<F>(&mut source, &set, [5, 5, 6, 3, 4].into_iter(), 20);
        let end = u64::from(u32::MAX);
        assert_sequence_matches::<F>(&mut source, &set, end - 300..=end, 20);
        assert_sequence_matches::<F>(&mut source, &set, 0..300, 20);
        // Some dimensions skipped for a while: they are re-evaluated, not stepped from stale
        // points.
        assert_sequence_matches::<F>(&mut source, &set, 300..400, 3);
        assert_sequence_matches::<F>(&mut source, &set, 400..500, 20);
        // Skipping dimensions inside a point.
        for index in 500..600u64 {
            source.start_sample(index);
            source.skip_to_dimension((index % 7) as u32);
            let dimension = source.dimension();
            let stepped: F = source.try_next_1d().unwrap();
            let direct: F = set.sample_f(index as u32, dimension).unwrap();
            assert!(stepped.into_f64().to_bits() == direct.into_f64().to_bits());
        }
        assert_sequence_matches::<F>(&mut source, &set, 600..700, 20);
        assert_eq!(source.error(), None);
    }
}

#[test]
fn stepping_equals_random_access_f32() {
    stepping_equals_random_access::<f32>();
}

#[test]
fn stepping_equals_random_access_f64() {
    stepping_equals_random_access::<f64>();
}

#[test]
fn a_cursor_never_changes_a_value() {
    // One cursor shared by point sets with different scrambles and seeds.
    let mut cursor = SequenceCursor::new();
    let sets = [
        Sobol::new(SobolScramble::Owen, 1),
        Sobol::new(SobolScramble::DigitalShift, 2),
        Sobol::new(SobolScramble::Owen, 3),
    ];
    for index in 0..2000u64 {
        for (k, set) in sets.iter().enumerate() {
            for dimension in 0..18 {
                let stepped: f64 = set
                    .sample_in_sequence(index + k as u64, dimension, &mut cursor)
                    .unwrap();
                let direct: f64 = set.sample(index + k as u64, dimension).unwrap();
                assert_eq!(stepped.to_bits(), direct.to_bits());
            }
        }
    }
    // Range errors are reported as by `sample`.
    let set = Sobol::new(SobolScramble::Owen, 1);
    assert_eq!(
        PointSet::<f64>::sample_in_sequence(&set, 1 << 32, 0, &mut cursor),
        PointSet::<f64>::sample(&set, 1 << 32, 0)
    );
    assert_eq!(
        PointSet::<f64>::sample_in_sequence(&set, 0, SOBOL_DIMENSIONS, &mut cursor),
        PointSet::<f64>::sample(&set, 0, SOBOL_DIMENSIONS)
    );
}
