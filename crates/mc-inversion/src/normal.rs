//! The normal family: [`Normal`] (mean μ, standard deviation σ), the parameterless
//! [`StandardNormal`], and [`LogNormal`], all sampled by inversion of the normal CDF Φ.
//!
//! The two kernels, evaluated in f64 for both float types (f32 results are rounded once):
//! - the quantile Φ⁻¹ by Wichura's rational approximations (Applied Statistics algorithm
//!   AS 241, `PPND16`, 1988) in three regions: `|u − ½| ≤ 0.425` in `r = 0.180625 − (u − ½)²`,
//!   then in `r = √(−ln min(u, 1 − u))` on `r ≤ 5` and `r > 5`. The approximations are
//!   accurate to about 10⁻¹⁶ relative; the evaluation adds a few roundings (the measured
//!   errors are in the test `tests/normal_family.rs` and in [`Normal`]'s docs);
//! - Φ itself by Cody's rational approximations (1969), written in the normal's own variable:
//!   the textbook `Φ(x) = erfc(−x/√2)/2` rounds `x/√2`, and in the lower tail an argument error
//!   of one ulp becomes an error of about `x²` ulps in the result (1500 ulps at `x = −38`);
//!   here the only Gaussian factor, `e^(−x²/2)`, is formed from the exact square of `x` (split
//!   in two halves, Dekker), so Φ keeps its relative accuracy down to `x ≈ −38.4`, where it
//!   reaches the smallest subnormal f64.
//!
//! (Over 600 lines: one reference implementation, the AS 241 quantile and the Φ kernel with their
//! coefficient tables, shared by the three samplers.)

// The coefficients are written with the digits the papers publish (about 20), which f64
// rounds; keeping them as published makes them checkable against the source.
#![allow(clippy::excessive_precision)]

use mc_core::{Float, Sampler};

use crate::math;
use crate::{ContinuousSampler, InversionError};

/// 1/√(2π), correctly rounded.
const INV_SQRT_TWO_PI: f64 = 0.398_942_280_401_432_7;
/// ln √(2π), correctly rounded.
const LN_SQRT_TWO_PI: f64 = 0.918_938_533_204_672_8;

/// `c[0] + c[1]·x + … + c[N−1]·x^(N−1)` by Horner's rule.
#[inline(always)]
fn horner<const N: usize>(x: f64, c: &[f64; N]) -> f64 {
    let mut sum = c[N - 1];
    let mut i = N - 1;
    while i > 0 {
        i -= 1;
        sum = sum * x + c[i];
    }
    sum
}

// AS 241 (PPND16), coefficients in ascending powers.
/// AS 241's central numerator `A` minus `SQRT_TWO_PI·CENTRAL_DENOMINATOR`, each coefficient
/// formed exactly (at 50 digits) and rounded once (`A` itself is in the tests).
const CENTRAL_NUMERATOR_OFFSET: [f64; 8] = [
    0.880_504_598_165_365_9,
    27.077_876_761_339_54,
    249.068_567_367_893_73,
    210.449_499_304_128_58,
    -7_253.142_677_013_096,
    -31_264.512_101_752_836,
    -38_582.563_025_870_66,
    -10_591.799_914_467_878,
];
const CENTRAL_DENOMINATOR: [f64; 8] = [
    1.0,
    4.231_333_070_160_091_125_2e1,
    6.871_870_074_920_579_083e2,
    5.394_196_021_424_751_107_7e3,
    2.121_379_430_158_659_586_7e4,
    3.930_789_580_009_271_061e4,
    2.872_908_573_572_194_267_4e4,
    5.226_495_278_852_854_561e3,
];
const NEAR_TAIL_NUMERATOR: [f64; 8] = [
    1.423_437_110_749_683_577_34,
    4.630_337_846_156_545_295_9,
    5.769_497_221_460_691_405_5,
    3.647_848_324_763_204_605_04,
    1.270_458_252_452_368_382_58,
    2.417_807_251_774_506_117_7e-1,
    2.272_384_498_926_918_458_33e-2,
    7.745_450_142_783_414_076_4e-4,
];
const NEAR_TAIL_DENOMINATOR: [f64; 8] = [
    1.0,
    2.053_191_626_637_758_821_87,
    1.676_384_830_183_803_849_4,
    6.897_673_349_851_000_045_5e-1,
    1.481_039_764_274_800_745_9e-1,
    1.519_866_656_361_645_719_66e-2,
    5.475_938_084_995_344_946e-4,
    1.050_750_071_644_416_843_24e-9,
];
const FAR_TAIL_NUMERATOR: [f64; 8] = [
    6.657_904_643_501_103_777_2,
    5.463_784_911_164_114_369_9,
    1.784_826_539_917_291_335_8,
    2.965_605_718_285_048_912_3e-1,
    2.653_218_952_657_612_309_3e-2,
    1.242_660_947_388_078_438_6e-3,
    2.711_555_568_743_487_578_15e-5,
    2.010_334_399_292_288_132_65e-7,
];
const FAR_TAIL_DENOMINATOR: [f64; 8] = [
    1.0,
    5.998_322_065_558_879_376_9e-1,
    1.369_298_809_227_358_053_1e-1,
    1.487_536_129_085_061_485_25e-2,
    7.868_691_311_456_132_591e-4,
    1.846_318_317_510_054_681_8e-5,
    1.421_511_758_316_445_888_7e-7,
    2.044_263_103_389_939_785_64e-15,
];

