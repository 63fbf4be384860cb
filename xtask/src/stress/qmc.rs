//! The radical inverse at indices where pbrt's f64 version overflowed (pbrt-v4 4ac95e65: the
//! `u64` digit loop overflowed and Halton went non-uniform).
//!
//! For every base of mc-qmc's 1024 Halton dimensions and indices near 2³², 2⁵³, 2⁶³ and
//! `u64::MAX`: the value is in `[0, 1)`, its first two base-b digits are the index's last two
//! digits (which an overflowed loop gets wrong), and it is within a few ulps of an independent
//! f64 Horner evaluation of the digits. In base 2 it must equal the bit reversal of the index.

use mc_qmc::{HALTON_DIMENSIONS, halton_prime, radical_inverse};

use super::report::Report;

/// `Σ d_k b^{−(k+1)}` by Horner from the most significant digit: each step `(r + d)/b` rounds
/// once, so the error stays within a few ulps.
fn horner(base: u64, mut index: u64) -> f64 {
    let mut digits = Vec::with_capacity(64);
    while index > 0 {
        digits.push(index % base);
        index /= base;
    }
    digits
        .iter()
        .rev()
        .fold(0.0, |r, &d| (r + d as f64) / base as f64)
}

fn starts(quick: bool) -> Vec<u64> {
    let mut v = vec![0, 1 << 32, (1 << 53) - 7, 1 << 63, u64::MAX - 4095];
    if !quick {
        v.extend([(1 << 40) + 12345, (1 << 62) + 999, u64::MAX / 3]);
    }
    v
}

/// Runs the checks and appends the rows.
pub fn run(quick: bool, report: &mut Report) {
    let per_start = if quick { 256u64 } else { 4096 };
    let dimensions = if quick { 128 } else { HALTON_DIMENSIONS };
    let (mut tested, mut range_faults, mut digit_faults, mut worst_ulps) = (0u64, 0u64, 0u64, 0u64);
    let mut worst_at = String::new();
    let mut first_fault = String::new();
    for dimension in 0..dimensions {
        let Ok(base) = halton_prime(dimension) else {
            range_faults += 1;
            first_fault = format!("halton_prime({dimension}) failed");
            continue;
        };
        let b = u64::from(base);
        for &start in &starts(quick) {
            for index in start..start.saturating_add(per_start) {
                tested += 1;
                let x: f64 = match radical_inverse(base, index) {
                    Ok(x) => x,
                    Err(e) => {
                        range_faults += 1;
                        first_fault = format!("base {base}, index {index}: {e}");
                        continue;
                    }
                };
                let y: f32 = radical_inverse(base, index).unwrap_or(f32::NAN);
                if !((0.0..1.0).contains(&x) && (0.0..1.0).contains(&y)) {
                    range_faults += 1;
                    first_fault = format!("base {base}, index {index}: {x:e} / {y:e}");
                    continue;
                }
                // x·b² = d₀·b + d₁ + (the rest) < b², with the rest in [0, 1).
                let scaled = x * (b * b) as f64;
                let near_boundary = (scaled - scaled.round()).abs() <= 1e-6;
                let leading = scaled as u64;
                let (d0, d1) = (leading / b, leading % b);
                if !near_boundary && (d0 != index % b || d1 != (index / b) % b) {
                    digit_faults += 1;
                    if digit_faults == 1 {
                        first_fault = format!(
                            "base {base}, index {index}: digits {d0}, {d1}, want {}, {}",
                            index % b,
                            (index / b) % b
                        );
                    }
                }
                let reference = horner(b, index);
                let ulps = mc_core::ulp::ulp_distance(x, reference);
                if ulps > worst_ulps {
                    worst_ulps = ulps;
                    worst_at = format!("base {base}, index {index}");
                }
            }
        }
    }
    report.add(
        "qmc",
        format!("radical_inverse, {dimensions} Halton bases, indices near 2³², 2⁵³, 2⁶³, u64::MAX"),
        "in [0, 1) (f32 and f64), no error",
        if range_faults == 0 {
            "ok".to_string()
        } else {
            format!("{range_faults} faults")
        },
        first_fault.clone(),
        "holds",
        tested,
        range_faults,
    );
    report.add(
        "qmc",
        format!("radical_inverse, {dimensions} Halton bases, indices near 2³², 2⁵³, 2⁶³, u64::MAX"),
        "leading digits = the index's trailing digits",
        if digit_faults == 0 {
            "ok".to_string()
        } else {
            format!("{digit_faults} faults")
        },
        if digit_faults == 0 {
            String::new()
        } else {
            first_fault
        },
        "holds",
        tested,
        digit_faults,
    );
    report.add(
        "qmc",
        format!("radical_inverse, {dimensions} Halton bases (f64)"),
        "ulps vs Horner on the digits",
        format!("{worst_ulps}"),
        worst_at,
        "4",
        tested,
        u64::from(worst_ulps > 4),
    );
    // Base 2: the bit reversal (top 53 bits, i.e. rounded toward zero), within 1 ulp.
    let mut faults = 0u64;
    let mut at = String::new();
    let mut count = 0u64;
    for &start in &starts(quick) {
        for index in start..start.saturating_add(per_start * 16) {
            count += 1;
            let reversed = index.reverse_bits();
            // Toward zero: keep the 53 most significant bits, exact in f64.
            let significant = 64 - reversed.leading_zeros();
            let dropped = significant.saturating_sub(53);
            let exact = (reversed >> dropped << dropped) as f64 * 2f64.powi(-64);
            let x: f64 = radical_inverse(2, index).unwrap_or(f64::NAN);
            if !(x < 1.0 && mc_core::ulp::ulp_distance(x, exact) <= 1) {
                faults += 1;
                if at.is_empty() {
                    at = format!("index {index}: {x:e} vs {exact:e}");
                }
            }
        }
    }
    report.add(
        "qmc",
        "radical_inverse base 2 (f64)",
        "the bit reversal (top 53 bits)",
        if faults == 0 { "ok" } else { "FAILED" },
        at,
        "1 ulp",
        count,
        faults,
    );
}
