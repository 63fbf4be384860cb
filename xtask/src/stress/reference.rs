//! A double-double reference for the math kernels: `ln x`, `ln(1 + x)`, `eˣ`, `eˣ − 1` and
//! `(sin 2πt, cos 2πt)` to about 2⁻¹⁰⁰ relative, and the error of a result in ulps of f32 or
//! f64 at the true value.
//!
//! A [`DoubleDouble`] is an unevaluated sum `hi + lo` with `|lo| ≤ ulp(hi)/2`: about 106 bits.
//! Its sums and products are built on the two exact transformations, `a + b = s + e`
//! ([`two_sum`]) and `a·b = p + e` ([`two_product`], with `f64::mul_add`, which std computes
//! exactly rounded on every target), and each operation's relative error is a few units of
//! 2⁻¹⁰⁶.
//!
//! The functions reduce their argument exactly and then sum a short series:
//! - `ln y`: `y = 2ᵏ·m`, `m ∈ (√½, √2]`, then `m = c·(1 + s)/(1 − s)` with `c = j/128` the
//!   nearest table point, so `|s| < 2⁻⁸·⁵` and `ln m = ln c + 2 artanh s` with
//!   `artanh s = s + s³/3 + s⁵/5 + …`;
//! - `eˣ`: `x = k·ln 2 + j/256 + g` with `ln 2` to 160 bits, `|g| ≤ 2⁻⁹`, and the Taylor series
//!   of `eᵍ − 1`;
//! - `sin 2πt`, `cos 2πt`: `4t = q + f` with `q` the nearest integer (exact in f64), then
//!   `f = j/64 + g` and `(π/2)·f = (π/2)·j/64 + h`, `|h| ≤ π/256`, with the Taylor series of
//!   `sin h`, `cos h` and the angle-addition formulas.
//!
//! The table values (`ln c`, `e^(j/256)`, `sin` and `cos` of `(π/2)·j/64`) are computed once,
//! by the same series without the table reduction (longer, since the argument is larger).
//! Results that can be far outside f64's range or subnormal are returned as a [`Scaled`]
//! value, a double-double times a power of two, so that no precision is lost there.
//!
//! (Over 600 lines: double-double arithmetic and five reference functions with their tests;
//! splitting the functions from the arithmetic they are checked with would hide the error
//! analysis that ties them.)

/// `hi + lo`, with `|lo| ≤ ulp(hi)/2`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DoubleDouble {
    /// The leading part: the sum rounded to f64.
    pub hi: f64,
    /// The rounding error of `hi`.
    pub lo: f64,
}

/// `s + e = a + b` exactly, with `s` the rounded sum.
#[inline(always)]
pub fn two_sum(a: f64, b: f64) -> DoubleDouble {
    let s = a + b;
    let b_virtual = s - a;
    let a_virtual = s - b_virtual;
    DoubleDouble {
        hi: s,
        lo: (a - a_virtual) + (b - b_virtual),
    }
}

/// `s + e = a + b` exactly when `|a| ≥ |b|` (or `a = 0`).
#[inline(always)]
fn fast_two_sum(a: f64, b: f64) -> DoubleDouble {
    let s = a + b;
    DoubleDouble {
        hi: s,
        lo: b - (s - a),
    }
}

/// `p + e = a·b` exactly (barring underflow), with `p` the rounded product.
#[inline(always)]
pub fn two_product(a: f64, b: f64) -> DoubleDouble {
    let p = a * b;
    DoubleDouble {
        hi: p,
        lo: a.mul_add(b, -p),
    }
}

/// 2ⁿ for `−1022 ≤ n ≤ 1023`.
fn power_of_two(n: i32) -> f64 {
    debug_assert!((-1022..=1023).contains(&n));
    f64::from_bits(((n + 1023) as u64) << 52)
}

/// `x·2ⁿ`, exact unless the result leaves the normal range.
pub fn scale(mut x: f64, mut n: i32) -> f64 {
    while n > 1000 {
        x *= power_of_two(1000);
        n -= 1000;
    }
    while n < -1000 {
        x *= power_of_two(-1000);
        n += 1000;
    }
    x * power_of_two(n)
}

/// `⌊log₂ |x|⌋` for a finite nonzero `x`, subnormals included.
pub fn exponent_of(x: f64) -> i32 {
    let field = ((x.to_bits() >> 52) & 0x7ff) as i32;
    if field == 0 {
        exponent_of(x * power_of_two(600)) - 600
    } else {
        field - 1023
    }
}

impl DoubleDouble {
    /// Zero.
    pub const ZERO: Self = Self { hi: 0.0, lo: 0.0 };
    /// One.
    pub const ONE: Self = Self { hi: 1.0, lo: 0.0 };

    /// `x` exactly.
    #[inline(always)]
    pub const fn from_f64(x: f64) -> Self {
        Self { hi: x, lo: 0.0 }
    }

    /// `hi + lo` rounded to f64.
    #[inline(always)]
    pub fn to_f64(self) -> f64 {
        self.hi + self.lo
    }