/// The near-tail fit at its upper end `r = 5` (as evaluated, `t = 5 − 1.6`): the far-tail
/// fit is kept at or above it so that the quantile never steps back at the switch.
const NEAR_TAIL_AT_SWITCH: f64 = 6.657_904_643_501_102_4;

/// The quantile Φ⁻¹(u) for `u ∈ [0, 1)` given in f64, with `0` (and anything below `floor`)
/// read as `floor`, the smallest positive value of the caller's float type, so that the result
/// is finite and monotone over every float input.
///
/// For `u ≥ ½` the tail is evaluated at `1 − u`, which is exact there, so
/// `Φ⁻¹(1 − u) = −Φ⁻¹(u)` holds bit for bit wherever `1 − u` is exact.
///
/// With `refine` (the f64 samplers), the tails (`min(u, 1 − u) < 0.075`) take one Newton step
/// on Φ ([`tail_newton_step`]), which brings them from AS 241's 4 ulps to about 1; the f32
/// samplers round the unrefined value, which is already within 2⁻³⁰ relative.
#[inline]
fn standard_quantile(u: f64, floor: f64, refine: bool) -> f64 {
    let q = u - 0.5;
    if q.abs() <= 0.425 {
        let r = 0.180_625 - q * q;
        // q·A(r)/B(r) = q·√(2π) + q·(A − √(2π)·B)(r)/B(r): the second term is at most 26% of
        // the result, so its few ulps of rounding shrink to a fraction of one.
        let offset = horner(r, &CENTRAL_NUMERATOR_OFFSET) / horner(r, &CENTRAL_DENOMINATOR);
        return q * SQRT_TWO_PI + q * offset;
    }
    // Exact: 1 − u for u ≥ ½ by Sterbenz's lemma.
    let tail = if q < 0.0 { u } else { 1.0 - u };
    let tail = if tail < floor { floor } else { tail };
    let r = math::sqrt(-mc_core::kernels::ln_f64(tail));
    let magnitude = if r <= 5.0 {
        let t = r - 1.6;
        horner(t, &NEAR_TAIL_NUMERATOR) / horner(t, &NEAR_TAIL_DENOMINATOR)
    } else {
        let t = r - 5.0;
        let far = horner(t, &FAR_TAIL_NUMERATOR) / horner(t, &FAR_TAIL_DENOMINATOR);
        // The two fits meet within an ulp but not exactly: the far one starts 1 ulp below
        // the near one's last value, which would step back there.
        if far < NEAR_TAIL_AT_SWITCH {
            NEAR_TAIL_AT_SWITCH
        } else {
            far
        }
    };
    let magnitude = if refine {
        magnitude + tail_newton_step(magnitude, tail)
    } else {
        magnitude
    };
    if q < 0.0 { -magnitude } else { magnitude }
}

/// The smallest positive value of `F` (the smallest subnormal), as f64: what `u = 0` is read
/// as by the quantiles.
#[inline(always)]
fn smallest_uniform<F: Float>() -> f64 {
    if F::MANTISSA_DIGITS <= 24 {
        // 2⁻¹⁴⁹
        f64::from_bits(0x36a0_0000_0000_0000)
    } else {
        f64::from_bits(1)
    }
}

/// `e^(−x²/2)` with `x²` taken exactly as `p + e` (Veltkamp's split and Dekker's product):
/// `e^(−p/2)·(1 − e/2)`; `−p/2` is exact, so the only errors are the exponential's (≤ 1 ulp)
/// and two roundings. 0 for `|x| ≥ 40` (where it underflows f64) and for NaN.
#[inline]
fn gaussian(x: f64) -> f64 {
    if !(x.abs() < 40.0) {
        return 0.0;
    }
    let (p, e) = exact_square(x);
    let g = math::exp(-0.5 * p);
    g - g * (0.5 * e)
}

/// `(p, e)` with `p = fl(x²)` and `p + e = x²` exactly (Veltkamp's split of `x` into two
/// 26-bit halves, Dekker's product), for `|x| < 2⁵⁰⁰`.
#[inline(always)]
fn exact_square(x: f64) -> (f64, f64) {
    let scaled = x * 134_217_729.0;
    let high = scaled - (scaled - x);
    let low = x - high;
    let p = x * x;
    let e = ((high * high - p) + 2.0 * high * low) + low * low;
    (p, e)
}

