//! One calling convention for every sampler: `sample`, `pdf`, `invert`, `sample_with_pdf`,
//! `sample_slice` (and `cdf`, `support` for the 1D continuous ones, `sample_discrete`, `pmf`,
//! `len`, `is_empty` for the discrete ones) are inherent methods, callable with no trait in
//! scope (this file imports none), the precision inferred from the argument, in f32 and f64;
//! each gives the trait's result bit for bit. With the traits in scope too (a glob import, as
//! the facade's prelude is), the same calls compile, unambiguous and without warnings.
//!
//! Before the inherent methods every sampler here needed `use Sampler` (and
//! `use ContinuousSampler` for `cdf`, `use DiscreteSampler` for `sample_discrete`): this file
//! did not compile.

use mc_inversion::{
    AliasTable, Bilinear, ConditionalBilinear2D, Exponential, IrregularPiecewiseLinear1D, Linear,
    LogNormal, Logistic, Normal, PiecewiseBilinear2D, PiecewiseConstant1D, PiecewiseConstant2D,
    PiecewiseLinear1D, PowerLaw, StandardNormal, Tent, TrimmedLogistic, TruncatedExponential,
};

#[macro_use]
#[path = "../../mc-core/tests/support/calling_convention.rs"]
mod support;
use support::*;

/// [`same_as_trait!`] and the CDF and support of a 1D continuous sampler.
macro_rules! continuous_same_as_trait {
    ($sampler:expr, $f:ty, $uniforms:expr) => {{
        let sampler = &$sampler;
        same_as_trait!(*sampler, $f, $uniforms);
        for &u in $uniforms.iter() {
            let x = sampler.sample(u);
            let p: $f = sampler.cdf(x);
            let trait_p = <_ as mc_inversion::ContinuousSampler<$f>>::cdf(sampler, x);
            assert_eq!(p.bits(), trait_p.bits(), "cdf at {u:?}");
        }
        let support: ($f, $f) = sampler.support();
        let trait_support = <_ as mc_inversion::ContinuousSampler<$f>>::support(sampler);
        assert_eq!(support.bits(), trait_support.bits());
    }};
}

/// `sample_discrete`, `pmf`, `len` and `is_empty` of a discrete sampler, against the trait's.
macro_rules! discrete_same_as_trait {
    ($sampler:expr, $f:ty, $uniforms:expr) => {{
        let sampler = &$sampler;
        for &u in $uniforms.iter() {
            let pick = sampler.sample_discrete(u);
            let trait_pick = <_ as mc_inversion::DiscreteSampler<$f>>::sample_discrete(sampler, u);
            assert_eq!(pick.index, trait_pick.index, "sample_discrete({u:?})");
            assert_eq!(
                [pick.probability, pick.remaining_u].bits(),
                [trait_pick.probability, trait_pick.remaining_u].bits()
            );
        }
        let len = sampler.len();
        assert_eq!(len, <_ as mc_inversion::DiscreteSampler<$f>>::len(sampler));
        assert!(!sampler.is_empty());
        for index in 0..=len {
            let p: $f = sampler.pmf(index);
            let trait_p = <_ as mc_inversion::DiscreteSampler<$f>>::pmf(sampler, index);
            assert_eq!(p.bits(), trait_p.bits(), "pmf({index})");
        }
    }};
}

macro_rules! analytic {
    ($f:ty, $values:expr) => {{
        continuous_same_as_trait!(Exponential::<$f>::new(2.0).unwrap(), $f, $values);
        continuous_same_as_trait!(
            TruncatedExponential::<$f>::new(1.5, 3.0).unwrap(),
            $f,
            $values
        );
        continuous_same_as_trait!(PowerLaw::<$f>::new(0.5).unwrap(), $f, $values);
        continuous_same_as_trait!(PowerLaw::<$f>::new(3.7).unwrap(), $f, $values);
        continuous_same_as_trait!(Linear::<$f>::new(0.0, 1.0).unwrap(), $f, $values);
        continuous_same_as_trait!(Tent::<$f>::new(2.0).unwrap(), $f, $values);
        continuous_same_as_trait!(Normal::<$f>::new(1.0, 0.5).unwrap(), $f, $values);
        continuous_same_as_trait!(LogNormal::<$f>::new(0.0, 0.5).unwrap(), $f, $values);
        continuous_same_as_trait!(Logistic::<$f>::new(-1.0, 2.0).unwrap(), $f, $values);
        continuous_same_as_trait!(
            TrimmedLogistic::<$f>::new(1.0, -2.0, 3.0).unwrap(),
            $f,
            $values
        );
        continuous_same_as_trait!(StandardNormal, $f, $values);
        same_as_trait!(
            Bilinear::<$f>::new([1.0, 0.0, 2.0, 3.0]).unwrap(),
            $f,
            grid::<$f>()
        );
    }};
}

