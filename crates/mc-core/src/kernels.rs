//! Math kernels for the domains the samplers use, each with a stated and verified error bound.
//!
//! | kernel | domain | f64 error | f32 error |
//! |---|---|---|---|
//! | [`ln_1p`] `ln(1 + x)` | `x > −1` | ≤ 1 ulp | < 1 ulp (faithful) |
//! | [`ln`] `ln x` | `x > 0` | ≤ 1 ulp | < 1 ulp |
//! | [`exp`] `eˣ` | every `x` | ≤ 1 ulp | < 1 ulp |
//! | [`exp_m1`] `eˣ − 1` | every `x` | ≤ 2 ulp | < 1 ulp |
//! | [`sin_cos_turns`] `(sin 2πt, cos 2πt)` | `|t| ≤ 2⁴⁰` | ≤ 1.5 ulp | < 1 ulp |
//! | [`sqrt`] `√x` | `x ≥ 0` | correctly rounded | correctly rounded |
//!
//! Measured worst cases in f64: ln_1p 0.88, ln 0.88, exp 0.95, exp_m1 1.81, sin and cos of 2πt
//! 1.25 ulp at normal results and 1.47 at subnormal ones (the cosine polynomial near |f| = 1/2,
//! where the rounding of f² and of z·C(z) add up; the sine's leading product is exact). Because
//! the argument 2πt is never rounded, the total error against sin(2πt) is still below that of
//! libm's `sin(2π·t)`, whose argument alone carries up to half an ulp of 2πt.
//!
//! "ulp" is the spacing of `F` at the true result; the f64 bounds are measured on ≥ 10⁸
//! inputs plus every edge and binade boundary against a double-double reference, the f32 bounds
//! exhaustively over every f32 input of the domain (`cargo xtask stress`). f32 results are
//! computed in f64 with shorter polynomials (relative error below 2⁻³⁵) and rounded once, so
//! they are within 1 ulp, and correctly rounded unless the true value lies within about 2⁻¹¹
//! ulp of a rounding boundary.
//!
//! Why not libm: its functions reduce arbitrary arguments and branch on every special case,
//! which costs time and stops a loop over a slice from vectorizing. These are branch-free
//! (special cases are selected at the end), use no tables, and use no `unsafe`; on baseline
//! x86-64 (SSE2) and aarch64 a loop over them compiles to vector code. The reductions are
//! exact:
//! - logarithms: `y = 2ᵏ·m` with `m ∈ [√½, √2)` from the bits, `s = (m − 1)/(m + 1)`,
//!   `ln m = 2 artanh s = 2s + s³·T(s²)` with a near-minimax `T`;
//! - exponentials: `x = k·ln 2 + r`, `|r| ≤ ln 2 / 2`, `k·ln 2` split in two so that `r` is exact
//!   to 2⁻¹⁰⁶, `expm1 r = r + r²·Q(r)`;
//! - sine and cosine of `2πt`: `4t = q + f` with `q` the nearest integer and `|f| ≤ 1/2`, both
//!   exact, so the quadrant is exact and no `2π` is ever rounded; `sin(πf/2) = f·S(f²)`,
//!   `cos(πf/2) = C(f²)`, then the quadrant rotation.
//!
//! ```
//! use mc_core::kernels;
//! assert_eq!(kernels::sin_cos_turns(0.25f64), (1.0, 0.0));
//! assert_eq!(kernels::sin_cos_turns(0.5f32), (0.0, -1.0));
//! let x = 1e-300f64;
//! assert_eq!(kernels::ln_1p(x), x);
//! assert!((kernels::ln_1p(-0.5f64) + core::f64::consts::LN_2).abs() <= 1.2e-16);
//! assert!((kernels::exp(1.0f32) - core::f32::consts::E).abs() <= 2.4e-7);
//! ```
//!
//! (Over 600 lines: each kernel's polynomial, its reduction and its special cases are adjacent
//! to the error analysis in its doc comment, in both precisions.)

use crate::Float;

