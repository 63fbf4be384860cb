//! One calling convention for every lobe: `sample`, `pdf`, `invert`, `sample_with_pdf` and
//! `sample_slice` are inherent methods, callable with no trait in scope (this file imports
//! none), the precision inferred from the argument, in f32 and f64; each gives the trait's
//! result bit for bit. With the traits in scope too (a glob import, as the facade's prelude is),
//! the same calls compile, unambiguous and without warnings.
//!
//! Before the inherent methods every lobe here needed `use Sampler`: this file did not
//! compile.

use mc_core::glam::{DVec3, Vec3};
use mc_scatter::{Beckmann, Ggx, HenyeyGreenstein, VonMisesFisher};

/// Bit patterns, so that "the same" means bit for bit (and a NaN equals the same NaN).
trait Bits {
    fn bits(&self) -> Vec<u64>;
}

impl Bits for f32 {
    fn bits(&self) -> Vec<u64> {
        vec![u64::from(self.to_bits())]
    }
}

impl Bits for f64 {
    fn bits(&self) -> Vec<u64> {
        vec![self.to_bits()]
    }
}

impl Bits for usize {
    fn bits(&self) -> Vec<u64> {
        vec![*self as u64]
    }
}

impl<T: Bits, const N: usize> Bits for [T; N] {
    fn bits(&self) -> Vec<u64> {
        self.iter().flat_map(Bits::bits).collect()
    }
}

impl<A: Bits, B: Bits> Bits for (A, B) {
    fn bits(&self) -> Vec<u64> {
        let mut bits = self.0.bits();
        bits.extend(self.1.bits());
        bits
    }
}

macro_rules! vector_bits {
    ($($t:ty),*) => {$(
        impl Bits for $t {
            fn bits(&self) -> Vec<u64> {
                self.to_array().bits()
            }
        }
    )*};
}

vector_bits!(
    mc_core::glam::Vec2,
    mc_core::glam::Vec3,
    mc_core::glam::DVec2,
    mc_core::glam::DVec3
);

const ONE_MINUS_EPSILON_32: f32 = 1.0 - f32::EPSILON / 2.0;
const ONE_MINUS_EPSILON_64: f64 = 1.0 - f64::EPSILON / 2.0;

/// Edge and interior values of a canonical uniform, 0 and 1 − ε included.
fn values_32() -> [f32; 7] {
    [0.0, 1e-30, 0.125, 0.3, 0.5, 0.9, ONE_MINUS_EPSILON_32]
}

fn values_64() -> [f64; 7] {
    [0.0, 1e-300, 0.125, 0.3, 0.5, 0.9, ONE_MINUS_EPSILON_64]
}

fn grid_32() -> Vec<[f32; 2]> {
    let v = values_32();
    v.iter()
        .flat_map(|&a| v.iter().map(move |&b| [a, b]))
        .collect()
}

fn grid_64() -> Vec<[f64; 2]> {
    let v = values_64();
    v.iter()
        .flat_map(|&a| v.iter().map(move |&b| [a, b]))
        .collect()
}

/// Calls every method of `$sampler` as written by a user with no trait in scope (inherent
/// methods, the precision inferred from the argument) and checks each result against the
/// trait's, bit for bit, at every uniform of `$uniforms`. `continuous` adds `cdf` and `support`.
macro_rules! same_as_trait {
    ($sampler:expr, $f:ty, $uniforms:expr) => {{
        let sampler = &$sampler;
        let uniforms = $uniforms;
        for &u in uniforms.iter() {
            let x = sampler.sample(u);
            let trait_x = <_ as mc_core::Sampler<$f>>::sample(sampler, u);
            assert_eq!(x.bits(), trait_x.bits(), "sample({u:?})");
            let (y, p) = sampler.sample_with_pdf(u);
            let trait_pair = <_ as mc_core::Sampler<$f>>::sample_with_pdf(sampler, u);
            assert_eq!((y, p).bits(), trait_pair.bits(), "sample_with_pdf({u:?})");
            let density: $f = sampler.pdf(x);
            assert_eq!(
                density.bits(),
                <_ as mc_core::Sampler<$f>>::pdf(sampler, x).bits(),
                "pdf at {u:?}"
            );
            let back = sampler.invert(x);
            assert_eq!(
                back.bits(),
                <_ as mc_core::Sampler<$f>>::invert(sampler, x).bits(),
                "invert at {u:?}"
            );
        }
        let mut out = vec![sampler.sample(uniforms[0]); uniforms.len()];
        let mut trait_out = out.clone();
        sampler.sample_slice(&uniforms[..], &mut out).unwrap();
        <_ as mc_core::Sampler<$f>>::sample_slice(sampler, &uniforms[..], &mut trait_out).unwrap();
        assert_eq!(
            out.iter().flat_map(Bits::bits).collect::<Vec<_>>(),
            trait_out.iter().flat_map(Bits::bits).collect::<Vec<_>>()
        );
        let error = sampler
            .sample_slice(&uniforms[..], &mut out[1..])
            .unwrap_err();
        assert_eq!(
            (error.inputs, error.outputs),
            (uniforms.len(), uniforms.len() - 1)
        );
    }};
}

macro_rules! lobes {
    ($f:ty, $vector:ty, $grid:expr) => {{
        let wo = <$vector>::new(0.6, 0.0, 0.8);
        let ggx = Ggx::<$f>::new(0.2, 0.5).unwrap();
        same_as_trait!(ggx.visible_normals(wo).unwrap(), $f, $grid);
        same_as_trait!(ggx.reflection(wo).unwrap(), $f, $grid);
        let beckmann = Beckmann::<$f>::isotropic(0.3).unwrap();
        same_as_trait!(beckmann.visible_normals(wo).unwrap(), $f, $grid);
        same_as_trait!(beckmann.reflection(wo).unwrap(), $f, $grid);
        same_as_trait!(HenyeyGreenstein::<$f>::new(-0.7).unwrap(), $f, $grid);
        same_as_trait!(VonMisesFisher::<$f>::new(30.0).unwrap(), $f, $grid);
    }};
}

#[test]
fn lobes_need_no_trait() {
    lobes!(f32, Vec3, grid_32());
    lobes!(f64, DVec3, grid_64());
    // The reflection is generic over its visible-normal sampler, not over the precision, and
    // still infers it from the argument.
    let lobe = Ggx::<f64>::isotropic(0.3)
        .unwrap()
        .reflection(DVec3::Z)
        .unwrap();
    let (wi, pdf) = lobe.sample_with_pdf([0.4, 0.1]);
    assert_eq!(lobe.pdf(wi), pdf);
}

/// With the traits in scope as well (a glob import, as `montecarlo::prelude::*` is), the
/// method calls resolve to the inherent methods: no ambiguity, and the same values.
mod with_the_traits_in_scope {
    use mc_scatter::*;

    #[test]
    fn calls_are_unambiguous() {
        let wo = glam::DVec3::new(0.6, 0.0, 0.8);
        let lobe = Ggx::<f64>::isotropic(0.2).unwrap().reflection(wo).unwrap();
        let (wi, pdf) = lobe.sample_with_pdf([0.4, 0.1]);
        assert_eq!((wi, pdf), Sampler::sample_with_pdf(&lobe, [0.4, 0.1]));
        assert_eq!(lobe.pdf(wi), Sampler::pdf(&lobe, wi));
        let phase = HenyeyGreenstein::<f32>::new(0.9).unwrap();
        let w = phase.sample([0.5, 0.5]);
        assert_eq!(phase.invert(w), Sampler::invert(&phase, w));
    }
}
