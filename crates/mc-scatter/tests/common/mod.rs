//! Shared test machinery: quadrature on the sphere, χ² tests, uniforms, direction helpers.
#![allow(dead_code)]

use mc_core::{Float, Sampler, Vector3};
use mc_rng::Pcg32;

use std::f64::consts::PI;

/// The sampler shape every lobe here has.
pub type DynLobe<'a, F> = &'a dyn Sampler<F, Uniform = [F; 2], Point = <F as Float>::Vec3>;

pub fn eps<F: Float>() -> f64 {
    F::epsilon().into_f64()
}

/// The direction (sin θ cos φ, sin θ sin φ, z) rounded to `F`.
pub fn direction<F: Float>(z: f64, sin_theta: f64, phi: f64) -> F::Vec3 {
    let (s, c) = phi.sin_cos();
    F::Vec3::new(
        F::from_f64(sin_theta * c),
        F::from_f64(sin_theta * s),
        F::from_f64(z),
    )
}

pub fn widen<F: Float>(w: F::Vec3) -> [f64; 3] {
    [w.x().into_f64(), w.y().into_f64(), w.z().into_f64()]
}

pub fn vec3<F: Float>(x: f64, y: f64, z: f64) -> F::Vec3 {
    F::Vec3::new(F::from_f64(x), F::from_f64(y), F::from_f64(z))
}

/// A unit direction at polar angle with the given cos θ and azimuth φ, computed in f64.
pub fn at_cos<F: Float>(cos_theta: f64, phi: f64) -> F::Vec3 {
    let sin_theta = ((1.0 - cos_theta) * (1.0 + cos_theta)).sqrt();
    direction::<F>(cos_theta, sin_theta, phi)
}

/// Gauss–Legendre nodes and weights on [−1, 1].
pub fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut derivative = 0.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, x);
            for k in 2..=n {
                let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                p0 = p1;
                p1 = p2;
            }
            derivative = n as f64 * (x * p1 - p0) / (x * x - 1.0);
            let step = p1 / derivative;
            x -= step;
            if step.abs() < 1e-16 {
                break;
            }
        }
        out.push((x, 2.0 / ((1.0 - x * x) * derivative * derivative)));
    }
    out
}

/// ∫ₐᵇ f by composite Gauss–Legendre (8 nodes) on `panels` equal panels.
pub fn integrate(a: f64, b: f64, panels: usize, f: impl Fn(f64) -> f64) -> f64 {
    let nodes = gauss_legendre(8);
    let h = (b - a) / panels as f64;
    let mut sum = 0.0;
    for p in 0..panels {
        let centre = a + (p as f64 + 0.5) * h;
        for &(x, w) in &nodes {
            sum += w * 0.5 * h * f(centre + 0.5 * h * x);
        }
    }
    sum
}

/// The smallest distance from a pole or the equator the sphere quadrature resolves.
const SMALLEST: f64 = 1e-40;

/// ∫ over the band of polar angles of `inner(z, sin θ)` dz, the band being the whole sphere
/// (`upper_only = false`) or z ≥ 0: four pieces, each in the logarithm of the distance to its
/// end (the poles and the equator), so lobes as narrow as 10⁻²⁰ in 1 − cos θ are resolved.
/// `inner` integrates over φ.
pub fn integrate_sphere(upper_only: bool, inner: impl Fn(f64, f64) -> f64) -> f64 {
    // Each piece in t = ln(distance) over [ln 10⁻⁴⁰, ln 10⁻³] and, more finely,
    // [ln 10⁻³, ln ½], where smooth lobes keep most of their mass.
    let piece = |f: &dyn Fn(f64) -> f64| {
        let (lo, mid, hi) = (SMALLEST.ln(), 1e-3f64.ln(), 0.5f64.ln());
        let g = |t: f64| {
            let x = t.exp();
            x * f(x)
        };
        integrate(lo, mid, 80, g) + integrate(mid, hi, 60, g)
    };
    // Near +z (d = 1 − z), then just above the equator (z).
    let mut total = piece(&|d| inner(1.0 - d, (d * (2.0 - d)).sqrt()));
    total += piece(&|z| inner(z, ((1.0 - z) * (1.0 + z)).sqrt()));
    if !upper_only {
        total += piece(&|z| inner(-z, ((1.0 - z) * (1.0 + z)).sqrt()));
        total += piece(&|e| inner(e - 1.0, (e * (2.0 - e)).sqrt()));
    }
    total
}

/// ∫ over the whole azimuth of f(φ) dφ.
pub fn integrate_phi(panels: usize, f: impl Fn(f64) -> f64) -> f64 {
    integrate(0.0, 2.0 * PI, panels, f)
}