macro_rules! tables {
    ($f:ty, $values:expr) => {{
        let values: [$f; 5] = [0.0, 1.0, 3.0, 0.0, 2.0];
        continuous_same_as_trait!(
            PiecewiseConstant1D::new(&values, -1.0, 2.0).unwrap(),
            $f,
            $values
        );
        continuous_same_as_trait!(
            PiecewiseLinear1D::new(&values, 0.0, 4.0).unwrap(),
            $f,
            $values
        );
        let positions: [$f; 5] = [0.0, 0.5, 2.0, 2.25, 4.0];
        continuous_same_as_trait!(
            IrregularPiecewiseLinear1D::new(&positions, &values).unwrap(),
            $f,
            $values
        );
        same_as_trait!(AliasTable::new(&values).unwrap(), $f, $values);
        discrete_same_as_trait!(AliasTable::new(&values).unwrap(), $f, $values);
        discrete_same_as_trait!(
            PiecewiseConstant1D::new(&values, -1.0, 2.0).unwrap(),
            $f,
            $values
        );
        let image: [$f; 6] = [0.0, 1.0, 2.0, 4.0, 0.0, 1.0];
        let (min, max): ([$f; 2], [$f; 2]) = ([0.0, -1.0], [2.0, 1.0]);
        same_as_trait!(
            PiecewiseConstant2D::new(&image, 3, 2, min, max).unwrap(),
            $f,
            grid::<$f>()
        );
        same_as_trait!(
            PiecewiseBilinear2D::new(&image, 3, 2, min, max).unwrap(),
            $f,
            grid::<$f>()
        );
        let slices: [$f; 12] = [0.0, 1.0, 2.0, 4.0, 0.0, 1.0, 1.0, 1.0, 3.0, 0.5, 2.0, 1.0];
        let parameter: [$f; 2] = [0.0, 1.0];
        let conditional =
            ConditionalBilinear2D::new(&slices, 3, 2, min, max, [&parameter[..]]).unwrap();
        same_as_trait!(conditional.at([0.25]), $f, grid::<$f>());
    }};
}

trait Grid: Sized {
    fn grid() -> Vec<[Self; 2]>;
}

impl Grid for f32 {
    fn grid() -> Vec<[f32; 2]> {
        grid_32()
    }
}

impl Grid for f64 {
    fn grid() -> Vec<[f64; 2]> {
        grid_64()
    }
}

fn grid<F: Grid>() -> Vec<[F; 2]> {
    F::grid()
}

#[test]
fn analytic_samplers_need_no_trait() {
    analytic!(f32, values_32());
    analytic!(f64, values_64());
    // The precision of the parameterless standard normal comes from the argument.
    let x = StandardNormal.sample(0.975f32);
    assert!((x - 1.959_964).abs() <= 1e-5);
    assert_eq!(StandardNormal.cdf(0.0f64), 0.5);
    assert_eq!(
        StandardNormal.support::<f64>(),
        (f64::NEG_INFINITY, f64::INFINITY)
    );
}

#[test]
fn tables_need_no_trait() {
    tables!(f32, values_32());
    tables!(f64, values_64());
}

/// With the traits in scope as well (a glob import, as `montecarlo::prelude::*` is), the
/// method calls resolve to the inherent methods: no ambiguity, and the same values.
mod with_the_traits_in_scope {
    use mc_inversion::*;

    #[test]
    fn calls_are_unambiguous() {
        let exponential = Exponential::<f64>::new(0.5).unwrap();
        let x = exponential.sample(0.25);
        assert_eq!(x, Sampler::sample(&exponential, 0.25));
        assert_eq!(exponential.cdf(x), ContinuousSampler::cdf(&exponential, x));
        assert_eq!(exponential.pdf(x), Sampler::pdf(&exponential, x));
        let y: f32 = StandardNormal.sample(0.5);
        assert_eq!(y, 0.0);
        assert_eq!(
            StandardNormal.pdf(0.0f64),
            Sampler::<f64>::pdf(&StandardNormal, 0.0)
        );
    }
}
