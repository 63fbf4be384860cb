//! `PiecewiseConstant2D::new` on arbitrary entries, dimensions (including lengths that do not
//! match `width × height` and products that overflow) and rectangles, then its sampling on
//! whatever it accepts.
#![no_main]

use libfuzzer_sys::fuzz_target;
use mc_core::{Float, Sampler, Vector2};
use mc_inversion::PiecewiseConstant2D;
use montecarlo_fuzz::{Bytes, assert_uniform, uniforms};

fn run<F: Float>(bytes: &mut Bytes<'_>, raw_values: bool, raw_domain: bool) {
    let shape = bytes.byte();
    let (width, height) = if shape == 255 {
        // Dimensions whose product overflows usize, or huge ones.
        (
            usize::MAX / 2 + usize::from(bytes.byte()),
            usize::from(bytes.byte()) + 2,
        )
    } else {
        (usize::from(shape % 9), usize::from(bytes.byte() % 9))
    };
    let mismatch = bytes.byte().is_multiple_of(8);
    let n = width.saturating_mul(height).min(81) + usize::from(mismatch);
    let values: Vec<F> = (0..n).map(|_| bytes.value(raw_values)).collect();
    let min = [bytes.end::<F>(raw_domain), bytes.end::<F>(raw_domain)];
    let max = [bytes.end::<F>(raw_domain), bytes.end::<F>(raw_domain)];
    let Ok(map) = PiecewiseConstant2D::new(&values, width, height, min, max) else {
        return;
    };
    assert_eq!((map.width(), map.height()), (width, height));
    let us = uniforms::<F>(bytes);
    for (k, &u0) in us.iter().enumerate() {
        let u1 = us[(k * 7 + 3) % us.len()];
        for u in [[u0, u1], [u1, u0]] {
            let p = map.sample(u);
            let (x, y) = (p.x(), p.y());
            assert!(
                x.is_finite() && y.is_finite(),
                "sample({u:?}) = ({x:e}, {y:e})"
            );
            assert!(
                min[0] <= x && x <= max[0] && min[1] <= y && y <= max[1],
                "sample({u:?}) = ({x:e}, {y:e}) outside the rectangle"
            );
            let pdf = map.pdf(p);
            assert!(
                pdf > F::ZERO && pdf.is_finite(),
                "pdf(sample({u:?})) = {pdf:e}"
            );
            let (p2, pdf2) = map.sample_with_pdf(u);
            assert!(p2 == p && pdf2 == pdf, "sample_with_pdf({u:?}) disagrees");
            let back = map.invert(p);
            assert_uniform("invert(sample(u))[0]", back[0]);
            assert_uniform("invert(sample(u))[1]", back[1]);
        }
    }
    // An accepted table's integral is representable (else IntegralNotRepresentable).
    let integral = map.integral();
    assert!(integral > 0.0 && integral.is_finite(), "integral {integral:e}");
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