/// 1 if the sign bit of `x` is set (`x < 0`, `−0`, a negative NaN), else 0: a comparison as a
/// number, read from the bits.
///
/// With [`blend`] it replaces a select on data as random as the sample (a quadrant, a case of a
/// warp): baseline x86-64 has no conditional move for floats, so the compiler turns a select of
/// two computed values into a branch, which such data mispredicts half the time (about 20
/// cycles each). A `bool` turned into 0.0/1.0 is recognized and turned back into that branch;
/// a bit shifted out of the float is not.
///
/// ```
/// use mc_core::kernels::sign_bit_as_unit;
/// assert_eq!(sign_bit_as_unit(-2.0f32), 1.0);
/// assert_eq!(sign_bit_as_unit(-0.0f64), 1.0);
/// assert_eq!(sign_bit_as_unit(0.0f64), 0.0);
/// ```
#[inline(always)]
pub fn sign_bit_as_unit<F: Float>(x: F) -> F {
    x.kernel_sign_bit_as_unit()
}

/// `t·a + (1 − t)·b` for `t` in {0, 1}: exactly `a` (t = 1) or `b` (t = 0) when both are finite;
/// an infinite or NaN operand gives NaN even when it is not chosen. Never a branch.
///
/// ```
/// use mc_core::kernels::{blend, sign_bit_as_unit};
/// let (x, y) = (0.3f64, 0.7);
/// // min(x, y) without a branch: t = 1 when y − x < 0.
/// let t = sign_bit_as_unit(y - x);
/// assert_eq!(blend(t, y, x), 0.3);
/// ```
#[inline(always)]
pub fn blend<F: Float>(t: F, a: F, b: F) -> F {
    t * a + (F::ONE - t) * b
}

/// [`sign_bit_as_unit`] for f32, computed in the bits: 2²³ + s − 2²³ with s the sign bit.
#[inline(always)]
pub fn sign_bit_as_unit_f32(x: f32) -> f32 {
    f32::from_bits(0x4b00_0000 | (x.to_bits() >> 31)) - 8_388_608.0
}

/// [`sign_bit_as_unit`] for f64, computed in the bits: 2⁵² + s − 2⁵² with s the sign bit.
#[inline(always)]
pub fn sign_bit_as_unit_f64(x: f64) -> f64 {
    f64::from_bits(0x4330_0000_0000_0000 | (x.to_bits() >> 63)) - 4_503_599_627_370_496.0
}

/// √x, correctly rounded (IEEE 754), NaN below −0.
///
/// With the `std` feature this is the compiler's square-root intrinsic, which a loop can
/// vectorize (`sqrtps`/`sqrtpd`, `fsqrt` on aarch64); without it, libm's, which on x86-64 is
/// the same instruction behind an inline-assembly barrier that stops vectorization. Both are
/// correctly rounded, so the results are identical bit for bit.
#[inline(always)]
pub fn sqrt<F: Float>(x: F) -> F {
    x.kernel_sqrt()
}

/// [`sqrt`] for f32.
#[inline(always)]
pub fn sqrt_f32(x: f32) -> f32 {
    #[cfg(feature = "std")]
    {
        x.sqrt()
    }
    #[cfg(not(feature = "std"))]
    {
        num_traits::Float::sqrt(x)
    }
}

/// [`sqrt`] for f64.
#[inline(always)]
pub fn sqrt_f64(x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.sqrt()
    }
    #[cfg(not(feature = "std"))]
    {
        num_traits::Float::sqrt(x)
    }
}

/// ln(1 + x) for `x > −1`; `ln_1p(−1) = −∞`, NaN below −1 and for NaN, `+∞` at `+∞`.
/// `ln_1p(±0) = ±0`. Error: see the [module table](self).
#[inline(always)]
pub fn ln_1p<F: Float>(x: F) -> F {
    x.kernel_ln_1p()
}

/// [`ln_1p`] before its final rounding to `F`: for f64 the same value; for f32 the f64 it
/// rounds, within 2⁻³⁵ relative of the true value. For callers that go on computing (a
/// division by a rate, say) and round once at the end.
#[inline(always)]
pub fn ln_1p_wide<F: Float>(x: F) -> f64 {
    x.kernel_ln_1p_wide()
}