/// √(2π).
const SQRT_TWO_PI: f64 = 2.506_628_274_631_000_5;

/// The Newton correction `d = (Φ(−m) − w)/φ(m)` for a tail quantile estimate `−m` of `w`
/// (`m ≥ 1.4`, `0 < w < 0.075`), so that `−(m + d)` is the refined quantile.
///
/// With `Φ(−m) = e^(−m²/2)·M(m)` (Cody's ratio, [`tail_factor`]), `d = √(2π)·(M(m) − w·e^(m²/2))`:
/// both terms are normal numbers even where `w` and `Φ(−m)` are subnormal, and `e^(m²/2)` is
/// formed from the exact square (split as two factors `e^(p/4)` where `e^(p/2)` would
/// overflow). The difference cancels to `d`, which inherits an absolute error of a few
/// `ε·M(m) ≈ ε/m`: below an ulp of `m` from `m ≈ 2` on.
#[inline]
fn tail_newton_step(m: f64, w: f64) -> f64 {
    let (p, e) = exact_square(m);
    let correction = 1.0 + 0.5 * e;
    let scaled = if p < 1400.0 {
        w * math::exp(0.5 * p)
    } else {
        let half = math::exp(0.25 * p);
        (w * half) * half
    };
    SQRT_TWO_PI * (tail_factor(m) - scaled * correction)
}

/// Cody's `M(y) = Φ(−y)·e^(y²/2)` for `y > 0.674 48975` (finite for every such `y`).
#[inline]
fn tail_factor(y: f64) -> f64 {
    if y <= 5.656_854_249_492_380_5 {
        horner(y, &CDF_NEAR_NUMERATOR) / horner(y, &CDF_NEAR_DENOMINATOR)
    } else {
        let t = 1.0 / (y * y);
        let correction = t * horner(t, &CDF_FAR_NUMERATOR) / horner(t, &CDF_FAR_DENOMINATOR);
        (INV_SQRT_TWO_PI - correction) / y
    }
}

/// The standard normal density φ(x) = e^(−x²/2)/√(2π).
#[inline]
fn standard_pdf(x: f64) -> f64 {
    gaussian(x) * INV_SQRT_TWO_PI
}

// Cody (1969) for Φ, coefficients in ascending powers.
/// `|x| ≤ 0.674 48975`: `Φ(x) = ½ + x·N(x²)/D(x²)`.
const CDF_CENTRAL_NUMERATOR: [f64; 5] = [
    18_154.981_253_343_561_249,
    1_067.689_485_460_370_958_2,
    161.028_231_068_555_878_81,
    2.235_252_035_460_683_928_7,
    0.065_682_337_918_207_449_113,
];
const CDF_CENTRAL_DENOMINATOR: [f64; 5] = [
    45_507.789_335_026_729_956,
    10_260.932_208_618_978_205,
    976.098_551_737_776_693_22,
    47.202_581_904_688_241_87,
    1.0,
];
/// `0.674 < |x| ≤ √32`: `Φ(−|x|) = e^(−x²/2)·N(|x|)/D(|x|)`.
const CDF_NEAR_NUMERATOR: [f64; 9] = [
    9_842.714_838_383_978_021_8,
    11_602.651_437_647_350_124,
    6_848.190_450_536_282_332_6,
    2_494.537_585_290_372_671_1,
    597.270_276_394_800_262_26,
    93.506_656_132_177_855_979,
    8.883_149_794_388_375_941_2,
    0.398_941_512_088_134_667_64,
    1.076_557_677_372_019_231_7e-8,
];
const CDF_NEAR_DENOMINATOR: [f64; 9] = [
    19_685.429_676_859_990_727,
    38_912.003_286_093_271_411,
    34_900.952_721_145_977_266,
    18_615.571_640_885_098_091,
    6_485.558_298_266_760_755,
    1_519.377_599_407_554_805,
    235.387_901_782_624_998_61,
    22.266_688_044_328_115_691,
    1.0,
];
/// `|x| > √32`, in `t = 1/x²`: `Φ(−|x|) = e^(−x²/2)·(1/√(2π) − t·N(t)/D(t))/|x|`.
const CDF_FAR_NUMERATOR: [f64; 6] = [
    2.911_287_495_116_879_2e-5,
    0.001_421_619_193_227_893_466,
    0.022_235_277_870_649_807,
    0.127_401_161_160_247_363_9,
    0.215_898_534_057_956_99,
    0.023_073_441_764_940_173_03,
];
const CDF_FAR_DENOMINATOR: [f64; 6] = [
    7.297_515_550_839_662_05e-5,
    0.003_782_396_332_027_582_44,
    0.065_988_137_868_928_551_5,
    0.468_238_212_480_865_118,
    1.284_260_096_144_911_21,
    1.0,
];