/// ∫ p(ω) dω over the sphere (or the upper hemisphere) of a lobe's pdf.
pub fn sphere_mass<F: Float>(
    upper_only: bool,
    phi_panels: usize,
    pdf: impl Fn(F::Vec3) -> F,
) -> f64 {
    integrate_sphere(upper_only, |z, s| {
        integrate_phi(phi_panels, |phi| pdf(direction::<F>(z, s, phi)).into_f64())
    })
}

// ---------------------------------------------------------------------------------------
// χ²

/// ln Γ(a) for a > 0 (Stirling's series after shifting a above 10).
pub fn ln_gamma(a: f64) -> f64 {
    let mut shift = 0.0;
    let mut x = a;
    while x < 10.0 {
        shift -= x.ln();
        x += 1.0;
    }
    let inv = 1.0 / x;
    let inv2 = inv * inv;
    shift
        + (x - 0.5) * x.ln()
        + -x
        + 0.5 * (2.0 * PI).ln()
        + inv * (1.0 / 12.0 - inv2 * (1.0 / 360.0 - inv2 * (1.0 / 1260.0 - inv2 / 1680.0)))
}

/// The regularized upper incomplete gamma Q(a, x) = Γ(a, x)/Γ(a): the series for P below
/// x = a + 1, the continued fraction for Q above (both to 10⁻¹⁵).
pub fn gamma_q(a: f64, x: f64) -> f64 {
    if x <= 0.0 {
        return 1.0;
    }
    let log_prefactor = -x + a * x.ln() - ln_gamma(a);
    if x < a + 1.0 {
        let mut term = 1.0 / a;
        let mut sum = term;
        let mut n = a;
        for _ in 0..10_000 {
            n += 1.0;
            term *= x / n;
            sum += term;
            if term < sum * 1e-16 {
                break;
            }
        }
        1.0 - sum * log_prefactor.exp()
    } else {
        // Lentz's method for the continued fraction of Γ(a, x).
        let tiny = 1e-300;
        let mut b = x + 1.0 - a;
        let mut c = 1.0 / tiny;
        let mut d = 1.0 / b;
        let mut h = d;
        for i in 1..10_000 {
            let an = -(i as f64) * (i as f64 - a);
            b += 2.0;
            d = an * d + b;
            if d.abs() < tiny {
                d = tiny;
            }
            c = b + an / c;
            if c.abs() < tiny {
                c = tiny;
            }
            d = 1.0 / d;
            let delta = d * c;
            h *= delta;
            if (delta - 1.0).abs() < 1e-16 {
                break;
            }
        }
        log_prefactor.exp() * h
    }
}

/// The false-alarm rate of each χ² test: a correct sampler fails one with probability 10⁻⁶.
pub const CHI_SQUARE_FALSE_ALARM: f64 = 1e-6;

/// An equal-area (z, φ) grid over z ∈ [z_lo, z_hi].
#[derive(Clone, Copy, Debug)]
pub struct Bins {
    pub z_lo: f64,
    pub z_hi: f64,
    pub n_z: usize,
    pub n_phi: usize,
}

impl Bins {
    pub fn count(&self) -> usize {
        self.n_z * self.n_phi
    }
    pub fn index(&self, w: [f64; 3]) -> Option<usize> {
        let z = w[2];
        if !(z >= self.z_lo && z <= self.z_hi) {
            return None;
        }
        let iz = (((z - self.z_lo) / (self.z_hi - self.z_lo)) * self.n_z as f64) as usize;
        let mut phi = w[1].atan2(w[0]);
        if phi < 0.0 {
            phi += 2.0 * PI;
        }
        let ip = ((phi / (2.0 * PI)) * self.n_phi as f64) as usize;
        Some(iz.min(self.n_z - 1) * self.n_phi + ip.min(self.n_phi - 1))
    }
    /// Expected probability of each cell, ∫ pdf dz dφ by 8×8-node Gauss–Legendre per cell on
    /// a 3×3 subgrid.
    pub fn probabilities<F: Float>(&self, pdf: &dyn Fn(F::Vec3) -> F) -> Vec<f64> {
        let nodes = gauss_legendre(8);
        let dz = (self.z_hi - self.z_lo) / self.n_z as f64;
        let dphi = 2.0 * PI / self.n_phi as f64;
        let sub = 3;
        let mut out = vec![0.0; self.count()];
        for iz in 0..self.n_z {
            for ip in 0..self.n_phi {
                let mut sum = 0.0;
                for sz in 0..sub {
                    for sp in 0..sub {
                        let hz = dz / sub as f64;
                        let hp = dphi / sub as f64;
                        let cz = self.z_lo + iz as f64 * dz + (sz as f64 + 0.5) * hz;
                        let cp = ip as f64 * dphi + (sp as f64 + 0.5) * hp;
                        for &(x, wx) in &nodes {
                            let z = cz + 0.5 * hz * x;
                            let s = ((1.0 - z) * (1.0 + z)).max(0.0).sqrt();
                            for &(y, wy) in &nodes {
                                let phi = cp + 0.5 * hp * y;
                                sum += wx
                                    * wy
                                    * 0.25
                                    * hz
                                    * hp
                                    * pdf(direction::<F>(z, s, phi)).into_f64();
                            }
                        }
                    }
                }
                out[iz * self.n_phi + ip] = sum;
            }
        }
        out
    }
}

