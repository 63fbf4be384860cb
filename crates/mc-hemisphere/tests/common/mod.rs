//! Shared test machinery: a deterministic hash generator, the catalogue of warps, integrators.
#![allow(dead_code)]

pub mod light;

use mc_core::{Float, Sampler, Vector3};
use mc_hemisphere::{
    CosineHemisphere, CosinePowerLobe, UniformCone, UniformHemisphere, UniformSphere,
};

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

pub type DynWarp<F> = Box<dyn Sampler<F, Uniform = [F; 2], Point = <F as Float>::Vec3>>;

pub struct DirectionWarp<F: Float> {
    pub name: String,
    pub warp: DynWarp<F>,
    pub domain: Domain,
    /// Relative tolerance of pdf(sample(u)) against sample_with_pdf(u).1.
    pub pdf_rel_tol: f64,
    /// Bound on |invert(sample(u)) − u| in units of ε, away from the seams.
    pub invert_tol_eps: f64,
    /// Whether the pole is at u₀ = 0 (polar-type map; u₁ is meaningless there).
    pub polar: bool,
    /// Lobe exponent, for the reference values.
    pub exponent: Option<f64>,
}

pub const LOBE_EXPONENTS: [f64; 6] = [0.0, 1.0, 10.0, 1000.0, 5000.0, 1e6];

/// Cones by 1 − cos θmax built through the three constructors.
pub fn cones<F: Float>() -> Vec<(String, UniformCone<F>)> {
    let sun = 0.27f64.to_radians();
    vec![
        ("cone cos=0.5".into(), UniformCone::new(F::HALF).unwrap()),
        (
            "cone cos=0 (hemisphere)".into(),
            UniformCone::new(F::ZERO).unwrap(),
        ),
        (
            "cone cos=-1 (sphere)".into(),
            UniformCone::new(-F::ONE).unwrap(),
        ),
        (
            "cone cos=-0.9".into(),
            UniformCone::new(F::from_f64(-0.9)).unwrap(),
        ),
        (
            "cone sun 0.27deg".into(),
            UniformCone::from_half_angle(F::from_f64(sun)).unwrap(),
        ),
        (
            "cone 1e-3 rad".into(),
            UniformCone::from_half_angle(F::from_f64(1e-3)).unwrap(),
        ),
        (
            "cone pi".into(),
            UniformCone::from_half_angle(F::PI).unwrap(),
        ),
        (
            "cone sin2=0.25 (30deg)".into(),
            UniformCone::from_sin_squared_theta_max(F::from_f64(0.25)).unwrap(),
        ),
        (
            "cone sin2=1e-8".into(),
            UniformCone::from_sin_squared_theta_max(F::from_f64(1e-8)).unwrap(),
        ),
    ]
}

pub fn direction_warps<F: Float>() -> Vec<DirectionWarp<F>> {
    let mut v: Vec<DirectionWarp<F>> = vec![
        DirectionWarp {
            name: "uniform hemisphere".into(),
            warp: Box::new(UniformHemisphere),
            domain: Domain::Hemisphere,
            pdf_rel_tol: 0.0,
            invert_tol_eps: 4.0,
            polar: true,
            exponent: None,
        },
        DirectionWarp {
            name: "cosine hemisphere".into(),
            warp: Box::new(CosineHemisphere),
            domain: Domain::Hemisphere,
            pdf_rel_tol: 0.0,
            invert_tol_eps: 8.0,
            polar: false,
            exponent: None,
        },
        DirectionWarp {
            name: "uniform sphere".into(),
            warp: Box::new(UniformSphere),
            domain: Domain::Sphere,
            pdf_rel_tol: 0.0,
            invert_tol_eps: 4.0,
            polar: true,
            exponent: None,
        },
    ];
    for (name, cone) in cones::<F>() {
        v.push(DirectionWarp {
            name,
            domain: Domain::Cone(cone.one_minus_cos_theta_max().into_f64()),
            warp: Box::new(cone),
            pdf_rel_tol: 0.0,
            invert_tol_eps: 8.0,
            polar: true,
            exponent: None,
        });
    }
    for n in LOBE_EXPONENTS {
        v.push(DirectionWarp {
            name: format!("cosine power n={n}"),
            warp: Box::new(CosinePowerLobe::new(F::from_f64(n)).unwrap()),
            domain: Domain::Hemisphere,
            // exp(n·t) against exp(n·ln_1p(−(1 − cos θ))): a few ε times |n·t| ≤ ln 2^p.
            pdf_rel_tol: 16.0
                * (1.0 + F::MANTISSA_DIGITS as f64 * core::f64::consts::LN_2)
                * eps::<F>(),
            invert_tol_eps: 8.0,
            polar: true,
            exponent: Some(n),
        });
    }
    v
}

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