/// Φ(x), the standard normal CDF, with full relative accuracy in the lower tail (down to the
/// subnormal range, `x ≈ −38.4`) and absolute accuracy ½ ulp of 1 in the upper tail. NaN for
/// NaN.
#[inline]
fn standard_cdf(x: f64) -> f64 {
    if x.is_nan() {
        return x;
    }
    let y = x.abs();
    if y <= 0.674_489_75 {
        let t = x * x;
        return 0.5 + x * horner(t, &CDF_CENTRAL_NUMERATOR) / horner(t, &CDF_CENTRAL_DENOMINATOR);
    }
    // gaussian(y) is 0 from y = 40 on.
    let lower = gaussian(y) * tail_factor(y);
    if x < 0.0 { lower } else { 1.0 - lower }
}

fn check_finite(name: &'static str, value: f64) -> Result<f64, InversionError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(InversionError::InvalidParameter {
            name,
            value,
            requirement: "must be finite",
        })
    }
}

fn check_finite_positive(name: &'static str, value: f64) -> Result<f64, InversionError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(InversionError::InvalidParameter {
            name,
            value,
            requirement: "must be finite and > 0",
        })
    }
}

// ---------------------------------------------------------------------------------------------

/// The standard normal distribution N(0, 1) on ℝ, by inversion: [`Normal`] with μ = 0 and
/// σ = 1, without the parameters.
///
/// - pdf `φ(x) = e^(−x²/2)/√(2π)` (length measure);
/// - cdf `Φ(x) = ∫₋∞ˣ φ`;
/// - sample `x = Φ⁻¹(u)`, with `u = 0` read as the smallest positive `F` (the quantile is
///   then `−14.1214` in f32 and `−38.4674` in f64);
/// - invert `u = Φ(x)`, clamped below 1.
///
/// ```
/// use mc_core::{Float, Sampler};
/// use mc_inversion::{ContinuousSampler, StandardNormal};
/// let x: f64 = StandardNormal.sample(0.025);
/// assert!((x + 1.959_963_984_540_054_2).abs() <= 5e-16); // 2 ulp
/// assert!((StandardNormal.cdf(x) - 0.025).abs() <= 5e-17);
/// let lowest: f32 = StandardNormal.sample(0.0);
/// assert!(lowest.is_finite() && lowest < -14.0);
/// # Ok::<(), mc_inversion::InversionError>(())
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct StandardNormal;

impl<F: Float> Sampler<F> for StandardNormal {
    type Uniform = F;
    type Point = F;

    #[inline]
    fn sample(&self, u: F) -> F {
        mc_core::debug_assert_canonical!(u);
        F::from_f64(standard_quantile(
            u.into_f64(),
            smallest_uniform::<F>(),
            F::MANTISSA_DIGITS > 24,
        ))
    }

    #[inline]
    fn pdf(&self, x: F) -> F {
        F::from_f64(standard_pdf(x.into_f64()))
    }

    #[inline]
    fn invert(&self, x: F) -> F {
        ContinuousSampler::<F>::cdf(self, x).clamp_below_one()
    }
}

mc_core::sampler_methods! {
    impl[] Sampler<any F> for StandardNormal {
        uniform: F,
        point: F,
        measure: "length",
        continuous: crate::ContinuousSampler<F>,
    }
}

impl<F: Float> ContinuousSampler<F> for StandardNormal {
    #[inline]
    fn cdf(&self, x: F) -> F {
        F::from_f64(standard_cdf(x.into_f64()))
    }

    /// `(−∞, ∞)`. Samples lie in `[Φ⁻¹(smallest F), −Φ⁻¹(2⁻ᵖ)]`, p = 24 or 53.
    #[inline]
    fn support(&self) -> (F, F) {
        (F::neg_infinity(), F::infinity())
    }
}

// ---------------------------------------------------------------------------------------------

