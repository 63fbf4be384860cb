//! `PiecewiseConstant1D::new` on arbitrary entries and domains, then its continuous and
//! discrete sampling on whatever it accepts.
#![no_main]

use libfuzzer_sys::fuzz_target;
use mc_core::Float;
use mc_inversion::PiecewiseConstant1D;
use montecarlo_fuzz::{Bytes, check_continuous, check_discrete, length, uniforms};

fn run<F: Float>(bytes: &mut Bytes<'_>, raw_values: bool, raw_domain: bool) {
    let n = length(bytes, raw_values);
    let values: Vec<F> = (0..n).map(|_| bytes.value(raw_values)).collect();
    let (min, max) = (bytes.end::<F>(raw_domain), bytes.end::<F>(raw_domain));
    if let Ok(table) = PiecewiseConstant1D::new(&values, min, max) {
        let us = uniforms::<F>(bytes);
        check_continuous(&table, &us);
        check_discrete(&table, &us);
        // An accepted table's integral is representable (else IntegralNotRepresentable).
        let integral = table.integral();
        assert!(integral > 0.0 && integral.is_finite(), "integral {integral:e}");
    }
}

fuzz_target!(|data: &[u8]| {
    let mut bytes = Bytes::new(data);
    let flags = bytes.byte();
    if flags & 1 == 0 {
        run::<f32>(&mut bytes, flags & 2 != 0, flags & 4 != 0);
    } else {
        run::<f64>(&mut bytes, flags & 2 != 0, flags & 4 != 0);
    }
});
