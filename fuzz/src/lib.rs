//! Shared decoding and invariant checks for the fuzz targets.
//!
//! Every target turns libFuzzer's bytes into a precision (f32 or f64), table dimensions, table
//! entries and domain ends, hands them to a constructor of mc-inversion, and, when the
//! constructor accepts them, drives the sampler with uniforms taken from the same bytes plus the
//! edge uniforms `0` and `ONE_MINUS_EPSILON`. It panics (and so fails the run) on any broken
//! invariant: a non-finite or out-of-support sample, a zero or non-finite density at a sample,
//! a zero-probability bin, a mismatch between `sample_with_pdf` and `pdf(sample)`, an inverse
//! outside `[0, 1)`.
//!
//! Entries come in two encodings chosen by a flag bit, so that both halves of the input space
//! get coverage: raw IEEE bit patterns (NaN, ±∞, subnormals, huge values: mostly rejected) and
//! small integers with many zeros (mostly accepted).
#![forbid(unsafe_code)]

use mc_core::Float;
use mc_inversion::{ContinuousSampler, DiscreteSampler};

/// A cursor over the fuzzer's bytes; reads past the end give zeros.
pub struct Bytes<'a> {
    data: &'a [u8],
    at: usize,
}

impl<'a> Bytes<'a> {
    /// A cursor at the start of `data`.
    pub fn new(data: &'a [u8]) -> Self {
        Self { data, at: 0 }
    }

    /// The next byte (0 past the end).
    pub fn byte(&mut self) -> u8 {
        let b = self.data.get(self.at).copied().unwrap_or(0);
        self.at += 1;
        b
    }

    /// The next little-endian u32.
    pub fn u32(&mut self) -> u32 {
        u32::from_le_bytes([self.byte(), self.byte(), self.byte(), self.byte()])
    }

    /// The next little-endian u64.
    pub fn u64(&mut self) -> u64 {
        (u64::from(self.u32())) | (u64::from(self.u32()) << 32)
    }

    /// Bytes left.
    pub fn remaining(&self) -> usize {
        self.data.len().saturating_sub(self.at)
    }

    /// A value of `F`: raw bits if `raw`, else a small integer (0 half of the time) scaled by
    /// a power of two taken from the byte stream.
    pub fn value<F: Float>(&mut self, raw: bool) -> F {
        if raw {
            if F::MANTISSA_DIGITS == 24 {
                F::from_f32(f32::from_bits(self.u32()))
            } else {
                F::from_f64(f64::from_bits(self.u64()))
            }
        } else {
            let b = self.byte();
            if b & 1 == 0 {
                F::ZERO
            } else {
                let scale = i32::from(self.byte() % 16) - 8;
                F::from_f64(f64::from(b >> 1) * 2f64.powi(scale))
            }
        }
    }

    /// A domain end: raw bits, or a small signed integer.
    pub fn end<F: Float>(&mut self, raw: bool) -> F {
        if raw {
            self.value(true)
        } else {
            F::from_f64(f64::from(self.byte() as i8))
        }
    }

    /// A canonical uniform in `[0, 1)` from the next 8 bytes (all of `[0, 1)` reachable,
    /// including the first subnormals: the bits are used as a raw pattern half of the time).
    pub fn uniform<F: Float>(&mut self) -> F {
        let bits = self.u64();
        if bits & 1 == 0 {
            F::from_canonical_u64(bits)
        } else if F::MANTISSA_DIGITS == 24 {
            // Every f32 in [0, 1) is a bit pattern below 0x3f80_0000.
            F::from_f32(f32::from_bits(((bits >> 1) % 0x3f80_0000) as u32))
        } else {
            F::from_f64(f64::from_bits((bits >> 1) % 0x3ff0_0000_0000_0000))
        }
    }
}