/// The normal (Gaussian) distribution N(μ, σ²) on ℝ, sampled by inversion: monotone in `u`,
/// invertible, and fit for stratified and quasi-Monte Carlo uniforms, which a ziggurat or
/// Box–Muller sampler is not.
///
/// - pdf `p(x) = e^(−z²/2)/(σ√(2π))` with `z = (x − μ)/σ` (length measure);
/// - cdf `P(x) = Φ(z)`;
/// - sample `x = μ + σ·Φ⁻¹(u)`, computed in f64 and rounded once to `F`;
/// - invert `u = Φ((x − μ)/σ)`, clamped below 1.
///
/// **Edges.** `u = 0` is read as the smallest positive `F` (2⁻¹⁴⁹ or 2⁻¹⁰⁷⁴), so the lowest
/// sample is `μ − 14.1214·σ` in f32 and `μ − 38.4674·σ` in f64 ([`Normal::min_sample`]): finite,
/// and below every other sample, so `sample` stays monotone over every float `u`, subnormals
/// included. The upper tail stops where the uniform does: `1 − u ≥ 2⁻²⁴` (2⁻⁵³), so the largest
/// sample is `μ + 5.2947·σ` in f32 and `μ + 8.2095·σ` in f64 ([`Normal::max_sample`]). For
/// `u ≥ ½` the quantile is evaluated at `1 − u` (exact there), so the two tails are mirror
/// images wherever `1 − u` is exact. In the deepest tail the density may underflow to 0 in
/// f64 for σ > 1 (below about `10⁻³⁰⁸` it is not representable): callers must skip zero-pdf
/// samples, which only uniforms below about 10⁻³⁰⁰ reach. [`Normal::ln_pdf`] has no such limit.
///
/// **Accuracy** (measured against 60-digit references, `tests/normal_family.rs`): the f64
/// quantile Φ⁻¹ is within 0.97 ulp in the tails (`min(u, 1 − u) < 0.075`: AS 241 plus one
/// Newton step on Φ) and 2.1 ulps in the centre (AS 241 as `q·√(2π) + q·δ(r)`), over
/// `u ∈ [2⁻¹⁰⁷⁴, 1)`; the f32 one (the unrefined f64 value, rounded once) was correctly
/// rounded at every reference point and is within 1 ulp. Φ is within 2.3 ulps, relative,
/// down to `z ≈ −38.4`. The sample `μ + σ·Φ⁻¹(u)` adds the rounding of the product and sum.
///
/// **Monotonicity.** f32: non-decreasing over adjacent floats (the f64 noise is far below an
/// f32 ulp; checked once over every f32 in `[0, 1)`, where every sample was also finite and
/// equal to the f64 sample rounded). f64: non-decreasing over adjacent floats in the tails; in the centre the
/// rational's rounding noise (up to 2 ulps) can exceed what the quantile moves per input step,
/// so adjacent inputs there may step back by an ulp or two (measured: 2 for Φ⁻¹).
///
/// ```
/// use mc_core::{Float, Sampler};
/// use mc_inversion::{ContinuousSampler, Normal};
/// let normal = Normal::<f64>::new(10.0, 2.0)?;
/// assert_eq!(normal.sample(0.5), 10.0);
/// let x = normal.sample(1e-10);
/// assert!((x - (10.0 - 2.0 * 6.361_340_902_404_056)).abs() <= 1e-14);
/// assert!((normal.cdf(x) / 1e-10 - 1.0).abs() <= 1e-13);
/// assert!(normal.sample(0.0).is_finite() && normal.sample(f64::ONE_MINUS_EPSILON).is_finite());
/// assert!(Normal::<f64>::new(0.0, -1.0).is_err());
/// # Ok::<(), mc_inversion::InversionError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Normal<F: Float> {
    mean: f64,
    sigma: f64,
    /// ln(σ√(2π)).
    ln_normalization: f64,
    mean_f: F,
    sigma_f: F,
}

impl<F: Float> Normal<F> {
    /// N(μ = `mean`, σ² = `sigma`²).
    ///
    /// # Errors
    /// [`InversionError::InvalidParameter`] with `"mean"` if the mean is NaN or infinite; with
    /// `"sigma"` if σ is NaN, ≤ 0 or infinite, so large that a sample overflows `F`
    /// (`|μ| + 38.5σ` in f64, `|μ| + 14.2σ` in f32), or so small that the peak density
    /// `1/(σ√(2π))` overflows `F` (σ below about 4·10⁻³⁰⁹ in f64, 1.2·10⁻³⁹ in f32).
    pub fn new(mean: F, sigma: F) -> Result<Self, InversionError> {
        let mean64 = check_finite("mean", mean.into_f64())?;
        let sigma64 = check_finite_positive("sigma", sigma.into_f64())?;
        let normal = Self {
            mean: mean64,
            sigma: sigma64,
            ln_normalization: mc_core::kernels::ln_f64(sigma64) + LN_SQRT_TWO_PI,
            mean_f: mean,
            sigma_f: sigma,
        };
        let peak = F::from_f64(INV_SQRT_TWO_PI / sigma64);
        if !(normal.min_sample().is_finite() && normal.max_sample().is_finite() && peak.is_finite())
        {
            return Err(InversionError::InvalidParameter {
                name: "sigma",
                value: sigma64,
                requirement: "must be > 0 and small enough that the extreme samples and the peak density are finite",
            });
        }
        Ok(normal)
    }

    /// The standard normal N(0, 1) as a parameterized sampler (see also [`StandardNormal`]).
    pub fn standard() -> Self {
        Self {
            mean: 0.0,
            sigma: 1.0,
            ln_normalization: LN_SQRT_TWO_PI,
            mean_f: F::ZERO,
            sigma_f: F::ONE,
        }
    }

