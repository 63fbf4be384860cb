//! `rand::distr::Distribution` (feature `rand`):
//! `cargo test -p mc-inversion --features rand --test rand_feature`.
#![cfg(feature = "rand")]

use mc_inversion::{AliasTable, Exponential, PiecewiseConstant2D, PowerLaw, Tent};
use rand::RngExt;
use rand::SeedableRng;

#[test]
fn rng_sample_draws_through_the_inverse_cdf() {
    let mut rng = rand_pcg::Pcg32::seed_from_u64(7);
    let exponential = Exponential::<f64>::new(2.0).unwrap();
    let n = 100_000;
    let mean: f64 = (0..n).map(|_| rng.sample(exponential)).sum::<f64>() / n as f64;
    // σ/√n = 0.5/316: a 6σ band.
    assert!(
        (mean - 0.5).abs() <= 6.0 * 0.5 / (n as f64).sqrt(),
        "mean {mean}"
    );

    // Beta(½, 1): mean a/(a + 1) = 1/3, σ² = a/((a + 1)²(a + 2)) = 4/45.
    let power_law = PowerLaw::<f64>::new(0.5).unwrap();
    let mean: f64 = (0..n).map(|_| rng.sample(power_law)).sum::<f64>() / n as f64;
    let sigma = (4.0f64 / 45.0).sqrt();
    assert!(
        (mean - 1.0 / 3.0).abs() <= 6.0 * sigma / (n as f64).sqrt(),
        "mean {mean}"
    );

    let tent = Tent::<f32>::new(1.0).unwrap();
    for _ in 0..1000 {
        let x: f32 = rng.sample(tent);
        assert!(x > -1.0 && x < 1.0);
    }
    let alias = AliasTable::<f32>::new(&[0.0, 1.0, 0.0, 3.0]).unwrap();
    let mut counts = [0usize; 4];
    for _ in 0..n {
        counts[rng.sample(&alias)] += 1;
    }
    assert_eq!(counts[0] + counts[2], 0);
    assert!((counts[3] as f64 / n as f64 - 0.75).abs() <= 0.01);
    let map =
        PiecewiseConstant2D::<f64>::new(&[1.0, 0.0, 0.0, 1.0], 2, 2, [0.0; 2], [1.0; 2]).unwrap();
    for _ in 0..1000 {
        let p: mc_core::glam::DVec2 = rng.sample(&map);
        assert!(map.pdf(p) > 0.0);
    }
}

#[test]
fn canonical_uniform_uses_the_top_bits() {
    struct Constant(u64);
    impl rand::TryRng for Constant {
        type Error = core::convert::Infallible;
        fn try_next_u32(&mut self) -> Result<u32, Self::Error> {
            Ok((self.0 >> 32) as u32)
        }
        fn try_next_u64(&mut self) -> Result<u64, Self::Error> {
            Ok(self.0)
        }
        fn try_fill_bytes(&mut self, _: &mut [u8]) -> Result<(), Self::Error> {
            Ok(())
        }
    }
    let top: f32 = mc_inversion::distr::canonical(&mut Constant(u64::MAX));
    assert_eq!(top, <f32 as mc_core::Float>::ONE_MINUS_EPSILON);
    let top: f64 = mc_inversion::distr::canonical(&mut Constant(u64::MAX));
    assert_eq!(top, <f64 as mc_core::Float>::ONE_MINUS_EPSILON);
    let exponential = Exponential::<f32>::new(1.0).unwrap();
    assert_eq!(
        rand::RngExt::sample(&mut Constant(u64::MAX), exponential),
        exponential.max_sample()
    );
}

