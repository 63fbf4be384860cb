//! The error bounds of mc-core's math kernels (`ln_1p`, `ln`, `exp`, `exp_m1`,
//! `sin_cos_turns`), against the double-double [`reference`](super::reference).
//!
//! The error of a result `y` is `|y − v|` in ulps of its type at the true value `v` (the
//! spacing of f32 or f64 at `|v|`, so just below a power of two it is the finer spacing, and
//! for a subnormal `v` it is the smallest subnormal). Each kernel is held to the bound of the
//! table in `mc_core::kernels`.
//!
//! - **f32, exhaustive**: every f32 input of the domains the samplers use, in bit-pattern
//!   order: `ln_1p` on `(−1, 0]` and every 16th f32 above 0; `ln` on `(0, 1]` and every 16th
//!   f32 above 1; `exp` on every f32 whose `eˣ` rounds to a finite nonzero f32, and `exp_m1` on
//!   every f32 whose `eˣ − 1` rounds to a finite f32 (every negative one included); `sin_cos_turns`
//!   on `[0, 1)` and `[−1/8, 0)`, and every 16th f32 with `1 ≤ |t| ≤ 2⁴⁰`. Besides the worst
//!   error, the count of results that are not correctly rounded (error above ½ ulp). Where `eˣ`
//!   overflows or underflows, every f32 input must give exactly `+∞` or `+0`.
//! - **f64**: 1.2·10⁸ inputs per kernel, random bit patterns over the domain (log-uniform) and
//!   uniform draws from the ranges the samplers use, plus every binade boundary `±2ᵏ` with two
//!   neighbours on each side, the points where the result crosses a binade or the kernel's
//!   reduction changes branch (`2ᵏ − 1`, `√2·2ᵏ`, `k·ln 2`, `(k + ½)·ln 2`, `k/8` turns), and
//!   the edges (the overflow and underflow thresholds, `−1 + 2⁻⁵³`, `2⁴⁰` turns).
//! - **Special values**, both types: NaN in gives NaN out, and the documented infinities and
//!   signed zeros; in the sweeps every zero result must have the documented sign.
//!
//! `--quick` visits every 997th f32 bit pattern (and the first and last 4096 of each range in
//! full) and 10⁶ f64 inputs per kernel.
//!
//! (Over 600 lines: one sweep plan and one special-case table per kernel and precision, ten in
//! all, kept side by side so that their input ranges can be compared at a glance.)

use std::sync::atomic::{AtomicU64, Ordering};
use std::thread;

use mc_core::kernels;
use mc_rng::Pcg32;

use super::reference::{Format, Reference, Scaled, scale, ulp_error};
use super::report::Report;
use super::sweep::PatternRanges;

const GROUP: &str = "kernel";
/// The f32 stride of `--quick`, and the stride of the sampled (non-exhaustive) f32 ranges.
const QUICK_STRIDE: u32 = 997;
const SAMPLED_STRIDE: u32 = 16;
/// Patterns at each end of a range that `--quick` visits in full.
const QUICK_EDGE: u32 = 4096;
/// f64 inputs per kernel.
const F64_FULL: u64 = 120_000_000;
const F64_QUICK: u64 = 1_000_000;
/// Inputs per unit of work handed to a thread.
const BLOCK: u64 = 1 << 15;
const SEED: u64 = 0x6b65_726e_656c_7321;

/// The largest f32 whose `eˣ` (and `eˣ − 1`) rounds to a finite f32: 88.72283172607422.
pub const F32_EXP_FINITE: u32 = 0x42b1_7217;
/// The most negative f32 whose `eˣ` rounds to a nonzero f32: −103.97207641601562.
pub const F32_EXP_NONZERO: u32 = 0xc2cf_f1b4;
/// The largest f64 whose `eˣ` (and `eˣ − 1`) rounds to a finite f64: 709.782712893384.
pub const F64_EXP_FINITE: u64 = 0x4086_2e42_fefa_39ef;
/// The most negative f64 whose `eˣ` rounds to a nonzero f64: −745.1332191019411.
pub const F64_EXP_NONZERO: u64 = 0xc087_4910_d52d_3051;

/// The bound a kernel states, in ulps.
#[derive(Clone, Copy, Debug)]
enum Bound {
    AtMost(f64),
    Below(f64),
}

impl Bound {
    fn holds(self, error: f64) -> bool {
        match self {
            Bound::AtMost(b) => error <= b,
            Bound::Below(b) => error < b,
        }
    }

    fn label(self) -> String {
        match self {
            Bound::AtMost(b) => format!("≤ {b} ulp"),
            Bound::Below(b) => format!("< {b} ulp"),
        }
    }
}

/// The sign a zero result must have.
#[derive(Clone, Copy, Debug)]
enum ZeroSign {
    /// The input's (`ln_1p(±0) = ±0`, `exp_m1(±0) = ±0`).
    OfInput,
    /// Always `+0`.
    Positive,
}

/// The worst error of one output over a set of inputs.
#[derive(Clone, Copy, Debug)]
struct Tally {
    worst: f64,
    /// The input, the result and the reference there (as f64), and an order key for ties.
    at: Option<(f64, f64, f64, u64)>,
    tested: u64,
    violations: u64,
    /// Results more than ½ ulp away: not correctly rounded.
    misrounded: u64,
}