    /// μ.
    #[inline]
    pub fn mean(&self) -> F {
        self.mean_f
    }

    /// σ.
    #[inline]
    pub fn sigma(&self) -> F {
        self.sigma_f
    }

    /// The smallest sample, `sample(0)`: `μ + σ·Φ⁻¹(smallest positive F)`.
    #[inline]
    pub fn min_sample(&self) -> F {
        self.sample(F::ZERO)
    }

    /// The largest sample, `sample(F::ONE_MINUS_EPSILON)`: `μ − σ·Φ⁻¹(2⁻ᵖ)`, p = 24 or 53.
    #[inline]
    pub fn max_sample(&self) -> F {
        self.sample(F::ONE_MINUS_EPSILON)
    }

    /// `ln p(x) = −z²/2 − ln(σ√(2π))`, finite wherever `x` is, even where `p(x)` underflows.
    #[inline]
    pub fn ln_pdf(&self, x: F) -> F {
        let z = (x.into_f64() - self.mean) / self.sigma;
        F::from_f64(-0.5 * z * z - self.ln_normalization)
    }

    #[inline]
    fn standardize(&self, x: F) -> f64 {
        (x.into_f64() - self.mean) / self.sigma
    }
}

impl<F: Float> Sampler<F> for Normal<F> {
    type Uniform = F;
    type Point = F;

    #[inline]
    fn sample(&self, u: F) -> F {
        mc_core::debug_assert_canonical!(u);
        let z = standard_quantile(
            u.into_f64(),
            smallest_uniform::<F>(),
            F::MANTISSA_DIGITS > 24,
        );
        F::from_f64(self.mean + self.sigma * z)
    }

    #[inline]
    fn pdf(&self, x: F) -> F {
        F::from_f64(standard_pdf(self.standardize(x)) / self.sigma)
    }

    #[inline]
    fn invert(&self, x: F) -> F {
        self.cdf(x).clamp_below_one()
    }
}

mc_core::sampler_methods! {
    impl[F: Float] Sampler<F> for Normal<F> {
        uniform: F,
        point: F,
        measure: "length",
        continuous: crate::ContinuousSampler<F>,
    }
}

impl<F: Float> ContinuousSampler<F> for Normal<F> {
    #[inline]
    fn cdf(&self, x: F) -> F {
        F::from_f64(standard_cdf(self.standardize(x)))
    }

    /// `(−∞, ∞)`. Samples lie in `[min_sample, max_sample]`.
    #[inline]
    fn support(&self) -> (F, F) {
        (F::neg_infinity(), F::infinity())
    }
}

// ---------------------------------------------------------------------------------------------

/// The log-normal distribution on `(0, ∞)`: `X = e^Y` with `Y ~ N(μ, σ²)`.
///
/// - pdf `p(x) = e^(−z²/2)/(σ·x·√(2π))` with `z = (ln x − μ)/σ` (length measure), 0 for `x ≤ 0`;
/// - cdf `P(x) = Φ(z)`, 0 for `x ≤ 0`;
/// - sample `x = e^(μ + σ·Φ⁻¹(u))`, computed in f64 and rounded once to `F`;
/// - invert `u = Φ((ln x − μ)/σ)`, clamped below 1.
///
/// The edges are [`Normal`]'s: `u = 0` is read as the smallest positive `F`, so every sample
/// is finite and positive; parameters for which it would not be are refused.
///
/// ```
/// use mc_core::{Float, Sampler};
/// use mc_inversion::{ContinuousSampler, LogNormal};
/// let log_normal = LogNormal::<f64>::new(0.0, 0.5)?;
/// assert_eq!(log_normal.sample(0.5), 1.0); // the median is e^μ
/// let x = log_normal.sample(0.9);
/// assert!((log_normal.cdf(x) - 0.9).abs() <= 1e-15);
/// assert!(log_normal.sample(0.0) > 0.0);
/// assert_eq!(log_normal.pdf(-1.0), 0.0);
/// # Ok::<(), mc_inversion::InversionError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LogNormal<F: Float> {
    mu: f64,
    sigma: f64,
    mu_f: F,
    sigma_f: F,
}