/// ln x for `x > 0`, subnormals included; `−∞` at 0, NaN below 0 and for NaN, `+∞` at `+∞`.
#[inline(always)]
pub fn ln<F: Float>(x: F) -> F {
    x.kernel_ln()
}

/// eˣ; 0 below the smallest subnormal's logarithm, `+∞` above the overflow threshold, NaN for
/// NaN.
#[inline(always)]
pub fn exp<F: Float>(x: F) -> F {
    x.kernel_exp()
}

/// eˣ − 1 with full relative precision near 0; −1 for large negative `x`, `+∞` on overflow,
/// NaN for NaN. `exp_m1(±0) = ±0`.
#[inline(always)]
pub fn exp_m1<F: Float>(x: F) -> F {
    x.kernel_exp_m1()
}

/// `(sin 2πt, cos 2πt)` for `|t| ≤ 2⁴⁰`, with the argument reduced exactly in turns (so
/// `t = 1/4` gives exactly `(1, 0)`); NaN for a larger `|t|`, ±∞ or NaN. Zeros are `+0`.
#[inline(always)]
pub fn sin_cos_turns<F: Float>(t: F) -> (F, F) {
    t.kernel_sin_cos_turns()
}

// ---------------------------------------------------------------------------------------------
// Coefficients: near-minimax (Chebyshev-economized) fits, lowest degree first. Each set's
// approximation error is given relative to the quantity it contributes to.

/// `T(z)` with `ln((1 + s)/(1 − s)) = 2s + s·z·T(z)`, `z = s² ∈ [0, 0.02944]`; error 5·10⁻¹⁸.
const LOG_F64: [f64; 7] = [
    0.666666666666667,
    0.39999999999899505,
    0.28571428625975487,
    0.2222221113479508,
    0.18182889125261723,
    0.15331721600556042,
    0.14616449685043406,
];
/// The same `T` for results rounded to f32; error 1.7·10⁻¹¹.
const LOG_F32: [f64; 4] = [
    0.6666666655449709,
    0.40000121839806124,
    0.28550820815960665,
    0.23330467216303835,
];

/// `Q(r)` with `eʳ − 1 = r + r²·Q(r)`, `|r| ≤ ln 2 / 2`; error 3·10⁻¹⁹.
const EXPM1_F64: [f64; 11] = [
    0.5,
    0.1666666666666667,
    0.04166666666666667,
    0.008333333333326141,
    0.0013888888888883752,
    0.00019841269874800493,
    2.4801587325533363e-05,
    2.7557255425746435e-06,
    2.7557273661348637e-07,
    2.510520637395701e-08,
    2.0914679376583935e-09,
];
/// The same `Q` for results rounded to f32; error 3.2·10⁻¹².
const EXPM1_F32: [f64; 7] = [
    0.5,
    0.16666666718997508,
    0.041666666718980845,
    0.008333298483754886,
    0.001388885404961482,
    0.0001989927395864936,
    2.4859578222625295e-05,
];

