//! The f32 exponential against the correctly rounded value at every `u = k·2⁻²⁴` in `[0, 1)`.
//!
//! In release (`cargo test -p mc-inversion --release --test exponential_lattice`) all 2²⁴
//! points are checked; in debug builds every 61st, so the debug suite stays fast.

use mc_core::Float;
use mc_inversion::Exponential;

const STRIDE: usize = if cfg!(debug_assertions) { 61 } else { 1 };

/// The largest ulp distance from the f64 reference `−ln_1p(−u)/λ` (rounded to f32), over the
/// lattice, and the largest sample.
fn worst_over_lattice(rate: f32) -> (u64, f32) {
    let exponential = Exponential::<f32>::new(rate).unwrap();
    let mut worst = 0u64;
    let mut largest = 0.0f32;
    for k in (0u32..1 << 24).step_by(STRIDE).chain([(1 << 24) - 1]) {
        let u = f32::from_canonical_u32(k << 8);
        let x = exponential.sample(u);
        assert!(x.is_finite() && x >= 0.0, "sample({u:e}) = {x:e}");
        let reference = -num_traits::Float::ln_1p(-(u as f64)) / rate as f64;
        let ulps = mc_core::ulp::ulps_from_reference(x, reference);
        worst = worst.max(ulps);
        largest = largest.max(x);
    }
    (worst, largest)
}

#[test]
fn f32_exponential_is_within_one_ulp_on_the_whole_lattice() {
    let (worst, largest) = worst_over_lattice(1.0);
    assert!(worst <= 1, "worst error {worst} ulps");
    // The tail stops at ln(2²⁴) ≈ 16.64.
    assert_eq!(largest, Exponential::<f32>::new(1.0).unwrap().max_sample());
    assert!((largest as f64 - 24.0 * core::f64::consts::LN_2).abs() <= 1e-5);
}

#[test]
fn f32_exponential_other_rates_add_at_most_the_division() {
    for rate in [0.37f32, 3.0, 1e-3, 1e6] {
        let (worst, _) = worst_over_lattice(rate);
        assert!(worst <= 2, "rate {rate}: worst error {worst} ulps");
    }
}

/// The f64 sampler is the kernel's ln_1p divided by λ, bit for bit (no reciprocal shortcut).
#[test]
fn f64_sample_is_the_kernel_divided_by_the_rate() {
    for rate in [1.0f64, 2.0, 0.25, 1024.0, 2f64.powi(-40), 3.7, 1e-3] {
        let exponential = Exponential::<f64>::new(rate).unwrap();
        for k in (0u64..1 << 20).step_by(STRIDE).chain([(1 << 20) - 1]) {
            let u = f64::from_canonical_u64(k << 44 | 0x0000_0abc_def1_2345);
            let expected = -mc_core::kernels::ln_1p(-u) / rate;
            assert_eq!(
                exponential.sample(u).to_bits(),
                expected.to_bits(),
                "rate {rate}, u {u:e}"
            );
        }
    }
}
