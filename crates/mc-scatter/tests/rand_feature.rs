//! `rand::distr::Distribution` (feature `rand`):
//! `cargo test -p mc-scatter --features rand --test rand_feature`.
//!
//! For every lobe, `rng.sample(lobe)` must be bit for bit `lobe.sample([u₀, u₁])` for the two
//! uniforms the same generator stream gives, `u₀` first. The reference uniforms are computed
//! here from the raw words (the top 24 bits of a `u32` × 2⁻²⁴ for f32, the top 53 bits of a
//! `u64` × 2⁻⁵³ for f64), not through the crates' helper, so a wrong helper fails.
#![cfg(feature = "rand")]

use mc_core::glam::{DVec3, Vec3};
use mc_core::{Float, Sampler, Vector3};
use mc_scatter::{Beckmann, Ggx, HenyeyGreenstein, VonMisesFisher};
use rand::distr::Distribution;
use rand::{Rng, RngExt, SeedableRng};
use rand_pcg::Pcg32;

const DRAWS: usize = 200;

fn reference<F: Float>(rng: &mut Pcg32) -> [F; 2] {
    if F::MANTISSA_DIGITS <= 32 {
        let u0 = (rng.next_u32() >> 8) as f64 / 16_777_216.0;
        let u1 = (rng.next_u32() >> 8) as f64 / 16_777_216.0;
        [F::from_f64(u0), F::from_f64(u1)]
    } else {
        let u0 = (rng.next_u64() >> 11) as f64 / 9_007_199_254_740_992.0;
        let u1 = (rng.next_u64() >> 11) as f64 / 9_007_199_254_740_992.0;
        [F::from_f64(u0), F::from_f64(u1)]
    }
}

fn check<F, W>(name: &str, lobe: &W, seed: u64)
where
    F: Float + core::fmt::Debug,
    W: Distribution<F::Vec3> + Sampler<F, Uniform = [F; 2], Point = F::Vec3>,
{
    let mut drawn = Pcg32::seed_from_u64(seed);
    let mut expected = Pcg32::seed_from_u64(seed);
    for i in 0..DRAWS {
        let got: F::Vec3 = drawn.sample(lobe);
        let u = reference::<F>(&mut expected);
        let want = Sampler::sample(lobe, u);
        let bits = |v: F::Vec3| [v.x(), v.y(), v.z()].map(|c| c.to_ordered_i64());
        assert_eq!(bits(got), bits(want), "{name}: draw {i}, u = {u:?}");
    }
    assert_eq!(
        drawn.next_u64(),
        expected.next_u64(),
        "{name}: stream position"
    );
}

fn lobes<F: Float + core::fmt::Debug>(precision: &str, wo: F::Vec3) {
    let f = F::from_f64;
    let ggx = Ggx::<F>::new(f(0.2), f(0.5)).unwrap();
    let beckmann = Beckmann::<F>::isotropic(f(0.3)).unwrap();
    check::<F, _>(
        &format!("GgxVisibleNormals {precision}"),
        &ggx.visible_normals(wo).unwrap(),
        1,
    );
    check::<F, _>(
        &format!("GGX reflection {precision}"),
        &ggx.reflection(wo).unwrap(),
        2,
    );
    check::<F, _>(
        &format!("BeckmannVisibleNormals {precision}"),
        &beckmann.visible_normals(wo).unwrap(),
        3,
    );
    check::<F, _>(
        &format!("Beckmann reflection {precision}"),
        &beckmann.reflection(wo).unwrap(),
        4,
    );
    check::<F, _>(
        &format!("HenyeyGreenstein {precision}"),
        &HenyeyGreenstein::<F>::new(f(-0.7)).unwrap(),
        5,
    );
    check::<F, _>(
        &format!("VonMisesFisher {precision}"),
        &VonMisesFisher::<F>::new(f(50.0)).unwrap(),
        6,
    );
}

#[test]
fn every_lobe_samples_through_its_map_in_both_precisions() {
    lobes::<f32>("f32", Vec3::new(0.6, 0.0, 0.8));
    lobes::<f64>("f64", DVec3::new(0.0, 0.6, 0.8));
}

#[test]
fn rng_sample_works_by_value() {
    let mut rng = Pcg32::seed_from_u64(9);
    let phase = HenyeyGreenstein::<f64>::new(0.9).unwrap();
    let w = rng.sample(phase);
    assert!((w.length() - 1.0).abs() <= 1e-12 && phase.pdf(w) > 0.0);
    let lobe = VonMisesFisher::<f32>::new(1e6).unwrap();
    let w = rng.sample(lobe);
    assert!(w.z > 0.999);
    let lobe = Ggx::<f64>::isotropic(0.1)
        .unwrap()
        .reflection(DVec3::Z)
        .unwrap();
    let mean_z = (&mut rng)
        .sample_iter(lobe)
        .take(100)
        .map(|w| w.z)
        .sum::<f64>()
        / 100.0;
    assert!(mean_z > 0.9, "mean z {mean_z}");
}