/// The uniforms every accepted sampler is driven with: the edges, a few fixed interior points
/// and up to 64 taken from the input.
pub fn uniforms<F: Float>(bytes: &mut Bytes<'_>) -> Vec<F> {
    let mut us = vec![
        F::ZERO,
        F::ONE_MINUS_EPSILON,
        F::ONE_MINUS_EPSILON.next_down(),
        F::min_positive_value(),
        F::from_f64(0.5),
        F::from_f64(0.5).next_down(),
        F::epsilon(),
    ];
    for k in 1..16 {
        us.push(F::from_f64(f64::from(k) / 16.0));
    }
    while bytes.remaining() >= 8 && us.len() < 96 {
        us.push(bytes.uniform());
    }
    us
}

/// Panics unless `u` is a canonical uniform in `[0, 1)`.
pub fn assert_uniform<F: Float>(what: &str, u: F) {
    assert!(
        u >= F::ZERO && u < F::ONE,
        "{what} = {u:e} is not in [0, 1)"
    );
}

/// The invariants of a 1D continuous sampler at every `u`.
pub fn check_continuous<F: Float, S: ContinuousSampler<F>>(s: &S, us: &[F]) {
    let (lo, hi) = s.support();
    assert!(lo <= hi, "support ({lo:e}, {hi:e})");
    let mut sorted = us.to_vec();
    sorted.sort_by(|a, b| a.partial_cmp(b).expect("uniforms are numbers"));
    let mut previous: Option<(F, F)> = None;
    for &u in &sorted {
        let x = s.sample(u);
        assert!(x.is_finite(), "sample({u:e}) = {x:e}");
        assert!(
            lo <= x && x <= hi,
            "sample({u:e}) = {x:e} outside [{lo:e}, {hi:e}]"
        );
        let pdf = s.pdf(x);
        assert!(
            pdf > F::ZERO && pdf.is_finite(),
            "pdf(sample({u:e}) = {x:e}) = {pdf:e}"
        );
        let (x2, pdf2) = s.sample_with_pdf(u);
        assert!(
            x2 == x && pdf2 == pdf,
            "sample_with_pdf({u:e}) = ({x2:e}, {pdf2:e}), sample/pdf = ({x:e}, {pdf:e})"
        );
        let back = s.invert(x);
        assert_uniform("invert(sample(u))", back);
        let c = s.cdf(x);
        assert!(c >= F::ZERO && c <= F::ONE, "cdf({x:e}) = {c:e}");
        if let Some((pu, px)) = previous {
            // Monotone in both precisions, down to adjacent inputs.
            assert!(x >= px, "not monotone: sample({pu:e}) = {px:e} > sample({u:e}) = {x:e}");
        }
        previous = Some((u, x));
    }
}

/// The invariants of a discrete sampler at every `u`: a valid index of positive probability,
/// that probability reported exactly, a remaining uniform in `[0, 1)`; and the pmf sums to 1.
pub fn check_discrete<F: Float, D: DiscreteSampler<F>>(d: &D, us: &[F]) {
    let n = d.len();
    assert!(n >= 1);
    for &u in us {
        let pick = d.sample_discrete(u);
        assert!(pick.index < n, "index {} of {n} at u = {u:e}", pick.index);
        let pmf = d.pmf(pick.index);
        assert!(
            pmf > F::ZERO,
            "zero-probability bin {} at u = {u:e}",
            pick.index
        );
        assert!(
            pick.probability == pmf,
            "probability {:e} != pmf {:e}",
            pick.probability,
            pmf
        );
        assert_uniform("remaining_u", pick.remaining_u);
    }
    if n <= 1 << 16 {
        let total: f64 = (0..n).map(|i| d.pmf(i).into_f64()).sum();
        let tolerance = 4.0 * n as f64 * F::epsilon().into_f64() + 1e-12;
        assert!((total - 1.0).abs() <= tolerance, "the pmf sums to {total}");
    }
    assert!(d.pmf(n) == F::ZERO, "pmf out of range is not 0");
}

/// The number of entries to read: up to 64, or a little more than what the bytes hold.
pub fn length(bytes: &mut Bytes<'_>, raw: bool) -> usize {
    let wanted = usize::from(bytes.byte() % 65);
    let per_entry = if raw { 8 } else { 2 };
    wanted.min(bytes.remaining() / per_entry + 2)
}