/// `S'(z)` with `sin(πf/2) = f·(π/2 + z·S'(z))`, `z = f² ∈ [0, 1/4]`; error below 10⁻¹⁸
/// relative to the sine. The leading π/2 is applied as `PI_2_HIGH + PI_2_LOW`, with `f` split in
/// two halves, so that its product is exact: a plain `f·S(z)` carries the rounding of π/2 and of
/// the product, up to 1.6 ulp near the top of a binade.
const SIN_TAIL_F64: [f64; 7] = [
    -0.6459640975062463,
    0.07969262624616692,
    -0.004681754135314827,
    0.0001604411847266723,
    -3.598842717144858e-06,
    5.691927850489633e-08,
    -6.627624938992472e-10,
];
/// π/2 to 26 bits: its product with a 26-bit half of `f` is exact.
const PI_2_HIGH: f64 = 1.570_796_310_901_641_8;
/// π/2 − `PI_2_HIGH`.
const PI_2_LOW: f64 = 1.589_325_477_352_819_6e-8;
/// `C(z)` with `cos(πf/2) = C(f²)`; error 2.1·10⁻¹⁷.
const COS_F64: [f64; 8] = [
    1.0,
    -1.2337005501361697,
    0.2536695079010467,
    -0.02086348076331121,
    0.0009192602741831558,
    -2.520203677046026e-05,
    4.710609726757823e-07,
    -6.321256869628588e-09,
];
/// `S` for results rounded to f32; error 4.7·10⁻¹⁵.
#[allow(clippy::approx_constant)] // a fitted coefficient, not π/2
const SIN_F32: [f64; 6] = [
    1.57079632679489,
    -0.645964097504309,
    0.07969262615574603,
    -0.004681752591458209,
    0.00016042926504495616,
    -3.556386260704784e-06,
];
/// `C` for results rounded to f32; error 7.8·10⁻¹⁴.
const COS_F32: [f64; 6] = [
    0.9999999999999444,
    -1.2337005501201592,
    0.25366950715370434,
    -0.020863468002244645,
    0.0009191617369539572,
    -2.4850963357813638e-05,
];

/// ln 2 to 33 bits: `k·LN2_HI` is exact for every exponent `k`.
const LN2_HI: f64 = 0.6931471803691238;
/// ln 2 − `LN2_HI`.
const LN2_LO: f64 = 1.9082149292705877e-10;
/// 1/ln 2.
const LOG2_E: f64 = core::f64::consts::LOG2_E;
/// 1.5·2⁵²: adding it rounds any `|v| < 2⁵¹` to an integer held in the low bits.
const ROUNDING_SHIFT: f64 = 6_755_399_441_055_744.0;
/// The bits of 1.0 minus the bits of √½: added to the bits of `y`, the exponent field becomes
/// that of `2ᵏ` with `y = 2ᵏ·m`, `m ∈ [√½, √2)`.
const SQRT_HALF_OFFSET: u64 = 0x3ff0_0000_0000_0000 - 0x3fe6_a09e_667f_3bcd;

#[inline(always)]
fn polynomial<const N: usize>(z: f64, coefficients: &[f64; N]) -> f64 {
    let mut sum = coefficients[N - 1];
    let mut i = N - 1;
    while i > 0 {
        i -= 1;
        sum = sum * z + coefficients[i];
    }
    sum
}

/// `(k, m, field)` with `y = 2ᵏ·m`, `m ∈ [√½, √2)`, for a finite normal `y > 0`; `k` as an
/// exact f64, and `field = k + 1023`, the biased exponent of 2ᵏ.
#[inline(always)]
fn split_exponent(y: f64) -> (f64, f64, u64) {
    let bits = y.to_bits();
    let exponent_field = bits.wrapping_add(SQRT_HALF_OFFSET) >> 52;
    let m = f64::from_bits(bits.wrapping_sub(exponent_field.wrapping_sub(1023) << 52));
    // k as f64, exactly: 2⁵² + field, minus 2⁵² + 1023.
    let k = f64::from_bits(0x4330_0000_0000_0000 | exponent_field) - 4_503_599_627_371_519.0;
    (k, m, exponent_field)
}

/// `ln y` to 2⁻³⁵ relative, for results rounded to f32: `k·ln 2 + s·(2 + z·T(z))`
/// without the split constants and the f² correction of the f64 form, which only f64 needs.
#[inline(always)]
fn log_for_f32(y: f64) -> f64 {
    let (k, m, _) = split_exponent(y);
    let f = m - 1.0;
    let s = f / (2.0 + f);
    let z = s * s;
    k * core::f64::consts::LN_2 + s * (2.0 + z * polynomial(z, &LOG_F32))
}

