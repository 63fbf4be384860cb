//! Shared test machinery: a deterministic hash generator, edge inputs and grids, the domains of
//! the direction warps and the contract of one sample, integrators. The list of warps the
//! generic checks run on is xtask's catalogue (`xtask/src/catalogue/warp_checks.rs` includes
//! this file by `#[path]`).
#![allow(dead_code)]

pub mod light;

use mc_core::{Float, Sampler, Vector3};

/// SplitMix64: a deterministic hash, enough for test inputs (mc-rng is written concurrently).
pub struct Hash(pub u64);

impl Hash {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    pub fn uniform<F: Float>(&mut self) -> F {
        F::from_canonical_u64(self.next_u64())
    }
    pub fn uniform2<F: Float>(&mut self) -> [F; 2] {
        [self.uniform(), self.uniform()]
    }
}

pub fn eps<F: Float>() -> f64 {
    F::epsilon().into_f64()
}

/// The edge inputs of the square: corners, edge midpoints, the centre and near-edge values.
pub fn edge_inputs<F: Float>() -> Vec<[F; 2]> {
    let top = F::ONE_MINUS_EPSILON;
    let tiny = F::min_positive_value();
    let small = F::epsilon();
    let vals = [
        F::ZERO,
        tiny,
        small,
        F::HALF,
        F::HALF.next_down(),
        F::HALF.next_up(),
        top.next_down(),
        top,
    ];
    let mut out = Vec::new();
    for &a in &vals {
        for &b in &vals {
            out.push([a, b]);
        }
    }
    out
}

/// A dense grid of the square, edges included.
pub fn grid<F: Float>(n: usize) -> Vec<[F; 2]> {
    let mut out = Vec::with_capacity(n * n);
    for i in 0..n {
        for j in 0..n {
            let a = F::from_f64(i as f64 / n as f64).clamp_below_one();
            let b = F::from_f64(j as f64 / n as f64 + 0.37 / n as f64).clamp_below_one();
            out.push([a, b]);
        }
    }
    out
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Domain {
    Hemisphere,
    Sphere,
    /// A cap with this 1 − cos θmax.
    Cone(f64),
}

/// A disk warp behind a trait object.
pub type DynDisk<'a, F> = &'a dyn Sampler<F, Uniform = [F; 2], Point = <F as Float>::Vec2>;

/// Is the f64-widened direction inside the domain (with the crate's stated rounding slack)?
pub fn in_domain<F: Float>(domain: Domain, w: F::Vec3) -> bool {
    match domain {
        Domain::Hemisphere => w.z() >= F::ZERO,
        Domain::Sphere => true,
        Domain::Cone(d) => {
            let one_minus = mc_hemisphere::one_minus_cos_theta(w).into_f64();
            one_minus <= d * (1.0 + 8.0 * eps::<F>())
        }
    }
}

/// The shared contract on one sample of a direction warp whose domain is given: finite, unit
/// length within 3ε, inside the domain, `pdf(sample(u))` within `pdf_rel_tol` of
/// `sample_with_pdf`'s, and the round trip within 8ε away from the seams (and the pole of a
/// polar map).
pub fn contract<F: Float, S: Sampler<F, Uniform = [F; 2], Point = F::Vec3> + ?Sized>(
    warp: &S,
    domain: Domain,
    u: [F; 2],
    pdf_rel_tol: f64,
    polar: bool,
) -> Result<(), String> {
    let (w, p) = warp.sample_with_pdf(u);
    let c = to_f64::<F>(w);
    if !c.iter().all(|v| v.is_finite()) {
        return Err(format!("non-finite {c:?}"));
    }
    if !((norm(c) - 1.0).abs() <= 3.0 * eps::<F>()) {
        return Err(format!("|w| = {}", norm(c)));
    }
    if !in_domain::<F>(domain, w) {
        return Err(format!("{c:?} outside the domain"));
    }
    let q = warp.pdf(w);
    if !(p.is_finite() && p >= F::ZERO) {
        return Err(format!("bad pdf {p}"));
    }
    if !((q.into_f64() - p.into_f64()).abs() <= pdf_rel_tol * p.into_f64()) {
        return Err(format!("{q} vs {p}"));
    }
    let (a, b) = (u[0].into_f64(), u[1].into_f64());
    let seam = 1e-3;
    let away = if polar {
        a > seam && b > seam && b < 1.0 - seam
    } else {
        a > seam && b > seam && a < 1.0 - seam && b < 1.0 - seam
    };
    if away {
        let v = warp.invert(w);
        let e = (v[0].into_f64() - a).abs().max((v[1].into_f64() - b).abs());
        if !(e <= 8.0 * eps::<F>()) {
            return Err(format!("invert error {e:e}: {v:?} vs {u:?}"));
        }
    }
    Ok(())
}

pub fn to_f64<F: Float>(w: F::Vec3) -> [f64; 3] {
    [w.x().into_f64(), w.y().into_f64(), w.z().into_f64()]
}

pub fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

pub fn norm(a: [f64; 3]) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

/// 5-point Gauss–Legendre on [a, b].
pub fn gauss5(a: f64, b: f64, f: &mut dyn FnMut(f64) -> f64) -> f64 {
    const X: [f64; 5] = [
        0.0,
        0.538_469_310_105_683_1,
        -0.538_469_310_105_683_1,
        0.906_179_845_938_664,
        -0.906_179_845_938_664,
    ];
    const W: [f64; 5] = [
        0.568_888_888_888_888_9,
        0.478_628_670_499_366_5,
        0.478_628_670_499_366_5,
        0.236_926_885_056_189_1,
        0.236_926_885_056_189_1,
    ];
    let (m, h) = (0.5 * (a + b), 0.5 * (b - a));
    let mut s = 0.0;
    for k in 0..5 {
        s += W[k] * f(m + h * X[k]);
    }
    s * h
}

/// ∫ f over [0, top] split at the given breakpoints and on a geometric grid near 0 (down to
/// 1e-16), each piece further cut into `pieces` panels of 5-point Gauss–Legendre.
pub fn integrate_radial(
    top: f64,
    breaks: &[f64],
    pieces: usize,
    f: &mut dyn FnMut(f64) -> f64,
) -> f64 {
    let mut pts = vec![0.0, top];
    let mut g = 1e-16;
    while g < top {
        pts.push(g);
        g *= 10f64.powf(0.1);
    }
    pts.extend(breaks.iter().copied().filter(|&b| b > 0.0 && b < top));
    pts.sort_by(|a, b| a.partial_cmp(b).unwrap());
    pts.dedup();
    let mut total = 0.0;
    for w in pts.windows(2) {
        let h = (w[1] - w[0]) / pieces as f64;
        for k in 0..pieces {
            total += gauss5(w[0] + h * k as f64, w[0] + h * (k + 1) as f64, f);
        }
    }
    total
}