impl Default for Tally {
    fn default() -> Self {
        Self {
            worst: 0.0,
            at: None,
            tested: 0,
            violations: 0,
            misrounded: 0,
        }
    }
}

impl Tally {
    #[inline]
    fn record(&mut self, error: f64, bound: Bound, input: f64, output: f64, v: Scaled, key: u64) {
        self.tested += 1;
        if !bound.holds(error) {
            self.violations += 1;
        }
        if !(error <= 0.5) {
            self.misrounded += 1;
        }
        if self.is_beaten_by(error, key) {
            self.worst = error;
            self.at = Some((input, output, v.to_f64(), key));
        }
    }

    /// NaN is worse than anything; equal errors go to the smaller key, so the result does not
    /// depend on the order the threads finish in.
    fn is_beaten_by(&self, error: f64, key: u64) -> bool {
        match self.at {
            None => true,
            Some((_, _, _, at_key)) => {
                if self.worst.is_nan() {
                    error.is_nan() && key < at_key
                } else {
                    error.is_nan() || error > self.worst || (error == self.worst && key < at_key)
                }
            }
        }
    }

    fn merge(&mut self, other: &Tally) {
        self.tested += other.tested;
        self.violations += other.violations;
        self.misrounded += other.misrounded;
        if let Some((input, output, v, key)) = other.at
            && self.is_beaten_by(other.worst, key)
        {
            self.worst = other.worst;
            self.at = Some((input, output, v, key));
        }
    }
}

/// Pass/fail observations with the first failure (smallest key) kept.
#[derive(Clone, Debug, Default)]
struct Flags {
    tested: u64,
    failures: u64,
    first: Option<(u64, String)>,
}

impl Flags {
    fn check(&mut self, ok: bool, key: u64, describe: impl FnOnce() -> String) {
        self.tested += 1;
        if !ok {
            self.failures += 1;
            if self.first.as_ref().is_none_or(|(k, _)| key < *k) {
                self.first = Some((key, describe()));
            }
        }
    }

    fn merge(&mut self, other: &Flags) {
        self.tested += other.tested;
        self.failures += other.failures;
        if let Some((key, text)) = &other.first
            && self.first.as_ref().is_none_or(|(k, _)| key < k)
        {
            self.first = Some((*key, text.clone()));
        }
    }
}

/// What one sweep found, for a kernel with `N` outputs.
#[derive(Clone, Debug)]
struct Findings<const N: usize> {
    errors: [Tally; N],
    zero_signs: Flags,
}

impl<const N: usize> Default for Findings<N> {
    fn default() -> Self {
        Self {
            errors: [Tally::default(); N],
            zero_signs: Flags::default(),
        }
    }
}

impl<const N: usize> Findings<N> {
    fn merge(&mut self, other: &Self) {
        for (a, b) in self.errors.iter_mut().zip(&other.errors) {
            a.merge(b);
        }
        self.zero_signs.merge(&other.zero_signs);
    }
}

/// An expected special result.
#[derive(Clone, Copy, Debug)]
enum Expect {
    Nan,
    /// These exact bits (as f64: the sign of a zero counts).
    Exactly(f64),
}

impl Expect {
    fn matches(self, y: f64) -> bool {
        match self {
            Expect::Nan => y.is_nan(),
            Expect::Exactly(e) => y.to_bits() == e.to_bits(),
        }
    }
}