/// The newer samplers: `rng.sample(&s)` is `s.sample(u)` for the uniforms the same stream
/// gives (computed here from the raw words: the top 24 bits of a `u32` × 2⁻²⁴ for f32, the
/// top 53 bits of a `u64` × 2⁻⁵³ for f64), `u₀` first for the 2D ones.
#[test]
fn rng_sample_is_sample_of_the_stream_uniforms() {
    use mc_core::glam::Vec2;
    use mc_inversion::{
        Bilinear, ConditionalBilinear2D, IrregularPiecewiseLinear1D, LogNormal, Logistic, Normal,
        PiecewiseBilinear2D, TrimmedLogistic,
    };
    use rand::Rng;
    let f32_u = |rng: &mut rand_pcg::Pcg32| (rng.next_u32() >> 8) as f32 / 16_777_216.0;
    let f64_u = |rng: &mut rand_pcg::Pcg32| (rng.next_u64() >> 11) as f64 / 9_007_199_254_740_992.0;
    let streams = |seed| {
        (
            rand_pcg::Pcg32::seed_from_u64(seed),
            rand_pcg::Pcg32::seed_from_u64(seed),
        )
    };

    let irregular =
        IrregularPiecewiseLinear1D::<f32>::new(&[0.0, 0.1, 2.0], &[1.0, 3.0, 0.5]).unwrap();
    let normal = Normal::<f32>::new(1.0, 2.0).unwrap();
    let log_normal = LogNormal::<f32>::new(0.0, 0.5).unwrap();
    let logistic = Logistic::<f32>::new(0.0, 0.3).unwrap();
    let trimmed = TrimmedLogistic::<f32>::new(0.5, -1.0, 2.0).unwrap();
    let (mut drawn, mut expected) = streams(31);
    for _ in 0..200 {
        let u = f32_u(&mut expected);
        assert_eq!(
            drawn.sample(&irregular).to_bits(),
            irregular.sample(u).to_bits()
        );
        let u = f32_u(&mut expected);
        assert_eq!(drawn.sample(normal).to_bits(), normal.sample(u).to_bits());
        let u = f32_u(&mut expected);
        assert_eq!(
            drawn.sample(log_normal).to_bits(),
            log_normal.sample(u).to_bits()
        );
        let u = f32_u(&mut expected);
        assert_eq!(
            drawn.sample(logistic).to_bits(),
            logistic.sample(u).to_bits()
        );
        let u = f32_u(&mut expected);
        assert_eq!(drawn.sample(trimmed).to_bits(), trimmed.sample(u).to_bits());
    }
    assert_eq!(drawn.next_u64(), expected.next_u64());

    let bilinear = Bilinear::<f64>::new([1.0, 0.2, 3.0, 0.5]).unwrap();
    let table = PiecewiseBilinear2D::<f64>::new(
        &[1.0, 2.0, 0.0, 4.0, 1.0, 1.0],
        3,
        2,
        [0.0; 2],
        [1.0, 2.0],
    )
    .unwrap();
    let axis = [0.0, 1.0];
    let family = ConditionalBilinear2D::<f64, 1>::new(
        &[1.0, 2.0, 3.0, 4.0, 4.0, 3.0, 2.0, 1.0],
        2,
        2,
        [0.0; 2],
        [1.0; 2],
        [&axis],
    )
    .unwrap();
    let slice = family.at([0.3]);
    let (mut drawn, mut expected) = streams(33);
    for _ in 0..200 {
        let u = [f64_u(&mut expected), f64_u(&mut expected)];
        assert_eq!(drawn.sample(bilinear), bilinear.sample(u));
        let u = [f64_u(&mut expected), f64_u(&mut expected)];
        assert_eq!(drawn.sample(&table), table.sample(u));
        let u = [f64_u(&mut expected), f64_u(&mut expected)];
        assert_eq!(drawn.sample(slice), slice.sample(u));
    }
    assert_eq!(drawn.next_u64(), expected.next_u64());
    let bilinear = Bilinear::<f32>::new([1.0, 0.0, 2.0, 1.0]).unwrap();
    let (mut drawn, mut expected) = streams(34);
    for _ in 0..200 {
        let u = [f32_u(&mut expected), f32_u(&mut expected)];
        let got: Vec2 = drawn.sample(bilinear);
        assert_eq!(got, bilinear.sample(u));
    }
    assert_eq!(drawn.next_u64(), expected.next_u64());
}