    /// `−self`.
    #[inline(always)]
    pub fn negate(self) -> Self {
        Self {
            hi: -self.hi,
            lo: -self.lo,
        }
    }

    /// `self + other`, relative error ≤ 3·2⁻¹⁰⁶.
    #[inline(always)]
    pub fn add(self, other: Self) -> Self {
        let s = two_sum(self.hi, other.hi);
        let t = two_sum(self.lo, other.lo);
        let u = fast_two_sum(s.hi, s.lo + t.hi);
        fast_two_sum(u.hi, u.lo + t.lo)
    }

    /// `self − other`.
    #[inline(always)]
    pub fn subtract(self, other: Self) -> Self {
        self.add(other.negate())
    }

    /// `self + y`, relative error ≤ 2·2⁻¹⁰⁶.
    #[inline(always)]
    pub fn add_f64(self, y: f64) -> Self {
        let s = two_sum(self.hi, y);
        fast_two_sum(s.hi, self.lo + s.lo)
    }

    /// `self·other`, relative error ≤ 5·2⁻¹⁰⁶.
    #[inline(always)]
    pub fn multiply(self, other: Self) -> Self {
        let p = two_product(self.hi, other.hi);
        let cross = self.lo.mul_add(other.hi, self.hi * other.lo);
        fast_two_sum(p.hi, p.lo + cross)
    }

    /// `self·y`, relative error ≤ 2·2⁻¹⁰⁶.
    #[inline(always)]
    pub fn multiply_f64(self, y: f64) -> Self {
        let p = two_product(self.hi, y);
        fast_two_sum(p.hi, self.lo.mul_add(y, p.lo))
    }

    /// `self²`.
    #[inline(always)]
    pub fn square(self) -> Self {
        self.multiply(self)
    }

    /// `self/other`: two quotient digits, each from an exact remainder; relative error about
    /// 2⁻¹⁰⁴.
    #[inline(always)]
    pub fn divide(self, other: Self) -> Self {
        let q1 = self.hi / other.hi;
        let remainder = self.subtract(other.multiply_f64(q1));
        let q2 = remainder.hi / other.hi;
        let remainder = remainder.subtract(other.multiply_f64(q2));
        let q3 = remainder.hi / other.hi;
        let q = fast_two_sum(q1, q2);
        q.add_f64(q3)
    }

    /// `self·2ⁿ`, exact while both parts stay normal.
    #[inline(always)]
    pub fn scale(self, n: i32) -> Self {
        Self {
            hi: scale(self.hi, n),
            lo: scale(self.lo, n),
        }
    }

    /// The exact order of two double-doubles (both normalized).
    #[cfg(test)]
    pub fn compare(self, other: Self) -> std::cmp::Ordering {
        let d = self.subtract(other);
        d.hi.partial_cmp(&0.0).unwrap_or(std::cmp::Ordering::Equal)
    }
}

/// `mantissa·2^exponent`, with `|mantissa.hi| ∈ [1, 2)` (or a zero mantissa).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scaled {
    /// The significant digits.
    pub mantissa: DoubleDouble,
    /// The power of two.
    pub exponent: i32,
}

impl Scaled {
    /// Zero.
    pub const ZERO: Self = Self {
        mantissa: DoubleDouble::ZERO,
        exponent: 0,
    };

    /// `value·2^exponent`, normalized.
    pub fn new(value: DoubleDouble, exponent: i32) -> Self {
        if value.hi == 0.0 {
            return Self::ZERO;
        }
        let e = exponent_of(value.hi);
        Self {
            mantissa: value.scale(-e),
            exponent: exponent + e,
        }
    }

    /// A double-double in f64's range.
    pub fn from_double_double(value: DoubleDouble) -> Self {
        Self::new(value, 0)
    }

    /// `−self`.
    pub fn negate(self) -> Self {
        Self {
            mantissa: self.mantissa.negate(),
            exponent: self.exponent,
        }
    }

    /// The value as a double-double (exact while it is in f64's normal range).
    #[cfg(test)]
    pub fn to_double_double(self) -> DoubleDouble {
        self.mantissa.scale(self.exponent)
    }

    /// The value rounded to f64 (approximately, where it is subnormal).
    pub fn to_f64(self) -> f64 {
        scale(self.mantissa.hi, self.exponent) + scale(self.mantissa.lo, self.exponent)
    }

    /// `⌊log₂ |value|⌋` (`None` for zero).
    pub fn binade(self) -> Option<i32> {
        let m = self.mantissa;
        if m.hi == 0.0 {
            return None;
        }
        // |hi| = 1 with lo of the other sign: the value is just below 1 in magnitude.
        let below = m.hi.abs() == 1.0 && m.lo != 0.0 && (m.lo < 0.0) != (m.hi < 0.0);
        Some(self.exponent - i32::from(below))
    }
}