/// `ln(2ʲ·(y + c))` for a finite normal `y > 0`, an exponent adjustment `j` and, when
/// `CORRECTED`, a tiny absolute correction `c` (`|c| ≤ ulp(y)`): `(k + j)·ln 2 + ln m + c/y`.
/// The reciprocal in `c/y` needs only a few bits, so it is two Newton steps from `2 − m`
/// (relative error below 10⁻³) rather than a division.
#[inline(always)]
fn log_of_normal<const CORRECTED: bool>(y: f64, c: f64, exponent_adjustment: f64) -> f64 {
    let (k, m, exponent_field) = split_exponent(y);
    let k = k + exponent_adjustment;
    let f = m - 1.0;
    let s = f / (2.0 + f);
    let z = s * s;
    let half_f_squared = 0.5 * f * f;
    let tail = s * (half_f_squared + z * polynomial(z, &LOG_F64));
    let correction = if CORRECTED {
        let mut reciprocal = 2.0 - m;
        reciprocal *= 2.0 - m * reciprocal;
        reciprocal *= 2.0 - m * reciprocal;
        // 2⁻ᵏ from the exponent field; 0 where it would not be normal (then c = 0 too).
        let inverse_scale = f64::from_bits(2046u64.saturating_sub(exponent_field) << 52);
        c * reciprocal * inverse_scale
    } else {
        0.0
    };
    k * LN2_HI - ((half_f_squared - (tail + (k * LN2_LO + correction))) - f)
}

// The special cases below are selects on values computed for every input, written as
// separate non-short-circuit steps: that is what lets a loop over the kernels vectorize.

#[inline(always)]
fn ln_1p_in_f64(x: f64) -> f64 {
    let y = 1.0 + x;
    // The exact rounding error of 1 + x (Fast2Sum, larger operand first).
    let x_is_larger = x.abs() > 1.0;
    let larger = if x_is_larger { x } else { 1.0 };
    let smaller = if x_is_larger { 1.0 } else { x };
    let c = smaller - (y - larger);
    let log = log_of_normal::<true>(y, c, 0.0);
    let log = if x > -1.0 { log } else { f64::NAN };
    let log = if x == -1.0 { f64::NEG_INFINITY } else { log };
    if (x == 0.0) | (x == f64::INFINITY) {
        x
    } else {
        log
    }
}

/// ln(1 + x) for an f32 `x`, before its rounding to f32. Below 2⁻²⁹ in magnitude 1 + x is not
/// exact in f64, but there ln(1 + x) = x(1 − x/2 + …) is x to f32 precision (and x − x²/2 in
/// f64 is within 2⁻⁵⁸ relative). This is [`ln_1p_wide`] for f32.
#[inline(always)]
pub fn ln_1p_wide_f32(x: f32) -> f64 {
    let x = f64::from(x);
    let log = log_for_f32(1.0 + x);
    let log = if x > -1.0 { log } else { f64::NAN };
    let log = if x == -1.0 { f64::NEG_INFINITY } else { log };
    let log = if x == f64::INFINITY { x } else { log };
    if x.abs() < 1.862_645_149_230_957e-9 {
        x - 0.5 * x * x
    } else {
        log
    }
}

/// ln x for an f32 `x`, before its rounding to f32.
#[inline(always)]
fn ln_wide_f32(x: f32) -> f64 {
    let x = f64::from(x);
    // f32 subnormals are normal in f64.
    let log = log_for_f32(x);
    let log = if x > 0.0 { log } else { f64::NAN };
    let log = if x == 0.0 { f64::NEG_INFINITY } else { log };
    if x == f64::INFINITY { x } else { log }
}

#[inline(always)]
fn ln_in_f64(x: f64) -> f64 {
    // Subnormals: scale by 2⁵⁴ and take 54·ln 2 off.
    let subnormal = x < f64::MIN_POSITIVE;
    let y = if subnormal {
        x * 18_014_398_509_481_984.0
    } else {
        x
    };
    let adjustment = if subnormal { -54.0 } else { 0.0 };
    let log = log_of_normal::<false>(y, 0.0, adjustment);
    let log = if x > 0.0 { log } else { f64::NAN };
    let log = if x == 0.0 { f64::NEG_INFINITY } else { log };
    if x == f64::INFINITY { x } else { log }
}