impl<F: Float> LogNormal<F> {
    /// The log-normal whose logarithm is N(μ = `mu`, σ² = `sigma`²).
    ///
    /// # Errors
    /// [`InversionError::InvalidParameter`] with `"mu"` if μ is NaN or infinite; with
    /// `"sigma"` if σ is NaN, ≤ 0 or infinite; and with `"sigma"` (value σ) if, with this μ,
    /// the largest sample overflows `F`, the smallest underflows to 0, or the density's peak
    /// over the samples' range overflows `F`; and with `"sigma"` if σ is so small that
    /// rounding the samples to `F` (by up to ε/2 relative) moves their z = (ln x − μ)/σ so far
    /// that the density there is 0 where the exact one is representable (depending on μ, f32
    /// refuses σ from about 3·10⁻⁹ to 2·10⁻⁷ down, f64 from about 10⁻¹⁶ to 10⁻¹⁴; an exact
    /// e^μ, μ = 0, is accepted again once σ is so small that every sample rounds to 1).
    pub fn new(mu: F, sigma: F) -> Result<Self, InversionError> {
        let mu64 = check_finite("mu", mu.into_f64())?;
        let sigma64 = check_finite_positive("sigma", sigma.into_f64())?;
        let log_normal = Self {
            mu: mu64,
            sigma: sigma64,
            mu_f: mu,
            sigma_f: sigma,
        };
        let lowest = log_normal.sample(F::ZERO);
        let highest = log_normal.sample(F::ONE_MINUS_EPSILON);
        // ln p at z is −z²/2 − (μ + σz) − ln(σ√(2π)), largest at z = −σ or at the lowest z.
        let lowest_z = standard_quantile(0.0, smallest_uniform::<F>(), false);
        let z = if -sigma64 > lowest_z {
            -sigma64
        } else {
            lowest_z
        };
        let ln_peak = -0.5 * z * z
            - (mu64 + sigma64 * z)
            - mc_core::kernels::ln_f64(sigma64)
            - LN_SQRT_TWO_PI;
        let ln_max = mc_core::kernels::ln_f64(F::max_value().into_f64());
        if !(lowest > F::ZERO && highest.is_finite() && ln_peak < ln_max - 1e-3) {
            return Err(InversionError::InvalidParameter {
                name: "sigma",
                value: sigma64,
                requirement: "must be > 0 and small enough that the extreme samples and the peak density are finite",
            });
        }
        if !log_normal.rounding_keeps_density() {
            return Err(InversionError::InvalidParameter {
                name: "sigma",
                value: sigma64,
                requirement: "must be large enough that rounding a sample to F leaves its \
                              density positive wherever the exact density is representable \
                              (depending on mu, f32 refuses sigma below about 3e-9 to 2e-7, \
                              f64 below about 1e-16 to 1e-14, except where all samples round \
                              to one float at which the density is positive)",
            });
        }
        Ok(log_normal)
    }

    /// Whether the density `pdf` gives at every sample is positive and finite wherever the
    /// exact density at the sample's z is representable (within e of the smallest positive
    /// `F`, as the deep tails may underflow).
    ///
    /// Rounding e^(μ + σz) to `F` moves ln x by up to ε/2 (in `F`'s normal range), f64's exp
    /// and ln add about 2⁻⁵²·(1 + |μ|), so the z that `pdf` recovers moves by
    /// Δ = (ε/2 + 2⁻⁵²·(1 + |μ|))/σ and ln p by at most
    /// Δ·(Z + σ + Δ/2) over the samples' |z| ≤ Z. Where that is at most 1 every density is
    /// within a factor e of the exact one. Otherwise σ is tiny (for |μ| ≤ 1, below about
    /// 8.5·10⁻⁷ in f32 and 1.3·10⁻¹⁴ in f64), and the floats between the extreme samples are
    /// checked one by one if there are at most 4096 of them (a few hundred in f32 at the
    /// bound; more are refused, conservatively): when all round to the nearest `F` of e^μ, as
    /// for μ = 1 and σ below 10⁻¹⁰ in f32, z = (ln x − μ)/σ is huge and the density 0 at
    /// every u.
    fn rounding_keeps_density(&self) -> bool {
        let floor = smallest_uniform::<F>();
        let lowest_z = standard_quantile(0.0, floor, F::MANTISSA_DIGITS > 24);
        let highest_z = standard_quantile(
            F::ONE_MINUS_EPSILON.into_f64(),
            floor,
            F::MANTISSA_DIGITS > 24,
        );
        let z_bound = lowest_z.abs().max(highest_z.abs());
        let shift =
            (0.5 * F::epsilon().into_f64() + f64::EPSILON * (1.0 + self.mu.abs())) / self.sigma;
        if shift * (z_bound + self.sigma + 0.5 * shift) <= 1.0 {
            return true;
        }
        let ln_smallest =
            mc_core::kernels::ln_f64((F::min_positive_value() * F::epsilon()).into_f64());
        let (lowest, highest) = (self.sample(F::ZERO), self.sample(F::ONE_MINUS_EPSILON));
        let mut x = lowest;
        for _ in 0..4096 {
            let p = self.pdf(x);
            if !(p.is_finite() && p > F::ZERO) {
                // Allowed only where the exact density of every z rounding to x underflows:
                // the z nearest the peak (≈ 0) within Δ of the recovered one.
                let z = (mc_core::kernels::ln_f64(x.into_f64()) - self.mu) / self.sigma;
                let nearest = if z - shift > 0.0 {
                    z - shift
                } else if z + shift < 0.0 {
                    z + shift
                } else {
                    0.0
                };
                let nearest = nearest.max(lowest_z).min(highest_z);
                let ln_exact = -0.5 * nearest * nearest
                    - mc_core::kernels::ln_f64(self.sigma)
                    - (self.mu + self.sigma * nearest)
                    - LN_SQRT_TWO_PI;
                if !(p == F::ZERO && ln_exact < ln_smallest + 1.0) {
                    return false;
                }
            }
            if x >= highest {
                return true;
            }
            x = x.next_up();
        }
        false
    }

