//! The scalar constructors of mc-inversion (`Exponential`, `TruncatedExponential`, `Linear`,
//! `Tent`) on arbitrary parameter bit patterns, then their sampling on whatever they accept.
#![no_main]

use libfuzzer_sys::fuzz_target;
use mc_core::Float;
use mc_inversion::{Exponential, Linear, Tent, TruncatedExponential};
use montecarlo_fuzz::{Bytes, check_continuous, uniforms};

fn run<F: Float>(bytes: &mut Bytes<'_>, which: u8, raw: bool) {
    let a: F = bytes.value(raw);
    let b: F = bytes.value(raw);
    let us = uniforms::<F>(bytes);
    match which % 4 {
        0 => {
            if let Ok(s) = Exponential::new(a) {
                check_continuous(&s, &us);
                assert!(s.max_sample().is_finite());
            }
        }
        1 => {
            if let Ok(s) = TruncatedExponential::new(a, b) {
                check_continuous(&s, &us);
            }
        }
        2 => {
            if let Ok(s) = Linear::new(a, b) {
                check_continuous(&s, &us);
            }
        }
        _ => {
            if let Ok(s) = Tent::new(a) {
                check_continuous(&s, &us);
            }
        }
    }
}

fuzz_target!(|data: &[u8]| {
    let mut bytes = Bytes::new(data);
    let flags = bytes.byte();
    if flags & 1 == 0 {
        run::<f32>(&mut bytes, flags >> 2, flags & 2 != 0);
    } else {
        run::<f64>(&mut bytes, flags >> 2, flags & 2 != 0);
    }
});