/// A binary floating-point format: f32 or f64.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Format {
    /// Significand bits, the implicit one included: 24 or 53.
    pub precision: i32,
    /// The exponent of the smallest normal number: −126 or −1022.
    pub min_exponent: i32,
}

impl Format {
    /// IEEE binary32.
    pub const F32: Self = Self {
        precision: 24,
        min_exponent: -126,
    };
    /// IEEE binary64.
    pub const F64: Self = Self {
        precision: 53,
        min_exponent: -1022,
    };

    /// The exponent of the spacing of this format at `|value|` (its ulp there).
    pub fn ulp_exponent(self, value: Scaled) -> i32 {
        let e = value.binade().unwrap_or(self.min_exponent);
        e.max(self.min_exponent) - (self.precision - 1)
    }
}

/// `|y − v|` in ulps of `format` at the true value `v` (the spacing of the format at `|v|`);
/// `y` is a value of the format, held in f64. NaN for a NaN `y`, ∞ for an infinite one.
pub fn ulp_error(y: f64, v: Scaled, format: Format) -> f64 {
    if !y.is_finite() {
        return y.abs();
    }
    let ulp = format.ulp_exponent(v);
    let m = v.mantissa;
    // y·2^(−exponent) is exact: y is within a few binades of v (or the error is huge anyway).
    let y_scaled = scale(y, -v.exponent);
    let d = two_sum(y_scaled, -m.hi);
    let difference = d.hi + (d.lo - m.lo);
    scale(difference.abs(), v.exponent - ulp)
}

// --- constants ------------------------------------------------------------------------------

/// ln 2 = `LN2[0] + LN2[1] + LN2[2]` to about 2⁻¹⁶⁰.
pub const LN2: [f64; 3] = [
    f64::from_bits(0x3fe6_2e42_fefa_39ef),
    f64::from_bits(0x3c7a_bc9e_3b39_803f),
    f64::from_bits(0x3907_b57a_079a_1934),
];
/// π/2 = `HALF_PI[0] + HALF_PI[1] + HALF_PI[2]` to about 2⁻¹⁶⁰.
pub const HALF_PI: [f64; 3] = [
    f64::from_bits(0x3ff9_21fb_5444_2d18),
    f64::from_bits(0x3c91_a626_3314_5c07),
    f64::from_bits(0xb91f_1976_b7ed_8fbc),
];

/// Table points of the logarithm: `c = j/128` for `j` in this range covers `(√½, √2]`.
const LN_FIRST: i32 = 90;
const LN_LAST: i32 = 182;
/// Table points of the exponential: `j/256` for `|j| ≤ EXP_POINTS` covers `|r| ≤ ln 2/2`.
const EXP_POINTS: i32 = 90;
/// Table points of sine and cosine: `(π/2)·j/64` for `|j| ≤ 32`.
const TURN_POINTS: i32 = 32;

/// `k·ln 2` as a double-double, for an integer `|k| < 2²⁰`.
#[inline(always)]
fn multiple_of_ln2(k: f64) -> DoubleDouble {
    two_product(k, LN2[0])
        .add(two_product(k, LN2[1]))
        .add_f64(k * LN2[2])
}

/// `(π/2)·g` as a double-double.
#[inline(always)]
fn half_pi_times(g: f64) -> DoubleDouble {
    DoubleDouble {
        hi: HALF_PI[0],
        lo: HALF_PI[1],
    }
    .multiply_f64(g)
    .add_f64(HALF_PI[2] * g)
}

/// `Σ cᵢ zⁱ` over the first `terms` coefficients: those from `split` on in f64 (with
/// `z.hi`), those below in double-double. The caller picks `split` so that `|z|^split` times
/// the tail is below 2⁻⁵³ of the sum.
#[inline(always)]
fn mixed_horner(z: DoubleDouble, coefficients: &[DoubleDouble], split: usize) -> DoubleDouble {
    let mut tail = 0.0f64;
    for c in coefficients[split..].iter().rev() {
        tail = tail.mul_add(z.hi, c.hi);
    }
    let mut sum = DoubleDouble::from_f64(tail);
    for c in coefficients[..split].iter().rev() {
        sum = sum.multiply(z).add(*c);
    }
    sum
}

/// [`mixed_horner`] with no more terms and double-double steps than `|z|` needs, for
/// coefficients that do not grow (`|cₙ| ≤ |c₀|`): the terms stop below 2⁻¹¹² of `c₀` and the
/// f64 part starts below 2⁻⁵⁶ of it. The full counts are the bounds for the largest `|z|`.
#[inline(always)]
fn adaptive_horner(
    z: DoubleDouble,
    coefficients: &[DoubleDouble],
    terms: usize,
    split: usize,
) -> DoubleDouble {
    // |z| < 2^-(bits).
    let bits = if z.hi == 0.0 {
        1100
    } else {
        (-exponent_of(z.hi) - 1).max(1) as usize
    };
    let terms = terms.min(1 + 112usize.div_ceil(bits));
    let split = split.min(56usize.div_ceil(bits)).min(terms);
    mixed_horner(z, &coefficients[..terms], split)
}