/// Pearson's χ² of observed counts against expected probabilities (cells below an expected 5
/// pooled, a leftover pool merged into the smallest cell), with its p-value Q(dof/2, χ²/2).
/// A cell whose quadrature is 0 but holds samples is pooled too (the support's edge can cut a
/// sliver no node sees); samples where the pdf itself is 0 are refused by [`chi_square_lobe`].
pub fn chi_square(observed: &[u64], probabilities: &[f64], n: u64) -> (f64, usize, f64) {
    let mut cells: Vec<(f64, f64)> = Vec::new();
    let (mut pool_o, mut pool_e) = (0.0, 0.0);
    for (&o, &p) in observed.iter().zip(probabilities) {
        let e = p * n as f64;
        if e < 5.0 {
            pool_o += o as f64;
            pool_e += e;
            if pool_e >= 5.0 {
                cells.push((pool_o, pool_e));
                pool_o = 0.0;
                pool_e = 0.0;
            }
        } else {
            cells.push((o as f64, e));
        }
    }
    if pool_e > 0.0 || pool_o > 0.0 {
        let smallest = cells
            .iter_mut()
            .min_by(|a, b| a.1.partial_cmp(&b.1).unwrap())
            .expect("at least one cell");
        smallest.0 += pool_o;
        smallest.1 += pool_e;
    }
    let statistic: f64 = cells.iter().map(|&(o, e)| (o - e) * (o - e) / e).sum();
    let dof = cells.len() - 1;
    (statistic, dof, gamma_q(0.5 * dof as f64, 0.5 * statistic))
}

/// Samples from `sampler`, densities from `density`: a deliberately wrong lobe for testing
/// that the χ² test rejects it.
pub struct Mismatched<'a, F: Float> {
    pub sampler: DynLobe<'a, F>,
    pub density: DynLobe<'a, F>,
}

impl<F: Float> Sampler<F> for Mismatched<'_, F> {
    type Uniform = [F; 2];
    type Point = F::Vec3;
    fn sample(&self, u: [F; 2]) -> F::Vec3 {
        self.sampler.sample(u)
    }
    fn pdf(&self, w: F::Vec3) -> F {
        self.density.pdf(w)
    }
    fn invert(&self, w: F::Vec3) -> [F; 2] {
        self.sampler.invert(w)
    }
}

/// The χ² p-value of a lobe's samples against its pdf, without asserting it.
pub fn chi_square_p<F: Float>(lobe: DynLobe<'_, F>, bins: Bins, n: u64, seed: u64) -> f64 {
    let probabilities = bins.probabilities::<F>(&|w| lobe.pdf(w));
    let mut rng = Pcg32::new(seed, 0x5ca7);
    let mut observed = vec![0u64; bins.count()];
    for _ in 0..n {
        let w = lobe.sample(rng.uniform_2d::<F>());
        if let Some(index) = bins.index(widen::<F>(w)) {
            observed[index] += 1;
        }
    }
    chi_square(&observed, &probabilities, n).2
}

/// Draws `n` samples from a lobe with a fixed-seed PCG32 stream, bins them and runs the χ²
/// test against the pdf (expected counts by quadrature). Panics if p < the false-alarm rate.
pub fn chi_square_lobe<F: Float>(
    name: &str,
    lobe: DynLobe<'_, F>,
    bins: Bins,
    n: u64,
    seed: u64,
) -> f64 {
    let probabilities = bins.probabilities::<F>(&|w| lobe.pdf(w));
    let total: f64 = probabilities.iter().sum();
    assert!(
        (total - 1.0).abs() <= 2e-3,
        "{name}: the bins hold {total} of the mass (the grid must cover the support)"
    );
    let mut rng = Pcg32::new(seed, 0x5ca7);
    let mut observed = vec![0u64; bins.count()];
    for _ in 0..n {
        let w = lobe.sample(rng.uniform_2d::<F>());
        assert!(
            lobe.pdf(w) > F::ZERO,
            "{name}: a sample where the pdf is 0: {:?}",
            widen::<F>(w)
        );
        let index = bins
            .index(widen::<F>(w))
            .unwrap_or_else(|| panic!("{name}: sample {:?} outside the bins", widen::<F>(w)));
        observed[index] += 1;
    }
    let (statistic, dof, p) = chi_square(&observed, &probabilities, n);
    println!("{name}: chi2 = {statistic:.1}, dof = {dof}, p = {p:.3e}");
    assert!(
        p >= CHI_SQUARE_FALSE_ALARM,
        "{name}: chi2 = {statistic}, dof = {dof}, p = {p:e}"
    );
    p
}

