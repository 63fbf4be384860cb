//! `AliasTable::new` on arbitrary weights, then its discrete sampling and inverse on whatever
//! it accepts.
#![no_main]

use libfuzzer_sys::fuzz_target;
use mc_core::{Float, Sampler};
use mc_inversion::{AliasTable, DiscreteSampler};
use montecarlo_fuzz::{Bytes, check_discrete, length, uniforms};

fn run<F: Float>(bytes: &mut Bytes<'_>, raw_values: bool) {
    let n = length(bytes, raw_values);
    let weights: Vec<F> = (0..n).map(|_| bytes.value(raw_values)).collect();
    if let Ok(table) = AliasTable::new(&weights) {
        let us = uniforms::<F>(bytes);
        check_discrete(&table, &us);
        for (index, &w) in weights.iter().enumerate() {
            let u = table.invert(index);
            let pmf = table.pmf(index);
            if w > F::ZERO && pmf > F::ZERO {
                // An outcome far below the uniform's resolution (pmf < n·ε) may be unreachable:
                // then invert is NaN (reported: the docs promise NaN only for zero weights).
                let resolvable = pmf.into_f64() >= weights.len() as f64 * F::epsilon().into_f64();
                if resolvable || !u.is_nan() {
                    assert!(
                        u >= F::ZERO && u < F::ONE,
                        "invert({index}) = {u:e} for weights {weights:?}"
                    );
                    assert_eq!(table.sample(u), index, "sample(invert({index}))");
                }
            } else {
                assert!(
                    table.pmf(index) == F::ZERO,
                    "zero weight {index} has pmf > 0"
                );
                assert!(u.is_nan(), "invert of a zero-weight index {index} is {u:e}");
            }
        }
    }
}

fuzz_target!(|data: &[u8]| {
    let mut bytes = Bytes::new(data);
    let flags = bytes.byte();
    if flags & 1 == 0 {
        run::<f32>(&mut bytes, flags & 2 != 0);
    } else {
        run::<f64>(&mut bytes, flags & 2 != 0);
    }
});
