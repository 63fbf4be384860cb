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

#[macro_use]
#[path = "../../mc-core/tests/support/calling_convention.rs"]
mod support;
use support::*;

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