/// The reference functions, with their tables.
pub struct Reference {
    /// `1/(2n + 1)`.
    odd_reciprocals: Vec<DoubleDouble>,
    /// `1/n!`.
    inverse_factorials: Vec<DoubleDouble>,
    /// `ln(j/128)`, `j = LN_FIRST ..= LN_LAST`.
    ln_points: Vec<DoubleDouble>,
    /// `e^(j/256)` and `e^(j/256) − 1`, `j = −EXP_POINTS ..= EXP_POINTS`.
    exp_points: Vec<(DoubleDouble, DoubleDouble)>,
    /// `sin` and `cos` of `(π/2)·j/64`, `j = −TURN_POINTS ..= TURN_POINTS`.
    turn_points: Vec<(DoubleDouble, DoubleDouble)>,
    /// `(−1)ⁿ/(2n + 1)!` and `(−1)ⁿ/(2n)!`.
    sine_coefficients: Vec<DoubleDouble>,
    cosine_coefficients: Vec<DoubleDouble>,
    /// `(−1)ⁿ/(n + 1)`: `ln(1 + x) = x·Σ cₙ xⁿ`.
    log1p_coefficients: Vec<DoubleDouble>,
}

impl Default for Reference {
    fn default() -> Self {
        Self::new()
    }
}

impl Reference {
    /// Builds the tables (a few thousand double-double operations).
    pub fn new() -> Self {
        let odd_reciprocals: Vec<DoubleDouble> = (0..40)
            .map(|n| DoubleDouble::ONE.divide(DoubleDouble::from_f64(f64::from(2 * n + 1))))
            .collect();
        let mut inverse_factorials = vec![DoubleDouble::ONE];
        for n in 1..40 {
            let previous = inverse_factorials[n - 1];
            inverse_factorials.push(previous.divide(DoubleDouble::from_f64(n as f64)));
        }
        let alternate = |start: usize| -> Vec<DoubleDouble> {
            (0..20)
                .map(|n| {
                    let c = inverse_factorials[2 * n + start];
                    if n % 2 == 0 { c } else { c.negate() }
                })
                .collect()
        };
        let sine_coefficients = alternate(1);
        let cosine_coefficients = alternate(0);
        let log1p_coefficients = (0..8)
            .map(|n| {
                let c = DoubleDouble::ONE.divide(DoubleDouble::from_f64(f64::from(n + 1)));
                if n % 2 == 0 { c } else { c.negate() }
            })
            .collect();
        let mut reference = Self {
            odd_reciprocals,
            inverse_factorials,
            ln_points: Vec::new(),
            exp_points: Vec::new(),
            turn_points: Vec::new(),
            sine_coefficients,
            cosine_coefficients,
            log1p_coefficients,
        };
        reference.ln_points = (LN_FIRST..=LN_LAST)
            .map(|j| reference.ln_by_series(f64::from(j) / 128.0))
            .collect();
        reference.exp_points = (-EXP_POINTS..=EXP_POINTS)
            .map(|j| {
                let expm1 =
                    reference.exp_m1_by_series(DoubleDouble::from_f64(f64::from(j) / 256.0));
                (expm1.add_f64(1.0), expm1)
            })
            .collect();
        reference.turn_points = (-TURN_POINTS..=TURN_POINTS)
            .map(|j| {
                let x = half_pi_times(f64::from(j) / 64.0);
                reference.sin_cos_by_series(x)
            })
            .collect();
        reference
    }

    /// `ln c` for `c ∈ [0.7, 1.43]` by `2 artanh((c − 1)/(c + 1))`, 40 terms (`s² < 0.03`).
    pub fn ln_by_series(&self, c: f64) -> DoubleDouble {
        // c − 1 is exact (Sterbenz).
        let s = DoubleDouble::from_f64(c - 1.0).divide(DoubleDouble::from_f64(1.0).add_f64(c));
        let z = s.square();
        let series = mixed_horner(z, &self.odd_reciprocals, self.odd_reciprocals.len());
        s.multiply(series).scale(1)
    }

    /// `eˣ − 1` for `|x| ≤ 0.36` by its Taylor series, 40 terms.
    pub fn exp_m1_by_series(&self, x: DoubleDouble) -> DoubleDouble {
        let n = self.inverse_factorials.len();
        // (eˣ − 1)/x = Σ xⁿ/(n + 1)!.
        x.multiply(mixed_horner(x, &self.inverse_factorials[1..], n - 1))
    }

    /// `(sin x, cos x)` for `|x| ≤ π/4` by their Taylor series, 20 terms each.
    pub fn sin_cos_by_series(&self, x: DoubleDouble) -> (DoubleDouble, DoubleDouble) {
        let z = x.square();
        let sine = x.multiply(mixed_horner(z, &self.sine_coefficients, 20));
        let cosine = mixed_horner(z, &self.cosine_coefficients, 20);
        (sine, cosine)
    }