/// One kernel under test, with `N` outputs.
struct Kernel<const N: usize> {
    name: &'static str,
    outputs: [&'static str; N],
    f32_kernel: fn(f32) -> [f32; N],
    f64_kernel: fn(f64) -> [f64; N],
    reference: fn(&Reference, f64) -> [Scaled; N],
    f32_bound: Bound,
    f64_bound: Bound,
    zero_sign: ZeroSign,
    /// The f32 domain, described, and its bit-pattern ranges `(start, end, stride)`.
    f32_domain: &'static str,
    f32_ranges: Vec<(u32, u32, u32)>,
    /// Ranges where the result must be exactly this value (saturation).
    f32_saturation: Vec<(u32, u32, f64)>,
    f64_domain: &'static str,
    f64_draws: Vec<Draw>,
    f64_edges: Vec<f64>,
    f64_saturation: Vec<(Draw, f64)>,
    specials: Vec<(f64, [Expect; N])>,
}

/// A way of drawing f64 inputs.
#[derive(Clone, Copy, Debug)]
enum Draw {
    /// A uniformly random bit pattern in `first ..= last` (a log-uniform input), negated if
    /// `negative`.
    Bits {
        first: u64,
        last: u64,
        negative: bool,
    },
    /// Uniform on `[a, b)`.
    Uniform { a: f64, b: f64 },
}

impl Draw {
    #[inline]
    fn draw(self, rng: &mut Pcg32) -> f64 {
        match self {
            Draw::Bits {
                first,
                last,
                negative,
            } => {
                let span = last - first + 1;
                let bits = first + ((u128::from(rng.next_u64()) * u128::from(span)) >> 64) as u64;
                let x = f64::from_bits(bits);
                if negative { -x } else { x }
            }
            Draw::Uniform { a, b } => {
                let u: f64 = rng.uniform();
                a + (b - a) * u
            }
        }
    }
}

/// The positive f64 bit patterns `(first, last)` of `[lo, hi]` (both ≥ 0).
fn positive_bits(lo: f64, hi: f64) -> (u64, u64) {
    (lo.to_bits(), hi.to_bits())
}

fn bits_draw(lo: f64, hi: f64, negative: bool) -> Draw {
    let (first, last) = positive_bits(lo, hi);
    Draw::Bits {
        first,
        last,
        negative,
    }
}

/// `x` and two neighbours on each side.
fn around(x: f64) -> [f64; 5] {
    [
        x.next_down().next_down(),
        x.next_down(),
        x,
        x.next_up(),
        x.next_up().next_up(),
    ]
}

/// Every `±2ᵏ` in f64 with its neighbours.
fn binade_edges() -> Vec<f64> {
    let mut v = Vec::new();
    for k in -1074..=1023 {
        for x in around(scale(1.0, k)) {
            v.push(x);
            v.push(-x);
        }
    }
    v.extend(around(f64::MAX));
    v
}

/// The f64 nearest to `a·ln 2` for every `a = k + offset` with `k` in `range`, and neighbours.
fn multiples_of_ln2(range: std::ops::RangeInclusive<i32>, offset: f64) -> Vec<f64> {
    let mut v = Vec::new();
    for k in range {
        let a = f64::from(k) + offset;
        // a·ln 2 to within an ulp is enough: the neighbours cover the nearest one.
        let x = super::reference::two_product(a, super::reference::LN2[0])
            .add_f64(a * super::reference::LN2[1])
            .to_f64();
        v.extend(around(x));
    }
    v
}

/// Every `k/8 + shift` turn for `|k| ≤ 16`, with neighbours.
fn eighths(shift: f64) -> Vec<f64> {
    (-16..=16)
        .flat_map(|k| around(f64::from(k) / 8.0 + shift))
        .collect()
}

/// Runs `work(from, to, &mut local)` over `0..n` in blocks on `threads` threads and merges.
fn parallel<T: Default + Send>(
    n: u64,
    threads: usize,
    work: &(dyn Fn(u64, u64, &mut T) + Sync),
    merge: impl Fn(&mut T, &T),
) -> T {
    let next = AtomicU64::new(0);
    let blocks = n.div_ceil(BLOCK);
    let parts: Vec<T> = thread::scope(|scope| {
        let handles: Vec<_> = (0..threads.max(1))
            .map(|_| {
                let next = &next;
                scope.spawn(move || {
                    let mut local = T::default();
                    loop {
                        let b = next.fetch_add(1, Ordering::Relaxed);
                        if b >= blocks {
                            break;
                        }
                        work(b * BLOCK, ((b + 1) * BLOCK).min(n), &mut local);
                    }
                    local
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("kernel stress thread panicked"))
            .collect()
    });
    let mut total = T::default();
    for p in &parts {
        merge(&mut total, p);
    }
    total
}

/// The kernel's f32 ranges as visited: the full ranges, or in `--quick` each range's ends in
/// full and every `QUICK_STRIDE`-th pattern between.
fn visited_patterns(ranges: &[(u32, u32, u32)], quick: bool) -> PatternRanges {
    let mut out = Vec::new();
    for &(start, end, stride) in ranges {
        if !quick || end - start <= 2 * QUICK_EDGE * stride {
            out.push((start, end, stride));
        } else {
            let head = start + QUICK_EDGE * stride;
            let tail = end - QUICK_EDGE * stride;
            out.push((start, head, stride));
            out.push((head, tail, stride * QUICK_STRIDE));
            out.push((tail, end, stride));
        }
    }
    PatternRanges(out)
}

fn zero_sign_ok(rule: ZeroSign, x: f64, y: f64) -> bool {
    y != 0.0
        || match rule {
            ZeroSign::OfInput => y.is_sign_negative() == x.is_sign_negative(),
            ZeroSign::Positive => y.is_sign_positive(),
        }
}

/// One input: every output's error and the sign of its zeros.
#[inline]
#[allow(clippy::too_many_arguments)]
fn measure<const N: usize>(
    kernel: &Kernel<N>,
    reference: &Reference,
    x: f64,
    ys: [f64; N],
    format: Format,
    bound: Bound,
    key: u64,
    found: &mut Findings<N>,
) {
    let vs = (kernel.reference)(reference, x);
    for i in 0..N {
        let error = ulp_error(ys[i], vs[i], format);
        found.errors[i].record(error, bound, x, ys[i], vs[i], key);
        found
            .zero_signs
            .check(zero_sign_ok(kernel.zero_sign, x, ys[i]), key, || {
                format!("{}({x:e}) = {:e}", kernel.outputs[i], ys[i])
            });
    }
}

fn sweep_f32<const N: usize>(
    kernel: &Kernel<N>,
    reference: &Reference,
    quick: bool,
    threads: usize,
) -> (Findings<N>, Flags, u64) {
    let patterns = visited_patterns(&kernel.f32_ranges, quick);
    let found = parallel(
        patterns.len(),
        threads,
        &|from, to, found: &mut Findings<N>| {
            patterns.visit(from, to, |index, bits| {
                let x = f32::from_bits(bits);
                let ys = (kernel.f32_kernel)(x).map(f64::from);
                measure(
                    kernel,
                    reference,
                    f64::from(x),
                    ys,
                    Format::F32,
                    kernel.f32_bound,
                    index,
                    found,
                );
            });
        },
        Findings::merge,
    );
    // Saturation: no reference needed.
    let mut saturation = Flags::default();
    for &(start, end, want) in &kernel.f32_saturation {
        let ranges = [(start, end, 1)];
        let patterns = visited_patterns(&ranges, quick);
        let flags = parallel(
            patterns.len(),
            threads,
            &|from, to, flags: &mut Flags| {
                patterns.visit(from, to, |index, bits| {
                    let x = f32::from_bits(bits);
                    let ys = (kernel.f32_kernel)(x);
                    for (y, name) in ys.iter().zip(kernel.outputs) {
                        flags.check(same(f64::from(*y), want), index, || {
                            format!("{name}({x:e}) = {y:e}, want {want:e}")
                        });
                    }
                });
            },
            Flags::merge,
        );
        saturation.merge(&flags);
    }
    (found, saturation, patterns.len())
}

fn sweep_f64<const N: usize>(
    kernel: &Kernel<N>,
    reference: &Reference,
    quick: bool,
    threads: usize,
) -> (Findings<N>, Flags) {
    let mut found = Findings::<N>::default();
    for (i, &x) in kernel.f64_edges.iter().enumerate() {
        let ys = (kernel.f64_kernel)(x);
        measure(
            kernel,
            reference,
            x,
            ys,
            Format::F64,
            kernel.f64_bound,
            i as u64,
            &mut found,
        );
    }
    let total = if quick { F64_QUICK } else { F64_FULL };
    let draws = kernel.f64_draws.len() as u64;
    for (d, &draw) in kernel.f64_draws.iter().enumerate() {
        let n = total / draws;
        let key_base = (d as u64 + 1) << 48;
        let seed = SEED ^ (d as u64) ^ (u64::from(kernel.name.as_bytes()[0]) << 32);
        let part = parallel(
            n,
            threads,
            &|from, to, found: &mut Findings<N>| {
                let mut rng = Pcg32::from_seed_and_index(seed, from / BLOCK);
                for index in from..to {
                    let x = draw.draw(&mut rng);
                    let ys = (kernel.f64_kernel)(x);
                    measure(
                        kernel,
                        reference,
                        x,
                        ys,
                        Format::F64,
                        kernel.f64_bound,
                        key_base + index,
                        found,
                    );
                }
            },
            Findings::merge,
        );
        found.merge(&part);
    }
    let mut saturation = Flags::default();
    let n = if quick { 10_000 } else { 1_000_000 };
    for (d, &(draw, want)) in kernel.f64_saturation.iter().enumerate() {
        let mut rng = Pcg32::from_seed_and_index(SEED ^ 0x5a7, d as u64);
        for index in 0..n {
            let x = draw.draw(&mut rng);
            let ys = (kernel.f64_kernel)(x);
            for (y, name) in ys.iter().zip(kernel.outputs) {
                saturation.check(same(*y, want), index, || {
                    format!("{name}({x:e}) = {y:e}, want {want:e}")
                });
            }
        }
    }
    (found, saturation)
}

/// Both NaN, or the same bits.
fn same(y: f64, want: f64) -> bool {
    (y.is_nan() && want.is_nan()) || y.to_bits() == want.to_bits()
}

/// The special inputs, in f64 and, where the input is an f32, in f32.
fn specials<const N: usize>(kernel: &Kernel<N>) -> (Flags, Flags) {
    let (mut in_f32, mut in_f64) = (Flags::default(), Flags::default());
    for (i, &(x, want)) in kernel.specials.iter().enumerate() {
        let x32 = x as f32;
        let y32 = (kernel.f32_kernel)(x32);
        let y64 = (kernel.f64_kernel)(x);
        let is_f32 = x.is_nan() || f64::from(x32) == x;
        for j in 0..N {
            let name = kernel.outputs[j];
            if is_f32 {
                in_f32.check(want[j].matches(f64::from(y32[j])), i as u64, || {
                    format!("{name}({x32:e}) = {:e}, want {:?}", y32[j], want[j])
                });
            }
            in_f64.check(want[j].matches(y64[j]), i as u64, || {
                format!("{name}({x:e}) = {:e}, want {:?}", y64[j], want[j])
            });
        }
    }
    (in_f32, in_f64)
}

fn describe_f32(x: f64) -> String {
    let x = x as f32;
    format!("{x:e} (0x{:08x})", x.to_bits())
}

fn describe_f64(x: f64) -> String {
    format!("{x:e} (0x{:016x})", x.to_bits())
}

#[allow(clippy::too_many_arguments)]
fn error_rows<const N: usize>(
    report: &mut Report,
    kernel: &Kernel<N>,
    precision: &str,
    domain: &str,
    found: &Findings<N>,
    bound: Bound,
    describe: fn(f64) -> String,
    show_misrounded: bool,
) {
    for (i, tally) in found.errors.iter().enumerate() {
        let name = kernel.outputs[i];
        let mut worst = format!("{:.4}", tally.worst);
        if show_misrounded {
            worst.push_str(&format!(" ({} not correctly rounded)", tally.misrounded));
        }
        let at = tally
            .at
            .map(|(x, y, v, _)| format!("x = {} → {}, reference {v:e}", describe(x), describe(y)))
            .unwrap_or_default();
        report.add(
            GROUP,
            format!("{name} {precision} on {domain}"),
            "ulps vs double-double",
            worst,
            at,
            bound.label(),
            tally.tested,
            tally.violations,
        );
    }
}

fn flag_row(report: &mut Report, subject: String, check: &'static str, flags: &Flags) {
    report.add(
        GROUP,
        subject,
        check,
        if flags.failures == 0 { "ok" } else { "FAILED" },
        flags
            .first
            .as_ref()
            .map(|(_, t)| t.clone())
            .unwrap_or_default(),
        "holds",
        flags.tested,
        flags.failures,
    );
}

fn check_kernel<const N: usize>(
    kernel: &Kernel<N>,
    reference: &Reference,
    quick: bool,
    threads: usize,
    report: &mut Report,
) {
    let started = std::time::Instant::now();
    let (found32, saturation32, visited) = sweep_f32(kernel, reference, quick, threads);
    let f32_seconds = started.elapsed().as_secs_f64();
    let started = std::time::Instant::now();
    let (found64, saturation64) = sweep_f64(kernel, reference, quick, threads);
    let f64_seconds = started.elapsed().as_secs_f64();
    eprintln!(
        "stress: kernel {}: f32 {visited} inputs in {f32_seconds:.1} s, f64 {} inputs in {f64_seconds:.1} s",
        kernel.name, found64.errors[0].tested
    );
    let (specials32, specials64) = specials(kernel);
    let f32_domain = if quick {
        format!("{} (every {QUICK_STRIDE}th)", kernel.f32_domain)
    } else {
        kernel.f32_domain.to_string()
    };
    error_rows(
        report,
        kernel,
        "f32",
        &f32_domain,
        &found32,
        kernel.f32_bound,
        describe_f32,
        true,
    );
    error_rows(
        report,
        kernel,
        "f64",
        kernel.f64_domain,
        &found64,
        kernel.f64_bound,
        describe_f64,
        false,
    );
    for (precision, specials, sweep) in [
        ("f32", &specials32, &found32.zero_signs),
        ("f64", &specials64, &found64.zero_signs),
    ] {
        let mut flags = specials.clone();
        flags.merge(sweep);
        flag_row(
            report,
            format!("{} {precision}", kernel.name),
            "NaN, ±∞ and signed zeros as documented",
            &flags,
        );
    }
    for (precision, flags) in [("f32", &saturation32), ("f64", &saturation64)] {
        if flags.tested > 0 {
            flag_row(
                report,
                format!("{} {precision} beyond the finite range", kernel.name),
                "exactly +∞ / +0 / −1",
                flags,
            );
        }
    }
}

// --- the kernels -----------------------------------------------------------------------------

const NEGATIVE_ZERO: u32 = 0x8000_0000;
const F32_INFINITY: u32 = 0x7f80_0000;
const F32_ONE: u32 = 0x3f80_0000;

fn ln_1p_kernel() -> Kernel<1> {
    let mut edges = binade_edges();
    edges.retain(|&x| x > -1.0);
    for k in -60..=1023 {
        // 1 + x = 2ᵏ: the kernel's exponent steps.
        edges.extend(around(scale(1.0, k) - 1.0));
        edges.extend(around(std::f64::consts::SQRT_2 * scale(1.0, k) - 1.0));
    }
    edges.extend(around(-1.0 + scale(1.0, -53)));
    edges.extend(around(std::f64::consts::E - 1.0));
    edges.extend([0.0, -0.0]);
    edges.retain(|&x| x > -1.0 && x.is_finite());
    Kernel {
        name: "ln_1p",
        outputs: ["ln_1p"],
        f32_kernel: |x| [kernels::ln_1p_f32(x)],
        f64_kernel: |x| [kernels::ln_1p_f64(x)],
        reference: |r, x| [r.ln_1p(x)],
        f32_bound: Bound::Below(1.0),
        f64_bound: Bound::AtMost(1.0),
        zero_sign: ZeroSign::OfInput,
        f32_domain: "(−1, 0] (every f32) and x > 0 (every 16th)",
        f32_ranges: vec![
            (NEGATIVE_ZERO, NEGATIVE_ZERO + F32_ONE, 1),
            (0, F32_INFINITY, SAMPLED_STRIDE),
        ],
        f32_saturation: Vec::new(),
        f64_domain: "x > −1 (random bits, uniform on (−1, 0] and [0, 4)) + edges",
        f64_draws: vec![
            bits_draw(0.0, 1.0f64.next_down(), true),
            bits_draw(0.0, f64::MAX, false),
            Draw::Uniform { a: -1.0, b: 0.0 },
            Draw::Uniform { a: 0.0, b: 4.0 },
        ],
        f64_edges: edges,
        f64_saturation: Vec::new(),
        specials: vec![
            (-1.0, [Expect::Exactly(f64::NEG_INFINITY)]),
            (-1.5, [Expect::Nan]),
            ((-1.0f64).next_down(), [Expect::Nan]),
            (f64::from((-1.0f32).next_down()), [Expect::Nan]),
            (f64::NEG_INFINITY, [Expect::Nan]),
            (f64::NAN, [Expect::Nan]),
            (f64::INFINITY, [Expect::Exactly(f64::INFINITY)]),
            (0.0, [Expect::Exactly(0.0)]),
            (-0.0, [Expect::Exactly(-0.0)]),
        ],
    }
}

fn ln_kernel() -> Kernel<1> {
    let mut edges = binade_edges();
    for k in -1074..=1023 {
        edges.extend(around(std::f64::consts::SQRT_2 * scale(1.0, k)));
    }
    edges.extend(around(std::f64::consts::E));
    edges.extend(around(1.0 / std::f64::consts::E));
    edges.retain(|&x| x > 0.0 && x.is_finite());
    Kernel {
        name: "ln",
        outputs: ["ln"],
        f32_kernel: |x| [kernels::ln_f32(x)],
        f64_kernel: |x| [kernels::ln_f64(x)],
        reference: |r, x| [r.ln(x)],
        f32_bound: Bound::Below(1.0),
        f64_bound: Bound::AtMost(1.0),
        zero_sign: ZeroSign::Positive,
        f32_domain: "(0, 1] (every f32) and x > 1 (every 16th)",
        f32_ranges: vec![
            (1, F32_ONE + 1, 1),
            (F32_ONE + 1, F32_INFINITY, SAMPLED_STRIDE),
        ],
        f32_saturation: Vec::new(),
        f64_domain: "x > 0 (random bits, uniform on [0, 1) and [0.5, 2)) + edges",
        f64_draws: vec![
            bits_draw(f64::from_bits(1), f64::MAX, false),
            Draw::Uniform { a: 0.0, b: 1.0 },
            Draw::Uniform { a: 0.5, b: 2.0 },
        ],
        f64_edges: edges,
        f64_saturation: Vec::new(),
        specials: vec![
            (0.0, [Expect::Exactly(f64::NEG_INFINITY)]),
            (-0.0, [Expect::Exactly(f64::NEG_INFINITY)]),
            (-0.5, [Expect::Nan]),
            (-f64::from_bits(1), [Expect::Nan]),
            (f64::NEG_INFINITY, [Expect::Nan]),
            (f64::NAN, [Expect::Nan]),
            (f64::INFINITY, [Expect::Exactly(f64::INFINITY)]),
            (1.0, [Expect::Exactly(0.0)]),
        ],
    }
}

/// Inputs where `eˣ` crosses a binade or the kernel's reduction changes `k`, the thresholds
/// and the input binades, inside `[lowest, highest]`.
fn exponential_edges(lowest: f64, highest: f64) -> Vec<f64> {
    let mut edges = binade_edges();
    edges.extend(multiples_of_ln2(-1076..=1025, 0.0));
    edges.extend(multiples_of_ln2(-1076..=1025, 0.5));
    edges.extend(around(f64::from_bits(F64_EXP_FINITE)));
    edges.extend(around(f64::from_bits(F64_EXP_NONZERO)));
    // The smallest normal result.
    edges.extend(around(-1022.0 * std::f64::consts::LN_2));
    edges.extend([0.0, -0.0]);
    edges.retain(|&x| (lowest..=highest).contains(&x));
    edges
}

fn exp_kernel() -> Kernel<1> {
    let finite = f64::from_bits(F64_EXP_FINITE);
    let nonzero = f64::from_bits(F64_EXP_NONZERO);
    Kernel {
        name: "exp",
        outputs: ["exp"],
        f32_kernel: |x| [kernels::exp_f32(x)],
        f64_kernel: |x| [kernels::exp_f64(x)],
        reference: |r, x| [r.exp(x)],
        f32_bound: Bound::Below(1.0),
        f64_bound: Bound::AtMost(1.0),
        zero_sign: ZeroSign::Positive,
        f32_domain: "[−103.972, 88.7228] (every f32 with a finite nonzero eˣ)",
        f32_ranges: vec![
            (0, F32_EXP_FINITE + 1, 1),
            (NEGATIVE_ZERO, F32_EXP_NONZERO + 1, 1),
        ],
        f32_saturation: vec![
            (F32_EXP_FINITE + 1, F32_INFINITY + 1, f64::INFINITY),
            (F32_EXP_NONZERO + 1, NEGATIVE_ZERO + F32_INFINITY + 1, 0.0),
        ],
        f64_domain: "[−745.133, 709.783] (random bits, uniform) + edges",
        f64_draws: vec![
            bits_draw(0.0, finite, false),
            bits_draw(0.0, -nonzero, true),
            Draw::Uniform {
                a: nonzero,
                b: finite,
            },
            Draw::Uniform { a: -1.0, b: 1.0 },
        ],
        f64_edges: exponential_edges(nonzero, finite),
        f64_saturation: vec![
            (bits_draw(finite.next_up(), f64::MAX, false), f64::INFINITY),
            (bits_draw((-nonzero).next_up(), f64::MAX, true), 0.0),
        ],
        specials: vec![
            (f64::NEG_INFINITY, [Expect::Exactly(0.0)]),
            (f64::INFINITY, [Expect::Exactly(f64::INFINITY)]),
            (f64::NAN, [Expect::Nan]),
            (0.0, [Expect::Exactly(1.0)]),
            (-0.0, [Expect::Exactly(1.0)]),
            (-1000.0, [Expect::Exactly(0.0)]),
            (1000.0, [Expect::Exactly(f64::INFINITY)]),
        ],
    }
}

fn exp_m1_kernel() -> Kernel<1> {
    let finite = f64::from_bits(F64_EXP_FINITE);
    Kernel {
        name: "exp_m1",
        outputs: ["exp_m1"],
        f32_kernel: |x| [kernels::exp_m1_f32(x)],
        f64_kernel: |x| [kernels::exp_m1_f64(x)],
        reference: |r, x| [r.exp_m1(x)],
        f32_bound: Bound::Below(1.0),
        f64_bound: Bound::AtMost(2.0),
        zero_sign: ZeroSign::OfInput,
        f32_domain: "x ≤ 88.7228 (every f32 with a finite eˣ − 1)",
        f32_ranges: vec![
            (0, F32_EXP_FINITE + 1, 1),
            (NEGATIVE_ZERO, NEGATIVE_ZERO + F32_INFINITY, 1),
        ],
        f32_saturation: vec![(F32_EXP_FINITE + 1, F32_INFINITY + 1, f64::INFINITY)],
        f64_domain: "x ≤ 709.783 (random bits, uniform on [−40, 709.78) and [−1, 1)) + edges",
        f64_draws: vec![
            bits_draw(0.0, finite, false),
            bits_draw(0.0, f64::MAX, true),
            Draw::Uniform {
                a: -40.0,
                b: finite,
            },
            Draw::Uniform { a: -1.0, b: 1.0 },
        ],
        f64_edges: exponential_edges(f64::MIN, finite),
        f64_saturation: vec![(bits_draw(finite.next_up(), f64::MAX, false), f64::INFINITY)],
        specials: vec![
            (f64::NEG_INFINITY, [Expect::Exactly(-1.0)]),
            (f64::INFINITY, [Expect::Exactly(f64::INFINITY)]),
            (f64::NAN, [Expect::Nan]),
            (0.0, [Expect::Exactly(0.0)]),
            (-0.0, [Expect::Exactly(-0.0)]),
            (-1000.0, [Expect::Exactly(-1.0)]),
            (1000.0, [Expect::Exactly(f64::INFINITY)]),
        ],
    }
}

/// 2⁴⁰, the largest turn count `sin_cos_turns` accepts.
const TURN_LIMIT: f64 = 1_099_511_627_776.0;

fn sin_cos_kernel() -> Kernel<2> {
    let mut edges = Vec::new();
    for k in -1074..=40 {
        for x in around(scale(1.0, k)) {
            edges.extend([x, -x]);
        }
    }
    edges.extend(eighths(0.0));
    for k in [1.0, 1024.0, scale(1.0, 30), scale(1.0, 39)] {
        edges.extend(eighths(k));
        edges.extend(eighths(-k));
    }
    edges.extend([0.0, -0.0]);
    edges.retain(|&t| t.abs() <= TURN_LIMIT);
    let beyond = TURN_LIMIT.next_up();
    let beyond32 = f64::from((TURN_LIMIT as f32).next_up());
    let nan2 = [Expect::Nan, Expect::Nan];
    let exact = |s: f64, c: f64| [Expect::Exactly(s), Expect::Exactly(c)];
    Kernel {
        name: "sin_cos_turns",
        outputs: ["sin_turns", "cos_turns"],
        f32_kernel: |t| {
            let (s, c) = kernels::sin_cos_turns_f32(t);
            [s, c]
        },
        f64_kernel: |t| {
            let (s, c) = kernels::sin_cos_turns_f64(t);
            [s, c]
        },
        reference: |r, t| r.sin_cos_turns(t),
        f32_bound: Bound::Below(1.0),
        f64_bound: Bound::AtMost(1.5),
        zero_sign: ZeroSign::Positive,
        f32_domain: "[−1/8, 1) (every f32) and 1 ≤ |t| ≤ 2⁴⁰ (every 16th)",
        f32_ranges: vec![
            (0, F32_ONE, 1),
            (NEGATIVE_ZERO, 0xbe00_0001, 1),
            (F32_ONE, (TURN_LIMIT as f32).to_bits() + 1, SAMPLED_STRIDE),
            (
                NEGATIVE_ZERO + F32_ONE,
                (-TURN_LIMIT as f32).to_bits() + 1,
                SAMPLED_STRIDE,
            ),
        ],
        f32_saturation: Vec::new(),
        f64_domain: "|t| ≤ 2⁴⁰ (random bits, uniform on [0, 1) and [−1/8, 1/8)) + edges",
        f64_draws: vec![
            bits_draw(0.0, TURN_LIMIT, false),
            bits_draw(0.0, TURN_LIMIT, true),
            Draw::Uniform { a: 0.0, b: 1.0 },
            Draw::Uniform {
                a: -0.125,
                b: 0.125,
            },
        ],
        f64_edges: edges,
        f64_saturation: vec![
            (bits_draw(beyond, f64::MAX, false), f64::NAN),
            (bits_draw(beyond, f64::MAX, true), f64::NAN),
        ],
        specials: vec![
            (f64::NAN, nan2),
            (f64::INFINITY, nan2),
            (f64::NEG_INFINITY, nan2),
            (beyond, nan2),
            (-beyond, nan2),
            (beyond32, nan2),
            (-beyond32, nan2),
            (TURN_LIMIT, exact(0.0, 1.0)),
            (0.0, exact(0.0, 1.0)),
            (-0.0, exact(0.0, 1.0)),
            (0.25, exact(1.0, 0.0)),
            (0.5, exact(0.0, -1.0)),
            (0.75, exact(-1.0, 0.0)),
            (1.0, exact(0.0, 1.0)),
            (-0.25, exact(-1.0, 0.0)),
            (-0.5, exact(0.0, -1.0)),
            (-0.75, exact(1.0, 0.0)),
        ],
    }
}

/// Runs every kernel's checks and appends the rows.
pub fn run(quick: bool, threads: usize, report: &mut Report) {
    let reference = Reference::new();
    check_kernel(&ln_1p_kernel(), &reference, quick, threads, report);
    check_kernel(&ln_kernel(), &reference, quick, threads, report);
    check_kernel(&exp_kernel(), &reference, quick, threads, report);
    check_kernel(&exp_m1_kernel(), &reference, quick, threads, report);
    check_kernel(&sin_cos_kernel(), &reference, quick, threads, report);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::stress::reference::{DoubleDouble, two_sum};

    /// The thresholds are where the reference says: `eˣ` is below (above) the rounding
    /// boundary of the largest finite (smallest subnormal) value on the inside, and past it
    /// on the outside.
    #[test]
    fn exponential_thresholds() {
        let r = Reference::new();
        // Largest finite f32: (2 − 2⁻²³)·2¹²⁷; the boundary is (2 − 2⁻²⁴)·2¹²⁷.
        let boundary32 = two_sum(2.0, -scale(1.0, -24));
        let boundary64 = two_sum(2.0, -scale(1.0, -53));
        let mantissa_at = |x: f64, exponent: i32| {
            let v = r.exp(x);
            v.mantissa.scale(v.exponent - exponent)
        };
        let inside = f64::from(f32::from_bits(F32_EXP_FINITE));
        let outside = f64::from(f32::from_bits(F32_EXP_FINITE + 1));
        assert!(mantissa_at(inside, 127).compare(boundary32).is_lt());
        assert!(mantissa_at(outside, 127).compare(boundary32).is_gt());
        let inside = f64::from_bits(F64_EXP_FINITE);
        assert!(mantissa_at(inside, 1023).compare(boundary64).is_lt());
        assert!(
            mantissa_at(inside.next_up(), 1023)
                .compare(boundary64)
                .is_gt()
        );
        // Smallest subnormal: 2⁻¹⁴⁹ (f32), 2⁻¹⁰⁷⁴ (f64); the boundary is half of it.
        let inside = f64::from(f32::from_bits(F32_EXP_NONZERO));
        let outside = f64::from(f32::from_bits(F32_EXP_NONZERO + 1));
        let one = DoubleDouble::ONE;
        assert!(mantissa_at(inside, -150).compare(one).is_gt());
        assert!(mantissa_at(outside, -150).compare(one).is_lt());
        let inside = f64::from_bits(F64_EXP_NONZERO);
        assert!(mantissa_at(inside, -1075).compare(one).is_gt());
        assert!(mantissa_at(inside.next_down(), -1075).compare(one).is_lt());
    }

    #[test]
    fn quick_patterns_keep_both_ends() {
        let p = visited_patterns(&[(10, 100_000, 1)], true);
        let mut seen = Vec::new();
        p.visit(0, p.len(), |_, b| seen.push(b));
        assert_eq!(seen.first(), Some(&10));
        assert_eq!(seen.last(), Some(&99_999));
        assert!(seen.windows(2).all(|w| w[0] < w[1]));
        assert_eq!(seen.len() as u64, p.len());
        let full = visited_patterns(&[(0, 1000, 16)], false);
        assert_eq!(full.len(), 63);
    }

    /// The measurement can fail: a kernel one ulp off everywhere is caught.
    #[test]
    fn a_wrong_kernel_fails() {
        let r = Reference::new();
        let mut kernel = ln_kernel();
        kernel.f32_kernel = |x| [kernels::ln_f32(x).next_up()];
        kernel.f32_ranges = vec![(F32_ONE - 4096, F32_ONE, 1)];
        let (found, _, _) = sweep_f32(&kernel, &r, false, 2);
        assert!(found.errors[0].worst >= 1.0);
        assert!(found.errors[0].violations > 0);
        let mut signs = sin_cos_kernel();
        signs.f32_kernel = |t| {
            let (s, c) = kernels::sin_cos_turns_f32(t);
            [-s, c]
        };
        signs.f32_ranges = vec![(0, 16, 1)];
        let (found, _, _) = sweep_f32(&signs, &r, false, 1);
        assert!(found.zero_signs.failures > 0);
    }
}
