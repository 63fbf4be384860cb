//! Adaptive quadrature: Simpson's rule in 1D, nested into 2D over rectangles.

/// ∫_a^b f by adaptive Simpson, to an absolute error of about `tol`, at most `max_depth` halvings.
pub fn simpson(f: &mut dyn FnMut(f64) -> f64, a: f64, b: f64, tol: f64, max_depth: u32) -> f64 {
    let fa = f(a);
    let fb = f(b);
    let m = 0.5 * (a + b);
    let fm = f(m);
    let whole = (b - a) / 6.0 * (fa + 4.0 * fm + fb);
    recurse(f, a, b, fa, fm, fb, whole, tol, max_depth)
}

#[allow(clippy::too_many_arguments)]
fn recurse(
    f: &mut dyn FnMut(f64) -> f64,
    a: f64,
    b: f64,
    fa: f64,
    fm: f64,
    fb: f64,
    whole: f64,
    tol: f64,
    depth: u32,
) -> f64 {
    let m = 0.5 * (a + b);
    let lm = 0.5 * (a + m);
    let rm = 0.5 * (m + b);
    let flm = f(lm);
    let frm = f(rm);
    let left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
    let right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
    let delta = left + right - whole;
    if depth == 0 || delta.abs() <= 15.0 * tol {
        return left + right + delta / 15.0;
    }
    recurse(f, a, m, fa, flm, fm, left, 0.5 * tol, depth - 1)
        + recurse(f, m, b, fm, frm, fb, right, 0.5 * tol, depth - 1)
}

/// The absolute tolerance below which [`simpson_2d`] never refines: a probability of 1e-11
/// is 1e-4 expected samples in 10⁷.
pub const ABSOLUTE_FLOOR: f64 = 1e-11;

/// ∫∫ f(x, y) over [x0, x1] × [y0, y1], by adaptive Simpson in y of an adaptive Simpson in x.
///
/// `rel_tol` is relative to a first coarse estimate of the integral's magnitude (with an
/// absolute floor), so that a pdf evaluated in f32 does not drive the recursion to its depth
/// limit chasing rounding noise.
pub fn simpson_2d(
    f: &mut dyn FnMut(f64, f64) -> f64,
    x: (f64, f64),
    y: (f64, f64),
    rel_tol: f64,
    max_depth: u32,
) -> f64 {
    // Magnitude from a 5×5 midpoint rule.
    let mut coarse = 0.0;
    for i in 0..5 {
        for j in 0..5 {
            let xi = x.0 + (i as f64 + 0.5) / 5.0 * (x.1 - x.0);
            let yj = y.0 + (j as f64 + 0.5) / 5.0 * (y.1 - y.0);
            coarse += f(xi, yj).abs();
        }
    }
    let area = (x.1 - x.0) * (y.1 - y.0);
    let scale = coarse / 25.0 * area;
    let tol = (rel_tol * scale).max(ABSOLUTE_FLOOR);
    let width_y = y.1 - y.0;
    let mut outer = |yv: f64| {
        let mut inner = |xv: f64| f(xv, yv);
        // The inner depth is capped: where a pdf evaluated in f32 flips on a support's edge,
        // the inner integrand is noise that no tolerance absorbs.
        // Started from FIRST_PIECES equal pieces: a 3-point start can step over a thin sliver of
        // support (a light's vertex in a cell's corner) and never look again.
        let width = (x.1 - x.0) / FIRST_PIECES as f64;
        (0..FIRST_PIECES)
            .map(|k| {
                let a = x.0 + width * k as f64;
                let b = if k + 1 == FIRST_PIECES {
                    x.1
                } else {
                    a + width
                };
                simpson(
                    &mut inner,
                    a,
                    b,
                    tol / width_y / FIRST_PIECES as f64,
                    max_depth.min(14),
                )
            })
            .sum::<f64>()
    };
    globally_adaptive_simpson(&mut outer, y.0, y.1, tol, max_depth, OUTER_INTERVALS)
}

/// The equal pieces each of [`simpson_2d`]'s integrals starts from.
const FIRST_PIECES: usize = 8;

/// The most intervals [`simpson_2d`]'s outer integral is cut into.
const OUTER_INTERVALS: usize = 4096;

