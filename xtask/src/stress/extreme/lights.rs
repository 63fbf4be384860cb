//! Extreme light geometry: degenerate and needle triangles, rectangles down to 10⁻²⁰ sr,
//! lights touching the horizon or nearly covering it, the shading point on the light's plane,
//! and the lat-long map at its poles.
//!
//! What a constructor accepts must give, at every pair of [`square_axis`] uniforms: a finite
//! unit direction inside the light (`contains`), a positive finite density equal to
//! `pdf(sample)`, and an inverse in `[0, 1)²`; what it refuses must be a typed error.

use mc_hemisphere::{Frame, LatLong, SphericalRectangle, SphericalTriangle, TriangleSurface};

use super::*;

/// The uniforms of one axis of the square: the grid `k/64`, the 64 values above 0 and the 64
/// below 1, and the powers 2⁻ʲ (j = 1..60), sorted; pairs of them probe the corners, the
/// edges and the inside.
pub(super) fn square_axis<F: Float>() -> Vec<F> {
    let mut axis: Vec<F> = (0..64).map(|k| F::from_f64(f64::from(k) / 64.0)).collect();
    let (mut lo, mut hi) = (F::ZERO, F::ONE_MINUS_EPSILON);
    for _ in 0..64 {
        axis.push(lo);
        axis.push(hi);
        lo = lo.next_up();
        hi = hi.next_down();
    }
    axis.extend((1..=60).map(|j| F::from_f64(2f64.powi(-j))));
    axis.sort_by(|a, b| a.partial_cmp(b).expect("numbers"));
    axis.dedup();
    axis
}

/// How `sample_with_pdf`'s density is compared with `pdf(sample)`.
#[derive(Clone, Copy)]
pub(super) enum PdfAgreement {
    /// An invariant: relative difference at most this many ε (a constant density, 1/Ω).
    Within(f64),
    /// Measured only (the sharp lobes, whose density recomputed from a rounded direction
    /// legitimately moves by κ·ε or 1/α²·ε): the worst relative difference is kept.
    Measured,
}

/// The first broken invariant of a direction sampler over `axis²`: a unit direction (within
/// `16ε` in the squared length) for which `inside` holds, a positive finite density from
/// `sample_with_pdf` and from `pdf(sample)` (unless `pdf_exempt(u)`: where the density is
/// documented to exceed `F`'s range), the two compared as `agreement` says (the worst
/// relative difference goes to `worst`), and an inverse in `[0, 1)²`.
pub(super) fn direction_fault<F: Float, S: Sampler<F, Uniform = [F; 2], Point = F::Vec3>>(
    s: &S,
    axis: &[F],
    inside: impl Fn(F::Vec3) -> bool,
    pdf_exempt: impl Fn([F; 2]) -> bool,
    agreement: PdfAgreement,
    worst: &mut f64,
) -> Option<String> {
    let eps = F::epsilon().into_f64();
    for &a in axis {
        for &b in axis {
            let u = [a, b];
            let (w, p) = s.sample_with_pdf(u);
            let length = w.length_squared().into_f64();
            if !(w.to_array().iter().all(|c| c.is_finite()) && (length - 1.0).abs() <= 16.0 * eps) {
                return Some(format!(
                    "u = ({a:e}, {b:e}): w = {w:?}, |w|² − 1 = {:e}",
                    length - 1.0
                ));
            }
            if !inside(w) {
                return Some(format!("u = ({a:e}, {b:e}): w = {w:?} outside the support"));
            }
            if !pdf_exempt(u) {
                let again = s.pdf(w);
                if !(p.is_finite() && p > F::ZERO && again.is_finite() && again > F::ZERO) {
                    return Some(format!(
                        "u = ({a:e}, {b:e}): w = {w:?}, sample_with_pdf {p:e}, pdf(sample) {again:e}"
                    ));
                }
                let mismatch = (again.into_f64() - p.into_f64()).abs() / p.into_f64();
                *worst = worst.max(mismatch);
                if let PdfAgreement::Within(limit) = agreement
                    && !(mismatch <= limit * eps)
                {
                    return Some(format!(
                        "u = ({a:e}, {b:e}): sample_with_pdf {p:e} vs pdf(sample) {again:e}"
                    ));
                }
            }
            let back = s.invert(w);
            if !(back.iter().all(|&x| x >= F::ZERO && x < F::ONE)) {
                return Some(format!("u = ({a:e}, {b:e}): w = {w:?}, invert = {back:?}"));
            }
        }
    }
    None
}