/// `x = k·ln 2 + r` with `r + δ` the reduced argument to 2⁻¹⁰⁶; returns `(k, r, δ)`.
#[inline(always)]
fn reduce_exponential(x: f64) -> (i64, f64, f64) {
    let shifted = x * LOG2_E + ROUNDING_SHIFT;
    let k_float = shifted - ROUNDING_SHIFT;
    let k = (shifted.to_bits() as i64).wrapping_sub(ROUNDING_SHIFT.to_bits() as i64);
    let high = x - k_float * LN2_HI;
    let low = k_float * LN2_LO;
    let r = high - low;
    let delta = (high - r) - low;
    (k, r, delta)
}

/// 2ᵏ for `−1022 ≤ k ≤ 1023`.
#[inline(always)]
fn power_of_two(k: i64) -> f64 {
    f64::from_bits(((k + 1023) as u64) << 52)
}

#[inline(always)]
fn clamp_exponent_argument(x: f64) -> f64 {
    // Beyond these, eˣ is 0 or ∞ in f64; NaN stays NaN.
    x.clamp(-746.0, 710.0)
}

#[inline(always)]
fn exp_in_f64<const N: usize>(x: f64, coefficients: &[f64; N]) -> f64 {
    let (k, r, delta) = reduce_exponential(clamp_exponent_argument(x));
    let expm1_r = r + r * r * polynomial(r, coefficients);
    let e = 1.0 + (expm1_r + delta);
    // Two factors so that 2ᵏ never leaves the normal range; the second product rounds once.
    let first = k >> 1;
    e * power_of_two(first) * power_of_two(k - first)
}

#[inline(always)]
fn exp_m1_in_f64<const N: usize>(x: f64, coefficients: &[f64; N]) -> f64 {
    let (k, r, delta) = reduce_exponential(clamp_exponent_argument(x));
    // For ln 2 / 2 < |x| < ln 2 (k = ±1), 2ᵏ·(eʳ − 1) + (2ᵏ − 1) cancels (up to 1.94 ulp in
    // f64 before); there eˣ − 1 = 2e + e² with e = e^(x/2) − 1, and x/2 is inside the fitted range.
    let halve = (k != 0) & (x.abs() < core::f64::consts::LN_2);
    let r = if halve { 0.5 * x } else { r };
    let delta = if halve { 0.0 } else { delta };
    let expm1_r = r + r * r * polynomial(r, coefficients) + delta;
    let halved = 2.0 * expm1_r + expm1_r * expm1_r;
    // eˣ − 1 = 2ᵏ·(eʳ − 1) + (2ᵏ − 1): exact 2ᵏ − 1 while k ≤ 52; −1 below k = −60.
    let k_small = if k < -60 { -60 } else { k };
    let scale = power_of_two(if k_small > 52 { 0 } else { k_small });
    let small = scale * expm1_r + (scale - 1.0);
    let first = k >> 1;
    let large = (1.0 + expm1_r) * power_of_two(first) * power_of_two(k - first);
    let result = if k > 52 { large } else { small };
    let result = if halve { halved } else { result };
    if x == 0.0 { x } else { result }
}