    /// μ, the mean of ln X.
    #[inline]
    pub fn mu(&self) -> F {
        self.mu_f
    }

    /// σ, the standard deviation of ln X.
    #[inline]
    pub fn sigma(&self) -> F {
        self.sigma_f
    }
}

impl<F: Float> Sampler<F> for LogNormal<F> {
    type Uniform = F;
    type Point = F;

    #[inline]
    fn sample(&self, u: F) -> F {
        mc_core::debug_assert_canonical!(u);
        let z = standard_quantile(
            u.into_f64(),
            smallest_uniform::<F>(),
            F::MANTISSA_DIGITS > 24,
        );
        F::from_f64(math::exp(self.mu + self.sigma * z))
    }

    #[inline]
    fn pdf(&self, x: F) -> F {
        let x = x.into_f64();
        if !(x > 0.0 && x <= f64::MAX) {
            return F::ZERO;
        }
        let z = (mc_core::kernels::ln_f64(x) - self.mu) / self.sigma;
        F::from_f64(standard_pdf(z) / (self.sigma * x))
    }

    #[inline]
    fn invert(&self, x: F) -> F {
        self.cdf(x).clamp_below_one()
    }
}

mc_core::sampler_methods! {
    impl[F: Float] Sampler<F> for LogNormal<F> {
        uniform: F,
        point: F,
        measure: "length",
        continuous: crate::ContinuousSampler<F>,
    }
}

impl<F: Float> ContinuousSampler<F> for LogNormal<F> {
    #[inline]
    fn cdf(&self, x: F) -> F {
        let x = x.into_f64();
        if x.is_nan() {
            return F::nan();
        }
        if !(x > 0.0) {
            return F::ZERO;
        }
        let z = (mc_core::kernels::ln_f64(x) - self.mu) / self.sigma;
        F::from_f64(standard_cdf(z))
    }

    /// `(0, ∞)`.
    #[inline]
    fn support(&self) -> (F, F) {
        (F::ZERO, F::infinity())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// AS 241's central numerator, as published.
    const CENTRAL_NUMERATOR: [f64; 8] = [
        3.387_132_872_796_366_608,
        1.331_416_678_917_843_774_5e2,
        1.971_590_950_306_551_442_7e3,
        1.373_169_376_550_946_112_5e4,
        4.592_195_393_154_987_145_7e4,
        6.726_577_092_700_870_085_3e4,
        3.343_057_558_358_812_810_5e4,
        2.509_080_928_730_122_672_7e3,
    ];

    #[test]
    fn central_offset_is_the_published_numerator_minus_root_two_pi() {
        for (i, &offset) in CENTRAL_NUMERATOR_OFFSET.iter().enumerate() {
            let direct = CENTRAL_NUMERATOR[i] - SQRT_TWO_PI * CENTRAL_DENOMINATOR[i];
            let scale = CENTRAL_NUMERATOR[i].abs() + (SQRT_TWO_PI * CENTRAL_DENOMINATOR[i]).abs();
            assert!((offset - direct).abs() <= 2.0 * f64::EPSILON * scale, "{i}");
        }
        for k in 0..=100 {
            // A q that 0.5 + q represents exactly.
            let q = (0.5 + 0.425 * f64::from(k) / 100.0) - 0.5;
            let r = 0.180_625 - q * q;
            let published = q * horner(r, &CENTRAL_NUMERATOR) / horner(r, &CENTRAL_DENOMINATOR);
            let ours = standard_quantile(0.5 + q, 5e-324, true);
            assert!(
                (ours - published).abs() <= 8.0 * f64::EPSILON * published.abs(),
                "{q}"
            );
        }
    }

    #[test]
    fn near_tail_at_switch_is_the_fit_at_r_5() {
        let t = 5.0 - 1.6;
        let value = horner(t, &NEAR_TAIL_NUMERATOR) / horner(t, &NEAR_TAIL_DENOMINATOR);
        assert_eq!(NEAR_TAIL_AT_SWITCH.to_bits(), value.to_bits(), "{value:?}");
    }
}