/// The first broken invariant of a light sampled uniformly in solid angle (a spherical triangle
/// or rectangle): a finite positive solid angle with a finite density, then
/// [`direction_fault`] with the light's own `contains` and pdf agreement within 16ε.
fn spherical_light_fault<F: Float, S: Sampler<F, Uniform = [F; 2], Point = F::Vec3>>(
    light: &S,
    solid_angle: F,
    density: F,
    contains: impl Fn(F::Vec3) -> bool,
    axis: &[F],
) -> Option<String> {
    if !(solid_angle.is_finite() && solid_angle > F::ZERO && density.is_finite()) {
        return Some(format!("solid angle {solid_angle:e}, density {density:e}"));
    }
    direction_fault(
        light,
        axis,
        contains,
        |_| false,
        PdfAgreement::Within(16.0),
        &mut 0.0,
    )
}

fn v<F: Float>(x: f64, y: f64, z: f64) -> F::Vec3 {
    F::Vec3::new(F::from_f64(x), F::from_f64(y), F::from_f64(z))
}

pub(super) fn lights<F: Float>(report: &mut Report) {
    let axis = square_axis::<F>();
    let never = |_: [F; 2]| false;

    // --- spherical triangles -----------------------------------------------------------------
    let mut family = Family::new(format!(
        "SphericalTriangle: 1e-20 sr .. nearly 2π, needles, horizon, on its plane [{}]",
        F::NAME
    ));
    let h = 0.5f64.sqrt() * 3f64.sqrt();
    let mut triangles: Vec<(String, [[f64; 3]; 3])> = vec![
        (
            "ordinary".into(),
            [[0.2, 0.1, 1.0], [-0.3, 0.4, 1.2], [0.1, -0.5, 0.9]],
        ),
        (
            "1e-10 sr".into(),
            [[0.0, 0.0, 1.0], [1e-5, 0.0, 1.0], [0.0, 2e-5, 1.0]],
        ),
        (
            "1e-10 sr at 80° off the normal".into(),
            [[5.67, 0.0, 1.0], [5.67, 1e-5, 1.0], [5.67 + 2e-5, 0.0, 1.0]],
        ),
        (
            "1e-20 sr".into(),
            [[0.0, 0.0, 1.0], [1e-10, 0.0, 1.0], [0.0, 2e-10, 1.0]],
        ),
        (
            "1 m at 1e10 m (1e-20 sr)".into(),
            [[0.0, 0.0, 1e10], [1.0, 0.0, 1e10], [0.0, 2.0, 1e10]],
        ),
        (
            "needle 1 × 1e-7".into(),
            [[0.0, 0.0, 1.0], [1.0, 0.0, 1.0], [1.0, 1e-7, 1.0]],
        ),
        (
            "needle 1 × 1e-12".into(),
            [[0.0, 0.0, 1.0], [1.0, 0.0, 1.0], [1.0, 1e-12, 1.0]],
        ),
        (
            "needle pointing at the shading point".into(),
            [[0.0, 0.0, 1.0], [1e-6, 0.0, 10.0], [0.0, 1e-6, 10.0]],
        ),
        (
            "a vertex on the horizon".into(),
            [[1.0, 0.0, 0.0], [0.0, 1.0, 1.0], [-1.0, 0.0, 1.0]],
        ),
        (
            "an edge on the horizon".into(),
            [[1.0, 0.0, 0.0], [-1.0, 0.1, 0.0], [0.0, 0.0, 1.0]],
        ),
        (
            "collinear vertices".into(),
            [[0.0, 0.0, 1.0], [1.0, 0.0, 1.0], [0.5, 0.0, 1.0]],
        ),
        (
            "a repeated vertex".into(),
            [[0.0, 0.0, 1.0], [1.0, 0.0, 1.0], [1.0, 0.0, 1.0]],
        ),
        (
            "the shading point on its plane, outside".into(),
            [[1.0, 0.0, 0.0], [2.0, 0.0, 0.0], [1.0, 1.0, 0.0]],
        ),
        (
            "the shading point on its plane, inside".into(),
            [[1.0, 0.0, 0.0], [-0.5, h, 0.0], [-0.5, -h, 0.0]],
        ),
        (
            "a vertex at the shading point".into(),
            [[0.0, 0.0, 0.0], [1.0, 0.0, 1.0], [0.0, 1.0, 1.0]],
        ),
    ];
    // Nearly the whole hemisphere (pbrt-v4's #211 and #134): the shading point just above the
    // plane of an equilateral triangle around it.
    for height in [1e-1, 1e-3, 1e-6, 1e-8, 1e-12, 1e-30] {
        triangles.push((
            format!("near-hemisphere, height {height:e}"),
            [[1.0, 0.0, height], [-0.5, h, height], [-0.5, -h, height]],
        ));
    }
    for (label, [a, b, c]) in &triangles {
        family.try_one(
            label,
            || {
                SphericalTriangle::<F>::new(
                    v::<F>(a[0], a[1], a[2]),
                    v::<F>(b[0], b[1], b[2]),
                    v::<F>(c[0], c[1], c[2]),
                )
            },
            |t| spherical_light_fault(t, t.solid_angle(), t.density(), |w| t.contains(w), &axis),
        );
    }
    for bad in [F::nan(), F::infinity()] {
        family.try_one(
            &format!("a vertex coordinate {bad:e}"),
            || {
                SphericalTriangle::<F>::new(
                    F::Vec3::new(bad, F::ZERO, F::ONE),
                    v::<F>(1.0, 0.0, 1.0),
                    v::<F>(0.0, 1.0, 1.0),
                )
            },
            |t| {
                direction_fault(
                    t,
                    &axis,
                    |w| t.contains(w),
                    never,
                    PdfAgreement::Within(16.0),
                    &mut 0.0,
                )
            },
        );
    }
    family.finish(report);

    // --- spherical rectangles ----------------------------------------------------------------
    let mut family = Family::new(format!(
        "SphericalRectangle: 1e-20 sr .. nearly 2π, needles, horizon, on its plane [{}]",
        F::NAME
    ));
    let mut rectangles: Vec<(String, [[f64; 3]; 3])> = vec![
        (
            "ordinary".into(),
            [[-0.5, -0.2, 1.0], [1.0, 0.0, 0.0], [0.0, 0.7, 0.0]],
        ),
        (
            "1e-10 sr head-on".into(),
            [[0.0, 0.0, 1.0], [1e-5, 0.0, 0.0], [0.0, 1e-5, 0.0]],
        ),
        (
            "1e-10 sr at 80° (grazing)".into(),
            [
                [5.67, 0.0, 1.0],
                [1e-5 * 5.76, 0.0, 0.0],
                [0.0, 1e-5 * 5.76, 0.0],
            ],
        ),
        (
            "1e-20 sr".into(),
            [[0.0, 0.0, 1.0], [1e-10, 0.0, 0.0], [0.0, 1e-10, 0.0]],
        ),
        (
            "1 m at 1e10 m (1e-20 sr)".into(),
            [[0.0, 0.0, 1e10], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        ),
        (
            "needle 1 × 1e-9".into(),
            [[-0.5, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1e-9, 0.0]],
        ),
        (
            "vertical, bottom edge on the horizon".into(),
            [[1.0, -1.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 1.0]],
        ),
        (
            "vertical, below and above the horizon".into(),
            [[1.0, -1.0, -1.0], [0.0, 2.0, 0.0], [0.0, 0.0, 2.0]],
        ),
        (
            "the shading point on its plane".into(),
            [[1.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        ),
        (
            "the shading point on its plane, inside".into(),
            [[-1.0, -1.0, 0.0], [2.0, 0.0, 0.0], [0.0, 2.0, 0.0]],
        ),
        (
            "edges not orthogonal".into(),
            [[-0.5, -0.5, 1.0], [1.0, 0.0, 0.0], [0.1, 1.0, 0.0]],
        ),
        (
            "a zero edge".into(),
            [[-0.5, -0.5, 1.0], [1.0, 0.0, 0.0], [0.0, 0.0, 0.0]],
        ),
    ];
    for height in [1e-1, 1e-3, 1e-6, 1e-10, 1e-30] {
        rectangles.push((
            format!("near-hemisphere, height {height:e}"),
            [[-1e3, -1e3, height], [2e3, 0.0, 0.0], [0.0, 2e3, 0.0]],
        ));
    }
    for (label, [c, x, y]) in &rectangles {
        family.try_one(
            label,
            || {
                SphericalRectangle::<F>::new(
                    v::<F>(c[0], c[1], c[2]),
                    v::<F>(x[0], x[1], x[2]),
                    v::<F>(y[0], y[1], y[2]),
                )
            },
            |r| spherical_light_fault(r, r.solid_angle(), r.density(), |w| r.contains(w), &axis),
        );
    }
    family.finish(report);

    // --- triangles in space ------------------------------------------------------------------
    let mut family = Family::new(format!(
        "TriangleSurface: needles, tiny, huge, far from the origin, degenerate [{}]",
        F::NAME
    ));
    let surfaces: Vec<(&str, [[f64; 3]; 3])> = vec![
        (
            "ordinary",
            [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.3, 2.0, 1.0]],
        ),
        (
            "needle 1 × 1e-7",
            [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1e-7, 0.0]],
        ),
        (
            "needle 1 × 1e-20",
            [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1e-20, 0.0]],
        ),
        (
            "area 1e-30",
            [[0.0, 0.0, 0.0], [1e-15, 0.0, 0.0], [0.0, 2e-15, 0.0]],
        ),
        (
            "coordinates 1e18",
            [[0.0, 0.0, 0.0], [1e18, 0.0, 0.0], [0.0, 1e18, 1e18]],
        ),
        (
            "size 1e-3 at 1e6 from the origin",
            [
                [1e6, 1e6, 1e6],
                [1e6 + 1e-3, 1e6, 1e6],
                [1e6, 1e6 + 1e-3, 1e6],
            ],
        ),
        (
            "collinear",
            [[0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [2.0, 2.0, 2.0]],
        ),
        (
            "a repeated vertex",
            [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 0.0, 0.0]],
        ),
        (
            "one point",
            [[1.0, 2.0, 3.0], [1.0, 2.0, 3.0], [1.0, 2.0, 3.0]],
        ),
    ];
    for (label, [p0, p1, p2]) in &surfaces {
        family.try_one(
            label,
            || {
                TriangleSurface::<F>::new(
                    v::<F>(p0[0], p0[1], p0[2]),
                    v::<F>(p1[0], p1[1], p1[2]),
                    v::<F>(p2[0], p2[1], p2[2]),
                )
            },
            |t| {
                let density = F::ONE / t.area();
                if !(t.area() > F::ZERO && density.is_finite()) {
                    return Some(format!("area {:e}", t.area()));
                }
                for &a in &axis {
                    for &b in &axis {
                        let (x, p) = t.sample_with_pdf([a, b]);
                        if !(x.to_array().iter().all(|c| c.is_finite())
                            && p > F::ZERO
                            && p.is_finite())
                        {
                            return Some(format!("u = ({a:e}, {b:e}): x = {x:?}, pdf {p:e}"));
                        }
                        let bary = t.barycentrics(x);
                        let slack = F::from_f64(1e-3);
                        if !(bary.iter().all(|&c| c >= -slack && c <= F::ONE + slack)) {
                            return Some(format!("u = ({a:e}, {b:e}): barycentrics {bary:?}"));
                        }
                        let back = t.invert(x);
                        if !(back.iter().all(|&c| c >= F::ZERO && c < F::ONE)) {
                            return Some(format!("u = ({a:e}, {b:e}): invert = {back:?}"));
                        }
                    }
                }
                None
            },
        );
    }
    family.finish(report);

    // --- the lat-long map at its poles -------------------------------------------------------
    let mut family = Family::new(format!("LatLong near the poles, any up axis [{}]", F::NAME));
    let mut poles = axis.clone();
    let (mut lo, mut hi) = (F::ZERO, F::ONE_MINUS_EPSILON);
    for _ in 0..256 {
        poles.push(lo);
        poles.push(hi);
        lo = lo.next_up();
        hi = hi.next_down();
    }
    poles.sort_by(|a, b| a.partial_cmp(b).expect("numbers"));
    poles.dedup();
    // Off the axes, the frame's rotation rounds a direction by about ε absolutely, which near
    // the pole (sin θ ≲ 1e-3) moves the density 1/(2π² sin θ) recomputed from it by ε/sin θ
    // relative: there the agreement is measured, not held.
    let ups: [(&str, [f64; 3], PdfAgreement); 4] = [
        ("z up", [0.0, 0.0, 1.0], PdfAgreement::Within(64.0)),
        ("y up", [0.0, 1.0, 0.0], PdfAgreement::Within(64.0)),
        ("−z up", [0.0, 0.0, -1.0], PdfAgreement::Within(64.0)),
        ("tilted up", [0.48, -0.6, 0.64], PdfAgreement::Measured),
    ];
    let mut tilted_worst = 0.0f64;
    for (label, up, agreement) in ups {
        let worst = if matches!(agreement, PdfAgreement::Measured) {
            &mut tilted_worst
        } else {
            &mut 0.0
        };
        family.try_one(
            label,
            || {
                Ok::<_, ()>(LatLong::new(Frame::from_normal(v::<F>(
                    up[0], up[1], up[2],
                ))))
            },
            |map| {
                // The density 1/(2π² sin θ) is +∞ at the pole itself (u₁ = 0, documented),
                // overflows `F` where sin θ < 1/(2π²·MAX) (u₁ below about 1e-40 in f32,
                // 3e-310 in f64), and in a frame off the axes a direction within about ε of
                // the pole rounds onto it (u₁ ≲ ε/π), where `pdf(w)` is +∞ again: exempt
                // where the exact value exceeds `F::max_value()` or `w` is the pole.
                let max = F::max_value().into_f64();
                let overflows = |u: [F; 2]| {
                    let v = u[1].into_f64();
                    let sin_theta = (std::f64::consts::PI * v.min(1.0 - v)).sin();
                    u[1] == F::ZERO
                        || 1.0 / (2.0 * std::f64::consts::PI.powi(2) * sin_theta) > 0.5 * max
                        || map.direction_sin_theta(map.sample(u)) == F::ZERO
                };
                direction_fault(map, &poles, |_| true, overflows, agreement, worst).or_else(|| {
                    let p = map.pdf(map.sample([F::HALF, F::ZERO]));
                    (p != F::infinity() && !(p.is_finite() && p > F::ZERO))
                        .then(|| format!("pdf at the pole {p:e}"))
                })
            },
        );
    }
    family.finish(report);
    report.add(
        "extreme",
        format!("LatLong near the poles, any up axis [{}]", F::NAME),
        "tilted frame: pdf(sample) vs sample_with_pdf near the pole, relative (measured)",
        format!("{tilted_worst:.3e}"),
        "",
        "—",
        1,
        0,
    );
}