    /// `ln y` for a positive double-double with a normal `y.hi`.
    #[inline]
    pub fn ln_double_double(&self, y: DoubleDouble) -> DoubleDouble {
        let mut k = exponent_of(y.hi);
        let mut m = y.scale(-k);
        if m.hi > std::f64::consts::SQRT_2 {
            m = m.scale(-1);
            k += 1;
        }
        let j = (m.hi * 128.0).round() as i32;
        let c = f64::from(j) / 128.0;
        // m.hi − c is exact: c/2 ≤ m.hi ≤ 2c.
        let numerator = two_sum(m.hi - c, m.lo);
        let denominator = m.add_f64(c);
        let s = numerator.divide(denominator);
        let z = s.square();
        // 2 artanh s = 2s + 2s·z·Σ zⁿ/(2n + 3); z < 2⁻¹⁷, so six terms and all but two in
        // f64 leave an error below 2⁻¹⁰⁵ of the result.
        let series = adaptive_horner(z, &self.odd_reciprocals[1..], 6, 2);
        let two_s = s.scale(1);
        let ln_m = two_s.multiply(z).multiply(series).add(two_s);
        let ln_c = self.ln_points[(j - LN_FIRST) as usize];
        multiple_of_ln2(f64::from(k)).add(ln_c).add(ln_m)
    }

    /// `ln x` for a finite `x > 0`.
    pub fn ln(&self, x: f64) -> Scaled {
        let (y, adjustment) = if x < f64::MIN_POSITIVE {
            (x * power_of_two(64), -64.0)
        } else {
            (x, 0.0)
        };
        let log = self.ln_double_double(DoubleDouble::from_f64(y));
        Scaled::from_double_double(log.add(multiple_of_ln2(adjustment)))
    }

    /// `ln(1 + x)` for a finite `x > −1`.
    pub fn ln_1p(&self, x: f64) -> Scaled {
        if x == 0.0 {
            return Scaled::ZERO;
        }
        if x.abs() < power_of_two(-25) {
            // x·(1 − x/2 + x²/3 − x³/4 + x⁴/5), the next term below 2⁻¹²⁵ relative.
            let series = adaptive_horner(DoubleDouble::from_f64(x), &self.log1p_coefficients, 5, 5);
            return scaled_product(series, x);
        }
        Scaled::from_double_double(self.ln_double_double(two_sum(1.0, x)))
    }

    /// `x = k·ln 2 + r + g` pieces: `(k, j, g)` with `r = j/256` and `g` a double-double,
    /// `|g| ≤ 2⁻⁹`, for `|x| ≤ 1500`.
    #[inline]
    fn reduce_exponential(&self, x: f64) -> (i32, i32, DoubleDouble) {
        let k = (x * std::f64::consts::LOG2_E).round();
        let p = two_product(k, LN2[0]);
        // x − p.hi is exact when k ≠ 0 (they agree to within a factor of 2), and x when k = 0.
        let r = two_sum(x, -p.hi)
            .add_f64(-p.lo)
            .subtract(two_product(k, LN2[1]))
            .add_f64(-k * LN2[2]);
        let j = (r.hi * 256.0).round() as i32;
        let g = two_sum(r.hi - f64::from(j) / 256.0, r.lo);
        (k as i32, j, g)
    }

    /// `eᵍ − 1` for `|g| ≤ 2⁻⁸`: `g·Σ gⁿ/(n + 1)!` with ten terms, the first five in
    /// double-double.
    #[inline(always)]
    fn exp_m1_small(&self, g: DoubleDouble) -> DoubleDouble {
        g.multiply(adaptive_horner(g, &self.inverse_factorials[1..], 10, 5))
    }

    /// `eʳ` and `eʳ − 1` with `r = j/256 + g`.
    #[inline(always)]
    fn exp_of_reduced(&self, j: i32, g: DoubleDouble) -> (DoubleDouble, DoubleDouble) {
        let (point, point_m1) = self.exp_points[(j + EXP_POINTS) as usize];
        let eg_m1 = self.exp_m1_small(g);
        let tail = point.multiply(eg_m1);
        (point.add(tail), point_m1.add(tail))
    }

    /// `eˣ` for `|x| ≤ 1500` (outside f64's range too).
    pub fn exp(&self, x: f64) -> Scaled {
        let (k, j, g) = self.reduce_exponential(x);
        let (e, _) = self.exp_of_reduced(j, g);
        Scaled::new(e, k)
    }

