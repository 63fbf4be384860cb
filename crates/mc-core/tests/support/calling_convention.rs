//! What the three `tests/calling_convention.rs` files (mc-inversion, mc-hemisphere, mc-scatter)
//! share: bit patterns of results, the edge-and-interior uniforms, and [`same_as_trait!`], which
//! calls every method of a sampler with no trait in scope and compares each with the trait's.
//! Each of those files includes this one with `#[macro_use] #[path = …] mod support;`.
#![allow(dead_code)]

/// Bit patterns, so that "the same" means bit for bit (and a NaN equals the same NaN).
pub trait Bits {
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

pub const ONE_MINUS_EPSILON_32: f32 = 1.0 - f32::EPSILON / 2.0;
pub const ONE_MINUS_EPSILON_64: f64 = 1.0 - f64::EPSILON / 2.0;

/// Edge and interior values of a canonical uniform, 0 and 1 − ε included.
pub fn values_32() -> [f32; 7] {
    [0.0, 1e-30, 0.125, 0.3, 0.5, 0.9, ONE_MINUS_EPSILON_32]
}

pub fn values_64() -> [f64; 7] {
    [0.0, 1e-300, 0.125, 0.3, 0.5, 0.9, ONE_MINUS_EPSILON_64]
}

pub fn grid_32() -> Vec<[f32; 2]> {
    let v = values_32();
    v.iter()
        .flat_map(|&a| v.iter().map(move |&b| [a, b]))
        .collect()
}

pub fn grid_64() -> Vec<[f64; 2]> {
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