/// ∫_a^b f by Simpson's rule on intervals refined largest-error first (not depth first), until
/// the summed error estimate is within `tol`, no interval is above `max_depth` halvings, or
/// there are `max_intervals` of them.
///
/// Depth-first recursion halves its tolerance at each level; when `f` carries noise of its own
/// (an inner integral that met its depth limit at a light's edge), the error estimate of every
/// sub-interval then stays above its share and the recursion runs to 2^depth evaluations.
/// Refining the worst interval first spends the same effort where it matters, and stops.
fn globally_adaptive_simpson(
    f: &mut dyn FnMut(f64) -> f64,
    a: f64,
    b: f64,
    tol: f64,
    max_depth: u32,
    max_intervals: usize,
) -> f64 {
    struct Piece {
        a: f64,
        b: f64,
        fa: f64,
        fm: f64,
        fb: f64,
        estimate: f64,
        error: f64,
        depth: u32,
    }
    let split = |p: &Piece, f: &mut dyn FnMut(f64) -> f64| -> [Piece; 2] {
        let m = 0.5 * (p.a + p.b);
        let (flm, frm) = (f(0.5 * (p.a + m)), f(0.5 * (m + p.b)));
        let left = (m - p.a) / 6.0 * (p.fa + 4.0 * flm + p.fm);
        let right = (p.b - m) / 6.0 * (p.fm + 4.0 * frm + p.fb);
        let error = (left + right - p.estimate).abs() / 15.0;
        [
            Piece {
                a: p.a,
                b: m,
                fa: p.fa,
                fm: flm,
                fb: p.fm,
                estimate: left,
                error: 0.5 * error,
                depth: p.depth + 1,
            },
            Piece {
                a: m,
                b: p.b,
                fa: p.fm,
                fm: frm,
                fb: p.fb,
                estimate: right,
                error: 0.5 * error,
                depth: p.depth + 1,
            },
        ]
    };
    // FIRST_PIECES equal pieces, each split at least once (their error starts infinite), so
    // that no part of [a, b] is judged from three points alone.
    let width = (b - a) / FIRST_PIECES as f64;
    let ends: Vec<f64> = (0..=FIRST_PIECES)
        .map(|k| {
            if k == FIRST_PIECES {
                b
            } else {
                a + width * k as f64
            }
        })
        .collect();
    let values: Vec<f64> = ends.iter().map(|&x| f(x)).collect();
    let mut pieces: Vec<Piece> = (0..FIRST_PIECES)
        .map(|k| {
            let (lo, hi) = (ends[k], ends[k + 1]);
            let (fa, fb, fm) = (values[k], values[k + 1], f(0.5 * (lo + hi)));
            Piece {
                a: lo,
                b: hi,
                fa,
                fm,
                fb,
                estimate: (hi - lo) / 6.0 * (fa + 4.0 * fm + fb),
                error: f64::INFINITY,
                depth: 0,
            }
        })
        .collect();
    while pieces.len() < max_intervals {
        let total: f64 = pieces.iter().map(|p| p.error).sum();
        if total <= tol {
            break;
        }
        let Some((worst, _)) = pieces
            .iter()
            .enumerate()
            .filter(|(_, p)| p.depth < max_depth)
            .max_by(|x, y| x.1.error.total_cmp(&y.1.error))
        else {
            break;
        };
        let halves = split(&pieces[worst], f);
        let [left, right] = halves;
        pieces[worst] = left;
        pieces.push(right);
    }
    // Richardson's correction per piece needs the parent's estimate; the children's sum is
    // what remains, accurate to the summed error estimate.
    pieces.iter().map(|p| p.estimate).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_dimensional_known_integrals() {
        let v = simpson(&mut |x: f64| x.sin(), 0.0, std::f64::consts::PI, 1e-12, 30);
        assert!((v - 2.0).abs() <= 1e-10, "{v}");
        let v = simpson(&mut |x: f64| (-x).exp(), 0.0, 10.0, 1e-12, 30);
        assert!((v - (1.0 - (-10f64).exp())).abs() <= 1e-10, "{v}");
        // A kink: ∫_{-1}^{1} |x| = 1.
        let v = simpson(&mut |x: f64| x.abs(), -1.0, 1.0, 1e-12, 30);
        assert!((v - 1.0).abs() <= 1e-10, "{v}");
        // A jump at an irrational point: ∫_0^1 [x > 1/√2] = 1 − 1/√2, to the depth limit's width.
        let c = std::f64::consts::FRAC_1_SQRT_2;
        let v = simpson(
            &mut |x: f64| if x > c { 1.0 } else { 0.0 },
            0.0,
            1.0,
            1e-9,
            24,
        );
        assert!((v - (1.0 - c)).abs() <= 1e-6, "{v}");
    }

    #[test]
    fn two_dimensional_known_integrals() {
        // ∫∫_{[0,π/2]×[0,1]} cos x · y² = 1/3.
        let v = simpson_2d(
            &mut |x: f64, y: f64| x.cos() * y * y,
            (0.0, std::f64::consts::FRAC_PI_2),
            (0.0, 1.0),
            1e-11,
            20,
        );
        assert!((v - 1.0 / 3.0).abs() <= 1e-9, "{v}");
        // The cosine lobe over the hemisphere in (φ, z): ∫∫ z/π dφ dz = 1.
        let v = simpson_2d(
            &mut |_phi: f64, z: f64| z / std::f64::consts::PI,
            (0.0, 2.0 * std::f64::consts::PI),
            (0.0, 1.0),
            1e-11,
            20,
        );
        assert!((v - 1.0).abs() <= 1e-10, "{v}");
        // A Gaussian bump: ∫∫_{[-6,6]²} exp(−(x²+y²)/2) = 2π (to 1e-8).
        let v = simpson_2d(
            &mut |x: f64, y: f64| (-(x * x + y * y) / 2.0).exp(),
            (-6.0, 6.0),
            (-6.0, 6.0),
            1e-11,
            20,
        );
        assert!((v - 2.0 * std::f64::consts::PI).abs() <= 1e-7, "{v}");
        // A jump just inside the cell, as a cap's edge rounded to f32 leaves it:
        // ∫∫_{[0,1]×[0,1]} [y > 1 − 1e-7] = 1e-7, with no false mass elsewhere.
        let v = simpson_2d(
            &mut |_x: f64, y: f64| if y > 1.0 - 1e-7 { 1.0 } else { 0.0 },
            (0.0, 1.0),
            (0.0, 1.0),
            1e-9,
            30,
        );
        assert!((v - 1e-7).abs() <= 1e-9, "{v}");
        // A patch of support between the points a 3-point start looks at (0, ½, 1 on each axis),
        // like a light's vertex inside a cell: ∫∫ [0.3 < x < 0.38][0.6 < y < 0.68] = 0.0064.
        let v = simpson_2d(
            &mut |x: f64, y: f64| {
                f64::from(u8::from(
                    (0.3..0.38).contains(&x) && (0.6..0.68).contains(&y),
                ))
            },
            (0.0, 1.0),
            (0.0, 1.0),
            1e-9,
            30,
        );
        assert!((v - 0.0064).abs() <= 1e-7, "{v}");
    }
}