    /// `eˣ − 1` for `x ≤ 1500`.
    pub fn exp_m1(&self, x: f64) -> Scaled {
        if x == 0.0 {
            return Scaled::ZERO;
        }
        if x.abs() < power_of_two(-30) {
            // x·(1 + x/2 + x²/6 + x³/24), the next term below 2⁻¹²⁶ relative.
            let series = adaptive_horner(
                DoubleDouble::from_f64(x),
                &self.inverse_factorials[1..],
                4,
                4,
            );
            return scaled_product(series, x);
        }
        if x < -800.0 {
            // −1 + eˣ with eˣ < 2⁻¹¹⁵⁰.
            return Scaled::from_double_double(DoubleDouble::from_f64(-1.0));
        }
        let (k, j, g) = self.reduce_exponential(x);
        let (e, e_m1) = self.exp_of_reduced(j, g);
        if k == 0 {
            Scaled::from_double_double(e_m1)
        } else if k > 1000 {
            // The −1 is below 2⁻¹⁰⁰⁰ of the result.
            Scaled::new(e, k)
        } else {
            Scaled::from_double_double(e.scale(k).add_f64(-1.0))
        }
    }

    /// `(sin 2πt, cos 2πt)` for `|t| ≤ 2⁵⁰`.
    pub fn sin_cos_turns(&self, t: f64) -> [Scaled; 2] {
        let r = 4.0 * t;
        let q = r.round();
        // Exact: |r − q| ≤ 1/2 and q/2 ≤ r ≤ 2q when q ≠ 0.
        let f = r - q;
        let quadrant = (q as i64).rem_euclid(4);
        let j = (f * 64.0).round() as i32;
        // Exact as above.
        let g = f - f64::from(j) / 64.0;
        let (sine, cosine) = if j == 0 {
            // sin h = h·S(h²): a tiny g is scaled up first so that h keeps all its digits.
            let shift = if g.abs() < power_of_two(-900) {
                1100
            } else {
                0
            };
            let h = half_pi_times(g);
            let z = h.square();
            let h_scaled = half_pi_times(scale(g, shift));
            let sine = Scaled::new(
                h_scaled.multiply(adaptive_horner(z, &self.sine_coefficients, 7, 4)),
                -shift,
            );
            let cosine = adaptive_horner(z, &self.cosine_coefficients, 7, 4);
            (sine, Scaled::from_double_double(cosine))
        } else {
            let h = half_pi_times(g);
            let z = h.square();
            let sin_h = h.multiply(adaptive_horner(z, &self.sine_coefficients, 7, 4));
            let cos_h = adaptive_horner(z, &self.cosine_coefficients, 7, 4);
            let (sin_a, cos_a) = self.turn_points[(j + TURN_POINTS) as usize];
            let sine = sin_a.multiply(cos_h).add(cos_a.multiply(sin_h));
            let cosine = cos_a.multiply(cos_h).subtract(sin_a.multiply(sin_h));
            (
                Scaled::from_double_double(sine),
                Scaled::from_double_double(cosine),
            )
        };
        match quadrant {
            0 => [sine, cosine],
            1 => [cosine, sine.negate()],
            2 => [sine.negate(), cosine.negate()],
            _ => [cosine.negate(), sine],
        }
    }
}