/// Edge and interior uniforms: 0, the smallest positive, ε, ½ and neighbours, 1 − ε.
pub fn edge_inputs<F: Float>() -> Vec<[F; 2]> {
    let values = [
        F::ZERO,
        F::min_positive_value(),
        F::epsilon(),
        F::from_f64(1e-3),
        F::HALF.next_down(),
        F::HALF,
        F::from_f64(0.999),
        F::ONE_MINUS_EPSILON.next_down(),
        F::ONE_MINUS_EPSILON,
    ];
    let mut out = Vec::new();
    for &a in &values {
        for &b in &values {
            out.push([a, b]);
        }
    }
    out
}

/// `n` fixed-seed uniforms plus the edge inputs.
pub fn test_uniforms<F: Float>(n: usize, seed: u64) -> Vec<[F; 2]> {
    let mut rng = Pcg32::new(seed, 7);
    let mut out = edge_inputs::<F>();
    for _ in 0..n {
        out.push(rng.uniform_2d::<F>());
    }
    out
}

/// Distance between two azimuth uniforms on the circle.
pub fn circular(a: f64, b: f64) -> f64 {
    let d = (a - b).abs();
    d.min(1.0 - d)
}

/// Asserts that a direction is finite and unit within `tol_eps`·ε, and returns it widened.
pub fn assert_unit<F: Float>(name: &str, w: F::Vec3, tol_eps: f64) -> [f64; 3] {
    let v = widen::<F>(w);
    let length = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    assert!(
        v.iter().all(|c| c.is_finite()) && (length - 1.0).abs() <= tol_eps * eps::<F>(),
        "{name}: {v:?} (length {length})"
    );
    v
}

// ---------------------------------------------------------------------------------------
// Microfacets

/// ∫ over the normals visible from wo: the arc of φ where wo·m > 0 for each θm, so the
/// quadrature never straddles the kink of max(0, wo·m). The arc closes into the full circle at
/// θm = π/2 − θo (z = sin θo), where its length has a square-root singularity in z, so the
/// outer integral is split there, with t² substitutions towards the break and a logarithmic
/// one towards the pole.
pub fn visible_mass<F: Float>(
    wo: F::Vec3,
    arc_panels: usize,
    density: impl Fn(F::Vec3) -> F,
) -> f64 {
    let o = widen::<F>(wo);
    let so = (o[0] * o[0] + o[1] * o[1]).sqrt();
    let phi_o = o[1].atan2(o[0]);
    let inner = |z: f64, s: f64| {
        let (start, end) = if so * s == 0.0 {
            if z * o[2] > 0.0 {
                (0.0, 2.0 * PI)
            } else {
                return 0.0;
            }
        } else {
            let k = -z * o[2] / (s * so);
            if k <= -1.0 {
                (0.0, 2.0 * PI)
            } else if k >= 1.0 {
                return 0.0;
            } else {
                let half = k.acos();
                (phi_o - half, phi_o + half)
            }
        };
        integrate(start, end, arc_panels, |phi| {
            density(direction::<F>(z, s, phi)).into_f64()
        })
    };
    // d = 1 − z of the break.
    let d_break = 1.0 - so;
    if !(d_break > 1e-15 && d_break < 1.0 - 1e-9) {
        return integrate_sphere(true, inner);
    }
    let at_d = |d: f64| inner(1.0 - d, (d * (2.0 - d)).sqrt());
    let half = 0.5 * d_break;
    // d ∈ [10⁻⁴⁰, d_break/2] in ln d.
    let mut total = integrate(1e-40f64.ln(), half.ln(), 120, |t| {
        let d = t.exp();
        d * at_d(d)
    });
    // d ∈ [d_break/2, d_break]: d = d_break − (d_break/2)t².
    total += integrate(0.0, 1.0, 40, |t| {
        half * 2.0 * t * at_d(d_break - half * t * t)
    });
    // d ∈ [d_break, 2 d_break]: d = d_break + d_break·t²; then [2 d_break, 1] in ln d.
    let top = (2.0 * d_break).min(1.0);
    let rest = top - d_break;
    total += integrate(0.0, 1.0, 40, |t| {
        rest * 2.0 * t * at_d(d_break + rest * t * t)
    });
    if top < 1.0 {
        total += integrate(top.ln(), 0.0, 120, |t| {
            let d = t.exp();
            d * at_d(d)
        });
    }
    total
}

pub fn incident<F: Float>(cos: f64, i: usize) -> F::Vec3 {
    at_cos::<F>(cos, 0.7 + 1.9 * i as f64)
}