#[inline(always)]
fn sin_cos_turns_in_f64<const N: usize, const M: usize, const PRECISE: bool>(
    t: f64,
    sine: &[f64; N],
    cosine: &[f64; M],
) -> (f64, f64) {
    let r = 4.0 * t;
    let shifted = r + ROUNDING_SHIFT;
    let quadrant = shifted.to_bits();
    let f = r - (shifted - ROUNDING_SHIFT);
    let z = f * f;
    let s = if PRECISE {
        // f = f_high + f_low (Veltkamp), f_high with 26 bits: f_high·PI_2_HIGH is exact, and
        // the rest is a correction of relative size 2⁻²⁵ + z·|S'|/(π/2) < 0.11.
        let scaled = f * 134_217_729.0;
        let f_high = scaled - (scaled - f);
        let f_low = f - f_high;
        let correction = (f_low * PI_2_HIGH + f * PI_2_LOW) + f * z * polynomial(z, sine);
        f_high * PI_2_HIGH + correction
    } else {
        f * polynomial(z, sine)
    };
    let c = polynomial(z, cosine);
    // The quadrant is as random as t, so the swap is arithmetic ([`blend`]), never a branch the
    // CPU would mispredict: odd = q mod 2 as 0.0 or 1.0 from the bits (2⁵² + (q mod 2) − 2⁵²,
    // exact), which the compiler cannot turn back into a select. s and c are finite here; a
    // NaN t is replaced below.
    let odd = f64::from_bits(0x4330_0000_0000_0000 | (quadrant & 1)) - 4_503_599_627_370_496.0;
    let a = blend(odd, c, s);
    let b = blend(odd, s, c);
    let sin = f64::from_bits(a.to_bits() ^ ((quadrant & 2) << 62));
    let cos = f64::from_bits(b.to_bits() ^ ((quadrant.wrapping_add(1) & 2) << 62));
    if t.abs() <= 1_099_511_627_776.0 {
        // + 0 turns the −0 of an exact zero into +0.
        (sin + 0.0, cos + 0.0)
    } else {
        (f64::NAN, f64::NAN)
    }
}