/// `x·series`, with `x` scaled up first where it is tiny so that no digit is lost.
fn scaled_product(series: DoubleDouble, x: f64) -> Scaled {
    let shift = if x.abs() < power_of_two(-900) {
        1100
    } else {
        0
    };
    Scaled::new(series.multiply_f64(scale(x, shift)), -shift)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dd(hi: u64, lo: u64) -> DoubleDouble {
        DoubleDouble {
            hi: f64::from_bits(hi),
            lo: f64::from_bits(lo),
        }
    }

    /// The relative difference of a reference value from a known one, in units of 2⁻¹⁰⁰.
    fn relative(got: Scaled, want: DoubleDouble, want_exponent: i32) -> f64 {
        let want = Scaled::new(want, want_exponent);
        assert_eq!(got.exponent, want.exponent, "{got:?} vs {want:?}");
        let d = got.mantissa.subtract(want.mantissa);
        (d.to_f64() / want.mantissa.hi).abs() * scale(1.0, 100)
    }

    /// Values computed with mpmath at 400 bits, as the two leading f64 parts.
    #[test]
    fn known_values() {
        let r = Reference::new();
        let checks: Vec<(&str, Scaled, DoubleDouble, i32)> = vec![
            (
                "ln 10",
                r.ln(10.0),
                dd(0x40026bb1bbb55516, 0xbcaf48ad494ea3e9),
                0,
            ),
            (
                "ln 0.75",
                r.ln(0.75),
                dd(0xbfd269621134db92, 0xbc7e0efadd9db02b),
                0,
            ),
            (
                "ln 1e-310",
                r.ln(1e-310),
                dd(0xc0864e69394d9508, 0xbd035918fe61c196),
                0,
            ),
            (
                "ln 1.7e308",
                r.ln(1.7e308),
                dd(0x40862dd08fdc6f88, 0x3d216a687db2877d),
                0,
            ),
            (
                "e",
                r.exp(1.0),
                dd(0x4005bf0a8b145769, 0x3ca4d57ee2b1013a),
                0,
            ),
            (
                "exp −0.3",
                r.exp(-0.3),
                dd(0x3fe7b4c869c37c05, 0xbc40a730392f0d98),
                0,
            ),
            (
                "exp 700.5",
                r.exp(700.5),
                dd(0x3ff8625c7d4f56c2, 0x3c9cc8f03140c197),
                1010,
            ),
            (
                "exp −740.25",
                r.exp(-740.25),
                dd(0x3ff081c3356076b3, 0xbc6f28fbf0796256),
                -1068,
            ),
            (
                "expm1 1e-5",
                r.exp_m1(1e-5),
                dd(0x3ee4f8bc681cdfb6, 0xbb77835766a354c2),
                0,
            ),
            (
                "expm1 −0.3",
                r.exp_m1(-0.3),
                dd(0xbfd0966f2c7907f6, 0xbc40a730392f0d98),
                0,
            ),
            (
                "expm1 30.5",
                r.exp_m1(30.5),
                dd(0x42b0063f4e687aa2, 0xbf56f17291855c23),
                0,
            ),
            (
                "sin 2π·0.1",
                r.sin_cos_turns(0.1)[0],
                dd(0x3fe2cf2304755a5e, 0x3c77626555ddf7ef),
                0,
            ),
            (
                "cos 2π·0.1",
                r.sin_cos_turns(0.1)[1],
                dd(0x3fe9e3779b97f4a8, 0xbc8b79a21b471918),
                0,
            ),
            (
                "sin 2π·0.3",
                r.sin_cos_turns(0.3)[0],
                dd(0x3fee6f0e13445500, 0xbc8bf9ff95c4d098),
                0,
            ),
            (
                "cos 2π·0.3",
                r.sin_cos_turns(0.3)[1],
                dd(0xbfd3c6ef372fe94e, 0xbc74328e56a95d11),
                0,
            ),
            (
                "sin 2π·−0.7",
                r.sin_cos_turns(-0.7)[0],
                dd(0x3fee6f0e134454ff, 0xbc8a1bad0ee0ed07),
                0,
            ),
            (
                "sin 2π·1e-300",
                r.sin_cos_turns(1e-300)[0],
                dd(0x4050d4cab14b6bc0, 0xbcf94740832a8bff),
                -1000,
            ),
            (
                "ln1p(−0.5 + 2⁻³⁰)",
                r.ln_1p(-0.5 + scale(1.0, -30)),
                dd(0xbfe62e42fdfa39ef, 0xbc7cbc9e3b2ed595),
                0,
            ),
            (
                "ln1p 1e-10",
                r.ln_1p(1e-10),
                dd(0x3ddb7cdfd9d1d693, 0xba70c8b7f5fd9a85),
                0,
            ),
            (
                "ln1p 3e20",
                r.ln_1p(3e20),
                dd(0x4047933d7e781273, 0x3cdc27fbbe8ee83d),
                0,
            ),
            (
                "ln1p(−1 + 2⁻⁵³)",
                r.ln_1p(-1.0 + scale(1.0, -53)),
                dd(0xc0425e4f7b2737fa, 0xbcc8486612173c69),
                0,
            ),
            // Small arguments, where the series are cut short.
            (
                "ln1p(3·2⁻⁴⁰)",
                r.ln_1p(3.0 * scale(1.0, -40)),
                dd(0x3d87ffffffffdc00, 0x38a1ffffffffd780),
                0,
            ),
            (
                "expm1 −1e-12",
                r.exp_m1(-1e-12),
                dd(0xbd719799812de065, 0xb9feb32bbc37d24a),
                0,
            ),
            (
                "exp 1e-15",
                r.exp(1e-15),
                dd(0x3ff0000000000005, 0xbc9fc506118a9e77),
                0,
            ),
            (
                "exp 2⁻²⁰",
                r.exp(scale(1.0, -20)),
                dd(0x3ff0000100000800, 0x3c055555aaaaabbc),
                0,
            ),
            (
                "sin 2π·1e-10",
                r.sin_cos_turns(1e-10)[0],
                dd(0x3e0596bf8ce7631e, 0xba7978ea594da1f8),
                0,
            ),
            (
                "cos 2π·1e-10",
                r.sin_cos_turns(1e-10)[1],
                dd(0x3ff0000000000000, 0xbc0d214322668f9e),
                0,
            ),
            (
                "ln(1 + 2⁻⁴⁰)",
                r.ln(1.0 + scale(1.0, -40)),
                dd(0x3d6ffffffffff000, 0x3855555555554555),
                0,
            ),
        ];
        for (name, got, want, exponent) in checks {
            // The known values are given to 2⁻¹⁰⁶ or so; 2⁻⁹⁸ leaves room for both errors.
            let error = relative(got, want, exponent);
            assert!(error <= 4.0, "{name}: {error}·2⁻¹⁰⁰ from mpmath ({got:?})");
        }
    }

    #[test]
    fn constants_sum_to_their_leading_part() {
        assert_eq!(LN2[0], std::f64::consts::LN_2);
        assert_eq!(HALF_PI[0], std::f64::consts::FRAC_PI_2);
        assert!(LN2[1].abs() <= LN2[0] * scale(1.0, -53));
        assert!(HALF_PI[1].abs() <= HALF_PI[0] * scale(1.0, -53));
    }

    #[test]
    fn table_points_agree_with_the_series_they_shortcut() {
        // Off the table points, the reduced evaluation against the long series.
        let r = Reference::new();
        for i in 0..2000 {
            let c = 0.71 + 0.7 * f64::from(i) / 2000.0;
            let fast = r.ln_double_double(DoubleDouble::from_f64(c));
            let slow = r.ln_by_series(c);
            let d = fast.subtract(slow).to_f64().abs();
            assert!(d <= scale(slow.hi.abs(), -102), "ln {c}: {d:e}");
            let x = (f64::from(i) - 1000.0) / 2900.0;
            let fast = r.exp_m1(x).to_double_double();
            let slow = r.exp_m1_by_series(DoubleDouble::from_f64(x));
            let d = fast.subtract(slow).to_f64();
            assert!(d.abs() <= scale(slow.hi.abs(), -100), "expm1 {x}: {d:e}");
            let t = (f64::from(i) - 1000.0) / 8000.0;
            let [s, c] = r.sin_cos_turns(t);
            let (s_slow, c_slow) = r.sin_cos_by_series(half_pi_times(4.0 * t));
            let ds = s.to_double_double().subtract(s_slow).to_f64();
            let dc = c.to_double_double().subtract(c_slow).to_f64();
            assert!(ds.abs() <= scale(1.0, -100), "sin {t}: {ds:e}");
            assert!(dc.abs() <= scale(1.0, -100), "cos {t}: {dc:e}");
        }
    }

    fn libm_ulps(reference: Scaled, libm: f64) -> f64 {
        ulp_error(libm, reference, Format::F64)
    }

    /// libm is within 1 ulp almost everywhere: a reference disagreeing by more is wrong.
    #[test]
    fn agrees_with_libm_within_one_ulp() {
        let r = Reference::new();
        let mut rng = mc_rng::Pcg32::new(7, 11);
        let mut worst = [0.0f64; 6];
        for _ in 0..4000 {
            let u: f64 = rng.uniform();
            let x = scale(1.0 + u, rng.next_u32() as i32 % 1000);
            worst[0] = worst[0].max(libm_ulps(r.ln(x), x.ln()));
            let y = -u;
            worst[1] = worst[1].max(libm_ulps(r.ln_1p(y), y.ln_1p()));
            let z = (u - 0.5) * 1400.0;
            worst[2] = worst[2].max(libm_ulps(r.exp(z), z.exp()));
            let w = (u - 0.3) * 60.0;
            worst[3] = worst[3].max(libm_ulps(r.exp_m1(w), w.exp_m1()));
            // libm's argument 2πt = a + δ rounds; sin(a + δ) = sin a + δ·cos a to far below
            // an ulp.
            let t = u - 0.5;
            let [s, c] = r.sin_cos_turns(t);
            let angle = half_pi_times(4.0 * t);
            let (sin_a, cos_a) = angle.hi.sin_cos();
            let (libm_sin, libm_cos) = (sin_a + angle.lo * cos_a, cos_a - angle.lo * sin_a);
            worst[4] = worst[4].max(libm_ulps(s, libm_sin));
            worst[5] = worst[5].max(libm_ulps(c, libm_cos));
        }
        for (name, w) in ["ln", "ln_1p", "exp", "exp_m1", "sin", "cos"]
            .iter()
            .zip(worst)
        {
            assert!(w <= 1.0, "{name}: libm {w} ulp from the reference");
        }
    }

    #[test]
    fn ulp_error_at_binade_edges_and_subnormals() {
        // Just below 1, the f64 spacing is 2⁻⁵³: 1 is half an ulp from 1 − 2⁻⁵⁴.
        let below_one = Scaled::from_double_double(two_sum(1.0, -scale(1.0, -54)));
        assert_eq!(ulp_error(1.0, below_one, Format::F64), 0.5);
        assert_eq!(
            ulp_error(1.0 - scale(1.0, -53), below_one, Format::F64),
            0.5
        );
        // Just above 1 the spacing is 2⁻⁵².
        let above_one = Scaled::from_double_double(two_sum(1.0, scale(1.0, -54)));
        assert_eq!(ulp_error(1.0, above_one, Format::F64), 0.25);
        // A subnormal f32 value: the spacing is 2⁻¹⁴⁹.
        let tiny = Scaled::new(DoubleDouble::from_f64(1.25), -140);
        assert_eq!(ulp_error(scale(1.0, -140), tiny, Format::F32), 128.0);
        assert!(ulp_error(f64::NAN, tiny, Format::F32).is_nan());
        assert_eq!(ulp_error(0.0, Scaled::ZERO, Format::F64), 0.0);
        assert_eq!(ulp_error(scale(1.0, -1074), Scaled::ZERO, Format::F64), 1.0);
    }
}