/// ln(1 + x) in f64; see the [module table](self) for the bound.
#[inline]
pub fn ln_1p_f64(x: f64) -> f64 {
    ln_1p_in_f64(x)
}
/// ln(1 + x) in f32, computed in f64 and rounded once.
#[inline]
pub fn ln_1p_f32(x: f32) -> f32 {
    ln_1p_wide_f32(x) as f32
}
/// ln x in f64.
#[inline]
pub fn ln_f64(x: f64) -> f64 {
    ln_in_f64(x)
}
/// ln x in f32, computed in f64 and rounded once.
#[inline]
pub fn ln_f32(x: f32) -> f32 {
    ln_wide_f32(x) as f32
}
/// eˣ in f64.
#[inline]
pub fn exp_f64(x: f64) -> f64 {
    exp_in_f64(x, &EXPM1_F64)
}
/// eˣ in f32, computed in f64 and rounded once.
#[inline]
pub fn exp_f32(x: f32) -> f32 {
    exp_in_f64(f64::from(x), &EXPM1_F32) as f32
}
/// eˣ − 1 in f64.
#[inline]
pub fn exp_m1_f64(x: f64) -> f64 {
    exp_m1_in_f64(x, &EXPM1_F64)
}
/// eˣ − 1 in f32, computed in f64 and rounded once.
#[inline]
pub fn exp_m1_f32(x: f32) -> f32 {
    exp_m1_in_f64(f64::from(x), &EXPM1_F32) as f32
}
/// `(sin 2πt, cos 2πt)` in f64.
#[inline]
pub fn sin_cos_turns_f64(t: f64) -> (f64, f64) {
    sin_cos_turns_in_f64::<7, 8, true>(t, &SIN_TAIL_F64, &COS_F64)
}
/// `(sin 2πt, cos 2πt)` in f32, computed in f64 and rounded once.
#[inline]
pub fn sin_cos_turns_f32(t: f32) -> (f32, f32) {
    let (s, c) = sin_cos_turns_in_f64::<6, 6, false>(f64::from(t), &SIN_F32, &COS_F32);
    (s as f32, c as f32)
}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::*;

    #[test]
    fn exact_points() {
        assert_eq!(sin_cos_turns_f64(0.0), (0.0, 1.0));
        assert_eq!(sin_cos_turns_f64(0.25), (1.0, 0.0));
        assert_eq!(sin_cos_turns_f64(0.5), (0.0, -1.0));
        assert_eq!(sin_cos_turns_f64(0.75), (-1.0, 0.0));
        assert_eq!(sin_cos_turns_f64(-0.25), (-1.0, 0.0));
        assert!(sin_cos_turns_f64(f64::NAN).0.is_nan());
        assert!(sin_cos_turns_f64(f64::INFINITY).1.is_nan());
        assert_eq!(ln_1p_f64(0.0).to_bits(), 0);
        assert_eq!(ln_1p_f64(-0.0).to_bits(), (-0.0f64).to_bits());
        assert_eq!(ln_1p_f64(-1.0), f64::NEG_INFINITY);
        assert!(ln_1p_f64(-1.5).is_nan());
        assert!(ln_1p_f64(f64::NAN).is_nan());
        assert_eq!(ln_1p_f64(f64::INFINITY), f64::INFINITY);
        assert_eq!(ln_f64(1.0), 0.0);
        assert_eq!(ln_f64(0.0), f64::NEG_INFINITY);
        assert!(ln_f64(-0.1).is_nan());
        assert_eq!(exp_f64(0.0), 1.0);
        assert_eq!(exp_f64(-1000.0), 0.0);
        assert_eq!(exp_f64(1000.0), f64::INFINITY);
        assert_eq!(exp_f64(f64::NEG_INFINITY), 0.0);
        assert!(exp_f64(f64::NAN).is_nan());
        assert_eq!(exp_m1_f64(-1000.0), -1.0);
        assert_eq!(exp_m1_f64(1000.0), f64::INFINITY);
        assert_eq!(exp_m1_f32(-0.0).to_bits(), (-0.0f32).to_bits());
        assert_eq!(exp_f32(100.0), f32::INFINITY);
        assert_eq!(ln_f32(f32::from_bits(1)), -103.27893);
    }

    #[test]
    fn sqrt_is_libm_bit_for_bit() {
        let mut bits = 0x9e37_79b9_7f4a_7c15u64;
        for _ in 0..100_000 {
            bits = bits
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            let x = f64::from_bits(bits >> 1);
            let y = f32::from_bits((bits >> 33) as u32);
            assert_eq!(
                sqrt_f64(x).to_bits(),
                num_traits::Float::sqrt(x).to_bits(),
                "{x:e}"
            );
            assert_eq!(
                sqrt_f32(y).to_bits(),
                num_traits::Float::sqrt(y).to_bits(),
                "{y:e}"
            );
        }
        assert!(sqrt_f64(-1.0).is_nan());
        assert_eq!(sqrt_f32(-0.0).to_bits(), (-0.0f32).to_bits());
    }

    fn ulps(a: f64, b: f64) -> f64 {
        ((a - b) / (b.abs() * f64::EPSILON)).abs()
    }

    /// A quick in-crate check against libm on a grid; the full verification against a
    /// double-double reference is `cargo xtask stress`.
    #[test]
    fn agree_with_libm_on_a_grid() {
        let mut worst = [0.0f64; 6];
        for i in 1..200_000u32 {
            let u = f64::from(i) / 200_000.0;
            worst[0] = worst[0].max(ulps(ln_1p_f64(-u), (-u).ln_1p()));
            worst[1] = worst[1].max(ulps(ln_f64(u * 1e3), (u * 1e3).ln()));
            let x = (u - 0.5) * 1400.0;
            worst[2] = worst[2].max(ulps(exp_f64(x), x.exp()));
            let y = (u - 0.5) * 4.0;
            worst[3] = worst[3].max(ulps(exp_m1_f64(y), y.exp_m1()));
            let (s, c) = sin_cos_turns_f64(u);
            let (s_ref, c_ref) = (core::f64::consts::TAU * u).sin_cos();
            // The reference's own argument 2π·u carries a rounding of up to 2π·u·2⁻⁵³.
            let slack = core::f64::consts::TAU * u * f64::EPSILON;
            worst[4] = worst[4].max((s - s_ref).abs() / (slack + s_ref.abs() * f64::EPSILON));
            worst[5] = worst[5].max((c - c_ref).abs() / (slack + c_ref.abs() * f64::EPSILON));
        }
        for (name, w) in ["ln_1p", "ln", "exp", "exp_m1", "sin", "cos"]
            .iter()
            .zip(worst)
        {
            std::println!("{name}: {w:.3} ulp from libm");
            assert!(w <= 3.0, "{name}: {w} ulp from libm");
        }
    }
}
